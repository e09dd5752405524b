// Small polygons and Sutherland-Hodgman clipping against axis-parallel lines: how the exact
// mode cuts a region at tile borders and node squares.
#pragma once

#include <areal/areal.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace areal::detail {

/// Vertices a Poly holds. A triangle or quad clipped to a tile row, then to a tile, then to
/// nested node squares stays far below this: the result of clipping against nested
/// rectangles is the clip against the innermost one, which adds at most two vertices per
/// side crossing and four corners. Overflow is recorded (Poly::overflow), never silent.
inline constexpr int POLYGON_CAPACITY = 48;

struct Poly {
    /// Only v[0, n) is ever read. The array sits in an anonymous union so that it is not
    /// zeroed on construction (Vec2's members have initialisers): the tree walk builds four
    /// child regions per node and each clip three scratch polygons, and zeroing their 768
    /// bytes each was over half of a small vector quad's cost (the vector bench's medians
    /// fell 2.0-2.4x without it). Copies copy v[0, n) only.
    union {
        Vec2 v[POLYGON_CAPACITY];
    };
    int n = 0;
    bool overflow = false;  ///< a vertex did not fit: the polygon is wrong, report it

    Poly() {}  // NOLINT: v is left uninitialised on purpose (above)
    Poly(const Poly& o) : n(o.n), overflow(o.overflow) { std::copy(o.v, o.v + o.n, v); }
    Poly& operator=(const Poly& o) {
        if (this != &o) {
            n = o.n;
            overflow = o.overflow;
            std::copy(o.v, o.v + o.n, v);
        }
        return *this;
    }
};

// Inline: the exact mode clips per tile row, per boundary tile and per node square; the
// calls are its inner loop.
/// The point where p-q crosses the line coordinate == value (x when !y_axis). Computed from
/// the endpoint with the smaller coordinate, so the two polygons on either side of a tile or
/// node border get the same point for the same side. The cut coordinate is set exactly.
inline Vec2 cut(Vec2 p, Vec2 q, bool y_axis, double value) {
    auto a = [&](const Vec2& w) { return y_axis ? w.y : w.x; };
    auto b = [&](const Vec2& w) { return y_axis ? w.x : w.y; };
    if (a(q) < a(p) || (a(q) == a(p) && b(q) < b(p))) std::swap(p, q);
    const double t = (value - a(p)) / (a(q) - a(p));
    double other = b(p) + t * (b(q) - b(p));
    other = std::clamp(other, std::min(b(p), b(q)), std::max(b(p), b(q)));
    return y_axis ? Vec2{other, value} : Vec2{value, other};
}

/// Appends q unless it repeats the last vertex; sets overflow when full.
inline void push(Poly* p, const Vec2& q) {
    if (p->n > 0 && p->v[p->n - 1].x == q.x && p->v[p->n - 1].y == q.y) return;
    if (p->n < POLYGON_CAPACITY) p->v[p->n++] = q;
    else p->overflow = true;
}

/// Drops closing vertices that repeat the first.
inline void close_poly(Poly* p) {
    while (p->n > 1 && p->v[p->n - 1].x == p->v[0].x && p->v[p->n - 1].y == p->v[0].y) --p->n;
}

/// Keeps the part of `in` with coordinate >= value (keep_above) or <= value (x when
/// !y_axis). Points on the line are kept. The result of clipping a simple polygon may
/// contain zero-width bridges along the line; every integral here is a boundary integral,
/// for which they cancel.
inline void clip(const Poly& in, Poly* out, bool y_axis, double value, bool keep_above) {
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

/// Clip to lo <= coordinate <= hi.
inline void clip_band(const Poly& in, Poly* out, bool y_axis, double lo, double hi) {
    Poly tmp;
    clip(in, &tmp, y_axis, lo, true);
    clip(tmp, out, y_axis, hi, false);
}

/// Signed shoelace area, relative to the first vertex (precision for small, far polygons).
inline double signed_area(const Vec2* v, int n) {
    if (n < 3) return 0;
    double s = 0;
    for (int i = 1; i + 1 < n; ++i)
        s += (v[i].x - v[0].x) * (v[i + 1].y - v[0].y) - (v[i + 1].x - v[0].x) * (v[i].y - v[0].y);
    return 0.5 * s;
}

/// Even-odd point test (the point is never on the boundary where it is used: it is the
/// centre of a tile that no side passes through).
inline bool inside_polygon(const Vec2* v, int n, double x, double y) {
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

/// p (clipped to the square) is the whole square: every edge lies on the square's boundary
/// and p encloses it. A closed path along the boundary encloses the square once or not at
/// all; "not at all" is a sliver clipped out of a polygon that runs along one of the
/// square's lines (three collinear points on a node line: a rectangle given with its edge
/// midpoints, a quad with three collinear corners), whose area is zero. Comparing with half
/// the square's area tells the two apart whatever the rounding.
inline bool fills_square(const Poly& p, double x0, double y0, double x1, double y1) {
    for (int i = 0; i < p.n; ++i) {
        const Vec2& a = p.v[i];
        const Vec2& b = p.v[(i + 1) % p.n];
        const bool vertical = a.x == b.x && (a.x == x0 || a.x == x1);
        const bool horizontal = a.y == b.y && (a.y == y0 || a.y == y1);
        if (!vertical && !horizontal) return false;
    }
    return std::fabs(signed_area(p.v, p.n)) > 0.5 * (x1 - x0) * (y1 - y0);
}

}  // namespace areal::detail
