// CSS colour values of SVG: the 147 keywords (+ rebeccapurple), #rgb, #rgba, #rrggbb,
// #rrggbbaa, rgb()/rgba() with numbers or percentages (comma or space syntax, "/ alpha"),
// hsl()/hsla(), transparent. currentColor and none are paint keywords (style.hpp).
#pragma once

#include <string_view>

namespace areal::packer::svg {

/// sRGB-encoded colour channels in [0, 1] and alpha in [0, 1] (not premultiplied).
struct EncodedColour {
    double r = 0, g = 0, b = 0, a = 1;
};

/// False on anything that is not a colour (the caller then ignores the declaration).
bool parse_colour(std::string_view text, EncodedColour& out);

}  // namespace areal::packer::svg
