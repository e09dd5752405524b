// wrap_axis on its own (compiled into this test: libareal hides its internals): the pieces'
// invariants, their lengths, and the exact splitting of integer parts.
#include "wrap_axis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace areal::detail {
namespace {

const Wrap ALL[4] = {Wrap::periodic, Wrap::clamp, Wrap::mirror, Wrap::border};

/// Length the pieces stand for, in long double (the sum of weight * (hi - lo)), using the
/// exact form of shifted pieces.
long double total_length(const AxisPieces& p) {
    long double sum = 0;
    for (int i = 0; i < p.count; ++i) {
        const AxisPiece& x = p.piece[i];
        if (x.shifted) sum += (long double)x.plane_hi - (long double)x.plane_lo;
        else sum += (long double)x.weight * ((long double)x.hi - (long double)x.lo);
    }
    return sum;
}

// At most three pieces, each non-empty, inside [0,1], with positive weight, and together as
// long as the interval (relative 1e-15: each weight is a rounded count, ratio or quotient).
TEST(WrapAxis, PiecesCoverTheIntervalExactlyOnce) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (Wrap w : ALL)
        for (int k = 0; k < 20000; ++k) {
            const double a = (u01(rng) - 0.5) * std::pow(10.0, 6 * u01(rng));
            const double b = a + std::pow(10.0, -12 + 18 * u01(rng));
            if (!(b > a)) continue;  // the length vanished in a + length
            const AxisPieces p = wrap_axis(a, b, w, 1.0 / 7);
            ASSERT_GE(p.count, 1);
            ASSERT_LE(p.count, 3);
            for (int i = 0; i < p.count; ++i) {
                const AxisPiece& x = p.piece[i];
                EXPECT_GE(x.lo, 0.0);
                EXPECT_LE(x.hi, 1.0);
                EXPECT_LT(x.lo, x.hi);
                EXPECT_GT(x.weight, 0.0);
                EXPECT_TRUE(!x.outside || w == Wrap::border);
                EXPECT_TRUE(!x.shifted || w == Wrap::periodic);
            }
            const long double len = (long double)b - (long double)a;
            EXPECT_NEAR(double(total_length(p) / len), 1.0, 1e-15) << a << " " << b;
        }
}

// Whole tiles are one piece however many there are.
TEST(WrapAxis, ManyTilesAreOnePiece) {
    for (Wrap w : {Wrap::periodic, Wrap::mirror}) {
        const AxisPieces p = wrap_axis(-0.25, 1e6 + 0.5, w, 1);
        ASSERT_EQ(p.count, 3);
        EXPECT_EQ(p.piece[1].lo, 0.0);
        EXPECT_EQ(p.piece[1].hi, 1.0);
        EXPECT_EQ(p.piece[1].weight, 1e6);  // tiles 0 .. 10^6 - 1
    }
}

// 1e7 + f gives the same pieces as f, bit for bit, when 1e7 + f is a double (f a multiple of
// 2^-29, the ulp at 1e7): the integer part is split off exactly.
TEST(WrapAxis, IntegerPartsSplitOffExactly) {
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<std::int64_t> frac(0, (std::int64_t(1) << 29) - 1);
    for (Wrap w : {Wrap::periodic, Wrap::mirror})
        for (int k = 0; k < 2000; ++k) {
            double f0 = std::ldexp(double(frac(rng)), -29), f1 = std::ldexp(double(frac(rng)), -29);
            if (f0 > f1) std::swap(f0, f1);
            const double extra = k % 2 ? 5 : 0;
            const AxisPieces near = wrap_axis(f0, f1 + extra, w, 1);
            const AxisPieces far = wrap_axis(1e7 + f0, 1e7 + f1 + extra, w, 1);
            ASSERT_EQ(near.count, far.count);
            for (int i = 0; i < near.count; ++i) {
                EXPECT_EQ(near.piece[i].lo, far.piece[i].lo);
                EXPECT_EQ(near.piece[i].hi, far.piece[i].hi);
                EXPECT_EQ(near.piece[i].weight, far.piece[i].weight);
            }
        }
}

// Just left of 0 the tile coordinate 1 + x is not a double: the piece carries its exact plane
// coordinates, and its rounded form keeps the length through its weight.
TEST(WrapAxis, PiecesJustLeftOfZeroKeepTheirLength) {
    const double a = -3e-12, b = -1e-12;
    const AxisPieces p = wrap_axis(a, b, Wrap::periodic, 1);
    ASSERT_EQ(p.count, 1);
    EXPECT_TRUE(p.piece[0].shifted);
    EXPECT_EQ(p.piece[0].plane_lo, a);
    EXPECT_EQ(p.piece[0].plane_hi, b);
    EXPECT_NEAR(p.piece[0].weight * (p.piece[0].hi - p.piece[0].lo), b - a, 1e-15 * (b - a));
    // So tiny that 1 + x rounds to 1: still a piece, of the right length.
    const AxisPieces q = wrap_axis(-2e-20, -1e-20, Wrap::periodic, 1);
    ASSERT_EQ(q.count, 1);
    EXPECT_NEAR(q.piece[0].weight * (q.piece[0].hi - q.piece[0].lo), 1e-20, 1e-35);
    // Mirror reflects tile -1, where -x is exact: no shift needed.
    const AxisPieces m = wrap_axis(a, b, Wrap::mirror, 1);
    ASSERT_EQ(m.count, 1);
    EXPECT_FALSE(m.piece[0].shifted);
    EXPECT_EQ(m.piece[0].lo, -b);
    EXPECT_EQ(m.piece[0].hi, -a);
}

TEST(WrapAxis, ClampStretchesTheEdgeBand) {
    const AxisPieces p = wrap_axis(-2.0, 3.0, Wrap::clamp, 0.25);
    ASSERT_EQ(p.count, 3);
    EXPECT_EQ(p.piece[0].lo, 0.0);
    EXPECT_EQ(p.piece[0].hi, 0.25);
    EXPECT_EQ(p.piece[0].weight, 8.0);  // 2 units of the first quarter
    EXPECT_EQ(p.piece[1].lo, 0.0);
    EXPECT_EQ(p.piece[1].hi, 1.0);
    EXPECT_EQ(p.piece[2].lo, 0.75);
    EXPECT_EQ(p.piece[2].weight, 8.0);
}

TEST(WrapAxis, BorderFlagsTheOutside) {
    const AxisPieces p = wrap_axis(-2.0, 0.5, Wrap::border, 0.25);
    ASSERT_EQ(p.count, 2);
    EXPECT_TRUE(p.piece[0].outside);
    EXPECT_EQ(p.piece[0].weight * (p.piece[0].hi - p.piece[0].lo), 2.0);
    EXPECT_FALSE(p.piece[1].outside);
    EXPECT_EQ(p.piece[1].hi, 0.5);
}

TEST(WrapAxis, EmptyAndInvalidIntervalsHaveNoPieces) {
    for (Wrap w : ALL) {
        EXPECT_EQ(wrap_axis(0.5, 0.5, w, 1).count, 0);
        EXPECT_EQ(wrap_axis(0.5, 0.25, w, 1).count, 0);
        EXPECT_EQ(wrap_axis(std::nan(""), 1, w, 1).count, 0);
        EXPECT_EQ(wrap_axis(0, HUGE_VAL, w, 1).count, 0);
    }
}

}  // namespace
}  // namespace areal::detail

namespace areal::detail {
namespace {

// floor_exact, ceil_exact and odd_integer (the library-call-free forms the hot paths use)
// against std::floor, std::ceil and std::fmod: bit-identical results (the sign of zero
// included) on the values where they could differ: zeros, halves, integers and their
// neighbours, the ends of the exactly-truncated range (2^52), beyond it, infinities, and
// random values of every magnitude.
TEST(ExactRounding, FloorCeilParityEqualTheLibrary) {
    std::vector<double> xs = {0.0,
                              -0.0,
                              0.5,
                              -0.5,
                              1.0,
                              -1.0,
                              2.5,
                              -2.5,
                              1e-300,
                              -1e-300,
                              4503599627370495.5,
                              -4503599627370495.5,
                              4503599627370496.0,
                              -4503599627370496.0,
                              9007199254740993.0,
                              1e300,
                              -1e300,
                              HUGE_VAL,
                              -HUGE_VAL};
    for (double k : {1.0, 2.0, 3.0, 1e7, 2147483648.0, 9.2e18}) {
        for (double x : {k, -k}) {
            xs.push_back(x);
            xs.push_back(std::nextafter(x, HUGE_VAL));
            xs.push_back(std::nextafter(x, -HUGE_VAL));
        }
    }
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int n = 0; n < 20000; ++n) xs.push_back(u(rng) * std::ldexp(1.0, int(n % 140) - 70));
    auto same = [](double a, double b) { return a == b && std::signbit(a) == std::signbit(b); };
    for (double x : xs) {
        EXPECT_TRUE(same(floor_exact(x), std::floor(x))) << x;
        EXPECT_TRUE(same(ceil_exact(x), std::ceil(x))) << x;
        const double t = std::floor(x);
        if (std::isfinite(t)) {
            EXPECT_EQ(odd_integer(t), std::fabs(std::fmod(t, 2.0)) == 1.0) << t;
        }
    }
}

}  // namespace
}  // namespace areal::detail
