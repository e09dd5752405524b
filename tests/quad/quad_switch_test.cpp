// The exact-when-cheaper switch of integrate_quad (QUAD_EXACT_CHEAPER; quad_integral.cpp,
// exact_is_cheaper): a footprint that crosses few texel lines is integrated exactly, a large
// one by the article's cover, and QuadOptions::cover_only always takes the cover.
#include "quad_test_util.hpp"

#include <gtest/gtest.h>

namespace areal::test {
namespace {

const PackedTexture& noise64() {
    static const PackedTexture t = make_texture(random_image(64, 64, 77));
    return t;
}

// Expected: a quad a fraction of a texel across, straddling a texel corner, at delta = 0.05
// takes the exact integral: the flag is set, no cover is built (set none), and the colour is
// bit for bit the exact mode's (the same computation). With cover_only the cover is built
// (set columns or rows, fragments > 0) and its colour is within delta * range (range 1: the
// fixture's channels lie in [0,1]) of the exact one.
TEST(ExactWhenCheaper, SmallFootprintIsExact) {
    const Texture& t = *noise64().texture;
    const double s = 1.0 / 64;
    const Quad q = {Vec2{10.6 * s, 20.7 * s}, Vec2{11.3 * s, 20.65 * s}, Vec2{11.35 * s, 21.4 * s},
                    Vec2{10.55 * s, 21.3 * s}};
    QuadResult x, a, c;
    ASSERT_EQ(exact(t, q, {}, &x), Status::ok);
    QuadOptions o;
    o.delta = 0.05;
    ASSERT_EQ(t.integrate_quad(q.data(), o, &a), Status::ok);
    EXPECT_TRUE(a.stats.flags & QUAD_EXACT_CHEAPER);
    EXPECT_EQ(a.stats.set, FragmentSet::none);
    EXPECT_EQ(a.stats.area_error, 0.0);
    EXPECT_EQ(a.color.r, x.color.r);
    EXPECT_EQ(a.color.g, x.color.g);
    EXPECT_EQ(a.color.b, x.color.b);
    EXPECT_EQ(a.color.a, x.color.a);
    o.cover_only = true;
    ASSERT_EQ(t.integrate_quad(q.data(), o, &c), Status::ok);
    EXPECT_FALSE(c.stats.flags & QUAD_EXACT_CHEAPER);
    EXPECT_NE(c.stats.set, FragmentSet::none);
    EXPECT_GT(c.stats.fragments, 0u);
    EXPECT_NEAR(c.color.r, x.color.r, 0.05);
    EXPECT_LE(c.stats.area_error, 0.05);
}

// Expected: a footprint 40 texels across and rotated crosses ~160 texel lines, far more than
// the few dozen fragments eq. (9) asks for at delta = 0.05, so the cover is used (no flag,
// a set chosen, fragments counted).
TEST(ExactWhenCheaper, LargeFootprintKeepsTheCover) {
    const Texture& t = *noise64().texture;
    const Quad q = {Vec2{0.1, 0.2}, Vec2{0.7, 0.1}, Vec2{0.8, 0.75}, Vec2{0.15, 0.8}};
    QuadOptions o;
    o.delta = 0.05;
    QuadResult r;
    ASSERT_EQ(t.integrate_quad(q.data(), o, &r), Status::ok);
    EXPECT_FALSE(r.stats.flags & QUAD_EXACT_CHEAPER);
    EXPECT_NE(r.stats.set, FragmentSet::none);
    EXPECT_GT(r.stats.fragments, 0u);
}

// Expected: on a one-colour image the colour is the constant, to rounding, whichever path the
// switch takes for a quad of 30 x 10 tiles.
TEST(ExactWhenCheaper, ConstantImageIsExactOnEitherPath) {
    Image img = constant_image(8, 8, Rgba{0.25, 0.5, 0.75, 1.0});
    const PackedTexture t = make_texture(img);
    const Quad q = {Vec2{0.1, 0.2}, Vec2{30.7, 0.1}, Vec2{30.8, 9.75}, Vec2{0.15, 9.8}};
    QuadOptions o;
    o.delta = 0.05;
    QuadResult r;
    ASSERT_EQ(t.texture->integrate_quad(q.data(), o, &r), Status::ok);
    // The fixture stores a raster table even for a constant image, so the switch decides by
    // crossings here: this quad is large, hence the cover; either way the colour is exact to
    // rounding (relative 1e-12: sums of a few hundred products of exact texel sums).
    EXPECT_NEAR(r.color.g, 0.5, 1e-12);
}

// Expected: clamp and border keep a quad's coordinates (no periodic reduction), and past 2^52
// a step of one tile is lost in double. Such a quad must not hang the exact integral's tile
// walk: integrate_quad answers through the cover (clamp: the edge row's colour, to rounding),
// integrate_quad_exact refuses with Status::unsupported. (A regression hung here forever.)
TEST(ExactWhenCheaper, HugeClampedCoordinatesDoNotHang) {
    const Texture& t = *noise64().texture;
    for (double y : {1e16, -1e16, 1e17}) {
        // 64 tiles tall: representable at 1e17 (an ulp there is 16), so not degenerate.
        const Quad q = {Vec2{0.25, y}, Vec2{0.75, y}, Vec2{0.75, y + 64}, Vec2{0.25, y + 64}};
        for (Wrap w : {Wrap::clamp, Wrap::border}) {
            QuadOptions o;
            o.wrap_v = w;
            o.border = {0.1, 0.2, 0.3, 0.4};
            QuadResult r;
            Error e;
            ASSERT_EQ(t.integrate_quad(q.data(), o, &r, &e), Status::ok) << e.message;
            EXPECT_FALSE(r.stats.flags & QUAD_EXACT_CHEAPER);
            if (w == Wrap::border) EXPECT_NEAR(r.color.g, 0.2, 1e-9);
            else EXPECT_TRUE(r.color.g >= 0.0 && r.color.g <= 1.0);
            EXPECT_EQ(t.integrate_quad_exact(q.data(), o, &r, &e), Status::unsupported) << y;
            EXPECT_FALSE(e.message.empty());
        }
    }
}

}  // namespace
}  // namespace areal::test
