// A path in user space before flattening: subpaths of lines, quadratic and cubic Beziers and
// elliptical arcs in centre form (arcs are kept exact, not approximated by cubics, so the
// flattening bound of flatten.hpp covers them too). Every shape element becomes one.
#pragma once

#include <vector>

#include "geometry.hpp"

namespace areal::packer::svg {

struct PathSegment {
    enum class Kind { line, quad, cubic, arc } kind = Kind::line;
    /// line: p[0] = end. quad: p[0] control, p[1] end. cubic: p[0], p[1] controls, p[2] end.
    /// arc: p[0] = centre, p[1] = U, p[2] = V, the point at angle t being
    /// centre + U cos t + V sin t, for t from theta0 to theta0 + dtheta; `end` is the exact
    /// endpoint as written (the formula reproduces it only to rounding).
    Vec2 p[3];
    double theta0 = 0, dtheta = 0;
    Vec2 end_point() const {
        switch (kind) {
            case Kind::line: return p[0];
            case Kind::quad: return p[1];
            case Kind::cubic: return p[2];
            case Kind::arc: return arc_end;
        }
        return p[0];
    }
    Vec2 arc_end;
};

struct SubPath {
    Vec2 start;
    std::vector<PathSegment> segments;
    bool closed = false;
};

struct Path {
    std::vector<SubPath> subpaths;
    std::size_t segment_count() const {
        std::size_t n = 0;
        for (const SubPath& s : subpaths) n += s.segments.size();
        return n;
    }
};

/// Builds a Path segment by segment (the path data parser and the shape elements use it).
class PathBuilder {
  public:
    void move_to(Vec2 p);
    void line_to(Vec2 p);
    void quad_to(Vec2 c, Vec2 p);
    void cubic_to(Vec2 c1, Vec2 c2, Vec2 p);
    /// An SVG endpoint arc from the current point (SVG 1.1 F.6.5, with the out-of-range
    /// radii corrections of F.6.6: a zero radius is a line, too-small radii are scaled up).
    void arc_to(double rx, double ry, double x_axis_rotation_deg, bool large_arc, bool sweep,
                Vec2 p);
    /// A centre-form arc (circles, ellipses, rounded corners) starting at the current point.
    void arc_centre(Vec2 centre, Vec2 u, Vec2 v, double theta0, double dtheta, Vec2 end);
    void close();
    Vec2 current() const { return m_current; }
    bool has_current() const { return m_has_current; }
    Path take() { return std::move(m_path); }
    std::size_t segments() const { return m_segments; }

  private:
    void ensure_subpath();
    Path m_path;
    Vec2 m_current, m_start;
    bool m_has_current = false;
    bool m_open_subpath = false;
    std::size_t m_segments = 0;
};

/// The centre parameterisation of an SVG endpoint arc (SVG 1.1 F.6.5), exposed for tests.
struct ArcCentre {
    Vec2 centre;
    double rx = 0, ry = 0;          ///< after the F.6.6 scale-up
    double theta1 = 0, dtheta = 0;  ///< radians, in the ellipse's own frame
    bool degenerate_line = false;   ///< rx or ry zero: a straight line (F.6.6)
};
ArcCentre endpoint_to_centre(Vec2 p1, Vec2 p2, double rx, double ry, double phi_deg, bool large_arc,
                             bool sweep);

}  // namespace areal::packer::svg
