// Camera, corner-ray grid, primitives and their parametrisations against closed forms.
#include "primitives.hpp"
#include "tracer.hpp"
#include "transform.hpp"

#include <areal/view/camera.hpp>
#include <areal/view/footprint.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace areal::view {
namespace {

double angle_between(Vec3 a, Vec3 b) {
    return std::acos(std::clamp(dot(normalize(a), normalize(b)), -1.0, 1.0));
}

TEST(CornerGrid, EdgesSpanTheFieldOfView) {
    const Camera cam = Camera::look_at({1, 2, 3}, {0, 0, 0}, {0, 1, 0}, 60, 64, 48);
    // Top and bottom edge midpoints are vfov/2 off the axis; left/right atan(aspect tan(v/2)).
    const double half_v = 30 * PI / 180, half_h = std::atan(64.0 / 48.0 * std::tan(half_v));
    EXPECT_NEAR(angle_between(cam.corner_ray(32, 0).direction, cam.forward()), half_v, 1e-12);
    EXPECT_NEAR(angle_between(cam.corner_ray(32, 48).direction, cam.forward()), half_v, 1e-12);
    EXPECT_NEAR(angle_between(cam.corner_ray(0, 24).direction, cam.forward()), half_h, 1e-12);
    EXPECT_NEAR(angle_between(cam.corner_ray(64, 24).direction, cam.forward()), half_h, 1e-12);
    // The image's top is up and its left is left.
    EXPECT_GT(dot(cam.corner_ray(32, 0).direction, cam.up()), 0);
    EXPECT_LT(dot(cam.corner_ray(0, 24).direction, cam.right()), 0);
    // Unit directions, all from the eye.
    EXPECT_NEAR(length(cam.corner_ray(7, 9).direction), 1, 1e-15);
    EXPECT_EQ(cam.corner_ray(7, 9).origin.x, 1);
}

TEST(CornerGrid, CornersAreEvenlySpacedOnTheImagePlane) {
    // On the plane at distance 1 along forward, corner (i, j) lies at the linear position
    // (2i/W - 1) tan(h/2) right + (1 - 2j/H) tan(v/2) up: rays through pixel corners, not
    // through equal angles.
    const Camera cam = Camera::look_along({0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 90, 4, 2);
    for (int j = 0; j <= 2; ++j)
        for (int i = 0; i <= 4; ++i) {
            const Vec3 d = cam.corner_ray(i, j).direction;
            const Vec3 p = d * (1 / dot(d, cam.forward()));
            EXPECT_NEAR(dot(p, cam.right()), (2.0 * i / 4 - 1) * 2.0, 1e-12) << i << "," << j;
            EXPECT_NEAR(dot(p, cam.up()), (1 - 2.0 * j / 2) * 1.0, 1e-12) << i << "," << j;
        }
    const CornerIndex idx{4, 2};
    EXPECT_EQ(idx.count(), 15u);
    EXPECT_EQ(idx(4, 2), 14u);
}

TEST(CornerGrid, BadCamerasAreRejected) {
    EXPECT_THROW(Camera::look_at({0, 0, 0}, {0, 0, 0}, {0, 1, 0}, 45, 8, 8), std::invalid_argument);
    EXPECT_THROW(Camera::look_at({0, 0, 0}, {0, 1, 0}, {0, 1, 0}, 45, 8, 8), std::invalid_argument);
    EXPECT_THROW(Camera::look_at({0, 0, 1}, {0, 0, 0}, {0, 1, 0}, 180, 8, 8),
                 std::invalid_argument);
    EXPECT_THROW(Camera::look_at({0, 0, 1}, {0, 0, 0}, {0, 1, 0}, 45, 0, 8), std::invalid_argument);
}

TEST(Primitives, SphereAgainstClosedForm) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    int hits = 0;
    for (int n = 0; n < 2000; ++n) {
        const Ray r{{u(rng) * 3, u(rng) * 3, 4 + u(rng)}, {u(rng) * 0.5, u(rng) * 0.5, -1}};
        PrimitiveHit h;
        // Closed form: the distance from the centre to the ray's line decides.
        const Vec3 d = normalize(r.direction);
        const double b = dot(r.origin, d), c2 = dot(r.origin, r.origin) - b * b;
        const bool expect = c2 < 1;
        ASSERT_EQ(intersect_sphere(r, 0, INFINITY, &h), expect) << n;
        if (!expect) continue;
        ++hits;
        EXPECT_NEAR(length(h.point), 1, 1e-13);
        EXPECT_NEAR(h.t * length(r.direction), -b - std::sqrt(1 - c2), 1e-11);
        EXPECT_FALSE(h.back);
    }
    EXPECT_GT(hits, 100);
    PrimitiveHit h;
    ASSERT_TRUE(intersect_sphere({{0, 0, 0}, {0, 0, 1}}, 0, INFINITY, &h));  // from inside
    EXPECT_NEAR(h.t, 1, 1e-15);
    EXPECT_TRUE(h.back);
}

TEST(Primitives, CylinderPlaneQuadAgainstClosedForms) {
    PrimitiveHit h;
    ASSERT_TRUE(intersect_cylinder({{0, 0.5, 5}, {0, 0, -1}}, 0, INFINITY, &h));
    EXPECT_NEAR(h.t, 4, 1e-14);
    EXPECT_NEAR(h.point.z, 1, 1e-14);
    EXPECT_FALSE(h.back);
    // Above the top rim, going down through the open top: meets the inner wall, back side.
    ASSERT_TRUE(intersect_cylinder({{0, 3, 0}, {0.5, -1, 0}}, 0, INFINITY, &h));
    EXPECT_NEAR(h.point.x, 1, 1e-14);
    EXPECT_NEAR(h.point.y, 1, 1e-14);
    EXPECT_TRUE(h.back);
    EXPECT_FALSE(intersect_cylinder({{0, 2, 5}, {0, 0, -1}}, 0, INFINITY, &h));  // above it
    // Plane y = 0 and the unit quad on it.
    ASSERT_TRUE(intersect_plane({{0.25, 2, 0.5}, {0.1, -1, 0.2}}, 0, INFINITY, &h));
    EXPECT_NEAR(h.t, 2, 1e-15);
    EXPECT_NEAR(h.point.x, 0.45, 1e-15);
    EXPECT_NEAR(h.point.z, 0.9, 1e-15);
    EXPECT_EQ(h.point.y, 0);
    EXPECT_TRUE(intersect_quad({{0.25, 2, 0.5}, {0.1, -1, 0.2}}, 0, INFINITY, &h));
    EXPECT_FALSE(intersect_quad({{0.25, 2, 0.5}, {0.5, -1, 0.2}}, 0, INFINITY, &h));  // x = 1.25
    EXPECT_FALSE(intersect_plane({{0, 1, 0}, {1, 0, 0}}, 0, INFINITY, &h));           // parallel
    double t = 0, b1 = 0, b2 = 0;
    ASSERT_TRUE(intersect_triangle({{0.2, 0.3, 1}, {0, 0, -1}}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0,
                                   INFINITY, &t, &b1, &b2));
    EXPECT_NEAR(t, 1, 1e-15);
    EXPECT_NEAR(b1, 0.2, 1e-15);
    EXPECT_NEAR(b2, 0.3, 1e-15);
}

TEST(Mappings, AngularAndPlanarClosedForms) {
    double angle = 0;
    // Spherical: u = atan2(x, z) / 2pi + 1/2, v = acos(y) / pi.
    Point2 p = apply_mapping(Mapping::spherical, {0, 0, 1}, {}, &angle);
    EXPECT_NEAR(p.x, 0.5, 1e-15);
    EXPECT_NEAR(p.y, 0.5, 1e-15);
    p = apply_mapping(Mapping::spherical, {1, 0, 0}, {}, &angle);
    EXPECT_NEAR(p.x, 0.75, 1e-15);
    EXPECT_NEAR(angle, PI / 2, 1e-15);
    p = apply_mapping(Mapping::spherical, {0, 1, 0}, {}, &angle);
    EXPECT_NEAR(p.y, 0, 1e-15);
    p = apply_mapping(Mapping::spherical, {0, -std::sqrt(0.5), std::sqrt(0.5)}, {}, &angle);
    EXPECT_NEAR(p.y, 0.75, 1e-15);
    p = apply_mapping(Mapping::cylindrical, {-1, 0.25, 0}, {}, &angle);
    EXPECT_NEAR(p.x, 0.25, 1e-15);
    EXPECT_NEAR(p.y, 0.75, 1e-15);
    p = apply_mapping(Mapping::planar, {0.3, 7, 0.6}, {}, &angle);
    EXPECT_EQ(p.x, 0.3);
    EXPECT_EQ(p.y, 0.6);
    p = apply_mapping(Mapping::uv, {0.3, 7, 0.6}, {0.125, 0.5}, &angle);
    EXPECT_EQ(p.x, 0.125);
}

TEST(Transforms, ComposeInverseAndF2) {
    const Affine3 m = Affine3::compose({2, 3, 4}, {30, 45, 60}, {1, -2, 5});
    const Affine3 inv = m.inverse();
    const Vec3 p{0.3, -0.7, 1.9};
    const Vec3 q = inv.point(m.point(p));
    EXPECT_NEAR(q.x, p.x, 1e-14);
    EXPECT_NEAR(q.y, p.y, 1e-14);
    EXPECT_NEAR(q.z, p.z, 1e-14);
    // Rotation about y by 90 degrees takes +x to -z (right-handed).
    const Vec3 r = Affine3::compose({1, 1, 1}, {0, 90, 0}, {}).point({1, 0, 0});
    EXPECT_NEAR(r.z, -1, 1e-15);
    const Affine2 f = Affine2::compose(2, 3, 90, 0.5, 0.25);
    const Point2 a = f.apply({1, 1});  // scale to (2, 3), rotate 90: (-3, 2), offset
    EXPECT_NEAR(a.x, -2.5, 1e-15);
    EXPECT_NEAR(a.y, 2.25, 1e-15);
    EXPECT_NEAR(f.area_scale(), 6, 1e-15);
    EXPECT_THROW(Affine3::compose({0, 1, 1}, {}, {}).inverse(), std::invalid_argument);
}

TEST(Footprint, SeamUnwrapKeepsQuadsCompact) {
    Quad2 q{{{0.99, 0.5}, {0.01, 0.5}, {0.02, 0.6}, {0.98, 0.6}}};
    unwrap_u(q, 1.0);
    EXPECT_NEAR(q[1].x, 1.01, 1e-15);
    EXPECT_NEAR(q[2].x, 1.02, 1e-15);
    EXPECT_NEAR(q[3].x, 0.98, 1e-15);
    EXPECT_NEAR(std::fabs(signed_area(q)), 0.03 * 0.1, 1e-12);
}

TEST(Footprint, WindingFindsTheAxis) {
    // Four points around the pole, and four beside it (not around).
    EXPECT_EQ(std::abs(axis_winding({0.1, 1.7, 3.2, -1.6})), 1);
    EXPECT_EQ(axis_winding({0.1, 0.2, 0.3, 0.15}), 0);
    // Across the +-pi branch cut but not around the axis.
    EXPECT_EQ(axis_winding({3.1, -3.1, -3.0, 3.0}), 0);
}

TEST(Footprint, MeasuresAgainstClosedForms) {
    const QuadMeasure sq = measure({{{0, 0}, {2, 0}, {2, 2}, {0, 2}}});
    EXPECT_NEAR(sq.area, 4, 1e-15);
    EXPECT_NEAR(sq.width, 2, 1e-15);
    EXPECT_NEAR(sq.minor, 2, 1e-15);
    EXPECT_NEAR(sq.anisotropy, 1, 1e-15);
    const QuadMeasure thin = measure({{{0, 0}, {8, 0}, {8, 0.5}, {0, 0.5}}});
    EXPECT_NEAR(thin.minor, 0.5, 1e-15);
    EXPECT_NEAR(thin.major, 8, 1e-15);
    EXPECT_NEAR(thin.anisotropy, 16, 1e-13);
    FinestFootprint f;
    f.add(sq);
    f.add(thin);
    f.add(measure({{{0, 0}, {0, 0}, {0, 0}, {0, 0}}}));  // a point sample: ignored
    EXPECT_EQ(f.count(), 2u);
    EXPECT_NEAR(f.finest_minor(), 0.5, 1e-15);
}

}  // namespace
}  // namespace areal::view
