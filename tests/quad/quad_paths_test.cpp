// The cover's integral against an independent reference, on every path the runtime takes
// for it: the fragments of the chosen set are recomputed here (fragment_cover's plan and
// for_each_fragment, the geometry the library uses) and each is integrated by brute force
// over the in-memory image (reference_rect: per-texel overlaps in long double, without the
// runtime's code). Their sum is what eq. (3) summed over the cover must give, whichever way
// the library sums it: texel weights over a small block of texels (quads inside tile 0 whose
// bounding box spans few texels), or the summed-area table per child fragment (larger quads,
// quads across tile borders), on power-of-two and other texture sizes, 1 to 4 channels.
#include "fragment_cover.hpp"
#include "quad_test_util.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>

namespace areal::test {
namespace {

struct Case {
    int width, height, channels;
};

/// Sum over the cover's fragments of the reference integral, plus the fragments' area and
/// count (plane coordinates: the reduced ones plus the shift).
struct CoverReference {
    long double integral[4] = {0, 0, 0, 0};
    long double sum_abs = 0;  ///< sum over fragments of |integral| (the rounding's scale)
    double area = 0;
    int fragments = 0;
};

CoverReference reference_cover(const Image& img, int channels, const detail::QuadGeometry& g,
                               int level, detail::StripAxis axis, const SampleOptions& o) {
    CoverReference r;
    detail::for_each_fragment(g, level, axis, [&](double x0, double y0, double x1, double y1) {
        const RefResult f = reference_rect(img, channels, x0 + g.shift.x, y0 + g.shift.y,
                                           x1 + g.shift.x, y1 + g.shift.y, o);
        for (int c = 0; c < 4; ++c) {
            r.integral[c] += f.integral[c];
            r.sum_abs += std::fabs(f.integral[c]);
        }
        r.area += (x1 - x0) * (y1 - y0);
        ++r.fragments;
    });
    return r;
}

// Expected: the library's cover integral equals the sum of its fragments' brute-force
// integrals, channel by channel, and its plan is the one fragment_cover gives (level, set,
// fragment count). Tolerance: each fragment's integral is a sum of a few products of exact
// texel sums and weights, each rounded once or twice, and the fragments (or texels) are
// summed in double, so the relative error of the total is at most about (N + 64) eps of the
// sum of the magnitudes, N the fragments (patch path: the block's texels, at most
// 4 N + 64 of them, hence 8 N + 128 in all); the reference itself is long double. The
// worst error seen, as a share of that tolerance, is printed.
TEST(CoverPaths, IntegralEqualsTheSumOfItsFragments) {
    const Case cases[] = {{64, 64, 4}, {64, 64, 3}, {48, 40, 4}, {32, 64, 1}, {37, 23, 2}};
    std::mt19937_64 rng(404);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    double worst = 0;
    int checked = 0;
    for (const Case& cs : cases) {
        // Values rounded to the table's fixed point (SPEC.md 3.3) first, so that the packed
        // texture holds them exactly and the reference sees what the table stores.
        Image img = random_image(cs.width, cs.height, std::uint32_t(cs.width * 7 + cs.channels));
        const double scale = std::ldexp(1.0, spec_fraction_bits(cs.width, cs.height, 1.0));
        for (double& v : img.rgba) v = std::round(v * scale) / scale;
        const PackedTexture t = make_texture(img, cs.channels);
        const int depth = int(t.texture->info().tree_depth);
        for (int n = 0; n < 60; ++n) {
            // Sizes from half a texel to a few tiles; every 3rd quad placed across a tile
            // border (the per-child-fragment path), the others anywhere (most inside tile 0).
            const double texel = 1.0 / std::max(cs.width, cs.height);
            Quad q = random_quad(rng, 1.0, 0.5 * texel, n % 5 == 4 ? 2.0 : 12 * texel);
            if (n % 3 == 0) {
                // Centre on a tile border (x an integer): fragments cross it.
                const double cx = 0.25 * (q[0].x + q[1].x + q[2].x + q[3].x);
                for (Vec2& p : q) p.x += std::round(cx) - cx;
            }
            SampleOptions so;
            so.wrap_u = so.wrap_v = Wrap(n % 4);
            so.border = {0.25, 0.5, 0.75, 1.0};
            for (double delta : {0.5, 0.1, 0.02}) {
                QuadOptions o;
                static_cast<SampleOptions&>(o) = so;
                o.delta = delta;
                o.cover_only = true;
                QuadResult r;
                ASSERT_EQ(cover(*t.texture, q, o, &r), Status::ok);
                if (r.stats.set == FragmentSet::none) continue;  // degenerate or exact fallback
                const detail::QuadGeometry g =
                    detail::make_quad_geometry(q.data(), so.wrap_u, so.wrap_v);
                const detail::CoverPlan plan = detail::plan_cover(
                    g, delta, detail::level_cap(g, depth, -1), double(o.max_fragments));
                ASSERT_TRUE(plan.build) << describe(q);
                const detail::StripAxis axis = r.stats.set == FragmentSet::columns
                                                   ? detail::StripAxis::columns
                                                   : detail::StripAxis::rows;
                EXPECT_EQ(r.stats.level, plan.level) << describe(q);
                EXPECT_EQ(axis, plan.axis) << describe(q);
                const CoverReference ref =
                    reference_cover(img, cs.channels, g, r.stats.level, axis, so);
                EXPECT_EQ(r.stats.fragments, std::uint64_t(ref.fragments)) << describe(q);
                EXPECT_NEAR(r.cover_area, ref.area, 1e-13 * ref.area) << describe(q);
                const double tol =
                    (8.0 * ref.fragments + 128.0) * DBL_EPSILON * double(ref.sum_abs);
                for (int c = 0; c < 4; ++c) {
                    const double err = std::fabs(channel(r.integral, c) - double(ref.integral[c]));
                    EXPECT_LE(err, tol)
                        << describe(q) << " channel " << c << " delta " << delta << " texture "
                        << cs.width << "x" << cs.height << "x" << cs.channels;
                    worst = std::max(worst, err / tol);
                }
                ++checked;
            }
        }
    }
    std::printf(
        "[ paths ] %d covers against their fragments' brute-force sum: worst error "
        "%.3g of the tolerance\n",
        checked, worst);
    EXPECT_GT(checked, 600);
}

}  // namespace
}  // namespace areal::test
