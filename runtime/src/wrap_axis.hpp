// One axis of the texture plane mapped back into the unit texture by a wrap mode.
//
// The article's child fragments (Fig. 2d): a fragment's intersection with each unit tile.
// Per axis, an interval [a, b] of the plane becomes at most three pieces inside [0,1]: a
// partial first tile, the whole tiles between (one piece with a multiplicity, so a fragment
// over 10^6 tiles costs the same as one over two) and a partial last tile. A 2D fragment's
// child fragments are the products of its two axes' pieces.
#pragma once

#include <areal/areal.hpp>

namespace areal::detail {

struct AxisPiece {
    double lo = 0, hi = 0;  ///< inside [0,1], lo <= hi
    double weight = 1;      ///< copies of this piece (whole tiles; clamp's stretched edge band)
    bool outside = false;   ///< Wrap::border: this piece lies outside the texture (length weight*(hi-lo))
    /// Periodic pieces in tile -1: the tile-local coordinate 1 + x of -1/2 < x < 0 is not a
    /// double, so lo and hi are rounded (up to 2^-54 off) and weight restores the length.
    /// Consumers that can take it use the exact form instead: the piece is precisely
    /// [plane_lo + 1, plane_hi + 1] with weight 1 (RasterSat::integrate_shifted).
    bool shifted = false;
    double plane_lo = 0, plane_hi = 0;  ///< plane coordinates when shifted
};

struct AxisPieces {
    AxisPiece piece[3];
    int count = 0;
};

/// Decomposes [a, b] (finite, a <= b) under `wrap`. `edge_width` is the width of the
/// content's edge band (one texel) used by Wrap::clamp. The integer parts of a and b are
/// split off exactly (x - floor(x) is exact in binary floating point), so 1e7 + f and f give
/// the same pieces. A zero-length interval (a == b) gives no pieces; empty pieces are never
/// returned, so every piece has hi > lo and weight > 0.
AxisPieces wrap_axis(double a, double b, Wrap wrap, double edge_width);

}  // namespace areal::detail
