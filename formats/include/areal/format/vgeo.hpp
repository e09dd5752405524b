// VGEO, the vector payload (format 1.1, formats/SPEC.md 3.5): each vector leaf's local
// geometry as weighted, left-to-right line segments in leaf-local coordinates, and the one
// definition of the colour field they describe, shared by the packer (node means) and the
// runtime (integrals). Standard library only: the reader and libareal include it.
//
// The field. In leaf-local coordinates (x, y) in [0,1)^2 (x = (u - x0) / size, y likewise,
// y downwards), the colour is
//     c(x, y) = sum over segments s with x0_s <= x < x1_s and y_s(x) > y  of  w_s(x, y),
// y_s the segment's height at x: each segment adds its weight to everything above it (a
// vertical ray from the point downwards counts the segments it crosses). A boundary between
// a region of colour A above and B below is one segment of weight A - B; the leaf's bottom
// side carries the colour just above it. Vertical boundaries need no segment (they are where
// segments start and end). A weight is a constant colour difference, or (gradients) an
// affine one, w(u, v) = c0 + cu*u + cv*v in texture coordinates, evaluated at the point (not
// at the segment): then region colours are affine and so are their differences. Integrating
// the field over a region needs only the segments and closed forms (see integrate_* below):
// no clipping, no region reconstruction; with affine weights the integrals of 1, x and y
// over the same slabs (polynomials of degree <= 2 along x, integrated exactly by Simpson's
// rule on each straight piece).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace areal::format {

/// VgeoRecord::coordinate_format: leaf-local coordinates are binary64 in [0, 1] (fractions
/// of the leaf's side). (x - x0) / size is exact in double for a point of the leaf, so the
/// packer's geometry is stored without further rounding.
inline constexpr std::uint32_t VGEO_COORDINATES_F64 = 1;
/// Largest |weight| component a reader accepts (constant weights and every coefficient of
/// an affine one): sums over any leaf stay far from overflow.
inline constexpr double VGEO_MAX_WEIGHT = 65536.0;

/// The section's head (64 bytes), then weight_count x f64[4] (constant weights: linear
/// premultiplied RGBA differences), affine_weight_count x f64[12] (affine weights: c0[4],
/// cu[4], cv[4], the difference c0 + cu*u + cv*v at texture point (u, v)), leaf_count x
/// VgeoLeaf, segment_count x VgeoSegment. A file without gradients has no affine weights
/// and the bytes of the first 1.1 layout (the count sat in reserved bytes, zero).
struct VgeoRecord {
    std::uint32_t leaf_count;
    std::uint32_t weight_count;
    std::uint32_t segment_count;
    std::uint32_t coordinate_format;  ///< VGEO_COORDINATES_F64
    std::uint32_t affine_weight_count;
    std::uint8_t reserved[44];
};
static_assert(sizeof(VgeoRecord) == 64);

/// One vector leaf: its segments are [first_segment, first_segment + segment_count).
struct VgeoLeaf {
    std::uint32_t first_segment;
    std::uint32_t segment_count;
};
static_assert(sizeof(VgeoLeaf) == 8);

/// A segment from (x0, y0) to (x1, y1), leaf-local, 0 <= x0 < x1 <= 1, 0 <= y <= 1; its
/// weight is an index into the weight palette: below weight_count a constant weight,
/// weight_count + k the affine weight k.
struct VgeoSegment {
    double x0, y0, x1, y1;
    std::uint32_t weight;
    std::uint32_t reserved;  ///< zero
};
static_assert(sizeof(VgeoSegment) == 40);

constexpr std::uint64_t vgeo_section_size(std::uint64_t leaves, std::uint64_t weights,
                                          std::uint64_t segments, std::uint64_t affine = 0) {
    return sizeof(VgeoRecord) + 32 * weights + 96 * affine + sizeof(VgeoLeaf) * leaves +
           sizeof(VgeoSegment) * segments;
}

/// Pointers into a validated VGEO section (all null when the file has none).
struct VgeoView {
    const VgeoRecord* record = nullptr;
    const double* weights = nullptr;         ///< 4 per constant weight
    const double* affine_weights = nullptr;  ///< 12 per affine weight
    const VgeoLeaf* leaves = nullptr;
    const VgeoSegment* segments = nullptr;
    std::uint32_t leaf_count = 0;
    std::uint32_t weight_count = 0;  ///< constant weights; indices from here are affine
};

/// Validates a VGEO section of `size` bytes at `data` (8-byte aligned), which starts at file
/// offset `offset` (for messages): sizes and counts, reserved bytes, finite coordinates in
/// [0, 1] with x0 < x1, weight indices (constant or affine), finite bounded weights and
/// affine coefficients, leaf ranges inside the segment array.
/// On failure sets *error to one line and returns false. (formats/src/vgeo_reader.cpp)
bool check_vgeo_section(const std::uint8_t* data, std::uint64_t offset, std::uint64_t size,
                        VgeoView* out, std::string* error);

// ---- The field's closed forms (leaf-local doubles; the caller scales by size^2) ----

/// A segment in leaf-local doubles, x0 < x1.
struct LocalSegment {
    double x0, y0, x1, y1;
    double at(double x) const {
        // Interpolate from the nearer end: exact at both ends, monotone in between.
        const double t = (x - x0) / (x1 - x0);
        return t <= 0.5 ? y0 + (y1 - y0) * t : y1 + (y0 - y1) * (1.0 - t);
    }
    /// at(x) for x in [x0, x1], without the division at the ends, where at() gives the end
    /// heights exactly (t = 0 or 1; only a -0 end height would come back as +0). A rectangle
    /// that holds a segment's whole x-range asks only there. (The polygon forms keep at():
    /// measured, the branch cost them more than the divisions it saves.)
    double at_in(double x) const { return x == x0 ? y0 : (x == x1 ? y1 : at(x)); }
};

inline LocalSegment local_segment(const VgeoSegment& s) { return {s.x0, s.y0, s.x1, s.y1}; }

/// The pieces of [0, 1] (a parameter along a line from ya to yb) on which clamp(y, c, d) is
/// linear: the line cut where it crosses c and d. f(t0, t1) for each piece of positive
/// length, in order.
template <class F>
inline void for_each_clamp_piece(double ya, double yb, double c, double d, F&& f) {
    double t[4] = {0.0, 1.0, 1.0, 1.0};
    int n = 1;
    const double dy = yb - ya;
    if ((ya - c) * (yb - c) < 0) t[n++] = (c - ya) / dy;
    if ((ya - d) * (yb - d) < 0) t[n++] = (d - ya) / dy;
    if (n == 3 && t[2] < t[1]) std::swap(t[1], t[2]);
    t[n++] = 1.0;
    for (int k = 0; k + 1 < n; ++k) {
        const double t0 = std::min(std::max(t[k], 0.0), 1.0);
        const double t1 = std::min(std::max(t[k + 1], 0.0), 1.0);
        if (t1 > t0) f(t0, t1);
    }
}

/// Integral over x in [a, b] of (clamp(y(x), c, d) - c), y linear from ya at a to yb at b:
/// the area of [a,b] x [c,d] lying above the line y(x) (y downwards). The interval is cut
/// where the line crosses c and d, so each piece is a trapezoid without cancellation.
inline double clamped_area(double a, double b, double ya, double yb, double c, double d) {
    if (!(b > a)) return 0.0;
    auto clamp = [&](double y) { return std::min(std::max(y, c), d) - c; };
    if ((ya <= c && yb <= c)) return 0.0;
    if (ya >= d && yb >= d) return (b - a) * (d - c);
    const double dy = yb - ya;
    double area = 0.0;
    for_each_clamp_piece(ya, yb, c, d, [&](double t0, double t1) {
        // Inside one piece clamp(y) is linear; evaluate it at the piece's middle.
        const double tm = 0.5 * (t0 + t1);
        area += (t1 - t0) * clamp(ya + dy * tm);
    });
    return area * (b - a);
}

/// Integral over x in [a, b] of min(p(x), q(x)), p and q linear (values pa, pb and qa, qb at
/// a and b), cut where they cross.
inline double min_area(double a, double b, double pa, double pb, double qa, double qb) {
    if (!(b > a)) return 0.0;
    const double da = pa - qa, db = pb - qb;
    if (da <= 0 && db <= 0) return 0.5 * (b - a) * (pa + pb);
    if (da >= 0 && db >= 0) return 0.5 * (b - a) * (qa + qb);
    const double t = da / (da - db);                             // in (0, 1)
    const double m = pa + (pb - pa) * t;                         // both lines meet here
    const double lo = da < 0 ? 0.5 * (pa + m) : 0.5 * (qa + m);  // min on [0, t]
    const double hi = da < 0 ? 0.5 * (m + qb) : 0.5 * (m + pb);  // min on [t, 1]
    return (b - a) * (t * lo + (1.0 - t) * hi);
}

/// The integral of the unit-weight field of one segment over the rectangle [a,b] x [c,d]
/// (leaf-local): the part of the rectangle above the segment.
inline double segment_rect(const LocalSegment& s, double a, double b, double c, double d) {
    const double lo = std::max(a, s.x0), hi = std::min(b, s.x1);
    if (!(hi > lo)) return 0.0;
    // A segment wholly above or below the rectangle needs no heights: at() lies between the
    // segment's end heights (it interpolates from the nearer end, and rounding is monotone),
    // so these are clamped_area's own first two answers, bit for bit, without its two
    // divisions. A strip-shaped fragment leaves most of a leaf's segments here.
    if (std::max(s.y0, s.y1) <= c) return 0.0;
    if (std::min(s.y0, s.y1) >= d) return (hi - lo) * (d - c);
    return clamped_area(lo, hi, s.at_in(lo), s.at_in(hi), c, d);
}

/// The integral of the unit-weight field of one segment over the whole leaf [0,1]^2.
inline double segment_leaf_area(const LocalSegment& s) {
    return 0.5 * (s.x1 - s.x0) * (s.y0 + s.y1);
}

/// The unit-weight field of one segment at a point: 1 when the segment is below it.
inline bool segment_below(const LocalSegment& s, double x, double y) {
    return s.x0 <= x && x < s.x1 && s.at(x) > y;
}

/// The edges of the closed polygon xy[0..n) (x, y pairs) over the x-range of segment s, each
/// oriented left to right: f(e, dir, lo, hi) with the edge e, dir = +1 where the polygon runs
/// rightwards along it and -1 where leftwards, and [lo, hi] its x-range inside s's
/// (vertical edges and edges outside s's x-range are skipped: empty x-range).
template <class F>
inline void for_each_edge_over(const LocalSegment& s, const double* xy, std::size_t n, F&& f) {
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = i + 1 == n ? 0 : i + 1;
        double ax = xy[2 * i], ay = xy[2 * i + 1], bx = xy[2 * j], by = xy[2 * j + 1];
        double dir = 1.0;
        if (bx < ax) {
            std::swap(ax, bx);
            std::swap(ay, by);
            dir = -1.0;
        } else if (!(bx > ax)) {
            continue;
        }
        const double lo = std::max(ax, s.x0), hi = std::min(bx, s.x1);
        if (!(hi > lo)) continue;
        f(LocalSegment{ax, ay, bx, by}, dir, lo, hi);
    }
}

/// The integral of the unit-weight field of segment s over a closed polygon (local
/// coordinates, inside the leaf, implicit closing edge), signed by the polygon's
/// orientation: with A the shoelace area in (x, y), the result times -sign(A) is the
/// integral over the enclosed region. Why: the field's integral over Q is the integral over
/// x of the length of Q's vertical slice above y_s(x), and that length is
/// sum over Q's edges e (x-direction sign dir_e) of -sign(A) * dir_e * min(y_s(x), y_e(x))
/// (Green's theorem along the slice; the constant terms cancel because a closed polygon
/// crosses every vertical line as often leftwards as rightwards).
inline double segment_polygon_signed(const LocalSegment& s, const double* xy, std::size_t n) {
    double sum = 0.0;
    for_each_edge_over(s, xy, n, [&](const LocalSegment& e, double dir, double lo, double hi) {
        sum += dir * min_area(lo, hi, s.at(lo), s.at(hi), e.at(lo), e.at(hi));
    });
    return sum;
}

/// A polygon's bounding box (local coordinates), for segment_polygon_signed's shortcuts.
struct PolygonBox {
    double x0, y0, x1, y1;
};

inline PolygonBox polygon_box(const double* xy, std::size_t n) {
    PolygonBox b{HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (std::size_t i = 0; i < n; ++i) {
        b.x0 = std::min(b.x0, xy[2 * i]);
        b.x1 = std::max(b.x1, xy[2 * i]);
        b.y0 = std::min(b.y0, xy[2 * i + 1]);
        b.y1 = std::max(b.y1, xy[2 * i + 1]);
    }
    return b;
}

/// segment_polygon_signed with the polygon's box known, skipping what the box decides:
/// - a segment beside the box (no x in common) meets no edge: 0, as the loop would give;
/// - a segment above the whole polygon (y_s <= its top: at() lies between the segment's end
///   heights, so min(y_s, y_e) = y_s on every edge) integrates y_s against the edges'
///   directions, which cancel at every x for a closed polygon: exactly 0, where the loop
///   sums rounding noise;
/// - a segment below it (min(y_s, y_e) = y_e) is min_area's second case term by term,
///   without the segment's heights: bit for bit the loop's sum.
inline double segment_polygon_signed(const LocalSegment& s, const double* xy, std::size_t n,
                                     const PolygonBox& box) {
    if (s.x1 <= box.x0 || s.x0 >= box.x1) return 0.0;
    if (std::max(s.y0, s.y1) <= box.y0) return 0.0;
    if (std::min(s.y0, s.y1) >= box.y1) {
        double sum = 0.0;
        for_each_edge_over(s, xy, n, [&](const LocalSegment& e, double dir, double lo, double hi) {
            sum += dir * (0.5 * (hi - lo) * (e.at(lo) + e.at(hi)));
        });
        return sum;
    }
    return segment_polygon_signed(s, xy, n);
}

// ---- Affine weights (gradients) ----

/// An affine weight in leaf-local coordinates, w(x, y) = a + bx*x + by*y per channel.
struct LocalAffine {
    double a[4], bx[4], by[4];
};

/// The texture-plane affine weight w12 = {c0[4], cu[4], cv[4]} in the coordinates of the leaf
/// [x0, x0+size) x [y0, y0+size): u = x0 + size*x, v = y0 + size*y.
inline LocalAffine local_affine(const double* w12, double x0, double y0, double size) {
    LocalAffine l;
    for (int c = 0; c < 4; ++c) {
        l.a[c] = w12[c] + w12[4 + c] * x0 + w12[8 + c] * y0;
        l.bx[c] = w12[4 + c] * size;
        l.by[c] = w12[8 + c] * size;
    }
    return l;
}

/// Integrals of 1, x and y over a region; a LocalAffine weight integrates to
/// a*m0 + bx*mx + by*my.
struct Moments {
    double m0 = 0, mx = 0, my = 0;
};

/// Adds the moments of the slab {xa <= x <= xb, lo <= y <= h(x)}, h linear from ha to hb,
/// lo constant: m0 = int (h - lo), mx = int x (h - lo), my = int (h - lo)(h + lo) / 2.
/// The last two are quadratics in x, so Simpson's rule is exact for them.
inline void add_slab(Moments* m, double xa, double xb, double ha, double hb, double lo) {
    const double w = xb - xa;
    if (!(w > 0)) return;
    const double xm = 0.5 * (xa + xb), hm = 0.5 * (ha + hb);
    const double ga = ha - lo, gb = hb - lo, gm = hm - lo;
    m->m0 += w * gm;
    m->mx += w / 6.0 * (xa * ga + 4.0 * xm * gm + xb * gb);
    m->my += w / 12.0 * (ga * (ha + lo) + 4.0 * gm * (hm + lo) + gb * (hb + lo));
}

/// Moments of the part of [a,b] x [c,d] above the segment (the unit field's support there),
/// cut where the segment crosses c and d as clamped_area does.
inline Moments segment_rect_moments(const LocalSegment& s, double a, double b, double c, double d) {
    Moments m;
    const double lo = std::max(a, s.x0), hi = std::min(b, s.x1);
    if (!(hi > lo)) return m;
    if (std::max(s.y0, s.y1) <= c) return m;  // wholly above: as segment_rect
    const double ya = s.at_in(lo), yb = s.at_in(hi);
    if (ya <= c && yb <= c) return m;
    auto clamp = [&](double y) { return std::min(std::max(y, c), d); };
    const double dy = yb - ya;
    for_each_clamp_piece(ya, yb, c, d, [&](double t0, double t1) {
        // Inside one piece clamp(y) is linear; its ends are the clamped line at t0 and t1
        // (clamping the middle decides which side a piece is on, as in clamped_area).
        const double tm = 0.5 * (t0 + t1);
        const double ym = ya + dy * tm;
        double h0, h1;
        if (ym <= c) return;
        if (ym >= d) {
            h0 = h1 = d;
        } else {
            h0 = clamp(ya + dy * t0);
            h1 = clamp(ya + dy * t1);
        }
        add_slab(&m, lo + (hi - lo) * t0, lo + (hi - lo) * t1, h0, h1, c);
    });
    return m;
}

/// Signed moments of the unit field of segment s over a closed polygon, as
/// segment_polygon_signed: times -sign(A) they are the moments over the enclosed region.
/// Green's theorem along a vertical slice with G(x, y) = int_0^y (1, x, eta) d eta.
inline Moments segment_polygon_moments(const LocalSegment& s, const double* xy, std::size_t n) {
    Moments sum;
    for_each_edge_over(s, xy, n, [&](const LocalSegment& e, double dir, double lo, double hi) {
        const double pa = s.at(lo), pb = s.at(hi), qa = e.at(lo), qb = e.at(hi);
        Moments m;
        const double da = pa - qa, db = pb - qb;
        if (da <= 0 && db <= 0) {
            add_slab(&m, lo, hi, pa, pb, 0.0);
        } else if (da >= 0 && db >= 0) {
            add_slab(&m, lo, hi, qa, qb, 0.0);
        } else {
            const double t = da / (da - db);
            const double xm = lo + (hi - lo) * t, ym = pa + (pb - pa) * t;
            add_slab(&m, lo, xm, da < 0 ? pa : qa, ym, 0.0);
            add_slab(&m, xm, hi, ym, da < 0 ? qb : pb, 0.0);
        }
        sum.m0 += dir * m.m0;
        sum.mx += dir * m.mx;
        sum.my += dir * m.my;
    });
    return sum;
}

/// segment_polygon_moments with the polygon's box known: beside it or above all of it the
/// segment's field is zero over the polygon (segment_polygon_signed's first two cases).
inline Moments segment_polygon_moments(const LocalSegment& s, const double* xy, std::size_t n,
                                       const PolygonBox& box) {
    if (s.x1 <= box.x0 || s.x0 >= box.x1 || std::max(s.y0, s.y1) <= box.y0) return {};
    return segment_polygon_moments(s, xy, n);
}

}  // namespace areal::format
