// The blocked raster payload against independent references.
//
// Fixed 2^-16 grid (integer sources): every stored texel must be exactly round(v * 2^16), so
// every whole-texel rectangle sum must equal the brute-force integer sum bit for bit, and
// every integral must match RSAT's (2^-s grid, s up to 40) within the two grids' rounding:
// a mean over any region is a convex combination of texels, each within 2^-17 (blocked) and
// 2^-(s+1) (RSAT) of the double, so the means differ by at most 2^-17 + 2^-(s+1); 1e-12 more
// covers double rounding of the weights (a dozen operations on values <= 1).
// Per-block shift grid (half, float): texels are within half their block's grid of the
// double, and sums over rectangles equal the sums of the texels read back, exactly.
#include "blocked_test_util.hpp"

#include <areal/format/rblk_reader.hpp>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

namespace areal::test {
namespace {

namespace fmt = areal::format;

struct Shape {
    int w, h, c;
};

void PrintTo(const Shape& s, std::ostream* os) { *os << s.w << "x" << s.h << "x" << s.c; }

class FixedGrid : public ::testing::TestWithParam<Shape> {};

/// Random whole-texel rectangles: exact equality with the brute-force 2^-16 table.
TEST_P(FixedGrid, BlockSumsAreExact) {
    const Shape s = GetParam();
    const Image im = random_image(s.w, s.h, s.c, 1234u + std::uint64_t(s.w * 7 + s.h));
    const packer::BlockedTable t = build(im);
    const Section sec(t.section);
    const detail::RasterBlocked rb = sec.view();
    ASSERT_TRUE(rb.valid());
    const ExactTable ref(im, 16);
    std::mt19937_64 rng(99);
    std::uniform_int_distribution<int> ux(0, s.w), uy(0, s.h);
    for (int k = 0; k < 3000; ++k) {
        int i0 = ux(rng), i1 = ux(rng), j0 = uy(rng), j1 = uy(rng);
        if (k < 4) i0 = 0, j0 = 0, i1 = s.w, j1 = s.h;  // the whole image
        if (i0 > i1) std::swap(i0, i1);
        if (j0 > j1) std::swap(j0, j1);
        if (i0 == i1 || j0 == j1) continue;
        std::int64_t got[4];
        ASSERT_TRUE(rb.block_sums(i0, j0, i1, j1, got));
        for (int c = 0; c < s.c; ++c)
            ASSERT_EQ(got[c], ref.sum(i0, j0, i1, j1, c))
                << "[" << i0 << "," << i1 << ") x [" << j0 << "," << j1 << ") channel " << c;
    }
    EXPECT_LE(t.max_deviation, std::ldexp(1.0, -17));
    for (int c = 0; c < s.c; ++c)
        EXPECT_NEAR(t.mean[c], double(ref.sum(0, 0, s.w, s.h, c)) / 65536.0 / (double(s.w) * s.h),
                    1e-15);
}

/// Random rectangles from 1e-9 texel to the whole texture, against RSAT.
TEST_P(FixedGrid, IntegralsMatchTheSixtyFourBitTable) {
    const Shape s = GetParam();
    const Image im = random_image(s.w, s.h, s.c, 777u + std::uint64_t(s.c));
    const Section sec(build(im).section);
    const detail::RasterBlocked rb = sec.view();
    const int bits = rsat_fraction_bits(s.w, s.h);
    const RsatReference ref(im, bits);
    const double bound = std::ldexp(1.0, -17) + std::ldexp(1.0, -(bits + 1)) + 1e-12;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    double worst = 0;
    for (int k = 0; k < 3000; ++k) {
        double len[2];
        for (double& l : len) l = std::exp(std::log(1e-9) + (0 - std::log(1e-9)) * u01(rng));
        const double u0 = u01(rng) * (1 - len[0]), v0 = u01(rng) * (1 - len[1]);
        const detail::UnitRect r{u0, v0, u0 + len[0], v0 + len[1]};
        const Rgba a = rb.integrate(r), b = ref.sat.integrate(r);
        const double area = (r.u1 - r.u0) * (r.v1 - r.v0);
        const double d[4] = {a.r - b.r, a.g - b.g, a.b - b.b, a.a - b.a};
        for (double x : d) {
            worst = std::max(worst, std::fabs(x) / area);
            ASSERT_LE(std::fabs(x) / area, bound) << "rectangle " << k;
        }
    }
    std::printf("worst mean difference %.3g (bound %.3g)\n", worst, bound);
}

INSTANTIATE_TEST_SUITE_P(Shapes, FixedGrid,
                         ::testing::Values(Shape{1, 1, 1}, Shape{1, 1, 4}, Shape{37, 23, 1},
                                           Shape{37, 23, 2}, Shape{37, 23, 3}, Shape{37, 23, 4},
                                           Shape{16, 16, 3}, Shape{17, 33, 4}, Shape{64, 64, 4},
                                           Shape{300, 200, 4}, Shape{1, 65536, 1},
                                           Shape{65536, 1, 3}, Shape{255, 1, 2}));

/// All one colour except one texel, at every position class (corner, block line, inside).
TEST(FixedGridCases, OneTexelDifferent) {
    for (const auto& p : {std::pair<int, int>{0, 0}, {15, 15}, {16, 16}, {36, 22}, {20, 5}}) {
        Image im{37, 23, 4, std::vector<double>(37 * 23 * 4, 0.25)};
        for (int c = 0; c < 4; ++c)
            im.v[(std::size_t(p.second) * 37 + std::size_t(p.first)) * 4 + std::size_t(c)] = 1.0;
        const Section sec(build(im).section);
        const detail::RasterBlocked rb = sec.view();
        const ExactTable ref(im, 16);
        for (int i0 = 0; i0 <= 37; i0 += 3)
            for (int j0 = 0; j0 <= 23; j0 += 2)
                for (int i1 = i0 + 1; i1 <= 37; i1 += 5)
                    for (int j1 = j0 + 1; j1 <= 23; j1 += 4) {
                        std::int64_t got[4];
                        ASSERT_TRUE(rb.block_sums(i0, j0, i1, j1, got));
                        for (int c = 0; c < 4; ++c) ASSERT_EQ(got[c], ref.sum(i0, j0, i1, j1, c));
                    }
        const Rgba t = rb.texel(p.first, p.second);
        EXPECT_EQ(t.r, 1.0);
        EXPECT_EQ(rb.texel(p.first == 0 ? 1 : 0, 0).r, 0.25);
    }
}

/// Row prefixes (Green's theorem's input): differences along a row are row sums.
TEST(FixedGridCases, RowPrefixDifferencesAreRowSums) {
    const Image im = random_image(53, 40, 3, 8);
    const Section sec(build(im).section);
    const detail::RasterBlocked rb = sec.view();
    const ExactTable ref(im, 16);
    for (int j = 0; j < 40; ++j)
        for (int i0 = 0; i0 <= 53; i0 += 4)
            for (int i1 = i0; i1 <= 53; i1 += 7) {
                std::int64_t a[4], b[4];
                rb.row_prefix(i0, j, a);
                rb.row_prefix(i1, j, b);
                for (int c = 0; c < 3; ++c) ASSERT_EQ(b[c] - a[c], ref.sum(i0, j, i1, j + 1, c));
            }
}

/// The decoded-block cache (raster_blocked.cpp, one per thread, 8 x 8 slots by block
/// position) must never answer one table's query with another table's block, nor with a
/// block evicted by the same query: two tables of one shape but different texels, queried
/// alternately, a table replaced by another in the same storage, lattices whose blocks are
/// 8 apart (one slot), and two threads at once; every sum against the brute-force table.
TEST(FixedGridCases, DecodedBlocksStayWithTheirTable) {
    const int W = 300, H = 200, C = 3;
    const Image ia = random_image(W, H, C, 71), ib = random_image(W, H, C, 72);
    const ExactTable ra(ia, 16), rb(ib, 16);
    auto check = [&](const detail::RasterBlocked& t, const ExactTable& ref, int i0, int j0, int i1,
                     int j1) {
        std::int64_t got[4];
        if (!t.block_sums(i0, j0, i1, j1, got)) return false;
        for (int c = 0; c < C; ++c)
            if (got[c] != ref.sum(i0, j0, i1, j1, c)) return false;
        // The same rectangle as an integral over whole texels, through integrate_axes.
        const Rgba g =
            t.integrate({double(i0) / W, double(j0) / H, double(i1) / W, double(j1) / H});
        const double area = double(i1 - i0) * double(j1 - j0) / (double(W) * H);
        return std::fabs(g.r / area - double(ref.sum(i0, j0, i1, j1, 0)) / 65536.0 /
                                          (double(i1 - i0) * (j1 - j0))) < 1e-12;
    };
    // Queries alternate between a (reference fa) and b (fb).
    auto queries = [&](const detail::RasterBlocked& a, const ExactTable& fa,
                       const detail::RasterBlocked& b, const ExactTable& fb, std::uint64_t seed) {
        std::mt19937_64 rng(seed);
        std::uniform_int_distribution<int> ux(0, W), uy(0, H);
        for (int k = 0; k < 2000; ++k) {
            int i0 = ux(rng), i1 = ux(rng), j0 = uy(rng), j1 = uy(rng);
            if (k % 3 == 0) i1 = std::min(W, i0 + 128 + 1), j1 = std::min(H, j0 + 128 + 1);
            if (i0 > i1) std::swap(i0, i1);
            if (j0 > j1) std::swap(j0, j1);
            if (i0 == i1 || j0 == j1) continue;
            if (!check(a, fa, i0, j0, i1, j1) || !check(b, fb, i0, j0, i1, j1)) return k;
        }
        return -1;
    };
    const Section sa(build(ia).section), sb(build(ib).section);
    const detail::RasterBlocked va = sa.view(), vb = sb.view();
    EXPECT_EQ(queries(va, ra, vb, rb, 1), -1);
    // Blocks 0, 1 and 8 on both axes in one lattice: texels 15..16 and 8 blocks further.
    for (int d : {0, 1, 2})
        for (int e : {0, 1})
            EXPECT_TRUE(check(va, ra, 15 + d, 15 + e, 15 + 8 * 16 + d, 15 + 8 * 16 + e));
    std::thread other([&] { EXPECT_EQ(queries(vb, rb, va, ra, 2), -1); });
    EXPECT_EQ(queries(va, ra, vb, rb, 3), -1);
    other.join();
    // A table replaced by another of the same shape (its storage likely reused).
    for (int round = 0; round < 3; ++round) {
        const Image im = random_image(W, H, C, 100u + unsigned(round));
        const ExactTable ref(im, 16);
        const Section s(build(im).section);
        const detail::RasterBlocked v = s.view();
        EXPECT_TRUE(check(v, ref, 3, 4, 250, 190)) << "round " << round;
        EXPECT_TRUE(check(v, ref, 17, 17, 18, 18)) << "round " << round;
    }
}

/// Same bytes for the same input, whatever the thread count (tbb arena of 1 vs default).
TEST(FixedGridCases, Deterministic) {
    const Image im = random_image(100, 90, 4, 3);
    const std::vector<std::uint8_t> a = build(im).section;
    std::vector<std::uint8_t> b;
    tbb::task_arena one(1);
    one.execute([&] { b = build(im).section; });
    EXPECT_EQ(a, b);
}

/// The size claim behind SPEC.md 3.6: worst-case full-range noise stays under 3.5 bytes per
/// texel and channel (the 8-bit budget), smooth content far under it.
TEST(FixedGridCases, BytesPerTexel) {
    const Image noise = random_image(256, 256, 4, 11);
    const double noisy = double(build(noise).section.size()) / (256.0 * 256 * 4);
    Image smooth{256, 256, 4, std::vector<double>(256 * 256 * 4)};
    for (int j = 0; j < 256; ++j)
        for (int i = 0; i < 256; ++i)
            for (int c = 0; c < 4; ++c)
                smooth.v[(std::size_t(j) * 256 + std::size_t(i)) * 4 + std::size_t(c)] =
                    0.5 + 0.4 * std::sin(i * 0.05 + c) * std::cos(j * 0.03);
    const double gentle = double(build(smooth).section.size()) / (256.0 * 256 * 4);
    std::printf("bytes per texel and channel: noise %.3f, smooth %.3f\n", noisy, gentle);
    EXPECT_LT(noisy, 3.5);
    EXPECT_LT(gentle, noisy);
}

/// Layout 1 (bit-packed predictors, written since issue 11) and layout 0 (the first RBLK
/// files' i64 predictor arrays, SPEC.md 3.6.2) store the same values: both pass the reader,
/// every whole-texel sum equals the brute-force table (fixed grid) or the other layout's
/// (per-block grids) bit for bit, integrals are identical, and layout 1 is smaller.
TEST(Layouts, WordsLayoutStillReadsTheSame) {
    std::mt19937 rng(8);
    for (const int c : {1, 2, 3, 4})
        for (const bool shifted : {false, true}) {
            const Image im = shifted ? random_image(45, 37, c, 30u + unsigned(c), -2.0, 20.0)
                                     : random_image(45, 37, c, 40u + unsigned(c));
            packer::BlockedGrid grid;
            if (shifted) grid = packer::blocked_grid_for(fmt::SourceFormat::half, 45 * 37, 20.0);
            packer::BlockedGrid words = grid;
            words.layout = fmt::RBLK_LAYOUT_WORDS;
            const Section a(build(im, grid).section), b(build(im, words).section);
            std::string error;
            ASSERT_TRUE(fmt::check_rblk(a.data(), a.size, 0, &error)) << error;
            ASSERT_TRUE(fmt::check_rblk(b.data(), b.size, 0, &error)) << error;
            EXPECT_EQ(fmt::rblk_record(a.data()).layout, fmt::RBLK_LAYOUT_PACKED);
            EXPECT_EQ(fmt::rblk_record(b.data()).layout, fmt::RBLK_LAYOUT_WORDS);
            EXPECT_LT(a.size, b.size);
            const detail::RasterBlocked va = a.view(), vb = b.view();
            const ExactTable exact(im, 16);
            for (int n = 0; n < 300; ++n) {
                int i0 = int(rng() % 46), i1 = int(rng() % 46), j0 = int(rng() % 38),
                    j1 = int(rng() % 38);
                if (i0 > i1) std::swap(i0, i1);
                if (j0 > j1) std::swap(j0, j1);
                std::int64_t sa[4], sb[4];
                ASSERT_TRUE(va.block_sums(i0, j0, i1, j1, sa));
                ASSERT_TRUE(vb.block_sums(i0, j0, i1, j1, sb));
                for (int k = 0; k < c; ++k) {
                    ASSERT_EQ(sa[k], sb[k]) << c << " channels, shifted " << shifted;
                    if (!shifted) {
                        ASSERT_EQ(sa[k], exact.sum(i0, j0, i1, j1, k));
                    }
                }
                const double u0 = double(rng() % 1000) / 1000,
                             u1 = u0 + double(rng() % 1000) / 4000;
                const double v0 = double(rng() % 1000) / 1000,
                             v1 = v0 + double(rng() % 1000) / 4000;
                const Rgba ra = va.integrate({u0, v0, std::min(u1, 1.0), std::min(v1, 1.0)});
                const Rgba rb = vb.integrate({u0, v0, std::min(u1, 1.0), std::min(v1, 1.0)});
                ASSERT_EQ(ra.r, rb.r);
                ASSERT_EQ(ra.g, rb.g);
                ASSERT_EQ(ra.b, rb.b);
                ASSERT_EQ(ra.a, rb.a);
            }
        }
}

/// Per-block shift grids: HDR and negative values (half: locals <= 24 bits, float <= 32).
TEST(BlockShiftGrid, TexelsWithinTheirBlockGridAndSumsExact) {
    for (const fmt::SourceFormat f : {fmt::SourceFormat::half, fmt::SourceFormat::f32}) {
        Image im = random_image(45, 37, 4, 21, -2.0, 20.0);
        for (int i = 0; i < 16; ++i) im.v[std::size_t(i) * 4] = 1e-4 * i;  // tiny next to big
        double max_abs = 0;
        for (double x : im.v) max_abs = std::max(max_abs, std::fabs(x));
        const packer::BlockedGrid g = packer::blocked_grid_for(f, 45 * 37, max_abs);
        ASSERT_GE(g.fraction_bits, 0);
        const packer::BlockedTable t = build(im, g);
        const Section sec(t.section);
        const detail::RasterBlocked rb = sec.view();
        ASSERT_TRUE(rb.valid());
        // Bound (SPEC.md 3.6): half the block's grid, at most max(2^-(S+1), M 2^(10 - L)) for
        // a block of largest magnitude M.
        const double L = g.max_local_bits;
        for (int j = 0; j < 37; ++j)
            for (int i = 0; i < 45; ++i)
                for (int c = 0; c < 4; ++c) {
                    double m = 0;
                    for (int y = j / 16 * 16; y < std::min(37, j / 16 * 16 + 16); ++y)
                        for (int x = i / 16 * 16; x < std::min(45, i / 16 * 16 + 16); ++x)
                            m = std::max(m, std::fabs(im.at(x, y, c)));
                    const double bound = std::max(std::ldexp(1.0, -(g.fraction_bits + 1)),
                                                  m * std::ldexp(1.0, int(10 - L)));
                    std::int64_t s[4];
                    ASSERT_TRUE(rb.block_sums(i, j, i + 1, j + 1, s));
                    const double stored = std::ldexp(double(s[c]), -g.fraction_bits);
                    ASSERT_LE(std::fabs(stored - im.at(i, j, c)), bound)
                        << "texel " << i << "," << j << " channel " << c;
                }
        // Sums of rectangles are the sums of the texels read back, exactly.
        std::mt19937_64 rng(4);
        for (int k = 0; k < 300; ++k) {
            int i0 = int(rng() % 46), i1 = int(rng() % 46), j0 = int(rng() % 38),
                j1 = int(rng() % 38);
            if (i0 > i1) std::swap(i0, i1);
            if (j0 > j1) std::swap(j0, j1);
            std::int64_t whole[4], sum[4] = {0, 0, 0, 0}, one[4];
            ASSERT_TRUE(rb.block_sums(i0, j0, i1, j1, whole));
            for (int j = j0; j < j1; ++j)
                for (int i = i0; i < i1; ++i) {
                    rb.block_sums(i, j, i + 1, j + 1, one);
                    for (int c = 0; c < 4; ++c) sum[c] += one[c];
                }
            for (int c = 0; c < 4; ++c) ASSERT_EQ(whole[c], sum[c]);
        }
        std::printf("%s grid: S %d, max deviation %.3g\n",
                    f == fmt::SourceFormat::half ? "half" : "f32", g.fraction_bits,
                    t.max_deviation);
    }
}

/// Absent blocks: queries inside present blocks are unaffected; touching an absent one fails.
TEST(Collapse, AbsentBlocksAreNeverRead) {
    const Image im = random_image(48, 32, 2, 5);
    std::vector<std::uint8_t> present(3 * 2, 1);
    present[1] = 0;  // block (1, 0)
    const Section full(build(im).section), part(build(im, {}, present).section);
    EXPECT_LT(part.size, full.size);
    const detail::RasterBlocked a = full.view(), b = part.view();
    std::int64_t x[4], y[4];
    ASSERT_TRUE(b.block_sums(0, 0, 16, 32, y));  // block column 0 only
    ASSERT_TRUE(a.block_sums(0, 0, 16, 32, x));
    EXPECT_EQ(x[0], y[0]);
    ASSERT_TRUE(b.block_sums(32, 3, 48, 32, y));  // block column 2, below absent (1, 0)
    ASSERT_TRUE(a.block_sums(32, 3, 48, 32, x));
    EXPECT_EQ(x[1], y[1]);
    EXPECT_FALSE(b.block_sums(10, 0, 20, 5, y));
}

}  // namespace
}  // namespace areal::test
