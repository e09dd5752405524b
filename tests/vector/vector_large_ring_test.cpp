// The "1e6-point polyline" hard case. Expected behaviour, written down:
// - A polyline of up to ParseOptions::max_points (2^21) flattened points is accepted; more is
//   the parser's clear "limit of N points" error (tests/svg/hostile_test.cpp).
// - Accepted geometry packs exactly, in time and memory linear in the points: measured
//   ~10 us of CPU and ~1.2 KB of peak memory per point (a 10^6-point ring: 10.3 s CPU,
//   1.21 GB; a 2^16-point ring: ~0.7 s), the exact arrangement's sweep being ~85 % of it.
// A million points is too slow for every test run on two cores, so this test packs the same
// kind of ring (one simple, wavy polygon whose vertices are all distinct, read from SVG
// text through the default limits) at 2^16 points, and checks the packed texture against
// references that share nothing with the packer: the shoelace area of the vertices written
// to the SVG (long double) and, for rectangles, Sutherland-Hodgman clipping of those
// vertices in long double.
#include <areal/packer/svg.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "long_double_polygon.hpp"
#include "vector_test_util.hpp"

namespace areal::vtest {
namespace {

using ld::clip;
using ld::P;
using ld::shoelace;

/// Area of a simple polygon inside [u0,u1] x [v0,v1] (clipping a simple polygon to a convex
/// box leaves a polygon, possibly with zero-width bridges along the box, of the right area).
long double clipped_area(std::vector<P> poly, long double u0, long double v0, long double u1,
                         long double v1) {
    poly = clip(poly, [&](const P& p) { return p.x - u0; });
    poly = clip(poly, [&](const P& p) { return u1 - p.x; });
    poly = clip(poly, [&](const P& p) { return p.y - v0; });
    poly = clip(poly, [&](const P& p) { return v1 - p.y; });
    return poly.size() < 3 ? 0 : shoelace(poly);
}

TEST(VectorLargeRing, TwoToTheSixteenPointPolylinePacksExactly) {
    constexpr int N = 1 << 16;
    // Vertices on a 1024-unit viewBox: the user -> texture map is a scale by 2^-10, exact,
    // and %.17g text reads back to the same doubles, so the scene's ring is exactly `ring`.
    std::vector<P> ring;
    ring.reserve(N);
    std::string points;
    points.reserve(std::size_t(N) * 40);
    char buf[96];
    for (int i = 0; i < N; ++i) {
        const double t = 2 * M_PI * i / N;
        const double r = 0.4 + 0.05 * std::sin(200 * t);
        const double x = 1024 * (0.5 + r * std::cos(t)), y = 1024 * (0.5 + r * std::sin(t));
        std::snprintf(buf, sizeof buf, "%.17g,%.17g ", x, y);
        points += buf;
        ring.push_back({(long double)x / 1024, (long double)y / 1024});
    }
    const std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' width='1024' height='1024' "
        "viewBox='0 0 1024 1024'><polyline fill='#ffffff' points='" +
        points + "'/></svg>";
    const VectorScene scene = packer::svg::parse_string(svg, "ring.svg");
    ASSERT_EQ(scene.shapes.size(), 1u);
    ASSERT_EQ(scene.shapes[0].rings.size(), 1u);
    ASSERT_EQ(scene.shapes[0].rings[0].size(), std::size_t(N));

    const auto packed = pack(scene);
    ASSERT_TRUE(packed->texture);
    // Every edge is a boundary (white inside, transparent outside): ~2^16 segments plus the
    // cuts at square sides; the tree must not collapse or drop them.
    EXPECT_GE(packed->summary.segments, std::uint64_t(N));

    // Whole texture: alpha = area, and opaque white premultiplied is (a, a, a, a).
    // Tolerance 1e-11 relative: the packer's means and the runtime's sums are double sums of
    // ~10^5 terms of size ~1e-5 (rounding ~1e-16 each, ~1e-14 relative in total); the
    // shoelace reference is long double. 1e-11 leaves room and still catches a lost edge
    // (one edge's sliver is ~1e-8 of the area).
    const long double area = shoelace(ring);
    const Rgba whole = rect_integral(*packed->texture, 0, 0, 1, 1);
    EXPECT_NEAR(whole.a, double(area), 1e-11 * double(area));
    EXPECT_NEAR(whole.r, double(area), 1e-11 * double(area));

    // Random rectangles straddling the wavy boundary: 1e-9 relative plus 1e-15 absolute
    // (the suite's bound for exact integrals; the clip reference has long double crossings).
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> pos(0.05, 0.95), size(1e-4, 0.3);
    for (int k = 0; k < 200; ++k) {
        const double u0 = pos(rng), v0 = pos(rng);
        const double u1 = std::min(1.0, u0 + size(rng)), v1 = std::min(1.0, v0 + size(rng));
        const long double want = clipped_area(ring, u0, v0, u1, v1);
        const Rgba got = rect_integral(*packed->texture, u0, v0, u1, v1);
        EXPECT_NEAR(got.a, double(want), 1e-9 * double(want) + 1e-15)
            << "rect " << u0 << " " << v0 << " " << u1 << " " << v1;
    }
}

}  // namespace
}  // namespace areal::vtest
