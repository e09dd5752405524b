// Affine maps: the object-to-world transform of a primitive (3D) and the article's F2 on
// the texture plane (2D).
#pragma once

#include <areal/view/footprint.hpp>
#include <areal/view/vec3.hpp>

namespace areal::view {

/// x' = L x + t, L row-major 3x3.
struct Affine3 {
    double l[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Vec3 t{};

    Vec3 point(Vec3 p) const { return linear(p) + t; }
    Vec3 linear(Vec3 v) const {
        return {l[0][0] * v.x + l[0][1] * v.y + l[0][2] * v.z,
                l[1][0] * v.x + l[1][1] * v.y + l[1][2] * v.z,
                l[2][0] * v.x + l[2][1] * v.y + l[2][2] * v.z};
    }
    Ray ray(const Ray& r) const { return {point(r.origin), linear(r.direction)}; }

    /// scale (per axis), then rotations about x, y, z (degrees, in that order), then translate.
    static Affine3 compose(Vec3 scale, Vec3 rotate_deg, Vec3 translate);
    /// The inverse; throws std::invalid_argument when singular.
    Affine3 inverse() const;
};

/// F2: p' = R(rotation) * diag(scale) * p + offset on the texture plane.
struct Affine2 {
    double a = 1, b = 0, c = 0, d = 1;  ///< [a b; c d]
    double ox = 0, oy = 0;

    Point2 apply(Point2 p) const { return {a * p.x + b * p.y + ox, c * p.x + d * p.y + oy}; }
    static Affine2 compose(double scale_u, double scale_v, double rotate_deg, double offset_u,
                           double offset_v);
    /// |det|: how F2 scales areas.
    double area_scale() const;
};

}  // namespace areal::view
