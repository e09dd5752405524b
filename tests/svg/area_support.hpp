// Independent area measures for the SVG tests: the shoelace sum of rings, and a winding
// number point-in-polygon test for unions of overlapping rings under either fill rule.
#pragma once

#include <areal/packer/vector_scene.hpp>

#include <string>

namespace areal::packer::svg::test {

/// Signed shoelace area of one ring (positive: counter-clockwise in (u, v) coordinates
/// with the usual formula sum x_i y_{i+1} - x_{i+1} y_i).
double signed_area(const SceneRing& ring);
/// Sum of the rings' signed areas.
double signed_area(const SceneShape& shape);

/// Winding number of the rings round (x, y) (crossing-count rule, independent of the
/// front end's code).
int winding(const SceneShape& shape, double x, double y);
bool inside(const SceneShape& shape, double x, double y);

/// Area of the set the shape fills (its rule), by midpoint sampling of an n x n grid over
/// [x0, x1] x [y0, y1]: the error is about perimeter x cell size.
double filled_area(const SceneShape& shape, double x0, double y0, double x1, double y1, int n);

/// Area of the filled set by horizontal scanlines: on each of n lines the exact crossing
/// intervals where the shape's rule holds, integrated over y by the midpoint rule. The
/// covered length is piecewise linear in y for polygons, so only the scanline bins that
/// hold a vertex contribute error (O(vertices x bin^2)).
double scanline_area(const SceneShape& shape, double y0, double y1, int n);

/// The scene parsed from a file under tests/data/svg.
std::string data_path(const std::string& name);

}  // namespace areal::packer::svg::test
