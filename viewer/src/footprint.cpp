#include <areal/view/footprint.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace areal::view {

namespace {
constexpr double TWO_PI = 6.28318530717958647692;
}

double wrapped(double x, double period) { return x - period * std::round(x / period); }

void unwrap_u(Quad2& quad, double period) {
    const double u0 = quad[0].x;
    for (std::size_t k = 1; k < 4; ++k) quad[k].x = u0 + wrapped(quad[k].x - u0, period);
}

int axis_winding(const std::array<double, 4>& angles) {
    double total = 0;
    for (std::size_t k = 0; k < 4; ++k) total += wrapped(angles[(k + 1) % 4] - angles[k], TWO_PI);
    return int(std::lround(total / TWO_PI));
}

double signed_area(const Quad2& q) {
    double a2 = 0;
    for (std::size_t k = 0; k < 4; ++k) {
        const Point2& p = q[k];
        const Point2& r = q[(k + 1) % 4];
        a2 += p.x * r.y - r.x * p.y;
    }
    return a2 / 2;
}

QuadMeasure measure(const Quad2& q) {
    QuadMeasure m;
    m.area = std::fabs(signed_area(q));
    m.width = std::sqrt(m.area);
    const double ax = ((q[1].x - q[0].x) + (q[2].x - q[3].x)) / 2;
    const double ay = ((q[1].y - q[0].y) + (q[2].y - q[3].y)) / 2;
    const double bx = ((q[3].x - q[0].x) + (q[2].x - q[1].x)) / 2;
    const double by = ((q[3].y - q[0].y) + (q[2].y - q[1].y)) / 2;
    const double f2 = ax * ax + ay * ay + bx * bx + by * by;
    const double det = std::fabs(ax * by - ay * bx);
    const double disc = std::sqrt(std::max(0.0, f2 * f2 - 4 * det * det));
    m.major = std::sqrt((f2 + disc) / 2);
    // s1 s2 = det is better conditioned than (f2 - disc) / 2 when the quad is thin.
    m.minor = m.major > 0 ? det / m.major : 0;
    m.anisotropy = m.minor > 0 ? m.major / m.minor : std::numeric_limits<double>::infinity();
    return m;
}

void FinestFootprint::add(const QuadMeasure& m) {
    if (!(m.area > 0) || !std::isfinite(m.area)) return;
    if (m_count == 0) {
        m_min_minor = m.minor;
        m_min_width = m.width;
    } else {
        m_min_minor = std::min(m_min_minor, m.minor);
        m_min_width = std::min(m_min_width, m.width);
    }
    ++m_count;
}

void FinestFootprint::merge(const FinestFootprint& o) {
    if (o.m_count == 0) return;
    if (m_count == 0) {
        *this = o;
        return;
    }
    m_min_minor = std::min(m_min_minor, o.m_min_minor);
    m_min_width = std::min(m_min_width, o.m_min_width);
    m_count += o.m_count;
}

}  // namespace areal::view
