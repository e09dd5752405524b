// The quad integral on the blocked raster payload (RBLK, areal-pack's default) takes the
// raster root's fast paths as the 64-bit table (RSAT) does: the exact-where-cheaper rule,
// the patch path (per-texel weights summed once, RasterBlocked::integrate_weighted) and the
// per-fragment table path in tile 0. Both payloads of one image must then pick the same
// path and cover (same fragment counts, same flags) and agree within the blocked payload's
// quantisation: texels on the 2^-16 grid for 8- and 16-bit sources, within 2^-17 of the
// decoded values (SPEC.md 3.6), and 20 x 2^-14 for the half source (its exponent-dependent
// grid, the bound tests/raster/blocked_api_test.cpp derives), plus 2^-25 for RSAT's own
// fixed point. Independently, each must be within delta x range of the 64-bit table's exact
// mode (eq. 5), the range measured over the image's texels.
#include "packed_in_memory.hpp"

#include <areal/areal.hpp>
#include <areal/packer/pack.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace areal {
namespace {

double channel(const Rgba& c, int k) { return k == 0 ? c.r : k == 1 ? c.g : k == 2 ? c.b : c.a; }

void check_image(const std::string& name, double bound) {
    const std::string path = std::string(AREAL_SAMPLES_DIR) + "/" + name;
    const PackedInMemory blocked = pack_raster(path, packer::RasterPayloadChoice::blocked);
    const PackedInMemory exact64 = pack_raster(path, packer::RasterPayloadChoice::exact64);
    const double W = double(exact64.texture->info().source_width);
    const double H = double(exact64.texture->info().source_height);
    // The value range over the texels (each the exact mean over its square).
    double lo[4] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL},
           hi[4] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (int j = 0; j < int(H); ++j)
        for (int i = 0; i < int(W); ++i) {
            AreaIntegral t;
            ASSERT_EQ(exact64.texture->integrate_rect(i / W, j / H, (i + 1) / W, (j + 1) / H,
                                                      SampleOptions{}, &t),
                      Status::ok);
            for (int ch = 0; ch < 4; ++ch) {
                const double v = channel(t.integral, ch) / t.area;
                lo[ch] = std::min(lo[ch], v), hi[ch] = std::max(hi[ch], v);
            }
        }
    double range = 0;
    for (int ch = 0; ch < 4; ++ch) range = std::max(range, hi[ch] - lo[ch]);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    int same_path = 0;
    for (const double delta : {0.05, 0.01}) {
        for (int k = 0; k < 300; ++k) {
            // Footprints from a quarter texel to 40 texels wide, anisotropy up to 8, inside
            // tile 0 (the fast paths) or, one in five, across a tile border.
            const double size =
                std::exp(std::log(0.25) + (std::log(40.0) - std::log(0.25)) * u01(rng)) / W;
            const double aniso = 1.0 + 7.0 * u01(rng), a = M_PI * u01(rng);
            const double ex = size * std::sqrt(aniso), ey = size / std::sqrt(aniso);
            const bool across = k % 5 == 0;
            const double cu = across ? 1.0 : 0.2 + 0.6 * u01(rng), cv = 0.2 + 0.6 * u01(rng);
            const double c = std::cos(a), s = std::sin(a);
            const Vec2 q[4] = {{cu - ex * c + ey * s, cv - ex * s - ey * c},
                               {cu + ex * c + ey * s, cv + ex * s - ey * c},
                               {cu + ex * c - ey * s, cv + ex * s + ey * c},
                               {cu - ex * c - ey * s, cv - ex * s + ey * c}};
            QuadOptions o;
            o.delta = delta;
            QuadResult rb, rs, ref;
            ASSERT_EQ(blocked.texture->integrate_quad(q, o, &rb), Status::ok);
            ASSERT_EQ(exact64.texture->integrate_quad(q, o, &rs), Status::ok);
            ASSERT_EQ(exact64.texture->integrate_quad_exact(q, SampleOptions{}, &ref), Status::ok);
            const std::string at =
                name + " delta " + std::to_string(delta) + " quad " + std::to_string(k);
            EXPECT_EQ(rb.stats.flags, rs.stats.flags) << at;
            EXPECT_EQ(rb.stats.fragments, rs.stats.fragments) << at;
            same_path +=
                rb.stats.flags == rs.stats.flags && rb.stats.fragments == rs.stats.fragments;
            for (int ch = 0; ch < 4; ++ch) {
                EXPECT_NEAR(channel(rb.color, ch), channel(rs.color, ch), bound) << at;
                EXPECT_NEAR(channel(rb.color, ch), channel(ref.color, ch), delta * range + bound)
                    << at;
            }
        }
    }
    std::printf("%s: %d of 600 quads took the same path on both payloads\n", name.c_str(),
                same_path);
}

TEST(BlockedQuad, PowerOfTwoImageMatchesTheSixtyFourBitTable) {
    check_image("zoneplate_half.exr", 20.0 * std::ldexp(1.0, -14) + std::ldexp(1.0, -25));
}

TEST(BlockedQuad, OddSizedImageMatchesTheSixtyFourBitTable) {
    check_image("gradient16.tif", std::ldexp(1.0, -17) + std::ldexp(1.0, -25));
}

}  // namespace
}  // namespace areal
