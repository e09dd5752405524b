// The reader's hook for the vector payload (SPEC.md 3.5): called by read_texture() after the
// tree is checked. formats/src/vgeo_reader.cpp.
#pragma once

#include <areal/format/reader.hpp>

#include <cstdint>
#include <string>

namespace areal::format {

/// Validates the VGEO section (`present` false: the file has none) and the tree's vector
/// payloads against it: VGEO is present exactly when a node carries a vector payload, only
/// a vector-kind file carries them, and every payload index names a stored leaf. Fills
/// view->vector_geometry. On failure sets *error to one line and returns false.
bool check_vector_payloads(const std::uint8_t* vgeo_data, std::uint64_t vgeo_offset,
                           std::uint64_t vgeo_size, bool present, TextureView* view,
                           std::string* error);

}  // namespace areal::format
