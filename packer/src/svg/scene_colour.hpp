// sRGB-encoded straight-alpha colours to the scene's linear-light premultiplied colours
// (SPEC.md 1.2): the exact IEC 61966-2-1 EOTF of packer/colour.hpp, then alpha times.
#pragma once

#include <areal/packer/colour.hpp>
#include <areal/packer/vector_scene.hpp>

#include "colour_parse.hpp"

namespace areal::packer::svg {

/// `opacity` multiplies the colour's own alpha (fill-opacity, opacity, stop-opacity).
inline SceneColor linear_premultiplied(const EncodedColour& c, double opacity) {
    const double a = c.a * opacity;
    return {srgb_eotf(c.r) * a, srgb_eotf(c.g) * a, srgb_eotf(c.b) * a, a};
}

}  // namespace areal::packer::svg
