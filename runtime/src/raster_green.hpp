// Exact integrals of a polygon over the RSAT raster by Green's theorem (the raster payload's
// integrate_polygon, payload.hpp) and of the raster's edge column or row extended to
// infinity (Wrap::clamp's band outside the unit texture). Ours: the article integrates only
// axis-aligned fragments.
#pragma once

#include "raster_sat.hpp"

#include <areal/areal.hpp>

namespace areal::detail {

/// The signed integral over the polygon v[0..n) (unit-texture coordinates inside [0,1]^2,
/// implicit closing edge; its sign is the orientation's, counter-clockwise in (u, v)
/// positive). Repeated vertices are harmless: a zero-length edge adds nothing. Alpha, where
/// the raster has none, is the signed area. Cost: O(texel-line crossings of the boundary).
Rgba green_raster(const RasterSat& sat, const Vec2* v, int n);

/// The integral over a polygon (any orientation; the result is for the enclosed region) of
/// the raster's edge column `edge` extended along x (x_squeezed; else the edge row extended
/// along y): the colour there depends on the other axis only. Along the squeezed axis only
/// differences of the coordinates are used, so plane coordinates may be passed as they are.
Rgba band_integral(const RasterSat& sat, const Vec2* v, int n, bool x_squeezed, int edge);

}  // namespace areal::detail
