// The exact integral of a polygon of the texture plane through the wrap: the reference
// ("exact") mode of the quad integral, and its fallback when a cover would exceed the work
// bound. Implemented in polygon_exact.cpp.
//
// Design (ours; the article integrates only over its cover of fragments):
//   1. The polygon (the quad, or one lobe of a bow-tie) is cut at the unit-tile borders, row
//      of tiles by row. In each row, the tiles that a side of the polygon passes through are
//      the boundary tiles: each is clipped out (Sutherland-Hodgman) and integrated. The
//      tiles between two runs of boundary tiles are wholly inside or wholly outside; one
//      point test decides for the whole run and the run counts as (number of tiles) x (one
//      tile's integral), so a polygon over 10^6 tiles costs its boundary, not its area.
//   2. Each piece is mapped into the unit texture by the wrap mode (periodic: the tile's
//      offset taken off exactly; mirror: reflected in odd tiles; clamp: outside [0,1] the
//      piece is squeezed into the one-texel edge band, whose colour is constant across it,
//      and the integral scaled back; border: the border colour times the piece's area).
//   3. Content::integrate_polygon integrates the mapped piece exactly over the texture's
//      content: for a raster payload by Green's theorem (see polygon_exact.cpp), for a
//      uniform leaf as mean * area, and through the quadtree for tree content.
// Cost: O(rows of tiles + boundary tiles + texel-line crossings of the pieces' boundaries).
#pragma once

#include "content.hpp"
#include "rect_integral.hpp"

#include <areal/areal.hpp>

namespace areal::detail {

/// Largest estimated work (texel-line crossings plus tiles) the exact mode takes on; beyond
/// it integrate_quad_exact returns Status::unsupported rather than run for minutes.
inline constexpr double EXACT_WORK_LIMIT = double(1 << 25);

/// Vertices a polygon buffer of the exact mode holds: a quad clipped to a tile row, then to
/// a tile, then to a node square, stays well below this (each clip line adds at most one
/// crossing per original side plus one per earlier perpendicular clip line).
inline constexpr int POLYGON_CAPACITY = 48;

/// An estimate of the work integrate_plane_polygon would do for this polygon (no texture
/// access): texel-line crossings of its sides, and of the tile borders it cuts, plus tiles.
double exact_work_estimate(const Content& content, const Vec2* points, int count);

/// Exact integral (eq. 3: the weighted colour) over a simple polygon of the plane (finite
/// coordinates, at most 4 vertices, either orientation; result for the enclosed region).
/// Counts the pieces integrated (child_fragments: one per boundary-tile piece and one per
/// run of whole tiles) and the tree nodes the content walk visited.
Rgba integrate_plane_polygon(const Content& content, const Vec2* points, int count,
                             const SampleOptions& options, WalkCounters* counters);

}  // namespace areal::detail
