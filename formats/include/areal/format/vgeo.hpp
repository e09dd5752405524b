// VGEO, the vector payload (format 1.1, formats/SPEC.md 3.5): each vector leaf's local
// geometry as weighted, left-to-right line segments in leaf-local fixed point, and the one
// definition of the colour field they describe, shared by the packer (node means) and the
// runtime (integrals). Standard library only: the reader and libareal include it.
//
// The field. In leaf-local coordinates (x, y) in [0,1)^2 (x = (u - x0) / size, y likewise,
// y downwards), the colour is
//     c(x, y) = sum over segments s with x0_s <= x < x1_s and y_s(x) > y  of  w_s,
// y_s the segment's height at x: each segment adds its weight to everything above it (a
// vertical ray from the point downwards counts the segments it crosses). A boundary between
// a region of colour A above and B below is one segment of weight A - B; the leaf's bottom
// side carries the colour just above it. Vertical boundaries need no segment (they are where
// segments start and end). Integrating the field over a region needs only the segments and
// closed forms (see integrate_* below): no clipping, no region reconstruction.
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
/// Largest |weight| component a reader accepts: sums over any leaf stay far from overflow.
inline constexpr double VGEO_MAX_WEIGHT = 65536.0;

/// The section's head (64 bytes), then weight_count x f64[4] (linear premultiplied RGBA
/// differences), leaf_count x VgeoLeaf, segment_count x VgeoSegment.
struct VgeoRecord {
    std::uint32_t leaf_count;
    std::uint32_t weight_count;
    std::uint32_t segment_count;
    std::uint32_t coordinate_format;  ///< VGEO_COORDINATES_F64
    std::uint8_t reserved[48];
};
static_assert(sizeof(VgeoRecord) == 64);

/// One vector leaf: its segments are [first_segment, first_segment + segment_count).
struct VgeoLeaf {
    std::uint32_t first_segment;
    std::uint32_t segment_count;
};
static_assert(sizeof(VgeoLeaf) == 8);

/// A segment from (x0, y0) to (x1, y1), leaf-local, 0 <= x0 < x1 <= 1, 0 <= y <= 1; its
/// weight is an index into the weight palette.
struct VgeoSegment {
    double x0, y0, x1, y1;
    std::uint32_t weight;
    std::uint32_t reserved;  ///< zero
};
static_assert(sizeof(VgeoSegment) == 40);

constexpr std::uint64_t vgeo_section_size(std::uint64_t leaves, std::uint64_t weights,
                                          std::uint64_t segments) {
    return sizeof(VgeoRecord) + 32 * weights + sizeof(VgeoLeaf) * leaves +
           sizeof(VgeoSegment) * segments;
}

/// Pointers into a validated VGEO section (all null when the file has none).
struct VgeoView {
    const VgeoRecord* record = nullptr;
    const double* weights = nullptr;  ///< 4 per weight
    const VgeoLeaf* leaves = nullptr;
    const VgeoSegment* segments = nullptr;
    std::uint32_t leaf_count = 0;
};

/// Validates a VGEO section of `size` bytes at `data` (8-byte aligned), which starts at file
/// offset `offset` (for messages): sizes and counts, reserved bytes, finite coordinates in
/// [0, 1] with x0 < x1, weight indices, finite bounded weights, leaf ranges inside the
/// segment array.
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
};

inline LocalSegment local_segment(const VgeoSegment& s) { return {s.x0, s.y0, s.x1, s.y1}; }

/// Integral over x in [a, b] of (clamp(y(x), c, d) - c), y linear from ya at a to yb at b:
/// the area of [a,b] x [c,d] lying above the line y(x) (y downwards). The interval is cut
/// where the line crosses c and d, so each piece is a trapezoid without cancellation.
inline double clamped_area(double a, double b, double ya, double yb, double c, double d) {
    if (!(b > a)) return 0.0;
    auto clamp = [&](double y) { return std::min(std::max(y, c), d) - c; };
    if ((ya <= c && yb <= c)) return 0.0;
    if (ya >= d && yb >= d) return (b - a) * (d - c);
    double t[4] = {0.0, 1.0, 1.0, 1.0};
    int n = 1;
    const double dy = yb - ya;
    if ((ya - c) * (yb - c) < 0) t[n++] = (c - ya) / dy;
    if ((ya - d) * (yb - d) < 0) t[n++] = (d - ya) / dy;
    if (n == 3 && t[2] < t[1]) std::swap(t[1], t[2]);
    t[n++] = 1.0;
    double area = 0.0;
    for (int k = 0; k + 1 < n; ++k) {
        const double t0 = std::min(std::max(t[k], 0.0), 1.0);
        const double t1 = std::min(std::max(t[k + 1], 0.0), 1.0);
        if (!(t1 > t0)) continue;
        // Inside one piece clamp(y) is linear; evaluate it at the piece's middle.
        const double tm = 0.5 * (t0 + t1);
        area += (t1 - t0) * clamp(ya + dy * tm);
    }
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
    return clamped_area(lo, hi, s.at(lo), s.at(hi), c, d);
}

/// The integral of the unit-weight field of one segment over the whole leaf [0,1]^2.
inline double segment_leaf_area(const LocalSegment& s) {
    return 0.5 * (s.x1 - s.x0) * (s.y0 + s.y1);
}

/// The unit-weight field of one segment at a point: 1 when the segment is below it.
inline bool segment_below(const LocalSegment& s, double x, double y) {
    return s.x0 <= x && x < s.x1 && s.at(x) > y;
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
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = i + 1 == n ? 0 : i + 1;
        double ax = xy[2 * i], ay = xy[2 * i + 1], bx = xy[2 * j], by = xy[2 * j + 1];
        double dir = 1.0;
        if (bx < ax) {
            std::swap(ax, bx);
            std::swap(ay, by);
            dir = -1.0;
        } else if (!(bx > ax)) {
            continue;  // vertical or degenerate: empty x-range
        }
        const double lo = std::max(ax, s.x0), hi = std::min(bx, s.x1);
        if (!(hi > lo)) continue;
        const LocalSegment e{ax, ay, bx, by};
        sum += dir * min_area(lo, hi, s.at(lo), s.at(hi), e.at(lo), e.at(hi));
    }
    return sum;
}

}  // namespace areal::format
