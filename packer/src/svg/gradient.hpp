// linearGradient and radialGradient references resolved into SceneGradient: href chains
// (attributes and stops inherited from the first element in the chain that has them),
// gradientUnits (objectBoundingBox uses the shape's user-space bounding box),
// gradientTransform and spreadMethod, folded into the texture-plane map.
#pragma once

#include <pugixml.hpp>

#include <functional>
#include <string>
#include <unordered_map>

#include <areal/packer/vector_scene.hpp>

#include "geometry.hpp"

namespace areal::packer::svg {

struct BoundingBox {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct ResolvedPaint {
    enum class Kind { none, solid, gradient } kind = Kind::none;
    SceneColor colour;       ///< solid (degenerate gradients paint their last stop)
    SceneGradient gradient;  ///< gradient
};

struct GradientContext {
    const std::unordered_map<std::string, pugi::xml_node>* ids = nullptr;
    double viewport_width = 1, viewport_height = 1;  ///< for userSpaceOnUse percentages
    std::function<void(std::uint32_t line, const std::string&)> warn;
    std::function<std::uint32_t(const pugi::xml_node&)> line_of;
};

/// `element` is a linearGradient or radialGradient. `opacity` is the paint's factor
/// (fill-opacity or stroke-opacity times a folded element opacity).
ResolvedPaint resolve_gradient(const pugi::xml_node& element, const BoundingBox& bbox,
                               const Affine& user_to_texture, double opacity,
                               const GradientContext& context);

}  // namespace areal::packer::svg
