// Closed-form ray intersections of the analytic primitives, in double precision and in the
// primitive's own frame (the object space of docs/VIEWER.md "Primitives"):
//   plane     y = 0 (infinite)
//   quad      y = 0, 0 <= x <= 1, 0 <= z <= 1
//   sphere    |p| = 1
//   cylinder  x^2 + z^2 = 1, 0 <= y <= 1 (open: no caps, seen from inside through the ends)
// and the ray-triangle intersection meshes are refined with. Each returns the smallest
// t in (t_min, t_max) or false.
#pragma once

#include "scene.hpp"

#include <areal/view/vec3.hpp>

namespace areal::view {

struct PrimitiveHit {
    double t = 0;
    Vec3 point;         ///< object space
    bool back = false;  ///< the ray meets the surface from its inner side (normal . d > 0)
};

bool intersect_plane(const Ray& r, double t_min, double t_max, PrimitiveHit* hit);
bool intersect_quad(const Ray& r, double t_min, double t_max, PrimitiveHit* hit);
bool intersect_sphere(const Ray& r, double t_min, double t_max, PrimitiveHit* hit);
bool intersect_cylinder(const Ray& r, double t_min, double t_max, PrimitiveHit* hit);
/// Dispatch for the analytic kinds (false for mesh).
bool intersect_analytic(PrimitiveKind kind, const Ray& r, double t_min, double t_max,
                        PrimitiveHit* hit);

/// Moller-Trumbore; barycentrics (b1, b2) of the hit (b0 = 1 - b1 - b2).
bool intersect_triangle(const Ray& r, Vec3 p0, Vec3 p1, Vec3 p2, double t_min, double t_max,
                        double* t, double* b1, double* b2);

/// Object-space bounding box of a bounded analytic primitive.
void analytic_bounds(PrimitiveKind kind, Vec3* lo, Vec3* hi);

}  // namespace areal::view
