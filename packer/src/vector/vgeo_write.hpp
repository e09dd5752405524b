// From the vector tree to what the format builder takes: the BuildNode tree with payload
// indices and the VGEO section's bytes (SPEC.md 3.5).
#pragma once

#include "vector_tree.hpp"

#include <areal/format/builder.hpp>

#include <cstdint>
#include <vector>

namespace areal::packer::vector {

struct SerialisedTree {
    format::BuildNode root;
    std::vector<std::uint8_t> vgeo;  ///< empty when the tree has no vector leaf
    std::uint32_t weights = 0;
};

/// Vector leaves are numbered in breadth-first order (the order the builder lays nodes out,
/// so a leaf's geometry sits near its neighbours'); the weight palette in order of first use.
SerialisedTree serialise_tree(const VectorNode& root);

}  // namespace areal::packer::vector
