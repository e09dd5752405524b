// The document level: viewport mapping, painter's order, solid fills, layers, warnings.
#include <gtest/gtest.h>

#include <cmath>

#include <areal/packer/colour.hpp>
#include <areal/packer/pack.hpp>
#include <areal/packer/svg.hpp>

#include "area_support.hpp"

namespace areal::packer::svg {
namespace {

using test::signed_area;

VectorScene parse(const std::string& body,
                  const std::string& root_attributes = R"(width="100" height="100")") {
    return parse_string(
        "<svg xmlns='http://www.w3.org/2000/svg' " + root_attributes + ">" + body + "</svg>",
        "test.svg");
}

TEST(SvgBasics, PathWithSolidFillMapsOntoTheUnitSquare) {
    const VectorScene s = parse(R"(<path d="M10 20 L60 20 L60 70 Z" fill="#ff0000"/>)");
    ASSERT_EQ(s.shapes.size(), 1u);
    ASSERT_EQ(s.layers.size(), 1u);
    ASSERT_EQ(s.layers[0].items.size(), 1u);
    const SceneShape& sh = s.shapes[0];
    ASSERT_EQ(sh.rings.size(), 1u);
    ASSERT_EQ(sh.rings[0].size(), 3u);
    EXPECT_DOUBLE_EQ(sh.rings[0][0].x, 0.1);
    EXPECT_DOUBLE_EQ(sh.rings[0][0].y, 0.2);
    EXPECT_DOUBLE_EQ(sh.rings[0][2].x, 0.6);
    EXPECT_DOUBLE_EQ(sh.rings[0][2].y, 0.7);
    EXPECT_NEAR(std::fabs(signed_area(sh)), 0.5 * 0.5 * 0.5, 1e-15);
    EXPECT_EQ(sh.paint.kind, ScenePaint::Kind::solid);
    EXPECT_DOUBLE_EQ(sh.paint.color.r, 1.0);
    EXPECT_DOUBLE_EQ(sh.paint.color.g, 0.0);
    EXPECT_DOUBLE_EQ(sh.paint.color.a, 1.0);
    EXPECT_EQ(sh.source_line, 1u);
    EXPECT_EQ(s.pixel_width, 100u);
    EXPECT_TRUE(s.warnings.empty());
}

TEST(SvgBasics, DefaultFillIsBlackAndColoursAreLinearPremultiplied) {
    const VectorScene s = parse(R"(<rect width="10" height="10"/>
        <rect width="10" height="10" fill="#808080" fill-opacity="0.5"/>)");
    ASSERT_EQ(s.shapes.size(), 2u);
    EXPECT_EQ(s.shapes[0].paint.color.r, 0.0);
    EXPECT_EQ(s.shapes[0].paint.color.a, 1.0);
    // 0x80 = 128/255 through the exact sRGB EOTF (IEC 61966-2-1), times alpha 0.5.
    const double lin = std::pow((128.0 / 255 + 0.055) / 1.055, 2.4);
    EXPECT_NEAR(s.shapes[1].paint.color.r, lin * 0.5, 1e-15);
    EXPECT_NEAR(s.shapes[1].paint.color.a, 0.5, 1e-15);
}

}  // namespace
}  // namespace areal::packer::svg
