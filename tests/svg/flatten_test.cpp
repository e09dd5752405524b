// Flattening against the exact curves, and arcs against their centre parameterisation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <areal/packer/svg.hpp>

#include "area_support.hpp"
#include "flatten.hpp"
#include "path.hpp"

namespace areal::packer::svg {
namespace {

constexpr double PI = 3.14159265358979323846;

double distance_to_polyline(Vec2 p, const std::vector<Vec2>& pts) {
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const Vec2 a = pts[i], b = pts[i + 1], ab = b - a;
        const double t = std::max(0.0, std::min(1.0, dot(p - a, ab) / dot(ab, ab)));
        best = std::min(best, length(p - (a + t * ab)));
    }
    return best;
}

Vec2 cubic_at(const Vec2* q, double t) {
    const double w = 1 - t;
    return w * w * w * q[0] + 3 * w * w * t * q[1] + 3 * w * t * t * q[2] + t * t * t * q[3];
}

TEST(SvgFlatten, CubicWithinToleranceOfTheExactCurve) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 6; ++trial) {
        const Vec2 q[4] = {{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
        for (double tol : {1e-2, 1e-3, 1e-4}) {
            SubPath s;
            s.start = q[0];
            PathSegment seg;
            seg.kind = PathSegment::Kind::cubic;
            seg.p[0] = q[1], seg.p[1] = q[2], seg.p[2] = q[3];
            s.segments.push_back(seg);
            PointBudget budget(1u << 20);
            const FlatPolyline f = flatten_subpath(s, Affine(), tol, budget, 1);
            // Hausdorff, both ways: dense curve samples to the polyline, and points along
            // each chord to the densely sampled curve.
            std::vector<Vec2> dense;
            for (int i = 0; i <= 4000; ++i) dense.push_back(cubic_at(q, i / 4000.0));
            double worst = 0;
            for (const Vec2& p : dense) worst = std::max(worst, distance_to_polyline(p, f.points));
            EXPECT_LE(worst, tol) << trial;
            double worst_back = 0;
            for (std::size_t i = 0; i + 1 < f.points.size(); ++i)
                for (int k = 1; k < 8; ++k) {
                    const Vec2 p = f.points[i] + (k / 8.0) * (f.points[i + 1] - f.points[i]);
                    worst_back = std::max(worst_back, distance_to_polyline(p, dense));
                }
            EXPECT_LE(worst_back, tol * 1.001 + 1e-6) << trial;
            // Not wastefully fine either: the bound is tight within a factor of a few.
            EXPECT_GT(worst, tol / 16) << trial;
        }
    }
}

TEST(SvgFlatten, ArcPointsLieOnTheEllipseAndChordsStayWithinTolerance) {
    // An ellipse arc under a skewing map: the map's image is again c + U cos t + V sin t.
    PathBuilder b;
    b.move_to({3, 0});
    b.arc_to(3, 1, 30, true, true, {-1, 2});
    const Path p = b.take();
    const Affine m{0.9, 0.3, 0.5, 1.2, 0.1, -0.2};
    const double tol = 1e-4;
    PointBudget budget(1u << 20);
    const FlatPolyline f = flatten_subpath(p.subpaths[0], m, tol, budget, 1);
    const PathSegment& seg = p.subpaths[0].segments[0];
    std::vector<Vec2> dense;
    for (int i = 0; i <= 20000; ++i) {
        const double t = seg.theta0 + seg.dtheta * i / 20000.0;
        dense.push_back(m.apply(seg.p[0] + std::cos(t) * seg.p[1] + std::sin(t) * seg.p[2]));
    }
    double worst = 0;
    for (const Vec2& q : dense) worst = std::max(worst, distance_to_polyline(q, f.points));
    EXPECT_LE(worst, tol);
    EXPECT_GT(worst, tol / 16);
    EXPECT_NEAR(f.points.back().x, m.apply({-1, 2}).x, 1e-15);
}

TEST(SvgArc, EndpointToCentreClosedForms) {
    // Unit circle through (1,0) and (0,1): small sweep-positive arc about the origin,
    // large sweep-positive about (1,1).
    ArcCentre a = endpoint_to_centre({1, 0}, {0, 1}, 1, 1, 0, false, true);
    EXPECT_NEAR(a.centre.x, 0, 1e-12);
    EXPECT_NEAR(a.centre.y, 0, 1e-12);
    EXPECT_NEAR(a.theta1, 0, 1e-12);
    EXPECT_NEAR(a.dtheta, PI / 2, 1e-12);
    a = endpoint_to_centre({1, 0}, {0, 1}, 1, 1, 0, true, true);
    EXPECT_NEAR(a.centre.x, 1, 1e-12);
    EXPECT_NEAR(a.centre.y, 1, 1e-12);
    EXPECT_NEAR(a.theta1, -PI / 2, 1e-12);
    EXPECT_NEAR(a.dtheta, 3 * PI / 2, 1e-12);
    a = endpoint_to_centre({1, 0}, {0, 1}, 1, 1, 0, false, false);
    EXPECT_NEAR(a.centre.x, 1, 1e-12);
    EXPECT_NEAR(a.dtheta, -PI / 2, 1e-12);
    // Radii too small (F.6.6): scaled up until the ends are a diameter apart.
    a = endpoint_to_centre({0, 0}, {10, 0}, 1, 1, 0, false, true);
    EXPECT_NEAR(a.rx, 5, 1e-12);
    EXPECT_NEAR(a.centre.x, 5, 1e-12);
    EXPECT_NEAR(std::fabs(a.dtheta), PI, 1e-12);
    EXPECT_TRUE(endpoint_to_centre({0, 0}, {1, 1}, 0, 3, 0, false, true).degenerate_line);
}

TEST(SvgArc, RandomArcsHitTheirEndpointsWithTheRequestedFlags) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-5, 5), r(0.5, 6), ang(-360, 360);
    for (int i = 0; i < 500; ++i) {
        const Vec2 p1{u(rng), u(rng)}, p2{u(rng), u(rng)};
        const double rx = r(rng), ry = r(rng), phi = ang(rng);
        const bool large = rng() & 1, sweep = rng() & 1;
        const ArcCentre a = endpoint_to_centre(p1, p2, rx, ry, phi, large, sweep);
        const double c = std::cos(phi * PI / 180), s = std::sin(phi * PI / 180);
        auto at = [&](double t) {
            return Vec2{a.centre.x + a.rx * std::cos(t) * c - a.ry * std::sin(t) * s,
                        a.centre.y + a.rx * std::cos(t) * s + a.ry * std::sin(t) * c};
        };
        EXPECT_LT(length(at(a.theta1) - p1), 1e-9);
        EXPECT_LT(length(at(a.theta1 + a.dtheta) - p2), 1e-9);
        EXPECT_EQ(a.dtheta > 0, sweep);
        const bool scaled = a.rx > rx * (1 + 1e-12);
        if (!scaled) {
            EXPECT_EQ(std::fabs(a.dtheta) > PI, large) << i;
        }
    }
}

TEST(SvgFlatten, CircleAreaWithinTheBound) {
    // A polygon inscribed within tol of a circle of radius R loses at most 2 pi R tol.
    ParseOptions o;
    o.flatten_tolerance = 1e-3;
    const VectorScene s = parse_string(
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 1 1'>"
        "<circle cx='0.5' cy='0.5' r='0.4'/></svg>",
        "c.svg", o);
    const double area = std::fabs(test::signed_area(s.shapes.at(0)));
    EXPECT_LE(area, PI * 0.16);
    EXPECT_GE(area, PI * 0.16 - 2 * PI * 0.4 * 1e-3);
    for (const ScenePoint& p : s.shapes[0].rings[0])
        EXPECT_NEAR(std::hypot(p.x - 0.5, p.y - 0.5), 0.4, 1e-12);
}

TEST(SvgFlatten, BudgetIsAClearError) {
    PointBudget b(10);
    b.take(6, 3);
    EXPECT_THROW(b.take(5, 3), std::runtime_error);
    PointBudget c(10);
    EXPECT_THROW(c.take(1e300, 1), std::runtime_error);
    EXPECT_THROW(c.take(std::nan(""), 1), std::runtime_error);
}

}  // namespace
}  // namespace areal::packer::svg
