// SVG endpoint arcs to centre form: SVG 1.1 appendix F.6.5 (conversion) and F.6.6
// (out-of-range radii). The arc stays exact (centre form) for the flattener.
#include <cmath>

#include "path.hpp"

namespace areal::packer::svg {

namespace {
constexpr double PI = 3.14159265358979323846;

double angle_between(Vec2 u, Vec2 v) { return std::atan2(cross(u, v), dot(u, v)); }
}  // namespace

ArcCentre endpoint_to_centre(Vec2 p1, Vec2 p2, double rx, double ry, double phi_deg, bool large_arc,
                             bool sweep) {
    ArcCentre a;
    rx = std::fabs(rx);
    ry = std::fabs(ry);
    if (rx == 0 || ry == 0) {
        a.degenerate_line = true;
        return a;
    }
    const double phi = std::fmod(phi_deg, 360.0) * PI / 180;
    const double c = std::cos(phi), s = std::sin(phi);
    // F.6.5.1: the midpoint difference in the ellipse's rotated frame.
    const double dx = (p1.x - p2.x) / 2, dy = (p1.y - p2.y) / 2;
    const double x1 = c * dx + s * dy, y1 = -s * dx + c * dy;
    // F.6.6.2: scale radii up when no ellipse of these radii reaches both ends.
    const double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
    if (lambda > 1) {
        const double k = std::sqrt(lambda);
        rx *= k;
        ry *= k;
    }
    // F.6.5.2: the centre in the rotated frame.
    const double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
    const double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
    double k = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0;
    if (large_arc == sweep) k = -k;
    const double cx1 = k * rx * y1 / ry, cy1 = -k * ry * x1 / rx;
    // F.6.5.3: back to user space.
    a.centre = {c * cx1 - s * cy1 + (p1.x + p2.x) / 2, s * cx1 + c * cy1 + (p1.y + p2.y) / 2};
    // F.6.5.5-6: start angle and sweep.
    const Vec2 u{(x1 - cx1) / rx, (y1 - cy1) / ry};
    const Vec2 v{(-x1 - cx1) / rx, (-y1 - cy1) / ry};
    a.theta1 = angle_between({1, 0}, u);
    double d = angle_between(u, v);
    if (!sweep && d > 0) d -= 2 * PI;
    if (sweep && d < 0) d += 2 * PI;
    a.dtheta = d;
    a.rx = rx;
    a.ry = ry;
    return a;
}

void PathBuilder::arc_to(double rx, double ry, double phi_deg, bool large_arc, bool sweep, Vec2 p) {
    const Vec2 p1 = m_current;
    // F.6.2: identical endpoints omit the arc entirely.
    if (p1.x == p.x && p1.y == p.y) return;
    const ArcCentre a = endpoint_to_centre(p1, p, rx, ry, phi_deg, large_arc, sweep);
    if (a.degenerate_line) {
        line_to(p);
        return;
    }
    const double phi = std::fmod(phi_deg, 360.0) * PI / 180;
    const double c = std::cos(phi), s = std::sin(phi);
    arc_centre(a.centre, {a.rx * c, a.rx * s}, {-a.ry * s, a.ry * c}, a.theta1, a.dtheta, p);
}

}  // namespace areal::packer::svg
