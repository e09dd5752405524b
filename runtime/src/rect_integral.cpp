// Exact integral over an axis-aligned rectangle of the texture plane: the article's child
// fragments (Fig. 2d) are the products of the two axes' wrap pieces, each integrated by the
// content and weighted by its multiplicity (eq. 3), then summed. Whole tiles are one piece
// with a count, so the cost is at most 3 x 3 content queries whatever the rectangle's size.
#include "rect_integral.hpp"

#include "rgba_math.hpp"
#include "wrap_axis.hpp"

#include <type_traits>

namespace areal::detail {

namespace {

/// A raster root: every child fragment is a product of one u piece and one v piece, so each
/// axis piece is turned into texel blocks once (at most 3 + 3 instead of 9 + 9 times).
/// Table: RasterSat (RSAT) or RasterBlocked (RBLK), which split axes identically.
template <class Table>
Rgba integrate_raster(const Table& raster, const Content& content, const AxisPieces& pu,
                      const AxisPieces& pv, const SampleOptions& options, WalkCounters* counters) {
    RasterAxis au[3], av[3];
    double wu[3] = {0, 0, 0}, wv[3] = {0, 0, 0};
    // The exact form of a piece just left of or above a tile border (AxisPiece::shifted):
    // its tile coordinates are not doubles, its plane coordinates are.
    for (int i = 0; i < pu.count; ++i) {
        const AxisPiece& x = pu.piece[i];
        if (x.outside) continue;
        au[i] = x.shifted ? raster.axis_u(x.plane_lo, x.plane_hi, 1.0) : raster.axis_u(x.lo, x.hi);
        wu[i] = x.shifted ? 1.0 : x.weight;
    }
    for (int j = 0; j < pv.count; ++j) {
        const AxisPiece& y = pv.piece[j];
        if (y.outside) continue;
        av[j] = y.shifted ? raster.axis_v(y.plane_lo, y.plane_hi, 1.0) : raster.axis_v(y.lo, y.hi);
        wv[j] = y.shifted ? 1.0 : y.weight;
    }
    if constexpr (std::is_same_v<Table, RasterBlocked>) {
        // RBLK is bound by chains of dependent loads: start every product's first ones.
        for (int j = 0; j < pv.count; ++j)
            for (int i = 0; i < pu.count; ++i)
                if (!pu.piece[i].outside && !pv.piece[j].outside)
                    raster.prefetch_axes(au[i], av[j]);
    }
    Rgba sum;
    std::uint64_t visited = 0;
    for (int j = 0; j < pv.count; ++j) {
        const AxisPiece& y = pv.piece[j];
        for (int i = 0; i < pu.count; ++i) {
            const AxisPiece& x = pu.piece[i];
            Rgba c;
            double wx, wy;
            if (x.outside || y.outside) {
                // Wrap::border: the border colour over the piece's area.
                c = options.border;
                wx = x.weight * (x.hi - x.lo);
                wy = y.weight * (y.hi - y.lo);
            } else if (x.lo == 0.0 && x.hi == 1.0 && y.lo == 0.0 && y.hi == 1.0) {
                c = content.total();  // whole tiles: the unit texture's integral
                wx = x.weight;
                wy = y.weight;
            } else {
                c = raster.integrate_axes(au[i], av[j]);
                wx = wu[i];
                wy = wv[j];
                ++visited;
            }
            add_weighted(&sum, c, wx, wy);
        }
    }
    if (counters != nullptr) {
        counters->nodes_visited += visited;
        counters->child_fragments += std::uint64_t(pu.count) * std::uint64_t(pv.count);
    }
    return sum;
}

/// A child fragment in clamp's outside band of content that varies across the band (a
/// vector leaf): the edge's profile times the length outside (a corner: the corner's
/// colour times both lengths). Sets the weights that multiply the returned colour.
Rgba edge_piece(const Content& content, const AxisPiece& x, const AxisPiece& y, double* wx,
                double* wy, const WalkOptions& walk, WalkTally* tally) {
    if (x.edge >= 0) *wx = x.weight * (x.hi - x.lo);
    if (y.edge >= 0) *wy = y.weight * (y.hi - y.lo);
    if (x.edge >= 0 && y.edge >= 0) {
        ++tally->visited;
        return content.point(double(x.edge), double(y.edge));
    }
    return x.edge >= 0 ? content.edge_rect(x.edge, y.lo, y.hi, walk, tally)
                       : content.edge_rect(2 + y.edge, x.lo, x.hi, walk, tally);
}

}  // namespace

Rgba integrate_plane_rect(const Content& content, double u0, double v0, double u1, double v1,
                          const SampleOptions& options, WalkCounters* counters,
                          const WalkOptions& walk) {
    const AxisPieces pu = wrap_axis(u0, u1, options.wrap_u, content.edge_width_u());
    const AxisPieces pv = wrap_axis(v0, v1, options.wrap_v, content.edge_width_v());
    if (content.raster_root())
        return integrate_raster(content.raster(), content, pu, pv, options, counters);
    if (content.blocked_root())  // RBLK's hook (notes/H8.md)
        return integrate_raster(content.payloads().raster_blocked().table(), content, pu, pv,
                                options, counters);

    // Tree content: each child fragment walks the tree (Content::integrate_rect).
    Rgba sum;
    std::uint64_t visited = 0;
    double approx_area = 0;
    for (int j = 0; j < pv.count; ++j) {
        const AxisPiece& y = pv.piece[j];
        for (int i = 0; i < pu.count; ++i) {
            const AxisPiece& x = pu.piece[i];
            Rgba c;
            double wx = x.weight, wy = y.weight;
            WalkTally tally;
            if (x.outside || y.outside) {
                c = options.border;
                wx *= x.hi - x.lo;
                wy *= y.hi - y.lo;
            } else if (x.lo == 0.0 && x.hi == 1.0 && y.lo == 0.0 && y.hi == 1.0) {
                c = content.total();
            } else if ((x.edge >= 0 || y.edge >= 0) && !content.band_clamp()) {
                c = edge_piece(content, x, y, &wx, &wy, walk, &tally);
            } else {
                c = content.integrate_rect(UnitRect{x.lo, y.lo, x.hi, y.hi}, walk, &tally);
            }
            add_weighted(&sum, c, wx, wy);
            visited += tally.visited;
            // The piece's error area in the plane: it stands for wx * wy copies (an edge
            // piece's length across is in wx or wy, its tally a length along the side).
            if (tally.approx_area > 0) approx_area += tally.approx_area * wx * wy;
        }
    }
    if (counters != nullptr) {
        counters->nodes_visited += visited;
        counters->child_fragments += std::uint64_t(pu.count) * std::uint64_t(pv.count);
        counters->approx_area += approx_area;
    }
    return sum;
}

}  // namespace areal::detail
