// The raster packer's first stage: an image file opened through OpenImageIO, its channels
// mapped onto the stored ones (Y, YA, RGB, RGBA) and its samples decoded, row by row, into
// linear premultiplied doubles (SPEC.md 1.2), written straight into the summed-area table's
// slots (raster_table.hpp) that will later hold their prefix sums.
#pragma once

#include "raster_table.hpp"

#include <areal/format/layout.hpp>
#include <areal/packer/pack.hpp>

#include <OpenImageIO/imageio.h>

#include <memory>
#include <string>
#include <vector>

namespace areal::packer {

/// How the source's channels map onto the stored channels, and how to decode them.
struct SourceLayout {
    int width = 0, height = 0, x0 = 0, y0 = 0;
    int file_channels = 0;
    int colour_channels = 0;  ///< 1 (Y) or 3 (RGB)
    int colour_index[3] = {0, 0, 0};
    int alpha_index = -1;      ///< file channel of alpha, -1 if none
    int stored = 0;            ///< colour_channels + (alpha ? 1 : 0)
    OIIO::TypeDesc read_type;  ///< what we ask OIIO for: UINT8, UINT16, FLOAT or DOUBLE
    format::SourceFormat format = format::SourceFormat::u8;
    bool srgb = true;
    format::SourceAlpha alpha = format::SourceAlpha::none;
    bool tiled = false;
    std::uint64_t source_bytes = 0;   ///< W*H*channels*bytes per channel, as stored
    std::uint64_t decoder_bytes = 0;  ///< what OpenImageIO itself buffers while reading
    /// What the pack keeps (raster_depth.hpp): the finest level and the kept image's size,
    /// min(side, 2^kept_level); equal to width x height unless the options limit the depth.
    std::uint32_t kept_level = 0;
    int kept_width = 0, kept_height = 0;
    bool reduced() const { return kept_width != width || kept_height != height; }
    /// Decode straight onto the blocked payload's fixed 2^-16 grid as int32
    /// (RasterTable::q32): the blocked payload, an integer source, no depth limit.
    bool quantised = false;
};

/// An opened source image whose header passed every limit.
struct Source {
    std::unique_ptr<OIIO::ImageInput> image;
    SourceLayout layout;
};

/// Checks that `input` is a regular file (a FIFO or device is refused without being opened,
/// so it cannot block), opens it, maps its channels and checks its size against the format's
/// limits and the options' (texels, output bytes, memory; `assembled_copy`: the caller will
/// also hold the assembled file in memory, as pack_to_memory does). The output and memory
/// checks are those of the payload the options choose and of the kept image
/// (raster_depth.hpp): the exact 64-bit table's size is known from the header; the blocked
/// table's is not, so before decoding only its record and directory are checked against the
/// output limit (its builder checks the rest as the section grows) and the memory check
/// takes the largest section the format allows. Throws PackError.
Source open_source(const std::string& input, const PackOptions& options, bool assembled_copy);

/// Per-row results of the decoding pass, combined in row order afterwards.
struct RowStats {
    double max_abs = 0;
    int first_bad = -1;  ///< column of the first non-finite sample, -1 if none
    int bad_channel = 0;
    bool uniform = true;  ///< every texel equals texel (0, 0)
};

/// Reads every row of `source` and stores texel (i, j)'s linear premultiplied value as a
/// double in table slot F[j+1][i+1][c] (row 0 and column 0 are set to zero), or, for a
/// quantised table (allocate_quantised), as round(v 2^16) in q32; one RowStats per row, and
/// texel (0, 0)'s doubles in table.first. Throws PackError naming the rows that could not be
/// read.
void decode_into_table(Source& source, const std::string& input, RasterTable& table,
                       std::vector<RowStats>& stats);

}  // namespace areal::packer
