// The cover on deep vector content: the walk approximates below the cover's level
// (quad_integral.cpp, walk_approximation: nodes at level L or deeper that a fragment partly
// covers contribute mean * overlap), the cover takes half of delta and the walk's tallied
// error area the other half. The bound must still hold: against the exact mode (the polygon
// walk to the leaves' geometry, no approximation), each channel's error is at most
// stats.area_error x the value range, and stats.area_error <= delta unless capped.
#include "vector_art.hpp"

#include <areal/areal.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace areal {
namespace {

// Fine stripes and a few hundred tiny discs (curves flattened to many segments: a deep
// tree, with many finest squares along every fragment's boundary), a gradient under them:
// colour varies at every scale.
std::string art_svg() {
    std::string svg = R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="256" height="256"
  viewBox="0 0 256 256">
  <defs>
    <linearGradient id="g" x1="0" y1="0" x2="256" y2="64" gradientUnits="userSpaceOnUse">
      <stop offset="0" stop-color="#ff0000"/>
      <stop offset="1" stop-color="#0000ff"/>
    </linearGradient>
  </defs>
  <rect x="0" y="0" width="256" height="256" fill="url(#g)"/>
  <g fill="#ffffff">
    <path d="M 3 0 L 4 0 L 60 256 L 59 256 Z"/>
    <path d="M 40 0 L 41.5 0 L 140 256 L 138.5 256 Z"/>
    <path d="M 0 30 L 256 80 L 256 81 L 0 31 Z"/>
  </g>
  <g fill="#30c030" fill-opacity="0.7">
)svg";
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int i = 0; i < 300; ++i) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "    <circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\"/>\n",
                      256.0 * u01(rng), 256.0 * u01(rng), 0.05 + 0.4 * u01(rng));
        svg += buf;
    }
    return svg + "  </g>\n</svg>\n";
}

const VectorArt& art() {
    // Leaves of at most 16 segments (the packer's default until stop 16): a deeper tree, so
    // the walk's approximation below the cover's level has levels to act on.
    static const VectorArt a = pack_art(art_svg().c_str(), 12, 16);
    return a;
}

double channel(const Rgba& c, int k) { return k == 0 ? c.r : k == 1 ? c.g : k == 2 ? c.b : c.a; }

TEST(VectorCover, TheArtIsDeep) {
    // Guards the premise: the walk's approximation only acts below the cover's level.
    EXPECT_GE(art().texture->info().tree_depth, 10);
}

TEST(VectorCover, DefaultMeetsDeltaAgainstExactWithTheWalksApproximation) {
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    int quads = 0, worst_trial = -1;
    double worst = 0;  // error / (delta x range), range 1 (premultiplied colours in [0,1])
    for (const double delta : {0.2, 0.05, 0.01}) {
        for (int trial = 0; trial < 60; ++trial) {
            // Footprints from a few finest squares to a third of the texture, anisotropy up
            // to 30, any rotation, some across tile borders.
            const double size = std::ldexp(1.0, -int(2 + 9 * u01(rng)));
            const double aniso = 1.0 + 29.0 * u01(rng) * u01(rng);
            const double a = M_PI * u01(rng);
            const double cu = 1.2 * u01(rng) - 0.1, cv = 1.2 * u01(rng) - 0.1;
            const double ex = size * std::sqrt(aniso), ey = size / std::sqrt(aniso);
            const double c = std::cos(a), s = std::sin(a);
            const Vec2 q[4] = {{cu - ex * c + ey * s, cv - ex * s - ey * c},
                               {cu + ex * c + ey * s, cv + ex * s - ey * c},
                               {cu + ex * c - ey * s, cv + ex * s + ey * c},
                               {cu - ex * c - ey * s, cv - ex * s + ey * c}};
            QuadResult exact, got;
            Error e;
            ASSERT_EQ(art().texture->integrate_quad_exact(q, SampleOptions{}, &exact, &e),
                      Status::ok)
                << e.message;
            QuadOptions o;
            o.delta = delta;
            ASSERT_EQ(art().texture->integrate_quad(q, o, &got, &e), Status::ok) << e.message;
            ++quads;
            if (!(got.stats.flags & QUAD_LEVEL_CAPPED)) {
                EXPECT_LE(got.stats.area_error, delta);
            }
            for (int k = 0; k < 4; ++k) {
                const double err = std::fabs(channel(got.color, k) - channel(exact.color, k));
                // The reported bound, with 1e-12 for rounding in the sums.
                EXPECT_LE(err, got.stats.area_error + 1e-12)
                    << "delta " << delta << " trial " << trial << " channel " << k;
                if (err / delta > worst) worst = err / delta, worst_trial = trial;
            }
        }
    }
    std::printf("VectorCover: %d quads, worst error %.3f of delta (trial %d)\n", quads, worst,
                worst_trial);
}

}  // namespace
}  // namespace areal
