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
/// A region's colour is affine on the texture plane, c0 + cu*u + cv*v per channel
/// (components 0-3: c0 RGBA, 4-7: cu, 8-11: cv); without gradients cu = cv = 0.
using Weight = std::array<std::int64_t, 12>;
inline constexpr double WEIGHT_ONE = 281474976710656.0;  // 2^48
/// Largest |cu|, |cv| a region keeps (a full colour change over 2^-12 of the texture): with
/// |c0| <= 16 + 2 * 2^12 every component stays below 2^62 in fixed point, and sums of a
/// face's few neighbours cannot overflow. Steeper gradient pieces are stored constant
/// (compose.cpp says how).
inline constexpr double MAX_SLOPE = 4096.0;

Weight to_weight(const SceneColor& c);
inline bool is_zero(const Weight& w) {
    std::int64_t any = 0;
    for (std::int64_t x : w) any |= x;
    return any == 0;
}
/// True when the weight has a non-zero slope (a gradient piece).
inline bool is_affine(const Weight& w) {
    std::int64_t any = 0;
    for (std::size_t c = 4; c < 12; ++c) any |= w[c];
    return any != 0;
}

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
/// paints are cut into pieces on which the composed colour is stored affine
/// (gradient_cut.hpp); a gradient that would need more than GRADIENT_MAX_CUTS pieces is
/// approximated by its mean colour, with a warning naming the shape's line. Throws
/// PackError on a scene that breaks the contract (a bad index).
Composition compose(const VectorScene& scene);

}  // namespace areal::packer::vector
