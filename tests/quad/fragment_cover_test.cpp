// Unit tests of the article's fragment cover (runtime/src/fragment_cover.*): eq. (9), the
// quad's measures, the cover's principles 1 (it contains the quad) and 2 (fragments do not
// overlap), step 8's choice and eq. (5)'s refinement. Pure geometry: no texture.
#include "fragment_cover.hpp"
#include "quad_test_util.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>
#include <vector>

namespace areal::detail {
namespace {

using test::Quad;

struct Frag {
    double x0, y0, x1, y1;
};

std::vector<Frag> fragments(const QuadGeometry& g, int k, StripAxis axis) {
    std::vector<Frag> out;
    for_each_fragment(g, k, axis, [&](double x0, double y0, double x1, double y1) {
        out.push_back({x0, y0, x1, y1});
    });
    return out;
}

QuadGeometry geometry(const Quad& q, Wrap w = Wrap::clamp) {
    return make_quad_geometry(q.data(), w, w);
}

// Eq. (9), k = ceil(log2(P / (delta S)) - 1), for values worked by hand.
TEST(Eq9, KnownValues) {
    // Unit square: P/S = 4. log2(4/0.5) - 1 = 2 exactly -> 2; log2(40) - 1 = 4.32 -> 5;
    // log2(80) - 1 = 5.32 -> 6; log2(400) - 1 = 7.64 -> 8.
    EXPECT_EQ(level_eq9(4, 1, 0.5), 2);
    EXPECT_EQ(level_eq9(4, 1, 0.1), 5);
    EXPECT_EQ(level_eq9(4, 1, 0.05), 6);
    EXPECT_EQ(level_eq9(4, 1, 0.01), 8);
    // P/S = 2^10, delta = 1: log2 = 10 exactly, minus 1 -> 9 (ceil of an integer).
    EXPECT_EQ(level_eq9(1024, 1, 1.0), 9);
    // A 1000 x 1000 square: P/S = 0.004; delta 0.05: log2(0.08) - 1 = -4.64 -> -4 (a level
    // coarser than the tile: squares of 16 tiles).
    EXPECT_EQ(level_eq9(4000, 1e6, 0.05), -4);
}

// The guards of eq. (9): S -> 0, P/S -> inf and NaN ask for the finest level (clamped by the
// caller), P/S -> 0 for the coarsest; nothing overflows an int.
TEST(Eq9, Guards) {
    EXPECT_EQ(level_eq9(1, 0, 0.05), LEVEL_LIMIT);
    EXPECT_EQ(level_eq9(1, 1e-320, 0.05), LEVEL_LIMIT);  // ratio overflows to inf
    EXPECT_EQ(level_eq9(HUGE_VAL, 1, 0.05), LEVEL_LIMIT);
    EXPECT_EQ(level_eq9(std::nan(""), 1, 0.05), LEVEL_LIMIT);
    EXPECT_EQ(level_eq9(1, std::nan(""), 0.05), LEVEL_LIMIT);
    EXPECT_EQ(level_eq9(0, 1, 0.05), -LEVEL_LIMIT);
    EXPECT_EQ(level_eq9(1e-300, 1e300, 1.0), -LEVEL_LIMIT);  // log2 = -1993 - 1: clamped
    EXPECT_EQ(level_eq9(1e-200, 1e200, 1.0), -LEVEL_LIMIT);  // the ratio underflows to 0
}

// Eq. (8) predicts the error at the eq. (9) level to within delta for a square: the cover of
// an axis-aligned square is exact (error 0), so no refinement.
TEST(Cover, AxisAlignedRectangleIsExact) {
    const QuadGeometry g = geometry({{{0.1, 0.2}, {0.7, 0.2}, {0.7, 0.3}, {0.1, 0.3}}});
    for (int k = 0; k < 12; ++k)
        for (StripAxis a : {StripAxis::columns, StripAxis::rows})
            // Up to 2^11 strips whose areas are summed: 1e-13 relative covers the rounding.
            EXPECT_NEAR(cover_area(g, k, a, HUGE_VAL), g.area, 1e-13 * g.area) << "level " << k;
    const CoverPlan plan = plan_cover(g, 0.05, 40, 1e9);
    EXPECT_TRUE(plan.build);
    EXPECT_EQ(plan.refinements, 0u);
    EXPECT_LE(plan.area_error, 1e-12);
}

// Measures: the concave dart (0,0),(2,1),(0,2),(0.5,1) is the triangle (0,0),(2,1),(0,2) of
// area 2 less the notch (0,0),(0.5,1),(0,2) of area 0.5: S = 1.5. A bow-tie (0,0),(1,1),
// (1,0),(0,1) has two lobes of 1/4 each: S = 1/2 (the shoelace would give 0).
TEST(Geometry, AreaOfConcaveAndBowTie) {
    const QuadGeometry dart = geometry({{{0, 0}, {2, 1}, {0, 2}, {0.5, 1}}});
    EXPECT_FALSE(dart.self_intersecting);
    EXPECT_FALSE(dart.degenerate);
    EXPECT_DOUBLE_EQ(dart.area, 1.5);
    EXPECT_DOUBLE_EQ(dart.perimeter, 2 * std::sqrt(5.0) + 2 * std::sqrt(1.25));

    const QuadGeometry bow = geometry({{{0, 0}, {1, 1}, {1, 0}, {0, 1}}});
    EXPECT_TRUE(bow.self_intersecting);
    EXPECT_EQ(bow.polygon_count, 2);
    EXPECT_DOUBLE_EQ(bow.area, 0.5);
    EXPECT_DOUBLE_EQ(bow.perimeter, 2 + 2 * std::sqrt(2.0));
}

// Zero area: all corners equal, collinear corners, a sliver folded onto itself (a, b, a, b).
TEST(Geometry, Degenerate) {
    EXPECT_TRUE(geometry({{{0.3, 0.4}, {0.3, 0.4}, {0.3, 0.4}, {0.3, 0.4}}}).degenerate);
    EXPECT_TRUE(geometry({{{0.1, 0.1}, {0.2, 0.2}, {0.4, 0.4}, {0.3, 0.3}}}).degenerate);
    EXPECT_TRUE(geometry({{{0.1, 0.7}, {0.9, 0.2}, {0.1, 0.7}, {0.9, 0.2}}}).degenerate);
    // ... but a thin quad of anisotropy 1e9 is not.
    const QuadGeometry thin = geometry({{{0, 0}, {1, 0}, {1, 1e-9}, {0, 1e-9}}});
    EXPECT_FALSE(thin.degenerate);
    EXPECT_NEAR(thin.area, 1e-9, 1e-24);
}

// Canonical order: every starting corner and both orientations give bit-identical geometry;
// the periodic reduction makes 1e7 + f identical to f.
TEST(Geometry, CanonicalAndReduced) {
    const Quad q{{{0.125, 0.5}, {0.875, 0.25}, {0.75, 0.875}, {0.25, 0.75}}};
    const QuadGeometry ref = geometry(q, Wrap::periodic);
    for (int start = 0; start < 4; ++start)
        for (int dir : {1, -1}) {
            Quad p;
            for (int m = 0; m < 4; ++m) p[m] = q[((start + dir * m) % 4 + 4) % 4];
            const QuadGeometry g = geometry(p, Wrap::periodic);
            for (int m = 0; m < 4; ++m) {
                EXPECT_EQ(g.corner[m].x, ref.corner[m].x);
                EXPECT_EQ(g.corner[m].y, ref.corner[m].y);
            }
            EXPECT_EQ(g.area, ref.area);
            EXPECT_EQ(g.perimeter, ref.perimeter);
        }
    Quad far = q;
    for (Vec2& p : far) p.x += 1e7, p.y -= 4e6;
    const QuadGeometry gf = geometry(far, Wrap::periodic);
    EXPECT_EQ(gf.shift.x, 1e7);
    EXPECT_EQ(gf.shift.y, -4e6);
    for (int m = 0; m < 4; ++m) {
        EXPECT_EQ(gf.corner[m].x, ref.corner[m].x);
        EXPECT_EQ(gf.corner[m].y, ref.corner[m].y);
    }
    // Mirror reduces by even integers only (period 2): 1e7 + 1 keeps a shift of 1e7.
    Quad odd = q;
    for (Vec2& p : odd) p.x += 1e7 + 1;
    EXPECT_EQ(geometry(odd, Wrap::mirror).shift.x, 1e7);
}

// The cap: tree depth + 24 by default, the caller's max_level otherwise, and never so fine
// that a strip nears the ulp of the coordinates (2^-k >= 2^12 ulp).
TEST(Level, Cap) {
    const QuadGeometry near = geometry({{{0.1, 0.1}, {0.2, 0.1}, {0.2, 0.2}, {0.1, 0.2}}});
    EXPECT_EQ(level_cap(near, 10, -1), 34);
    EXPECT_EQ(level_cap(near, 10, 7), 7);
    EXPECT_EQ(level_cap(near, 30, -1), 40);  // 52 - 12 for coordinates below 2
    EXPECT_EQ(level_cap(near, 10, 100), 40);
    // Clamp wrap is not reduced: at 1e7 (2^23.25) the ulp is 2^-29, so k <= 52 - 12 - 23.
    const QuadGeometry far =
        geometry({{{1e7, 0.1}, {1e7 + 0.1, 0.1}, {1e7 + 0.1, 0.2}, {1e7, 0.2}}});
    EXPECT_EQ(level_cap(far, 10, -1), 17);
}

/// The cover's principles on one quad at one level and set: (1) every sample point strictly
/// inside the quad lies in some fragment; (2) no two fragments overlap (interiors disjoint);
/// and the cover's area is at least the quad's.
void check_cover(const Quad& q, int k, StripAxis axis, std::mt19937_64& rng) {
    const QuadGeometry g = geometry(q);
    ASSERT_FALSE(g.degenerate);
    const std::vector<Frag> f = fragments(g, k, axis);
    ASSERT_FALSE(f.empty());
    double area = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        area += (f[i].x1 - f[i].x0) * (f[i].y1 - f[i].y0);
        for (std::size_t j = i + 1; j < f.size(); ++j) {
            const double w = std::min(f[i].x1, f[j].x1) - std::max(f[i].x0, f[j].x0);
            const double h = std::min(f[i].y1, f[j].y1) - std::max(f[i].y0, f[j].y0);
            ASSERT_FALSE(w > 0 && h > 0) << "fragments " << i << " and " << j << " overlap, "
                                         << test::describe(q) << " level " << k;
        }
    }
    // The sweep's sum, to the rounding of the two computations (see FragmentsEqualTheSweep).
    EXPECT_NEAR(area, cover_area(g, k, axis, HUGE_VAL), 1e-12 * area);
    EXPECT_GE(area, g.area * (1 - 1e-12)) << test::describe(q);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    int inside = 0;
    for (int s = 0; s < 4000; ++s) {
        const double x = g.x_min + (g.x_max - g.x_min) * u01(rng);
        const double y = g.y_min + (g.y_max - g.y_min) * u01(rng);
        if (!test::inside_quad({{g.corner[0], g.corner[1], g.corner[2], g.corner[3]}}, x, y))
            continue;
        ++inside;
        bool covered = false;
        for (const Frag& r : f)
            if (x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1) {
                covered = true;
                break;
            }
        ASSERT_TRUE(covered) << "point (" << x << ", " << y << ") of " << test::describe(q)
                             << " is in no fragment at level " << k;
    }
    EXPECT_GT(inside, 0);
}

TEST(Cover, ContainsTheQuadAndFragmentsDoNotOverlap) {
    std::mt19937_64 rng(11);
    for (int n = 0; n < 150; ++n) {
        const Quad q = test::random_quad(rng, 2.0, 0.01, 2.0);
        const QuadGeometry g = geometry(q);
        if (g.degenerate) continue;
        const int k0 = std::max(level_floor(g), level_eq9(g.perimeter, g.area, 0.2));
        for (int k = k0; k < k0 + 3; ++k)
            for (StripAxis a : {StripAxis::columns, StripAxis::rows}) check_cover(q, k, a, rng);
    }
}

// The fragments for_each_fragment builds (from the CoverAxis: two line evaluations per clean
// strip) against the sweep's (cover_internal::sweep: the four sides clipped to every strip,
// the article's group of each strip), strip by strip, on random convex, concave and bow-tie
// quads. Expected: the same strips with the same ends (strip lines are exact multiples of
// 2^-k, the ends of the extent its exact bounds); extents across equal up to rounding: both
// evaluate the same side lines, from different anchors, a few ulps of the coordinates
// (8 eps max_abs).
TEST(Cover, FragmentsEqualTheSweep) {
    std::mt19937_64 rng(23);
    int compared = 0;
    for (int n = 0; n < 300; ++n) {
        const Quad q = test::random_quad(rng, 3.0, 1e-3, 2.0);
        const QuadGeometry g = geometry(q, Wrap::periodic);
        if (g.degenerate) continue;
        const int k9 = std::max(level_floor(g), level_eq9(g.perimeter, g.area, 0.1));
        for (StripAxis axis : {StripAxis::columns, StripAxis::rows})
            for (int k = level_floor(g); k <= k9 + 2; ++k) {
                std::vector<Frag> swept, built;
                cover_internal::sweep(g, k, axis, [&](double a, double b, double lo, double hi) {
                    swept.push_back({a, lo, b, hi});
                    return true;
                });
                for_each_strip(make_cover_axis(g, axis), k,
                               [&](double a, double b, double lo, double hi) {
                                   built.push_back({a, lo, b, hi});
                                   return true;
                               });
                ASSERT_EQ(swept.size(), built.size()) << test::describe(q) << " level " << k;
                const double tol = 8 * DBL_EPSILON * std::max(g.max_abs, 1.0);
                for (std::size_t i = 0; i < swept.size(); ++i) {
                    ASSERT_EQ(swept[i].x0, built[i].x0) << test::describe(q) << " level " << k;
                    ASSERT_EQ(swept[i].x1, built[i].x1) << test::describe(q) << " level " << k;
                    ASSERT_NEAR(swept[i].y0, built[i].y0, tol)
                        << test::describe(q) << " level " << k;
                    ASSERT_NEAR(swept[i].y1, built[i].y1, tol)
                        << test::describe(q) << " level " << k;
                }
                compared += int(swept.size());
            }
    }
    EXPECT_GT(compared, 20000);
}

// Corners exactly on level-k grid lines: the diamond's corners (0.5, 0.25), (0.75, 0.5) ...
// lie on lines of level 2 and finer; its corner (0.5, 0.25) is on the line x = 0.5 shared by
// strips [0.375, 0.5] and [0.5, 0.625] at level 3, so it belongs to both groups: both
// fragments reach down to y = 0.25.
TEST(Cover, CornersOnGridLinesBelongToBothStrips) {
    const Quad diamond{{{0.5, 0.25}, {0.75, 0.5}, {0.5, 0.75}, {0.25, 0.5}}};
    std::mt19937_64 rng(5);
    for (int k = 1; k <= 6; ++k)
        for (StripAxis a : {StripAxis::columns, StripAxis::rows}) check_cover(diamond, k, a, rng);
    const std::vector<Frag> f = fragments(geometry(diamond), 3, StripAxis::columns);
    ASSERT_EQ(f.size(), 4u);  // strips [0.25,0.375] .. [0.625,0.75]; none of zero width
    EXPECT_EQ(f[1].x1, 0.5);
    EXPECT_EQ(f[1].y0, 0.25);
    EXPECT_EQ(f[2].x0, 0.5);
    EXPECT_EQ(f[2].y0, 0.25);
    // The strips' y-extents are exact here (all crossings are binary fractions): strip
    // [0.375, 0.5] spans y in [0.25, 0.75], strip [0.25, 0.375] y in [0.375, 0.625].
    EXPECT_EQ(f[0].y0, 0.375);
    EXPECT_EQ(f[0].y1, 0.625);
    EXPECT_EQ(f[1].y1, 0.75);
    // Cover area at level 3: 2 * (1/8 * 1/4) + 2 * (1/8 * 1/2) = 3/16; S = 1/8: error 1/2.
    EXPECT_DOUBLE_EQ(cover_area(geometry(diamond), 3, StripAxis::columns, HUGE_VAL), 3.0 / 16);
}

// Step 8 and eq. (5): for many random quads and each delta, the plan's achieved error is at
// most delta, and the chosen set's area is no larger than the other set's; the level is the
// coarsest that meets delta within the searched range (coarsening, plan_cover). (A concave
// quad whose cover stalls is left to the exact integral: build = false, stalled.)
TEST(Plan, AchievedErrorWithinDelta) {
    std::mt19937_64 rng(3);
    int stalled = 0, plans = 0, coarsened = 0;
    for (int n = 0; n < 300; ++n) {
        const Quad q = test::random_quad(rng, 3.0, 1e-3, 2.0);
        const QuadGeometry g = geometry(q, Wrap::periodic);
        if (g.degenerate) continue;
        for (double delta : {0.5, 0.2, 0.1, 0.05, 0.02, 0.01}) {
            const CoverPlan plan = plan_cover(g, delta, level_cap(g, 10, -1), 1e9);
            ++plans;
            if (!plan.build) {
                EXPECT_TRUE(plan.stalled) << test::describe(q);
                ++stalled;
                continue;
            }
            ASSERT_FALSE(plan.capped) << test::describe(q);
            EXPECT_LE(plan.area_error, delta) << test::describe(q);
            const StripAxis other =
                plan.axis == StripAxis::columns ? StripAxis::rows : StripAxis::columns;
            EXPECT_LE(plan.cover_area, cover_area(g, plan.level, other, HUGE_VAL) * (1 + 1e-12));
            // The search starts from eq. (9) (or the floor) and either refines (finer) or
            // coarsens, never both.
            EXPECT_TRUE(plan.refinements == 0 || plan.coarsenings == 0);
            EXPECT_EQ(plan.level, std::max(plan.level_eq9, level_floor(g)) + int(plan.refinements) -
                                      int(plan.coarsenings));
            // The coarsest level within the searched range: one level coarser fails delta
            // (measured independently, by the sweep), unless the search stopped at its bound
            // or the floor. (1e-12: the closed form and the sweep round differently.)
            if (plan.coarsenings < std::uint32_t(MAX_COARSENINGS) && plan.level > level_floor(g) &&
                plan.refinements == 0) {
                const double coarser =
                    std::min(cover_area(g, plan.level - 1, StripAxis::columns, HUGE_VAL),
                             cover_area(g, plan.level - 1, StripAxis::rows, HUGE_VAL));
                EXPECT_GT((coarser - g.area) / g.area, delta - 1e-12) << test::describe(q);
            }
            coarsened += plan.coarsenings > 0;
        }
    }
    EXPECT_LT(stalled, plans / 20) << "stalls are for gapped concave quads only";
    EXPECT_GT(coarsened, plans / 4) << "eq. (8) overestimates: most covers coarsen";
}

// The closed-form cover area (cover_area_closed, used by plan_cover) against the sweep's
// sum (cover_area, one step per strip, what for_each_fragment builds), on random convex,
// concave and bow-tie quads at levels from one strip to thousands, on both axes. Expected:
// equal up to rounding. Tolerance: the sweep adds N strip areas (relative error <= N eps of
// the sum), each strip's extent comes from coordinates of magnitude up to max_abs whose
// rounding (a few ulps per side_t) shifts an extent by ~4 eps max_abs over the strip's width,
// i.e. 4 eps max_abs (smax - smin) in all; the closed form's own dozen terms add far less.
TEST(Cover, ClosedFormAreaEqualsTheSweep) {
    std::mt19937_64 rng(21);
    int checked = 0;
    for (int n = 0; n < 400; ++n) {
        const Quad q = test::random_quad(rng, 3.0, 1e-3, 2.0);
        const QuadGeometry g = geometry(q, Wrap::periodic);
        if (g.degenerate) continue;
        const int k9 = std::max(level_floor(g), level_eq9(g.perimeter, g.area, 0.05));
        for (StripAxis axis : {StripAxis::columns, StripAxis::rows}) {
            const CoverAxis a = make_cover_axis(g, axis);
            const double extent =
                axis == StripAxis::columns ? g.x_max - g.x_min : g.y_max - g.y_min;
            for (int k = level_floor(g); k <= k9 + 3; ++k) {
                const double sweep = cover_area(g, k, axis, HUGE_VAL);
                const double closed = cover_area_closed(a, k);
                const double strips = strip_count(g, k, axis);
                const double tol = (strips + 16) * DBL_EPSILON * sweep +
                                   4 * DBL_EPSILON * std::max(g.max_abs, 1.0) * extent;
                ASSERT_NEAR(closed, sweep, tol)
                    << test::describe(q) << " level " << k
                    << (axis == StripAxis::columns ? " columns" : " rows");
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 4000);
}

// The closed form where strips and corners meet exactly: corners and vertical or horizontal
// sides on grid lines (the strips on either side of such a line each see the whole side, and
// the sweep counts it in both), a bow-tie whose crossing is on a grid line, a spike folded
// onto a line, and a quad inside one strip. Expected: the sweep's area, to 1e-15 relative
// (these quads have at most a few hundred strips of binary-fraction coordinates).
TEST(Cover, ClosedFormAreaOnGridLines) {
    const Quad cases[] = {
        {{{0.5, 0.25}, {0.75, 0.5}, {0.5, 0.75}, {0.25, 0.5}}},     // diamond, corners on lines
        {{{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.5}, {0.25, 0.75}}},  // vertical and horizontal sides
        {{{0.25, 0.125}, {0.5, 0.375}, {0.5, 0.625}, {0.375, 0.875}}},  // vertical side on x = 0.5
        {{{0.25, 0.25}, {0.75, 0.75}, {0.75, 0.25}, {0.25, 0.75}}},  // bow-tie, crossing (0.5, 0.5)
        {{{0.5, 0.25}, {0.5, 0.75}, {0.3, 0.5}, {0.5, 0.5}}},        // concave, spike on x = 0.5
        {{{0.1, 0.1}, {0.4, 0.2}, {0.5, 0.5}, {0.2, 0.3}}},          // generic
        {{{0.51, 0.52}, {0.52, 0.51}, {0.53, 0.52}, {0.52, 0.53}}},  // one strip at coarse levels
    };
    for (const Quad& q : cases) {
        const QuadGeometry g = geometry(q);
        ASSERT_FALSE(g.degenerate) << test::describe(q);
        for (StripAxis axis : {StripAxis::columns, StripAxis::rows}) {
            const CoverAxis a = make_cover_axis(g, axis);
            for (int k = -1; k <= 9; ++k)
                EXPECT_NEAR(cover_area_closed(a, k), cover_area(g, k, axis, HUGE_VAL),
                            1e-15 * cover_area(g, k, axis, HUGE_VAL))
                    << test::describe(q) << " level " << k;
        }
    }
}

/// A chevron (arrowhead, notch at (0.6, 0.5)) rotated by 45 degrees: every row and column
/// strip near the notch meets both arms, and its bounding rectangle spans the gap between
/// them. Measured cover errors (S = 0.2): level 6 (eq. 9 at delta 0.2): 0.209, level 7:
/// 0.180, level 8: 0.151, ... tending to 0.137 (the gap), never 0.
Quad chevron45() {
    const Vec2 c[4] = {{0, 0}, {1, 0.5}, {0, 1}, {0.6, 0.5}};
    const double a = 0.7853981633974483;
    Quad q;
    for (int i = 0; i < 4; ++i)
        q[i] = {0.3 + c[i].x * std::cos(a) - c[i].y * std::sin(a),
                0.1 + c[i].x * std::sin(a) + c[i].y * std::cos(a)};
    return q;
}

// Eq. (8) underestimates for the chevron at delta 0.2: eq. (9) gives level 6, whose cover
// has error 0.209 > 0.2. Expected: one refinement, level 7, error <= 0.2.
TEST(Plan, RefinesWhenEq8Underestimates) {
    const QuadGeometry g = geometry(chevron45());
    const CoverPlan plan = plan_cover(g, 0.2, 40, 1e9);
    ASSERT_TRUE(plan.build);
    EXPECT_EQ(plan.level_eq9, 6);
    EXPECT_EQ(plan.refinements, 1u);
    EXPECT_EQ(plan.level, 7);
    EXPECT_LE(plan.area_error, 0.2);
    EXPECT_GT(plan.area_error, 0.15);
}

// At delta 0.05 no level of the chevron's cover meets delta (the gap stays). Expected: the
// plan stops after three refinements that did not shrink the error below 0.6 of what it
// was (stalled, no cover; the caller takes the exact integral) instead of refining until
// the work bound.
TEST(Plan, StallsWhenTheCoverCannotConverge) {
    const QuadGeometry g = geometry(chevron45());
    const CoverPlan plan = plan_cover(g, 0.05, 40, 1e9);
    EXPECT_FALSE(plan.build);
    EXPECT_TRUE(plan.stalled);
    EXPECT_EQ(plan.refinements, 3u);
}

// The work bound: a set over max_fragments is not built; with no set within it, the plan
// says so (the caller takes the exact integral).
TEST(Plan, WorkBound) {
    // Rotated thin quad, anisotropy 1:1000, at delta 0.01: thousands of strips.
    const double c = std::cos(0.5), s = std::sin(0.5), L = 0.5, W = 5e-4;
    const Quad q{{{0, 0}, {L * c, L * s}, {L * c - W * s, L * s + W * c}, {-W * s, W * c}}};
    const QuadGeometry g = geometry(q);
    const CoverPlan full = plan_cover(g, 0.01, 40, 1e9);
    ASSERT_TRUE(full.build);
    EXPECT_GT(full.strips, 1000);
    const CoverPlan bounded = plan_cover(g, 0.01, 40, 100);
    EXPECT_FALSE(bounded.build);
    EXPECT_TRUE(bounded.over_budget);
    const CoverPlan affordable = plan_affordable_cover(g, bounded.level, 100);
    EXPECT_TRUE(affordable.build);
    EXPECT_TRUE(affordable.capped);
    EXPECT_LE(affordable.strips, 100);
}

}  // namespace
}  // namespace areal::detail
