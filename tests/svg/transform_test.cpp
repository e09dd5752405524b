// transform lists against closed forms, and viewBox / preserveAspectRatio.
#include <gtest/gtest.h>

#include <cmath>

#include "transform_parse.hpp"
#include "viewport.hpp"

namespace areal::packer::svg {
namespace {

constexpr double PI = 3.14159265358979323846;

void expect_affine(const Affine& m, double a, double b, double c, double d, double e, double f) {
    EXPECT_NEAR(m.a, a, 1e-12);
    EXPECT_NEAR(m.b, b, 1e-12);
    EXPECT_NEAR(m.c, c, 1e-12);
    EXPECT_NEAR(m.d, d, 1e-12);
    EXPECT_NEAR(m.e, e, 1e-12);
    EXPECT_NEAR(m.f, f, 1e-12);
}

Affine parsed(const char* text) {
    Affine m;
    EXPECT_TRUE(parse_transform(text, m)) << text;
    return m;
}

TEST(SvgTransform, EachFunction) {
    expect_affine(parsed("matrix(1 2 3 4 5 6)"), 1, 2, 3, 4, 5, 6);
    expect_affine(parsed("translate(5)"), 1, 0, 0, 1, 5, 0);
    expect_affine(parsed("translate(5,-6)"), 1, 0, 0, 1, 5, -6);
    expect_affine(parsed("scale(2)"), 2, 0, 0, 2, 0, 0);
    expect_affine(parsed("scale(2 3)"), 2, 0, 0, 3, 0, 0);
    const double c = std::cos(30 * PI / 180), s = std::sin(30 * PI / 180);
    expect_affine(parsed("rotate(30)"), c, s, -s, c, 0, 0);
    expect_affine(parsed("rotate(90)"), 0, 1, -1, 0, 0, 0);
    EXPECT_EQ(parsed("rotate(90)").a, 0.0);  // exact quarter turns
    expect_affine(parsed("skewX(45)"), 1, 0, 1, 1, 0, 0);
    expect_affine(parsed("skewY(30)"), 1, std::tan(30 * PI / 180), 0, 1, 0, 0);
}

TEST(SvgTransform, RotateAboutACentreFixesTheCentre) {
    const Affine m = parsed("rotate(37, 10, 20)");
    const Vec2 p = m.apply({10, 20});
    EXPECT_NEAR(p.x, 10, 1e-12);
    EXPECT_NEAR(p.y, 20, 1e-12);
    // Closed form: translate(10,20) rotate(37) translate(-10,-20) applied to (11, 20).
    const Vec2 q = m.apply({11, 20});
    EXPECT_NEAR(q.x, 10 + std::cos(37 * PI / 180), 1e-12);
    EXPECT_NEAR(q.y, 20 + std::sin(37 * PI / 180), 1e-12);
}

TEST(SvgTransform, ListsComposeLeftToRight) {
    // "translate(10) scale(2)": a point is scaled first, then translated.
    const Vec2 p = parsed("translate(10) scale(2)").apply({1, 1});
    EXPECT_NEAR(p.x, 12, 1e-12);
    EXPECT_NEAR(p.y, 2, 1e-12);
    const Vec2 q = parsed("scale(2),translate(10)").apply({1, 1});
    EXPECT_NEAR(q.x, 22, 1e-12);
    const Vec2 r = parsed(" rotate(90)translate(1,0) ").apply({0, 0});
    EXPECT_NEAR(r.x, 0, 1e-12);
    EXPECT_NEAR(r.y, 1, 1e-12);
    expect_affine(parsed(""), 1, 0, 0, 1, 0, 0);
}

TEST(SvgTransform, SyntaxErrorsAreRejected) {
    Affine m;
    for (const char* bad : {"translate(", "scale()", "matrix(1 2 3)", "rotate(1 2)", "skew(3)",
                            "translate(1 2 3)", "translate 1 2", "translate(1,,2)", "scale(1) x"})
        EXPECT_FALSE(parse_transform(bad, m)) << bad;
}

TEST(SvgTransform, InverseAndStretch) {
    const Affine m = parsed("matrix(2 1 -1 3 5 7)");
    const Vec2 p = (m.inverse() * m).apply({3, -4});
    EXPECT_NEAR(p.x, 3, 1e-12);
    EXPECT_NEAR(p.y, -4, 1e-12);
    EXPECT_NEAR(parsed("scale(3 0.5) rotate(20)").max_stretch(), 3, 1e-12);
}

TEST(SvgViewport, PreserveAspectRatio) {
    const ViewBox vb{0, 0, 100, 50};
    AspectRatio ar;
    ASSERT_TRUE(parse_aspect_ratio("xMidYMid meet", ar));
    // 100 x 50 into 200 x 200: scale 2, centred vertically (50 down).
    expect_affine(view_box_transform(vb, ar, 200, 200), 2, 0, 0, 2, 0, 50);
    ASSERT_TRUE(parse_aspect_ratio("xMinYMax", ar));
    expect_affine(view_box_transform(vb, ar, 200, 200), 2, 0, 0, 2, 0, 100);
    ASSERT_TRUE(parse_aspect_ratio("xMaxYMin slice", ar));
    expect_affine(view_box_transform(vb, ar, 200, 200), 4, 0, 0, 4, -200, 0);
    ASSERT_TRUE(parse_aspect_ratio("none", ar));
    expect_affine(view_box_transform({10, 20, 100, 50}, ar, 200, 200), 2, 0, 0, 4, -20, -80);
    ASSERT_TRUE(parse_aspect_ratio("defer xMidYMid", ar));
    EXPECT_FALSE(parse_aspect_ratio("xmidymid", ar));
    EXPECT_FALSE(parse_aspect_ratio("xMidYMid cover", ar));
    ViewBox b;
    EXPECT_TRUE(parse_view_box("0,0 10 20", b));
    EXPECT_EQ(b.height, 20);
    EXPECT_FALSE(parse_view_box("0 0 10", b));
}

}  // namespace
}  // namespace areal::packer::svg
