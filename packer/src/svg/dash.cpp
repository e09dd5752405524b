// stroke-dasharray and stroke-dashoffset (SVG 1.1 11.4): the dashes are measured along the
// flattened centreline in user space. On a closed subpath a dash running through the start
// point continues round it (the first and last dashes are one).
#include <cmath>

#include "stroke.hpp"

namespace areal::packer::svg {

namespace {

class Dasher {
  public:
    Dasher(const std::vector<double>& dashes, double offset) : m_dashes(dashes) {
        double total = 0;
        for (double d : dashes) total += d;
        double o = std::fmod(offset, total);
        if (!std::isfinite(o)) o = 0;
        if (o < 0) o += total;
        // Walk the pattern to the offset.
        while (true) {
            if (o < m_dashes[m_index] || (o == 0)) break;
            o -= m_dashes[m_index];
            m_index = (m_index + 1) % m_dashes.size();
        }
        m_left = m_dashes[m_index] - o;
    }
    bool on() const { return m_index % 2 == 0; }
    double left() const { return m_left; }
    void consume(double d) { m_left -= d; }
    void next() {
        m_index = (m_index + 1) % m_dashes.size();
        m_left = m_dashes[m_index];
    }

  private:
    const std::vector<double>& m_dashes;
    std::size_t m_index = 0;
    double m_left = 0;
};

}  // namespace

std::vector<FlatPolyline> dash_polyline(const FlatPolyline& line, const std::vector<double>& dashes,
                                        double offset, PointBudget& budget,
                                        std::uint32_t src_line) {
    std::vector<FlatPolyline> out;
    const std::size_t n = line.points.size();
    if (n < 2) return out;
    Dasher dash(dashes, offset);
    const bool starts_on = dash.on();
    FlatPolyline current;
    auto begin_dash = [&](Vec2 p, Vec2 d, bool corner) {
        current = FlatPolyline();
        current.points.push_back(p);
        current.corner.push_back(corner);
        current.zero_length_direction = (1 / length(d)) * d;
        budget.take(1, src_line);
    };
    auto add_point = [&](Vec2 p, bool corner) {
        const Vec2 b = current.points.back();
        if (b.x == p.x && b.y == p.y) return;
        current.points.push_back(p);
        current.corner.push_back(corner);
        budget.take(1, src_line);
    };
    const std::size_t segments = line.closed ? n : n - 1;
    if (dash.on()) begin_dash(line.points[0], line.points[1] - line.points[0], true);
    for (std::size_t i = 0; i < segments; ++i) {
        const Vec2 a = line.points[i], b = line.points[(i + 1) % n];
        const double len = length(b - a);
        const Vec2 d{(b.x - a.x) / len, (b.y - a.y) / len};
        double at = 0;  // distance along this segment already walked
        while (len - at > dash.left()) {
            at += dash.left();
            const Vec2 p = a + at * d;
            if (dash.on()) {
                add_point(p, true);
                out.push_back(std::move(current));
            } else {
                begin_dash(p, d, true);
            }
            dash.next();
        }
        dash.consume(len - at);
        if (dash.on()) add_point(b, line.corner[(i + 1) % n]);
    }
    if (dash.on()) {
        // The last dash reaches the end. On a closed path that began inside a dash, it
        // joins the first dash through the start vertex.
        if (line.closed && starts_on && !out.empty()) {
            FlatPolyline& first = out.front();
            for (std::size_t k = 1; k < first.points.size(); ++k)
                add_point(first.points[k], first.corner[k]);
            first = std::move(current);
        } else {
            out.push_back(std::move(current));
        }
    }
    return out;
}

}  // namespace areal::packer::svg
