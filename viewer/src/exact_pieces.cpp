#include "exact_pieces.hpp"

#include <algorithm>
#include <cmath>

namespace areal::view {

namespace {

Vec2 midpoint(Vec2 a, Vec2 b) { return {(a.x + b.x) / 2, (a.y + b.y) / 2}; }

double distance(Vec2 a, Vec2 b) { return std::hypot(b.x - a.x, b.y - a.y); }

/// Adds the exact integrals of the pieces of q to *sum; false on the first refused piece.
Status add_pieces(const Texture& texture, const std::array<Vec2, 4>& q, const QuadOptions& exact,
                  int tree_depth, Rgba* sum, double* area) {
    if (exact_work(q, tree_depth) <= EXACT_PIECE_WORK) {
        QuadResult r;
        const Status s = texture.integrate_quad(q.data(), exact, &r);
        if (s != Status::ok) return s;
        sum->r += r.integral.r, sum->g += r.integral.g, sum->b += r.integral.b,
            sum->a += r.integral.a;
        *area += r.area;
        return Status::ok;
    }
    // Halve the longer pair of opposite sides: pieces stay convex and about as anisotropic
    // as a piece's work allows.
    std::array<Vec2, 4> a = q, b = q;
    if (distance(q[0], q[3]) + distance(q[1], q[2]) >=
        distance(q[0], q[1]) + distance(q[3], q[2])) {
        const Vec2 m03 = midpoint(q[0], q[3]), m12 = midpoint(q[1], q[2]);
        a[2] = m12, a[3] = m03;
        b[0] = m03, b[1] = m12;
    } else {
        const Vec2 m01 = midpoint(q[0], q[1]), m32 = midpoint(q[3], q[2]);
        a[1] = m01, a[2] = m32;
        b[0] = m01, b[3] = m32;
    }
    const Status s = add_pieces(texture, a, exact, tree_depth, sum, area);
    return s != Status::ok ? s : add_pieces(texture, b, exact, tree_depth, sum, area);
}

}  // namespace

double exact_work(const std::array<Vec2, 4>& c, int tree_depth) {
    double x0 = c[0].x, x1 = x0, y0 = c[0].y, y1 = y0;
    for (const Vec2& p : c)
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y),
        y1 = std::max(y1, p.y);
    return 2 * (x1 - x0 + y1 - y0) * std::ldexp(1.0, tree_depth);
}

bool convex_quad(const std::array<Vec2, 4>& c) {
    int positive = 0, negative = 0;
    for (std::size_t k = 0; k < 4; ++k) {
        const Vec2 a = c[k], b = c[(k + 1) % 4], d = c[(k + 2) % 4];
        const double turn = (b.x - a.x) * (d.y - b.y) - (b.y - a.y) * (d.x - b.x);
        positive += turn > 0, negative += turn < 0;
    }
    return (positive == 4) != (negative == 4);
}

Status exact_in_pieces(const Texture& texture, const std::array<Vec2, 4>& corners,
                       const QuadOptions& options, int tree_depth, QuadResult* out,
                       double max_work) {
    if (!convex_quad(corners) || !(exact_work(corners, tree_depth) <= max_work))
        return Status::unsupported;
    QuadOptions exact = options;
    exact.delta = 0;
    Rgba sum{};
    double area = 0;
    const Status s = add_pieces(texture, corners, exact, tree_depth, &sum, &area);
    if (s != Status::ok) return s;
    if (!(area > 0)) return Status::unsupported;
    QuadResult r;
    r.integral = sum;
    r.area = area;
    r.cover_area = area;
    r.color = {sum.r / area, sum.g / area, sum.b / area, sum.a / area};
    *out = r;
    return Status::ok;
}

}  // namespace areal::view
