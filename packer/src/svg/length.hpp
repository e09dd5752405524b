// SVG lengths: a number and a unit, resolved to user units (px) at 96 dpi. Fonts are not
// modelled, so em = 16 px and ex = 8 px (the CSS initial font size).
#pragma once

#include <string_view>

namespace areal::packer::svg {

/// What a percentage is relative to.
enum class LengthAxis { horizontal, vertical, diagonal };

struct Length {
    double value = 0;
    bool percent = false;
    /// In user units; a percentage is of `reference` (the viewport's width, height, or
    /// normalised diagonal sqrt((w^2 + h^2) / 2)).
    double resolve(double reference) const { return percent ? value / 100 * reference : value; }
};

/// Parses "12", "12px", "3mm", "50%", ... (units converted to px, except '%'). False on
/// anything else, including trailing text.
bool parse_length(std::string_view text, Length& out);

}  // namespace areal::packer::svg
