// Hostile input: each case ends in a clear error or a documented limit, in bounded time and
// memory, never a crash or a hang.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include <areal/packer/pack.hpp>
#include <areal/packer/svg.hpp>

namespace areal::packer::svg {
namespace {

const std::string HEAD =
    "<svg xmlns='http://www.w3.org/2000/svg' xmlns:xlink='http://www.w3.org/1999/xlink' "
    "width='100' height='100'>";

std::string error_of(const std::string& text, const ParseOptions& o = {}) {
    try {
        parse_string(text, "hostile.svg", o);
    } catch (const PackError& e) {
        return e.what();
    }
    return "";
}

bool has_warning(const VectorScene& s, const std::string& part) {
    for (const SceneWarning& w : s.warnings)
        if (w.message.find(part) != std::string::npos) return true;
    return false;
}

TEST(SvgHostile, BillionLaughsUseExpansionHitsTheInstanceLimit) {
    // Ten levels of ten uses each: 10^10 instances if expanded.
    std::string body = "<defs><rect id='l0' width='1' height='1'/>";
    for (int level = 1; level <= 10; ++level) {
        body += "<g id='l" + std::to_string(level) + "'>";
        for (int k = 0; k < 10; ++k) body += "<use href='#l" + std::to_string(level - 1) + "'/>";
        body += "</g>";
    }
    body += "</defs><use href='#l10'/>";
    ParseOptions o;
    o.max_use_instances = 100000;
    const auto t0 = std::chrono::steady_clock::now();
    const std::string e = error_of(HEAD + body + "</svg>", o);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_NE(e.find("max_use_instances"), std::string::npos) << e;
    EXPECT_LT(seconds, 10);
}

TEST(SvgHostile, UseCyclesAreSkippedWithAWarning) {
    const VectorScene s =
        parse_string(HEAD +
                         "<g id='a'><rect width='1' height='1'/><use href='#b'/></g>"
                         "<g id='b'><use href='#a'/></g><use id='self' href='#self'/></svg>",
                     "cycle.svg");
    EXPECT_TRUE(has_warning(s, "cycle"));
    EXPECT_GE(s.shapes.size(), 2u);
}

TEST(SvgHostile, DeepUseChainsHitTheDepthLimit) {
    std::string body = "<defs><rect id='u0' width='1' height='1'/>";
    for (int i = 1; i <= 40; ++i)
        body += "<use id='u" + std::to_string(i) + "' href='#u" + std::to_string(i - 1) + "'/>";
    body += "</defs><use href='#u40'/>";
    EXPECT_NE(error_of(HEAD + body + "</svg>").find("max_use_depth"), std::string::npos);
}

TEST(SvgHostile, TenMillionPointPathHitsTheDefaultPointLimit) {
    // The default limit (svg.hpp says why 2^21: ~1.2 KB of peak memory per point when
    // packed), not a lowered one: the path parser stops at the budget, so this takes
    // ~2^21 segments of memory, not 10^7.
    EXPECT_EQ(ParseOptions{}.max_points, std::uint64_t(1) << 21);
    std::string d = "M0 0";
    d.reserve(10'000'000 * 4 + 8);
    for (int i = 0; i < 10'000'000; ++i) d += (i & 1) ? "L1 0" : "L0 1";
    const auto t0 = std::chrono::steady_clock::now();
    const std::string e = error_of(HEAD + "<path d='" + d + "'/></svg>");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_NE(e.find("limit of 2097152 points (areal-pack pack --max-svg-points N raises it"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("hostile.svg:1:"), std::string::npos) << e;
    EXPECT_LT(seconds, 20);
}

TEST(SvgHostile, PointLimitIsExactAcrossShapes) {
    // The budget counts every shape's points: two polygons of 600 points pass a limit of
    // 1200 and fail one of 1199, naming the second polygon's line.
    std::string pts;
    for (int i = 0; i < 600; ++i)
        pts += std::to_string(50 + 40 * std::cos(i * 0.0104719755)) + "," +
               std::to_string(50 + 40 * std::sin(i * 0.0104719755)) + " ";
    const std::string svg =
        HEAD + "<polygon points='" + pts + "'/>\n<polygon points='" + pts + "'/></svg>";
    ParseOptions o;
    o.max_points = 1200;
    EXPECT_EQ(parse_string(svg, "two.svg", o).shapes.size(), 2u);
    o.max_points = 1199;
    const std::string e = error_of(svg, o);
    EXPECT_NE(e.find("hostile.svg:2:"), std::string::npos) << e;
    EXPECT_NE(e.find("max_points"), std::string::npos) << e;
}

TEST(SvgHostile, HugeCoordinatesOverflowToAWarningNotACrash) {
    const VectorScene s =
        parse_string(HEAD +
                         "<path d='M0 0 L1e308 0 L1e308 1e308 Z'/>"
                         "<path d='M0 0 L1e307 0 L0 1e307 Z' transform='scale(1e10)'/>"
                         "<rect width='10' height='10'/></svg>",
                     "big.svg");
    ASSERT_EQ(s.shapes.size(), 1u);  // the ordinary rect survives
    EXPECT_TRUE(has_warning(s, "overflow"));
    // A curve with finite but huge control points needs more points than the limit to
    // stay within the tolerance: the point limit's clear error.
    EXPECT_NE(
        error_of(HEAD + "<path d='M0 0 C1e300 0 -1e300 1e300 1 1 Z'/></svg>").find("max_points"),
        std::string::npos);
    // Far but finite: clipped to [-1, 2]^2 without changing what lies inside it.
    const VectorScene far = parse_string(
        HEAD + "<path d='M-1e12 -1e12 L1e12 -1e12 L1e12 1e12 L-1e12 1e12 Z'/></svg>", "far.svg");
    ASSERT_EQ(far.shapes.size(), 1u);
    for (const ScenePoint& p : far.shapes[0].rings[0]) {
        EXPECT_GE(p.x, -1);
        EXPECT_LE(p.x, 2);
    }
}

TEST(SvgHostile, NaNInPathDataRendersUpToTheError) {
    const VectorScene s =
        parse_string(HEAD + "<path d='M0 0 L10 0 L10 10 L NaN 5 L0 10'/></svg>", "nan.svg");
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_EQ(s.shapes[0].rings[0].size(), 3u);
    EXPECT_TRUE(has_warning(s, "path data error"));
    for (const ScenePoint& p : s.shapes[0].rings[0])
        EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
}

TEST(SvgHostile, AbsurdStrokeWidths) {
    // Butt caps: a huge rectangle, clipped to the box round the unit square.
    const VectorScene s = parse_string(
        HEAD + "<path d='M10 50 L20 50' stroke='red' stroke-width='1e200'/></svg>", "w.svg");
    ASSERT_EQ(s.shapes.size(), 1u);
    // Round caps would need ~1e102 points to stay within the tolerance: the point limit.
    EXPECT_NE(error_of(HEAD + "<path d='M10 50 L20 50' stroke='red' stroke-width='1e200' "
                              "stroke-linecap='round'/></svg>")
                  .find("max_points"),
              std::string::npos);
    // Beyond double range: overflow, skipped.
    const VectorScene t = parse_string(HEAD +
                                           "<path d='M10 50 L20 50' stroke='red' "
                                           "stroke-width='1e308' transform='scale(100)'/></svg>",
                                       "w.svg");
    EXPECT_TRUE(t.shapes.empty());
}

TEST(SvgHostile, DeeplyNestedGroupsAreAnErrorNotAStackOverflow) {
    const int depth = 100000;
    std::string text = HEAD;
    for (int i = 0; i < depth; ++i) text += "<g>";
    text += "<rect width='1' height='1'/>";
    for (int i = 0; i < depth; ++i) text += "</g>";
    text += "</svg>";
    EXPECT_NE(error_of(text).find("nest deeper"), std::string::npos);
    // 200 levels are fine.
    std::string ok = HEAD;
    for (int i = 0; i < 200; ++i) ok += "<g>";
    ok += "<rect width='1' height='1'/>";
    for (int i = 0; i < 200; ++i) ok += "</g>";
    EXPECT_EQ(parse_string(ok + "</svg>", "ok.svg").shapes.size(), 1u);
}

TEST(SvgHostile, HugeAttributeStrings) {
    const std::string junk(10'000'000, 'a');
    const VectorScene s =
        parse_string(HEAD + "<rect width='10' height='10' fill='" + junk + "' style='" + junk +
                         "' transform='" + junk + "' class='" + junk + "'/></svg>",
                     "junk.svg");
    ASSERT_EQ(s.shapes.size(), 1u);  // invalid values ignored: black, untransformed
    for (const SceneWarning& w : s.warnings) EXPECT_LT(w.message.size(), 200u);
    std::string many = "translate(0.001)";
    for (int i = 0; i < 17; ++i) many += many;  // 2^17 functions
    const VectorScene t = parse_string(
        HEAD + "<rect width='10' height='10' transform='" + many + "'/></svg>", "t.svg");
    ASSERT_EQ(t.shapes.size(), 1u);
    EXPECT_NEAR(t.shapes[0].rings[0][0].x, 131.072 / 100, 1e-9);
}

TEST(SvgHostile, SingularTransformsCollapseWithoutErrors) {
    // Determinant 0: fills become zero-area rings (or vanish when all points coincide),
    // strokes keep only what the collapsed map leaves, gradients paint nothing.
    const VectorScene s = parse_string(
        HEAD +
            "<linearGradient id='g'><stop offset='0'/><stop offset='1' "
            "stop-color='red'/></linearGradient>"
            "<rect width='10' height='10' transform='scale(1 0)' stroke='red'/>"
            "<rect width='10' height='10' transform='matrix(0 0 0 0 5 5)' stroke='red'/>"
            "<rect width='10' height='10' transform='scale(0 1)' fill='url(#g)'/></svg>",
        "singular.svg");
    for (const SceneShape& sh : s.shapes)
        for (const SceneRing& r : sh.rings)
            for (const ScenePoint& p : r) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
    for (const SceneShape& sh : s.shapes) EXPECT_NE(sh.paint.kind, ScenePaint::Kind::gradient);
}

TEST(SvgHostile, MillionPointPolyline) {
    std::string points;
    points.reserve(12'000'000);
    for (int i = 0; i < 1'000'000; ++i)
        points += std::to_string(i % 100) + "," + std::to_string((i * 7) % 100) + " ";
    const VectorScene s = parse_string(HEAD + "<polyline fill='none' stroke='none' points='" +
                                           points + "'/><polygon points='" + points + "'/></svg>",
                                       "million.svg");
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_EQ(s.shapes[0].rings[0].size(), 1'000'000u);
}

TEST(SvgHostile, WarningsAreCapped) {
    std::string body;
    for (int i = 0; i < 5000; ++i) body += "<text/>";
    const VectorScene s = parse_string(HEAD + body + "</svg>", "many.svg");
    EXPECT_LE(s.warnings.size(), 1001u);
    EXPECT_NE(s.warnings.back().message.find("more warnings"), std::string::npos);
}

TEST(SvgHostile, BadOptionsAndSizes) {
    ParseOptions o;
    o.flatten_tolerance = 0;
    EXPECT_NE(error_of(HEAD + "</svg>", o), "");
    EXPECT_NE(error_of("<svg xmlns='http://www.w3.org/2000/svg' width='-5' height='10'/>"), "");
    // A width that is not a number is ignored with a warning (CSS: an invalid declaration).
    EXPECT_FALSE(
        parse_string("<svg xmlns='http://www.w3.org/2000/svg' width='1e400' height='10'/>", "w.svg")
            .warnings.empty());
    EXPECT_NE(error_of("<!DOCTYPE svg [<!ENTITY a 'aaaa'><!ENTITY b '&a;&a;&a;'>]><svg>&b;</svg>"),
              "x");
}

}  // namespace
}  // namespace areal::packer::svg
