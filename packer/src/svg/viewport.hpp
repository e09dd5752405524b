// viewBox and preserveAspectRatio (SVG 1.1 7.7, 7.8): the map from a viewBox onto a
// viewport rectangle.
#pragma once

#include <string_view>

#include "geometry.hpp"

namespace areal::packer::svg {

struct ViewBox {
    double x = 0, y = 0, width = 0, height = 0;
};

struct AspectRatio {
    bool none = false;                    ///< stretch per axis
    double align_x = 0.5, align_y = 0.5;  ///< 0 = min, 0.5 = mid, 1 = max
    bool slice = false;                   ///< false = meet
};

/// Four numbers; false on a syntax error (width or height may be <= 0: the caller decides).
bool parse_view_box(std::string_view text, ViewBox& out);
bool parse_aspect_ratio(std::string_view text, AspectRatio& out);

/// The map from viewBox coordinates onto the viewport (0, 0, width, height).
Affine view_box_transform(const ViewBox& box, const AspectRatio& ar, double width, double height);

}  // namespace areal::packer::svg
