// Keeps far-away geometry bounded: a ring reaching more than FAR_LIMIT texture widths
// outside the unit square is clipped (Sutherland-Hodgman) to CLIP_BOX = [-1, 2]^2. Inside
// the box every winding number is unchanged (each cut-off excursion and the clip-line
// segment replacing it form a loop outside the box, which winds 0 round any point inside),
// so the fill of the unit square is exactly the same under both fill rules, and the
// compositor's arithmetic never sees 1e300.
#pragma once

#include <areal/packer/vector_scene.hpp>

namespace areal::packer::svg {

inline constexpr double FAR_LIMIT = 16;
inline constexpr double CLIP_LOW = -1, CLIP_HIGH = 2;

/// Clips in place when the ring reaches beyond [-FAR_LIMIT, 1 + FAR_LIMIT]^2.
void bound_ring(SceneRing& ring);

}  // namespace areal::packer::svg
