// The two regions a payload is asked about, in unit-texture coordinates: a leaf's own square
// and an axis-aligned rectangle inside it (payload.hpp).
#pragma once

namespace areal::detail {

/// A rectangle inside the unit texture, lo <= hi, all in [0,1].
struct UnitRect {
    double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
};

/// The square of a leaf: [x0, x0 + size] x [y0, y0 + size] (size a power of two).
struct LeafSquare {
    double x0 = 0, y0 = 0, size = 1;
};

}  // namespace areal::detail
