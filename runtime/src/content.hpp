// The content of the unit texture behind one tree walk, for every leaf kind.
//
// The article leaves the walk open ("the next article"); ours: descend from the root; a node
// whose square the region covers contributes mean * area; a uniform leaf contributes
// mean * (overlap area); a payload leaf integrates the overlap exactly with its own content
// (raster: the summed-area table, O(1) for any rectangle; vector: local geometry, version
// 1.1). Raster files are a single payload leaf (SPEC.md 3.2), so a raster rectangle costs
// O(1) whatever its size: the cost trap of strips that coarser nodes cannot help with does
// not arise.
#pragma once

#include "raster_sat.hpp"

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
    Rgba integrate_rect(const UnitRect& r, std::uint64_t* nodes_visited) const;

    /// Exact integral over a simple polygon inside [0,1]^2 (either orientation; the result
    /// is for the enclosed region, positive). Adds the nodes it touched to *nodes_visited.
    /// Implemented in polygon_exact.cpp.
    Rgba integrate_polygon(const Vec2* points, std::size_t count,
                           std::uint64_t* nodes_visited) const;

    /// The colour at a point of [0,1)^2 (the texel or leaf it falls in).
    Rgba point(double u, double v) const;

    /// Integral over the whole unit texture (= mean, since its area is 1).
    Rgba total() const { return m_total; }

    /// Width of the content's finest edge band per axis: a texel for raster; used by the
    /// clamp wrap mode, which extends the edge band to infinity.
    double edge_width_u() const { return m_edge_u; }
    double edge_width_v() const { return m_edge_v; }

    /// True when the whole unit texture is one raster payload leaf (every raster file with
    /// more than one colour, SPEC.md 3.2): raster() then answers any rectangle directly.
    bool raster_root() const { return m_raster_root; }

    const format::Node* nodes() const { return m_nodes; }
    const RasterSat& raster() const { return m_raster; }

  private:
    const format::Node* m_nodes = nullptr;
    std::uint32_t m_node_count = 0;
    RasterSat m_raster;
    Rgba m_total{};
    double m_edge_u = 1, m_edge_v = 1;
    bool m_raster_root = false;
};

/// A node's mean as Rgba.
Rgba node_mean(const format::Node& node);

}  // namespace areal::detail
