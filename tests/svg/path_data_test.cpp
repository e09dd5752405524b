// The path data grammar, item by item (SVG 1.1 8.3 and its BNF): every command in both
// cases, implicit repeats, number forms, packed arc flags, separators, errors.
#include <gtest/gtest.h>

#include <cmath>

#include "number_scan.hpp"
#include "path_data.hpp"

namespace areal::packer::svg {
namespace {

using K = PathSegment::Kind;

Path parse_ok(const char* d) {
    PathDataResult r = parse_path_data(d, 1000000);
    EXPECT_EQ(r.error, "") << d;
    return std::move(r.path);
}

void expect_point(Vec2 p, double x, double y) {
    EXPECT_NEAR(p.x, x, 1e-12);
    EXPECT_NEAR(p.y, y, 1e-12);
}

TEST(SvgNumbers, TheNumberGrammar) {
    struct Case {
        const char* text;
        std::vector<double> values;
    };
    const Case cases[] = {
        {"1e-3", {1e-3}}, {".5.5", {0.5, 0.5}},   {"-1-2", {-1, -2}},        {"+3.", {3}},
        {"1E+2", {100}},  {"6.02e23", {6.02e23}}, {"0.5e-1.5", {0.05, 0.5}}, {"1e-400", {0}},
        {"-.25", {-0.25}}};
    for (const Case& c : cases) {
        NumberScanner s(c.text);
        std::vector<double> got;
        double v = 0;
        while (s.number(v)) got.push_back(v);
        EXPECT_TRUE(s.at_end()) << c.text;
        ASSERT_EQ(got.size(), c.values.size()) << c.text;
        for (std::size_t i = 0; i < got.size(); ++i)
            EXPECT_DOUBLE_EQ(got[i], c.values[i]) << c.text;
    }
    double v = 0;
    EXPECT_FALSE(NumberScanner("1e309").number(v));  // overflow is an error, not infinity
    EXPECT_FALSE(NumberScanner("NaN").number(v));
    EXPECT_FALSE(NumberScanner("inf").number(v));
    EXPECT_FALSE(NumberScanner(".").number(v));
    EXPECT_FALSE(NumberScanner("-").number(v));
    NumberScanner em("1em");
    EXPECT_TRUE(em.number(v));
    EXPECT_EQ(em.rest(), "em");  // "1e" is not an exponent without digits
}

TEST(SvgPathData, AbsoluteAndRelativeLines) {
    const Path p = parse_ok("M10 20 L30 40 l5 5 H100 h-10 V0 v7 Z m1 1 l1 0");
    ASSERT_EQ(p.subpaths.size(), 2u);
    const SubPath& s = p.subpaths[0];
    expect_point(s.start, 10, 20);
    ASSERT_EQ(s.segments.size(), 6u);
    expect_point(s.segments[0].p[0], 30, 40);
    expect_point(s.segments[1].p[0], 35, 45);
    expect_point(s.segments[2].p[0], 100, 45);
    expect_point(s.segments[3].p[0], 90, 45);
    expect_point(s.segments[4].p[0], 90, 0);
    expect_point(s.segments[5].p[0], 90, 7);
    EXPECT_TRUE(s.closed);
    // After Z the current point is the subpath start: m1 1 is relative to (10, 20).
    expect_point(p.subpaths[1].start, 11, 21);
    expect_point(p.subpaths[1].segments[0].p[0], 12, 21);
}

TEST(SvgPathData, ImplicitRepeatsAndMovetoLineto) {
    // Extra pairs after M are L, after m are l (8.3.2); repeated C arguments repeat C.
    const Path p = parse_ok("M0 0 10 0 10 10 m1 1 2 2 C1 1 2 2 3 3 4 4 5 5 6 6");
    ASSERT_EQ(p.subpaths.size(), 2u);
    ASSERT_EQ(p.subpaths[0].segments.size(), 2u);
    expect_point(p.subpaths[0].segments[1].p[0], 10, 10);
    expect_point(p.subpaths[1].start, 11, 11);
    ASSERT_EQ(p.subpaths[1].segments.size(), 3u);
    expect_point(p.subpaths[1].segments[0].p[0], 13, 13);
    EXPECT_EQ(p.subpaths[1].segments[1].kind, K::cubic);
    EXPECT_EQ(p.subpaths[1].segments[2].kind, K::cubic);
    expect_point(p.subpaths[1].segments[2].p[2], 6, 6);
}

TEST(SvgPathData, SeparatorsAnywhereLegal) {
    const Path a = parse_ok("M 1,2 L 3 , 4,5,6");
    const Path b = parse_ok("M1,2L3,4,5,6");
    const Path c = parse_ok("  \n\tM1 2\r\nL3\t4 5 6  ");
    for (const Path* p : {&a, &b, &c}) {
        ASSERT_EQ(p->subpaths.size(), 1u);
        ASSERT_EQ(p->subpaths[0].segments.size(), 2u);
        expect_point(p->subpaths[0].segments[1].p[0], 5, 6);
    }
    const Path d = parse_ok("M.5.5-1-2");  // compact numbers
    expect_point(d.subpaths[0].start, 0.5, 0.5);
    expect_point(d.subpaths[0].segments[0].p[0], -1, -2);
}

TEST(SvgPathData, SmoothCurvesReflectTheirControlPoints) {
    const Path p = parse_ok("M0 0 C10 0 20 10 20 20 S30 40 40 40 s10 0 10 10");
    const auto& seg = p.subpaths[0].segments;
    ASSERT_EQ(seg.size(), 3u);
    expect_point(seg[1].p[0], 20, 30);  // reflection of (20,10) about (20,20)
    expect_point(seg[1].p[1], 30, 40);
    expect_point(seg[2].p[0], 50, 40);  // reflection of (30,40) about (40,40)
    expect_point(seg[2].p[1], 50, 40);
    expect_point(seg[2].p[2], 50, 50);
    // S after a non-cubic: the first control point is the current point.
    const Path q = parse_ok("M0 0 L10 0 S20 10 30 0");
    expect_point(q.subpaths[0].segments[1].p[0], 10, 0);
    const Path t = parse_ok("M0 0 Q10 10 20 0 T40 0 t20 0");
    const auto& ts = t.subpaths[0].segments;
    ASSERT_EQ(ts.size(), 3u);
    expect_point(ts[1].p[0], 30, -10);
    expect_point(ts[2].p[0], 50, 10);
    expect_point(ts[2].p[1], 60, 0);
    const Path u = parse_ok("M0 0 L5 5 T10 0");  // T after a non-quadratic
    expect_point(u.subpaths[0].segments[1].p[0], 5, 5);
    const Path r = parse_ok("m0 0 q10 10 20 0 c1 1 2 2 3 3");
    expect_point(r.subpaths[0].segments[1].p[2], 23, 3);
}

TEST(SvgPathData, ArcFlagsWrittenTogether) {
    const Path a = parse_ok("M0 0 a1 1 0 00 1 1");
    const Path b = parse_ok("M0 0 a1,1,0,0,0,1,1");
    const Path c = parse_ok("M0 0a1 1 0 001 1");  // flags and the x coordinate packed
    for (const Path* p : {&a, &b, &c}) {
        ASSERT_EQ(p->subpaths.size(), 1u);
        ASSERT_EQ(p->subpaths[0].segments.size(), 1u);
        EXPECT_EQ(p->subpaths[0].segments[0].kind, K::arc);
        expect_point(p->subpaths[0].segments[0].end_point(), 1, 1);
    }
    EXPECT_NEAR(a.subpaths[0].segments[0].dtheta, c.subpaths[0].segments[0].dtheta, 0);
    PathDataResult bad = parse_path_data("M0 0 a1 1 0 2 0 1 1", 100);  // a flag must be 0 or 1
    EXPECT_NE(bad.error, "");
}

TEST(SvgPathData, DegenerateArcs) {
    // rx = 0: a straight line (F.6.6); identical endpoints: omitted (F.6.2).
    const Path p = parse_ok("M0 0 A0 5 0 0 1 10 0 A5 5 0 0 1 10 0");
    ASSERT_EQ(p.subpaths[0].segments.size(), 1u);
    EXPECT_EQ(p.subpaths[0].segments[0].kind, K::line);
}

TEST(SvgPathData, AnErrorKeepsThePathUpToIt) {
    PathDataResult r = parse_path_data("M10 10 L20 10 L20 20 L30 # L40 40", 100);
    EXPECT_NE(r.error, "");
    EXPECT_EQ(r.error_offset, 25u);  // the "#"
    ASSERT_EQ(r.path.subpaths.size(), 1u);
    EXPECT_EQ(r.path.subpaths[0].segments.size(), 2u);
    EXPECT_NE(parse_path_data("L10 10", 100).error, "");  // must start with a moveto
    EXPECT_TRUE(parse_path_data("L10 10", 100).path.subpaths.empty());
    EXPECT_NE(parse_path_data("M0 0 L1 NaN", 100).error, "");
    EXPECT_NE(parse_path_data("M0 0 L1 1e999", 100).error, "");
    EXPECT_NE(parse_path_data("M0 0 Z 5 5", 100).error, "");
    EXPECT_NE(parse_path_data("M0 0 X 5 5", 100).error, "");
    EXPECT_EQ(parse_path_data("", 100).error, "");
}

TEST(SvgPathData, SegmentLimit) {
    std::string d = "M0 0";
    for (int i = 0; i < 100; ++i) d += " L1 1";
    const PathDataResult r = parse_path_data(d, 50);
    EXPECT_NE(r.error.find("limit"), std::string::npos);
    EXPECT_EQ(r.path.segment_count(), 50u);
}

}  // namespace
}  // namespace areal::packer::svg
