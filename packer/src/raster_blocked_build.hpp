// Building the blocked raster payload (formats/SPEC.md 3.6, section RBLK) from linear
// premultiplied texel values: quantisation onto the documented grid, per-block local sums,
// exact corner and edge sums, bit packing. Deterministic for any thread count.
#pragma once

#include <areal/format/layout.hpp>
#include <areal/format/rblk_layout.hpp>
#include <areal/format/reader.hpp>

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace areal::packer {

/// std::llround (half away from zero) without the library call, for |x| < 2^62: x minus its
/// truncation is exact, so the comparison with 1/2 decides exactly as llround does.
inline std::int64_t round_half_away(double x) {
    std::int64_t r = std::int64_t(x);
    const double frac = x - double(r);
    if (frac >= 0.5) ++r;
    else if (frac <= -0.5) --r;
    return r;
}

/// The quantisation grid (SPEC.md 3.6) and how wide a block's local sums may grow.
struct BlockedGrid {
    format::RblkGrid grid = format::RblkGrid::fixed16;
    int fraction_bits = 16;   ///< S: a global unit is 2^-S
    int max_local_bits = 32;  ///< block_shift grid: the smallest shift keeping locals this narrow
    /// The block layout written (SPEC.md 3.6.2): bit-packed predictors; RBLK_LAYOUT_WORDS
    /// writes the first files' i64 predictor arrays (tests of the reader's compatibility).
    std::uint32_t layout = format::RBLK_LAYOUT_PACKED;
};

/// The grid for a source sample format (SPEC.md 3.1 codes) and an image of `texels` values
/// with largest magnitude `max_abs`: u8, u16 and u32 sources get the fixed 2^-16 grid; half
/// gets per-block shifts with locals of at most 24 bits, f32 at most 32 bits, and S the
/// largest value <= 40 with texels * max_abs * 2^S < 2^55 (so every F fits 56 bits). Returns
/// fraction_bits -1 when even S = 0 is too fine (values too large for the format).
BlockedGrid blocked_grid_for(format::SourceFormat source, std::uint64_t texels, double max_abs);

/// The image to encode: W x H texels of C channels (1..4), row j's W * C channel-interleaved
/// values written by `row(j, out)`. Rows are asked for in order 0, 1, ..., H - 1, once each.
struct BlockedImage {
    int width = 0, height = 0, channels = 0;
    std::function<void(int j, double* out)> row;
    /// The builder throws PackError as soon as the section grows past this many bytes (the
    /// output limit: a blocked table's size is known only as it is built).
    std::uint64_t max_section_bytes = ~std::uint64_t(0);
};

/// The built section and what it stores.
struct BlockedTable {
    std::vector<std::uint8_t> section;  ///< the RBLK section, record to data area
    double mean[4] = {0, 0, 0, 0};      ///< exact mean of the stored values per channel
    double max_deviation = 0;           ///< largest |stored - value| over all texels
    std::uint64_t present_blocks = 0;
    int fraction_bits = 0;
};

/// Builds the RBLK section. `present` (blocks_y * blocks_x flags, row-major) says which
/// blocks are stored; empty means all. Absent blocks still count in the corner and edge sums
/// of the others (F is the whole image's). Uses the calling TBB arena.
BlockedTable build_raster_blocked(const BlockedImage& image, const BlockedGrid& grid,
                                  const std::vector<std::uint8_t>& present = {});

/// `areal-pack info`'s lines for a file with an RBLK section: grid, blocks present, cost.
void describe_rblk(const format::TextureView& view, std::ostream* out);

}  // namespace areal::packer
