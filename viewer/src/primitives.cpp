#include "primitives.hpp"

#include <cmath>

namespace areal::view {

namespace {

bool accept(double t, double t_min, double t_max) { return t > t_min && t < t_max; }

/// Roots of a t^2 + 2 b t + c = 0 in ascending order, computed without cancellation.
bool solve_quadratic(double a, double b, double c, double* t0, double* t1) {
    if (!(a > 0)) return false;
    const double disc = b * b - a * c;
    if (!(disc >= 0)) return false;
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    if (q == 0) {
        *t0 = *t1 = 0;
        return true;
    }
    double r0 = q / a, r1 = c / q;
    if (r0 > r1) std::swap(r0, r1);
    *t0 = r0, *t1 = r1;
    return true;
}

}  // namespace

bool intersect_plane(const Ray& r, double t_min, double t_max, PrimitiveHit* hit) {
    if (r.direction.y == 0) return false;
    const double t = -r.origin.y / r.direction.y;
    if (!accept(t, t_min, t_max)) return false;
    hit->t = t;
    hit->point = r.origin + r.direction * t;
    hit->point.y = 0;               // on the plane exactly, whatever the rounding
    hit->back = r.direction.y > 0;  // normal +y
    return true;
}

bool intersect_quad(const Ray& r, double t_min, double t_max, PrimitiveHit* hit) {
    PrimitiveHit h;
    if (!intersect_plane(r, t_min, t_max, &h)) return false;
    if (!(h.point.x >= 0 && h.point.x <= 1 && h.point.z >= 0 && h.point.z <= 1)) return false;
    *hit = h;
    return true;
}

bool intersect_sphere(const Ray& r, double t_min, double t_max, PrimitiveHit* hit) {
    double t0 = 0, t1 = 0;
    if (!solve_quadratic(dot(r.direction, r.direction), dot(r.origin, r.direction),
                         dot(r.origin, r.origin) - 1, &t0, &t1))
        return false;
    for (const double t : {t0, t1}) {
        if (!accept(t, t_min, t_max)) continue;
        hit->t = t;
        hit->point = r.origin + r.direction * t;
        hit->back = dot(hit->point, r.direction) > 0;
        return true;
    }
    return false;
}

bool intersect_cylinder(const Ray& r, double t_min, double t_max, PrimitiveHit* hit) {
    const Vec3 o = r.origin, d = r.direction;
    double t0 = 0, t1 = 0;
    if (!solve_quadratic(d.x * d.x + d.z * d.z, o.x * d.x + o.z * d.z, o.x * o.x + o.z * o.z - 1,
                         &t0, &t1))
        return false;
    for (const double t : {t0, t1}) {
        if (!accept(t, t_min, t_max)) continue;
        const Vec3 p = o + d * t;
        if (!(p.y >= 0 && p.y <= 1)) continue;
        hit->t = t;
        hit->point = p;
        hit->back = p.x * d.x + p.z * d.z > 0;
        return true;
    }
    return false;
}

bool intersect_analytic(PrimitiveKind kind, const Ray& r, double t_min, double t_max,
                        PrimitiveHit* hit) {
    switch (kind) {
        case PrimitiveKind::plane: return intersect_plane(r, t_min, t_max, hit);
        case PrimitiveKind::quad: return intersect_quad(r, t_min, t_max, hit);
        case PrimitiveKind::sphere: return intersect_sphere(r, t_min, t_max, hit);
        case PrimitiveKind::cylinder: return intersect_cylinder(r, t_min, t_max, hit);
        case PrimitiveKind::mesh: return false;
    }
    return false;
}

bool intersect_triangle(const Ray& r, Vec3 p0, Vec3 p1, Vec3 p2, double t_min, double t_max,
                        double* t, double* b1, double* b2) {
    const Vec3 e1 = p1 - p0, e2 = p2 - p0;
    const Vec3 pv = cross(r.direction, e2);
    const double det = dot(e1, pv);
    if (det == 0 || !std::isfinite(det)) return false;
    const double inv = 1.0 / det;
    const Vec3 tv = r.origin - p0;
    const double u = dot(tv, pv) * inv;
    if (u < 0 || u > 1) return false;
    const Vec3 qv = cross(tv, e1);
    const double v = dot(r.direction, qv) * inv;
    if (v < 0 || u + v > 1) return false;
    const double tt = dot(e2, qv) * inv;
    if (!accept(tt, t_min, t_max)) return false;
    *t = tt, *b1 = u, *b2 = v;
    return true;
}

void analytic_bounds(PrimitiveKind kind, Vec3* lo, Vec3* hi) {
    switch (kind) {
        case PrimitiveKind::quad: *lo = {0, 0, 0}, *hi = {1, 0, 1}; return;
        case PrimitiveKind::sphere: *lo = {-1, -1, -1}, *hi = {1, 1, 1}; return;
        case PrimitiveKind::cylinder: *lo = {-1, 0, -1}, *hi = {1, 1, 1}; return;
        default: *lo = {-1e30, -1e30, -1e30}, *hi = {1e30, 1e30, 1e30}; return;
    }
}

}  // namespace areal::view
