// Validating reader for packed textures (formats/SPEC.md section 5).
//
// Dependency-free and allocation-free apart from the error message: the runtime uses it to
// view a mapped file in place. Every check of SPEC.md runs before read_texture() returns
// true; after that the view's pointers may be dereferenced without further bounds checks
// (the raster table's *values* are still untrusted, see SPEC.md 3.3).
#pragma once

#include <areal/format/layout.hpp>
#include <areal/format/vgeo.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace areal::format {

/// Pointers into a validated packed texture. Valid while the underlying bytes are.
struct TextureView {
    const FileHeader* header = nullptr;
    const InfoRecord* info = nullptr;
    std::string_view source_name;
    std::string_view generator;
    const Node* nodes = nullptr;
    std::uint32_t node_count = 0;
    std::uint32_t max_node_level = 0;  ///< deepest level of any node
    std::uint32_t leaf_count = 0;
    const RasterSatRecord* raster = nullptr;  ///< null when no node has a raster payload
    const std::int64_t* raster_table = nullptr;
    /// RBLK (format 1.1, SPEC.md 3.6): the blocked raster table; null when absent.
    const std::uint8_t* raster_blocked = nullptr;
    std::uint64_t raster_blocked_size = 0;
    /// VGEO (format 1.1, SPEC.md 3.5): the vector leaves' geometry; empty when absent.
    VgeoView vector_geometry;
    /// NMEA (format 1.1): node_count x 4 node means in double, TREE order; null when the file
    /// has no NMEA section (format 1.0, or a single-node tree).
    const double* node_means = nullptr;
};

struct ReadOptions {
    bool verify_checksums = true;
};

/// Validates `size` bytes at `data` (which must be 8-byte aligned) as a packed texture.
/// On success fills *out and returns true. On failure returns false and sets *error to one
/// line naming what was wrong and where, e.g. "TREE section (offset 192): node 5:
/// first_child 3 is not after the node". Never reads outside [data, data + size).
bool read_texture(const void* data, std::size_t size, const ReadOptions& options, TextureView* out,
                  std::string* error);

/// Why read_texture() failed, for callers that map it to a status.
enum class ReadFailure {
    corrupt = 1,      ///< the bytes break a rule of SPEC.md this reader's version states
    unsupported = 2,  ///< a major version this reader does not read, or a failed check in a
                      ///< file of a newer minor version (a feature this reader lacks)
};

/// Classifies a failure of read_texture() on the same bytes (SPEC.md 5): a file of another
/// major version, or of a newer minor version than VERSION_MINOR whose checks failed, is
/// unsupported; every other failure is corruption. Only the header is read.
ReadFailure classify_failure(const void* data, std::size_t size);

/// True when `data` starts with the format's magic but carries a major version this reader
/// does not understand, so callers can tell "unsupported" (Status::unsupported) from
/// "corrupt" after read_texture() fails. False for anything shorter than the header.
bool is_unsupported_version(const void* data, std::size_t size);

}  // namespace areal::format
