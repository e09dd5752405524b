// The basic shapes of SVG 1.1 chapter 9 as paths (user space), in the exact outlines the
// specification gives (start points and directions matter for dashes and markers).
#pragma once

#include <pugixml.hpp>

#include <cstddef>
#include <string>

#include "path.hpp"

namespace areal::packer::svg {

struct ShapeResult {
    Path path;
    bool fillable = true;  ///< false for <line> (no interior)
    std::string error;     ///< non-empty: a warning to report (the path may still be partial)
};

/// `name` is one of path, rect, circle, ellipse, line, polyline, polygon. Percentages
/// resolve against the viewport (width, height, normalised diagonal).
ShapeResult shape_path(const std::string& name, const pugi::xml_node& element, double vw, double vh,
                       std::size_t max_segments);

}  // namespace areal::packer::svg
