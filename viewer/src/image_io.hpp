// Writing frames: EXR (and other float formats) linear, 8-bit formats (PNG, ...) sRGB-encoded,
// through OpenImageIO, atomically (a temporary name renamed into place).
#pragma once

#include "render.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace areal::view {

/// The sRGB encoding of a linear value, clamped to [0, 1].
double srgb_encode(double linear);
/// 8-bit sRGB RGB pixels of a linear frame (rounded to nearest).
std::vector<std::uint8_t> to_srgb8(const Frame& frame);

/// Writes the frame; the format follows the extension (.exr: linear half float; else 8-bit
/// sRGB). Throws std::runtime_error("PATH: what") on failure, leaving no partial file.
void write_frame(const Frame& frame, const std::string& path);

/// Reads an image written by write_frame (or any RGB image) back as linear RGB.
Frame read_frame(const std::string& path);

/// Texels times channels of an image file, from its header alone; 0 when OpenImageIO cannot
/// read it as an image (an SVG, say).
std::uint64_t image_texel_channels(const std::string& path);

}  // namespace areal::view
