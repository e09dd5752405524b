// One axis of the texture plane mapped back into the unit texture by a wrap mode.
//
// The article's child fragments (Fig. 2d): a fragment's intersection with each unit tile.
// Per axis, an interval [a, b] of the plane becomes at most three pieces inside [0,1]: a
// partial first tile, the whole tiles between (one piece with a multiplicity, so a fragment
// over 10^6 tiles costs the same as one over two) and a partial last tile. A 2D fragment's
// child fragments are the products of its two axes' pieces.
#pragma once

#include <areal/areal.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace areal::detail {

/// std::floor without a library call (on baseline x86-64 the compiler may call floor): the
/// truncation of x is exact for |x| < 2^52, and every double beyond is an integer already.
/// The same value as std::floor for every double, the sign of zero included.
inline double floor_exact(double x) {
    if (!(std::fabs(x) < 4503599627370496.0)) return x;  // |x| >= 2^52, inf, NaN
    const double t = double(static_cast<std::int64_t>(x));
    return t > x ? t - 1.0 : (t == x ? x : t);
}

/// std::ceil likewise.
inline double ceil_exact(double x) { return -floor_exact(-x); }

/// Whether an integer-valued double is odd, without fmod (a library call): t - 2 floor(t/2)
/// is exact (a power-of-two scaling, then an exact difference of nearby integers).
inline bool odd_integer(double t) { return std::fabs(t - 2.0 * floor_exact(t * 0.5)) == 1.0; }

/// The exact integer translation a region whose smallest coordinate is `min_coordinate` may
/// be moved by without changing its integral under `wrap`: periodic, the integer part;
/// mirror, the even integer below it (period 2); clamp and border are not translation
/// invariant (0). Subtracting it is exact for coordinates near the minimum (Sterbenz).
inline double period_shift(double min_coordinate, Wrap wrap) {
    switch (wrap) {
        case Wrap::periodic: return floor_exact(min_coordinate);
        case Wrap::mirror: return 2.0 * floor_exact(min_coordinate * 0.5);
        case Wrap::clamp:
        case Wrap::border: break;
    }
    return 0.0;
}

/// One axis of one unit tile of the plane mapped into the unit texture: the one place that
/// says what each wrap mode does to a tile (the polygon walk maps its boundary-tile pieces
/// with it, the cover its fragments inside one tile).
struct AxisMap {
    bool outside = false;  ///< Wrap::border outside [0,1]
    bool reflect = false;  ///< Wrap::mirror, odd tile
    double scale = 1;      ///< Wrap::clamp outside [0,1]: the edge band's width
    double offset = 0;     ///< ... and where the band starts
    double tile = 0;

    /// The coordinate of plane coordinate x inside this tile, in [0,1]. Exact (Sterbenz) for
    /// every tile the periodic and mirror wraps meet (reduced coordinates are >= 0; (t+1) - x
    /// in an odd tile t has x and t + 1 within a factor of 2), and for tile 0. Only x - t in
    /// tile -1 rounds; that is clamp's outside band (squeezed_piece keeps plane coordinates)
    /// or border's (whose area is taken from plane coordinates).
    double local(double x) const {
        const double u = reflect ? (tile + 1.0) - x : x - tile;
        return std::clamp(u, 0.0, 1.0);
    }
    bool squeezed() const { return scale != 1.0; }
    double lo() const { return offset; }
    double hi() const { return scale == 1.0 ? 1.0 : offset + scale; }
};

inline AxisMap axis_map(double tile, Wrap wrap, double edge_width) {
    AxisMap m;
    m.tile = tile;
    switch (wrap) {
        case Wrap::periodic: break;
        case Wrap::mirror: m.reflect = odd_integer(tile); break;
        case Wrap::clamp: {
            // Outside [0,1] the edge band (one texel: one colour across its width) extends
            // to infinity; a tile there is the band stretched by 1 / width.
            const double w = std::clamp(edge_width, 0.0, 1.0);
            if (tile != 0.0 && w > 0.0) {
                m.scale = w;
                m.offset = tile < 0.0 ? 0.0 : 1.0 - w;
            }
            break;
        }
        case Wrap::border: m.outside = tile != 0.0; break;
    }
    return m;
}

struct AxisPiece {
    double lo = 0, hi = 0;  ///< inside [0,1], lo <= hi
    double weight = 1;      ///< copies of this piece (whole tiles; clamp's stretched edge band)
    /// Wrap::border: this piece lies outside the texture (length weight * (hi - lo)).
    bool outside = false;
    /// Wrap::clamp outside [0,1]: the edge band [0, w] (edge 0) or [1 - w, 1] (edge 1)
    /// stretched over the plane length weight * (hi - lo); -1 elsewhere. Content whose colour
    /// varies across the band takes the edge's profile instead (Content::band_clamp).
    int edge = -1;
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
