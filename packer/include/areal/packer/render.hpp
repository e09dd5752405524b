// `areal-pack render`: the unit texture as an image whose every pixel is the exact integral
// over its square (an exact box-filtered resize), computed by the runtime.
#pragma once

#include <string>

namespace areal::packer {

struct RenderOptions {
    int width = 0;  ///< output pixels, 1..65536
    int height = 0;
    bool exr_float = false;  ///< EXR: 32-bit float channels instead of half
    int threads = 0;         ///< 0: all cores; the image does not depend on it
    /// Memory budget in bytes (0: the memory available now), checked before allocating the
    /// W x H means and the encoded image.
    std::uint64_t max_memory_bytes = 0;
};

/// Parses "WxH" (1 <= W, H <= 65536, W*H <= 2^28) into options; throws PackError naming
/// the bad text otherwise.
void parse_size(const std::string& text, RenderOptions* options);

/// Renders the packed texture `input` to `output` (.png: 8-bit sRGB-encoded, alpha
/// un-premultiplied; .exr: linear premultiplied half or float). Pixel (x, y) is the mean
/// over [x/W, (x+1)/W) x [y/H, (y+1)/H) of the unit texture, row 0 at the top (v = 0).
/// Channels follow the source: Y, YA, RGB or RGBA. The image is encoded in memory, then
/// written with the packer's checks (every byte written, or an error: ENOSPC included) to a
/// temporary file beside the output and renamed into place, under the same output rules as
/// pack_file. Throws PackError on any failure; an existing output is then left as it was.
void render_file(const std::string& input, const std::string& output, const RenderOptions& options);

}  // namespace areal::packer
