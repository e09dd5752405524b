// The vector payload: sums over a leaf's weighted segments of the closed forms in vgeo.hpp.
// Queries are mapped into leaf-local coordinates ((u - x0) / size, exact for a power-of-two
// size), integrated there, and scaled back by size^2 (area) or size (length).
#include "vector_payload.hpp"

#include "polygon_clip.hpp"

#include <areal/format/vgeo.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace areal::detail {
namespace {

void add_weighted(Rgba* sum, const double* w, double s) {
    sum->r += w[0] * s;
    sum->g += w[1] * s;
    sum->b += w[2] * s;
    sum->a += w[3] * s;
}

Rgba scaled(const Rgba& c, double s) { return {c.r * s, c.g * s, c.b * s, c.a * s}; }

/// Adds the integral of an affine weight over a region with moments m (times s).
void add_affine(Rgba* sum, const format::LocalAffine& w, const format::Moments& m, double s) {
    double v[4];
    for (int c = 0; c < 4; ++c) v[c] = (w.a[c] * m.m0 + w.bx[c] * m.mx + w.by[c] * m.my) * s;
    sum->r += v[0];
    sum->g += v[1];
    sum->b += v[2];
    sum->a += v[3];
}

/// Adds an affine weight's value at (x, y) times s.
void add_affine_at(Rgba* sum, const format::LocalAffine& w, double x, double y, double s) {
    double v[4];
    for (int c = 0; c < 4; ++c) v[c] = (w.a[c] + w.bx[c] * x + w.by[c] * y) * s;
    sum->r += v[0];
    sum->g += v[1];
    sum->b += v[2];
    sum->a += v[3];
}

/// A polygon's points in leaf-local coordinates, on the stack for the usual few points.
class LocalPolygon {
  public:
    LocalPolygon(const LeafSquare& sq, const Vec2* pts, std::size_t n) : m_n(n) {
        if (n > m_small.size() / 2) m_large.resize(2 * n);
        double* xy = data();
        const double inv = 1.0 / sq.size;
        for (std::size_t i = 0; i < n; ++i) {
            xy[2 * i] = (pts[i].x - sq.x0) * inv;
            xy[2 * i + 1] = (pts[i].y - sq.y0) * inv;
        }
    }
    double* data() { return m_large.empty() ? m_small.data() : m_large.data(); }
    std::size_t size() const { return m_n; }
    /// Twice the shoelace area's sign: +1, -1 or 0.
    double orientation() {
        const double* xy = data();
        double a = 0;
        for (std::size_t i = 0; i < m_n; ++i) {
            const std::size_t j = i + 1 == m_n ? 0 : i + 1;
            a += xy[2 * i] * xy[2 * j + 1] - xy[2 * j] * xy[2 * i + 1];
        }
        return a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0);
    }

  private:
    std::array<double, 32> m_small{};
    std::vector<double> m_large;
    std::size_t m_n;
};

/// Signed area and first moment of y (the integral of y dA) of a polygon, relative to its
/// first vertex (precision for small pieces), the moment then moved back.
void area_and_moment_y(const Poly& p, double* area, double* moment) {
    double a = 0, m = 0;
    const Vec2 o = p.v[0];
    for (int i = 1; i + 1 < p.n; ++i) {
        const double x1 = p.v[i].x - o.x, y1 = p.v[i].y - o.y;
        const double x2 = p.v[i + 1].x - o.x, y2 = p.v[i + 1].y - o.y;
        const double cross = x1 * y2 - x2 * y1;  // a fan triangle (o, i, i+1), twice its area
        a += cross;
        m += cross * (y1 + y2);  // its centroid's y (relative) is (0 + y1 + y2) / 3
    }
    *area = 0.5 * a;
    *moment = m / 6.0 + o.y * *area;
}

/// The part [*p, *q] of [lo, hi] (leaf-local, along side `side`) where segment s counts in
/// the side's profile, the colour there as the limit from inside; false when empty. Along a
/// vertical side (x -> 0+ on the left, 1- on the right) the segments starting at x = 0
/// (ending at x = 1) count below their height there: the colour at height y sums the
/// segments below y. Along the top (y -> 0+) a segment counts where it lies below the top
/// (y > 0): it is linear, so all, none, or one part cut at its zero; along the bottom (y ->
/// 1-) only segments on the bottom line (y = 1 throughout) lie at or below every point just
/// above it.
bool counting_interval(const format::LocalSegment& s, int side, double lo, double hi, double* p,
                       double* q) {
    if (side == 0 || side == 1) {
        if (!(side == 0 ? s.x0 == 0.0 : s.x1 == 1.0)) return false;
        *p = lo;
        *q = std::min(side == 0 ? s.y0 : s.y1, hi);
        return *q > *p;
    }
    const double a = std::max(lo, s.x0), b = std::min(hi, s.x1);
    if (!(b > a)) return false;
    *p = *q = a;
    if (side == 3) {
        if (s.y0 == 1.0 && s.y1 == 1.0) *q = b;
    } else {
        const double ya = s.at(a), yb = s.at(b);
        if (ya > 0 && yb > 0) *q = b;
        else if (ya > 0) *q = a + (b - a) * ya / (ya - yb);
        else if (yb > 0) *p = b - (b - a) * yb / (yb - ya), *q = b;
    }
    return *q > *p;
}

}  // namespace

VectorPayload::VectorPayload(const format::TextureView& view) : m_geo(view.vector_geometry) {}

const format::VgeoSegment* VectorPayload::segments(std::uint32_t index,
                                                   std::uint32_t* count) const {
    *count = 0;
    if (m_geo.leaves == nullptr || index >= m_geo.leaf_count) return nullptr;
    *count = m_geo.leaves[index].segment_count;
    return m_geo.segments + m_geo.leaves[index].first_segment;
}

Rgba VectorPayload::integrate_rect(std::uint32_t index, const LeafSquare& sq,
                                   const UnitRect& r) const {
    std::uint32_t n = 0;
    const format::VgeoSegment* segs = segments(index, &n);
    const double inv = 1.0 / sq.size;
    const double a = (r.u0 - sq.x0) * inv, b = (r.u1 - sq.x0) * inv;
    const double c = (r.v0 - sq.y0) * inv, d = (r.v1 - sq.y0) * inv;
    Rgba sum;
    for (std::uint32_t i = 0; i < n; ++i) {
        const format::LocalSegment s = format::local_segment(segs[i]);
        if (const double* w = weight(segs[i])) {
            const double area = format::segment_rect(s, a, b, c, d);
            if (area != 0.0) add_weighted(&sum, w, area);
        } else {
            add_affine(&sum, affine(segs[i], sq), format::segment_rect_moments(s, a, b, c, d), 1.0);
        }
    }
    return scaled(sum, sq.size * sq.size);
}

Rgba VectorPayload::integrate_polygon(std::uint32_t index, const LeafSquare& sq, const Vec2* pts,
                                      std::size_t n) const {
    if (n < 3) return {};
    std::uint32_t count = 0;
    const format::VgeoSegment* segs = segments(index, &count);
    LocalPolygon poly(sq, pts, n);
    const double sign = -poly.orientation();
    if (sign == 0.0) return {};
    const format::PolygonBox box = format::polygon_box(poly.data(), n);
    Rgba sum;
    for (std::uint32_t i = 0; i < count; ++i) {
        const format::LocalSegment s = format::local_segment(segs[i]);
        if (const double* w = weight(segs[i])) {
            const double v = format::segment_polygon_signed(s, poly.data(), n, box);
            if (v != 0.0) add_weighted(&sum, w, v);
        } else {
            add_affine(&sum, affine(segs[i], sq),
                       format::segment_polygon_moments(s, poly.data(), n, box), 1.0);
        }
    }
    return scaled(sum, sign * sq.size * sq.size);
}

Rgba VectorPayload::point(std::uint32_t index, const LeafSquare& sq, double u, double v) const {
    std::uint32_t n = 0;
    const format::VgeoSegment* segs = segments(index, &n);
    const double inv = 1.0 / sq.size;
    const double x = (u - sq.x0) * inv, y = (v - sq.y0) * inv;
    Rgba sum;
    for (std::uint32_t i = 0; i < n; ++i) {
        if (!format::segment_below(format::local_segment(segs[i]), x, y)) continue;
        if (const double* w = weight(segs[i])) add_weighted(&sum, w, 1.0);
        else add_affine_at(&sum, affine(segs[i], sq), x, y, 1.0);
    }
    return sum;
}

Rgba VectorPayload::edge_integral(std::uint32_t index, const LeafSquare& sq, int side, double t0,
                                  double t1) const {
    std::uint32_t n = 0;
    const format::VgeoSegment* segs = segments(index, &n);
    const bool vertical = side == 0 || side == 1;  // the side runs along v
    const double inv = 1.0 / sq.size;
    const double origin = vertical ? sq.y0 : sq.x0;
    const double lo = (t0 - origin) * inv, hi = (t1 - origin) * inv;
    const double fixed = (side == 1 || side == 3) ? 1.0 : 0.0;
    Rgba sum;
    for (std::uint32_t i = 0; i < n; ++i) {
        double p = 0, q = 0;
        if (!counting_interval(format::local_segment(segs[i]), side, lo, hi, &p, &q)) continue;
        const double len = q - p;
        if (const double* w = weight(segs[i])) {
            add_weighted(&sum, w, len);
        } else {
            // An affine weight is linear along the side: its mean over [p, q] is its value at
            // the middle.
            const double mid = 0.5 * (p + q);
            add_affine_at(&sum, affine(segs[i], sq), vertical ? fixed : mid, vertical ? mid : fixed,
                          len);
        }
    }
    return scaled(sum, sq.size);
}

Rgba VectorPayload::edge_polygon(std::uint32_t index, const LeafSquare& sq, int side,
                                 const Vec2* pts, std::size_t n) const {
    // The profile along the side is what edge_integral integrates: each segment that counts
    // there adds its weight on an interval of the side. Over a polygon of the band, a
    // segment adds its weight times the polygon's area over that interval (its moment along
    // the side too, for an affine weight, which is linear along it).
    if (n < 3 || n > std::size_t(POLYGON_CAPACITY)) return {};
    const bool vertical = side == 0 || side == 1;  // the side runs along v
    const double inv = 1.0 / sq.size;
    const double origin = vertical ? sq.y0 : sq.x0;
    const double s0 = vertical ? pts[0].x : pts[0].y;
    // Leaf-local along the side (y here), plane differences across it (x here).
    Poly local;
    double along_lo = HUGE_VAL, along_hi = -HUGE_VAL;
    for (std::size_t i = 0; i < n; ++i) {
        const double across = (vertical ? pts[i].x : pts[i].y) - s0;
        const double along = ((vertical ? pts[i].y : pts[i].x) - origin) * inv;
        push(&local, {across, along});
        along_lo = std::min(along_lo, along);
        along_hi = std::max(along_hi, along);
    }
    close_poly(&local);
    if (local.n < 3) return {};
    double whole_area = 0, whole_moment = 0;
    area_and_moment_y(local, &whole_area, &whole_moment);
    if (whole_area == 0.0) return {};
    const double sign = whole_area > 0 ? 1.0 : -1.0;

    std::uint32_t count = 0;
    const format::VgeoSegment* segs = segments(index, &count);
    Rgba sum;
    for (std::uint32_t i = 0; i < count; ++i) {
        double p = 0, q = 0;
        if (!counting_interval(format::local_segment(segs[i]), side, along_lo, along_hi, &p, &q))
            continue;
        double area = whole_area, moment = whole_moment;
        if (p > along_lo || q < along_hi) {
            Poly part;
            clip_band(local, &part, true, p, q);
            if (part.n < 3) continue;
            area_and_moment_y(part, &area, &moment);
        }
        if (const double* w = weight(segs[i])) {
            add_weighted(&sum, w, area);
        } else {
            // Along the side the affine weight is a + b * along (the fixed coordinate's term
            // folded into a).
            const format::LocalAffine f = affine(segs[i], sq);
            const double fixed = (side == 1 || side == 3) ? 1.0 : 0.0;
            double v[4];
            for (int c = 0; c < 4; ++c) {
                const double a = f.a[c] + (vertical ? f.bx[c] : f.by[c]) * fixed;
                const double b = vertical ? f.by[c] : f.bx[c];
                v[c] = a * area + b * moment;
            }
            add_weighted(&sum, v, 1.0);
        }
    }
    return scaled(sum, sign * sq.size);
}

double VectorPayload::work(std::uint32_t index) const {
    std::uint32_t n = 0;
    segments(index, &n);
    return std::max(1.0, double(n));
}

}  // namespace areal::detail
