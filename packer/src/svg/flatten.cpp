#include "flatten.hpp"

#include <cmath>
#include <string>

#include "svg_error.hpp"

namespace areal::packer::svg {

void PointBudget::take(double count, std::uint32_t line) {
    if (!(count <= double(m_max - m_used)))
        throw SvgError(line, "the flattened geometry passes the limit of " + std::to_string(m_max) +
                                 " points (areal-pack pack --max-svg-points N raises it; "
                                 "ParseOptions::max_points): too many or too fine curves, or "
                                 "absurd sizes");
    m_used += std::uint64_t(count);
}

std::uint64_t flatten_steps(double max_second, double tol, PointBudget& budget,
                            std::uint32_t line) {
    if (!std::isfinite(max_second)) throw SvgOverflow(line, "curve coordinates overflow");
    const double n = std::ceil(std::sqrt(max_second / (8 * tol)));
    const double steps = std::max(1.0, n);
    budget.take(steps, line);
    return std::uint64_t(steps);
}

namespace {

double arc_second_bound(Vec2 u, Vec2 v) {
    // sigma_max of the 2x2 matrix with columns U and V.
    return Affine{u.x, u.y, v.x, v.y, 0, 0}.max_stretch();
}

void push(FlatPolyline& out, Vec2 p, bool corner, std::uint32_t line) {
    if (!finite(p)) throw SvgOverflow(line, "coordinates overflow to infinity after transforms");
    if (!out.points.empty() && out.points.back().x == p.x && out.points.back().y == p.y) {
        out.corner.back() = out.corner.back() || corner;
        return;
    }
    out.points.push_back(p);
    out.corner.push_back(corner);
}

}  // namespace

void flatten_arc(Vec2 c, Vec2 u, Vec2 v, double t0, double dt, double tol, PointBudget& budget,
                 std::uint32_t line, std::vector<Vec2>& out) {
    const double bound = arc_second_bound(u, v);
    if (!std::isfinite(bound) || !std::isfinite(dt) || !finite(c))
        throw SvgOverflow(line, "arc coordinates overflow");
    // Uniform steps in the angle t: dt / n per step, so n = |dt| sqrt(bound / (8 tol)).
    const double steps = std::max(1.0, std::ceil(std::fabs(dt) * std::sqrt(bound / (8 * tol))));
    budget.take(steps, line);
    const std::uint64_t count = std::uint64_t(steps);
    for (std::uint64_t i = 1; i <= count; ++i) {
        const double t = t0 + dt * double(i) / double(count);
        out.push_back(c + std::cos(t) * u + std::sin(t) * v);
    }
}

FlatPolyline flatten_subpath(const SubPath& s, const Affine& m, double tol, PointBudget& budget,
                             std::uint32_t line) {
    FlatPolyline out;
    out.closed = s.closed;
    budget.take(1, line);
    Vec2 cur = m.apply(s.start);
    push(out, cur, true, line);
    std::vector<Vec2> arc_points;
    for (const PathSegment& seg : s.segments) {
        switch (seg.kind) {
            case PathSegment::Kind::line:
                budget.take(1, line);
                cur = m.apply(seg.p[0]);
                break;
            case PathSegment::Kind::quad: {
                const Vec2 c = m.apply(seg.p[0]), e = m.apply(seg.p[1]);
                const double second = 2 * length(cur - 2.0 * c + e);
                const std::uint64_t n = flatten_steps(second, tol, budget, line);
                for (std::uint64_t i = 1; i < n; ++i) {
                    const double t = double(i) / double(n), w = 1 - t;
                    push(out, w * w * cur + 2 * w * t * c + t * t * e, false, line);
                }
                cur = e;
                break;
            }
            case PathSegment::Kind::cubic: {
                const Vec2 c1 = m.apply(seg.p[0]), c2 = m.apply(seg.p[1]), e = m.apply(seg.p[2]);
                const double second =
                    6 * std::max(length(cur - 2.0 * c1 + c2), length(c1 - 2.0 * c2 + e));
                const std::uint64_t n = flatten_steps(second, tol, budget, line);
                for (std::uint64_t i = 1; i < n; ++i) {
                    const double t = double(i) / double(n), w = 1 - t;
                    push(out,
                         w * w * w * cur + 3 * w * w * t * c1 + 3 * w * t * t * c2 + t * t * t * e,
                         false, line);
                }
                cur = e;
                break;
            }
            case PathSegment::Kind::arc: {
                arc_points.clear();
                flatten_arc(m.apply(seg.p[0]), m.apply_linear(seg.p[1]), m.apply_linear(seg.p[2]),
                            seg.theta0, seg.dtheta, tol, budget, line, arc_points);
                for (std::size_t i = 0; i + 1 < arc_points.size(); ++i)
                    push(out, arc_points[i], false, line);
                cur = m.apply(seg.arc_end);
                break;
            }
        }
        push(out, cur, true, line);
    }
    // A closed subpath whose last point repeats the first: the closing edge is implied.
    if (out.closed && out.points.size() > 1 && out.points.back().x == out.points.front().x &&
        out.points.back().y == out.points.front().y) {
        out.points.pop_back();
        out.corner.pop_back();
    }
    return out;
}

}  // namespace areal::packer::svg
