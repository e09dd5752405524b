// Validation of the RBLK section (formats/SPEC.md 3.6). Everything is read through memcpy
// after a bounds check written so that it cannot overflow; the directory must describe the
// data area exactly (blocks in directory order, back to back, no gaps), so every present
// block's header, bit stream and slack lie inside the section, and bytes no field uses are
// zero (no CRC-free place carries anything).
#include <areal/format/rblk_reader.hpp>
#include "reader_fail.hpp"

#include <areal/format/reader.hpp>

#include <cinttypes>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace areal::format {

namespace {

using detail::fail;  // reader_fail.hpp

using ull = unsigned long long;

bool all_zero(const std::uint8_t* p, std::uint64_t n) {
    for (std::uint64_t i = 0; i < n; ++i)
        if (p[i] != 0) return false;
    return true;
}

bool check_record(const RasterBlockedRecord& r, std::uint64_t size, std::uint64_t at,
                  std::string* error) {
    if (r.width < 1 || r.width > 65536)
        return fail(error, "RBLK section (offset %llu): width %" PRIu32 " is not 1..65536", ull(at),
                    r.width);
    if (r.height < 1 || r.height > 65536)
        return fail(error, "RBLK section (offset %llu): height %" PRIu32 " is not 1..65536",
                    ull(at), r.height);
    if (r.channels < 1 || r.channels > 4)
        return fail(error, "RBLK section (offset %llu): channels %" PRIu32 " is not 1..4", ull(at),
                    r.channels);
    if (r.block_side != RBLK_BLOCK_SIDE)
        return fail(error, "RBLK section (offset %llu): block_side %" PRIu32 " is not 16", ull(at),
                    r.block_side);
    if (r.grid == std::uint32_t(RblkGrid::fixed16)) {
        if (r.fraction_bits != 16)
            return fail(error,
                        "RBLK section (offset %llu): fraction_bits %" PRId32
                        " with the fixed 2^-16 grid (must be 16)",
                        ull(at), r.fraction_bits);
    } else if (r.grid == std::uint32_t(RblkGrid::block_shift)) {
        if (r.fraction_bits < 0 || r.fraction_bits > RBLK_MAX_FRACTION_BITS)
            return fail(error, "RBLK section (offset %llu): fraction_bits %" PRId32 " is not 0..40",
                        ull(at), r.fraction_bits);
    } else {
        return fail(error, "RBLK section (offset %llu): grid %" PRIu32 " is not 1 or 2", ull(at),
                    r.grid);
    }
    if (r.blocks_x != (r.width + 15) / 16 || r.blocks_y != (r.height + 15) / 16)
        return fail(error,
                    "RBLK section (offset %llu): %" PRIu32 "x%" PRIu32 " blocks for a %" PRIu32
                    "x%" PRIu32 " image (must be ceil(side / 16))",
                    ull(at), r.blocks_x, r.blocks_y, r.width, r.height);
    if (r.layout > RBLK_LAYOUT_PACKED)
        return fail(error, "RBLK section (offset %llu): layout %" PRIu32 " is not 0 or 1", ull(at),
                    r.layout);
    if (!all_zero(r.reserved, sizeof r.reserved))
        return fail(error, "RBLK section (offset %llu): reserved bytes are not zero", ull(at));
    const std::uint64_t directory = 8 * std::uint64_t(r.blocks_x) * r.blocks_y;
    const std::uint64_t fixed = sizeof(RasterBlockedRecord) + directory;
    if (size < fixed || r.data_size != size - fixed)
        return fail(error,
                    "RBLK section (offset %llu): size %llu, but the record, a %llu-byte directory "
                    "and data_size %llu need %llu",
                    ull(at), ull(size), ull(directory), ull(r.data_size),
                    ull(r.data_size <= ~std::uint64_t(0) - fixed ? fixed + r.data_size : 0));
    return true;
}

/// Checks one present block at data-area offset `offset`; sets *bytes to its size.
bool check_block(const RasterBlockedRecord& r, const std::uint8_t* area, std::uint64_t offset,
                 std::uint64_t at, std::uint32_t bx, std::uint32_t by, std::uint64_t* bytes,
                 std::string* error) {
    const std::uint32_t C = r.channels;
    const bool packed = r.layout == RBLK_LAYOUT_PACKED;
    // The fixed part first (layout 1: header and corners; its predictor fields' size follows
    // from the header's widths, checked below with the rest of the block).
    const std::uint64_t fixed_part =
        packed ? sizeof(RasterBlockHeader) + 8 * std::uint64_t(C) : rblk_header_bytes(C);
    if (offset > r.data_size || r.data_size - offset < fixed_part)
        return fail(error,
                    "RBLK section (offset %llu): block (%" PRIu32 ", %" PRIu32
                    ") header at data offset %llu runs past the data area",
                    ull(at), bx, by, ull(offset));
    RasterBlockHeader h;
    std::memcpy(&h, area + offset, sizeof h);
    const bool fixed = r.grid == std::uint32_t(RblkGrid::fixed16);
    std::uint32_t edge_sum = 0, local_sum = 0, predictor_sum = 0;
    for (std::uint32_t c = 0; c < 4; ++c) {
        const bool used = c < C;
        const unsigned p = h.predictor_bits[c];
        const bool ok =
            used ? (h.local_bits[c] >= 1 && h.local_bits[c] <= RBLK_MAX_LOCAL_BITS &&
                    h.edge_bits[c] >= 1 && h.edge_bits[c] <= RBLK_MAX_EDGE_BITS &&
                    h.shift[c] <= (fixed ? 0u : RBLK_MAX_SHIFT) &&
                    (packed ? p >= 1 && p <= RBLK_MAX_PREDICTOR_BITS : p == 0))
                 : (h.local_bits[c] == 0 && h.edge_bits[c] == 0 && h.shift[c] == 0 && p == 0);
        if (!ok)
            return fail(error,
                        "RBLK section (offset %llu): block (%" PRIu32 ", %" PRIu32
                        ") channel %" PRIu32
                        ": shift %u, local bits %u, edge bits %u, predictor bits %u (SPEC.md "
                        "3.6: 1..32 local, 1..56 edge, predictor %s, shift %s, unused 0)",
                        ull(at), bx, by, c, unsigned(h.shift[c]), unsigned(h.local_bits[c]),
                        unsigned(h.edge_bits[c]), p, packed ? "1..57" : "0 in layout 0",
                        fixed ? "0" : "0..62");
        if (used) {
            edge_sum += h.edge_bits[c];
            local_sum += h.local_bits[c];
            predictor_sum += p;
        }
    }
    const std::uint64_t header = rblk_header_bytes(C, r.layout, predictor_sum);
    const std::uint64_t n = rblk_block_bytes(C, edge_sum, local_sum, r.layout, predictor_sum);
    if (r.data_size - offset < n)
        return fail(error,
                    "RBLK section (offset %llu): block (%" PRIu32 ", %" PRIu32
                    ") of %llu bytes at data offset %llu runs past the data area",
                    ull(at), bx, by, ull(n), ull(offset));
    const std::uint64_t bits =
        std::uint64_t(RBLK_EDGE_ENTRIES) * edge_sum + std::uint64_t(RBLK_BLOCK_ENTRIES) * local_sum;
    const std::uint64_t used_bytes = header + (bits + 7) / 8;
    const std::uint8_t* p = area + offset;
    const unsigned tail_bits = unsigned(bits % 8);
    // Layout 1: the bits between the last predictor field and the edge stream's byte.
    const unsigned predictor_tail = unsigned(RBLK_PREDICTOR_FIELDS * predictor_sum % 8);
    if ((packed && predictor_tail != 0 && (p[header - 1] >> predictor_tail) != 0) ||
        (tail_bits != 0 && (p[used_bytes - 1] >> tail_bits) != 0) ||
        !all_zero(p + used_bytes, n - used_bytes))
        return fail(error,
                    "RBLK section (offset %llu): block (%" PRIu32 ", %" PRIu32
                    ") padding after its fields is not zero",
                    ull(at), bx, by);
    *bytes = n;
    return true;
}

}  // namespace

RasterBlockedRecord rblk_record(const std::uint8_t* data) {
    RasterBlockedRecord r;
    std::memcpy(&r, data, sizeof r);
    return r;
}

bool check_rblk(const std::uint8_t* data, std::uint64_t size, std::uint64_t at,
                std::string* error) {
    if (size < sizeof(RasterBlockedRecord))
        return fail(error,
                    "RBLK section (offset %llu): size %llu is smaller than the 64-byte record",
                    ull(at), ull(size));
    const RasterBlockedRecord r = rblk_record(data);
    if (!check_record(r, size, at, error)) return false;
    const std::uint8_t* directory = data + sizeof r;
    const std::uint64_t blocks = std::uint64_t(r.blocks_x) * r.blocks_y;
    const std::uint8_t* area = directory + 8 * blocks;
    // Blocks lie back to back in directory order: the next present block starts where the
    // previous one ended, and the last one ends the data area.
    std::uint64_t expected = 0, present = 0;
    for (std::uint64_t id = 0; id < blocks; ++id) {
        std::uint64_t offset;
        std::memcpy(&offset, directory + 8 * id, 8);
        if (offset == RBLK_ABSENT) continue;
        const auto bx = std::uint32_t(id % r.blocks_x), by = std::uint32_t(id / r.blocks_x);
        if (offset != expected)
            return fail(error,
                        "RBLK section (offset %llu): block (%" PRIu32 ", %" PRIu32
                        ") at data offset %llu, expected %llu (blocks are back to back in "
                        "directory order)",
                        ull(at), bx, by, ull(offset), ull(expected));
        std::uint64_t bytes = 0;
        if (!check_block(r, area, offset, at, bx, by, &bytes, error)) return false;
        expected += bytes;
        ++present;
    }
    if (expected != r.data_size)
        return fail(error,
                    "RBLK section (offset %llu): the blocks end at data offset %llu but data_size "
                    "is %llu",
                    ull(at), ull(expected), ull(r.data_size));
    if (present != r.present_blocks)
        return fail(error,
                    "RBLK section (offset %llu): %llu present blocks, present_blocks says %" PRIu32,
                    ull(at), ull(present), r.present_blocks);
    return true;
}

bool rblk_covers(const std::uint8_t* data, std::uint32_t i0, std::uint32_t j0, std::uint32_t i1,
                 std::uint32_t j1) {
    const RasterBlockedRecord r = rblk_record(data);
    if (i1 > r.width) i1 = r.width;
    if (j1 > r.height) j1 = r.height;
    if (i0 >= i1 || j0 >= j1) return true;
    const std::uint8_t* directory = data + sizeof r;
    for (std::uint32_t by = j0 / 16; by <= (j1 - 1) / 16; ++by)
        for (std::uint32_t bx = i0 / 16; bx <= (i1 - 1) / 16; ++bx) {
            std::uint64_t offset;
            std::memcpy(&offset, directory + 8 * (std::uint64_t(by) * r.blocks_x + bx), 8);
            if (offset == RBLK_ABSENT) return false;
        }
    return true;
}

namespace {

/// The texels [i0, i1) of an axis of n texels that overlap square cell x of level k.
void texel_span(std::uint64_t x, std::uint32_t k, std::uint32_t n, std::uint32_t* i0,
                std::uint32_t* i1) {
    // x < 2^k <= 2^48 and n <= 2^16: the products stay below 2^64.
    *i0 = std::uint32_t((x * n) >> k);
    *i1 = std::uint32_t(((x + 1) * n + (std::uint64_t(1) << k) - 1) >> k);
}

}  // namespace

bool check_blocked_payloads(const std::uint8_t* data, std::uint64_t offset, std::uint64_t size,
                            bool present, TextureView* view, std::string* error) {
    if (present && !check_rblk(data, size, offset, error)) return false;
    const RasterBlockedRecord r = present ? rblk_record(data) : RasterBlockedRecord{};
    // Depth-first over the tree (the reader has checked its shape and levels <= 48): each
    // payload leaf of kind 3 needs every block its square's texels lie in.
    struct Square {
        std::uint32_t node, level;
        std::uint64_t x, y;
    };
    Square stack[4 * (MAX_TREE_DEPTH + 1)];
    int top = 0;
    stack[top++] = {0, 0, 0, 0};
    bool carried = false;
    while (top > 0 && view->nodes != nullptr) {
        const Square s = stack[--top];
        const Node& node = view->nodes[s.node];
        if (node.first_child != 0) {
            if (s.level >= MAX_TREE_DEPTH || top + 4 > int(sizeof stack / sizeof stack[0]))
                continue;  // the tree checks reject both; never overrun the stack
            for (std::uint32_t c = 0; c < 4; ++c)
                stack[top++] = {node.first_child + c, s.level + 1, 2 * s.x + (c & 1u),
                                2 * s.y + (c >> 1)};
            continue;
        }
        if (payload_kind(node.payload) != PayloadKind::raster_blocked) continue;
        carried = true;
        if (payload_index(node.payload) != 0)
            return fail(error,
                        "TREE section: node %" PRIu32 ": blocked raster payload index %" PRIu32
                        " (must be 0)",
                        s.node, payload_index(node.payload));
        if (!present)
            return fail(error,
                        "TREE section: node %" PRIu32
                        " carries a blocked raster payload but the file has no RBLK section",
                        s.node);
        std::uint32_t i0, i1, j0, j1;
        texel_span(s.x, s.level, r.width, &i0, &i1);
        texel_span(s.y, s.level, r.height, &j0, &j1);
        if (!rblk_covers(data, i0, j0, i1, j1))
            return fail(error,
                        "RBLK section (offset %llu): node %" PRIu32 " (level %" PRIu32
                        ") needs texels [%" PRIu32 ", %" PRIu32 ") x [%" PRIu32 ", %" PRIu32
                        "), but a block holding some of them is absent",
                        ull(offset), s.node, s.level, i0, i1, j0, j1);
    }
    if (!present) return true;
    if (!carried)
        return fail(error,
                    "RBLK section (offset %llu): present, but no tree leaf carries a blocked "
                    "raster payload",
                    ull(offset));
    if (view->info == nullptr || view->info->kind != std::uint32_t(TextureKind::raster) ||
        view->info->source_width != r.width || view->info->source_height != r.height)
        return fail(error,
                    "INFO section: kind or source size does not match the RBLK table's raster "
                    "%" PRIu32 "x%" PRIu32,
                    r.width, r.height);
    view->raster_blocked = data;
    view->raster_blocked_size = size;
    return true;
}

}  // namespace areal::format
