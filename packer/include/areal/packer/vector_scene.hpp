// The painted content of a vector document (an SVG), after parsing and before composition:
// flattened, filled outlines in painter's order, grouped into opacity layers. This is the
// contract between the SVG front end (packer/src/svg/, which produces it) and the vector
// compositor and tree builder (packer/src/vector/, which turn it into disjoint regions of
// constant colour and then into the packed tree). Nothing in it knows about SVG syntax.
//
// Coordinates are on the texture plane (formats/SPEC.md 1.1): the document's viewport maps
// onto the unit square [0,1]^2, u to the right, v downwards (the viewport's top edge at
// v = 0). Shapes may extend outside the unit square; the compositor clips them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace areal::packer {

/// A point on the texture plane (unit-texture units).
struct ScenePoint {
    double x = 0;  ///< u
    double y = 0;  ///< v, downwards
};

/// A closed polyline: the segment from the last point back to the first is implied.
using SceneRing = std::vector<ScenePoint>;

enum class FillRule { nonzero, evenodd };

/// Linear-light, premultiplied RGBA (SPEC.md 1.2), every factor of opacity already applied
/// (fill-opacity or stroke-opacity, and the element's own `opacity` when it is a single
/// shape; a group's `opacity` is a SceneLayer instead, since it composes the group first).
struct SceneColor {
    double r = 0, g = 0, b = 0, a = 0;
};

/// A gradient stop. `color` is linear-light premultiplied, stop-opacity applied.
struct SceneGradientStop {
    double offset = 0;  ///< in [0, 1], non-decreasing along the list
    SceneColor color;
};

enum class SceneSpread { pad, reflect, repeat };

/// A linear or radial gradient, resolved (href inheritance done, gradientUnits and
/// gradientTransform folded into `to_gradient`).
struct SceneGradient {
    enum class Kind { linear, radial } kind = Kind::linear;
    /// Affine map from the texture plane to gradient space:
    /// g = (m[0]*x + m[2]*y + m[4], m[1]*x + m[3]*y + m[5]) (SVG matrix order a b c d e f).
    double to_gradient[6] = {1, 0, 0, 1, 0, 0};
    /// linear: p1 = (x1, y1), p2 = (x2, y2); radial: centre (cx, cy), radius r, focus (fx, fy).
    double x1 = 0, y1 = 0, x2 = 1, y2 = 0;
    double cx = 0.5, cy = 0.5, r = 0.5, fx = 0.5, fy = 0.5;
    SceneSpread spread = SceneSpread::pad;
    std::vector<SceneGradientStop> stops;  ///< at least one
    /// The element's opacity factor (fill-opacity x opacity) to multiply the stops by.
    double opacity = 1;
    /// The space the stops are interpolated in (SVG's color-interpolation on the gradient
    /// element): sRGB-encoded premultiplied values (the default, and "auto"), or linear-light
    /// premultiplied values (linearRGB). Either way the result is composed in sRGB.
    enum class Interpolation { srgb, linear_rgb } interpolation = Interpolation::srgb;
};

/// What fills a shape: one colour, or a gradient (index into VectorScene::gradients).
struct ScenePaint {
    enum class Kind { solid, gradient } kind = Kind::solid;
    SceneColor color;            ///< for solid
    std::uint32_t gradient = 0;  ///< for gradient
};

/// One filled outline. A stroke arrives here already converted to its outline (caps, joins,
/// dashes applied), as rings under the nonzero rule.
struct SceneShape {
    std::vector<SceneRing> rings;
    FillRule rule = FillRule::nonzero;
    ScenePaint paint;
    std::uint32_t source_line = 0;  ///< line of the element in the source, for messages
};

/// One entry of a layer, in painter's order: a shape, or a nested layer.
struct SceneItem {
    enum class Kind { shape, layer } kind = Kind::shape;
    std::uint32_t index = 0;  ///< into VectorScene::shapes or VectorScene::layers
};

/// A group composed on its own and then blended over what lies below with `opacity`
/// (SVG's group opacity). The root layer (VectorScene::layers[0]) has opacity 1.
struct SceneLayer {
    double opacity = 1;
    std::vector<SceneItem> items;
};

/// Something the front end could not represent, kept so the tool can warn (or, with
/// --strict, fail): "line 12: <text> is not supported; skipped".
struct SceneWarning {
    std::uint32_t line = 0;
    std::string message;
};

/// A parsed document.
struct VectorScene {
    /// The viewport in the document's user units (viewBox, else width x height), which
    /// maps onto the unit square; kept in INFO's source_extent.
    double extent_width = 1, extent_height = 1;
    /// The document's width and height in pixels (units resolved at 96 dpi), rounded; the
    /// default size of `areal-pack render`. INFO's source_width / source_height.
    std::uint32_t pixel_width = 1, pixel_height = 1;
    std::vector<SceneShape> shapes;
    std::vector<SceneGradient> gradients;
    std::vector<SceneLayer> layers;  ///< layers[0] is the root; never empty after parsing
    std::vector<SceneWarning> warnings;
};

}  // namespace areal::packer
