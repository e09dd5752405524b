// Accuracy of the quad integral against independent references: the exact mode against
// dense stratified supersampling (>= 10^6 samples) and closed forms; the cover (each delta)
// against the exact mode on many random quads; the exact mode against the rectangle
// integral.
#include "quad_test_util.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace areal::test {
namespace {

void expect_supersampled(const Image& img, const Texture& t, const Quad& q, const SampleOptions& o,
                         std::uint64_t seed, const std::string& what) {
    QuadResult x;
    ASSERT_EQ(exact(t, q, o, &x), Status::ok);
    // 1500 x 1500 = 2.25e6 stratified samples; the tolerance is the Hoeffding bound of
    // supersample() (a false failure has probability < 1e-17).
    const Supersampled s = supersample(img, q, o, 1500, seed);
    ASSERT_GE(s.samples, 1000000);
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(channel(x.integral, k), s.integral[k], s.tolerance[k])
            << what << " " << describe(q) << ", channel " << k << ", " << s.boundary_strata
            << " boundary strata";
    // The region's area, measured the same way: the indicator of each boundary stratum is
    // bounded in [0, A], so the same Hoeffding bound applies with span 1.
    EXPECT_NEAR(x.area, s.area, 4.5 * std::sqrt(double(s.boundary_strata)) * s.cell + 1e-12)
        << what << " " << describe(q);
}

TEST(ExactVsSupersampling, RandomQuadsPeriodic) {
    // Expected: the exact integral is within the sampling bound on every channel, for
    // convex, concave and bow-tie quads from 0.05 to 1.5 tiles crossing tile borders, on a
    // power-of-two and a non-power-of-two texture.
    std::mt19937_64 rng(1234);
    const Image a = random_image(16, 16, 31), b = random_image(37, 23, 32);
    const PackedTexture ta = make_texture(a), tb = make_texture(b);
    for (int n = 0; n < 5; ++n) {
        expect_supersampled(a, *ta.texture, random_quad(rng, 2.0, 0.05, 1.5), {}, 7 + n, "16x16");
        expect_supersampled(b, *tb.texture, random_quad(rng, 2.0, 0.05, 1.5), {}, 17 + n, "37x23");
    }
    // Always one bow-tie and one concave quad, whatever the random shapes drew.
    expect_supersampled(a, *ta.texture, {{{-0.3, 0.2}, {0.9, 0.9}, {0.8, 0.1}, {-0.2, 1.1}}}, {}, 3,
                        "bow-tie");
    expect_supersampled(b, *tb.texture, {{{0.2, 0.1}, {1.4, 0.5}, {0.3, 1.2}, {0.6, 0.55}}}, {}, 4,
                        "concave");
}

TEST(ExactVsSupersampling, WrapModes) {
    // Clamp, mirror and border wrap in exact mode, quads reaching outside [0,1]^2 by up to
    // 1.5 tiles (clamp: the stretched edge texels; mirror: reflected tiles; border: the
    // border colour). Expected: within the sampling bound, as above.
    const Image img = random_image(8, 8, 5);
    const PackedTexture t = make_texture(img);
    const Quad quads[3] = {{{{-0.4, -0.3}, {0.7, -0.1}, {0.9, 0.8}, {-0.2, 0.6}}},
                           {{{0.5, 0.6}, {2.3, 0.9}, {1.6, 2.1}, {0.7, 1.4}}},
                           {{{-1.5, 0.2}, {0.5, -0.4}, {0.3, 0.9}, {-0.9, 1.3}}}};
    for (Wrap w : {Wrap::clamp, Wrap::mirror, Wrap::border}) {
        SampleOptions o;
        o.wrap_u = o.wrap_v = w;
        o.border = {0.2, 0.4, 0.1, 0.8};
        for (int k = 0; k < 3; ++k)
            expect_supersampled(img, *t.texture, quads[k], o, 40 + k,
                                "wrap " + std::to_string(int(w)));
    }
    // Mixed: clamp across u, mirror across v.
    SampleOptions o;
    o.wrap_u = Wrap::clamp;
    o.wrap_v = Wrap::mirror;
    expect_supersampled(img, *t.texture, quads[2], o, 50, "clamp x mirror");
}

/// Rounding bound of the exact mode on a constant texture: Green's theorem sums the signed
/// pieces of the boundary in each texel cell crossed, de * R with |R| <= |c| * (width of the
/// bounding box), so the sum's rounding is a few eps per piece of the pieces' magnitudes,
/// which add up to about 2 |c| * (bounding box area); relative to the integral |c| * S that
/// is (pieces + 8) * 8 eps * (box / S). Pieces: the texel lines the sides cross (|dx| W +
/// |dy| H per side) plus the corners.
double exact_rounding(const Quad& q, int w, int h) {
    double x0 = q[0].x, x1 = q[0].x, y0 = q[0].y, y1 = q[0].y, pieces = 4;
    for (int i = 0; i < 4; ++i) {
        const Vec2& a = q[i];
        const Vec2& b = q[(i + 1) % 4];
        pieces += std::fabs(b.x - a.x) * w + std::fabs(b.y - a.y) * h;
        x0 = std::min(x0, a.x), x1 = std::max(x1, a.x), y0 = std::min(y0, a.y),
        y1 = std::max(y1, a.y);
    }
    const double area = 0.5 * std::fabs((q[2].x - q[0].x) * (q[3].y - q[1].y) -
                                        (q[3].x - q[1].x) * (q[2].y - q[0].y));
    const double box = (x1 - x0) * (y1 - y0);
    return (pieces + 8) * 8 * DBL_EPSILON * (area > 0 ? std::max(1.0, box / area) : 1e6);
}

TEST(ClosedForm, ConstantTexture) {
    // A constant texture integrates to colour * area over any region. Expected: every quad,
    // every delta, exact mode and cover, every wrap: colour = the constant, and integral =
    // colour * S_PP in exact mode, to the rounding of the sums involved (no fixed tolerance:
    // the number of terms grows with the quad's size and the cover's fragments):
    //  - exact mode: exact_rounding above;
    //  - cover: colour = (sum of the fragments' integrals) / (sum of their areas); each
    //    fragment's integral is c times products of its extents, rounded a few times (<= 8
    //    eps), and the areas are the same extents multiplied in another order; the sums of N
    //    fragments (or of the patch path's texels, at most 4 N + 64 of them, or of up to 9
    //    child fragments per fragment across tiles) add (N - 1) eps each. So the relative
    //    error is at most (6 N + 2 child fragments + 64) * 4 eps.
    // (With fixed tolerances of 1e-13 this test failed in Release at δ = 0.01, where covers
    // of thousands of fragments reach 1.1e-12; the bound scales with what is summed.) The
    // worst error seen, as a share of its bound, is printed.
    const Rgba c{0.25, 0.5, 0.125, 0.75};
    const PackedTexture t = make_texture(constant_image(5, 3, c));
    std::mt19937_64 rng(2);
    double worst_exact = 0, worst_cover = 0, worst_rel_cover = 0;
    for (int n = 0; n < 40; ++n) {
        const Quad q = random_quad(rng, 3.0, 1e-4, 3.0);
        for (Wrap w : {Wrap::periodic, Wrap::clamp, Wrap::mirror}) {
            SampleOptions so;
            so.wrap_u = so.wrap_v = w;
            QuadResult x;
            exact(*t.texture, q, so, &x);
            if (x.stats.flags & QUAD_DEGENERATE) continue;
            const double bound = exact_rounding(q, 5, 3);
            for (int k = 0; k < 4; ++k) {
                const double tol = bound * std::fabs(channel(c, k));
                EXPECT_NEAR(channel(x.color, k), channel(c, k), tol) << describe(q);
                EXPECT_NEAR(channel(x.integral, k), channel(c, k) * x.area, tol * x.area);
                worst_exact =
                    std::max(worst_exact, std::fabs(channel(x.color, k) - channel(c, k)) / tol);
            }
            for (double delta : {0.5, 0.05, 0.01}) {
                QuadOptions o;
                static_cast<SampleOptions&>(o) = so;
                o.delta = delta;
                QuadResult r;
                cover(*t.texture, q, o, &r);
                const double terms = r.stats.flags & QUAD_FALLBACK_EXACT
                                         ? bound / (4 * DBL_EPSILON)
                                         : 6.0 * double(r.stats.fragments) +
                                               2.0 * double(r.stats.child_fragments) + 64.0;
                for (int k = 0; k < 4; ++k) {
                    const double tol = terms * 4 * DBL_EPSILON * std::fabs(channel(c, k));
                    const double err = std::fabs(channel(r.color, k) - channel(c, k));
                    EXPECT_LE(err, tol) << describe(q) << " delta " << delta << ", "
                                        << r.stats.fragments << " fragments";
                    worst_cover = std::max(worst_cover, err / tol);
                    worst_rel_cover = std::max(worst_rel_cover, err / std::fabs(channel(c, k)));
                }
            }
        }
    }
    std::printf(
        "[ const ] worst error: exact %.3g of its bound, cover %.3g of its bound "
        "(%.3g relative)\n",
        worst_exact, worst_cover, worst_rel_cover);
}

TEST(ClosedForm, CheckerParallelogram) {
    // 2 x 2 checker (white at texels (0,0) and (1,1)). The parallelogram (0,0.25), (0.5,0.25),
    // (1,0.75), (0.5,0.75) spans x in [y - 0.25, y + 0.25] at height y; by hand, its area in
    // the quadrants is TL 3/32, TR 1/32, BL 1/32, BR 3/32 (S = 1/4), so the white area is
    // 3/16 and the mean colour 0.75 (alpha 1). Expected: exact mode 1e-14, also 3 tiles and
    // 1e7 tiles away (periodic); the cover within delta of it.
    const PackedTexture t = make_texture(checker_2x2());
    for (double dx : {0.0, 3.0, -2.0, 1e7}) {
        const Quad q{{{dx + 0, 0.25}, {dx + 0.5, 0.25}, {dx + 1, 0.75}, {dx + 0.5, 0.75}}};
        QuadResult x;
        exact(*t.texture, q, {}, &x);
        EXPECT_NEAR(x.area, 0.25, 1e-15);
        EXPECT_NEAR(x.integral.r, 0.1875, 1e-14) << dx;
        EXPECT_NEAR(x.color.g, 0.75, 1e-14) << dx;
        EXPECT_NEAR(x.color.a, 1.0, 1e-14) << dx;
        for (double delta : {0.2, 0.05, 0.01}) {
            QuadOptions o;
            o.delta = delta;
            QuadResult r;
            cover(*t.texture, q, o, &r);
            EXPECT_LE(std::fabs(r.color.b - 0.75), delta) << "delta " << delta;
        }
    }
}

TEST(ClosedForm, RampTrapezoid) {
    // 64 x 1 ramp, texel i = (i + 0.5) / 64. The trapezoid with vertical sides on the texel
    // lines x0 = 8/64 and x1 = 40/64, top from (x0, 0.1) to (x1, 0.3), bottom from (x1, 0.6)
    // to (x0, 0.9): its height h(x) = 0.8 - 0.5 t, t = (x - x0)/(x1 - x0), is linear, so
    // column i holds exactly (1/64) h(centre of i). Integral = sum of texel * column area.
    // Expected: exact mode to 1e-14.
    const int W = 64;
    const PackedTexture t = make_texture(ramp_image(W));
    const double x0 = 8.0 / W, x1 = 40.0 / W;
    const Quad q{{{x0, 0.1}, {x1, 0.3}, {x1, 0.6}, {x0, 0.9}}};
    double integral = 0, area = 0;
    for (int i = 8; i < 40; ++i) {
        const double tc = (i + 0.5 - 8.0) / 32.0, col = (0.8 - 0.5 * tc) / W;
        integral += (i + 0.5) / W * col;
        area += col;
    }
    QuadResult x;
    exact(*t.texture, q, {}, &x);
    EXPECT_NEAR(x.area, area, 1e-15);
    EXPECT_NEAR(x.area, 0.5 * (0.8 + 0.3) * (x1 - x0), 1e-15);
    EXPECT_NEAR(x.integral.r, integral, 1e-14);
    EXPECT_NEAR(x.color.g, integral / area, 1e-14);
    EXPECT_NEAR(x.color.a, 1.0, 1e-14);
}

TEST(ExactVsRect, AxisAlignedQuadsEqualTheRectangleIntegral) {
    // An axis-aligned quad is a rectangle: the exact mode (Green's theorem over the tile
    // pieces) and integrate_rect (the summed-area table's nine blocks) are independent
    // computations of the same integral. Expected: equal mean colours to 1e-12; the cover of
    // an axis-aligned rectangle is the rectangle itself (area error 0), so it agrees too.
    const Image img = random_image(37, 23, 9);
    const PackedTexture t = make_texture(img);
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int n = 0; n < 200; ++n) {
        const double x0 = (u01(rng) - 0.5) * 6, y0 = (u01(rng) - 0.5) * 6;
        const double w = std::exp(std::log(1e-6) + (std::log(3.0) - std::log(1e-6)) * u01(rng));
        const double h = std::exp(std::log(1e-6) + (std::log(3.0) - std::log(1e-6)) * u01(rng));
        const Quad q{{{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}}};
        AreaIntegral rect;
        ASSERT_EQ(t.texture->integrate_rect(x0, y0, x0 + w, y0 + h, {}, &rect), Status::ok);
        QuadResult x, c;
        exact(*t.texture, q, {}, &x);
        QuadOptions o;
        o.delta = 0.05;
        cover(*t.texture, q, o, &c);
        for (int k = 0; k < 4; ++k) {
            const double ref = channel(rect.integral, k) / rect.area;
            EXPECT_NEAR(channel(x.color, k), ref, 1e-12) << describe(q);
            EXPECT_NEAR(channel(c.color, k), ref, 1e-12) << describe(q);
        }
        EXPECT_LE(c.stats.area_error, 1e-12);
    }
}

TEST(DeltaProperty, AchievedErrorAndColourErrorWithinDelta) {
    // Many random quads (sizes 1e-3 .. 3 tiles, anisotropy up to 1:20, convex, concave,
    // bow-tie, anywhere in [-4, 4]^2), every wrap, each delta in {0.5 .. 0.01}. Expected:
    // achieved area error (5) <= delta unless QUAD_LEVEL_CAPPED; colour error against the
    // exact mode <= delta * value range (the bound derived in quad_cases_test.cpp). The
    // largest error seen, as a share of its bound, is printed.
    const Image img = random_image(16, 16, 123);
    const PackedTexture t = make_texture(img);
    const auto range = value_range(img);
    std::mt19937_64 rng(99);
    double worst = 0;
    int refined = 0, capped = 0, fallbacks = 0, total = 0;
    for (int n = 0; n < 260; ++n) {
        Quad q = random_quad(rng, 4.0, 1e-3, 3.0);
        if (n >= 240) {
            // Chevrons rotated by 45 degrees, scaled and moved: eq. (8) underestimates their
            // cover's error (so some covers refine), and at small delta they stall (so the
            // exact fallback is exercised).
            const Vec2 c[4] = {{0, 0}, {1, 0.5}, {0, 1}, {0.6, 0.5}};
            const double a = 0.7853981633974483 + 0.01 * (n - 240), sc = 0.1 + 0.05 * (n - 240);
            for (int i = 0; i < 4; ++i)
                q[i] = {-1.3 + 0.1 * n + sc * (c[i].x * std::cos(a) - c[i].y * std::sin(a)),
                        0.7 + sc * (c[i].x * std::sin(a) + c[i].y * std::cos(a))};
        }
        const Wrap w = Wrap(n % 4);
        SampleOptions so;
        so.wrap_u = so.wrap_v = w;
        so.border = {0.5, 0.25, 0.75, 1.0};
        QuadResult x;
        exact(*t.texture, q, so, &x);
        if (x.stats.flags & QUAD_DEGENERATE) continue;
        for (double delta : {0.5, 0.2, 0.1, 0.05, 0.02, 0.01}) {
            QuadOptions o;
            static_cast<SampleOptions&>(o) = so;
            o.delta = delta;
            QuadResult c;
            cover(*t.texture, q, o, &c);
            ++total;
            refined += c.stats.refinements > 0;
            capped += (c.stats.flags & QUAD_LEVEL_CAPPED) != 0;
            fallbacks += (c.stats.flags & QUAD_FALLBACK_EXACT) != 0;
            if (!(c.stats.flags & QUAD_LEVEL_CAPPED)) {
                EXPECT_LE(c.stats.area_error, delta) << describe(q);
                // And from the areas the result reports, not only the planner's own figure
                // (eq. 5: (S_fr - S_PP) / S_PP; rounding allowance 1e-12 relative).
                if (!(c.stats.flags & QUAD_FALLBACK_EXACT)) {
                    EXPECT_LE((c.cover_area - c.area) / c.area, delta + 1e-12) << describe(q);
                }
            }
            for (int k = 0; k < 4; ++k) {
                // Border colours lie outside the texture's range on some channels: widen the
                // range by the border colour for border wrap.
                double r = range[k];
                if (w == Wrap::border) {
                    double lo = 1e300, hi = -1e300;
                    for (int j = 0; j < img.height; ++j)
                        for (int i = 0; i < img.width; ++i)
                            lo = std::min(lo, img.at(i, j, k)), hi = std::max(hi, img.at(i, j, k));
                    r = std::max(hi, channel(so.border, k)) - std::min(lo, channel(so.border, k));
                }
                const double err = std::fabs(channel(c.color, k) - channel(x.color, k));
                EXPECT_LE(err, delta * r + 1e-12) << describe(q) << " delta " << delta;
                worst = std::max(worst, err / (delta * r));
            }
        }
    }
    std::printf(
        "[ delta ] %d covers: worst colour error %.3f of delta * range; %d refined, "
        "%d capped, %d exact fallbacks\n",
        total, worst, refined, capped, fallbacks);
    EXPECT_GT(refined, 0);    // eq. (8) underestimates sometimes: the refinement is exercised
    EXPECT_GT(fallbacks, 0);  // ... and stalled covers fall back to the exact integral
}

}  // namespace
}  // namespace areal::test
