// The exact integral of a footprint whose boundary crosses more texel lines than one runtime
// call should take (the rows next to an infinite plane's horizon): the quad is cut into
// pieces that tile it exactly, each within the bound, and their integrals summed (eq. 3 is
// additive over a partition), so the exact mode stays exact there instead of relaxing.
#pragma once

#include <areal/areal.hpp>

#include <array>
#include <cstdint>

namespace areal::view {

/// Texel-line crossings of a quad's exact integral, estimated from its bounding box
/// (2 (width + height) 2^tree_depth in unit-texture units): what the runtime's exact walk
/// costs, about 8 ns per crossing.
double exact_work(const std::array<Vec2, 4>& corners, int tree_depth);

/// Work per piece: the runtime's own bound for its exact fallback (~1 ms a call).
constexpr double EXACT_PIECE_WORK = double(1 << 17);
/// Work per footprint beyond which exact_in_pieces declines (~8 pieces, ~8 ms, the runtime's
/// exact-mode bound): a corner ray a hair below the horizon can make a footprint millions of
/// tiles long, and 2^23 (~60 ms each) made the horizon frame's exact mode take over 20 min.
constexpr double EXACT_TOTAL_WORK = double(1 << 20);

/// Whether the quad is convex (and not degenerate): then halving opposite edges at their
/// midpoints splits it into two convex quads that tile it exactly.
bool convex_quad(const std::array<Vec2, 4>& corners);

/// The exact integral (delta = 0, options' wraps) of a convex quad as the sum over pieces of
/// at most EXACT_PIECE_WORK each, halving across its longer pair of sides. Fills the result
/// as integrate_quad does (color = integral / area). Returns unsupported, writing nothing,
/// when the quad is not convex or its work is over max_work; else the first failing piece's
/// status.
Status exact_in_pieces(const Texture& texture, const std::array<Vec2, 4>& corners,
                       const QuadOptions& options, int tree_depth, QuadResult* out,
                       double max_work = EXACT_TOTAL_WORK);

}  // namespace areal::view
