// The vector payload (VGEO, format 1.1, SPEC.md 3.5): a leaf's local geometry, integrated
// exactly over a rectangle or polygon of its square. The interface is payload.hpp's.
#pragma once

#include "leaf_square.hpp"

#include <areal/areal.hpp>
#include <areal/format/reader.hpp>

#include <cstddef>
#include <cstdint>

namespace areal::detail {

class VectorPayload {
  public:
    VectorPayload() = default;
    explicit VectorPayload(const format::TextureView& view);

    Rgba integrate_rect(std::uint32_t index, const LeafSquare& sq, const UnitRect& r) const;
    Rgba integrate_polygon(std::uint32_t index, const LeafSquare& sq, const Vec2* pts,
                           std::size_t n) const;
    Rgba point(std::uint32_t index, const LeafSquare& sq, double u, double v) const;
    Rgba edge_integral(std::uint32_t index, const LeafSquare& sq, int side, double t0,
                       double t1) const;
    double work(std::uint32_t index) const;
};

}  // namespace areal::detail
