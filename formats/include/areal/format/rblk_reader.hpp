// Validation of the RBLK section (formats/SPEC.md 3.6), called by the reader (reader.cpp)
// once for the section. After it returns true every field a query can reach lies inside the
// section (runtime/src/raster_blocked.cpp relies on that); the values stay untrusted.
#pragma once

#include <areal/format/layout.hpp>
#include <areal/format/rblk_layout.hpp>

#include <cstdint>
#include <string>

namespace areal::format {

/// Checks `size` bytes at `data` (8-byte aligned), the RBLK section found at file offset
/// `file_offset`. On failure returns false and sets *error to one line naming the field and
/// its file offset (or the block). Never reads outside [data, data + size).
bool check_rblk(const std::uint8_t* data, std::uint64_t size, std::uint64_t file_offset,
                std::string* error);

/// The record of a section that passed check_rblk (a copy, so no alignment is assumed).
RasterBlockedRecord rblk_record(const std::uint8_t* data);

/// True when every block holding a texel of [i0, i1) x [j0, j1) (whole texels, clamped into
/// the image) is present: what a payload leaf's square needs (SPEC.md 3.6).
bool rblk_covers(const std::uint8_t* data, std::uint32_t i0, std::uint32_t j0, std::uint32_t i1,
                 std::uint32_t j1);

struct TextureView;

/// The reader's hook (reader.cpp, after the tree checks): validates the RBLK section when
/// `present` and its agreement with the tree: RBLK exactly when a leaf carries payload kind 3,
/// every such leaf's index is 0 and every block holding a texel of its square is present,
/// INFO says raster with RBLK's dimensions. Sets view->raster_blocked(_size).
bool check_blocked_payloads(const std::uint8_t* data, std::uint64_t offset, std::uint64_t size,
                            bool present, TextureView* view, std::string* error);

}  // namespace areal::format
