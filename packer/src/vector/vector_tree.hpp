// The tree of classification squares over composed vector art (SPEC.md 1.3, 3.2, 3.5):
// a square whose colour field is constant is a uniform leaf, whatever its level; a square
// holding at most `leaf_budget` segments, or at the finest level, is a vector leaf with its
// local geometry in leaf-local fixed point; anything else splits into four. Every node's
// mean is computed from the stored (quantised) geometry, children averaged for parents.
#pragma once

#include "compose.hpp"

#include <cstdint>
#include <vector>

namespace areal::packer::vector {

struct TreeOptions {
    int max_level = 16;              ///< the finest level a node may have
    std::uint32_t leaf_budget = 32;  ///< most segments a vector leaf holds above max_level
};

/// A segment of a vector leaf: leaf-local coordinates in [0, 1] (vgeo.hpp), x0 < x1, its
/// weight inline.
struct LeafSegment {
    double x0, y0, x1, y1;
    Weight w;
};

struct VectorNode {
    double mean[4] = {0, 0, 0, 0};      ///< exact mean of the stored field over the square
    bool uniform = true;                ///< a uniform leaf (when children is empty)
    Weight color{};                     ///< a uniform leaf's colour, exactly
    std::vector<LeafSegment> segments;  ///< a vector leaf's geometry
    std::vector<VectorNode> children;   ///< 0 or 4, SPEC.md 1.3 order
};

struct TreeStats {
    std::uint64_t nodes = 0, uniform_leaves = 0, vector_leaves = 0, segments = 0;
    std::uint32_t depth = 0;
    std::uint32_t max_leaf_segments = 0;
};

/// Builds the tree over the composed edges (in parallel in the current TBB arena; the result
/// does not depend on the thread count).
VectorNode build_vector_tree(const std::vector<ColourEdge>& edges, const TreeOptions& options);

TreeStats tree_stats(const VectorNode& root);

}  // namespace areal::packer::vector
