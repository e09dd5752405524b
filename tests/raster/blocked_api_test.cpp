// The blocked payload through the whole pipeline: each sample (u8 RGB, u8 RGBA with a
// collapsed tree, u16 RGB, half RGBA) and a generated float image packed twice in memory,
// --payload blocked and exact64, opened through the public API, and compared on random
// rectangles, exact quads and polygons over every wrap mode.
//
// Bound: both files integrate their stored texels exactly, so the means differ by at most
// the two grids' rounding: 2^-17 (blocked, fixed grid) + 2^-(s+1) (RSAT) for 8/16-bit
// sources; for half/float, half the blocked block grid (SPEC.md 3.6: M 2^-14 or M 2^-22 of
// the largest magnitude M, here the image maximum) + RSAT's. Plus 1e-9 relative for the
// polygon paths' double rounding (Green's theorem sums per-texel terms of either sign).
#include <areal/areal.hpp>
#include <areal/packer/pack.hpp>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "unique_temp_path.hpp"

namespace {

namespace fs = std::filesystem;
using areal::packer::PackOptions;
using areal::packer::RasterPayloadChoice;

struct Packed {
    std::vector<std::uint8_t> bytes;
    std::vector<std::uint64_t> aligned;
    std::shared_ptr<const areal::Texture> texture;
};

Packed pack(const std::string& path, RasterPayloadChoice payload) {
    PackOptions o;
    o.payload = payload;
    Packed p;
    p.bytes = areal::packer::pack_to_memory(path, o);
    p.aligned.resize((p.bytes.size() + 7) / 8);
    std::memcpy(p.aligned.data(), p.bytes.data(), p.bytes.size());
    areal::Error error;
    p.texture = areal::Texture::open_memory(p.aligned.data(), p.bytes.size(), &error);
    return p;
}

std::string float_image() {
    const std::string path = ::test::unique_temp_path("areal_h6_float", ".exr");
    const int w = 70, h = 45;
    std::vector<float> px(std::size_t(w) * h * 3);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            for (int c = 0; c < 3; ++c)
                px[(std::size_t(j) * w + std::size_t(i)) * 3 + std::size_t(c)] = float(
                    0.5 + 0.45 * std::sin(0.3 * i + 0.2 * j + c) + (i == 7 && j == 9 ? 9 : 0));
    auto out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
    EXPECT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    out->close();
    return path;
}

struct Case {
    std::string path;
    double bound;  ///< on mean differences, see the file comment
};

std::vector<Case> cases() {
    const std::string s = AREAL_SAMPLES_DIR;
    const double fixed = std::ldexp(1.0, -17) + std::ldexp(1.0, -25);  // RSAT s >= 24 here
    return {{s + "/checker.png", fixed},
            {s + "/sprite_rgba.png", fixed},
            {s + "/gradient16.tif", fixed},
            {s + "/zoneplate_half.exr", 20.0 * std::ldexp(1.0, -14) + std::ldexp(1.0, -25)},
            {float_image(), 9.5 * std::ldexp(1.0, -22) + std::ldexp(1.0, -25)}};
}

double mean_difference(const areal::Rgba& a, const areal::Rgba& b, double area) {
    return std::max({std::fabs(a.r - b.r), std::fabs(a.g - b.g), std::fabs(a.b - b.b),
                     std::fabs(a.a - b.a)}) /
           area;
}

TEST(BlockedApi, MatchesTheSixtyFourBitTableOverEveryWrapMode) {
    const std::vector<Case> all = cases();
    // The float image is this test's own temporary file: removed however the test ends.
    const struct Remove {
        std::string path;
        ~Remove() { std::remove(path.c_str()); }
    } float_file{all.back().path};
    for (const Case& c : all) {
        const Packed blocked = pack(c.path, RasterPayloadChoice::blocked);
        const Packed exact = pack(c.path, RasterPayloadChoice::exact64);
        ASSERT_TRUE(blocked.texture) << c.path;
        ASSERT_TRUE(exact.texture) << c.path;
        EXPECT_LT(blocked.bytes.size(), exact.bytes.size());
        const int W = int(exact.texture->info().source_width);
        std::mt19937_64 rng(42);
        std::uniform_real_distribution<double> u01(0, 1);
        double worst = 0;
        for (const areal::Wrap wrap : {areal::Wrap::periodic, areal::Wrap::clamp,
                                       areal::Wrap::mirror, areal::Wrap::border}) {
            areal::SampleOptions o;
            o.wrap_u = o.wrap_v = wrap;
            o.border = {0.1, 0.2, 0.3, 0.5};
            for (int k = 0; k < 400; ++k) {
                // 1/1000 texel to 1000 tiles, log-uniform, anywhere in [-3, 3]^2.
                const double lmin = std::log(1e-3 / W), lmax = std::log(1000.0);
                const double lu = std::exp(lmin + (lmax - lmin) * u01(rng));
                const double lv = std::exp(lmin + (lmax - lmin) * u01(rng));
                const double u0 = 6 * u01(rng) - 3, v0 = 6 * u01(rng) - 3;
                areal::AreaIntegral a, b;
                ASSERT_EQ(blocked.texture->integrate_rect(u0, v0, u0 + lu, v0 + lv, o, &a),
                          areal::Status::ok);
                ASSERT_EQ(exact.texture->integrate_rect(u0, v0, u0 + lu, v0 + lv, o, &b),
                          areal::Status::ok);
                const double d = mean_difference(a.integral, b.integral, a.area);
                worst = std::max(worst, d);
                ASSERT_LE(d, c.bound) << c.path << " rect " << k << " wrap " << int(wrap);
                // An exact quad inside a few tiles (the polygon path: Green's theorem).
                if (k % 4 == 0) {
                    const double s = std::min(lu, 2.0);
                    const areal::Vec2 q[4] = {{u0, v0},
                                              {u0 + s, v0 + 0.3 * s},
                                              {u0 + 0.8 * s, v0 + s},
                                              {u0 - 0.1 * s, v0 + 0.7 * s}};
                    areal::QuadResult qa, qb;
                    ASSERT_EQ(blocked.texture->integrate_quad_exact(q, o, &qa), areal::Status::ok);
                    ASSERT_EQ(exact.texture->integrate_quad_exact(q, o, &qb), areal::Status::ok);
                    const double dq = mean_difference(qa.integral, qb.integral, qa.area);
                    ASSERT_LE(dq, c.bound + 1e-9) << c.path << " quad " << k;
                }
            }
        }
        std::printf("%s: %zu vs %zu bytes, worst mean difference %.3g (bound %.3g)\n",
                    fs::path(c.path).filename().c_str(), blocked.bytes.size(), exact.bytes.size(),
                    worst, c.bound);
    }
}

// A blocked tree (uniform leaves beside kind-3 leaves, blocks no leaf needs absent: SPEC 3.6)
// under the polygon path: the walk clips each piece to its leaf, so a piece's side lies on
// the leaf's edge, where the texel (and block) on the far side may belong to a uniform leaf
// and be absent. Found by the viewer's exact mode (wrong, even negative colours on ~5% of
// small quads of photo.png). Expected: integrate_polygon and integrate_quad_exact on the
// blocked file equal the 64-bit table's within the payload's bound (the fixed-point one of
// the cases above), on axis-aligned squares and rotated quads anywhere in tile 0.
TEST(BlockedApi, TreeOfUniformAndBlockedLeavesUnderThePolygonPath) {
    const std::string path = std::string(AREAL_SAMPLES_DIR) + "/scenes/textures/photo.png";
    const Packed blocked = pack(path, RasterPayloadChoice::blocked);
    const Packed exact = pack(path, RasterPayloadChoice::exact64);
    ASSERT_TRUE(blocked.texture && exact.texture);
    ASSERT_GT(blocked.texture->info().node_count, 1u);  // a tree, not a root leaf
    const double bound = std::ldexp(1.0, -17) + std::ldexp(1.0, -25);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u01(0, 1);
    for (int k = 0; k < 4000; ++k) {
        const double x0 = 0.95 * u01(rng), y0 = 0.95 * u01(rng), s = 0.002 + 0.03 * u01(rng);
        const double a = k % 2 ? 6.283185307179586 * u01(rng) : 0.0;
        const double c = std::cos(a), sn = std::sin(a);
        areal::Vec2 q[4];
        const double lx[4] = {0, 1, 1, 0}, ly[4] = {0, 0, 1, 1};
        for (int i = 0; i < 4; ++i)
            q[i] = {x0 + s * (lx[i] * c - ly[i] * sn) + s, y0 + s * (lx[i] * sn + ly[i] * c) + s};
        areal::AreaIntegral pa, pb;
        ASSERT_EQ(blocked.texture->integrate_polygon(q, 4, {}, &pa), areal::Status::ok);
        ASSERT_EQ(exact.texture->integrate_polygon(q, 4, {}, &pb), areal::Status::ok);
        ASSERT_LE(mean_difference(pa.integral, pb.integral, pb.area), bound) << "polygon " << k;
        areal::QuadResult qa, qb;
        ASSERT_EQ(blocked.texture->integrate_quad_exact(q, {}, &qa), areal::Status::ok);
        ASSERT_EQ(exact.texture->integrate_quad_exact(q, {}, &qb), areal::Status::ok);
        ASSERT_LE(mean_difference(qa.integral, qb.integral, qb.area), bound) << "quad " << k;
    }
}

}  // namespace
