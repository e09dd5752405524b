// Small polygons and Sutherland-Hodgman clipping against axis-parallel lines: how the exact
// mode cuts a region at tile borders and node squares.
#pragma once

#include <areal/areal.hpp>

namespace areal::detail {

/// Vertices a Poly holds. A triangle or quad clipped to a tile row, then to a tile, then to
/// nested node squares stays far below this: the result of clipping against nested
/// rectangles is the clip against the innermost one, which adds at most two vertices per
/// side crossing and four corners. Overflow is recorded (Poly::overflow), never silent.
inline constexpr int POLYGON_CAPACITY = 48;

struct Poly {
    Vec2 v[POLYGON_CAPACITY];
    int n = 0;
    bool overflow = false;  ///< a vertex did not fit: the polygon is wrong, report it
};

/// Appends q unless it repeats the last vertex; sets overflow when full.
void push(Poly* p, const Vec2& q);

/// Drops closing vertices that repeat the first.
void close_poly(Poly* p);

/// Keeps the part of `in` with coordinate >= value (keep_above) or <= value (x when
/// !y_axis). Points on the line are kept. The result of clipping a simple polygon may
/// contain zero-width bridges along the line; every integral here is a boundary integral,
/// for which they cancel.
void clip(const Poly& in, Poly* out, bool y_axis, double value, bool keep_above);

/// Clip to lo <= coordinate <= hi.
void clip_band(const Poly& in, Poly* out, bool y_axis, double lo, double hi);

/// Signed shoelace area, relative to the first vertex (precision for small, far polygons).
double signed_area(const Vec2* v, int n);

/// Even-odd point test (for points never on the boundary: a tile centre no side crosses).
bool inside_polygon(const Vec2* v, int n, double x, double y);

/// Every edge of p lies on the boundary of the square: p is the whole square (or nothing).
bool fills_square(const Poly& p, double x0, double y0, double x1, double y1);

}  // namespace areal::detail
