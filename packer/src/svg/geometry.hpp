// Points and affine maps of the SVG front end (user space and the texture plane).
#pragma once

#include <algorithm>
#include <cmath>

namespace areal::packer::svg {

struct Vec2 {
    double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double length(Vec2 a) { return std::hypot(a.x, a.y); }
inline bool finite(Vec2 a) { return std::isfinite(a.x) && std::isfinite(a.y); }

/// x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine {
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

    Vec2 apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
    Vec2 apply_linear(Vec2 v) const { return {a * v.x + c * v.y, b * v.x + d * v.y}; }
    double det() const { return a * d - b * c; }
    /// The largest singular value of the linear part: the most any length is stretched.
    double max_stretch() const {
        // Scaled by the largest entry first, so that squares of 1e200 do not overflow.
        const double s =
            std::max(std::max(std::fabs(a), std::fabs(b)), std::max(std::fabs(c), std::fabs(d)));
        if (!(s > 0) || !std::isfinite(s)) return s;
        const double ka = a / s, kb = b / s, kc = c / s, kd = d / s;
        const double p = ka * ka + kb * kb + kc * kc + kd * kd;
        const double q = ka * kd - kb * kc;
        const double disc = std::sqrt(std::max(0.0, p * p - 4 * q * q));
        return s * std::sqrt(std::max(0.0, (p + disc) / 2));
    }
    bool invertible() const { return std::isfinite(det()) && det() != 0; }
    Affine inverse() const {
        const double k = 1 / det();
        Affine r;
        r.a = d * k;
        r.b = -b * k;
        r.c = -c * k;
        r.d = a * k;
        r.e = -(r.a * e + r.c * f);
        r.f = -(r.b * e + r.d * f);
        return r;
    }
    static Affine translate(double tx, double ty) { return {1, 0, 0, 1, tx, ty}; }
    static Affine scale(double sx, double sy) { return {sx, 0, 0, sy, 0, 0}; }
};

/// (l * r).apply(p) == l.apply(r.apply(p)): `r` acts first.
inline Affine operator*(const Affine& l, const Affine& r) {
    return {l.a * r.a + l.c * r.b, l.b * r.a + l.d * r.b,       l.a * r.c + l.c * r.d,
            l.b * r.c + l.d * r.d, l.a * r.e + l.c * r.f + l.e, l.b * r.e + l.d * r.f + l.f};
}

}  // namespace areal::packer::svg
