// The raster packer's summed-area table (SPEC.md 3.3) as it is built: one buffer holding the
// RSAT record and (W+1) x (H+1) x C int64 slots. Pass 1 (raster_source.hpp) fills the texel
// slots with doubles; finish_table() quantises them in place and turns them into prefix sums.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace areal::packer {

struct RasterTable {
    int width = 0, height = 0, channels = 0;
    std::size_t row = 0;                    ///< slots per table row: (W + 1) * C
    std::unique_ptr<std::int64_t[]> words;  ///< RSAT record (8 words), then the table
    std::size_t word_count = 0;
    /// Quantised mode instead (the blocked payload's fixed 2^-16 grid, SPEC.md 3.6: integer
    /// sources): q = round(v 2^16) of texel (i, j), channel c at (j W + i) C + c, half the
    /// doubles' memory; `first` keeps texel (0, 0)'s decoded doubles (a uniform image's colour
    /// is that exactly). words is then empty.
    std::unique_ptr<std::int32_t[]> q32;
    double first[4] = {0, 0, 0, 0};

    std::int64_t* table() { return words.get() + 8; }
    const std::int64_t* table() const { return words.get() + 8; }
    std::uint64_t bytes() const { return std::uint64_t(word_count) * 8; }
    bool quantised() const { return q32 != nullptr; }
    std::uint64_t quantised_bytes() const {
        return 4 * std::uint64_t(width) * std::uint64_t(height) * std::uint64_t(channels);
    }
};

/// Bytes of the RSAT section (record + table) for a W x H x C image.
std::uint64_t raster_table_bytes(int width, int height, int channels);

/// Allocates the table without zero-filling it: pages are touched only as rows are decoded,
/// so a file whose header claims more than its body holds fails after reading what is there,
/// not after writing gigabytes of zeros. A failed allocation throws PackError saying how much
/// was asked for `what`.
RasterTable allocate_table(int width, int height, int channels, const std::string& what);

/// The quantised-mode buffer (RasterTable::q32) for a W x H x C image, untouched as
/// allocate_table's; throws PackError as it does.
RasterTable allocate_quantised(int width, int height, int channels, const std::string& what);

void store_double(std::int64_t* slot, double v);
double load_double(const std::int64_t* slot);

/// Largest s in [0, 40] with W*H*round(max_abs * 2^s) < 2^62, or -1 (SPEC.md 3.3).
int choose_fraction_bits(std::uint64_t texels, double max_abs);

/// Quantises every texel slot (q = round(v * 2^s)) and turns the table into prefix sums, in
/// parallel, deterministically; writes the RSAT record. Returns the table's total per channel
/// divided by the texel count (the root mean, in stored channels) in `mean`.
void finish_table(RasterTable& table, int fraction_bits, double* mean);

}  // namespace areal::packer
