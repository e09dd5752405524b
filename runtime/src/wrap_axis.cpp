// One axis of a plane interval mapped into the unit texture (the article's child fragments,
// Fig. 2d), for every wrap mode.
#include "wrap_axis.hpp"

#include <algorithm>
#include <cmath>

namespace areal::detail {

namespace {

/// x = tile + frac with tile an integer (as a double) and frac in [0,1]. x - floor(x) is
/// exact except in tile -1 for -1/2 < x < 0, where 1 + x needs more bits than a double has
/// (x = -1e-20 even rounds to frac = 1); the pieces there get their length back from the
/// plane coordinates (add_exact).
struct TileSplit {
    double tile;
    double frac;
};

TileSplit split_tile(double x) {
    const double tile = floor_exact(x);
    return {tile, x - tile};
}

void add(AxisPieces* out, double lo, double hi, double weight, bool outside = false) {
    if (!(hi > lo) || !(weight > 0)) return;  // empty pieces contribute nothing
    AxisPiece& p = out->piece[out->count++];
    p.lo = lo;
    p.hi = hi;
    p.weight = weight;
    p.outside = outside;
}

/// Adds [lo, hi] standing for a plane interval of exact length `len` (> 0). Where lo or hi
/// rounded (tile -1, see split_tile) hi - lo differs from len; the weight restores it, so a
/// 1e-9-texel interval just left of 0 keeps its length, hence its area. Its position is
/// still off by up to 2^-54, which matters only where it straddles a texel line; such
/// pieces are marked shifted and carry their exact plane coordinates (mark_shifted), which
/// the raster path uses. When nothing rounded, hi - lo == len and the weight is exactly 1.
void add_exact(AxisPieces* out, double lo, double hi, double len) {
    if (!(len > 0)) return;
    if (!(hi > lo)) {
        // Collapsed by rounding (len below an ulp of 1): one ulp wide, at the same place.
        if (hi > 0.0) lo = std::nextafter(hi, 0.0);
        else hi = std::nextafter(lo, 1.0);
    }
    add(out, lo, hi, len / (hi - lo));
}

/// Marks the piece just added as lying in tile -1 with exact plane coordinates [x0, x1].
void mark_shifted(AxisPieces* out, int count_before, double x0, double x1) {
    if (out->count == count_before) return;  // nothing was added
    AxisPiece& p = out->piece[out->count - 1];
    p.shifted = true;
    p.plane_lo = x0;
    p.plane_hi = x1;
}

/// Periodic: a partial first tile, the whole tiles between as one piece [0,1] with their
/// count as weight (so 10^6 tiles cost what two do), a partial last tile.
AxisPieces periodic(double a, double b) {
    AxisPieces out;
    const TileSplit sa = split_tile(a), sb = split_tile(b);
    if (sa.tile == sb.tile) {
        add_exact(&out, sa.frac, sb.frac, b - a);  // b - a is exact when a and b are close
        if (sa.tile == -1.0) mark_shifted(&out, 0, a, b);
        return out;
    }
    // sb.tile > sa.tile. The first tile from sa.frac to 1; when sa.frac == 0 it is whole and
    // joins the whole tiles (fewer pieces, same sum). (tile + 1) - a is exact (Sterbenz, or
    // -a in tile -1) whenever the piece is short enough for its rounding to matter.
    double whole = sb.tile - sa.tile - 1.0;  // exact for |tiles| < 2^53; beyond, the count is
                                             // as exact as the coordinates themselves
    if (sa.frac == 0.0) {
        whole += 1.0;
    } else {
        add_exact(&out, sa.frac, 1.0, (sa.tile + 1.0) - a);
        if (sa.tile == -1.0) mark_shifted(&out, 0, a, 0.0);
    }
    add(&out, 0.0, 1.0, whole);
    const int before = out.count;
    add(&out, 0.0, sb.frac, 1.0);
    if (sb.tile == -1.0) mark_shifted(&out, before, -1.0, b);
    return out;
}

/// True when tile index t (an integer-valued double) is odd (exactly: odd_integer).
bool odd_tile(double t) { return odd_integer(t); }

/// Mirror: period 2; even tiles are the texture, odd tiles its reflection x -> 1 - x. Whole
/// tiles are [0,1] either way. In an odd tile t the reflected coordinate is (t + 1) - x from
/// the plane coordinate itself: x and t + 1 are within a factor of two of each other
/// (Sterbenz), so it is exact, where 1 - frac would round for frac < 1/2 and cost a 1e-9
/// texel interval its relative precision.
AxisPieces mirror(double a, double b) {
    AxisPieces out;
    const TileSplit sa = split_tile(a), sb = split_tile(b);
    // [x0, x1] inside tile t (x0 == t or x1 == t + 1 at the ends of a partial tile).
    auto add_in_tile = [&](double t, double x0, double x1, double f0, double f1) {
        // Clamped into [0,1] defensively; for x0, x1 inside tile t both are already.
        if (odd_tile(t))
            add(&out, std::max(0.0, (t + 1.0) - x1), std::min(1.0, (t + 1.0) - x0), 1.0);
        else add(&out, f0, f1, 1.0);
    };
    if (sa.tile == sb.tile) {
        add_in_tile(sa.tile, a, b, sa.frac, sb.frac);
        return out;
    }
    double whole = sb.tile - sa.tile - 1.0;
    if (sa.frac == 0.0) whole += 1.0;
    else add_in_tile(sa.tile, a, sa.tile + 1.0, sa.frac, 1.0);
    add(&out, 0.0, 1.0, whole);
    add_in_tile(sb.tile, sb.tile, b, 0.0, sb.frac);
    return out;
}

/// Clamp: outside [0,1] the edge band (one texel wide: constant across its width) extends
/// to infinity, so a length L outside is the band [0, w] (or [1-w, 1]) with weight L / w.
AxisPieces clamp(double a, double b, double edge_width) {
    AxisPieces out;
    const double w = std::min(1.0, std::max(edge_width, 0.0));
    if (!(w > 0)) {
        // No band (cannot happen for valid content): treat as the inside part only.
        add(&out, std::max(a, 0.0), std::min(b, 1.0), 1.0);
        return out;
    }
    if (a < 0.0) {
        add(&out, 0.0, w, (std::min(b, 0.0) - a) / w);
        if (out.count > 0) out.piece[out.count - 1].edge = 0;
    }
    add(&out, std::max(a, 0.0), std::min(b, 1.0), 1.0);
    if (b > 1.0) {
        const int before = out.count;
        add(&out, 1.0 - w, 1.0, (b - std::max(a, 1.0)) / w);
        if (out.count > before) out.piece[out.count - 1].edge = 1;
    }
    return out;
}

/// Border: the parts outside [0,1] are flagged; their length is weight * (hi - lo) with
/// lo = 0, hi = 1, so callers multiply the border colour by the piece's length.
AxisPieces border(double a, double b) {
    AxisPieces out;
    if (a < 0.0) add(&out, 0.0, 1.0, std::min(b, 0.0) - a, true);
    add(&out, std::max(a, 0.0), std::min(b, 1.0), 1.0);
    if (b > 1.0) add(&out, 0.0, 1.0, b - std::max(a, 1.0), true);
    return out;
}

}  // namespace

AxisPieces wrap_axis(double a, double b, Wrap wrap, double edge_width) {
    if (!(a < b) || !std::isfinite(a) || !std::isfinite(b)) return {};  // empty or invalid
    switch (wrap) {
        case Wrap::clamp: return clamp(a, b, edge_width);
        case Wrap::mirror: return mirror(a, b);
        case Wrap::border: return border(a, b);
        case Wrap::periodic: break;
    }
    return periodic(a, b);
}

}  // namespace areal::detail
