// Sutherland-Hodgman clipping of small polygons against axis-parallel lines.
#include "polygon_clip.hpp"

#include <algorithm>
#include <utility>

namespace areal::detail {

namespace {

/// The point where p-q crosses the line coordinate == value (x when !y_axis). Computed from
/// the endpoint with the smaller coordinate, so the two polygons on either side of a tile or
/// node border get the same point for the same side. The cut coordinate is set exactly.
Vec2 cut(Vec2 p, Vec2 q, bool y_axis, double value) {
    auto a = [&](const Vec2& w) { return y_axis ? w.y : w.x; };
    auto b = [&](const Vec2& w) { return y_axis ? w.x : w.y; };
    if (a(q) < a(p) || (a(q) == a(p) && b(q) < b(p))) std::swap(p, q);
    const double t = (value - a(p)) / (a(q) - a(p));
    double other = b(p) + t * (b(q) - b(p));
    other = std::clamp(other, std::min(b(p), b(q)), std::max(b(p), b(q)));
    return y_axis ? Vec2{other, value} : Vec2{value, other};
}

}  // namespace

void push(Poly* p, const Vec2& q) {
    if (p->n > 0 && p->v[p->n - 1].x == q.x && p->v[p->n - 1].y == q.y) return;
    if (p->n < POLYGON_CAPACITY) p->v[p->n++] = q;
    else p->overflow = true;
}

void close_poly(Poly* p) {
    while (p->n > 1 && p->v[p->n - 1].x == p->v[0].x && p->v[p->n - 1].y == p->v[0].y) --p->n;
}

void clip(const Poly& in, Poly* out, bool y_axis, double value, bool keep_above) {
    out->n = 0;
    out->overflow = in.overflow;
    auto inside = [&](const Vec2& w) {
        const double c = y_axis ? w.y : w.x;
        return keep_above ? c >= value : c <= value;
    };
    for (int i = 0; i < in.n; ++i) {
        const Vec2& p = in.v[i];
        const Vec2& q = in.v[(i + 1) % in.n];
        const bool pin = inside(p), qin = inside(q);
        if (pin) push(out, p);
        if (pin != qin) push(out, cut(p, q, y_axis, value));
    }
    close_poly(out);
}

void clip_band(const Poly& in, Poly* out, bool y_axis, double lo, double hi) {
    Poly tmp;
    clip(in, &tmp, y_axis, lo, true);
    clip(tmp, out, y_axis, hi, false);
}

double signed_area(const Vec2* v, int n) {
    if (n < 3) return 0;
    double s = 0;
    for (int i = 1; i + 1 < n; ++i)
        s += (v[i].x - v[0].x) * (v[i + 1].y - v[0].y) - (v[i + 1].x - v[0].x) * (v[i].y - v[0].y);
    return 0.5 * s;
}

/// Even-odd point test (the point is never on the boundary where it is used: it is the
/// centre of a tile that no side passes through).
bool inside_polygon(const Vec2* v, int n, double x, double y) {
    bool in = false;
    for (int i = 0, j = n - 1; i < n; j = i++) {
        const Vec2& a = v[i];
        const Vec2& b = v[j];
        if ((a.y > y) != (b.y > y)) {
            const double xc = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (x < xc) in = !in;
        }
    }
    return in;
}

bool fills_square(const Poly& p, double x0, double y0, double x1, double y1) {
    for (int i = 0; i < p.n; ++i) {
        const Vec2& a = p.v[i];
        const Vec2& b = p.v[(i + 1) % p.n];
        const bool vertical = a.x == b.x && (a.x == x0 || a.x == x1);
        const bool horizontal = a.y == b.y && (a.y == y0 || a.y == y1);
        if (!vertical && !horizontal) return false;
    }
    return true;
}

}  // namespace areal::detail
