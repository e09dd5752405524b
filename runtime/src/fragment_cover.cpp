// The article's fragment cover (Fig. 2; steps 1-8, eqs. 5-9). See fragment_cover.hpp for
// the sweep that implements steps 3-7 and why it is the article's sort-and-group.
#include "fragment_cover.hpp"

#include <cfloat>

namespace areal::detail {

namespace {

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

/// Orientation of r against the line p -> q (sign of the cross product), relative to p so
/// that far-from-origin inputs keep their precision.
double orient(const Vec2& p, const Vec2& q, const Vec2& r) {
    return cross(q.x - p.x, q.y - p.y, r.x - p.x, r.y - p.y);
}

/// Segments p1-p2 and p3-p4 cross at a single point interior to both (a proper crossing:
/// a touch at an endpoint or a collinear overlap is not a bow-tie, it is a quad with a
/// zero-width spike, which the shoelace formula measures correctly).
bool proper_crossing(const Vec2& p1, const Vec2& p2, const Vec2& p3, const Vec2& p4) {
    const double d1 = orient(p3, p4, p1), d2 = orient(p3, p4, p2);
    const double d3 = orient(p1, p2, p3), d4 = orient(p1, p2, p4);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

Vec2 crossing_point(const Vec2& p1, const Vec2& p2, const Vec2& p3, const Vec2& p4) {
    const double rx = p2.x - p1.x, ry = p2.y - p1.y, sx = p4.x - p3.x, sy = p4.y - p3.y;
    const double t = cross(p3.x - p1.x, p3.y - p1.y, sx, sy) / cross(rx, ry, sx, sy);
    const double tc = std::clamp(t, 0.0, 1.0);  // a proper crossing has t in (0,1)
    return {p1.x + tc * rx, p1.y + tc * ry};
}

double triangle_area(const Vec2& a, const Vec2& b, const Vec2& c) {
    return 0.5 * std::fabs(orient(a, b, c));
}

bool lex_less(const Vec2 a[4], const Vec2 b[4]) {
    for (int m = 0; m < 4; ++m) {
        if (a[m].x != b[m].x) return a[m].x < b[m].x;
        if (a[m].y != b[m].y) return a[m].y < b[m].y;
    }
    return false;
}

double axis_shift(double min_coordinate, Wrap wrap) {
    // Periodic: the integer part of the smallest coordinate; mirror: the even integer below
    // it (period 2). Clamp and border are not translation invariant: no shift.
    switch (wrap) {
        case Wrap::periodic: return std::floor(min_coordinate);
        case Wrap::mirror: return 2.0 * std::floor(min_coordinate * 0.5);
        case Wrap::clamp:
        case Wrap::border: break;
    }
    return 0.0;
}

}  // namespace

QuadGeometry make_quad_geometry(const Vec2 corners[4], Wrap wrap_u, Wrap wrap_v) {
    QuadGeometry g;
    // Reduction (our design; the article works in one tile's normalised coordinates, Fig. 2d):
    // the shift depends on the smallest corner, not the first, so that it is the same for
    // every order of the same corners.
    double mx = corners[0].x, my = corners[0].y;
    for (int i = 1; i < 4; ++i) {
        mx = std::min(mx, corners[i].x);
        my = std::min(my, corners[i].y);
    }
    g.shift = {axis_shift(mx, wrap_u), axis_shift(my, wrap_v)};
    Vec2 c[4];
    for (int i = 0; i < 4; ++i) c[i] = {corners[i].x - g.shift.x, corners[i].y - g.shift.y};

    // Canonical order: the smallest of the 8 cyclic sequences (both orientations).
    Vec2 best[4];
    bool have = false;
    for (int start = 0; start < 4; ++start)
        for (int dir = -1; dir <= 1; dir += 2) {
            Vec2 seq[4];
            for (int m = 0; m < 4; ++m) seq[m] = c[((start + dir * m) % 4 + 4) % 4];
            if (!have || lex_less(seq, best)) {
                std::copy(seq, seq + 4, best);
                have = true;
            }
        }
    std::copy(best, best + 4, g.corner);
    const Vec2* p = g.corner;

    g.x_min = g.x_max = p[0].x;
    g.y_min = g.y_max = p[0].y;
    for (int i = 0; i < 4; ++i) {
        g.x_min = std::min(g.x_min, p[i].x);
        g.x_max = std::max(g.x_max, p[i].x);
        g.y_min = std::min(g.y_min, p[i].y);
        g.y_max = std::max(g.y_max, p[i].y);
        g.max_abs = std::max(g.max_abs, std::max(std::fabs(p[i].x), std::fabs(p[i].y)));
        g.perimeter += std::hypot(p[(i + 1) % 4].x - p[i].x, p[(i + 1) % 4].y - p[i].y);
    }

    // S_PP. A bow-tie (opposite sides cross) is split at the crossing X into its two lobes,
    // each a triangle; the region is their union (they meet only at X), so S_PP is the sum
    // of the lobes' areas, not the shoelace (which would give their difference).
    if (proper_crossing(p[0], p[1], p[2], p[3])) {
        const Vec2 x = crossing_point(p[0], p[1], p[2], p[3]);
        g.self_intersecting = true;
        g.polygon_count = 2;
        g.polygon_size[0] = g.polygon_size[1] = 3;
        g.polygon[0][0] = x, g.polygon[0][1] = p[1], g.polygon[0][2] = p[2];
        g.polygon[1][0] = x, g.polygon[1][1] = p[3], g.polygon[1][2] = p[0];
    } else if (proper_crossing(p[1], p[2], p[3], p[0])) {
        const Vec2 x = crossing_point(p[1], p[2], p[3], p[0]);
        g.self_intersecting = true;
        g.polygon_count = 2;
        g.polygon_size[0] = g.polygon_size[1] = 3;
        g.polygon[0][0] = x, g.polygon[0][1] = p[2], g.polygon[0][2] = p[3];
        g.polygon[1][0] = x, g.polygon[1][1] = p[0], g.polygon[1][2] = p[1];
    } else {
        // Simple (convex or concave, either orientation): |shoelace|, relative to p[0].
        g.polygon_count = 1;
        g.polygon_size[0] = 4;
        std::copy(p, p + 4, g.polygon[0]);
    }
    if (g.self_intersecting) {
        g.area = triangle_area(g.polygon[0][0], g.polygon[0][1], g.polygon[0][2]) +
                 triangle_area(g.polygon[1][0], g.polygon[1][1], g.polygon[1][2]);
    } else {
        g.area = 0.5 * std::fabs(orient(p[0], p[1], p[2]) + orient(p[0], p[2], p[3]));
    }

    // Zero area: all corners equal, collinear corners, a sliver folded onto itself. The
    // shoelace of collinear corners is not exactly 0 in floating point; an area below its
    // rounding noise (16 eps E^2, E the larger extent) is taken as zero (our threshold: an
    // anisotropy beyond ~10^14 has no meaningful area in double precision).
    const double extent = std::max(g.x_max - g.x_min, g.y_max - g.y_min);
    g.degenerate = !(extent > 0) || !(g.area > 16.0 * DBL_EPSILON * extent * extent);
    if (g.degenerate) g.area = 0;
    return g;
}

int level_eq9(double perimeter, double area, double delta) {
    // Eq. (9), guarded: the ratio may overflow (S -> 0), be NaN, or underflow.
    const double ratio = perimeter / (delta * area);
    if (std::isnan(ratio) || !(ratio < HUGE_VAL)) return LEVEL_LIMIT;
    if (!(ratio > 0)) return -LEVEL_LIMIT;
    const double k = std::ceil(std::log2(ratio) - 1.0);
    if (!(k < double(LEVEL_LIMIT))) return LEVEL_LIMIT;
    if (!(k > double(-LEVEL_LIMIT))) return -LEVEL_LIMIT;
    return int(k);
}

int level_cap(const QuadGeometry& g, int tree_depth, int max_level) {
    // The issue asks for [0, depth]; but a magnified quad (inside one texel, so inside one
    // leaf) could then never meet eq. (5) <= delta, which it also asks for. The grid lines of
    // levels below the leaves subdivide the leaves virtually (the fragments are still
    // integrated exactly by the leaf's payload), so k may go past the tree depth: by default
    // up to depth + 24, and never so far that 2^-k nears the ulp of the quad's coordinates.
    int cap = max_level >= 0 ? max_level : tree_depth + AUTO_LEVELS_BELOW_LEAVES;
    const int e = std::ilogb(std::max(g.max_abs, 1.0));
    cap = std::min(cap, 52 - ULP_GUARD_BITS - e);
    return std::clamp(cap, -LEVEL_LIMIT, LEVEL_LIMIT);
}

int level_floor(const QuadGeometry& g) {
    // Levels below 0 (squares of 2^-k tiles) are ours too: eq. (9) asks for them when the
    // quad spans many tiles, and clamping at 0 would cost a fragment per tile column; with
    // them the number of fragments at a fixed delta does not grow with the quad's size.
    // Nothing is gained below the level where one strip spans the whole extent.
    const double extent = std::max(g.x_max - g.x_min, g.y_max - g.y_min);
    if (!(extent > 0)) return 0;
    return std::clamp(-(std::ilogb(extent) + 2), -LEVEL_LIMIT, LEVEL_LIMIT);
}

double strip_count(const QuadGeometry& g, int k, StripAxis axis) {
    const bool cols = axis == StripAxis::columns;
    const double lo = cols ? g.x_min : g.y_min, hi = cols ? g.x_max : g.y_max;
    if (!(hi > lo)) return 0;
    double i0, i1;
    cover_internal::strip_range(lo, hi, k, &i0, &i1);
    return i1 - i0 + 1.0;
}

double cover_area(const QuadGeometry& g, int k, StripAxis axis, double give_up_above) {
    // The same strips as for_each_fragment, summed in the same order (so the cover
    // integrated later has exactly this area), with an early exit.
    double sum = 0;
    cover_internal::sweep(g, k, axis, [&](double a, double b, double lo, double hi) {
        sum += (b - a) * (hi - lo);
        return !(sum > give_up_above);
    });
    return sum;
}

namespace {

/// Measures the sets at level k that fit the budget and keeps the smaller (step 8).
/// Returns false when neither fits.
bool choose_set(const QuadGeometry& g, int k, double max_fragments, CoverPlan* plan) {
    const double n_cols = strip_count(g, k, StripAxis::columns);
    const double n_rows = strip_count(g, k, StripAxis::rows);
    const bool fit_cols = n_cols <= max_fragments, fit_rows = n_rows <= max_fragments;
    if (!fit_cols && !fit_rows) return false;
    // The set with fewer strips is measured first; it is the cheaper sweep, and its area
    // bounds the other's sweep, which stops as soon as it cannot be smaller.
    StripAxis first = StripAxis::columns, second = StripAxis::rows;
    bool second_fits = fit_rows;
    if (!fit_cols || (fit_rows && n_rows < n_cols)) {
        first = StripAxis::rows;
        second = StripAxis::columns;
        second_fits = fit_cols;
    }
    const double a_first = cover_area(g, k, first, HUGE_VAL);
    plan->axis = first;
    plan->cover_area = a_first;
    plan->strips = first == StripAxis::columns ? n_cols : n_rows;
    // No cover is smaller than the quad: a first set whose area equals S_PP to the rounding
    // (an axis-aligned rectangle, say) cannot be beaten, so the second is not measured.
    if (second_fits && a_first > g.area * (1.0 + 1e-12)) {
        const double a_second = cover_area(g, k, second, a_first);
        // Ties go to columns (Gx), whichever was measured first.
        if (a_second < a_first || (a_second == a_first && second == StripAxis::columns)) {
            plan->axis = second;
            plan->cover_area = a_second;
            plan->strips = second == StripAxis::columns ? n_cols : n_rows;
        }
    }
    plan->level = k;
    // Eq. (5). A cover contains the quad, so the error is >= 0 up to rounding.
    plan->area_error = std::max(0.0, (plan->cover_area - g.area) / g.area);
    return true;
}

}  // namespace

CoverPlan plan_cover(const QuadGeometry& g, double delta, int cap, double max_fragments) {
    CoverPlan plan;
    plan.level_eq9 = level_eq9(g.perimeter, g.area, delta);
    int k = std::min(std::max(plan.level_eq9, level_floor(g)), cap);
    // Errors of the last levels, newest last, and each level's smaller strip count.
    double history[STALL_REFINEMENTS + 1], strips[STALL_REFINEMENTS + 1];
    int have = 0;
    for (;;) {
        plan.level = k;
        if (!choose_set(g, k, max_fragments, &plan)) {
            // The work bound: the set eq. (5) needs would exceed max_fragments.
            plan.build = false;
            plan.over_budget = true;
            return plan;
        }
        plan.build = true;
        if (plan.area_error <= delta) return plan;
        if (k >= cap) {
            plan.capped = true;
            return plan;
        }
        // A cover that stopped converging (our guard; the article assumes eq. (8) holds):
        // a strip that meets a concave quad twice has a bounding rectangle spanning the gap
        // between the two parts at every level, so its error tends to the gap's area, not 0.
        // Eq. (8) makes the error proportional to l(k); when STALL_REFINEMENTS levels (8x
        // narrower strips) have not brought it below STALL_RATIO of what it was, no level
        // will meet delta within any work bound: the exact integral is taken instead.
        // Measured over 20000 random convex quads, anisotropy up to 1:100: from a level with
        // >= 8 strips in each set, 3 levels shrink the error to at most 0.47 of what it was
        // (from coarser levels, with 1 or 2 strips, it may not shrink at all, hence the
        // minimum); a stalled concave quad keeps >= 0.7.
        if (have == STALL_REFINEMENTS + 1) {
            for (int i = 0; i < STALL_REFINEMENTS; ++i) {
                history[i] = history[i + 1];
                strips[i] = strips[i + 1];
            }
            --have;
        }
        history[have] = plan.area_error;
        strips[have++] = std::min(strip_count(g, k, StripAxis::columns),
                                  strip_count(g, k, StripAxis::rows));
        if (have == STALL_REFINEMENTS + 1 && strips[0] >= STALL_MIN_STRIPS &&
            plan.area_error > STALL_RATIO * history[0]) {
            plan.build = false;
            plan.stalled = true;
            return plan;
        }
        // Eq. (8) is an estimate; the achieved error (5) decides: refine to the next level.
        ++k;
        ++plan.refinements;
    }
}

CoverPlan plan_affordable_cover(const QuadGeometry& g, int from, double max_fragments) {
    CoverPlan plan;
    plan.level_eq9 = from;
    const int floor_level = level_floor(g);
    for (int k = from; k >= std::min(floor_level, from); --k) {
        if (choose_set(g, k, max_fragments, &plan)) {
            plan.build = true;
            plan.capped = true;
            return plan;
        }
    }
    plan.build = false;
    plan.over_budget = true;
    return plan;
}

}  // namespace areal::detail
