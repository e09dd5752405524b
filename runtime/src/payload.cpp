// The uniform and raster payloads (payload.hpp).
#include "payload.hpp"

#include "polygon_clip.hpp"
#include "raster_green.hpp"
#include "rgba_math.hpp"

#include <algorithm>
#include <cmath>

namespace areal::detail {

namespace {

bool is_unit_square(const LeafSquare& sq) { return sq.x0 == 0.0 && sq.y0 == 0.0 && sq.size == 1.0; }

/// A unit-texture coordinate inside the square as a coordinate of the leaf's own [0,1]: x0 is
/// a multiple of size (a power of two) and x0 <= x <= x0 + size, so x - x0 is exact
/// (Sterbenz, or x0 = 0) and the division by a power of two too.
double local(double x, double x0, double size) { return (x - x0) / size; }

}  // namespace

// ---------------------------------------------------------------------------------------
// Uniform leaves.

UniformPayload::UniformPayload(const format::TextureView& view)
    : m_nodes(view.nodes), m_means(view.node_means), m_count(view.node_count) {}

Rgba UniformPayload::mean(std::uint32_t index) const {
    if (index >= m_count) return {};
    if (m_means != nullptr) {
        const double* m = m_means + 4 * std::size_t(index);
        return {m[0], m[1], m[2], m[3]};
    }
    const format::Node& n = m_nodes[index];
    return {double(n.mean[0]), double(n.mean[1]), double(n.mean[2]), double(n.mean[3])};
}

Rgba UniformPayload::integrate_rect(std::uint32_t index, const LeafSquare&,
                                    const UnitRect& r) const {
    return scaled(mean(index), (r.u1 - r.u0) * (r.v1 - r.v0));
}

Rgba UniformPayload::integrate_polygon(std::uint32_t index, const LeafSquare&, const Vec2* pts,
                                       std::size_t n) const {
    return scaled(mean(index), std::fabs(signed_area(pts, int(n))));
}

Rgba UniformPayload::point(std::uint32_t index, const LeafSquare&, double, double) const {
    return mean(index);
}

Rgba UniformPayload::edge_integral(std::uint32_t index, const LeafSquare&, int, double t0,
                                   double t1) const {
    return scaled(mean(index), t1 - t0);
}

Rgba UniformPayload::edge_polygon(std::uint32_t index, const LeafSquare&, int, const Vec2* pts,
                                  std::size_t n) const {
    return scaled(mean(index), std::fabs(signed_area(pts, int(n))));
}

double UniformPayload::work(std::uint32_t) const { return 1.0; }

// ---------------------------------------------------------------------------------------
// Clamp's band for payloads constant across a texel at the texture's sides.

namespace {

template <class Payload>
Rgba squeezed_edge_polygon(const Payload& payload, std::uint32_t index, const LeafSquare& sq,
                           int side, const Vec2* pts, std::size_t n, double band_u, double band_v) {
    if (n < 3 || n > std::size_t(POLYGON_CAPACITY)) return {};
    const bool across_x = side < 2;  // sides 0 and 1 squeeze u, 2 and 3 squeeze v
    const double band = std::min(across_x ? band_u : band_v, sq.size);
    if (!(band > 0)) return {};
    double lo = across_x ? pts[0].x : pts[0].y;
    for (std::size_t i = 1; i < n; ++i) lo = std::min(lo, across_x ? pts[i].x : pts[i].y);
    const double start = (side == 0 || side == 2) ? 0.0 : 1.0 - band;
    Vec2 squeezed[POLYGON_CAPACITY];
    for (std::size_t i = 0; i < n; ++i) {
        squeezed[i] = pts[i];
        double& s = across_x ? squeezed[i].x : squeezed[i].y;
        s = std::min(start + ((across_x ? pts[i].x : pts[i].y) - lo) * band, start + band);
    }
    return scaled(payload.integrate_polygon(index, sq, squeezed, n), 1.0 / band);
}

}  // namespace

Rgba edge_polygon_in_band(const RasterPayload& payload, std::uint32_t index, const LeafSquare& sq,
                          int side, const Vec2* pts, std::size_t n, double band_u, double band_v) {
    return squeezed_edge_polygon(payload, index, sq, side, pts, n, band_u, band_v);
}

Rgba edge_polygon_in_band(const RasterBlockedPayload& payload, std::uint32_t index,
                          const LeafSquare& sq, int side, const Vec2* pts, std::size_t n,
                          double band_u, double band_v) {
    return squeezed_edge_polygon(payload, index, sq, side, pts, n, band_u, band_v);
}

// ---------------------------------------------------------------------------------------
// The raster payload.

RasterPayload::RasterPayload(const format::TextureView& view)
    : m_sat(view.raster, view.raster_table) {}

Rgba RasterPayload::integrate_rect_in(const LeafSquare& sq, const UnitRect& r) const {
    const UnitRect l{local(r.u0, sq.x0, sq.size), local(r.v0, sq.y0, sq.size),
                     local(r.u1, sq.x0, sq.size), local(r.v1, sq.y0, sq.size)};
    return scaled(m_sat.integrate(l), sq.size * sq.size);
}

Rgba RasterPayload::integrate_polygon(std::uint32_t, const LeafSquare& sq, const Vec2* pts,
                                      std::size_t n) const {
    if (n < 3) return {};
    if (is_unit_square(sq)) {
        const Rgba sum = green_raster(m_sat, pts, int(n));
        return signed_area(pts, int(n)) < 0 ? scaled(sum, -1.0) : sum;
    }
    // Another square (not in format 1.x, where raster is the root's only): a fan of
    // triangles in leaf coordinates, signed integrals adding up.
    Rgba sum;
    double area = 0;
    const Vec2 o{local(pts[0].x, sq.x0, sq.size), local(pts[0].y, sq.y0, sq.size)};
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const Vec2 t[3] = {
            o,
            {local(pts[i].x, sq.x0, sq.size), local(pts[i].y, sq.y0, sq.size)},
            {local(pts[i + 1].x, sq.x0, sq.size), local(pts[i + 1].y, sq.y0, sq.size)}};
        add(&sum, green_raster(m_sat, t, 3));
        area += signed_area(t, 3);
    }
    return scaled(sum, (area < 0 ? -1.0 : 1.0) * sq.size * sq.size);
}

Rgba RasterPayload::point(std::uint32_t, const LeafSquare& sq, double u, double v) const {
    const double lu = std::clamp(local(u, sq.x0, sq.size), 0.0, 1.0);
    const double lv = std::clamp(local(v, sq.y0, sq.size), 0.0, 1.0);
    const int i = int(std::floor(lu * double(m_sat.width())));
    const int j = int(std::floor(lv * double(m_sat.height())));
    return m_sat.texel(i, j);  // clamps u == 1 into the last texel
}

Rgba RasterPayload::edge_integral(std::uint32_t, const LeafSquare& sq, int side, double t0,
                                  double t1) const {
    if (!valid() || !(t1 > t0)) return {};
    const bool vertical = side == 0 || side == 1;  // left / right: along v
    const double o = vertical ? sq.y0 : sq.x0;
    const double a = std::clamp(local(t0, o, sq.size), 0.0, 1.0);
    const double b = std::clamp(local(t1, o, sq.size), 0.0, 1.0);
    // The edge texel column (row), whole across, times the interval along it: the table's
    // exact block sums with weight 1 across, so the integral over the texel strip divided by
    // the strip's width is the line integral.
    const int n_across = vertical ? m_sat.width() : m_sat.height();
    RasterAxis across;
    across.line[0] = (side == 1 || side == 3) ? n_across - 1 : 0;
    across.line[1] = across.line[0] + 1;
    across.weight[0] = 1.0;
    across.count = 1;
    across.length = 1.0;
    const Rgba strip = vertical ? m_sat.integrate_axes(across, m_sat.axis_v(a, b))
                                : m_sat.integrate_axes(m_sat.axis_u(a, b), across);
    return scaled(strip, double(n_across) * sq.size);
}

Rgba RasterPayload::edge_polygon(std::uint32_t index, const LeafSquare& sq, int side,
                                 const Vec2* pts, std::size_t n) const {
    if (!valid()) return {};
    return edge_polygon_in_band(*this, index, sq, side, pts, n, sq.size / double(m_sat.width()),
                                sq.size / double(m_sat.height()));
}

double RasterPayload::work(std::uint32_t) const {
    // A boundary round the whole leaf crosses every texel line twice.
    return 2.0 * (double(m_sat.width()) + double(m_sat.height())) + 4.0;
}

}  // namespace areal::detail
