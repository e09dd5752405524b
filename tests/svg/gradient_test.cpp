// Gradients resolved into SceneGradient: units, transforms, href inheritance, stops,
// spread, degenerate cases.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <areal/packer/colour.hpp>
#include <areal/packer/svg.hpp>

namespace areal::packer::svg {
namespace {

VectorScene doc(const std::string& body) {
    return parse_string(
        "<svg xmlns='http://www.w3.org/2000/svg' xmlns:xlink='http://www.w3.org/1999/xlink' "
        "width='100' height='100'>" +
            body + "</svg>",
        "grad.svg");
}

/// Gradient-space coordinates of a texture-plane point.
void to_gradient(const SceneGradient& g, double u, double v, double& gx, double& gy) {
    const double* m = g.to_gradient;
    gx = m[0] * u + m[2] * v + m[4];
    gy = m[1] * u + m[3] * v + m[5];
}

TEST(SvgGradient, ObjectBoundingBoxLinear) {
    const VectorScene s =
        doc("<linearGradient id='g'><stop offset='0' stop-color='red'/>"
            "<stop offset='100%' stop-color='blue' stop-opacity='0.5'/></linearGradient>"
            "<rect x='10' y='20' width='50' height='40' fill='url(#g)' fill-opacity='0.8'/>");
    ASSERT_EQ(s.shapes.size(), 1u);
    ASSERT_EQ(s.shapes[0].paint.kind, ScenePaint::Kind::gradient);
    const SceneGradient& g = s.gradients.at(s.shapes[0].paint.gradient);
    EXPECT_EQ(g.kind, SceneGradient::Kind::linear);
    EXPECT_EQ(g.x1, 0);
    EXPECT_EQ(g.x2, 1);
    double gx, gy;
    to_gradient(g, 0.1, 0.2, gx, gy);  // the box's corner is (0, 0) in bounding-box units
    EXPECT_NEAR(gx, 0, 1e-12);
    EXPECT_NEAR(gy, 0, 1e-12);
    to_gradient(g, 0.6, 0.6, gx, gy);
    EXPECT_NEAR(gx, 1, 1e-12);
    EXPECT_NEAR(gy, 1, 1e-12);
    ASSERT_EQ(g.stops.size(), 2u);
    EXPECT_EQ(g.stops[0].color.r, 1.0);
    EXPECT_EQ(g.stops[1].color.b, 0.5);  // premultiplied by stop-opacity
    EXPECT_EQ(g.stops[1].color.a, 0.5);
    EXPECT_DOUBLE_EQ(g.opacity, 0.8);
    EXPECT_EQ(g.spread, SceneSpread::pad);
}

TEST(SvgGradient, UserSpaceWithTransformAndSpread) {
    const VectorScene s =
        doc("<radialGradient id='r' gradientUnits='userSpaceOnUse' cx='50' cy='50' r='20' fx='60' "
            "gradientTransform='translate(10 0)' spreadMethod='reflect'>"
            "<stop offset='0.3' stop-color='#fff'/><stop offset='0.1' "
            "stop-color='#000'/></radialGradient>"
            "<circle cx='50' cy='50' r='40' fill='url(#r)'/>");
    const SceneGradient& g = s.gradients.at(0);
    EXPECT_EQ(g.kind, SceneGradient::Kind::radial);
    EXPECT_EQ(g.cx, 50);
    EXPECT_EQ(g.r, 20);
    EXPECT_EQ(g.fx, 60);
    EXPECT_EQ(g.fy, 50);  // fy defaults to cy
    EXPECT_EQ(g.spread, SceneSpread::reflect);
    double gx, gy;
    to_gradient(g, 0.6, 0.5, gx, gy);  // user (60, 50) is gradient (50, 50) after translate(10)
    EXPECT_NEAR(gx, 50, 1e-12);
    EXPECT_NEAR(gy, 50, 1e-12);
    EXPECT_EQ(g.stops[1].offset, 0.3);  // clamped to the previous offset
}

TEST(SvgGradient, HrefInheritsStopsAndAttributes) {
    const VectorScene s = doc(
        "<linearGradient id='base' x2='0' y2='1' spreadMethod='repeat'>"
        "<stop offset='0' stop-color='lime'/><stop offset='1' stop-color='black'/></linearGradient>"
        "<linearGradient id='child' xlink:href='#base' x1='0.5'/>"
        "<linearGradient id='loop1' href='#loop2'><stop offset='0'/><stop "
        "offset='1'/></linearGradient>"
        "<linearGradient id='loop2' href='#loop1'/>"
        "<rect width='10' height='10' fill='url(#child)'/>"
        "<rect width='10' height='10' fill='url(#loop2)'/>");
    ASSERT_EQ(s.gradients.size(), 2u);
    const SceneGradient& g = s.gradients[0];
    EXPECT_EQ(g.x1, 0.5);
    EXPECT_EQ(g.x2, 0);
    EXPECT_EQ(g.y2, 1);
    EXPECT_EQ(g.spread, SceneSpread::repeat);
    ASSERT_EQ(g.stops.size(), 2u);
    EXPECT_EQ(g.stops[0].color.g, 1.0);
    EXPECT_FALSE(s.warnings.empty());  // the cycle
}

TEST(SvgGradient, DegenerateCases) {
    const VectorScene s =
        doc("<linearGradient id='one'><stop offset='0' stop-color='red'/></linearGradient>"
            "<linearGradient id='none'/>"
            "<linearGradient id='point' x2='0'><stop offset='0'/><stop offset='1' "
            "stop-color='#00f'/></linearGradient>"
            "<radialGradient id='zero' r='0'><stop offset='0'/><stop offset='1' "
            "stop-color='#0f0'/></radialGradient>"
            "<radialGradient id='g2'><stop offset='0'/><stop offset='1'/></radialGradient>"
            "<rect width='10' height='10' fill='url(#one)'/>"
            "<rect width='10' height='10' fill='url(#none)'/>"
            "<rect width='10' height='10' fill='url(#point)'/>"
            "<rect width='10' height='10' fill='url(#zero)'/>"
            "<line x2='10' stroke='url(#g2)'/>"  // zero-height box: not painted
            "<rect width='10' height='10' fill='url(#nothere) yellow'/>");
    ASSERT_EQ(s.shapes.size(), 4u);
    EXPECT_EQ(s.shapes[0].paint.kind, ScenePaint::Kind::solid);
    EXPECT_EQ(s.shapes[0].paint.color.r, 1.0);
    EXPECT_EQ(s.shapes[1].paint.color.b, 1.0);  // last stop
    EXPECT_EQ(s.shapes[2].paint.color.g, 1.0);
    EXPECT_EQ(s.shapes[3].paint.color.g, 1.0);  // the fallback colour, with a warning
    EXPECT_EQ(s.shapes[3].paint.color.r, 1.0);
    EXPECT_EQ(s.gradients.size(), 0u);
}

// color-interpolation (SVG 1.1 11.7.1): an inherited property, cascaded like the others
// (style attribute over presentation attribute over the parent's value; "inherit"; invalid
// values ignored with a warning; keywords case-insensitive, "auto" = sRGB). A gradient takes
// the value of the element the paint references, from its own ancestors in the document,
// not the value of the template its href reaches.
TEST(SvgGradient, ColorInterpolationCascade) {
    const std::string stops =
        "<stop offset='0' stop-color='red'/><stop offset='1' stop-color='blue'/>";
    auto interpolation_of = [&](const std::string& defs, const std::string& id) {
        const VectorScene s = doc(defs + "<rect width='10' height='10' fill='url(#" + id + ")'/>");
        EXPECT_EQ(s.shapes.size(), 1u) << defs;
        if (s.shapes.empty()) return std::string("none");
        EXPECT_EQ(s.shapes[0].paint.kind, ScenePaint::Kind::gradient);
        return std::string(s.gradients.at(s.shapes[0].paint.gradient).interpolation ==
                                   SceneGradient::Interpolation::linear_rgb
                               ? "linear"
                               : "srgb");
    };
    const std::string g = "<linearGradient id='g'";
    EXPECT_EQ(interpolation_of(g + ">" + stops + "</linearGradient>", "g"), "srgb");
    EXPECT_EQ(interpolation_of(
                  g + " color-interpolation='linearRGB'>" + stops + "</linearGradient>", "g"),
              "linear");
    EXPECT_EQ(interpolation_of(
                  g + " color-interpolation='LinearRGB'>" + stops + "</linearGradient>", "g"),
              "linear");
    EXPECT_EQ(
        interpolation_of(g + " color-interpolation='auto'>" + stops + "</linearGradient>", "g"),
        "srgb");
    // The style attribute beats the presentation attribute, both ways.
    EXPECT_EQ(
        interpolation_of(g + " color-interpolation='linearRGB' style='color-interpolation: sRGB'>" +
                             stops + "</linearGradient>",
                         "g"),
        "srgb");
    EXPECT_EQ(
        interpolation_of(
            g + " color-interpolation='sRGB' style='fill:red; COLOR-INTERPOLATION:linearRGB'>" +
                stops + "</linearGradient>",
            "g"),
        "linear");
    // Inherited from an ancestor of the gradient (defs, a group around the defs).
    EXPECT_EQ(interpolation_of("<defs color-interpolation='linearRGB'>" + g + ">" + stops +
                                   "</linearGradient></defs>",
                               "g"),
              "linear");
    EXPECT_EQ(interpolation_of("<g style='color-interpolation:linearRGB'><defs>" + g + ">" + stops +
                                   "</linearGradient></defs></g>",
                               "g"),
              "linear");
    // A nearer declaration wins; "inherit" defers to the parent even over an attribute.
    EXPECT_EQ(
        interpolation_of("<defs color-interpolation='linearRGB'>" + g +
                             " color-interpolation='sRGB'>" + stops + "</linearGradient></defs>",
                         "g"),
        "srgb");
    EXPECT_EQ(
        interpolation_of("<defs color-interpolation='linearRGB'>" + g +
                             " color-interpolation='sRGB' style='color-interpolation:inherit'>" +
                             stops + "</linearGradient></defs>",
                         "g"),
        "linear");
    // An invalid value is ignored: the attribute (or the inherited value) stands.
    EXPECT_EQ(interpolation_of("<defs color-interpolation='linearRGB'>" + g +
                                   " style='color-interpolation:bogus'>" + stops +
                                   "</linearGradient></defs>",
                               "g"),
              "linear");
    // The painted shape's own value does not matter (the gradient element's does).
    {
        const VectorScene s = doc(g + ">" + stops +
                                  "</linearGradient><rect width='10' height='10' fill='url(#g)' "
                                  "color-interpolation='linearRGB'/>");
        ASSERT_EQ(s.gradients.size(), 1u);
        EXPECT_EQ(s.gradients[0].interpolation, SceneGradient::Interpolation::srgb);
    }
    // href: the referenced element's value, not the template's (both directions), for radial
    // gradients too.
    EXPECT_EQ(
        interpolation_of("<radialGradient id='base' color-interpolation='linearRGB'>" + stops +
                             "</radialGradient><radialGradient id='r' xlink:href='#base'/>",
                         "r"),
        "srgb");
    EXPECT_EQ(interpolation_of("<radialGradient id='base'>" + stops +
                                   "</radialGradient><radialGradient id='r' href='#base' "
                                   "color-interpolation='linearRGB'/>",
                               "r"),
              "linear");
    // An invalid value warns, as every invalid property does.
    {
        const VectorScene s = doc(g + " color-interpolation='bogus'>" + stops +
                                  "</linearGradient><rect width='10' height='10' fill='url(#g)' "
                                  "color-interpolation='nonsense'/>");
        bool warned = false;
        for (const SceneWarning& w : s.warnings)
            warned = warned || w.message.find("color-interpolation") != std::string::npos;
        EXPECT_TRUE(warned);
    }
}

// linearRGB compositing (SVG 1.1 11.7.1 on shapes and groups) is not modelled: a translucent
// element asking for it is warned about (with its line); an opaque one composes the same in
// either space and is not.
TEST(SvgGradient, LinearRgbCompositingWarns) {
    auto warnings = [](const std::string& body) {
        std::size_t n = 0;
        for (const SceneWarning& w : doc(body).warnings)
            n += w.message.find("linearRGB is supported on gradients only") != std::string::npos;
        return n;
    };
    EXPECT_EQ(warnings("<rect width='10' height='10' color-interpolation='linearRGB'/>"), 0u);
    EXPECT_EQ(warnings("<rect width='10' height='10' fill-opacity='0.5' "
                       "color-interpolation='linearRGB'/>"),
              1u);
    EXPECT_EQ(warnings("<g opacity='0.5' style='color-interpolation:linearRGB'>"
                       "<rect width='10' height='10' color-interpolation='sRGB'/></g>"),
              1u);
    EXPECT_EQ(warnings("<g color-interpolation='linearRGB'><rect width='10' height='10' "
                       "fill='rgba(0,0,0,0.5)'/></g>"),
              1u);
}

}  // namespace
}  // namespace areal::packer::svg
