// Wrap::clamp on vector content: outside [0,1] the texture is its edge's profile (the colour
// on a side as the limit from inside) extended to infinity. A vector leaf's colour varies
// inside the finest squares (a gradient, an edge crossing the side at a slant), so
// stretching the finest square's band, as raster and uniform content may, blurs the
// profile; the runtime asks the leaves' edge operations instead (Content::band_clamp).
//
// Reference, through paths that never take the clamp band: the profile over a region R
// outside, extended along u, is the limit of (1/eps) x the integral over R squeezed into
// [0, eps] along u inside the texture (the ordinary rect and polygon walks). With eps =
// 1e-7 the limit's error is below eps x (the profile's u-derivative: <= 20 per unit here) x
// the region's measure, plus what an edge crossing the strip at a slant adds (its width eps
// times its slope's inverse): below 1e-5 of the region's area, the tolerance used.
#include "vector_art.hpp"

#include <areal/areal.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace areal {
namespace {

constexpr double EPS = 1e-7;
constexpr double REL_TOL = 1e-5;

// A gradient steep along u at both vertical sides, a triangle whose edges cross the left and
// top sides at a slant, a circle over the bottom-right corner.
const char* const ART = R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"
  viewBox="0 0 100 100">
  <defs>
    <linearGradient id="g" x1="0" y1="0" x2="100" y2="30" gradientUnits="userSpaceOnUse">
      <stop offset="0" stop-color="#ff0000"/>
      <stop offset="0.1" stop-color="#0000ff"/>
      <stop offset="0.9" stop-color="#00ff00"/>
      <stop offset="1" stop-color="#ffffff"/>
    </linearGradient>
  </defs>
  <rect x="0" y="0" width="100" height="100" fill="url(#g)"/>
  <path d="M -20 10 L 40 -30 L 30 70 Z" fill="#ffff00" fill-opacity="0.8"/>
  <circle cx="95" cy="97" r="20" fill="#202020"/>
</svg>)svg";

const VectorArt& art() {
    static const VectorArt a = pack_art(ART, 7);
    return a;
}

SampleOptions clamp_options() {
    SampleOptions o;
    o.wrap_u = o.wrap_v = Wrap::clamp;
    return o;
}

Rgba rect(double u0, double v0, double u1, double v1) {
    AreaIntegral r;
    Error e;
    EXPECT_EQ(art().texture->integrate_rect(u0, v0, u1, v1, clamp_options(), &r, &e), Status::ok)
        << e.message;
    return r.integral;
}

Rgba polygon(const std::vector<Vec2>& p) {
    AreaIntegral r;
    Error e;
    EXPECT_EQ(art().texture->integrate_polygon(p.data(), p.size(), clamp_options(), &r, &e),
              Status::ok)
        << e.message;
    return r.integral;
}

Rgba scaled(const Rgba& c, double s) { return {c.r * s, c.g * s, c.b * s, c.a * s}; }

double channel(const Rgba& c, int k) { return k == 0 ? c.r : k == 1 ? c.g : k == 2 ? c.b : c.a; }

void expect_near(const Rgba& got, const Rgba& want, double area, const std::string& what) {
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(channel(got, k), channel(want, k), REL_TOL * area) << what << " channel " << k;
}

// The profile along u = 0 or 1 over [v0, v1], times the length outside (the reference).
Rgba side_reference(int side, double v0, double v1, double length) {
    const Rgba strip = side == 0 ? rect(0.0, v0, EPS, v1) : rect(1.0 - EPS, v0, 1.0, v1);
    return scaled(strip, length / EPS);
}

TEST(ClampProfile, RectanglesBesideTheSidesTakeTheEdgesProfile) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int trial = 0; trial < 40; ++trial) {
        const double v0 = 0.9 * u01(rng), v1 = v0 + 0.02 + 0.08 * u01(rng);
        const double len = 0.01 + 2.0 * u01(rng);
        const double gap = 3.0 * u01(rng);  // how far outside it starts
        const std::string at = " trial " + std::to_string(trial);
        expect_near(rect(-gap - len, v0, -gap, v1), side_reference(0, v0, v1, len), len * (v1 - v0),
                    "left" + at);
        expect_near(rect(1.0 + gap, v0, 1.0 + gap + len, v1), side_reference(1, v0, v1, len),
                    len * (v1 - v0), "right" + at);
        // Above the top side (v < 0): the profile along v = 0, over u.
        const Rgba top = scaled(rect(v0, 0.0, v1, EPS), len / EPS);
        expect_near(rect(v0, -gap - len, v1, -gap), top, len * (v1 - v0), "top" + at);
    }
}

TEST(ClampProfile, CornersTakeTheCornersColour) {
    const double len = 0.5;
    // Beyond the top-left corner: the colour at (0, 0) from inside.
    const Rgba corner = scaled(rect(0.0, 0.0, EPS, EPS), len * len / (EPS * EPS));
    expect_near(rect(-1.0, -2.0, -1.0 + len, -2.0 + len), corner, len * len, "top-left");
}

TEST(ClampProfile, PolygonsBesideTheSidesTakeTheEdgesProfile) {
    // A polygon left of u = 0: the reference squeezes it into [0, EPS] along u (inside the
    // texture, the ordinary polygon walk) and scales back by 1 / EPS.
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int trial = 0; trial < 30; ++trial) {
        std::vector<Vec2> p;
        const double cu = -0.5 - 2.0 * u01(rng), cv = 0.15 + 0.7 * u01(rng);
        for (int i = 0; i < 5; ++i) {
            const double a = 2.0 * M_PI * (i + 0.6 * u01(rng)) / 5.0;
            const double r = 0.05 + 0.1 * u01(rng);
            p.push_back({cu + 3.0 * r * std::cos(a), cv + r * std::sin(a)});
        }
        double umin = p[0].x;
        for (const Vec2& q : p) umin = std::min(umin, q.x);
        std::vector<Vec2> squeezed = p;
        for (Vec2& q : squeezed) q.x = (q.x - umin) * EPS;
        double area = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec2& a = p[i];
            const Vec2& b = p[(i + 1) % p.size()];
            area += 0.5 * (a.x * b.y - b.x * a.y);
        }
        area = std::fabs(area);
        expect_near(polygon(p), scaled(polygon(squeezed), 1.0 / EPS), area,
                    "trial " + std::to_string(trial));
    }
}

TEST(ClampProfile, QuadsAcrossTheSideAgreeBetweenExactCoverAndDefault) {
    // A quad straddling u = 0: the exact mode (polygon pieces, the left one in the band) and
    // the cover (rectangle fragments, those left of 0 taking the profile) must agree within
    // the cover's bound (eq. 5: delta x the value range, 1 here).
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int trial = 0; trial < 30; ++trial) {
        const double cu = 0.2 * (u01(rng) - 0.5), cv = 0.2 + 0.6 * u01(rng);
        const double a = M_PI * u01(rng), r = 0.05 + 0.3 * u01(rng);
        const Vec2 q[4] = {{cu - r * std::cos(a), cv - 0.2 * r * std::sin(a)},
                           {cu + 0.3 * r, cv - 0.1},
                           {cu + r * std::cos(a), cv + 0.2 * r * std::sin(a)},
                           {cu - 0.2 * r, cv + 0.1}};
        QuadResult exact, cover;
        Error e;
        ASSERT_EQ(art().texture->integrate_quad_exact(q, clamp_options(), &exact, &e), Status::ok)
            << e.message;
        QuadOptions qo;
        qo.wrap_u = qo.wrap_v = Wrap::clamp;
        qo.delta = 0.01;
        ASSERT_EQ(art().texture->integrate_quad(q, qo, &cover, &e), Status::ok) << e.message;
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(channel(cover.color, k), channel(exact.color, k), qo.delta)
                << "trial " << trial << " channel " << k;
    }
}

}  // namespace
}  // namespace areal
