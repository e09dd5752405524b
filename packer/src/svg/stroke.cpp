#include "stroke.hpp"

#include <cmath>

#include "svg_error.hpp"

namespace areal::packer::svg {

namespace {

constexpr double PI = 3.14159265358979323846;

Vec2 unit(Vec2 v) {
    const double l = length(v);
    return {v.x / l, v.y / l};
}
Vec2 left_normal(Vec2 d) { return {-d.y, d.x}; }

class Stroker {
  public:
    Stroker(const FlatPolyline& line, const StrokeGeometry& g, double tol, PointBudget& budget,
            std::uint32_t src_line)
        : m_pts(line.points),
          m_corner(line.corner),
          m_g(g),
          m_h(g.width / 2),
          m_tol(tol),
          m_budget(budget),
          m_line(src_line) {}

    void open(std::vector<std::vector<Vec2>>& rings);
    void closed(std::vector<std::vector<Vec2>>& rings);
    void zero_length(Vec2 direction, std::vector<std::vector<Vec2>>& rings);

  private:
    Vec2 dir(std::size_t seg) const { return unit(m_pts[(seg + 1) % m_pts.size()] - m_pts[seg]); }
    void add(Vec2 p) { m_out.push_back(p); }
    /// Points of the circle of radius h about c from angle a, turning by `delta`
    /// (first point excluded).
    void arc(Vec2 c, double a, double delta) {
        flatten_arc(c, {m_h, 0}, {0, m_h}, a, delta, m_tol, m_budget, m_line, m_out);
    }
    /// The join at vertex p between directions din and dout, on side s (+1 left, -1 right),
    /// from the incoming offset point to the outgoing one (swapped when `backward`).
    void join(Vec2 p, Vec2 din, Vec2 dout, bool corner, double side, bool backward);
    void cap(Vec2 p, Vec2 d);  // from p + h n(d) round the end to p - h n(d)

    const std::vector<Vec2>& m_pts;
    const std::vector<bool>& m_corner;
    const StrokeGeometry& m_g;
    double m_h, m_tol;
    PointBudget& m_budget;
    std::uint32_t m_line;
    std::vector<Vec2> m_out;
};

void Stroker::join(Vec2 p, Vec2 din, Vec2 dout, bool corner, double side, bool backward) {
    const Vec2 na = side * left_normal(din), nb = side * left_normal(dout);
    const Vec2 a = p + m_h * na, b = p + m_h * nb;
    const double turn = cross(din, dout), cosine = dot(din, dout);
    m_budget.take(3, m_line);
    // The left side is outer on a right turn (turn < 0) and on a reversal; the right side on
    // a left turn.
    const bool outer = side > 0 ? (turn < 0 || (turn == 0 && cosine < 0)) : turn > 0;
    if (!outer) {
        if (turn == 0 && cosine > 0) return add(backward ? a : b), void();  // straight on
        // (inner side: through the vertex itself, see stroke.hpp)
        add(backward ? b : a), add(p), add(backward ? a : b);
        return;
    }
    const LineJoin style = corner ? m_g.join : LineJoin::round;
    const Vec2 first = backward ? b : a, last = backward ? a : b;
    add(first);
    if (style == LineJoin::round) {
        const Vec2 f = backward ? nb : na, l = backward ? na : nb;
        double delta = std::atan2(cross(f, l), dot(f, l));
        if (delta > 0) delta -= 2 * PI;  // a reversal: the half disc beyond the vertex
        arc(p, std::atan2(f.y, f.x), delta);
        return;
    }
    if (style == LineJoin::miter) {
        // miter length / width = 1 / sin(theta / 2) = 1 / cos(turning / 2) (SVG 1.1 11.4)
        const double half_cos = std::sqrt(std::max(0.0, (1 + cosine) / 2));
        if (half_cos > 0 && 1 / half_cos <= m_g.miterlimit)
            add(p + (m_h / (1 + dot(na, nb))) * (na + nb));
    }
    add(last);
}

void Stroker::cap(Vec2 p, Vec2 d) {
    const Vec2 n = left_normal(d);
    m_budget.take(2, m_line);
    if (m_g.cap == LineCap::round) {
        add(p + m_h * n);
        arc(p, std::atan2(n.y, n.x), -PI);
        return;
    }
    add(p + m_h * n);
    if (m_g.cap == LineCap::square) {
        add(p + m_h * n + m_h * d);
        add(p - m_h * n + m_h * d);
    }
    add(p - m_h * n);
}

void Stroker::open(std::vector<std::vector<Vec2>>& rings) {
    const std::size_t n = m_pts.size();
    add(m_pts[0] + m_h * left_normal(dir(0)));
    for (std::size_t i = 1; i + 1 < n; ++i)
        join(m_pts[i], dir(i - 1), dir(i), m_corner[i], 1, false);
    cap(m_pts[n - 1], dir(n - 2));
    for (std::size_t i = n - 2; i >= 1; --i)
        join(m_pts[i], dir(i - 1), dir(i), m_corner[i], -1, true);
    cap(m_pts[0], {-dir(0).x, -dir(0).y});
    m_out.erase(m_out.begin());  // the start cap ends where the ring began
    rings.push_back(std::move(m_out));
    m_out.clear();
}

void Stroker::closed(std::vector<std::vector<Vec2>>& rings) {
    const std::size_t n = m_pts.size();
    for (std::size_t i = 0; i < n; ++i)
        join(m_pts[i], dir((i + n - 1) % n), dir(i), m_corner[i], 1, false);
    rings.push_back(std::move(m_out));
    m_out.clear();
    for (std::size_t k = n; k-- > 0;)
        join(m_pts[k], dir((k + n - 1) % n), dir(k), m_corner[k], -1, true);
    rings.push_back(std::move(m_out));
    m_out.clear();
}

void Stroker::zero_length(Vec2 d, std::vector<std::vector<Vec2>>& rings) {
    // SVG 1.1 11.4: a zero-length subpath with round or square caps paints a disc or a
    // square (aligned with the path direction, else the user x axis); butt paints nothing.
    const Vec2 p = m_pts[0];
    if (m_g.cap == LineCap::butt) return;
    if (m_g.cap == LineCap::round) {
        m_budget.take(1, m_line);
        add(p + Vec2{m_h, 0});
        arc(p, 0, -2 * PI);
        m_out.pop_back();
    } else {
        const Vec2 n = left_normal(d);
        m_budget.take(4, m_line);
        add(p + m_h * n - m_h * d), add(p + m_h * n + m_h * d);
        add(p - m_h * n + m_h * d), add(p - m_h * n - m_h * d);
    }
    rings.push_back(std::move(m_out));
    m_out.clear();
}

}  // namespace

void stroke_polyline(const FlatPolyline& line, const StrokeGeometry& g, double tol,
                     PointBudget& budget, std::uint32_t src_line,
                     std::vector<std::vector<Vec2>>& rings) {
    if (line.points.empty() || !(g.width > 0)) return;
    Stroker s(line, g, tol, budget, src_line);
    if (line.points.size() == 1) return s.zero_length(line.zero_length_direction, rings);
    if (line.closed) return s.closed(rings);
    s.open(rings);
}

}  // namespace areal::packer::svg
