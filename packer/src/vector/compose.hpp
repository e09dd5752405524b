// Composition: the painted shapes of a VectorScene, in painter's order with their fill rules,
// opacities and opacity layers, become the boundaries between disjoint regions of constant
// premultiplied colour inside the unit square. The output is the representation the tree and
// the vector leaves use (formats/include/areal/format/vgeo.hpp): non-vertical segments, each
// weighted with (colour just above it) - (colour just below it), so that the colour at any
// point is the sum of the weights of the segments below it. CGAL stays inside compose.cpp.
#pragma once

#include <areal/packer/vector_scene.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace areal::packer::vector {

/// Colours and colour differences in fixed point: integers standing for value * 2^-48, so
/// that sums and differences of region colours are exact and equal colours compare equal.
using Weight = std::array<std::int64_t, 4>;
inline constexpr double WEIGHT_ONE = 281474976710656.0;  // 2^48

Weight to_weight(const SceneColor& c);
inline bool is_zero(const Weight& w) { return (w[0] | w[1] | w[2] | w[3]) == 0; }

/// A region boundary: x0 < x1, texture-plane coordinates inside [0,1]^2,
/// w = colour above (smaller v) minus colour below.
struct ColourEdge {
    double x0, y0, x1, y1;
    Weight w;
};

struct Composition {
    std::vector<ColourEdge> edges;  ///< sorted (deterministic order)
    std::vector<SceneWarning> warnings;
    std::uint64_t input_segments = 0;  ///< inserted into the arrangement
    std::uint64_t arrangement_faces = 0;
    std::uint64_t arrangement_edges = 0;
};

/// Composes the scene (clipped to the unit square; outside it the colour is 0). Gradient
/// paints are approximated by their mean colour along the gradient, with a warning naming
/// the shape's line. Throws PackError on a scene that breaks the contract (a bad index).
Composition compose(const VectorScene& scene);

}  // namespace areal::packer::vector
