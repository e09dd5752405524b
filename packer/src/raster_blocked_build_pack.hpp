// pack.cpp's hook for the blocked raster payload (formats/SPEC.md 3.6): the tree of uniform
// and detailed squares (uniform-tile collapse) and the RBLK section, from the decoded image.
#pragma once

#include "raster_blocked_build.hpp"
#include "raster_source.hpp"
#include "raster_table.hpp"

#include <areal/format/builder.hpp>
#include <areal/packer/pack.hpp>

#include <string>
#include <vector>

namespace areal::packer {

/// pack.cpp's hook after decoding: when `options` ask for the blocked payload and the image
/// is not uniform (nor has a non-finite texel: the 64-bit path reports those), builds the RBLK
/// section from the decoded doubles in `table` (freeing the table), and sets the root (its
/// exact mean, payload kind 3) and the summary's fraction bits. Returns false, touching
/// nothing, when the 64-bit path should run instead. Throws PackError.
bool pack_blocked(const std::string& input, const PackOptions& options,
                  const std::vector<RowStats>& stats, RasterTable& table,
                  format::SourceFormat source_format, format::BuildNode* root,
                  std::vector<std::uint8_t>* section, PackSummary* summary);

}  // namespace areal::packer
