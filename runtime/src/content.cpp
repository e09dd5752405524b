// The one tree walk over the unit texture's content, for every leaf kind (see content.hpp).
#include "content.hpp"

#include <algorithm>
#include <cmath>

namespace areal::detail {

namespace {

Rgba scaled(const Rgba& c, double s) { return {c.r * s, c.g * s, c.b * s, c.a * s}; }

void accumulate(Rgba* sum, const Rgba& c) {
    sum->r += c.r;
    sum->g += c.g;
    sum->b += c.b;
    sum->a += c.a;
}

/// A node on the walk's stack: its index and its classification square (SPEC.md 1.3).
struct Square {
    std::uint32_t node;
    std::uint32_t level;
    double x0, y0, side;
};

/// Depth-first, at most 3 siblings wait per level above the current node (the fourth is
/// being visited), and levels are <= 48: 4 * 49 entries always suffice.
constexpr int STACK_SIZE = 4 * (int(format::MAX_TREE_DEPTH) + 1);

}  // namespace

Rgba node_mean(const format::Node& node) {
    return {double(node.mean[0]), double(node.mean[1]), double(node.mean[2]), double(node.mean[3])};
}

Content::Content(const format::TextureView& view)
    : m_nodes(view.nodes), m_node_count(view.node_count), m_raster(view.raster, view.raster_table) {
    if (m_raster.valid()) {
        m_edge_u = 1.0 / double(m_raster.width());
        m_edge_v = 1.0 / double(m_raster.height());
    } else {
        // Tree content: the finest squares are the smallest band with one colour across.
        m_edge_u = m_edge_v =
            std::ldexp(1.0, -int(std::min(view.max_node_level, format::MAX_TREE_DEPTH)));
    }
    m_raster_root = m_raster.valid() && m_nodes != nullptr && m_node_count >= 1 &&
                    m_nodes[0].first_child == 0 &&
                    format::payload_kind(m_nodes[0].payload) == format::PayloadKind::raster;
    // Exact for a raster root (the table's total), the float means otherwise.
    std::uint64_t visited = 0;
    m_total = integrate_rect(UnitRect{0, 0, 1, 1}, &visited);
}

Rgba Content::integrate_rect(const UnitRect& r, std::uint64_t* nodes_visited) const {
    Rgba sum;
    if (m_nodes == nullptr || m_node_count == 0) return sum;
    const double u0 = std::max(r.u0, 0.0), v0 = std::max(r.v0, 0.0);
    const double u1 = std::min(r.u1, 1.0), v1 = std::min(r.v1, 1.0);
    if (!(u1 > u0) || !(v1 > v0)) return sum;

    Square stack[STACK_SIZE];
    int top = 0;
    stack[top++] = {0, 0, 0.0, 0.0, 1.0};
    std::uint64_t visited = 0;
    while (top > 0) {
        const Square sq = stack[--top];
        ++visited;
        const format::Node& node = m_nodes[sq.node];
        const double x1 = sq.x0 + sq.side, y1 = sq.y0 + sq.side;
        // Overlap of the query with the node's square.
        const double ou0 = std::max(u0, sq.x0), ou1 = std::min(u1, x1);
        const double ov0 = std::max(v0, sq.y0), ov1 = std::min(v1, y1);
        if (!(ou1 > ou0) || !(ov1 > ov0)) continue;
        const format::PayloadKind kind = format::payload_kind(node.payload);
        if (node.first_child == 0) {
            if (kind == format::PayloadKind::raster && m_raster.valid()) {
                // The payload integrates any sub-rectangle exactly (SPEC.md 3.3). A raster
                // payload always covers the whole unit texture (it is the root, SPEC.md 3.2).
                accumulate(&sum, m_raster.integrate(UnitRect{ou0, ov0, ou1, ov1}));
            } else {
                // Uniform leaf: its mean is its colour, eq. (3) is mean * area. (A vector
                // payload cannot reach here: a v1.0 reader rejects it.)
                accumulate(&sum, scaled(node_mean(node), (ou1 - ou0) * (ov1 - ov0)));
            }
            continue;
        }
        if (ou0 == sq.x0 && ou1 == x1 && ov0 == sq.y0 && ov1 == y1) {
            // Covered internal node: its mean times its area, no descent.
            accumulate(&sum, scaled(node_mean(node), sq.side * sq.side));
            continue;
        }
        // The reader guarantees first_child + 3 < node_count and levels <= 48; recheck the
        // stack bound anyway so a logic slip cannot write past it.
        if (sq.node >= m_node_count || node.first_child + 3 >= m_node_count || top + 4 > STACK_SIZE)
            continue;
        const double half = sq.side * 0.5;
        for (std::uint32_t c = 0; c < 4; ++c) {
            const double cx = sq.x0 + ((c & 1u) ? half : 0.0);
            const double cy = sq.y0 + ((c & 2u) ? half : 0.0);
            if (cx >= u1 || cx + half <= u0 || cy >= v1 || cy + half <= v0) continue;
            stack[top++] = {node.first_child + c, sq.level + 1, cx, cy, half};
        }
    }
    if (nodes_visited != nullptr) *nodes_visited += visited;
    return sum;
}

Rgba Content::point(double u, double v) const {
    if (m_nodes == nullptr || m_node_count == 0) return {};
    u = u > 0.0 ? std::min(u, 1.0) : 0.0;
    v = v > 0.0 ? std::min(v, 1.0) : 0.0;
    std::uint32_t index = 0;
    double x0 = 0, y0 = 0, side = 1;
    for (std::uint32_t level = 0; level <= format::MAX_TREE_DEPTH; ++level) {
        const format::Node& node = m_nodes[index];
        if (node.first_child == 0 || node.first_child + 3 >= m_node_count) {
            if (format::payload_kind(node.payload) == format::PayloadKind::raster &&
                m_raster.valid()) {
                const int i = int(std::floor(u * double(m_raster.width())));
                const int j = int(std::floor(v * double(m_raster.height())));
                return m_raster.texel(i, j);  // clamps u == 1 into the last texel
            }
            return node_mean(node);
        }
        side *= 0.5;
        const std::uint32_t cx = u >= x0 + side ? 1u : 0u;
        const std::uint32_t cy = v >= y0 + side ? 1u : 0u;
        x0 += cx ? side : 0.0;
        y0 += cy ? side : 0.0;
        index = node.first_child + cy * 2 + cx;
    }
    return node_mean(m_nodes[index]);
}

}  // namespace areal::detail
