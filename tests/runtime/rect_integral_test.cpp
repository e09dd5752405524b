// Exact rectangle integrals with periodic wrap: against the brute-force reference on random
// images and rectangles, at every scale and offset, and against closed forms.
#include "test_util.hpp"

#include <chrono>
#include <cstdio>
#include <tuple>

namespace areal::test {
namespace {

struct Shape {
    int w, h;
};
void PrintTo(const Shape& s, std::ostream* os) { *os << s.w << "x" << s.h; }

class RectVsBruteForce : public ::testing::TestWithParam<Shape> {};

// Random rectangles from 1e-9 texel to 1e6 tiles, starting anywhere in [-4, 4]^2, on a
// random image of the parameter's shape (non-power-of-two, 1x1, 1xN, Nx1 among them).
TEST_P(RectVsBruteForce, RandomRectanglesMatchBruteForce) {
    const Shape shape = GetParam();
    const Image img =
        random_image(shape.w, shape.h, 1000u + std::uint32_t(shape.w * 131 + shape.h));
    const PackedTexture p = make_texture(img);
    std::mt19937_64 rng(42u + std::uint64_t(shape.w) * 7 + std::uint64_t(shape.h));
    double worst = 0;
    const int count = shape.w * shape.h > 4096 ? 150 : 400;  // the reference costs W*H
    for (int k = 0; k < count; ++k) {
        const Rect r = random_rect(rng, shape.w, shape.h, 1e6, 4.0);
        const AreaIntegral got = lib_rect(*p.texture, r);
        const RefResult ref = reference_rect(img, 4, r.u0, r.v0, r.u1, r.v1);
        EXPECT_NEAR(got.area, double(ref.area), 1e-15 * double(ref.area)) << describe(r);
        const double err = mean_error(got, ref);
        EXPECT_LE(err, MEAN_TOLERANCE) << describe(r);
        EXPECT_LE(err, fixed_point_bound(shape.w, shape.h)) << describe(r);
        worst = std::max(worst, err);
    }
    std::printf("[ info ] %dx%d: largest mean-colour error %.3g over %d rectangles\n", shape.w,
                shape.h, worst, count);
}

INSTANTIATE_TEST_SUITE_P(Shapes, RectVsBruteForce,
                         ::testing::Values(Shape{1, 1}, Shape{1, 9}, Shape{9, 1}, Shape{1, 64},
                                           Shape{64, 1}, Shape{2, 2}, Shape{13, 17}, Shape{64, 64},
                                           Shape{100, 37}, Shape{255, 129}),
                         [](const ::testing::TestParamInfo<Shape>& param_info) {
                             return std::to_string(param_info.param.w) + "x" +
                                    std::to_string(param_info.param.h);
                         });

// Rectangles of 1e-9 texel, both inside one texel and straddling a texel line or a tile
// border, where the partial-texel weights are differences of nearby numbers.
TEST(RectIntegral, BillionthOfATexelIsExact) {
    const Image img = random_image(37, 23, 7);
    const PackedTexture p = make_texture(img);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    double worst = 0;
    for (int k = 0; k < 600; ++k) {
        const double du = 1e-9 / 37, dv = 1e-9 / 23;
        Rect r;
        const int mode = k % 3;
        if (mode == 0) {  // inside a texel
            r.u0 = u01(rng) * (1 - du);
            r.v0 = u01(rng) * (1 - dv);
        } else if (mode == 1) {  // straddling texel lines on both axes
            r.u0 = double(1 + int(u01(rng) * 35)) / 37 - du * u01(rng);
            r.v0 = double(1 + int(u01(rng) * 21)) / 23 - dv * u01(rng);
        } else {  // straddling a tile border
            r.u0 = double(int(u01(rng) * 5) - 2) - du * u01(rng);
            r.v0 = double(int(u01(rng) * 5) - 2) - dv * u01(rng);
        }
        r.u1 = r.u0 + du;
        r.v1 = r.v0 + dv;
        const AreaIntegral got = lib_rect(*p.texture, r);
        const RefResult ref = reference_rect(img, 4, r.u0, r.v0, r.u1, r.v1);
        const double err = mean_error(got, ref);
        EXPECT_LE(err, MEAN_TOLERANCE) << describe(r);
        EXPECT_LE(err, fixed_point_bound(37, 23)) << describe(r);
        worst = std::max(worst, err);
    }
    std::printf("[ info ] 1e-9-texel rectangles: largest mean-colour error %.3g\n", worst);
}

// Up to 10^6 tiles on each axis (10^12 tiles of area): the reference counts whole tiles.
TEST(RectIntegral, MillionsOfTilesMatchBruteForce) {
    const Image img = random_image(31, 19, 11);
    const PackedTexture p = make_texture(img);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int k = 0; k < 100; ++k) {
        Rect r{-3 + 6 * u01(rng), -3 + 6 * u01(rng), 0, 0};
        r.u1 = r.u0 + 1e6 * u01(rng);
        r.v1 = r.v0 + (k % 2 ? 1e6 * u01(rng) : 1e-3 * u01(rng));
        const AreaIntegral got = lib_rect(*p.texture, r);
        const RefResult ref = reference_rect(img, 4, r.u0, r.v0, r.u1, r.v1);
        EXPECT_LE(mean_error(got, ref), MEAN_TOLERANCE) << describe(r);
        EXPECT_LE(mean_error(got, ref), fixed_point_bound(31, 19)) << describe(r);
    }
}

// n whole tiles are exactly n times the unit texture (the reference's own closed form).
TEST(RectIntegral, WholeTilesAreMultiplesOfTheTotal) {
    const Image img = random_image(10, 6, 3);
    const PackedTexture p = make_texture(img);
    const AreaIntegral one = lib_rect(*p.texture, {0, 0, 1, 1});
    const AreaIntegral many = lib_rect(*p.texture, {-500000, 3, 500000, 4});
    // 10^6 tiles: the integral is the total times 10^6, rounded once or twice (2 ulp).
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(channel(many.integral, c), 1e6 * channel(one.integral, c),
                    4e-16 * 1e6 * channel(one.integral, c));
    EXPECT_EQ(many.area, 1e6);
}

// The cost of a rectangle does not depend on how many tiles it covers. Timing on a shared
// machine is noisy, so the bound is loose: a walk with a step per tile would be ~10^5 times
// slower for 10^6 tiles than for one; we require at most 20 times.
TEST(RectIntegral, CostDoesNotGrowWithTiles) {
    const PackedTexture p = make_texture(random_image(64, 64, 1));
    auto time_of = [&](double width) {
        AreaIntegral out;
        const auto t0 = std::chrono::steady_clock::now();
        double sink = 0;
        for (int k = 0; k < 20000; ++k) {
            const double o = k * 1e-5;
            p.texture->integrate_rect(0.3 + o, 0.2, 0.3 + o + width, 0.2 + width, {}, &out);
            sink += out.integral.r;
        }
        const auto t1 = std::chrono::steady_clock::now();
        EXPECT_TRUE(std::isfinite(sink));
        return std::chrono::duration<double>(t1 - t0).count();
    };
    const double small = std::min(time_of(0.4), time_of(0.4));
    const double huge = std::min(time_of(1e6 + 0.4), time_of(1e6 + 0.4));
    std::printf("[ info ] 20000 rects: 0.4 tile %.3f ms, 10^6 tiles %.3f ms\n", small * 1e3,
                huge * 1e3);
    EXPECT_LT(huge, 20 * small + 1e-3);
}

// 1e7 + f integrates like f. The offsets are multiples of 2^-29 (the ulp of numbers in
// [2^23, 2^24), where 1e7 lies), so 1e7 + f is exactly representable and its fractional
// part is exactly f: the runtime splits integer parts off exactly, so the answer must be
// bitwise identical (not merely close). An arbitrary f would round when added to 1e7, which
// makes a different rectangle; that is the caller's rounding, not the runtime's.
TEST(RectIntegral, FarFromOriginIsBitwiseIdentical) {
    const PackedTexture p = make_texture(random_image(45, 27, 13));
    std::mt19937_64 rng(17);
    std::uniform_int_distribution<std::int64_t> frac(0, (std::int64_t(1) << 29) - 1);
    const double ulp = std::ldexp(1.0, -29);
    for (Wrap wrap : {Wrap::periodic, Wrap::mirror}) {
        SampleOptions o;
        o.wrap_u = o.wrap_v = wrap;
        for (int k = 0; k < 300; ++k) {
            double f[4];
            for (double& x : f) x = double(frac(rng)) * ulp;
            if (f[0] > f[1]) std::swap(f[0], f[1]);
            if (f[2] > f[3]) std::swap(f[2], f[3]);
            // Whole tiles between the ends now and then (the same count at both offsets).
            const double tiles_u = k % 3 == 0 ? 3 : 0, tiles_v = k % 5 == 0 ? 7 : 0;
            const Rect near{f[0], f[2], f[1] + tiles_u, f[3] + tiles_v};
            for (double offset : {1e7, -1e7, 1e7 + 2}) {  // even offsets keep mirror's parity
                const Rect far{offset + near.u0, offset + near.v0, offset + near.u1,
                               offset + near.v1};
                ASSERT_EQ(far.u0 - offset, near.u0);  // representable, as argued above
                const AreaIntegral a = lib_rect(*p.texture, near, o);
                const AreaIntegral b = lib_rect(*p.texture, far, o);
                EXPECT_EQ(a.integral.r, b.integral.r) << describe(far);
                EXPECT_EQ(a.integral.g, b.integral.g) << describe(far);
                EXPECT_EQ(a.integral.b, b.integral.b) << describe(far);
                EXPECT_EQ(a.integral.a, b.integral.a) << describe(far);
                EXPECT_EQ(a.area, b.area) << describe(far);
            }
        }
    }
}

// Stored channel layouts expand as SPEC.md 3.3 says: Y -> (Y,Y,Y,1), YA -> (Y,Y,Y,A),
// RGB -> (R,G,B,1), RGBA.
TEST(RectIntegral, ChannelLayoutsExpand) {
    const Image img = random_image(23, 11, 21);
    std::mt19937_64 rng(23);
    for (int channels = 1; channels <= 4; ++channels) {
        const PackedTexture p = make_texture(img, channels);
        EXPECT_EQ(p.texture->info().source_channels, std::uint32_t(channels));
        for (int k = 0; k < 100; ++k) {
            const Rect r = random_rect(rng, 23, 11, 100, 2.0);
            const AreaIntegral got = lib_rect(*p.texture, r);
            const RefResult ref = reference_rect(img, channels, r.u0, r.v0, r.u1, r.v1);
            EXPECT_LE(mean_error(got, ref), MEAN_TOLERANCE)
                << channels << " channels, " << describe(r);
            EXPECT_LE(mean_error(got, ref), fixed_point_bound(23, 11))
                << channels << " channels, " << describe(r);
        }
    }
}

TEST(RectIntegral, EmptyRectangleIsZero) {
    const PackedTexture p = make_texture(random_image(5, 5, 2));
    for (const Rect& r : {Rect{0.3, 0.3, 0.3, 0.3}, Rect{0.1, 0.5, 0.9, 0.5}, Rect{2, 0, 2, 5}}) {
        const AreaIntegral got = lib_rect(*p.texture, r);
        EXPECT_EQ(got.area, 0.0);
        EXPECT_EQ(got.integral.r, 0.0);
        EXPECT_EQ(got.integral.a, 0.0);
    }
}

// ---- Closed forms (no reference code at all) ----

// A constant colour: the integral is colour * area for any rectangle. Tolerance: the colour
// is stored to 2^-41 (s = 40), relative rounding ~1e-15: 1e-12 of the mean.
TEST(ClosedForm, ConstantImage) {
    Image img(7, 5);
    const double c[4] = {0.2, 0.35, 0.6, 0.8};
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 7; ++i)
            for (int k = 0; k < 4; ++k) img.at(i, j, k) = c[k];
    const PackedTexture p = make_texture(img);
    std::mt19937_64 rng(3);
    for (int k = 0; k < 200; ++k) {
        const Rect r = random_rect(rng, 7, 5, 1e6, 1e3);
        const AreaIntegral got = lib_rect(*p.texture, r);
        for (int ch = 0; ch < 4; ++ch)
            EXPECT_NEAR(channel(got.integral, ch) / got.area, c[ch], 1e-12) << describe(r);
    }
}

// A ramp r = (i + 1/2) / W, g = (j + 1/2) / H. Over texel-aligned [i0/W, i1/W] x [j0/H, j1/H]
// the mean red is the mean of the column centres, (i0 + i1) / (2W); over whole tiles 1/2.
// Texel lines k/W are not exact doubles, so the rectangle is off by ~1e-17 and the mean by
// less than 1e-15: tolerance 1e-12.
TEST(ClosedForm, LinearRamp) {
    const int W = 12, H = 10;  // i/W inexact in binary for W = 12, H = 10
    Image img(W, H);
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) {
            img.at(i, j, 0) = (i + 0.5) / W;
            img.at(i, j, 1) = (j + 0.5) / H;
            img.at(i, j, 2) = 0;
            img.at(i, j, 3) = 1;
        }
    const PackedTexture p = make_texture(img);
    for (int i0 = 0; i0 < W; ++i0)
        for (int i1 = i0 + 1; i1 <= W; ++i1) {
            const int j0 = (i0 * 3) % H, j1 = std::min(H, j0 + 1 + i1 % 4);
            const AreaIntegral got = lib_rect(
                *p.texture, {double(i0) / W, double(j0) / H, double(i1) / W, double(j1) / H});
            EXPECT_NEAR(got.integral.r / got.area, (i0 + i1) / (2.0 * W), 1e-12) << i0 << " " << i1;
            EXPECT_NEAR(got.integral.g / got.area, (j0 + j1) / (2.0 * H), 1e-12) << j0 << " " << j1;
            EXPECT_NEAR(got.integral.a / got.area, 1.0, 1e-12);
        }
    // Whole tiles, shifted by any whole number of texels: every column once, mean 1/2.
    for (int shift = -W; shift <= 2 * W; ++shift) {
        const double u0 = double(shift) / W + 3;
        const AreaIntegral got = lib_rect(*p.texture, {u0, -2, u0 + 5, 1});
        EXPECT_NEAR(got.integral.r / got.area, 0.5, 1e-12) << shift;
        EXPECT_NEAR(got.integral.g / got.area, 0.5, 1e-12) << shift;
    }
}

// An 8x8 checkerboard of 0 and 1: any rectangle of whole 2x2-texel blocks has mean 1/2; a
// single texel is 0 or 1; a half texel beside a whole texel of the other colour is 1/3 or
// 2/3. Texel lines k/8 are exact doubles: tolerance 1e-14 (fixed point stores 0 and 1
// exactly; only the weights round).
TEST(ClosedForm, Checkerboard) {
    const int N = 8;
    Image img(N, N);
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) {
            const double v = (i + j) % 2;
            for (int k = 0; k < 4; ++k) img.at(i, j, k) = v;
        }
    const PackedTexture p = make_texture(img);
    const double t = 1.0 / N;
    for (int bx = -8; bx < 8; ++bx)
        for (int by = -4; by < 4; ++by) {
            const Rect r{bx * 2 * t, by * 2 * t, bx * 2 * t + 2 * t * (1 + (bx & 3)),
                         by * 2 * t + 2 * t * (1 + (by & 1))};
            EXPECT_NEAR(lib_rect(*p.texture, r).integral.r / ((r.u1 - r.u0) * (r.v1 - r.v0)), 0.5,
                        1e-14)
                << describe(r);
        }
    for (int i = -N; i < 2 * N; ++i) {
        const int j = ((i * 5 + 3) % N + N) % N;
        const double expect = double(((i % N + N) % N + j) % 2);
        const AreaIntegral one = lib_rect(*p.texture, {i * t, j * t, (i + 1) * t, (j + 1) * t});
        EXPECT_NEAR(one.integral.g / one.area, expect, 1e-14) << i << "," << j;
        // One and a half texels: [i, i + 1.5] -> (v_i + v_{i+1} / 2) / 1.5.
        const AreaIntegral half = lib_rect(*p.texture, {i * t, j * t, (i + 1.5) * t, (j + 1) * t});
        EXPECT_NEAR(half.integral.b / half.area, (expect + (1 - expect) * 0.5) / 1.5, 1e-14);
    }
    // Any number of whole tiles (N even): 1/2.
    const AreaIntegral tiles = lib_rect(*p.texture, {-1234, 77, 4321, 78});
    EXPECT_NEAR(tiles.integral.a / tiles.area, 0.5, 1e-14);
}

}  // namespace
}  // namespace areal::test
