// Presentation properties and the cascade SVG needs without stylesheets: for each property,
// the `style` attribute's declaration wins over the presentation attribute, which wins over
// the value inherited from the parent (inherited properties) or the initial value (the
// others: opacity, display, stop-color, stop-opacity). "inherit" takes the parent's value
// for any property. An invalid value is ignored (as if absent) with a warning.
#pragma once

#include <pugixml.hpp>

#include <functional>
#include <string>
#include <vector>

#include <areal/packer/vector_scene.hpp>

#include "colour_parse.hpp"

namespace areal::packer::svg {

struct Paint {
    enum class Kind { none, colour, current_colour, url } kind = Kind::none;
    EncodedColour colour;
    std::string url;  ///< the id, without '#', for Kind::url
    /// The fallback after url(...): none, a colour, currentColor; Kind::url means absent.
    Kind fallback_kind = Kind::url;
    EncodedColour fallback_colour;
};

enum class LineCap { butt, round, square };
enum class LineJoin { miter, round, bevel };

/// A length property kept unresolved: percentages resolve against the viewport diagonal.
struct StyleLength {
    double value = 0;
    bool percent = false;
};

struct ComputedStyle {
    // inherited
    Paint fill{Paint::Kind::colour, {0, 0, 0, 1}, {}, Paint::Kind::url, {}};
    Paint stroke;
    double fill_opacity = 1, stroke_opacity = 1;
    FillRule fill_rule = FillRule::nonzero;
    StyleLength stroke_width{1, false};
    LineCap linecap = LineCap::butt;
    LineJoin linejoin = LineJoin::miter;
    double miterlimit = 4;
    std::vector<StyleLength> dasharray;  ///< empty: solid
    StyleLength dashoffset;
    EncodedColour colour;  ///< the `color` property, for currentColor
    bool visible = true;
    /// color-interpolation is linearRGB (sRGB and auto: false). Only gradients use it.
    bool linear_rgb = false;
    // not inherited
    double opacity = 1;
    bool display_none = false;
    EncodedColour stop_colour;
    double stop_opacity = 1;
};

using WarnFunction = std::function<void(const std::string&)>;

/// The computed style of `element` from its parent's computed style.
ComputedStyle compute_style(const pugi::xml_node& element, const ComputedStyle& parent,
                            const WarnFunction& warn);

/// Parses a paint value (none, currentColor, a colour, url(#id) [fallback]).
bool parse_paint(const std::string& text, Paint& out);

/// The computed color-interpolation of `element` is linearRGB, by the cascade above (its
/// style attribute over its presentation attribute, else inherited from its parent, else the
/// initial sRGB; invalid values ignored). For a gradient SVG 1.1 takes the value of the
/// element the paint references, not of the elements its href reaches; its ancestors are
/// those of the document tree.
bool linear_rgb_interpolation(const pugi::xml_node& element);

}  // namespace areal::packer::svg
