// Strokes to filled outlines, in user space (the pen is a circle of the stroke width there;
// the caller maps the outline to the texture plane afterwards, so a non-uniform scale or a
// skew turns it into the correct elliptical pen).
//
// Why the outline is right under the nonzero rule. Think of the stroke as a union of
// pieces: one quadrilateral per polyline segment, one wedge per join (the sector, miter
// kite or bevel triangle between the two offset points on the outer side, with its apex at
// the vertex) and one piece per cap, all oriented the same way. Summed as 1-chains, the
// edges shared by a segment's quad and its neighbours' wedges cancel, and what is left is
// exactly the ring we emit: the left offset line forward and the right one backward, the
// join geometry on the outer side of each turn and, on the inner side, a detour through the
// vertex itself. A ring's winding number is the sum of its pieces' winding numbers, each
// 1 inside its piece and 0 outside, so it is >= 1 exactly on the union: nonzero fills the
// stroke, however the path overlaps itself. (A closed subpath gives two rings, the left
// loop and the reversed right loop, for the same reason.)
//
// Tolerance: the stroke of the flattened centreline is the Minkowski sum of the polyline
// and the pen, which moves by at most the polyline's Hausdorff distance from the curve
// (Minkowski sums with a fixed set are 1-Lipschitz in that distance); joins inside a
// flattened curve are round, so this holds there; round joins and caps are flattened
// within the same tolerance. Total: <= 2 tol in user space, see svg_walker's use.
#pragma once

#include <cstdint>
#include <vector>

#include "flatten.hpp"
#include "geometry.hpp"
#include "style.hpp"

namespace areal::packer::svg {

struct StrokeGeometry {
    double width = 1;  ///< user units, > 0
    LineCap cap = LineCap::butt;
    LineJoin join = LineJoin::miter;
    double miterlimit = 4;
    std::vector<double> dashes;  ///< user units; empty: solid; even length, sum > 0
    double dash_offset = 0;
};

/// Splits a polyline into its dashes (open polylines), SVG 1.1 11.4. A dash of zero length
/// is one point whose direction is kept in `zero_length_direction`.
std::vector<FlatPolyline> dash_polyline(const FlatPolyline& line, const std::vector<double>& dashes,
                                        double offset, PointBudget& budget, std::uint32_t src_line);

/// Appends the outline rings of one stroked polyline (user space), all wound clockwise in
/// a y-up frame (negative shoelace area in user coordinates).
void stroke_polyline(const FlatPolyline& line, const StrokeGeometry& g, double tol,
                     PointBudget& budget, std::uint32_t src_line,
                     std::vector<std::vector<Vec2>>& rings);

}  // namespace areal::packer::svg
