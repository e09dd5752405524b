// Footprint quads from corner hits: seam unwrapping, the pole (axis) test, and the measures
// of a quad (area, width, anisotropy) the viewer uses to report the finest footprint a view
// produces. Standard library only, shared with the benchmarks.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace areal::view {

/// A texture-plane point (u right, v down), in the same convention as areal::Vec2 but
/// without depending on the runtime's header.
struct Point2 {
    double x = 0, y = 0;
};

using Quad2 = std::array<Point2, 4>;

/// x - period * round(x / period): the representative of x nearest 0.
double wrapped(double x, double period);

/// Unwraps the periodic coordinate (u, period `period`) of the four corners so that each is
/// the representative nearest the first corner's: the quad stays compact across a seam and is
/// never integrated the long way round.
void unwrap_u(Quad2& quad, double period);

/// Winding number of the four angles (radians, any branch) taken around the loop 0-1-2-3-0,
/// each step the shorter way: +-1 when the loop encircles the mapping's axis (a pole of a
/// spherical mapping, the axis of a cylindrical one), 0 otherwise.
int axis_winding(const std::array<double, 4>& angles);

/// Signed area of the quad (shoelace; positive when the corners run counter-clockwise in a
/// y-up frame).
double signed_area(const Quad2& quad);

/// Measures of one footprint, in texture-plane units.
struct QuadMeasure {
    double area = 0;        ///< |signed area|
    double width = 0;       ///< sqrt(area): the side of the square of the same area
    double minor = 0;       ///< the smaller singular value of the pixel Jacobian
    double major = 0;       ///< the larger one
    double anisotropy = 0;  ///< major / minor (inf when degenerate)
};

/// Area, width and the singular values of the Jacobian [dP/dx dP/dy] estimated from the
/// averaged opposite edges (s1^2 + s2^2 = |J|_F^2, s1 s2 = |det J|).
QuadMeasure measure(const Quad2& quad);

/// Collects footprint widths per texture to report the finest one a view needs.
class FinestFootprint {
  public:
    void add(const QuadMeasure& m);
    void merge(const FinestFootprint& other);
    std::size_t count() const { return m_count; }
    /// The smallest minor singular value seen: the finest detail the view can resolve along
    /// any direction, in unit-texture units (0 when nothing was added).
    double finest_minor() const { return m_count ? m_min_minor : 0; }
    double finest_width() const { return m_count ? m_min_width : 0; }

  private:
    std::size_t m_count = 0;
    double m_min_minor = 0, m_min_width = 0;
};

}  // namespace areal::view
