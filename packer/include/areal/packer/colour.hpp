// Colour transfer functions used by the packer (SPEC.md 1.2).
#pragma once

namespace areal::packer {

/// The sRGB EOTF of IEC 61966-2-1: encoded value in [0,1] -> linear light, in double, with
/// the standard's piecewise definition (linear segment below 0.04045, slope 1/12.92; power
/// 2.4 above). Odd-symmetric outside [0,1] (extended sRGB), so negative inputs stay finite.
double srgb_eotf(double encoded) noexcept;

/// The inverse (encoding) curve: linear light -> sRGB-encoded value, same conventions
/// (threshold 0.0031308). Used by `areal-pack render` to write PNG.
double srgb_oetf(double linear) noexcept;

}  // namespace areal::packer
