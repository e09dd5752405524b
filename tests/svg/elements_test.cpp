// Each element and the document-level rules: shapes against closed-form areas, use/defs,
// display and visibility, opacity layers, painter's order, viewBox mapping, sizes,
// unsupported content, XML errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <areal/packer/pack.hpp>
#include <areal/packer/svg.hpp>

#include "area_support.hpp"

namespace areal::packer::svg {
namespace {

constexpr double PI = 3.14159265358979323846;
using test::signed_area;

VectorScene doc(const std::string& body, const std::string& root = "width='100' height='100'",
                ParseOptions o = {}) {
    return parse_string(
        "<svg xmlns='http://www.w3.org/2000/svg' xmlns:xlink='http://www.w3.org/1999/xlink' " +
            root + ">\n" + body + "\n</svg>",
        "doc.svg", o);
}

double area_user(const SceneShape& s) { return std::fabs(signed_area(s)) * 1e4; }

TEST(SvgElements, RectWithAndWithoutRoundedCorners) {
    const VectorScene s =
        doc("<rect x='10' y='20' width='30' height='40'/>"
            "<rect width='30' height='40' rx='5'/>"   // ry = rx
            "<rect width='30' height='40' ry='50'/>"  // rx = ry, clamped
            "<rect width='30' height='40' rx='4' ry='6'/>"
            "<rect width='0' height='40'/><rect width='-1' height='4'/>");
    ASSERT_EQ(s.shapes.size(), 4u);
    EXPECT_NEAR(area_user(s.shapes[0]), 1200, 1e-9);
    // A rounded rectangle loses (4 - pi) rx ry; chords lose at most tol x perimeter.
    const double tol_user = 1e-4 * 100;
    EXPECT_NEAR(area_user(s.shapes[1]), 1200 - (4 - PI) * 25, 2 * PI * 5 * tol_user);
    EXPECT_NEAR(area_user(s.shapes[2]), 1200 - (4 - PI) * 15 * 20, 2 * PI * 20 * tol_user);
    EXPECT_NEAR(area_user(s.shapes[3]), 1200 - (4 - PI) * 24, 2 * PI * 6 * tol_user);
    ASSERT_EQ(s.warnings.size(), 1u);  // the negative width
    EXPECT_EQ(s.warnings[0].line, 2u);
}

TEST(SvgElements, CircleEllipseLinePolylinePolygon) {
    const VectorScene s =
        doc("<circle cx='50' cy='50' r='20'/><ellipse cx='50' cy='50' rx='30' ry='10'/>"
            "<line x1='0' y1='0' x2='100' y2='100'/>"  // no fill, no stroke
            "<line x1='0' y1='0' x2='100' y2='0' stroke='red' stroke-width='2'/>"
            "<polyline points='10,10 50,10 50,50'/>"
            "<polygon points='10 10 50 10 50 50 10 50'/>"
            "<polygon points='10 10 50 10 50 50 10'/>");
    ASSERT_EQ(s.shapes.size(), 6u);
    const double tol_user = 1e-2;
    EXPECT_NEAR(area_user(s.shapes[0]), PI * 400, 2 * PI * 20 * tol_user);
    EXPECT_NEAR(area_user(s.shapes[1]), PI * 300, 2 * PI * 30 * tol_user);
    EXPECT_NEAR(area_user(s.shapes[2]), 200, 1e-9);
    EXPECT_NEAR(area_user(s.shapes[3]), 800, 1e-9);  // implicitly closed for the fill
    EXPECT_NEAR(area_user(s.shapes[4]), 1600, 1e-9);
    EXPECT_NEAR(area_user(s.shapes[5]), 800, 1e-9);  // the odd coordinate dropped
    ASSERT_EQ(s.warnings.size(), 1u);
}

TEST(SvgElements, FillRules) {
    // Two nested squares, same direction: nonzero fills both, evenodd leaves a hole.
    const std::string d = "d='M10 10 h80 v80 h-80 z M30 30 h40 v40 h-40 z'";
    const VectorScene s = doc("<path " + d + "/><path fill-rule='evenodd' " + d + "/>");
    ASSERT_EQ(s.shapes.size(), 2u);
    EXPECT_EQ(s.shapes[0].rule, FillRule::nonzero);
    EXPECT_EQ(s.shapes[1].rule, FillRule::evenodd);
    EXPECT_NEAR(test::scanline_area(s.shapes[0], 0, 1, 2000) * 1e4, 6400, 1e-6);
    EXPECT_NEAR(test::scanline_area(s.shapes[1], 0, 1, 2000) * 1e4, 6400 - 1600, 1e-6);
}

TEST(SvgElements, UseDefsAndSymbols) {
    const VectorScene s =
        doc("<defs><rect id='r' width='10' height='10' fill='green'/></defs>\n"
            "<use href='#r' x='20' y='30'/>\n"
            "<use xlink:href='#r' transform='translate(50 0)' fill='red'/>\n"
            "<symbol id='s' viewBox='0 0 1 1'><rect width='1' height='1'/></symbol>\n"
            "<use href='#s' x='60' y='60' width='20' height='20'/>\n"
            "<g id='g1' fill='blue'><circle r='1'/></g><use href='#g1' x='5'/>\n"
            "<use href='#missing'/>");
    ASSERT_EQ(s.shapes.size(), 5u);
    EXPECT_NEAR(s.shapes[0].rings[0][0].x, 0.2, 1e-15);  // rect starts at (x + rx, y)
    EXPECT_NEAR(s.shapes[0].rings[0][0].y, 0.3, 1e-15);
    EXPECT_NEAR(s.shapes[1].rings[0][0].x, 0.5, 1e-15);
    EXPECT_EQ(s.shapes[1].paint.color.r, 0.0);  // the rect's own fill beats the use's
    EXPECT_NEAR(area_user(s.shapes[2]), 400, 1e-9);
    EXPECT_NEAR(s.shapes[2].rings[0][0].x, 0.6, 1e-15);
    // The <g> itself and its instance.
    EXPECT_EQ(s.shapes[3].paint.color.b, 1.0);
    EXPECT_EQ(s.shapes[4].paint.color.b, 1.0);
    bool missing = false;
    for (const SceneWarning& w : s.warnings)
        missing = missing || (w.line == 8 && w.message.find("missing") != std::string::npos);
    EXPECT_TRUE(missing);
}

TEST(SvgElements, SwitchRendersTheFirstChildWhoseConditionsHold) {
    const VectorScene s =
        doc("<switch><foreignObject requiredExtensions='http://ns.adobe.com/AI'/>"
            "<rect width='1' height='1' systemLanguage='fr'/>"
            "<rect width='2' height='2' systemLanguage='de, en-GB'/>"
            "<rect width='3' height='3'/></switch>");
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_NEAR(area_user(s.shapes[0]), 4, 1e-9);
    EXPECT_TRUE(s.warnings.empty());
}

TEST(SvgElements, DisplayAndVisibility) {
    const VectorScene s =
        doc("<g display='none'><rect width='1' height='1'/></g>"
            "<g visibility='hidden'><rect width='2' height='2'/>"
            "<rect width='3' height='3' visibility='visible'/></g>"
            "<rect width='4' height='4' style='display:none'/>");
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_NEAR(area_user(s.shapes[0]), 9, 1e-9);
}

TEST(SvgElements, OpacityLayersAndFolding) {
    const VectorScene s = doc(
        "<g opacity='0.5'><rect width='10' height='10'/><rect width='5' height='5' fill='red'/></g>"
        "<rect width='10' height='10' opacity='0.25' fill='white'/>"
        "<rect width='10' height='10' opacity='0.5' fill='white' stroke='black'/>"
        "<g opacity='0'><rect width='10' height='10'/></g>");
    ASSERT_EQ(s.layers.size(), 3u);
    ASSERT_EQ(s.layers[0].items.size(), 3u);
    EXPECT_EQ(s.layers[0].items[0].kind, SceneItem::Kind::layer);
    EXPECT_EQ(s.layers[1].opacity, 0.5);
    EXPECT_EQ(s.layers[1].items.size(), 2u);
    EXPECT_EQ(s.shapes[0].paint.color.a, 1.0);                     // inside the layer, not folded
    EXPECT_EQ(s.shapes[2].paint.color.a, 0.25);                    // a single painted shape: folded
    EXPECT_EQ(s.shapes[2].paint.color.r, 0.25);                    // premultiplied
    EXPECT_EQ(s.layers[0].items[2].kind, SceneItem::Kind::layer);  // fill + stroke: a layer
    EXPECT_EQ(s.layers[2].opacity, 0.5);
    EXPECT_EQ(s.layers[2].items.size(), 2u);
    EXPECT_EQ(s.shapes[3].paint.color.a, 1.0);
    EXPECT_EQ(s.shapes.size(), 5u);
}

TEST(SvgElements, PaintersOrderIsDocumentOrder) {
    const VectorScene s =
        doc("<rect width='1' height='1' fill='red' stroke='blue'/>"
            "<g><rect width='2' height='2' fill='lime'/></g>");
    ASSERT_EQ(s.shapes.size(), 3u);
    EXPECT_EQ(s.shapes[0].paint.color.r, 1.0);  // fill before stroke
    EXPECT_EQ(s.shapes[1].paint.color.b, 1.0);
    EXPECT_EQ(s.shapes[2].paint.color.g, 1.0);
    for (std::uint32_t i = 0; i < 3; ++i) EXPECT_EQ(s.layers[0].items[i].index, i);
}

TEST(SvgElements, ViewportMapping) {
    // A 200 x 100 viewBox into 100 x 100, meet: scale 0.5, centred: (0,0) at v = 0.25.
    const VectorScene s =
        doc("<rect width='200' height='100'/>", "width='100' height='100' viewBox='0 0 200 100'");
    EXPECT_NEAR(s.shapes[0].rings[0][0].x, 0, 1e-15);
    EXPECT_NEAR(s.shapes[0].rings[0][0].y, 0.25, 1e-15);
    EXPECT_NEAR(s.shapes[0].rings[0][2].y, 0.75, 1e-15);
    EXPECT_EQ(s.extent_width, 200);
    EXPECT_EQ(s.extent_height, 100);
    const VectorScene n =
        doc("<rect width='200' height='100'/>",
            "width='100' height='100' viewBox='0 0 200 100' preserveAspectRatio='none'");
    EXPECT_NEAR(n.shapes[0].rings[0][2].y, 1, 1e-15);
    // No width/height: the viewBox is the viewport; a non-square one stretches per axis.
    const VectorScene v = doc("<rect x='10' width='10' height='5'/>", "viewBox='0 0 40 20'");
    EXPECT_EQ(v.pixel_width, 40u);
    EXPECT_EQ(v.pixel_height, 20u);
    EXPECT_NEAR(v.shapes[0].rings[0][0].x, 0.25, 1e-15);
    EXPECT_NEAR(v.shapes[0].rings[0][2].y, 0.25, 1e-15);
    // Units at 96 dpi; a missing height follows the viewBox's aspect.
    const VectorScene u = doc("", "width='2in' viewBox='0 0 10 5'");
    EXPECT_EQ(u.pixel_width, 192u);
    EXPECT_EQ(u.pixel_height, 96u);
    const VectorScene mm = doc("", "width='25.4mm' height='72pt'");
    EXPECT_EQ(mm.pixel_width, 96u);
    EXPECT_EQ(mm.pixel_height, 96u);
}

TEST(SvgElements, UnsupportedContentWarnsWithItsLineAndStrictFails) {
    const std::string body =
        "<rect width='1' height='1'/>\n<text>hi</text>\n<image href='x.png'/>\n"
        "<rect width='1' height='1' filter='url(#f)'/>\n<style>rect{}</style>\n<foo/>";
    const VectorScene s = doc(body);
    ASSERT_EQ(s.warnings.size(), 5u);
    EXPECT_EQ(s.warnings[0].line, 3u);
    EXPECT_NE(s.warnings[0].message.find("<text>"), std::string::npos);
    EXPECT_EQ(s.warnings[1].line, 4u);
    EXPECT_NE(s.warnings[2].message.find("filter"), std::string::npos);
    EXPECT_NE(s.warnings[4].message.find("<foo>"), std::string::npos);
    EXPECT_EQ(s.shapes.size(), 2u);
    ParseOptions strict;
    strict.strict = true;
    try {
        doc(body, "width='100' height='100'", strict);
        FAIL() << "strict must fail";
    } catch (const PackError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("doc.svg:3: <text>", 0), 0u) << e.what();
    }
    // Foreign-namespace elements render nothing in any SVG user agent: no warning.
    EXPECT_TRUE(doc("<i:x xmlns:i='urn:x'/>").warnings.empty());
}

TEST(SvgElements, XmlErrorsAndBadRootsAreOneLineErrors) {
    try {
        parse_string("<svg xmlns='http://www.w3.org/2000/svg'>\n<rect>\n</svg>", "bad.svg");
        FAIL();
    } catch (const PackError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("bad.svg:3: malformed XML at column", 0), 0u)
            << e.what();
    }
    EXPECT_THROW(parse_string("<html/>", "x.svg"), PackError);
    EXPECT_THROW(parse_string("", "x.svg"), PackError);
    EXPECT_THROW(parse_string("<svg viewBox='0 0 0 10'/>", "x.svg"), PackError);
    EXPECT_THROW(parse_file("/nonexistent/file.svg"), PackError);
}

TEST(SvgElements, FileFromTestData) {
    const VectorScene s = parse_file(test::data_path("basic_shapes.svg"));
    EXPECT_EQ(s.pixel_width, 200u);
    EXPECT_EQ(s.pixel_height, 100u);
    EXPECT_GE(s.shapes.size(), 5u);
    EXPECT_TRUE(s.warnings.empty());
}

TEST(SvgElements, EveryTestFileParsesWithoutSurprises) {
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(AREAL_SVG_DATA_DIR)) {
        if (entry.path().extension() != ".svg") continue;
        ++files;
        const VectorScene s = parse_file(entry.path().string());
        EXPECT_FALSE(s.shapes.empty()) << entry.path();
        // paths.svg ends in a deliberate path data error (drawn up to it, as SVG says).
        const std::size_t expected = entry.path().filename() == "paths.svg" ? 1 : 0;
        EXPECT_EQ(s.warnings.size(), expected) << entry.path();
        for (const SceneWarning& w : s.warnings)
            std::printf("%s:%u: %s\n", entry.path().c_str(), w.line, w.message.c_str());
    }
    EXPECT_GE(files, 10);
}

}  // namespace
}  // namespace areal::packer::svg
