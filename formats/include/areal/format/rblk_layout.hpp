// The RBLK section (formats/SPEC.md 3.6): raster content as a blocked summed-area table of
// small integers, a quarter of RSAT's size, still exact and O(1) for any rectangle.
//
// SPEC.md 3.6 is the contract; this header mirrors it. The section is a 64-byte record, a
// directory of one u64 per 16 x 16 block (its byte offset in the data area, or
// RBLK_ABSENT), then the data area: per present block a header (RasterBlockHeader and
// C corners, C biases) followed by a little-endian bit stream of signed fields.
#pragma once

#include <cstddef>
#include <cstdint>

namespace areal::format {

inline constexpr std::uint32_t TAG_RBLK = 0x4B4C4252u;  // 'R','B','L','K', first char lowest
inline constexpr std::uint32_t RBLK_BLOCK_SIDE = 16;     ///< texels per block side
inline constexpr std::uint32_t RBLK_BLOCK_ENTRIES = 256; ///< local sums per block and channel
inline constexpr std::uint32_t RBLK_EDGE_ENTRIES = 32;   ///< 16 top + 16 left per channel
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
    std::uint32_t width;          ///< W, 1..65536
    std::uint32_t height;         ///< H, 1..65536
    std::uint32_t channels;       ///< C, 1..4 (Y, YA, RGB, RGBA as RSAT)
    std::uint32_t block_side;     ///< 16
    std::int32_t fraction_bits;   ///< S: one global unit is 2^-S
    std::uint32_t grid;           ///< RblkGrid
    std::uint32_t blocks_x;       ///< ceil(W / 16)
    std::uint32_t blocks_y;       ///< ceil(H / 16)
    std::uint32_t present_blocks; ///< directory entries other than RBLK_ABSENT
    std::uint32_t reserved0;      ///< zero
    std::uint64_t data_size;      ///< bytes of the data area
    std::uint8_t reserved[16];    ///< zero
};
static_assert(sizeof(RasterBlockedRecord) == 64);
static_assert(offsetof(RasterBlockedRecord, data_size) == 40);

/// The fixed start of a present block; RBLK_HEADER_WORDS arrays of C i64 follow (corner,
/// bias, slope_x, slope_y, top_slope, left_slope: SPEC.md 3.6), then the bits.
struct RasterBlockHeader {
    std::uint8_t shift[4];       ///< k_c: a block unit is 2^k_c global units
    std::uint8_t local_bits[4];  ///< w_c: bits of each local sum of channel c (1..32)
    std::uint8_t edge_bits[4];   ///< e_c: bits of each edge sum of channel c (1..56)
    std::uint8_t reserved[4];    ///< zero; entries of channels >= C are zero too
};
static_assert(sizeof(RasterBlockHeader) == 16);

/// i64 arrays of C after a block's RasterBlockHeader.
inline constexpr std::uint32_t RBLK_HEADER_WORDS = 6;

/// Bytes of a block's header with its i64 arrays.
constexpr std::uint64_t rblk_header_bytes(std::uint32_t channels) {
    return sizeof(RasterBlockHeader) + 8 * RBLK_HEADER_WORDS * std::uint64_t(channels);
}

/// Bytes of a block whose channels' widths sum to `edge_bits_sum` and `local_bits_sum`:
/// header, bit stream, slack, rounded up to a multiple of 8.
constexpr std::uint64_t rblk_block_bytes(std::uint32_t channels, std::uint32_t edge_bits_sum,
                                         std::uint32_t local_bits_sum) {
    const std::uint64_t bits = std::uint64_t(RBLK_EDGE_ENTRIES) * edge_bits_sum +
                               std::uint64_t(RBLK_BLOCK_ENTRIES) * local_bits_sum;
    const std::uint64_t bytes = rblk_header_bytes(channels) + (bits + 7) / 8 + RBLK_SLACK;
    return (bytes + 7) / 8 * 8;
}

}  // namespace areal::format
