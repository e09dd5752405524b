// The RBLK section (formats/SPEC.md 3.6): raster content as a blocked summed-area table of
// small integers, a quarter of RSAT's size, still exact and O(1) for any rectangle.
//
// SPEC.md 3.6 is the contract; this header mirrors it. The section is a 64-byte record, a
// directory of one u64 per 16 x 16 block (its byte offset in the data area, or
// RBLK_ABSENT), then the data area: per present block a header (RasterBlockHeader, C
// corners and the predictors: six i64 arrays in layout 0, C corners then five bit-packed
// predictor fields per channel in layout 1) followed by a little-endian bit stream of signed
// edge and local fields.
#pragma once

#include <cstddef>
#include <cstdint>

namespace areal::format {

inline constexpr std::uint32_t TAG_RBLK = 0x4B4C4252u;    // 'R','B','L','K', first char lowest
inline constexpr std::uint32_t RBLK_BLOCK_SIDE = 16;      ///< texels per block side
inline constexpr std::uint32_t RBLK_BLOCK_ENTRIES = 256;  ///< local sums per block and channel
inline constexpr std::uint32_t RBLK_EDGE_ENTRIES = 32;    ///< 16 top + 16 left per channel
inline constexpr std::uint64_t RBLK_ABSENT = ~std::uint64_t(0);
inline constexpr std::uint32_t RBLK_MAX_LOCAL_BITS = 32;
inline constexpr std::uint32_t RBLK_MAX_EDGE_BITS = 56;
inline constexpr std::uint32_t RBLK_MAX_SHIFT = 62;
inline constexpr std::int32_t RBLK_MAX_FRACTION_BITS = 40;
/// Bytes after a block's bit stream, so that an 8-byte load at any field's first byte stays
/// inside the block.
inline constexpr std::uint32_t RBLK_SLACK = 8;
/// Payload kind 3 in a TREE node (SPEC.md 3.2): the RBLK table; index 0.
inline constexpr std::uint32_t PAYLOAD_KIND_RASTER_BLOCKED = 3;

/// The quantisation grid of the stored texels (SPEC.md 3.6).
enum class RblkGrid : std::uint32_t {
    fixed16 = 1,      ///< integer sources: every texel on 2^-16, fraction_bits 16, shifts 0
    block_shift = 2,  ///< float sources: block grid 2^-(fraction_bits - shift)
};

struct RasterBlockedRecord {
    std::uint32_t width;           ///< W, 1..65536
    std::uint32_t height;          ///< H, 1..65536
    std::uint32_t channels;        ///< C, 1..4 (Y, YA, RGB, RGBA as RSAT)
    std::uint32_t block_side;      ///< 16
    std::int32_t fraction_bits;    ///< S: one global unit is 2^-S
    std::uint32_t grid;            ///< RblkGrid
    std::uint32_t blocks_x;        ///< ceil(W / 16)
    std::uint32_t blocks_y;        ///< ceil(H / 16)
    std::uint32_t present_blocks;  ///< directory entries other than RBLK_ABSENT
    std::uint32_t layout;          ///< RBLK_LAYOUT_WORDS (0) or RBLK_LAYOUT_PACKED (1)
    std::uint64_t data_size;       ///< bytes of the data area
    std::uint8_t reserved[16];     ///< zero
};
static_assert(sizeof(RasterBlockedRecord) == 64);
static_assert(offsetof(RasterBlockedRecord, data_size) == 40);

/// RasterBlockedRecord::layout: where a block keeps its predictors (SPEC.md 3.6.2).
/// Layout 0 (the first RBLK files): six arrays of C i64 after the block header (corner,
/// bias, slope_x, slope_y, top_slope, left_slope). Layout 1 (written since): C i64 corners,
/// then the five predictors (bias, slope_x, slope_y, top_slope, left_slope) as signed
/// fields of predictor_bits[c] bits each, predictor after predictor, channel 0 first, zero
/// bits up to the next byte; the edge and local stream follows. Readers take both.
inline constexpr std::uint32_t RBLK_LAYOUT_WORDS = 0;
inline constexpr std::uint32_t RBLK_LAYOUT_PACKED = 1;
inline constexpr std::uint32_t RBLK_PREDICTOR_FIELDS = 5;
/// The widest predictor field: every predictor the packer writes is below 2^55 in magnitude
/// (SPEC.md 3.6's range argument), and one unaligned 8-byte load reads up to 57 bits.
inline constexpr std::uint32_t RBLK_MAX_PREDICTOR_BITS = 57;

/// The fixed start of a present block; then the corners and predictors (layout above), then
/// the bits.
struct RasterBlockHeader {
    std::uint8_t shift[4];           ///< k_c: a block unit is 2^k_c global units
    std::uint8_t local_bits[4];      ///< w_c: bits of each local sum of channel c (1..32)
    std::uint8_t edge_bits[4];       ///< e_c: bits of each edge sum of channel c (1..56)
    std::uint8_t predictor_bits[4];  ///< layout 1: p_c, 1..57; layout 0: zero. Zero for
                                     ///< channels >= C
};
static_assert(sizeof(RasterBlockHeader) == 16);

/// i64 arrays of C after a layout-0 block's RasterBlockHeader.
inline constexpr std::uint32_t RBLK_HEADER_WORDS = 6;

/// Bytes from a block's start to its edge and local stream: the header with its i64 arrays
/// (layout 0), or the header, the corners and the byte-padded predictor fields whose
/// per-channel widths sum to `predictor_bits_sum` (layout 1).
constexpr std::uint64_t rblk_header_bytes(std::uint32_t channels,
                                          std::uint32_t layout = RBLK_LAYOUT_WORDS,
                                          std::uint32_t predictor_bits_sum = 0) {
    if (layout == RBLK_LAYOUT_WORDS)
        return sizeof(RasterBlockHeader) + 8 * RBLK_HEADER_WORDS * std::uint64_t(channels);
    return sizeof(RasterBlockHeader) + 8 * std::uint64_t(channels) +
           (std::uint64_t(RBLK_PREDICTOR_FIELDS) * predictor_bits_sum + 7) / 8;
}

/// Bytes of a block whose channels' widths sum to `edge_bits_sum` and `local_bits_sum`
/// (and `predictor_bits_sum`, layout 1): header, bit stream, slack, rounded up to a multiple
/// of 8.
constexpr std::uint64_t rblk_block_bytes(std::uint32_t channels, std::uint32_t edge_bits_sum,
                                         std::uint32_t local_bits_sum,
                                         std::uint32_t layout = RBLK_LAYOUT_WORDS,
                                         std::uint32_t predictor_bits_sum = 0) {
    const std::uint64_t bits = std::uint64_t(RBLK_EDGE_ENTRIES) * edge_bits_sum +
                               std::uint64_t(RBLK_BLOCK_ENTRIES) * local_bits_sum;
    const std::uint64_t bytes =
        rblk_header_bytes(channels, layout, predictor_bits_sum) + (bits + 7) / 8 + RBLK_SLACK;
    return (bytes + 7) / 8 * 8;
}

}  // namespace areal::format
