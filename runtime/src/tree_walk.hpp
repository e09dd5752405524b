// The one tree walk: the integral of a region of the unit texture over the classification
// tree (SPEC.md 1.3), for every region shape and every payload kind.
//
// The article leaves the walk open ("the next article"); ours: descend from the root; a node
// whose square the region covers contributes its mean times its area (NMEA's double mean,
// SPEC.md 3.7, so the sum is exact to double rounding), and so does a vector leaf the region
// covers (its mean is computed from the same stored geometry, SPEC.md 3.5); a leaf integrates
// its part of the region with its payload (payload.hpp: uniform mean * area, the raster
// table's O(1) rectangle or Green's-theorem polygon, a vector leaf's local geometry); other
// nodes pass the region clipped to each child square on. A raster file is one root payload leaf, so
// the walk is one dispatch: the raster fast path is this walk meeting that leaf.
//
// The region is a type with five operations (RectRegion, PolyRegion, and clamp's EdgeRegion
// and EdgeBandRegion below):
//   bool covers(const LeafSquare&) const;           the region contains the whole square
//   double area() const;                            its (positive) measure
//   double approx_bound(double size) const;         the approximation's error measure in a
//                                                   partly covered square of that size
//   bool clip(const LeafSquare&, Region*) const;    its part in a square; false: empty
//   Rgba leaf(const Payloads&, node, index, sq) const;  the leaf's payload over it
//
// Approximation (WalkOptions::approx_level, ours): the cost trap of deep trees is a region
// whose boundary crosses many fine nodes (and each vector leaf costs its segments). A node
// at or below approx_level that the region only partly covers contributes mean * overlap
// instead of descending. Its error is at most (value range) * min(overlap, square -
// overlap) per channel: the overlap's true integral and mean * overlap both lie in
// [lo, hi] * overlap, and mean * square - the uncovered part's integral is the same value,
// so the error is also bounded by range * uncovered. WalkTally::approx_area sums that
// bound's area, so |approximate - exact| <= range * approx_area.
#pragma once

#include "leaf_square.hpp"
#include "payload.hpp"
#include "polygon_clip.hpp"
#include "rgba_math.hpp"

#include <areal/format/layout.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace areal::detail {

struct WalkOptions {
    /// Nodes at this level or deeper that the region partly covers contribute mean * overlap
    /// (see above); -1: never (exact).
    int approx_level = -1;
};

struct WalkTally {
    std::uint64_t visited = 0;  ///< nodes touched
    /// Sum of min(overlap, square - overlap) over the approximated nodes: the error bound's
    /// area (|error| <= value range * approx_area per channel).
    double approx_area = 0;
    bool overflow = false;  ///< a clipped polygon outgrew POLYGON_CAPACITY (result invalid)
};

/// The error measure of mean * overlap for a square of `size` (see the header comment).
inline double overlap_bound(double overlap, double size) {
    return std::min(overlap, std::max(0.0, size * size - overlap));
}

/// An axis-aligned rectangle (inside [0,1]^2).
struct RectRegion {
    UnitRect r;

    bool covers(const LeafSquare& s) const {
        return r.u0 <= s.x0 && r.u1 >= s.x0 + s.size && r.v0 <= s.y0 && r.v1 >= s.y0 + s.size;
    }
    double area() const { return (r.u1 - r.u0) * (r.v1 - r.v0); }
    double approx_bound(double size) const { return overlap_bound(area(), size); }
    bool clip(const LeafSquare& s, RectRegion* out) const {
        out->r = {std::max(r.u0, s.x0), std::max(r.v0, s.y0), std::min(r.u1, s.x0 + s.size),
                  std::min(r.v1, s.y0 + s.size)};
        return out->r.u1 > out->r.u0 && out->r.v1 > out->r.v0;
    }
    Rgba leaf(const Payloads& p, const format::Node& node, std::uint32_t index,
              const LeafSquare& s) const {
        return p.leaf_rect(node, index, s, r);
    }
};

/// A simple polygon (either orientation), already inside the square it is walked from.
struct PolyRegion {
    Poly p;

    bool covers(const LeafSquare& s) const {
        return fills_square(p, s.x0, s.y0, s.x0 + s.size, s.y0 + s.size);
    }
    double area() const { return std::fabs(signed_area(p.v, p.n)); }
    double approx_bound(double size) const { return overlap_bound(area(), size); }
    bool clip(const LeafSquare& s, PolyRegion* out) const {
        Poly a;
        clip_band(p, &a, false, s.x0, s.x0 + s.size);
        if (a.n < 3) return false;
        clip_band(a, &out->p, true, s.y0, s.y0 + s.size);
        return out->p.n >= 3;
    }
    Rgba leaf(const Payloads& pl, const format::Node& node, std::uint32_t index,
              const LeafSquare& s) const {
        return pl.leaf_polygon(node, index, s, p.v, std::size_t(p.n));
    }
};

/// Wrap::clamp outside [0,1]: the texture there is its edge's profile (the colour on a side
/// of the unit square, as the limit from inside) extended along the other axis. Sides as in
/// payload.hpp: 0 = u = 0, 1 = u = 1, 2 = v = 0, 3 = v = 1. The leaves along the side answer
/// with their payload's edge operations, so the profile is exact for every payload kind,
/// also where the colour varies across the finest squares (a vector leaf's edges and
/// gradients), which stretching the finest band would blur.
inline bool on_side(const LeafSquare& s, int side) {
    switch (side) {
        case 0: return s.x0 == 0.0;
        case 1: return s.x0 + s.size == 1.0;
        case 2: return s.y0 == 0.0;
        default: return s.y0 + s.size == 1.0;
    }
}

/// The line integral of the profile along side `side` from t0 to t1 (along v for sides 0
/// and 1, along u for 2 and 3; inside [0,1]).
struct EdgeRegion {
    int side = 0;
    double t0 = 0, t1 = 0;

    /// A node's mean is no line integral: the walk descends to the leaves along the side.
    bool covers(const LeafSquare&) const { return false; }
    double area() const { return t1 - t0; }
    /// Approximated, the profile's integral is mean * length, off by up to range * length.
    double approx_bound(double) const { return area(); }
    bool clip(const LeafSquare& s, EdgeRegion* out) const {
        if (!on_side(s, side)) return false;
        const double lo = side < 2 ? s.y0 : s.x0;
        *out = {side, std::max(t0, lo), std::min(t1, lo + s.size)};
        return out->t1 > out->t0;
    }
    Rgba leaf(const Payloads& p, const format::Node& node, std::uint32_t index,
              const LeafSquare& s) const {
        return p.leaf_edge(node, index, s, side, t0, t1);
    }
};

/// A polygon in the clamp band beside side `side`, weighted by the profile: the integral
/// of profile(t) ds dt over it. Coordinates as in the plane: for sides 0 and 1, x is the
/// plane's u (only differences matter: the profile does not depend on it) and y is v inside
/// [0,1]; for sides 2 and 3, x is u inside [0,1] and y the plane's v.
struct EdgeBandRegion {
    int side = 0;
    Poly p;

    bool covers(const LeafSquare&) const { return false; }
    double area() const { return std::fabs(signed_area(p.v, p.n)); }
    double approx_bound(double) const { return area(); }
    bool clip(const LeafSquare& s, EdgeBandRegion* out) const {
        if (!on_side(s, side)) return false;
        out->side = side;
        const bool along_y = side < 2;
        const double lo = along_y ? s.y0 : s.x0;
        clip_band(p, &out->p, along_y, lo, lo + s.size);
        return out->p.n >= 3;
    }
    Rgba leaf(const Payloads& pl, const format::Node& node, std::uint32_t index,
              const LeafSquare& s) const {
        return pl.leaf_edge_polygon(node, index, s, side, p.v, std::size_t(p.n));
    }
};

/// The tree and its payloads, walked.
class TreeWalk {
  public:
    TreeWalk(const format::Node* nodes, std::uint32_t count, const Payloads& payloads,
             const WalkOptions& options, WalkTally* tally)
        : m_nodes(nodes),
          m_count(count),
          m_payloads(payloads),
          m_options(options),
          m_tally(tally) {}

    /// The integral over `region` inside node `index`'s square `sq` (level `level`).
    template <class Region>
    Rgba node(std::uint32_t index, int level, const LeafSquare& sq, const Region& region) const {
        ++m_tally->visited;
        if (index >= m_count) return {};
        const format::Node& n = m_nodes[index];
        const bool uniform_leaf = n.first_child == 0 && n.payload == 0;
        // A vector leaf the region covers: its exact mean (NMEA, computed by the packer from
        // the same stored geometry) times its area, instead of a pass over its segments. A
        // fragment's boundary leaves about half the children of each node it crosses
        // covered. (Raster payload leaves keep their table: RBLK's sums are exact to the
        // stored texels, which the mean is not required to be.)
        if (n.first_child == 0 && !uniform_leaf &&
            format::payload_kind(n.payload) == format::PayloadKind::vector &&
            m_payloads.exact_means() && region.covers(sq))
            return scaled(m_payloads.node_mean(index), sq.size * sq.size);
        if (uniform_leaf || (n.first_child == 0 && !approximated(level)))
            return region.leaf(m_payloads, n, index, sq);
        if (region.covers(sq)) return scaled(m_payloads.node_mean(index), sq.size * sq.size);
        if (approximated(level) || level >= int(format::MAX_TREE_DEPTH) ||
            n.first_child + 3 >= m_count) {
            // Partly covered below approx_level: mean * overlap, error bound tallied. (The
            // reader rules out the last two conditions; they keep a slip finite.)
            m_tally->approx_area += region.approx_bound(sq.size);
            return scaled(m_payloads.node_mean(index), region.area());
        }
        Rgba sum;
        const double half = sq.size * 0.5;
        for (std::uint32_t c = 0; c < 4; ++c) {
            const LeafSquare child{sq.x0 + ((c & 1u) ? half : 0.0), sq.y0 + ((c & 2u) ? half : 0.0),
                                   half};
            Region part;
            if (!region.clip(child, &part)) continue;
            overflowed(part);
            add(&sum, node(n.first_child + c, level + 1, child, part));
        }
        return sum;
    }

  private:
    bool approximated(int level) const {
        return m_options.approx_level >= 0 && level >= m_options.approx_level;
    }
    void overflowed(const RectRegion&) const {}
    void overflowed(const PolyRegion& r) const {
        if (r.p.overflow) m_tally->overflow = true;
    }
    void overflowed(const EdgeRegion&) const {}
    void overflowed(const EdgeBandRegion& r) const {
        if (r.p.overflow) m_tally->overflow = true;
    }

    const format::Node* m_nodes;
    std::uint32_t m_count;
    const Payloads& m_payloads;
    const WalkOptions& m_options;
    WalkTally* m_tally;
};

}  // namespace areal::detail
