// Colour values and the CSS cascade (presentation attribute < style attribute, inheritance,
// inherit, currentColor, invalid values ignored).
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include <cmath>

#include "colour_parse.hpp"
#include "named_colours.hpp"
#include "style.hpp"

namespace areal::packer::svg {
namespace {

void expect_colour(const char* text, double r, double g, double b, double a = 1) {
    EncodedColour c;
    ASSERT_TRUE(parse_colour(text, c)) << text;
    EXPECT_NEAR(c.r * 255, r, 1e-9) << text;
    EXPECT_NEAR(c.g * 255, g, 1e-9) << text;
    EXPECT_NEAR(c.b * 255, b, 1e-9) << text;
    EXPECT_NEAR(c.a, a, 1e-9) << text;
}

TEST(SvgColour, Forms) {
    expect_colour("#f80", 255, 136, 0);
    expect_colour("#F80C", 255, 136, 0, 204 / 255.0);
    expect_colour("#12abEF", 0x12, 0xab, 0xef);
    expect_colour("#12abef80", 0x12, 0xab, 0xef, 128 / 255.0);
    expect_colour("rgb(1, 2, 3)", 1, 2, 3);
    expect_colour("rgb(100%, 50%, 0%)", 255, 127.5, 0);
    expect_colour("rgba(10,20,30,0.25)", 10, 20, 30, 0.25);
    expect_colour("rgb(10 20 30 / 50%)", 10, 20, 30, 0.5);
    expect_colour("RGB(300, -5, 3)", 255, 0, 3);  // clamped
    expect_colour("  red ", 255, 0, 0);
    expect_colour("CornflowerBlue", 100, 149, 237);
    expect_colour("hsl(120, 100%, 50%)", 0, 255, 0);
    expect_colour("transparent", 0, 0, 0, 0);
    EncodedColour c;
    for (const char* bad : {"#12", "#12345", "#ggg", "rgb(1,2)", "rgb(1,2,3", "notacolour", "",
                            "rgb(1,2,3,4,5)", "url(#a)"})
        EXPECT_FALSE(parse_colour(bad, c)) << bad;
}

TEST(SvgColour, AllNamedColours) {
    // 147 SVG 1.1 keywords plus CSS Color 4's rebeccapurple, sorted for binary search.
    const std::size_t n = sizeof(NAMED_COLOURS) / sizeof(NAMED_COLOURS[0]);
    EXPECT_EQ(n, 148u);
    for (std::size_t i = 0; i < n; ++i) {
        if (i > 0) {
            EXPECT_LT(std::string(NAMED_COLOURS[i - 1].name), std::string(NAMED_COLOURS[i].name));
        }
        EncodedColour c;
        ASSERT_TRUE(parse_colour(NAMED_COLOURS[i].name, c));
        EXPECT_EQ(int(std::lround(c.r * 255)), int((NAMED_COLOURS[i].rgb >> 16) & 0xff));
    }
    // Spot checks against the SVG 1.1 recognised colour keyword table (4.4).
    expect_colour("lightgoldenrodyellow", 250, 250, 210);
    expect_colour("grey", 128, 128, 128);
    expect_colour("darkslategray", 47, 79, 79);
    expect_colour("yellowgreen", 154, 205, 50);
    expect_colour("aliceblue", 240, 248, 255);
}

ComputedStyle style_of(const char* xml, const char* path) {
    pugi::xml_document doc;
    EXPECT_TRUE(doc.load_string(xml));
    ComputedStyle s;
    const WarnFunction ignore = [](const std::string&) {};
    // Cascade along the path of element names from the root.
    pugi::xml_node n = doc.document_element();
    s = compute_style(n, ComputedStyle(), ignore);
    for (const char* p = path; *p; ++p) {
        n = n.child(std::string(1, *p).c_str());
        s = compute_style(n, s, ignore);
    }
    return s;
}

TEST(SvgStyle, StyleAttributeBeatsPresentationAttribute) {
    const ComputedStyle s = style_of(R"(<r fill="red" style="fill: blue; stroke-width:3"/>)", "");
    EXPECT_EQ(s.fill.kind, Paint::Kind::colour);
    EXPECT_EQ(s.fill.colour.b, 1.0);
    EXPECT_EQ(s.stroke_width.value, 3.0);
    const ComputedStyle t =
        style_of(R"(<r style="fill: blue !important; /* c */ fill-opacity: 50%"/>)", "");
    EXPECT_EQ(t.fill.colour.b, 1.0);
    EXPECT_EQ(t.fill_opacity, 0.5);
}

TEST(SvgStyle, InheritanceAndNonInheritedProperties) {
    const ComputedStyle s = style_of(
        R"(<r fill="red" opacity="0.5" stroke-linejoin="round" stroke-dasharray="1,2 3"><a><b/></a></r>)",
        "ab");
    EXPECT_EQ(s.fill.colour.r, 1.0);         // inherited
    EXPECT_EQ(s.linejoin, LineJoin::round);  // inherited
    EXPECT_EQ(s.dasharray.size(), 3u);       // inherited
    EXPECT_EQ(s.opacity, 1.0);               // not inherited
    const ComputedStyle t =
        style_of(R"(<r fill="red"><a fill="green"><b fill="inherit"/></a></r>)", "ab");
    EXPECT_NEAR(t.fill.colour.g, 128 / 255.0, 1e-12);
    const ComputedStyle d = style_of(R"(<r display="none"><a/></r>)", "a");
    EXPECT_FALSE(d.display_none);  // display is not inherited (the walker skips the subtree)
    const ComputedStyle v =
        style_of(R"(<r visibility="hidden"><a><b visibility="visible"/></a></r>)", "a");
    EXPECT_FALSE(v.visible);
    const ComputedStyle v2 =
        style_of(R"(<r visibility="hidden"><a><b visibility="visible"/></a></r>)", "ab");
    EXPECT_TRUE(v2.visible);
}

TEST(SvgStyle, CurrentColorAndInvalidValues) {
    const ComputedStyle s =
        style_of(R"(<r color="lime" fill="currentColor" stroke="nonsense"/>)", "");
    EXPECT_EQ(s.fill.kind, Paint::Kind::current_colour);
    EXPECT_EQ(s.colour.g, 1.0);
    EXPECT_EQ(s.stroke.kind, Paint::Kind::none);  // invalid: ignored, initial value stays
    int warnings = 0;
    pugi::xml_document doc;
    doc.load_string(R"(<r fill="#12" stroke-width="-1" fill-rule="odd" stroke-linecap="x"/>)");
    const ComputedStyle w = compute_style(doc.document_element(), ComputedStyle(),
                                          [&](const std::string&) { ++warnings; });
    EXPECT_EQ(warnings, 4);
    EXPECT_EQ(w.stroke_width.value, 1.0);
    Paint p;
    ASSERT_TRUE(parse_paint("url(#g1) red", p));
    EXPECT_EQ(p.kind, Paint::Kind::url);
    EXPECT_EQ(p.url, "g1");
    EXPECT_EQ(p.fallback_kind, Paint::Kind::colour);
    ASSERT_TRUE(parse_paint("url('#g2')", p));
    EXPECT_EQ(p.url, "g2");
    EXPECT_EQ(p.fallback_kind, Paint::Kind::url);
}

}  // namespace
}  // namespace areal::packer::svg
