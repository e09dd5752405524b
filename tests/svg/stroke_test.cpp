// Stroke outlines against closed-form areas. The union a stroke covers is measured by
// scanlines over the rings' own winding numbers (area_support.hpp), independently of the
// stroker; where the rings cannot overlap the shoelace sum must agree with it too.
#include <gtest/gtest.h>

#include <cmath>

#include <areal/packer/svg.hpp>

#include "area_support.hpp"

namespace areal::packer::svg {
namespace {

constexpr double PI = 3.14159265358979323846;
using test::scanline_area;
using test::signed_area;

/// A 100 x 100 viewport: texture area = user area / 1e4.
VectorScene stroke_scene(const std::string& attrs, double tol = 1e-5) {
    ParseOptions o;
    o.flatten_tolerance = tol;
    return parse_string(
        "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'><path fill='none' "
        "stroke='black' " +
            attrs + "/></svg>",
        "stroke.svg", o);
}

double union_area(const VectorScene& s) {
    EXPECT_EQ(s.shapes.size(), 1u);
    if (s.shapes.empty()) return 0;
    return scanline_area(s.shapes[0], -1, 2, 60000) * 1e4;  // back to user units
}

TEST(SvgStroke, ButtCappedStraightStrokeIsWidthTimesLength) {
    const VectorScene s = stroke_scene("d='M10 50 L60 50' stroke-width='10'");
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_EQ(s.shapes[0].rule, FillRule::nonzero);
    EXPECT_NEAR(signed_area(s.shapes[0]) * 1e4, 500, 1e-9);  // positive orientation
    EXPECT_NEAR(union_area(s), 500, 0.01);
}

TEST(SvgStroke, CapsAddTheirClosedForms) {
    const double w = 10, L = 50;
    // The round caps' chords lose at most tol x arc length (1e-5 texture = 1e-3 user).
    const double round = w * L + PI * w * w / 4;
    EXPECT_NEAR(
        union_area(stroke_scene("d='M10 50 L60 50' stroke-width='10' stroke-linecap='round'")),
        round, PI * w * 1e-3 + 0.01);
    EXPECT_NEAR(
        union_area(stroke_scene("d='M10 50 L60 50' stroke-width='10' stroke-linecap='square'")),
        w * (L + w), 0.01);
}

TEST(SvgStroke, JoinsAtARightAngle) {
    // (0,0)-(L,0)-(L,L) shifted by 20: two w x (L + w/2) rectangles overlapping in w x w.
    const double w = 10, L = 50;
    const std::string d = "d='M20 20 L70 20 L70 70' stroke-width='10' ";
    EXPECT_NEAR(union_area(stroke_scene(d + "stroke-linejoin='miter'")), 2 * L * w, 0.01);
    EXPECT_NEAR(union_area(stroke_scene(d + "stroke-linejoin='bevel'")), 2 * L * w - w * w / 8,
                0.01);
    EXPECT_NEAR(union_area(stroke_scene(d + "stroke-linejoin='round'")),
                2 * L * w - w * w / 4 + PI * w * w / 16, 0.01 + w * 1e-3);
    // The miter of a right angle is sqrt(2) times the width: over a limit of 1.4 it bevels.
    EXPECT_NEAR(union_area(stroke_scene(d + "stroke-miterlimit='1.4'")), 2 * L * w - w * w / 8,
                0.01);
    EXPECT_NEAR(union_area(stroke_scene(d + "stroke-miterlimit='1.5'")), 2 * L * w, 0.01);
}

TEST(SvgStroke, ClosedSquareOutline) {
    // A closed square of side 40 with width 10 and miter joins: (40+10)^2 - (40-10)^2.
    EXPECT_NEAR(union_area(stroke_scene("d='M30 30 h40 v40 h-40 z' stroke-width='10'")),
                50 * 50 - 30 * 30, 0.01);
}

TEST(SvgStroke, SharpMiterTip) {
    // A spike: (10,50) -> (90,50) -> (10,60) at width 2 with a miter limit of 100: the
    // union is the stroke plus the miter triangle; check it against scanlines of an
    // independently built polygon of the same region is hard, so check the tip reaches
    // 1 / sin(theta / 2) x w / 2 beyond the vertex along the bisector.
    const VectorScene s =
        stroke_scene("d='M10 50 L90 50 L10 60' stroke-width='2' stroke-miterlimit='100'");
    ASSERT_EQ(s.shapes.size(), 1u);
    const double theta = std::atan2(10, 80);
    const double reach = 1 / std::sin(theta / 2);  // (w / 2 = 1)
    double max_x = 0;
    for (const SceneRing& r : s.shapes[0].rings)
        for (const ScenePoint& p : r) max_x = std::max(max_x, p.x * 100);
    const double bisector_x =
        std::cos(theta / 2);  // the bisector points back along -x at angle theta/2
    EXPECT_NEAR(max_x, 90 + reach * bisector_x, 1e-9);
}

TEST(SvgStroke, EllipsePenUnderNonUniformScale) {
    // Stroke in user space, then map: the area scales by the determinant (3 here), and a
    // horizontal line under scale(1 3) is 3w tall.
    const double w = 4, L = 20;
    auto scene = [&](const char* cap) {
        ParseOptions o;
        o.flatten_tolerance = 1e-5;
        return parse_string(
            std::string("<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'>"
                        "<g transform='translate(50 30) scale(1 3) rotate(30)'>"
                        "<path d='M-10 0 L10 0' fill='none' stroke='red' stroke-width='4' "
                        "stroke-linecap='") +
                cap + "'/></g></svg>",
            "pen.svg", o);
    };
    EXPECT_NEAR(union_area(scene("butt")), 3 * w * L, 0.01);
    EXPECT_NEAR(union_area(scene("round")), 3 * (w * L + PI * w * w / 4), 0.02);
    const VectorScene flat = parse_string(
        "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'><path d='M10 10 L50 10' "
        "stroke='red' stroke-width='4' transform='scale(1 3)'/></svg>",
        "pen2.svg");
    double y0 = 1e9, y1 = -1e9;
    for (const ScenePoint& p : flat.shapes.at(0).rings.at(0))
        y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    EXPECT_NEAR((y1 - y0) * 100, 12, 1e-9);
}

double dash_on_length(double total, std::vector<double> pattern, double offset) {
    // Independent reference: walk the pattern intervals.
    if (pattern.size() % 2) pattern.insert(pattern.end(), pattern.begin(), pattern.end());
    double period = 0;
    for (double p : pattern) period += p;
    double s = -std::fmod(offset, period);
    if (s > 0) s -= period;
    double on = 0;
    std::size_t i = 0;
    while (s < total) {
        const double e = s + pattern[i % pattern.size()];
        if (i % 2 == 0) on += std::max(0.0, std::min(e, total) - std::max(s, 0.0));
        s = e;
        ++i;
    }
    return on;
}

TEST(SvgStroke, Dashes) {
    const double w = 2;
    struct Case {
        const char* array;
        std::vector<double> pattern;
        double offset;
    };
    const Case cases[] = {{"10 5", {10, 5}, 0},
                          {"10,5", {10, 5}, 7},
                          {"5", {5}, 0},
                          {"3 1 2", {3, 1, 2}, 2.5},
                          {"10 5", {10, 5}, -4}};
    for (const Case& c : cases) {
        const VectorScene s =
            stroke_scene(std::string("d='M0 50 L100 50' stroke-width='2' stroke-dasharray='") +
                         c.array + "' stroke-dashoffset='" + std::to_string(c.offset) + "'");
        EXPECT_NEAR(union_area(s), w * dash_on_length(100, c.pattern, c.offset), 0.01) << c.array;
    }
    // All-zero and negative arrays: solid (SVG 1.1 11.4).
    EXPECT_NEAR(
        union_area(stroke_scene("d='M0 50 L100 50' stroke-width='2' stroke-dasharray='0 0'")), 200,
        0.01);
    // A dash through the start of a closed path continues round the corner (one miter).
    const VectorScene closed = stroke_scene(
        "d='M20 20 h60 v60 h-60 z' stroke-width='2' stroke-dasharray='200 40' "
        "stroke-dashoffset='20'");
    // On [0, 180) and [220, 240), which joins [0, 180) through the start vertex: one
    // stretch of length 200 with three right-angle miters, each adding its outer square
    // and losing its inner one, so exactly w x 200. Two butt ends there would lose 1.
    EXPECT_NEAR(union_area(closed), 2 * 200, 0.05);
}

TEST(SvgStroke, ZeroLengthSubpathsPerSvg) {
    EXPECT_NEAR(union_area(stroke_scene("d='M50 50 z' stroke-width='10' stroke-linecap='round'")),
                PI * 25, PI * 10 * 1e-3 + 0.01);
    EXPECT_NEAR(
        union_area(stroke_scene("d='M50 50 L50 50' stroke-width='10' stroke-linecap='square'")),
        100, 0.01);
    const VectorScene butt = stroke_scene("d='M50 50 z' stroke-width='10'");
    EXPECT_TRUE(butt.shapes.empty());
}

TEST(SvgStroke, EveryPieceWindsPositively) {
    // A self-overlapping curvy path with sharp turns: no point may have negative winding
    // (all pieces positive, so the nonzero union is right).
    const VectorScene s = stroke_scene(
        "d='M10 10 C90 10 10 90 90 90 L10 50 L90 20 Q50 100 20 80 A20 30 40 1 1 60 40 z' "
        "stroke-width='9' "
        "stroke-linejoin='miter' stroke-miterlimit='10'",
        1e-4);
    ASSERT_EQ(s.shapes.size(), 1u);
    int negative = 0, positive = 0;
    for (int j = 0; j < 300; ++j)
        for (int i = 0; i < 300; ++i) {
            const int w = test::winding(s.shapes[0], (i + 0.5) / 300, (j + 0.5) / 300);
            negative += w < 0;
            positive += w > 0;
        }
    EXPECT_EQ(negative, 0);
    EXPECT_GT(positive, 1000);
}

TEST(SvgStroke, MirroredTransformStillWindsPositively) {
    const VectorScene s = parse_string(
        "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'><path d='M10 50 L60 50' "
        "stroke='red' "
        "stroke-width='10' transform='matrix(-1 0 0 1 100 0)'/></svg>",
        "mirror.svg");
    EXPECT_NEAR(signed_area(s.shapes.at(0)) * 1e4, 500, 1e-9);
}

}  // namespace
}  // namespace areal::packer::svg
