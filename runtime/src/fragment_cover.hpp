// The article's cover of a pixel's footprint quad by axis-aligned fragments (Fig. 2,
// steps 1-8, eqs. 5-9): pure geometry, no texture.
//
// Pipeline (the integral itself is in quad_integral.cpp):
//   make_quad_geometry  reduce the corners by an exact integer (periodic / mirror wrap),
//                       put them in a canonical order, measure S_PP and P_PP, detect
//                       degenerate and self-intersecting (bow-tie) quads;
//   level_eq9           the level k of eq. (9), guarded;
//   plan_cover          clamp k, compare the two fragment sets Gx / Gz (step 8) by their
//                       total area, refine k while eq. (5) exceeds delta, honour the work
//                       bound; no texture access, no allocation;
//   for_each_fragment   the fragments of the chosen set, one strip at a time.
//
// Steps 3-7 as a sweep (our design, equivalent to the article's sort-and-group): the
// article intersects the quad's sides with the level-k grid lines, puts the crossings and
// the corners into lists Lx / Lz, sorts them, groups them by strip index and takes each
// group's bounding rectangle. The group of strip i is exactly {corners inside the strip} u
// {crossings of the sides with the strip's two bounding lines}: the endpoints of the parts
// of the sides inside the (closed) strip. So we visit the strips in order (the sort) and, for
// each, clip the four sides to the strip (the grouping) and take the extent of the clipped
// endpoints (the bounding rectangle): O(1) memory per strip, nothing sorted or stored. A
// crossing on a line shared by two strips, and a corner exactly on a grid line, is an
// endpoint of both strips' clipped sides, so it belongs to both groups, as the article's
// grouping requires for principle 1 (the cover contains the quad).
#pragma once

#include <areal/areal.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace areal::detail {

/// Levels eq. (9) can ask for are clamped into [-LEVEL_LIMIT, LEVEL_LIMIT] before anything
/// else (a guard against S -> 0 and P/S -> inf; no double has a meaningful grid finer or
/// coarser than this).
inline constexpr int LEVEL_LIMIT = 2100;

/// How far above the tree depth the automatic cap lets k go (QuadOptions::max_level = -1).
inline constexpr int AUTO_LEVELS_BELOW_LEAVES = 24;

/// Bits of headroom kept between a level-k strip width and the ulp of the quad's (reduced)
/// coordinates: 2^-k >= 2^12 ulp, so strip boundaries and crossings are far from rounding.
inline constexpr int ULP_GUARD_BITS = 12;

/// The quad after reduction, in canonical order, with its measures.
struct QuadGeometry {
    /// Corners in the reduced plane (plane corner = corner + shift), canonical order: the
    /// lexicographically smallest of the 8 sequences (4 starting corners x 2 orientations)
    /// that describe the same quad. Results are therefore bit-identical for either
    /// orientation and any starting corner.
    Vec2 corner[4];
    Vec2 shift;                 ///< exact integer translation taken off (0 for clamp/border)
    double area = 0;            ///< S_PP: area of the region (both lobes of a bow-tie)
    double perimeter = 0;       ///< P_PP
    double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  ///< bounding box (reduced)
    double max_abs = 0;         ///< largest |coordinate| of the reduced corners
    bool degenerate = false;    ///< zero area (to the rounding of the corners)
    bool self_intersecting = false;
    /// The region as simple polygons: the quad itself, or the two triangles of a bow-tie
    /// (split at the crossing of its sides).
    int polygon_count = 0;
    int polygon_size[2] = {0, 0};
    Vec2 polygon[2][4];
};

/// Reduces, canonicalises and measures a quad. `reduce_u` / `reduce_v`: subtract
/// floor(min x) per axis (periodic wrap), `mirror_u` / `mirror_v`: subtract the even integer
/// 2*floor(min x / 2) (mirror wrap, period 2). x - n for an integer n near x is exact
/// (Sterbenz), so 1e7 + f and f give bit-identical reduced corners. Corners must be finite.
QuadGeometry make_quad_geometry(const Vec2 corners[4], Wrap wrap_u, Wrap wrap_v);

/// Eq. (9): k = ceil(log2(P / (delta * S)) - 1), the smallest level whose estimated error
/// (eq. 8) is within delta. Guarded: S -> 0, P/S -> inf, NaN give +LEVEL_LIMIT (the finest
/// level, to be clamped by the caller); P/S -> 0 gives -LEVEL_LIMIT. Always in
/// [-LEVEL_LIMIT, LEVEL_LIMIT].
int level_eq9(double perimeter, double area, double delta);

/// The automatic (max_level < 0) or given cap on k, further limited so that 2^-k stays
/// 2^ULP_GUARD_BITS ulps of the quad's largest reduced coordinate.
int level_cap(const QuadGeometry& g, int tree_depth, int max_level);

/// The coarsest level worth building: one strip already spans the quad's whole extent.
int level_floor(const QuadGeometry& g);

enum class StripAxis { columns, rows };

/// Strips of level k that meet the quad's extent on `axis` (as a double: no overflow).
double strip_count(const QuadGeometry& g, int k, StripAxis axis);

/// Total fragment area S_fr of the set at level k. Stops early and returns a value >
/// `give_up_above` as soon as the partial sum exceeds it (the set can no longer win step 8).
double cover_area(const QuadGeometry& g, int k, StripAxis axis, double give_up_above);

/// What plan_cover decided.
struct CoverPlan {
    bool build = false;         ///< a cover is to be built (false: use the exact integral)
    bool capped = false;        ///< k stopped at the cap (or the work bound) before eq. (5) <= delta
    bool over_budget = false;   ///< no set within max_fragments at the level eq. (5) needs
    bool stalled = false;       ///< refinement stopped converging (see plan_cover): no cover
    int level_eq9 = 0;
    int level = 0;
    StripAxis axis = StripAxis::columns;
    double strips = 0;          ///< fragments in the chosen set
    double cover_area = 0;      ///< S_fr
    double area_error = 0;      ///< eq. (5)
    std::uint32_t refinements = 0;
};

/// Refinements after which a cover whose error has not fallen below STALL_RATIO of what it
/// was is taken as stalled (plan_cover).
inline constexpr int STALL_REFINEMENTS = 3;
inline constexpr double STALL_RATIO = 0.6;
inline constexpr double STALL_MIN_STRIPS = 8;

/// Steps 2 and 8 with eq. (5) checked: k from eq. (9) clamped into [level_floor, cap]; at each
/// level the sets within max_fragments are measured (the one with fewer strips first; the
/// other is abandoned once it cannot be smaller; if the first one's area equals S_PP to the
/// rounding, no set can be smaller and the other is not measured) and the smaller total
/// area wins (ties: columns); while its error exceeds delta and k < cap, k+1. When no set is
/// within max_fragments, build = false and over_budget = true; when the error stops
/// shrinking with k, build = false and stalled = true (the caller takes the exact integral
/// either way). `g` must not be degenerate.
CoverPlan plan_cover(const QuadGeometry& g, double delta, int cap, double max_fragments);

/// The finest level <= `from` whose smaller set has at most max_fragments strips, with that
/// set measured (used when the exact fallback is beyond its own work bound). capped = true.
CoverPlan plan_affordable_cover(const QuadGeometry& g, int from, double max_fragments);

namespace cover_internal {

/// A side in sweep coordinates: s along the strip axis, t across; s0 <= s1. `slope` is
/// dt/ds (0 for a side across the strips, s0 == s1).
struct Side {
    double s0, t0, s1, t1, slope;
};

/// The four sides of g in sweep coordinates (columns: s = x; rows: s = y), oriented by s.
inline void sweep_sides(const QuadGeometry& g, StripAxis axis, Side out[4]) {
    for (int e = 0; e < 4; ++e) {
        const Vec2& p = g.corner[e];
        const Vec2& q = g.corner[(e + 1) % 4];
        double ps = p.x, pt = p.y, qs = q.x, qt = q.y;
        if (axis == StripAxis::rows) {
            ps = p.y, pt = p.x, qs = q.y, qt = q.x;
        }
        // Orient by s (then t) so a side is the same whichever way the quad runs.
        if (qs < ps || (qs == ps && qt < pt)) {
            std::swap(ps, qs);
            std::swap(pt, qt);
        }
        out[e] = {ps, pt, qs, qt, qs > ps ? (qt - pt) / (qs - ps) : 0.0};
    }
}

/// t on a side at s (s0 <= s <= s1): the endpoints exactly, else interpolated and kept
/// inside the side's t-range (rounding never takes a crossing outside its side).
inline double side_t(const Side& d, double s) {
    if (s <= d.s0) return d.t0;
    if (s >= d.s1) return d.t1;
    const double t = d.t0 + (s - d.s0) * d.slope;
    return std::clamp(t, std::min(d.t0, d.t1), std::max(d.t0, d.t1));
}

/// Strip index range [i0, i1] at level k over [lo, hi] (hi > lo): strips whose interior
/// meets the extent. A strip that only touches the extent at one end has zero width and is
/// left out (it covers nothing the neighbouring strip does not).
inline void strip_range(double lo, double hi, int k, double* i0, double* i1) {
    *i0 = std::floor(std::ldexp(lo, k));
    *i1 = std::ceil(std::ldexp(hi, k)) - 1.0;
    if (*i1 < *i0) *i1 = *i0;
}

/// The strips of level k in order, as (a, b, lo, hi): strip s in [a, b] (clipped to the
/// quad's extent) and the extent across it, [lo, hi], of the quad inside the closed strip:
/// the article's group of strip i (the corners inside it and the crossings with its two
/// lines) is exactly the set of the ends of the sides clipped to the strip, t(max(a, s0))
/// and t(min(b, s1)); side_t's clamping to the side's ends gives both at once. The t of each
/// side on a line is computed once and serves both strips that share the line. f returns
/// false to stop. Strips of zero width or zero extent are skipped.
template <class F>
void sweep(const QuadGeometry& g, int k, StripAxis axis, F&& f) {
    Side sides[4];
    sweep_sides(g, axis, sides);
    const bool cols = axis == StripAxis::columns;
    const double smin = cols ? g.x_min : g.y_min, smax = cols ? g.x_max : g.y_max;
    if (!(smax > smin)) return;
    double i0, i1;
    strip_range(smin, smax, k, &i0, &i1);
    const double h = std::ldexp(1.0, -k);  // i * h is exact: h is a power of two
    double a = smin;
    double ta[4];
    for (int e = 0; e < 4; ++e) ta[e] = side_t(sides[e], a);
    for (double i = i0; i <= i1; i += 1.0) {
        // The strip's lines i * 2^-k are exact; the strip is clipped to the quad's extent.
        const double b = std::min(smax, (i + 1.0) * h);
        if (!(b > a)) continue;
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (int e = 0; e < 4; ++e) {
            const Side& d = sides[e];
            const double tb = side_t(d, b);
            if (d.s1 >= a && d.s0 <= b) {  // the side reaches the closed strip
                lo = std::min(lo, std::min(ta[e], tb));
                hi = std::max(hi, std::max(ta[e], tb));
            }
            ta[e] = tb;
        }
        const double a_strip = a;
        a = b;
        if (!(hi > lo)) continue;
        if (!f(a_strip, b, lo, hi)) return;
    }
}

}  // namespace cover_internal

/// Calls f(x0, y0, x1, y1) for each fragment of the set at level k, in strip order, with
/// positive area: the bounding rectangle of (quad n strip). Coordinates are reduced (add
/// g.shift for the plane). No allocation.
template <class F>
void for_each_fragment(const QuadGeometry& g, int k, StripAxis axis, F&& f) {
    const bool cols = axis == StripAxis::columns;
    cover_internal::sweep(g, k, axis, [&](double a, double b, double lo, double hi) {
        if (cols) f(a, lo, b, hi);
        else f(lo, a, hi, b);
        return true;
    });
}

}  // namespace areal::detail
