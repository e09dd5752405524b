// The article's cover of a pixel's footprint quad by axis-aligned fragments (Fig. 2,
// steps 1-8, eqs. 5-9): pure geometry, no texture.
//
// Pipeline (the integral itself is in quad_integral.cpp):
//   make_quad_geometry  reduce the corners by an exact integer (periodic / mirror wrap),
//                       put them in a canonical order, measure S_PP and P_PP, detect
//                       degenerate and self-intersecting (bow-tie) quads;
//   level_eq9           the level k of eq. (9), guarded;
//   make_cover_axis     per axis, what the cover's strips depend on at every level: the
//                       breakpoints (corners, a bow-tie's crossing) and, between them, the
//                       two sides that bound the quad's cross-section;
//   plan_cover          clamp k, compare the two fragment sets Gx / Gz (step 8) by their
//                       total area, refine k while eq. (5) exceeds delta, coarsen k while
//                       the next coarser level still meets it, honour the work bound; the
//                       areas come in closed form (cover_area_closed, O(breakpoints) per
//                       level, not a step per strip), no texture access, no allocation;
//   for_each_fragment   the fragments of the chosen set, one strip at a time (two line
//                       evaluations per strip, from the CoverAxis).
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
// grouping requires for principle 1 (the cover contains the quad). That sweep
// (cover_internal::sweep, cover_area) is the reference; what is built and measured
// (for_each_strip, cover_area_closed) is the same cover computed from the CoverAxis, which
// tests compare with the sweep strip by strip.
#pragma once

#include "wrap_axis.hpp"  // floor_exact, ceil_exact

#include <areal/areal.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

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

/// 2^k without a library call (std::ldexp is one on baseline x86-64): the bits of the power
/// of two, exact for k in [-1074, 1023]; outside, std::ldexp (0 or inf, as it gives).
inline double exp2i(int k) {
    std::uint64_t bits;
    if (k >= -1022 && k <= 1023) bits = std::uint64_t(k + 1023) << 52;
    else if (k >= -1074 && k < -1022) bits = std::uint64_t(1) << (k + 1074);  // subnormal
    else return std::ldexp(1.0, k);
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
}

/// x * 2^k, the value std::ldexp(x, k) gives: a product with an exact power of two rounds
/// once, as ldexp does (only when the result leaves the normal range).
inline double scale2(double x, int k) {
    return k >= -1074 && k <= 1023 ? x * exp2i(k) : std::ldexp(x, k);
}

/// The quad after reduction, in canonical order, with its measures.
struct QuadGeometry {
    /// Corners in the reduced plane (plane corner = corner + shift), canonical order: the
    /// lexicographically smallest of the 8 sequences (4 starting corners x 2 orientations)
    /// that describe the same quad. Results are therefore bit-identical for either
    /// orientation and any starting corner.
    Vec2 corner[4];
    Vec2 shift;            ///< exact integer translation taken off (0 for clamp/border)
    double area = 0;       ///< S_PP: area of the region (both lobes of a bow-tie)
    double perimeter = 0;  ///< P_PP
    double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  ///< bounding box (reduced)
    double max_abs = 0;       ///< largest |coordinate| of the reduced corners
    bool degenerate = false;  ///< zero area (to the rounding of the corners)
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

/// Total fragment area S_fr of the set at level k, by the sweep (one step per strip: the
/// sum of the areas for_each_fragment builds, in its order). Stops early and returns a value
/// > `give_up_above` as soon as the partial sum exceeds it. plan_cover uses the closed form
/// below instead; this is its reference.
double cover_area(const QuadGeometry& g, int k, StripAxis axis, double give_up_above);

/// The level-independent part of the closed-form cover area on one axis (see
/// cover_area_closed): the sides in sweep coordinates, the breakpoints (the corners' s and a
/// bow-tie's crossing, sorted, distinct) with the quad's cross-section [lo, hi] at each, and
/// for each interval between two breakpoints the lowest and highest side across it.
/// (No member initializers: make_cover_axis sets every entry it uses, and a quad builds two
/// of these, on its hot path.)
struct CoverAxis {
    double smin, smax;
    int breaks;                 ///< breakpoints (2..5); intervals = breaks - 1
    double bp[5];               ///< breakpoint s, increasing; bp[0] = smin, bp[breaks-1] = smax
    double bp_lo[5], bp_hi[5];  ///< cross-section at each breakpoint
    /// Interval j = (bp[j], bp[j+1]): the cross-section is [lo_t[j] + (s - bp[j]) lo_m[j],
    /// hi_t[j] + (s - bp[j]) hi_m[j]] (no side ends inside it, and sides do not cross inside
    /// it, so its ends are one side each); `empty` when no side spans it (cannot happen for a
    /// non-degenerate quad; kept safe).
    double lo_t[4], lo_m[4], hi_t[4], hi_m[4];
    bool empty[4];
};

/// Builds the CoverAxis of g on `axis`. g must not be degenerate.
CoverAxis make_cover_axis(const QuadGeometry& g, StripAxis axis);

/// S_fr of the set at level k in O(breakpoints), whatever the number of strips; equal to
/// cover_area(g, k, axis, HUGE_VAL) up to rounding (fragment_cover.cpp derives it).
double cover_area_closed(const CoverAxis& a, int k);

/// A lower bound on S_fr at level k, cheaper than cover_area_closed: `quad_area` (S_PP)
/// plus the excess of the strips that touch no breakpoint, c (|m_hi| + |m_lo|) h^2 / 2 per
/// interval. (The fragments hold the quad; the strips at breakpoints add an excess >= 0.)
double cover_area_lower_bound(const CoverAxis& a, int k, double quad_area);

namespace cover_internal {
struct AxisGrid;
/// cover_area_closed and cover_area_lower_bound on a grid made once (make_grid).
double closed_area(const CoverAxis& a, const AxisGrid& grid);
double lower_bound(const CoverAxis& a, const AxisGrid& grid, double quad_area);
}  // namespace cover_internal

/// The balanced cover's excess |E| (CoverShape) at level k, from the bounding cover's area
/// S_fr and lower bound L (cover_area_lower_bound): the clean strips' bounding excess is
/// L - S_PP (c h^2 (|m_hi| + |m_lo|) / 2 per run), of which a quarter stays excess when the
/// strips are balanced; the rest of S_fr - S_PP (corner strips, a concave quad's gap) is
/// kept. So |E| = (S_fr - S_PP) - 3/4 (L - S_PP), and the balanced cover's own area is
/// S_fr - (L - S_PP).
inline double balanced_excess(double cover_area, double lower_bound, double quad_area) {
    return std::max(0.0, (cover_area - quad_area) - 0.75 * (lower_bound - quad_area));
}

/// Which rectangle a strip's fragment is.
///  - bounding: the article's (steps 6-7): the bounding rectangle of the quad inside the
///    strip, so the cover holds the quad and eq. (5) bounds the colour error.
///  - balanced: ours (issue 10's "fragments whose excess and deficit cancel"). A clean strip
///    (no corner in it: the cross-section's ends are two lines, see for_each_strip) gets the
///    rectangle of the cross-section at the strip's middle, whose area is the strip's exact
///    area (a trapezoid's). Each side then cuts two triangles of h^2 |m| / 8, one the
///    rectangle holds outside the quad (excess E), one of the quad outside it (deficit D),
///    against h^2 |m| / 2 of excess for the bounding rectangle: at the same strip width the
///    error bound is a quarter, so delta is met about two levels coarser, with a quarter of
///    the fragments. Strips at a corner keep the bounding rectangle. The colour error: with
///    the cover C = Q + E - D, c_C - c_Q = (|E| (m_E - c_Q) - |D| (m_D - c_Q)) / |C|, at
///    most max(|E|, |D|) x range / |C| <= |E| x range / S_PP (|E| >= |D|: E also holds the
///    corner strips' excess and a concave quad's gap; |C| >= S_PP). plan_cover bounds
///    |E| / S_PP by delta, so the guarantee is eq. (5)'s: each channel within delta x range.
enum class CoverShape { bounding, balanced };

/// What plan_cover decided.
struct CoverPlan {
    bool build = false;        ///< a cover is to be built (false: use the exact integral)
    bool capped = false;       ///< k stopped at the cap (or the work bound) before eq. (5) <= delta
    bool over_budget = false;  ///< no set within max_fragments at the level eq. (5) needs
    bool stalled = false;      ///< refinement stopped converging (see plan_cover): no cover
    int level_eq9 = 0;
    int level = 0;
    StripAxis axis = StripAxis::columns;
    CoverShape shape = CoverShape::bounding;
    double strips = 0;      ///< fragments in the chosen set
    double cover_area = 0;  ///< S_fr (of the fragments `shape` builds)
    /// The colour error bound relative to the value range: eq. (5), (S_fr - S_PP) / S_PP,
    /// for bounding fragments; |E| / S_PP for balanced ones (CoverShape).
    double area_error = 0;
    std::uint32_t refinements = 0;
    std::uint32_t coarsenings = 0;  ///< levels coarser than the clamped eq. (9) level (plan_cover)
};

/// At most this many levels coarser than eq. (9)'s (clamped) level are tried (plan_cover):
/// bounding fragments usually meet delta one level coarser, balanced ones three.
inline constexpr int MAX_COARSENINGS = 4;
inline constexpr int MAX_COARSENINGS_BALANCED = 6;

/// Refinements after which a cover whose error has not fallen below STALL_RATIO of what it
/// was is taken as stalled (plan_cover).
inline constexpr int STALL_REFINEMENTS = 3;
inline constexpr double STALL_RATIO = 0.6;
inline constexpr double STALL_MIN_STRIPS = 8;

/// Steps 2 and 8 with eq. (5) checked: k from eq. (9) clamped into [level_floor, cap]; at each
/// level the sets within max_fragments are measured in closed form (cover_area_closed; if
/// the first one's area equals S_PP to the rounding, no set can be smaller and the other is
/// not measured) and the smaller total area wins (ties: columns); while its error exceeds
/// delta and k < cap, k+1. When eq. (9)'s level meets delta at once, k-1 while that level
/// still meets it (at most MAX_COARSENINGS levels, not below level_floor): our design beyond
/// the article, since eq. (8) overestimates the error (see fragment_cover.cpp). When no set
/// is within max_fragments, build = false and over_budget = true; when the error stops
/// shrinking with k, build = false and stalled = true (the caller takes the exact integral
/// either way). `g` must not be degenerate.
/// With CoverShape::balanced the error is |E| / S_PP (CoverShape) and the set with the
/// smaller error wins step 8.
CoverPlan plan_cover(const QuadGeometry& g, double delta, int cap, double max_fragments,
                     CoverShape shape = CoverShape::bounding);

/// plan_cover with the two CoverAxis (columns, rows) built by the caller, who keeps them to
/// build the chosen set (for_each_fragment's CoverAxis overload).
CoverPlan plan_cover(const QuadGeometry& g, const CoverAxis axes[2], double delta, int cap,
                     double max_fragments, CoverShape shape = CoverShape::bounding);

/// The finest level <= `from` whose smaller set has at most max_fragments strips, with that
/// set measured (used when the exact fallback is beyond its own work bound). capped = true.
CoverPlan plan_affordable_cover(const QuadGeometry& g, int from, double max_fragments,
                                CoverShape shape = CoverShape::bounding);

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
    *i0 = floor_exact(scale2(lo, k));
    *i1 = ceil_exact(scale2(hi, k)) - 1.0;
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
    const double h = exp2i(-k);  // i * h is exact: h is a power of two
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

/// Level k's strips seen from a CoverAxis: each breakpoint's floor and ceiling in strip
/// units, the strips meeting the extent (as strip_range), and the "special" strips, those
/// that touch a breakpoint (ceil(x) - 1 and floor(x) for each: one strip when x is inside
/// it, the two sharing the line when x is on one), increasing. Every other strip is "clean":
/// strictly inside one interval, where the cross-section's ends are two lines.
struct AxisGrid {
    double h;       ///< strip width 2^-k (a power of two: i * h is exact)
    double i0, i1;  ///< first and last strip
    double fl[5], ce[5];
    int specials;
    double special[10];
};

inline void make_grid(const CoverAxis& a, int k, AxisGrid* grid) {
    grid->h = exp2i(-k);
    for (int m = 0; m < a.breaks; ++m) {
        const double x = scale2(a.bp[m], k);
        grid->fl[m] = floor_exact(x);
        grid->ce[m] = grid->fl[m] + (x > grid->fl[m] ? 1.0 : 0.0);  // ceil, from the floor
    }
    grid->i0 = grid->fl[0];
    grid->i1 = std::max(grid->i0, grid->ce[a.breaks - 1] - 1.0);
    grid->specials = 0;
    double prev = -HUGE_VAL;
    for (int m = 0; m < a.breaks; ++m)
        for (int pass = 0; pass < 2; ++pass) {
            const double i = pass == 0 ? grid->ce[m] - 1.0 : grid->fl[m];
            if (!(i > prev) || i < grid->i0 || i > grid->i1) continue;
            prev = i;
            grid->special[grid->specials++] = i;
        }
}

/// The fragment's extent across a special strip [sa, sb] (clipped to the extent): the
/// cross-section's extremes over it are at the breakpoints it holds (their own sections,
/// which include vertical sides and sides ending there) and at its ends where these are
/// not breakpoints (the interval's two sides): HI and LO are piecewise linear. *q0 is the
/// first breakpoint not left of the previous special strip (it only advances).
inline void special_extent(const CoverAxis& a, double sa, double sb, int* q0, double* lo,
                           double* hi) {
    while (*q0 < a.breaks - 1 && a.bp[*q0] < sa) ++*q0;  // stops at a breakpoint in [sa, sb]
    int q = *q0;
    double l = HUGE_VAL, u = -HUGE_VAL;
    if (a.bp[q] > sa && q > 0 && !a.empty[q - 1]) {  // sa inside interval q - 1
        const double ds = sa - a.bp[q - 1];
        l = a.lo_t[q - 1] + ds * a.lo_m[q - 1];
        u = a.hi_t[q - 1] + ds * a.hi_m[q - 1];
    }
    for (; q < a.breaks && a.bp[q] <= sb; ++q)
        l = std::min(l, a.bp_lo[q]), u = std::max(u, a.bp_hi[q]);
    if (q > 0 && a.bp[q - 1] < sb && q - 1 < a.breaks - 1 &&
        !a.empty[q - 1]) {  // sb inside interval q - 1
        const double ds = sb - a.bp[q - 1];
        l = std::min(l, a.lo_t[q - 1] + ds * a.lo_m[q - 1]);
        u = std::max(u, a.hi_t[q - 1] + ds * a.hi_m[q - 1]);
    }
    *lo = l;
    *hi = u;
}

}  // namespace cover_internal

/// The strips of level k in order from a CoverAxis, as cover_internal::sweep gives them
/// (f(a, b, lo, hi), strips of zero extent skipped, f returns false to stop), up to
/// rounding: a clean strip's extent is the min and max of its interval's two lines at its
/// ends (HI and LO are linear there, so their extremes over it are at its ends), a special
/// strip's comes from special_extent. Cost: O(1) per strip and O(breakpoints) per level,
/// where the sweep clips four sides per strip.
template <class F>
void for_each_strip(const CoverAxis& a, int k, F&& f, bool balanced = false) {
    if (!(a.smax > a.smin) || a.breaks < 2) return;
    cover_internal::AxisGrid grid;
    cover_internal::make_grid(a, k, &grid);
    const double h = grid.h;
    int ps = 0, j = 0, q0 = 0;
    for (double i = grid.i0; i <= grid.i1; i += 1.0) {
        double sa, sb, lo, hi;
        if (ps < grid.specials && grid.special[ps] == i) {
            ++ps;
            sa = std::max(a.smin, i * h);
            sb = std::min(a.smax, (i + 1.0) * h);
            cover_internal::special_extent(a, sa, sb, &q0, &lo, &hi);
        } else {
            sa = i * h;
            sb = sa + h;
            while (j + 2 < a.breaks && a.bp[j + 1] <= sa) ++j;  // bp[j] < sa < sb < bp[j+1]
            if (a.empty[j]) continue;
            const double da = sa - a.bp[j], db = sb - a.bp[j];
            if (balanced) {  // the cross-section at the middle (CoverShape::balanced)
                const double dm = da + 0.5 * h;
                lo = a.lo_t[j] + dm * a.lo_m[j];
                hi = a.hi_t[j] + dm * a.hi_m[j];
            } else {
                lo = std::min(a.lo_t[j] + da * a.lo_m[j], a.lo_t[j] + db * a.lo_m[j]);
                hi = std::max(a.hi_t[j] + da * a.hi_m[j], a.hi_t[j] + db * a.hi_m[j]);
            }
        }
        if (!(hi > lo)) continue;
        if (!f(sa, sb, lo, hi)) return;
    }
}

/// Calls f(x0, y0, x1, y1) for each fragment of the set at level k, in strip order, with
/// positive area: the bounding rectangle of (quad n strip). Coordinates are reduced (add
/// g.shift for the plane). No allocation. The CoverAxis overload saves building it again.
template <class F>
void for_each_fragment(const CoverAxis& a, int k, StripAxis axis, F&& f,
                       CoverShape shape = CoverShape::bounding) {
    const bool cols = axis == StripAxis::columns;
    for_each_strip(
        a, k,
        [&](double s0, double s1, double lo, double hi) {
            if (cols) f(s0, lo, s1, hi);
            else f(lo, s0, hi, s1);
            return true;
        },
        shape == CoverShape::balanced);
}

template <class F>
void for_each_fragment(const QuadGeometry& g, int k, StripAxis axis, F&& f,
                       CoverShape shape = CoverShape::bounding) {
    for_each_fragment(make_cover_axis(g, axis), k, axis, f, shape);
}

}  // namespace areal::detail
