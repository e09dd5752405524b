// The payload interface: what a leaf of the classification tree (SPEC.md 1.3) answers about
// its own square, and the one dispatch by payload tag that the tree walk calls.
//
// A payload kind is one type with the five operations below; Payloads::leaf_* switch over
// the tag of a leaf's payload word (format::payload_kind) and call that type. No virtual
// functions: the switch is what a GPU port translates. The walk (tree_walk.hpp) never asks
// which kind a leaf is.
//
// Every operation takes the leaf's payload index (format::payload_index; a uniform leaf
// gets its node index) and the leaf's square in unit-texture coordinates. Regions handed to
// a payload lie inside that square: the walk clips them.
//
//   Rgba integrate_rect(std::uint32_t index, const LeafSquare& sq, const UnitRect& r) const;
//       Exact integral of colour dA over r (inside sq).
//   Rgba integrate_polygon(std::uint32_t index, const LeafSquare& sq,
//                          const Vec2* pts, std::size_t n) const;
//       A closed polygon (implicit closing edge) inside sq, any orientation: the integral
//       over the enclosed region (positive area).
//   Rgba point(std::uint32_t index, const LeafSquare& sq, double u, double v) const;
//       The colour at (u, v) inside sq.
//   Rgba edge_integral(std::uint32_t index, const LeafSquare& sq, int side,
//                      double t0, double t1) const;
//       The line integral of colour along one side of sq (side: 0 = left u = x0, 1 = right
//       u = x0 + size, 2 = top v = y0, 3 = bottom v = y0 + size) from t0 to t1 along it
//       (unit-texture coordinates, inside the side): the profile that Wrap::clamp extends to
//       infinity.
//   Rgba edge_polygon(std::uint32_t index, const LeafSquare& sq, int side,
//                     const Vec2* pts, std::size_t n) const;
//       The same profile over a polygon of clamp's band beside that side (tree_walk.hpp's
//       EdgeBandRegion: the along-side coordinate inside the side, the across coordinate in
//       plane units): the integral of profile(t) ds dt over the enclosed region.
//   double work(std::uint32_t index) const;
//       The cost of integrating one polygon that spans the whole leaf, in units of the
//       walk's per-piece cost (raster: texel-line crossings of the leaf's boundary; vector:
//       segments in the leaf; uniform: 1). A piece of a fraction f of the leaf's extent
//       costs about max(1, f * work).
//
// Adding a payload kind: a type with these operations, a PayloadKind value in
// formats/include/areal/format/layout.hpp, its validation in the reader, a member of
// Payloads and one case in each switch below.
#pragma once

#include "leaf_square.hpp"
#include "raster_blocked.hpp"
#include "raster_sat.hpp"
#include "vector_payload.hpp"

#include <areal/areal.hpp>
#include <areal/format/layout.hpp>
#include <areal/format/reader.hpp>

#include <cstddef>
#include <cstdint>

namespace areal::detail {

/// Uniform leaves (payload 0): the node's mean is its colour everywhere in its square.
/// The index is the node's own index. Means come from NMEA (double) when the file has it,
/// else from TREE (float32, exact for a single-node tree whose mean is the RSAT total).
class UniformPayload {
  public:
    UniformPayload() = default;
    explicit UniformPayload(const format::TextureView& view);

    /// The mean of node `index` (NMEA's double when present).
    Rgba mean(std::uint32_t index) const;
    /// The means are NMEA's doubles (format 1.1): mean * area is then the node's exact
    /// integral to double rounding.
    bool exact_means() const { return m_means != nullptr; }

    Rgba integrate_rect(std::uint32_t index, const LeafSquare& sq, const UnitRect& r) const;
    Rgba integrate_polygon(std::uint32_t index, const LeafSquare& sq, const Vec2* pts,
                           std::size_t n) const;
    Rgba point(std::uint32_t index, const LeafSquare& sq, double u, double v) const;
    Rgba edge_integral(std::uint32_t index, const LeafSquare& sq, int side, double t0,
                       double t1) const;
    Rgba edge_polygon(std::uint32_t index, const LeafSquare& sq, int side, const Vec2* pts,
                      std::size_t n) const;
    double work(std::uint32_t index) const;

  private:
    const format::Node* m_nodes = nullptr;
    const double* m_means = nullptr;  ///< NMEA, 4 per node, or null
    std::uint32_t m_count = 0;
};

/// The RSAT summed-area table (SPEC.md 3.3) as a payload: exact integrals of a raster over
/// the leaf's square. Format 1.0/1.1 allow it on the root only (index 0, square [0,1]^2);
/// the mapping into the leaf's square is written for any square all the same.
class RasterPayload {
  public:
    RasterPayload() = default;
    explicit RasterPayload(const format::TextureView& view);

    bool valid() const { return m_sat.valid(); }
    const RasterSat& table() const { return m_sat; }

    /// Inline: the cover's hot path (one fragment, one call into the table).
    Rgba integrate_rect(std::uint32_t, const LeafSquare& sq, const UnitRect& r) const {
        if (sq.x0 == 0.0 && sq.y0 == 0.0 && sq.size == 1.0) return m_sat.integrate(r);
        return integrate_rect_in(sq, r);
    }
    Rgba integrate_polygon(std::uint32_t index, const LeafSquare& sq, const Vec2* pts,
                           std::size_t n) const;
    Rgba point(std::uint32_t index, const LeafSquare& sq, double u, double v) const;
    Rgba edge_integral(std::uint32_t index, const LeafSquare& sq, int side, double t0,
                       double t1) const;
    Rgba edge_polygon(std::uint32_t index, const LeafSquare& sq, int side, const Vec2* pts,
                      std::size_t n) const;
    double work(std::uint32_t index) const;

  private:
    Rgba integrate_rect_in(const LeafSquare& sq, const UnitRect& r) const;

    RasterSat m_sat;
};

/// edge_polygon for a payload whose colour is constant across a band of `band_u` x
/// `band_v` (unit-texture widths: a texel) along each side of the unit texture: the polygon
/// squeezed into the band beside the side, integrated there by the payload and scaled back.
/// (A piece of one plane tile spans at most 1 across, so the squeezed piece fits the band.)
Rgba edge_polygon_in_band(const RasterPayload& payload, std::uint32_t index, const LeafSquare& sq,
                          int side, const Vec2* pts, std::size_t n, double band_u, double band_v);
Rgba edge_polygon_in_band(const RasterBlockedPayload& payload, std::uint32_t index,
                          const LeafSquare& sq, int side, const Vec2* pts, std::size_t n,
                          double band_u, double band_v);

/// Every payload of one texture, and the dispatch by tag.
class Payloads {
  public:
    Payloads() = default;
    explicit Payloads(const format::TextureView& view)
        : m_uniform(view),
          m_raster(view),
          m_vector(view),
          m_blocked(view.raster_blocked, view.raster_blocked_size) {}

    Rgba leaf_rect(const format::Node& node, std::uint32_t node_index, const LeafSquare& sq,
                   const UnitRect& r) const {
        const std::uint32_t i = format::payload_index(node.payload);
        switch (format::payload_kind(node.payload)) {
            case format::PayloadKind::raster: return m_raster.integrate_rect(i, sq, r);
            case format::PayloadKind::vector: return m_vector.integrate_rect(i, sq, r);
            case format::PayloadKind::raster_blocked: return m_blocked.integrate_rect(i, sq, r);
            case format::PayloadKind::none: break;
        }
        return m_uniform.integrate_rect(node_index, sq, r);
    }

    Rgba leaf_polygon(const format::Node& node, std::uint32_t node_index, const LeafSquare& sq,
                      const Vec2* pts, std::size_t n) const {
        const std::uint32_t i = format::payload_index(node.payload);
        switch (format::payload_kind(node.payload)) {
            case format::PayloadKind::raster: return m_raster.integrate_polygon(i, sq, pts, n);
            case format::PayloadKind::vector: return m_vector.integrate_polygon(i, sq, pts, n);
            case format::PayloadKind::raster_blocked:
                return m_blocked.integrate_polygon(i, sq, pts, n);
            case format::PayloadKind::none: break;
        }
        return m_uniform.integrate_polygon(node_index, sq, pts, n);
    }

    Rgba leaf_point(const format::Node& node, std::uint32_t node_index, const LeafSquare& sq,
                    double u, double v) const {
        const std::uint32_t i = format::payload_index(node.payload);
        switch (format::payload_kind(node.payload)) {
            case format::PayloadKind::raster: return m_raster.point(i, sq, u, v);
            case format::PayloadKind::vector: return m_vector.point(i, sq, u, v);
            case format::PayloadKind::raster_blocked: return m_blocked.point(i, sq, u, v);
            case format::PayloadKind::none: break;
        }
        return m_uniform.point(node_index, sq, u, v);
    }

    Rgba leaf_edge(const format::Node& node, std::uint32_t node_index, const LeafSquare& sq,
                   int side, double t0, double t1) const {
        const std::uint32_t i = format::payload_index(node.payload);
        switch (format::payload_kind(node.payload)) {
            case format::PayloadKind::raster: return m_raster.edge_integral(i, sq, side, t0, t1);
            case format::PayloadKind::vector: return m_vector.edge_integral(i, sq, side, t0, t1);
            case format::PayloadKind::raster_blocked:
                return m_blocked.edge_integral(i, sq, side, t0, t1);
            case format::PayloadKind::none: break;
        }
        return m_uniform.edge_integral(node_index, sq, side, t0, t1);
    }

    Rgba leaf_edge_polygon(const format::Node& node, std::uint32_t node_index, const LeafSquare& sq,
                           int side, const Vec2* pts, std::size_t n) const {
        const std::uint32_t i = format::payload_index(node.payload);
        switch (format::payload_kind(node.payload)) {
            case format::PayloadKind::raster: return m_raster.edge_polygon(i, sq, side, pts, n);
            case format::PayloadKind::vector: return m_vector.edge_polygon(i, sq, side, pts, n);
            case format::PayloadKind::raster_blocked:
                return edge_polygon_in_band(m_blocked, i, sq, side, pts, n,
                                            1.0 / double(m_blocked.table().width()),
                                            1.0 / double(m_blocked.table().height()));
            case format::PayloadKind::none: break;
        }
        return m_uniform.edge_polygon(node_index, sq, side, pts, n);
    }

    double leaf_work(const format::Node& node, std::uint32_t node_index) const {
        const std::uint32_t i = format::payload_index(node.payload);
        switch (format::payload_kind(node.payload)) {
            case format::PayloadKind::raster: return m_raster.work(i);
            case format::PayloadKind::vector: return m_vector.work(i);
            case format::PayloadKind::raster_blocked: return m_blocked.work(i);
            case format::PayloadKind::none: break;
        }
        return m_uniform.work(node_index);
    }

    /// A node's mean (NMEA's double when present): what a covered internal node contributes
    /// per unit area.
    Rgba node_mean(std::uint32_t node_index) const { return m_uniform.mean(node_index); }
    bool exact_means() const { return m_uniform.exact_means(); }

    const RasterPayload& raster() const { return m_raster; }
    const RasterBlockedPayload& raster_blocked() const { return m_blocked; }

  private:
    UniformPayload m_uniform;
    RasterPayload m_raster;
    VectorPayload m_vector;
    RasterBlockedPayload m_blocked;
};

}  // namespace areal::detail
