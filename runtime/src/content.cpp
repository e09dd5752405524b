// The content's queries, each one walk (tree_walk.hpp).
#include "content.hpp"

#include <algorithm>
#include <cmath>

namespace areal::detail {

Content::Content(const format::TextureView& view)
    : m_nodes(view.nodes), m_node_count(view.node_count), m_payloads(view) {
    if (m_nodes == nullptr || m_node_count == 0) return;
    const RasterSat& sat = raster();
    m_raster_root = sat.valid() && m_nodes[0].first_child == 0 &&
                    format::payload_kind(m_nodes[0].payload) == format::PayloadKind::raster;
    if (m_raster_root) {
        m_edge_u = 1.0 / double(sat.width());
        m_edge_v = 1.0 / double(sat.height());
        // Texel-line crossings per texture width of boundary (RasterPayload::work spread
        // over the leaf's perimeter).
        m_work_u = double(sat.width());
        m_work_v = double(sat.height());
    } else {
        // Tree content: the finest squares are the smallest band with one colour across.
        m_edge_u = m_edge_v =
            std::ldexp(1.0, -int(std::min(view.max_node_level, format::MAX_TREE_DEPTH)));
        m_work_u = m_work_v = 1.0 / m_edge_u;  // node-line crossings at the finest level
    }
    if (const RasterBlocked& blocked = m_payloads.raster_blocked().table(); blocked.valid()) {
        // RBLK (SPEC.md 3.6): its leaves' finest band is a texel, as for RSAT.
        m_edge_u = 1.0 / double(blocked.width());
        m_edge_v = 1.0 / double(blocked.height());
        m_work_u = double(blocked.width());
        m_work_v = double(blocked.height());
        m_blocked_root = m_nodes[0].first_child == 0 && format::payload_kind(m_nodes[0].payload) ==
                                                            format::PayloadKind::raster_blocked;
    }
    m_band_clamp = view.vector_geometry.leaves == nullptr;
    // Without a constant band the width only marks clamp's outside tiles (the profile is
    // asked instead); it must stay below 1 for that, also for a one-leaf tree.
    if (!m_band_clamp) m_edge_u = m_edge_v = std::min(m_edge_u, 0.5);
    // Exact for a raster root (the table's total), the node means otherwise.
    m_total = integrate_rect(UnitRect{0, 0, 1, 1}, nullptr);
}

Rgba Content::integrate_rect_walk(const UnitRect& r, std::uint64_t* nodes_visited) const {
    const WalkOptions options;
    WalkTally tally;
    const Rgba sum = integrate_rect(r, options, &tally);
    if (nodes_visited != nullptr) *nodes_visited += tally.visited;
    return sum;
}

Rgba Content::integrate_rect(const UnitRect& r, const WalkOptions& options,
                             WalkTally* tally) const {
    if (m_nodes == nullptr || m_node_count == 0) return {};
    if (m_raster_root || m_blocked_root) {
        ++tally->visited;
        return m_payloads.leaf_rect(m_nodes[0], 0, LeafSquare{}, r);
    }
    RectRegion region;
    region.r = {std::max(r.u0, 0.0), std::max(r.v0, 0.0), std::min(r.u1, 1.0), std::min(r.v1, 1.0)};
    if (!(region.r.u1 > region.r.u0) || !(region.r.v1 > region.r.v0)) return {};
    return TreeWalk(m_nodes, m_node_count, m_payloads, options, tally).node(0, 0, {}, region);
}

Rgba Content::integrate_polygon(const Vec2* points, std::size_t count, const WalkOptions& options,
                                WalkTally* tally) const {
    if (m_nodes == nullptr || m_node_count == 0 || points == nullptr || count < 3) return {};
    const TreeWalk walk(m_nodes, m_node_count, m_payloads, options, tally);
    if (count <= std::size_t(POLYGON_CAPACITY)) {
        PolyRegion region;
        for (std::size_t i = 0; i < count; ++i) push(&region.p, points[i]);
        close_poly(&region.p);
        if (region.p.n < 3) return {};
        return walk.node(0, 0, {}, region);
    }
    // Longer polygons: a fan of triangles from the first vertex; signed integrals add (each
    // triangle's integral is for its enclosed region, so its orientation gives the sign).
    Rgba sum;
    double area = 0;
    for (std::size_t i = 1; i + 1 < count; ++i) {
        PolyRegion t;
        push(&t.p, points[0]);
        push(&t.p, points[i]);
        push(&t.p, points[i + 1]);
        close_poly(&t.p);
        if (t.p.n < 3) continue;
        const double a = signed_area(t.p.v, t.p.n);
        add_scaled(&sum, walk.node(0, 0, {}, t), a < 0 ? -1.0 : 1.0);
        area += a;
    }
    return area < 0 ? scaled(sum, -1.0) : sum;
}

Rgba Content::edge_rect(int side, double t0, double t1, const WalkOptions& options,
                        WalkTally* tally) const {
    if (m_nodes == nullptr || m_node_count == 0) return {};
    EdgeRegion region{side, std::max(t0, 0.0), std::min(t1, 1.0)};
    if (!(region.t1 > region.t0)) return {};
    return TreeWalk(m_nodes, m_node_count, m_payloads, options, tally).node(0, 0, {}, region);
}

Rgba Content::edge_polygon(int side, const Vec2* points, int count, const WalkOptions& options,
                           WalkTally* tally) const {
    if (m_nodes == nullptr || m_node_count == 0 || count < 3) return {};
    EdgeBandRegion region;
    region.side = side;
    for (int i = 0; i < count; ++i) push(&region.p, points[i]);
    close_poly(&region.p);
    if (region.p.n < 3) return {};
    if (region.p.overflow) tally->overflow = true;
    return TreeWalk(m_nodes, m_node_count, m_payloads, options, tally).node(0, 0, {}, region);
}

Rgba Content::point(double u, double v) const {
    if (m_nodes == nullptr || m_node_count == 0) return {};
    u = u > 0.0 ? std::min(u, 1.0) : 0.0;
    v = v > 0.0 ? std::min(v, 1.0) : 0.0;
    std::uint32_t index = 0;
    LeafSquare sq;
    for (std::uint32_t level = 0; level < format::MAX_TREE_DEPTH; ++level) {
        const format::Node& node = m_nodes[index];
        if (node.first_child == 0 || node.first_child + 3 >= m_node_count) break;
        sq.size *= 0.5;
        const std::uint32_t cx = u >= sq.x0 + sq.size ? 1u : 0u;
        const std::uint32_t cy = v >= sq.y0 + sq.size ? 1u : 0u;
        sq.x0 += cx ? sq.size : 0.0;
        sq.y0 += cy ? sq.size : 0.0;
        index = node.first_child + cy * 2 + cx;
    }
    return m_payloads.leaf_point(m_nodes[index], index, sq, u, v);
}

}  // namespace areal::detail
