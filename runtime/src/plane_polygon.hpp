// The exact integral of a polygon of the texture plane through the wrap: the reference
// ("exact") mode of the quad integral, its fallback when a cover would exceed the work
// bound, and the public integrate_polygon. The article integrates only over its cover of
// fragments; this mode is ours.
//
//   1. The polygon is cut at the unit-tile borders, row of tiles by row. In each row, the
//      tiles that a side passes through are the boundary tiles: each is clipped out
//      (polygon_clip.hpp) and integrated. The tiles between two runs of boundary tiles are
//      wholly inside or wholly outside; one point test decides for the whole run and the run
//      counts as (number of tiles) x (one tile's integral), so a polygon over 10^6 tiles
//      costs its boundary, not its area.
//   2. Each piece is mapped into the unit texture by the wrap mode (periodic: the tile's
//      offset taken off exactly; mirror: reflected in odd tiles; clamp: outside [0,1] the
//      texture is the edge band extended, constant across it; border: the border colour
//      times the piece's area).
//   3. The content's walk (tree_walk.hpp) integrates the mapped piece over the tree and its
//      payloads.
// Cost: O(rows of tiles + boundary tiles + the payloads' work on the pieces).
#pragma once

#include "content.hpp"
#include "polygon_clip.hpp"
#include "rect_integral.hpp"

#include <areal/areal.hpp>

namespace areal::detail {

/// Largest estimated work (exact_work_estimate) the exact mode takes on; beyond it
/// integrate_quad_exact and integrate_polygon return Status::unsupported rather than stall
/// the caller: 2^20 crossings is ~8 ms (2^25 was ~270 ms). Enough for the exact reference
/// of a footprint whose boundary crosses a million texel lines (a 1024^2 texture's horizon
/// footprint over ~250 tiles); beyond, integrate_quad's cover answers within delta.
inline constexpr double EXACT_WORK_LIMIT = double(1 << 20);

/// The same bound for integrate_quad's fallback from a cover over max_fragments: a frame's
/// pixel must not stall (2^25 units took ~270 ms for a long bow-tie, 2^20 ~8 ms; 2^17 is
/// ~1 ms, the default max_fragments' cost). Beyond it integrate_quad builds the finest
/// cover within max_fragments and flags QUAD_LEVEL_CAPPED (areal.hpp).
inline constexpr double FALLBACK_WORK_LIMIT = double(1 << 17);

/// An estimate of the work integrate_plane_polygon would do for this polygon (no texture
/// access): the payloads' work along its sides, and along the tile borders it cuts, plus
/// tiles.
double exact_work_estimate(const Content& content, const Vec2* points, int count);

/// Exact integral (eq. 3: the weighted colour) over a simple polygon of the plane (finite
/// coordinates, at most POLYGON_CAPACITY vertices, either orientation; the result is for
/// the enclosed region). More vertices set counters->overflow and return zero (callers
/// split longer polygons into triangles). Counts the pieces integrated (child_fragments:
/// one per boundary-tile piece and one per run of whole tiles), the tree nodes the walk
/// visited, and the approximation's error area (walk_options.approx_level).
Rgba integrate_plane_polygon(const Content& content, const Vec2* points, int count,
                             const SampleOptions& options, const WalkOptions& walk_options,
                             WalkCounters* counters);

}  // namespace areal::detail
