// Exact integral over an axis-aligned rectangle of the texture plane: the article's child
// fragments (Fig. 2d) are the products of the two axes' wrap pieces, each integrated by the
// content's tree walk and weighted by its multiplicity (eq. 3), then summed.
#include "rect_integral.hpp"

#include "wrap_axis.hpp"

namespace areal::detail {

Rgba integrate_plane_rect(const Content& content, double u0, double v0, double u1, double v1,
                          const SampleOptions& options, WalkCounters* counters) {
    const AxisPieces pu = wrap_axis(u0, u1, options.wrap_u, content.edge_width_u());
    const AxisPieces pv = wrap_axis(v0, v1, options.wrap_v, content.edge_width_v());
    Rgba sum;
    std::uint64_t visited = 0, fragments = 0;
    for (int j = 0; j < pv.count; ++j) {
        const AxisPiece& y = pv.piece[j];
        for (int i = 0; i < pu.count; ++i) {
            const AxisPiece& x = pu.piece[i];
            ++fragments;
            Rgba c;
            double weight = x.weight * y.weight;
            if (x.outside || y.outside) {
                // Wrap::border: the border colour over the piece's area.
                c = options.border;
                weight *= (x.hi - x.lo) * (y.hi - y.lo);
            } else if (x.lo == 0.0 && x.hi == 1.0 && y.lo == 0.0 && y.hi == 1.0) {
                c = content.total();  // whole tiles: the unit texture's integral, no walk
            } else {
                c = content.integrate_rect(UnitRect{x.lo, y.lo, x.hi, y.hi}, &visited);
            }
            sum.r += c.r * weight;
            sum.g += c.g * weight;
            sum.b += c.b * weight;
            sum.a += c.a * weight;
        }
    }
    if (counters != nullptr) {
        counters->nodes_visited += visited;
        counters->child_fragments += fragments;
    }
    return sum;
}

}  // namespace areal::detail
