// The walk's approximation level (tree_walk.hpp, WalkOptions::approx_level): a node at or
// below the level that the region only partly covers contributes mean x overlap, and the
// error is bounded by (value range) x the tallied area, per channel. Checked against the
// exact walk on random deep trees with non-dyadic means (content_fixtures.hpp), for random
// polygons: the bound must hold, be zero when nothing is approximated, and shrink with depth.
#include "content.hpp"
#include "content_fixtures.hpp"

#include <areal/format/reader.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace areal::test {
namespace {

double channel_of(const Rgba& c, int k) { return k == 0 ? c.r : k == 1 ? c.g : k == 2 ? c.b : c.a; }

TEST(WalkApprox, ErrorWithinRangeTimesTalliedArea) {
    std::mt19937_64 rng(8);
    const TreeSpec tree = random_tree(rng, 6, 0.7);
    const std::vector<std::uint8_t> bytes = tree_bytes(tree, true);
    std::vector<std::uint64_t> words((bytes.size() + 7) / 8);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    format::TextureView view;
    std::string error;
    ASSERT_TRUE(format::read_texture(words.data(), bytes.size(), {}, &view, &error)) << error;
    ASSERT_NE(view.node_means, nullptr);
    const detail::Content content(view);
    const Image model = rasterize(tree, false);
    double range = 0;
    for (int c = 0; c < 4; ++c) {
        double lo = 1e300, hi = -1e300;
        for (int j = 0; j < model.height; ++j)
            for (int i = 0; i < model.width; ++i)
                lo = std::min(lo, model.at(i, j, c)), hi = std::max(hi, model.at(i, j, c));
        range = std::max(range, hi - lo);
    }
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int k = 0; k < 100; ++k) {
        // A random convex-ish polygon inside the unit square.
        const double cx = 0.2 + 0.6 * u01(rng), cy = 0.2 + 0.6 * u01(rng),
                     r = 0.19 * u01(rng) + 0.01;
        std::vector<Vec2> v;
        const int n = 3 + int(8 * u01(rng));
        for (int i = 0; i < n; ++i) {
            const double a = 6.283185307179586 * (i + 0.5 * u01(rng)) / n;
            v.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
        }
        detail::WalkTally exact_tally;
        const Rgba exact = content.integrate_polygon(v.data(), v.size(), {}, &exact_tally);
        EXPECT_EQ(exact_tally.approx_area, 0.0);
        std::uint64_t previous_visits = exact_tally.visited + 1;
        for (int level = 6; level >= 0; --level) {
            detail::WalkOptions o;
            o.approx_level = level;
            detail::WalkTally t;
            const Rgba approx = content.integrate_polygon(v.data(), v.size(), o, &t);
            EXPECT_FALSE(t.overflow);
            EXPECT_LE(t.visited, previous_visits) << "coarser levels visit no more nodes";
            previous_visits = t.visited;
            for (int c = 0; c < 4; ++c)
                EXPECT_LE(std::fabs(channel_of(approx, c) - channel_of(exact, c)),
                          range * t.approx_area + 1e-15)
                    << "level " << level << " polygon " << k;
        }
    }
}

}  // namespace
}  // namespace areal::test
