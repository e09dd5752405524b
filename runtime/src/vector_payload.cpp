// The vector payload: sums over a leaf's weighted segments of the closed forms in vgeo.hpp.
// Queries are mapped into leaf-local coordinates ((u - x0) / size, exact for a power-of-two
// size), integrated there, and scaled back by size^2 (area) or size (length).
#include "vector_payload.hpp"

#include <areal/format/vgeo.hpp>

#include <algorithm>
#include <array>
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
            add_affine(&sum, affine(segs[i], sq), format::segment_rect_moments(s, a, b, c, d),
                       1.0);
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
    Rgba sum;
    for (std::uint32_t i = 0; i < count; ++i) {
        const format::LocalSegment s = format::local_segment(segs[i]);
        if (const double* w = weight(segs[i])) {
            const double v = format::segment_polygon_signed(s, poly.data(), n);
            if (v != 0.0) add_weighted(&sum, w, v);
        } else {
            add_affine(&sum, affine(segs[i], sq),
                       format::segment_polygon_moments(s, poly.data(), n), 1.0);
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
    const double inv = 1.0 / sq.size;
    Rgba sum;
    if (side == 0 || side == 1) {
        // Along a vertical side, limits from inside: x -> 0+ on the left (segments starting
        // at x = 0), x -> 1- on the right (segments ending at x = 1). The colour at height y
        // sums the segments below y there, so the line integral is the clamped heights.
        const double c = (t0 - sq.y0) * inv, d = (t1 - sq.y0) * inv;
        for (std::uint32_t i = 0; i < n; ++i) {
            const format::LocalSegment s = format::local_segment(segs[i]);
            const bool on_side = side == 0 ? s.x0 == 0.0 : s.x1 == 1.0;
            if (!on_side) continue;
            const double y = side == 0 ? s.y0 : s.y1;
            const double h = std::min(std::max(y, c), d);
            const double len = h - c;
            if (!(len > 0)) continue;
            if (const double* w = weight(segs[i])) {
                add_weighted(&sum, w, len);
            } else {
                // An affine weight along x = 0 or 1: its mean over [c, h] is its value at
                // the middle (it is linear in y there).
                add_affine_at(&sum, affine(segs[i], sq), side == 0 ? 0.0 : 1.0, 0.5 * (c + h),
                              len);
            }
        }
    } else {
        // Along a horizontal side, limits from inside: y -> 0+ on the top (a segment counts
        // where it lies below the top, y_s > 0), y -> 1- on the bottom (only segments on the
        // bottom line, y_s = 1 throughout, lie at or below every point just above it).
        const double a = (t0 - sq.x0) * inv, b = (t1 - sq.x0) * inv;
        for (std::uint32_t i = 0; i < n; ++i) {
            const format::LocalSegment s = format::local_segment(segs[i]);
            const double lo = std::max(a, s.x0), hi = std::min(b, s.x1);
            if (!(hi > lo)) continue;
            // The part [p, q] of [lo, hi] where the segment counts.
            double p = lo, q = lo;
            if (side == 3) {
                if (s.y0 == 1.0 && s.y1 == 1.0) q = hi;
            } else {
                // Where the segment is below the top (y > 0): the segment is linear, so it
                // is all, none, or one part cut at its zero.
                const double ylo = s.at(lo), yhi = s.at(hi);
                if (ylo > 0 && yhi > 0) q = hi;
                else if (ylo > 0) q = lo + (hi - lo) * ylo / (ylo - yhi);
                else if (yhi > 0) p = hi - (hi - lo) * yhi / (yhi - ylo), q = hi;
            }
            const double len = q - p;
            if (!(len > 0)) continue;
            if (const double* w = weight(segs[i])) add_weighted(&sum, w, len);
            else add_affine_at(&sum, affine(segs[i], sq), 0.5 * (p + q), side == 3 ? 1.0 : 0.0,
                               len);
        }
    }
    return scaled(sum, sq.size);
}

double VectorPayload::work(std::uint32_t index) const {
    std::uint32_t n = 0;
    segments(index, &n);
    return std::max(1.0, double(n));
}

}  // namespace areal::detail
