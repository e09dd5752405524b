// Exact integral over an axis-aligned rectangle of the texture plane, through the wrap.
#pragma once

#include "content.hpp"

#include <areal/areal.hpp>

#include <cstdint>

namespace areal::detail {

/// Per-query counters the walk adds to.
struct WalkCounters {
    std::uint64_t nodes_visited = 0;
    std::uint64_t child_fragments = 0;
    double approx_area = 0;  ///< WalkTally::approx_area summed (polygon walks)
    bool overflow = false;   ///< a polygon outgrew POLYGON_CAPACITY: the result is invalid
};

/// The weighted colour (eq. 3) of [u0,u1] x [v0,v1] (finite, u0 <= u1, v0 <= v1), summed
/// over its child fragments (wrap_axis pieces of both axes). Returns the integral; the area
/// is (u1-u0)*(v1-v0) and is the caller's to compute. Tree content is walked with `walk`
/// (its approximation's error area, in plane units, goes to counters->approx_area).
Rgba integrate_plane_rect(const Content& content, double u0, double v0, double u1, double v1,
                          const SampleOptions& options, WalkCounters* counters,
                          const WalkOptions& walk = {});

}  // namespace areal::detail
