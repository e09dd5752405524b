// Hard cases of composition and the vector leaf, each with its expected behaviour stated.
#include <areal/format/vgeo.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include "vector_test_util.hpp"

namespace areal::vtest {
namespace {

using packer::FillRule;
using packer::SceneRing;

const SceneColor RED = premul(1, 0, 0, 1);
const SceneColor BLUE = premul(0, 0, 1, 1);

/// A five-pointed star drawn in one stroke: its centre pentagon has winding 2.
SceneRing pentagram(double cx, double cy, double r) {
    SceneRing ring;
    for (int i = 0; i < 5; ++i) {
        const double ang = -1.5707963267948966 + i * 2.5132741228718345;  // 144 degrees
        ring.push_back({cx + r * std::cos(ang), cy + r * std::sin(ang)});
    }
    return ring;
}

Col full(const VectorScene& sc) { return integrate(sc, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}); }

// Self-intersecting path: nonzero fills the centre pentagon (winding 2), evenodd leaves it
// empty; the points of the star are filled under both. The integrals match the reference.
TEST(VectorHardCases, SelfIntersectingUnderBothRules) {
    for (FillRule rule : {FillRule::nonzero, FillRule::evenodd}) {
        VectorScene sc;
        add_shape(sc, {pentagram(0.5, 0.5, 0.4)}, RED, rule);
        auto p = pack(sc);
        ASSERT_TRUE(p->texture);
        const Rgba centre = rect_integral(*p->texture, 0.49, 0.49, 0.51, 0.51);
        EXPECT_NEAR(centre.r / 4e-4, rule == FillRule::nonzero ? 1.0 : 0.0, 1e-9);
        // The tip of the top point, just below (0.5, 0.1): filled under both rules.
        const Rgba tip = rect_integral(*p->texture, 0.499, 0.13, 0.501, 0.132);
        EXPECT_NEAR(tip.r / 4e-6, 1.0, 1e-9);
        // Vertices and crossings are irrational: rounded to double (2^-53 relative), the
        // area moves by about perimeter x 1e-16; 1e-12 relative is far above that.
        expect_close(rect_integral(*p->texture, 0, 0, 1, 1), full(sc), 1e-12, "star");
    }
}

// A zero-area subpath (there and back along a line) and a zero-area shape change nothing:
// the file is byte-identical to the one without them.
TEST(VectorHardCases, ZeroAreaSubpathsChangeNothing) {
    VectorScene plain;
    add_shape(plain, {rect_ring(0.125, 0.25, 0.5, 0.75)}, RED);
    VectorScene with = plain;
    with.shapes[0].rings.push_back({{0.2, 0.1}, {0.9, 0.8}, {0.2, 0.1}});
    add_shape(with, {{{0.1, 0.1}, {0.9, 0.9}, {0.5, 0.5}}}, BLUE);  // collinear: no area
    EXPECT_EQ(pack(plain)->bytes, pack(with)->bytes);
}

// Coincident edges of different colours: red [0.25, 0.5] and blue [0.5, 0.75] share x = 0.5;
// a sliver of width 2e-9 straddling it is exactly half red, half blue. A blue copy painted
// over the red one (all edges duplicated) leaves only blue.
TEST(VectorHardCases, CoincidentEdgesOfDifferentColours) {
    VectorScene sc;
    add_shape(sc, {rect_ring(0.25, 0.25, 0.5, 0.75)}, RED);
    add_shape(sc, {rect_ring(0.5, 0.25, 0.75, 0.75)}, BLUE);
    auto p = pack(sc);
    const double h = 0.125, w = 1e-9;
    const Rgba s = rect_integral(*p->texture, 0.5 - w, 0.375, 0.5 + w, 0.375 + h);
    EXPECT_NEAR(s.r / (w * h), 1.0, 1e-6);
    EXPECT_NEAR(s.b / (w * h), 1.0, 1e-6);
    EXPECT_NEAR(s.a / (2 * w * h), 1.0, 1e-6);

    VectorScene dup;
    add_shape(dup, {rect_ring(0.25, 0.25, 0.5, 0.75)}, RED);
    add_shape(dup, {rect_ring(0.25, 0.25, 0.5, 0.75)}, BLUE);
    const Rgba all = rect_integral(*pack(dup)->texture, 0, 0, 1, 1);
    EXPECT_EQ(all.r, 0.0);
    EXPECT_DOUBLE_EQ(all.b, 0.125);
}

// No seam between abutting shapes of one colour: two halves pack to the very same file as
// the whole (the shared edge separates equal colours, so it is no boundary at all).
TEST(VectorHardCases, NoSeamBetweenAbuttingSameColourShapes) {
    VectorScene halves, whole;
    add_shape(halves, {rect_ring(0.25, 0.25, 0.5, 0.75)}, RED);
    add_shape(halves, {rect_ring(0.5, 0.25, 0.75, 0.75)}, RED);
    add_shape(halves, {{{0.3, 0.1}, {0.7, 0.1}, {0.5, 0.25}}}, RED);  // abuts along y = 0.25?
    add_shape(whole, {{{0.25, 0.25}, {0.5, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}}}, RED);
    add_shape(whole, {{{0.3, 0.1}, {0.7, 0.1}, {0.5, 0.25}}}, RED);
    auto a = pack(halves), b = pack(whole);
    EXPECT_EQ(a->bytes, b->bytes);
    const Rgba seam = rect_integral(*a->texture, 0.5 - 1e-9, 0.3, 0.5 + 1e-9, 0.7);
    EXPECT_NEAR(seam.r / (2e-9 * 0.4), 1.0, 1e-6);
}

// A hairline far thinner than a finest square (1e-7 against 2^-16 = 1.5e-5) keeps its exact
// area: leaf coordinates are doubles relative to the leaf, so the 1e-7 width keeps about 9
// significant digits wherever the leaf is (1e-8 relative bounds its rounding).
TEST(VectorHardCases, HairlineThinnerThanAFinestSquare) {
    VectorScene sc;
    const double x0 = 0.3, w = 1e-7;
    add_shape(sc, {{{x0, 0.1}, {x0 + w, 0.1}, {x0 + w + 0.5, 0.9}, {x0 + 0.5, 0.9}}}, RED);
    auto p = pack(sc);
    EXPECT_EQ(p->summary.max_level, 16);
    const Rgba all = rect_integral(*p->texture, 0, 0, 1, 1);
    EXPECT_NEAR(all.r / (w * 0.8), 1.0, 1e-8);
    expect_close(all, full(sc), 1e-8, "hairline");
}

// Shapes far outside the viewport are clipped away (an empty texture); a huge shape around
// the viewport (coordinates 1e300) makes it uniform. Long double clipping keeps the
// crossing points finite and right.
TEST(VectorHardCases, ShapesFarOutsideTheViewport) {
    VectorScene out;
    add_shape(out, {rect_ring(1e6, 1e6, 2e6, 2e6)}, RED);
    add_shape(out, {rect_ring(-1e300, 2, 1e300, 1e300)}, RED);
    auto p = pack(out);
    EXPECT_EQ(p->summary.node_count, 1u);
    EXPECT_EQ(rect_integral(*p->texture, 0, 0, 1, 1).r, 0.0);

    VectorScene around;
    add_shape(around, {rect_ring(-1e300, -1e300, 1e300, 1e300)}, BLUE);
    auto q = pack(around);
    EXPECT_EQ(q->summary.node_count, 1u);
    EXPECT_EQ(rect_integral(*q->texture, 0, 0, 1, 1).b, 1.0);

    // A thin triangle from far away whose tip enters the square (a sliver 1.25e-13 high at
    // u = 0, area 6.25e-14): kept, to the rounding of its two clipped vertices to double
    // (2^-54 each, over a width of 0.5: at most 2 x 0.5 x 0.5 x 5.6e-17 < 3e-17 absolute; the
    // reference clips nothing).
    VectorScene tip;
    add_shape(tip, {{{-1e12, 0.25}, {0.5, 0.5}, {-1e12, 0.75}}}, RED);
    expect_close(rect_integral(*pack(tip)->texture, 0, 0, 1, 1), full(tip), 0, "tip", 3e-17);
}

// Nested layers: a half-opaque group inside a half-opaque group, over a red base; matches
// the recursive reference composition.
TEST(VectorHardCases, NestedLayers) {
    VectorScene sc;
    sc.layers.resize(3);
    sc.layers[1].opacity = 0.5;
    sc.layers[2].opacity = 0.5;
    add_shape(sc, {rect_ring(0, 0, 1, 1)}, RED, FillRule::nonzero, 0);
    sc.layers[0].items.push_back({packer::SceneItem::Kind::layer, 1});
    add_shape(sc, {rect_ring(0.25, 0.25, 0.75, 0.75)}, BLUE, FillRule::nonzero, 1);
    sc.layers[1].items.push_back({packer::SceneItem::Kind::layer, 2});
    add_shape(sc, {rect_ring(0.5, 0.5, 1, 1)}, premul(0, 1, 0, 1), FillRule::nonzero, 2);
    add_shape(sc, {rect_ring(0.375, 0.375, 0.625, 0.625)}, premul(0, 1, 0, 0.5), FillRule::nonzero,
              2);
    auto p = pack(sc);
    expect_close(rect_integral(*p->texture, 0, 0, 1, 1), full(sc), 1e-12, "layers");
    // Inside all three: blue at 1/2 over red, then (green over green/2) at 1/4.
    const Col c = point_color(sc, 0.55, 0.55);
    const Rgba got = rect_integral(*p->texture, 0.54, 0.54, 0.56, 0.56);
    expect_close({got.r / 4e-4, got.g / 4e-4, got.b / 4e-4, got.a / 4e-4}, c, 1e-12, "point");
}

// Magnification: a rectangle 1/1000 of a finest square's side straddling a diagonal edge
// integrates to the exact coverage. The edge x + y = 1 crosses every square boundary at
// dyadic points, so the stored segments are exactly the edge. A fan of other edges through
// the same region (a second triangle) forces leaves down to the finest level there.
TEST(VectorHardCases, MagnifiedRectangleOnAnEdgeIsExact) {
    VectorScene sc;
    add_shape(sc, {{{0, 0}, {1, 0}, {0, 1}}}, RED);
    // Small squares beside the line (their centres 0.0021 from it, half-diagonals 0.0014).
    for (int k = -10; k <= 10; ++k) {
        const double cx = 0.3 + 0.001 * k, cy = 0.7 - 0.001 * k + 0.003;
        add_shape(sc, {rect_ring(cx - 0.001, cy - 0.001, cx + 0.001, cy + 0.001)},
                  premul(0, 0, 1, 0.5));
    }
    packer::VectorPackOptions opt;
    opt.max_level = 12;
    opt.leaf_budget = 2;
    auto p = pack(sc, opt);
    EXPECT_EQ(p->summary.tree_depth, 12u);
    const double s = std::ldexp(1.0, -12) / 1000;
    for (double offset : {0.0, 0.25, -0.4}) {
        // Centre on the line at x = 0.3 + offset * s; the line cuts the square diagonally.
        const double cx = 0.3 + offset * s, cy = 1 - cx;
        const double x0 = cx - s / 2, y0 = cy - s / 2;
        // The line passes through the square's centre: exactly half of it is in the red
        // triangle (the blue squares stay 0.0007 away from the line).
        const Rgba got = rect_integral(*p->texture, x0, y0, x0 + s, y0 + s);
        EXPECT_NEAR(got.r / (s * s), 0.5, 1e-9) << offset;
    }
}

// Determinism: 1 thread and all threads give byte-identical files (the scene is large
// enough that subtrees are built in parallel).
TEST(VectorHardCases, OneAndAllThreadsGiveTheSameBytes) {
    VectorScene sc;
    for (int i = 0; i < 400; ++i) {
        const double x = (i % 20) / 20.0, y = (i / 20) / 20.0;
        add_shape(sc, {{{x + 0.01, y + 0.01}, {x + 0.045, y + 0.02}, {x + 0.03, y + 0.047}}},
                  premul(0.05 * (i % 20), 0.5, 1, 0.5 + 0.025 * (i % 20)));
    }
    packer::VectorPackOptions one, all;
    one.threads = 1;
    all.threads = int(std::max(2u, std::thread::hardware_concurrency()));
    auto a = pack(sc, one), b = pack(sc, all);
    EXPECT_GT(a->summary.segments, 1000u);
    EXPECT_EQ(a->bytes, b->bytes);
}

}  // namespace
}  // namespace areal::vtest
