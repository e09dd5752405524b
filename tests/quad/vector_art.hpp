// Test support: SVG art (a string) packed by the vector packer into an in-memory texture.
#pragma once

#include <areal/areal.hpp>
#include <areal/packer/vector_pack.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "packed_in_memory.hpp"
#include "unique_temp_path.hpp"

namespace areal {

struct VectorArt : PackedInMemory {
    packer::VectorPackSummary summary;
};

/// Packs `svg` with the finest level `max_level`; throws on failure.
/// `leaf_budget` 0: the packer's default.
inline VectorArt pack_art(const char* svg, int max_level, std::uint32_t leaf_budget = 0) {
    const std::string path = ::test::unique_temp_path("areal_vector_art", ".svg");
    std::ofstream(path) << svg;
    packer::VectorPackOptions o;
    o.max_level = max_level;
    if (leaf_budget > 0) o.leaf_budget = leaf_budget;
    VectorArt r;
    const std::vector<std::uint8_t> bytes = packer::pack_vector_to_memory(path, o, &r.summary);
    std::remove(path.c_str());
    static_cast<PackedInMemory&>(r) = open_packed(bytes);
    return r;
}

}  // namespace areal
