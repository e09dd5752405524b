// The vector payload. Until VGEO lands the reader rejects vector payloads (SPEC.md 3.2), so
// no leaf reaches these: they answer zero.
#include "vector_payload.hpp"

namespace areal::detail {

VectorPayload::VectorPayload(const format::TextureView&) {}

Rgba VectorPayload::integrate_rect(std::uint32_t, const LeafSquare&, const UnitRect&) const {
    return {};
}

Rgba VectorPayload::integrate_polygon(std::uint32_t, const LeafSquare&, const Vec2*,
                                      std::size_t) const {
    return {};
}

Rgba VectorPayload::point(std::uint32_t, const LeafSquare&, double, double) const { return {}; }

Rgba VectorPayload::edge_integral(std::uint32_t, const LeafSquare&, int, double, double) const {
    return {};
}

double VectorPayload::work(std::uint32_t) const { return 1.0; }

}  // namespace areal::detail
