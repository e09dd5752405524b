// The size of a vector texture against the same art as an RGBA8 raster (areal-pack info).
//
// Vector art has no uncompressed size, so there are two rasters to compare a file with:
//   - at the finest node level (tree_depth): one texel per finest square of the tree. This
//     understates what the file holds: a vector leaf keeps its boundaries exactly below its
//     own level, so the raster is blurrier than the file at every finer scale;
//   - at the finest level the file was built for (--max-level, --finest-footprint, default
//     16; the flattening tolerance is tied to it, 2^-level / 64): the resolution the file's
//     geometry is exact to. The "effective resolution".
#pragma once

#include <cstdint>
#include <string>

namespace areal::packer {

/// The finest level a file was built for, from the META value areal.options
/// ("...;max-level=N;finest-footprint=X", metadata.hpp) by the packer's rule
/// (vector_max_level); -1 when the text does not give both or they are invalid.
int vector_build_level_from_options(const std::string& options);

/// The same for the packed file at `path` (-1 without META or areal.options).
int vector_build_level(const std::string& path);

/// Bytes of a 2^level x 2^level RGBA8 raster.
double rgba8_raster_bytes(int level);

/// `areal-pack info`'s "packed size" lines for a vector file of `file_bytes` whose deepest
/// level is `tree_depth`, built for `build_level` (-1: not recorded).
std::string describe_vector_size(std::uint64_t file_bytes, std::uint32_t tree_depth,
                                 int build_level);

}  // namespace areal::packer
