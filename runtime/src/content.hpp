// The content of the unit texture: the classification tree and its payloads, and the
// queries the plane-level integrals (rect_integral, plane_polygon) ask of it. Every query
// goes through the one walk (tree_walk.hpp).
#pragma once

#include "leaf_square.hpp"
#include "payload.hpp"
#include "raster_sat.hpp"
#include "tree_walk.hpp"

#include <areal/areal.hpp>
#include <areal/format/reader.hpp>

#include <cstddef>
#include <cstdint>

namespace areal::detail {

class Content {
  public:
    Content() = default;
    explicit Content(const format::TextureView& view);

    /// Exact integral over r (inside [0,1]^2). Adds the nodes it touched to *nodes_visited.
    Rgba integrate_rect(const UnitRect& r, std::uint64_t* nodes_visited) const {
        if (m_raster_root || m_blocked_root) {
            // The walk meeting a root payload leaf at once (one node, no clipping).
            if (nodes_visited != nullptr) ++*nodes_visited;
            return m_payloads.leaf_rect(m_nodes[0], 0, LeafSquare{}, r);
        }
        return integrate_rect_walk(r, nodes_visited);
    }

    /// The same through the walk with its options (WalkOptions::approx_level), counting into
    /// *tally.
    Rgba integrate_rect(const UnitRect& r, const WalkOptions& options, WalkTally* tally) const;

    /// Integral over a simple polygon inside [0,1]^2 (either orientation, any vertex count;
    /// the result is for the enclosed region, positive). Counts into *tally (nodes, the
    /// approximation's error area, capacity overflow).
    Rgba integrate_polygon(const Vec2* points, std::size_t count, const WalkOptions& options,
                           WalkTally* tally) const;

    /// Wrap::clamp's profile along side `side` of the unit texture (0: u = 0, 1: u = 1,
    /// 2: v = 0, 3: v = 1), integrated from t0 to t1 along it (tree_walk.hpp's EdgeRegion).
    Rgba edge_rect(int side, double t0, double t1, const WalkOptions& options,
                   WalkTally* tally) const;
    /// ... and over a polygon of the band beside that side (EdgeBandRegion's coordinates, at
    /// most POLYGON_CAPACITY vertices).
    Rgba edge_polygon(int side, const Vec2* points, int count, const WalkOptions& options,
                      WalkTally* tally) const;

    /// True when the colour is constant across the edge band (edge_width_u/v) along every
    /// side, so clamp may stretch that band: raster and uniform content. Vector leaves vary
    /// inside the finest squares; their clamp goes through edge_rect / edge_polygon.
    bool band_clamp() const { return m_band_clamp; }

    /// The colour at a point of [0,1]^2 (clamped into it): the leaf it falls in, asked.
    Rgba point(double u, double v) const;

    /// Integral over the whole unit texture (= mean, since its area is 1).
    Rgba total() const { return m_total; }

    /// Width of the content's finest edge band per axis: within it the colour equals the
    /// edge's (a texel for raster, the finest node for trees). Wrap::clamp extends that
    /// band to infinity.
    double edge_width_u() const { return m_edge_u; }
    double edge_width_v() const { return m_edge_v; }

    /// True when the whole unit texture is one raster payload leaf (every raster file with
    /// more than one colour, SPEC.md 3.2).
    bool raster_root() const { return m_raster_root; }
    /// True when the whole unit texture is one blocked raster leaf (RBLK, SPEC.md 3.6, a
    /// tree with no uniform square): rect_integral's raster path serves it too.
    bool blocked_root() const { return m_blocked_root; }

    /// True when the whole unit texture is one uniform leaf.
    bool uniform_root() const {
        return m_nodes != nullptr && m_nodes[0].first_child == 0 && m_nodes[0].payload == 0;
    }

    /// Estimated cost of an exact polygon integral per unit of boundary length in texture
    /// widths, per axis (the payloads' work over their extent: texel lines for raster).
    double work_per_length_u() const { return m_work_u; }
    double work_per_length_v() const { return m_work_v; }

    const Payloads& payloads() const { return m_payloads; }
    const RasterSat& raster() const { return m_payloads.raster().table(); }

  private:
    Rgba integrate_rect_walk(const UnitRect& r, std::uint64_t* nodes_visited) const;

    const format::Node* m_nodes = nullptr;
    std::uint32_t m_node_count = 0;
    Payloads m_payloads;
    Rgba m_total{};
    double m_edge_u = 1, m_edge_v = 1;
    double m_work_u = 0, m_work_v = 0;
    bool m_raster_root = false;
    bool m_blocked_root = false;
    bool m_band_clamp = true;
};

}  // namespace areal::detail
