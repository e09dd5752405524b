// The on-disk records of the areal packed texture format, version 1.2 (1.0 and 1.1 files
// stay readable: each minor version only adds, SPEC.md 2.1's version table).
//
// formats/SPEC.md is the contract; this header mirrors it field for field. The records are
// plain little-endian structs with fixed sizes (checked below), so a reader can view a
// 64-aligned section of a mapped file as an array of them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace areal::format {

inline constexpr std::uint8_t MAGIC[8] = {0x89, 'A', 'R', 'L', '\r', '\n', 0x1A, '\n'};
inline constexpr std::uint16_t VERSION_MAJOR = 1;
/// Written by this writer; a reader of an older minor version that fails a check of such a
/// file says "unsupported" rather than "corrupt" (format::classify_failure), which is what
/// a new minor version is for: 2 added RBLK layout 1 (SPEC.md 2.1).
inline constexpr std::uint16_t VERSION_MINOR = 2;
inline constexpr std::uint32_t SECTION_ALIGNMENT = 64;
inline constexpr std::uint32_t MAX_SECTIONS = 16;
inline constexpr std::uint32_t MAX_TREE_DEPTH = 48;
inline constexpr std::uint32_t MAX_RASTER_SIDE = 65536;
inline constexpr std::int32_t MAX_FRACTION_BITS = 40;
inline constexpr std::uint32_t MAX_NAME_LENGTH = 4096;
inline constexpr std::uint32_t MAX_GENERATOR_LENGTH = 256;

/// A section tag: four ASCII characters, the first in the lowest byte.
constexpr std::uint32_t make_tag(char a, char b, char c, char d) {
    return std::uint32_t(std::uint8_t(a)) | (std::uint32_t(std::uint8_t(b)) << 8) |
           (std::uint32_t(std::uint8_t(c)) << 16) | (std::uint32_t(std::uint8_t(d)) << 24);
}
inline constexpr std::uint32_t TAG_INFO = make_tag('I', 'N', 'F', 'O');
inline constexpr std::uint32_t TAG_TREE = make_tag('T', 'R', 'E', 'E');
inline constexpr std::uint32_t TAG_RSAT = make_tag('R', 'S', 'A', 'T');
inline constexpr std::uint32_t TAG_VGEO = make_tag('V', 'G', 'E', 'O');
inline constexpr std::uint32_t TAG_NMEA = make_tag('N', 'M', 'E', 'A');

struct FileHeader {
    std::uint8_t magic[8];
    std::uint16_t version_major;
    std::uint16_t version_minor;
    std::uint32_t header_size;
    std::uint64_t file_size;
    std::uint32_t flags;
    std::uint32_t section_count;
    std::uint64_t section_table_offset;
    std::uint32_t section_entry_size;
    std::uint32_t header_crc32;
    std::uint8_t reserved[16];
};
static_assert(sizeof(FileHeader) == 64);
static_assert(offsetof(FileHeader, header_crc32) == 44);

struct SectionEntry {
    std::uint32_t tag;
    std::uint32_t flags;
    std::uint64_t offset;
    std::uint64_t size;
    std::uint32_t crc32;
    std::uint32_t reserved;
};
static_assert(sizeof(SectionEntry) == 32);

enum class TextureKind : std::uint32_t { raster = 1, vector = 2 };
enum class SourceFormat : std::uint32_t { u8 = 1, u16 = 2, half = 3, f32 = 4, u32 = 5, vector = 6 };
enum class SourceTransfer : std::uint32_t { srgb = 1, linear = 2 };
enum class SourceAlpha : std::uint32_t { none = 0, straight = 1, premultiplied = 2 };

struct InfoRecord {
    std::uint32_t kind;
    std::uint32_t tree_depth;
    std::uint32_t node_count;
    std::uint32_t leaf_count;
    std::uint32_t source_width;
    std::uint32_t source_height;
    std::uint32_t source_channels;
    std::uint32_t source_format;
    std::uint32_t source_transfer;
    std::uint32_t source_alpha;
    std::uint64_t source_bytes;
    double source_extent[2];
    std::uint32_t packer_version;
    std::uint32_t name_length;
    std::uint32_t generator_length;
    std::uint8_t reserved[52];
};
static_assert(sizeof(InfoRecord) == 128);
static_assert(offsetof(InfoRecord, source_bytes) == 40);
static_assert(offsetof(InfoRecord, packer_version) == 64);

struct TreeRecord {
    std::uint32_t node_count;
    std::uint32_t reserved[3];
};
static_assert(sizeof(TreeRecord) == 16);

/// One classification square.
struct Node {
    float mean[4];              ///< linear premultiplied RGBA, mean over the square
    std::uint32_t first_child;  ///< 0 = leaf; else index of the first of four children
    std::uint32_t payload;      ///< 0 = none; else kind << 28 | index
};
static_assert(sizeof(Node) == 24);

/// The head of the NMEA section (format 1.1, SPEC.md 3.7): the node means in double, so that
/// a covered node contributes its exact mean times its area. Followed by node_count x f64[4]
/// (linear premultiplied RGBA) in TREE order.
struct MeansRecord {
    std::uint32_t node_count;
    std::uint32_t reserved[3];
};
static_assert(sizeof(MeansRecord) == 16);

enum class PayloadKind : std::uint32_t { none = 0, raster = 1, vector = 2, raster_blocked = 3 };
inline constexpr std::uint32_t PAYLOAD_KIND_SHIFT = 28;
inline constexpr std::uint32_t PAYLOAD_INDEX_MASK = (1u << PAYLOAD_KIND_SHIFT) - 1;
constexpr std::uint32_t make_payload(PayloadKind kind, std::uint32_t index) {
    return (std::uint32_t(kind) << PAYLOAD_KIND_SHIFT) | (index & PAYLOAD_INDEX_MASK);
}
constexpr PayloadKind payload_kind(std::uint32_t payload) {
    return PayloadKind(payload >> PAYLOAD_KIND_SHIFT);
}
constexpr std::uint32_t payload_index(std::uint32_t payload) {
    return payload & PAYLOAD_INDEX_MASK;
}

struct RasterSatRecord {
    std::uint32_t width;
    std::uint32_t height;
    std::uint32_t channels;
    std::int32_t fraction_bits;
    std::uint8_t reserved[48];
};
static_assert(sizeof(RasterSatRecord) == 64);

/// Bytes of the RSAT section for a W x H x C table (no overflow for W, H <= 65536, C <= 4).
constexpr std::uint64_t raster_sat_section_size(std::uint64_t w, std::uint64_t h, std::uint64_t c) {
    return sizeof(RasterSatRecord) + 8 * (w + 1) * (h + 1) * c;
}

}  // namespace areal::format
