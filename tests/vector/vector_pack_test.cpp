// The vector packer end to end: scenes built in code -> pack_vector_scene -> the runtime's
// exact integrals, against the independent slab reference (vector_reference.hpp).
//
// Tolerances. The packed geometry is the scene's with CGAL's exact intersection points
// rounded to double (2^-53 relative). Scenes whose vertices and crossings lie on a 2^-7 grid
// are stored exactly, so the integrals agree to double rounding of the sums: 1e-9 relative
// (plus 1e-15 absolute for integrals near zero) is far above what summing a few hundred
// terms can lose (~1e-13).
#include <areal/areal.hpp>
#include <areal/format/reader.hpp>
#include <areal/packer/vector_pack.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "vector_test_util.hpp"

namespace areal::vtest {
namespace {

/// Random axis-aligned and 45-degree shapes on a 2^-6 grid, some translucent, nested in a
/// translucent layer, both fill rules: crossings of such edges stay on a 2^-7 grid.
VectorScene grid_scene(std::uint32_t seed, int shapes) {
    std::mt19937 rng(seed);
    auto g = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng) / 64.0; };
    VectorScene sc;
    sc.layers.resize(2);
    sc.layers[1].opacity = 0.5;
    for (int i = 0; i < shapes; ++i) {
        const double x = g(-8, 60), y = g(-8, 60), w = g(2, 30), h = g(2, 30);
        std::vector<packer::SceneRing> rings;
        if (i % 3 == 2) {
            // A diamond (45-degree edges) around (x, y).
            rings.push_back({{x, y - w}, {x + w, y}, {x, y + w}, {x - w, y}});
        } else {
            rings.push_back(rect_ring(x, y, x + w, y + h));
        }
        if (i % 4 == 1) rings.push_back(rect_ring(x + w / 4, y + h / 4, x + w / 2, y + h / 2));
        const double a = (i % 2) ? 1.0 : 0.5;
        const auto rule = (i % 5 == 3) ? packer::FillRule::evenodd : packer::FillRule::nonzero;
        add_shape(sc, std::move(rings), premul(g(0, 64), g(0, 64), g(0, 64), a), rule,
                  i % 4 == 3 ? 1u : 0u);
    }
    sc.layers[0].items.push_back({packer::SceneItem::Kind::layer, 1});
    return sc;
}

TEST(VectorPack, SingleRectangleIsExact) {
    VectorScene sc;
    add_shape(sc, {rect_ring(0.25, 0.25, 0.75, 0.5)}, premul(1, 0, 0, 1));
    auto p = pack(sc);
    ASSERT_TRUE(p->texture);
    const Rgba all = rect_integral(*p->texture, 0, 0, 1, 1);
    EXPECT_DOUBLE_EQ(all.r, 0.125);
    EXPECT_DOUBLE_EQ(all.a, 0.125);
    const Rgba part = rect_integral(*p->texture, 0.5, 0.375, 0.875, 0.625);
    EXPECT_NEAR(part.r, 0.25 * 0.125, 1e-15);
    EXPECT_NEAR(part.g, 0.0, 1e-15);
}

TEST(VectorPack, RandomRectanglesMatchTheSlabReference) {
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        const VectorScene sc = grid_scene(seed, 14);
        packer::VectorPackOptions opt;
        opt.leaf_budget = 4;
        auto p = pack(sc, opt);
        ASSERT_TRUE(p->texture);
        // The scene must exercise the tree: several levels, vector and uniform leaves.
        EXPECT_GE(p->summary.tree_depth, 2u);
        EXPECT_GT(p->summary.vector_leaves, 10u);
        EXPECT_GT(p->summary.uniform_leaves, 10u);
        RecordProperty("nodes" + std::to_string(seed), int(p->summary.node_count));
        std::mt19937 rng(seed * 7919u);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int k = 0; k < 12; ++k) {
            double x0 = u(rng), x1 = u(rng), y0 = u(rng), y1 = u(rng);
            if (x1 < x0) std::swap(x0, x1);
            if (y1 < y0) std::swap(y0, y1);
            const Col want = integrate(sc, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
            expect_close(rect_integral(*p->texture, x0, y0, x1, y1), want, 1e-9, "rect");
        }
    }
}

TEST(VectorPack, RandomQuadsMatchTheSlabReference) {
    for (std::uint32_t seed : {4u, 5u}) {
        const VectorScene sc = grid_scene(seed, 12);
        auto p = pack(sc);
        ASSERT_TRUE(p->texture);
        std::mt19937 rng(seed * 104729u);
        std::uniform_real_distribution<double> u(0.02, 0.98);
        for (int k = 0; k < 10; ++k) {
            // A convex quad: four points at increasing angles around a centre, either way.
            const double cx = u(rng), cy = u(rng);
            std::vector<ScenePoint> q;
            for (int i = 0; i < 4; ++i) {
                const double ang = (k % 2 ? -1 : 1) * (i * 1.5707963 + 0.7 * u(rng));
                const double r = 0.02 + 0.3 * u(rng);
                q.push_back({std::clamp(cx + r * std::cos(ang), 0.0, 1.0),
                             std::clamp(cy + r * std::sin(ang), 0.0, 1.0)});
            }
            expect_close(quad_exact(*p->texture, q), integrate(sc, q), 1e-9, "quad");
        }
    }
}

}  // namespace
}  // namespace areal::vtest
