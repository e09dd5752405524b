// The vector payload (VGEO, format 1.1, SPEC.md 3.5): a leaf's local geometry, integrated
// exactly over a rectangle or polygon of its square. The interface is payload.hpp's; the
// field and its closed forms are formats/include/areal/format/vgeo.hpp's.
#pragma once

#include "leaf_square.hpp"

#include <areal/areal.hpp>
#include <areal/format/reader.hpp>
#include <areal/format/vgeo.hpp>

#include <cstddef>
#include <cstdint>

namespace areal::detail {

class VectorPayload {
  public:
    VectorPayload() = default;
    explicit VectorPayload(const format::TextureView& view);
    explicit VectorPayload(const format::VgeoView& geometry) : m_geo(geometry) {}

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
    /// The leaf's segments, or an empty range for an index past the table (the reader
    /// rejects such files; this keeps a logic slip from reading out of bounds).
    const format::VgeoSegment* segments(std::uint32_t index, std::uint32_t* count) const;
    /// The constant weight of s, or null when s carries an affine one (affine()).
    const double* weight(const format::VgeoSegment& s) const {
        return s.weight < m_geo.weight_count ? m_geo.weights + 4 * s.weight : nullptr;
    }
    /// s's affine weight in the leaf's coordinates (s must carry one).
    format::LocalAffine affine(const format::VgeoSegment& s, const LeafSquare& sq) const {
        return format::local_affine(m_geo.affine_weights + 12 * (s.weight - m_geo.weight_count),
                                    sq.x0, sq.y0, sq.size);
    }

    format::VgeoView m_geo;
};

}  // namespace areal::detail
