// Validating reader for packed textures: the checks of formats/SPEC.md section 5, in order.
//
// Every byte of the input is hostile until checked. Reads go through memcpy or through
// pointers whose whole extent was bounds-checked first; all offset arithmetic is done so that
// it cannot overflow (a + b <= size is tested as b <= size && a <= size - b). The only
// allocation is the error message.
#include <areal/format/reader.hpp>
#include "reader_fail.hpp"

#include <areal/format/crc32.hpp>
#include <areal/format/meta.hpp>
#include <areal/format/rblk_reader.hpp>
#include <areal/format/vgeo_reader.hpp>

#include <cinttypes>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace areal::format {
namespace {

using detail::fail;  // reader_fail.hpp

/// A tag as text: four printable ASCII characters, or hex when any is not printable.
struct TagText {
    char text[16];
    explicit TagText(std::uint32_t tag) {
        bool printable = true;
        for (int i = 0; i < 4; ++i) {
            const unsigned ch = (tag >> (8 * i)) & 0xFFu;
            if (ch < 0x20 || ch > 0x7E) printable = false;
        }
        if (printable) {
            for (int i = 0; i < 4; ++i) text[i] = char((tag >> (8 * i)) & 0xFFu);
            text[4] = 0;
        } else {
            std::snprintf(text, sizeof text, "0x%08" PRIX32, tag);
        }
    }
};

constexpr std::uint64_t HEADER_SIZE = sizeof(FileHeader);
constexpr std::uint64_t ENTRY_SIZE = sizeof(SectionEntry);

/// A section that passed the table checks.
struct Located {
    const std::uint8_t* data = nullptr;
    std::uint64_t offset = 0;
    std::uint64_t size = 0;
    bool present = false;
};

/// SPEC.md 5: reserved bytes are zero (no CRC protects their meaning, so they carry none).
/// Returns the offset of the first non-zero byte of [p, p + n), or -1.
long long first_nonzero(const std::uint8_t* p, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k)
        if (p[k] != 0) return (long long)k;
    return -1;
}

bool check_info(const Located& s, TextureView* view, std::string* error) {
    const unsigned long long at = s.offset;
    if (s.size < sizeof(InfoRecord))
        return fail(error,
                    "INFO section (offset %llu): size %llu is smaller than the %zu-byte record", at,
                    (unsigned long long)s.size, sizeof(InfoRecord));
    const auto* info = reinterpret_cast<const InfoRecord*>(s.data);
    if (const long long k = first_nonzero(info->reserved, sizeof info->reserved); k >= 0)
        return fail(error, "INFO section (offset %llu): reserved byte at offset %llu is not zero",
                    at, at + offsetof(InfoRecord, reserved) + (unsigned long long)k);
    if (info->kind != std::uint32_t(TextureKind::raster) &&
        info->kind != std::uint32_t(TextureKind::vector))
        return fail(error,
                    "INFO section (offset %llu): kind %" PRIu32
                    " at byte %llu is not 1 (raster) or 2 (vector)",
                    at, info->kind, at + offsetof(InfoRecord, kind));
    if (info->tree_depth > MAX_TREE_DEPTH)
        return fail(error,
                    "INFO section (offset %llu): tree_depth %" PRIu32
                    " at byte %llu exceeds %" PRIu32,
                    at, info->tree_depth, at + offsetof(InfoRecord, tree_depth), MAX_TREE_DEPTH);
    if (info->source_channels < 1 || info->source_channels > 4)
        return fail(error,
                    "INFO section (offset %llu): source_channels %" PRIu32
                    " at byte %llu is not 1..4",
                    at, info->source_channels, at + offsetof(InfoRecord, source_channels));
    if (info->source_format < 1 || info->source_format > 6)
        return fail(
            error, "INFO section (offset %llu): source_format %" PRIu32 " at byte %llu is not 1..6",
            at, info->source_format, at + offsetof(InfoRecord, source_format));
    if (info->source_transfer < 1 || info->source_transfer > 2)
        return fail(error,
                    "INFO section (offset %llu): source_transfer %" PRIu32
                    " at byte %llu is not 1 or 2",
                    at, info->source_transfer, at + offsetof(InfoRecord, source_transfer));
    if (info->source_alpha > 2)
        return fail(error,
                    "INFO section (offset %llu): source_alpha %" PRIu32 " at byte %llu is not 0..2",
                    at, info->source_alpha, at + offsetof(InfoRecord, source_alpha));
    if (info->name_length > MAX_NAME_LENGTH)
        return fail(error,
                    "INFO section (offset %llu): name_length %" PRIu32
                    " at byte %llu exceeds %" PRIu32,
                    at, info->name_length, at + offsetof(InfoRecord, name_length), MAX_NAME_LENGTH);
    if (info->generator_length > MAX_GENERATOR_LENGTH)
        return fail(error,
                    "INFO section (offset %llu): generator_length %" PRIu32
                    " at byte %llu exceeds %" PRIu32,
                    at, info->generator_length, at + offsetof(InfoRecord, generator_length),
                    MAX_GENERATOR_LENGTH);
    const std::uint64_t expected =
        sizeof(InfoRecord) + std::uint64_t(info->name_length) + info->generator_length;
    if (s.size != expected)
        return fail(error,
                    "INFO section (offset %llu): size %llu, but 128 + name_length %" PRIu32
                    " + generator_length %" PRIu32 " = %llu",
                    at, (unsigned long long)s.size, info->name_length, info->generator_length,
                    (unsigned long long)expected);
    view->info = info;
    const char* strings = reinterpret_cast<const char*>(s.data + sizeof(InfoRecord));
    view->source_name = std::string_view(strings, info->name_length);
    view->generator = std::string_view(strings + info->name_length, info->generator_length);
    return true;
}

bool check_tree(const Located& s, TextureView* view, bool* has_raster, std::string* error) {
    const unsigned long long at = s.offset;
    if (s.size < sizeof(TreeRecord))
        return fail(error,
                    "TREE section (offset %llu): size %llu is smaller than the %zu-byte record", at,
                    (unsigned long long)s.size, sizeof(TreeRecord));
    const auto* rec = reinterpret_cast<const TreeRecord*>(s.data);
    if (rec->reserved[0] != 0 || rec->reserved[1] != 0 || rec->reserved[2] != 0)
        return fail(error, "TREE section (offset %llu): reserved words at offset %llu are not zero",
                    at, at + 4);
    const std::uint32_t n = rec->node_count;
    if (n < 1) return fail(error, "TREE section (offset %llu): node_count is 0", at);
    const std::uint64_t expected = sizeof(TreeRecord) + std::uint64_t(sizeof(Node)) * n;
    if (s.size != expected)
        return fail(error,
                    "TREE section (offset %llu): size %llu, but 16 + 24 * node_count %" PRIu32
                    " = %llu",
                    at, (unsigned long long)s.size, n, (unsigned long long)expected);
    const std::uint32_t tree_depth = view->info->tree_depth;
    if (view->info->node_count != n)
        return fail(error,
                    "INFO section: node_count %" PRIu32
                    " does not match the TREE section's %" PRIu32,
                    view->info->node_count, n);
    const auto* nodes = reinterpret_cast<const Node*>(s.data + sizeof(TreeRecord));
    const std::uint32_t max_level = tree_depth < MAX_TREE_DEPTH ? tree_depth : MAX_TREE_DEPTH;

    // One pass, O(1) memory (SPEC.md 3.2). In breadth-first order the children of the m-th
    // internal node are nodes 1+4m .. 4+4m, so after all internal nodes of levels < L are
    // counted (m of them), the nodes of levels <= L are exactly [0, 1+4m). A node at or past
    // that bound when its level starts has no parent.
    std::uint64_t internal = 0;   // internal nodes seen so far (m)
    std::uint64_t level_end = 1;  // one past the last node of the current level
    std::uint32_t level = 0;
    std::uint32_t leaves = 0;
    *has_raster = false;
    for (std::uint32_t i = 0; i < n; ++i) {
        const Node& node = nodes[i];
        const unsigned long long node_at = at + sizeof(TreeRecord) + 24ull * i;
        if (i == level_end) {
            ++level;
            level_end = 1 + 4 * internal;
            if (level_end <= i)
                return fail(error,
                            "TREE section (offset %llu): node %" PRIu32
                            " (byte %llu) has no parent: the tree is not in breadth-first order",
                            at, i, node_at);
            if (level > max_level)
                return fail(error,
                            "TREE section (offset %llu): node %" PRIu32 " is at level %" PRIu32
                            ", deeper than %s %" PRIu32,
                            at, i, level, tree_depth < MAX_TREE_DEPTH ? "tree_depth" : "the limit",
                            max_level);
        }
        for (int c = 0; c < 4; ++c)
            if (!std::isfinite(node.mean[c]))
                return fail(error,
                            "TREE section (offset %llu): node %" PRIu32
                            ": mean[%d] at byte %llu is not finite",
                            at, i, c, node_at + 4ull * unsigned(c));
        if (node.first_child != 0) {
            const std::uint32_t fc = node.first_child;
            if (fc <= i)
                return fail(error,
                            "TREE section (offset %llu): node %" PRIu32 ": first_child %" PRIu32
                            " is not after the node",
                            at, i, fc);
            if (std::uint64_t(fc) + 3 >= n)
                return fail(error,
                            "TREE section (offset %llu): node %" PRIu32 ": first_child %" PRIu32
                            " + 3 is outside node_count %" PRIu32,
                            at, i, fc, n);
            if (fc != 1 + 4 * internal)
                return fail(error,
                            "TREE section (offset %llu): node %" PRIu32 ": first_child %" PRIu32
                            ", breadth-first order requires %llu",
                            at, i, fc, (unsigned long long)(1 + 4 * internal));
            if (node.payload != 0)
                return fail(error,
                            "TREE section (offset %llu): node %" PRIu32
                            ": an internal node carries payload 0x%08" PRIX32 " (only leaves may)",
                            at, i, node.payload);
            ++internal;
        } else {
            ++leaves;
            if (node.payload != 0) {
                const PayloadKind kind = payload_kind(node.payload);
                const std::uint32_t index = payload_index(node.payload);
                if (kind == PayloadKind::raster) {
                    // SPEC.md 3.2: the raster payload answers the whole unit texture, so
                    // only a root leaf may carry it.
                    if (i != 0)
                        return fail(error,
                                    "TREE section (offset %llu): node %" PRIu32
                                    ": raster payload on a node other than the root",
                                    at, i);
                    if (index != 0)
                        return fail(error,
                                    "TREE section (offset %llu): node %" PRIu32
                                    ": raster payload index %" PRIu32 " (must be 0)",
                                    at, i, index);
                    *has_raster = true;
                } else if (kind == PayloadKind::vector) {
                    // Checked against VGEO by check_vector_payloads (vgeo_reader.cpp).
                } else if (kind == PayloadKind::raster_blocked) {
                    // Checked against RBLK by check_blocked_payloads (rblk_reader.cpp).
                } else {
                    return fail(error,
                                "TREE section (offset %llu): node %" PRIu32
                                ": unknown payload kind %" PRIu32,
                                at, i, std::uint32_t(kind));
                }
            }
        }
    }
    if (std::uint64_t(n) != 1 + 4 * internal)
        return fail(error,
                    "TREE section (offset %llu): node_count %" PRIu32
                    " but %llu internal nodes imply %llu",
                    at, n, (unsigned long long)internal, (unsigned long long)(1 + 4 * internal));
    if (view->info->leaf_count != leaves)
        return fail(error,
                    "INFO section: leaf_count %" PRIu32 " does not match the %" PRIu32
                    " leaves of the TREE section",
                    view->info->leaf_count, leaves);
    view->nodes = nodes;
    view->node_count = n;
    view->leaf_count = leaves;
    view->max_node_level = level;
    return true;
}

bool check_rsat(const Located& s, std::string* error, const RasterSatRecord** out) {
    const unsigned long long at = s.offset;
    if (s.size < sizeof(RasterSatRecord))
        return fail(error,
                    "RSAT section (offset %llu): size %llu is smaller than the %zu-byte record", at,
                    (unsigned long long)s.size, sizeof(RasterSatRecord));
    const auto* r = reinterpret_cast<const RasterSatRecord*>(s.data);
    if (const long long k = first_nonzero(r->reserved, sizeof r->reserved); k >= 0)
        return fail(error, "RSAT section (offset %llu): reserved byte at offset %llu is not zero",
                    at, at + offsetof(RasterSatRecord, reserved) + (unsigned long long)k);
    if (r->width < 1 || r->width > MAX_RASTER_SIDE)
        return fail(error,
                    "RSAT section (offset %llu): width %" PRIu32 " at byte %llu is not 1..%" PRIu32,
                    at, r->width, at + offsetof(RasterSatRecord, width), MAX_RASTER_SIDE);
    if (r->height < 1 || r->height > MAX_RASTER_SIDE)
        return fail(
            error, "RSAT section (offset %llu): height %" PRIu32 " at byte %llu is not 1..%" PRIu32,
            at, r->height, at + offsetof(RasterSatRecord, height), MAX_RASTER_SIDE);
    if (r->channels < 1 || r->channels > 4)
        return fail(error,
                    "RSAT section (offset %llu): channels %" PRIu32 " at byte %llu is not 1..4", at,
                    r->channels, at + offsetof(RasterSatRecord, channels));
    if (r->fraction_bits < 0 || r->fraction_bits > MAX_FRACTION_BITS)
        return fail(
            error,
            "RSAT section (offset %llu): fraction_bits %" PRId32 " at byte %llu is not 0..%" PRId32,
            at, r->fraction_bits, at + offsetof(RasterSatRecord, fraction_bits), MAX_FRACTION_BITS);
    // No overflow: (65537^2 * 4 * 8) < 2^38.
    const std::uint64_t expected = raster_sat_section_size(r->width, r->height, r->channels);
    if (s.size != expected)
        return fail(error,
                    "RSAT section (offset %llu): size %llu, but a %" PRIu32 "x%" PRIu32 "x%" PRIu32
                    " table needs %llu",
                    at, (unsigned long long)s.size, r->width, r->height, r->channels,
                    (unsigned long long)expected);
    *out = r;
    return true;
}

/// NMEA (SPEC.md 3.7): the node means in double, one per TREE node, finite, and each the
/// TREE section's float mean before rounding (the two sections state the same means).
bool check_nmea(const Located& s, TextureView* view, std::string* error) {
    const unsigned long long at = s.offset;
    if (s.size < sizeof(MeansRecord))
        return fail(error,
                    "NMEA section (offset %llu): size %llu is smaller than the %zu-byte record", at,
                    (unsigned long long)s.size, sizeof(MeansRecord));
    const auto* rec = reinterpret_cast<const MeansRecord*>(s.data);
    if (rec->reserved[0] != 0 || rec->reserved[1] != 0 || rec->reserved[2] != 0)
        return fail(error, "NMEA section (offset %llu): reserved words at offset %llu are not zero",
                    at, at + 4);
    if (rec->node_count != view->node_count)
        return fail(error,
                    "NMEA section (offset %llu): node_count %" PRIu32
                    " does not match the TREE section's %" PRIu32,
                    at, rec->node_count, view->node_count);
    const std::uint64_t expected = sizeof(MeansRecord) + 32ull * rec->node_count;
    if (s.size != expected)
        return fail(error,
                    "NMEA section (offset %llu): size %llu, but 16 + 32 * node_count %" PRIu32
                    " = %llu",
                    at, (unsigned long long)s.size, rec->node_count, (unsigned long long)expected);
    // 64-aligned section + 16-byte record: the doubles are 8-aligned.
    const auto* means = reinterpret_cast<const double*>(s.data + sizeof(MeansRecord));
    for (std::uint32_t i = 0; i < rec->node_count; ++i)
        for (int c = 0; c < 4; ++c) {
            const double m = means[4 * std::size_t(i) + std::size_t(c)];
            const unsigned long long byte =
                at + sizeof(MeansRecord) + 32ull * i + 8ull * unsigned(c);
            if (!std::isfinite(m))
                return fail(error,
                            "NMEA section (offset %llu): node %" PRIu32
                            ": mean[%d] at byte %llu is not finite",
                            at, i, c, byte);
            if (float(m) != view->nodes[i].mean[c])
                return fail(error,
                            "NMEA section (offset %llu): node %" PRIu32
                            ": mean[%d] %.17g at byte %llu does not round to the TREE mean %.9g",
                            at, i, c, m, byte, double(view->nodes[i].mean[c]));
        }
    view->node_means = means;
    return true;
}

/// ceil(log2(max(w, h))): the level whose squares are no larger than a texel (SPEC.md 3.1).
std::uint32_t raster_depth(std::uint32_t w, std::uint32_t h) {
    const std::uint32_t m = w > h ? w : h;
    std::uint32_t d = 0;
    while ((std::uint64_t(1) << d) < m) ++d;
    return d;
}

/// The RSAT channel count the INFO section implies (SPEC.md 5): one grey or three colour
/// channels, plus alpha when the source had one.
std::uint32_t implied_channels(const InfoRecord& info) {
    const std::uint32_t alpha = info.source_alpha != 0 ? 1 : 0;
    const std::uint32_t colour = info.source_channels >= 3 + alpha ? 3 : 1;
    return colour + alpha;
}

}  // namespace

bool is_unsupported_version(const void* data, std::size_t size) {
    if (data == nullptr || size < HEADER_SIZE) return false;
    FileHeader h;
    std::memcpy(&h, data, sizeof h);
    return std::memcmp(h.magic, MAGIC, sizeof MAGIC) == 0 && h.version_major != VERSION_MAJOR;
}

ReadFailure classify_failure(const void* data, std::size_t size) {
    if (data == nullptr || size < HEADER_SIZE) return ReadFailure::corrupt;
    FileHeader h;
    std::memcpy(&h, data, sizeof h);
    if (std::memcmp(h.magic, MAGIC, sizeof MAGIC) != 0) return ReadFailure::corrupt;
    if (h.version_major != VERSION_MAJOR) return ReadFailure::unsupported;
    return h.version_minor > VERSION_MINOR ? ReadFailure::unsupported : ReadFailure::corrupt;
}

bool read_texture(const void* data, std::size_t size, const ReadOptions& options, TextureView* out,
                  std::string* error) {
    if (out == nullptr) return fail(error, "read_texture: null output view");
    if (size == 0) return fail(error, "file is 0 bytes, shorter than the 64-byte header");
    if (data == nullptr) return fail(error, "read_texture: null data");
    if ((reinterpret_cast<std::uintptr_t>(data) & 7u) != 0)
        return fail(error, "read_texture: buffer is not 8-byte aligned");
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    const unsigned long long file_bytes = size;

    // 1. Header: size, magic, major version, header size, flags.
    if (size < HEADER_SIZE)
        return fail(error, "file is %llu bytes, shorter than the 64-byte header", file_bytes);
    const auto* h = reinterpret_cast<const FileHeader*>(bytes);
    if (std::memcmp(h->magic, MAGIC, sizeof MAGIC) != 0)
        return fail(error, "not an areal packed texture: bad magic at offset 0");
    if (h->version_major != VERSION_MAJOR)
        return fail(error, "unsupported format version %u.%u at offset 8 (this reader reads %u.x)",
                    unsigned(h->version_major), unsigned(h->version_minor),
                    unsigned(VERSION_MAJOR));
    if (h->header_size != HEADER_SIZE)
        return fail(error, "header: header_size %" PRIu32 " at offset 12, expected 64",
                    h->header_size);
    if (h->flags != 0)
        return fail(error, "header: unknown flags 0x%08" PRIX32 " at offset 24", h->flags);
    for (std::size_t k = 0; k < sizeof h->reserved; ++k)
        if (h->reserved[k] != 0)
            return fail(error, "header: reserved byte at offset %llu is not zero",
                        (unsigned long long)(48 + k));

    // 2. Truncation (or trailing bytes) before anything else is read.
    if (h->file_size != size)
        return fail(error, "header: file_size %llu at offset 16, but the file is %llu bytes (%s)",
                    (unsigned long long)h->file_size, file_bytes,
                    h->file_size > size ? "truncated" : "trailing bytes");

    // 3. Section table and header CRC.
    const std::uint32_t n = h->section_count;
    if (n < 1 || n > MAX_SECTIONS)
        return fail(error, "header: section_count %" PRIu32 " at offset 28 is not 1..%" PRIu32, n,
                    MAX_SECTIONS);
    if (h->section_table_offset != HEADER_SIZE)
        return fail(error, "header: section_table_offset %llu at offset 32, expected 64",
                    (unsigned long long)h->section_table_offset);
    if (h->section_entry_size != ENTRY_SIZE)
        return fail(error, "header: section_entry_size %" PRIu32 " at offset 40, expected 32",
                    h->section_entry_size);
    const std::uint64_t table_end = HEADER_SIZE + ENTRY_SIZE * n;
    if (table_end > size)
        return fail(error,
                    "header: section table (offset 64, %" PRIu32
                    " entries) ends at byte %llu, past the end of the %llu-byte file",
                    n, (unsigned long long)table_end, file_bytes);
    const auto* table = reinterpret_cast<const SectionEntry*>(bytes + HEADER_SIZE);
    if (options.verify_checksums) {
        const std::uint32_t crc = header_crc32(bytes, table, std::size_t(ENTRY_SIZE * n));
        if (crc != h->header_crc32)
            return fail(
                error,
                "header: header_crc32 0x%08" PRIX32
                " at offset 44 does not match the header and section table (computed 0x%08" PRIX32
                ")",
                h->header_crc32, crc);
    }

    // 4. Each section: alignment, bounds, overlap, unique tags, CRC.
    TextureView view;
    view.header = h;
    Located info, tree, rsat;
    Located nmea;  // SPEC.md 3.7
    Located meta;  // SPEC.md 3.4, validated in meta_reader.cpp
    Located vgeo;  // SPEC.md 3.5, validated in vgeo_reader.cpp
    Located rblk;  // SPEC.md 3.6, validated in rblk_reader.cpp
    for (std::uint32_t i = 0; i < n; ++i) {
        const SectionEntry& e = table[i];
        const TagText tag(e.tag);
        const unsigned long long entry_at = HEADER_SIZE + ENTRY_SIZE * i;
        if (e.flags != 0)
            return fail(error,
                        "section %" PRIu32
                        " '%s' (table entry at offset %llu): unknown flags 0x%08" PRIX32,
                        i, tag.text, entry_at, e.flags);
        if (e.reserved != 0)
            return fail(error,
                        "section %" PRIu32
                        " '%s' (table entry at offset %llu): reserved field "
                        "at offset %llu is not zero",
                        i, tag.text, entry_at, entry_at + 28);
        if (e.offset % SECTION_ALIGNMENT != 0)
            return fail(error,
                        "section %" PRIu32
                        " '%s' (table entry at offset %llu): offset %llu is not a multiple of 64",
                        i, tag.text, entry_at, (unsigned long long)e.offset);
        if (e.offset < table_end)
            return fail(error,
                        "section %" PRIu32
                        " '%s' (table entry at offset %llu): offset %llu lies inside the header or "
                        "section table (ends at %llu)",
                        i, tag.text, entry_at, (unsigned long long)e.offset,
                        (unsigned long long)table_end);
        if (e.size > size || e.offset > size - e.size)
            return fail(error,
                        "section %" PRIu32
                        " '%s' (table entry at offset %llu): offset %llu + size %llu is past the "
                        "end of the %llu-byte file",
                        i, tag.text, entry_at, (unsigned long long)e.offset,
                        (unsigned long long)e.size, file_bytes);
        for (std::uint32_t k = 0; k < i; ++k) {
            const SectionEntry& o = table[k];
            if (o.tag == e.tag)
                return fail(error,
                            "section %" PRIu32
                            " '%s' (table entry at offset %llu): tag repeats section %" PRIu32,
                            i, tag.text, entry_at, k);
            // Both extents are inside the file (checked above), so the ends cannot overflow.
            if (e.size != 0 && o.size != 0 && e.offset < o.offset + o.size &&
                o.offset < e.offset + e.size)
                return fail(
                    error,
                    "section %" PRIu32 " '%s' (offset %llu, size %llu) overlaps section %" PRIu32
                    " '%s' (offset %llu, size %llu)",
                    i, tag.text, (unsigned long long)e.offset, (unsigned long long)e.size, k,
                    TagText(o.tag).text, (unsigned long long)o.offset, (unsigned long long)o.size);
        }
        if (options.verify_checksums) {
            const std::uint32_t crc = crc32(bytes + e.offset, std::size_t(e.size));
            if (crc != e.crc32)
                return fail(error,
                            "%s section (offset %llu, size %llu): CRC-32 0x%08" PRIX32
                            " does not match the stored 0x%08" PRIX32,
                            tag.text, (unsigned long long)e.offset, (unsigned long long)e.size, crc,
                            e.crc32);
        }
        Located loc{bytes + e.offset, e.offset, e.size, true};
        if (e.tag == TAG_INFO) info = loc;
        else if (e.tag == TAG_TREE) tree = loc;
        else if (e.tag == TAG_RSAT) rsat = loc;
        else if (e.tag == TAG_NMEA) nmea = loc;
        else if (e.tag == TAG_META) meta = loc;
        else if (e.tag == TAG_VGEO) vgeo = loc;
        else if (e.tag == TAG_RBLK) rblk = loc;
        // Unknown tags (META, a newer minor's sections) are skipped.
    }

    // Padding (SPEC.md 1): every byte outside the header, the table and the sections is zero.
    // Section CRCs do not cover it, so this is what catches corruption there. The gaps are
    // walked in file order by repeatedly taking the nearest section at or after the cursor
    // (O(n^2) with n <= 16, no memory).
    for (std::uint64_t cursor = table_end; cursor < size;) {
        std::uint64_t next = size, next_end = size;
        for (std::uint32_t i = 0; i < n; ++i) {
            const SectionEntry& e = table[i];
            if (e.size != 0 && e.offset + e.size > cursor && e.offset < next) {
                next = e.offset < cursor ? cursor : e.offset;
                next_end = e.offset + e.size;
            }
        }
        for (std::uint64_t p = cursor; p < next; ++p)
            if (bytes[p] != 0)
                return fail(
                    error,
                    "padding byte at offset %llu is 0x%02X, not zero (outside every section)",
                    (unsigned long long)p, unsigned(bytes[p]));
        cursor = next_end;
    }

    // 5. Records.
    if (!info.present) return fail(error, "missing required INFO section");
    if (!tree.present) return fail(error, "missing required TREE section");
    if (!check_info(info, &view, error)) return false;
    bool has_raster = false;
    if (!check_tree(tree, &view, &has_raster, error)) return false;
    if (nmea.present && !check_nmea(nmea, &view, error)) return false;
    const RasterSatRecord* raster = nullptr;
    if (rsat.present && !check_rsat(rsat, error, &raster)) return false;
    if (meta.present && !check_meta_section(meta.data, meta.offset, meta.size, error)) return false;
    if (!check_vector_payloads(vgeo.data, vgeo.offset, vgeo.size, vgeo.present, &view, error))
        return false;
    if (!check_blocked_payloads(rblk.data, rblk.offset, rblk.size, rblk.present, &view, error))
        return false;
    if (raster && !has_raster)
        return fail(error,
                    "RSAT section (offset %llu): present, but no tree node carries a raster "
                    "payload (SPEC.md 2.2: RSAT exactly when one does)",
                    (unsigned long long)rsat.offset);
    if (has_raster) {
        if (!raster)
            return fail(error,
                        "TREE section (offset %llu): a node carries a raster payload but the file "
                        "has no RSAT section",
                        (unsigned long long)tree.offset);
        if (view.info->kind != std::uint32_t(TextureKind::raster))
            return fail(error,
                        "INFO section (offset %llu): kind %" PRIu32
                        " but the tree carries a raster payload",
                        (unsigned long long)info.offset, view.info->kind);
        if ((view.info->source_width != raster->width ||
             view.info->source_height != raster->height))
            return fail(error,
                        "INFO section (offset %llu): source size %" PRIu32 "x%" PRIu32
                        " does not match the RSAT table's %" PRIu32 "x%" PRIu32,
                        (unsigned long long)info.offset, view.info->source_width,
                        view.info->source_height, raster->width, raster->height);
        if (raster->channels != implied_channels(*view.info))
            return fail(error,
                        "INFO section (offset %llu): source_channels %" PRIu32
                        " and source_alpha %" PRIu32 " imply %" PRIu32
                        " stored channels, but the RSAT table has %" PRIu32,
                        (unsigned long long)info.offset, view.info->source_channels,
                        view.info->source_alpha, implied_channels(*view.info), raster->channels);
        if (view.info->tree_depth != raster_depth(raster->width, raster->height))
            return fail(error,
                        "INFO section (offset %llu): tree_depth %" PRIu32 " but a %" PRIu32
                        "x%" PRIu32 " raster root has depth %" PRIu32,
                        (unsigned long long)info.offset, view.info->tree_depth, raster->width,
                        raster->height, raster_depth(raster->width, raster->height));
        view.raster = raster;
        view.raster_table =
            reinterpret_cast<const std::int64_t*>(rsat.data + sizeof(RasterSatRecord));
    }
    *out = view;
    return true;
}

}  // namespace areal::format
