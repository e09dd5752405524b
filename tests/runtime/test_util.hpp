// Shared helpers of the runtime tests: random rectangles, calling the library, comparing.
#pragma once

#include "packed_texture_fixture.hpp"
#include "reference.hpp"

#include <areal/areal.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace areal::test {

/// The accuracy requirement on mean colours (channels in [0,1]). Why it holds with a
/// wide margin: the table stores each texel rounded to 2^-s (SPEC.md 3.3), an error of at
/// most 2^-(s+1) per texel, and a mean over any region is a convex combination of texels, so
/// it is within 2^-(s+1) <= 2^-41 ~ 4.5e-13 of the reference for the images here (s = 40);
/// the remaining error is double rounding in a handful of products and sums, ~1e-15
/// relative. 1e-6 is the requirement; the tests also print the largest error they saw.
/// Errors are compared on the mean colour, integral / area: for a 1e-9-texel rectangle the
/// integral itself is ~1e-15 and any absolute bound on it would be vacuous.
inline constexpr double MEAN_TOLERANCE = 1e-6;

/// The tighter bound the design itself promises, asserted beside the requirement so that a
/// precision slip far below 1e-6 (a partial-texel weight taken as a difference of rounded
/// texel coordinates costs ~1e-7 on a 1e-9-texel rectangle) still fails: the fixed-point
/// step 2^-(s+1) for a W x H image of values in [0,1] (s as SPEC.md 3.3 and the fixture
/// choose it), plus 1e-14 for double rounding (a few dozen operations, 2^-53 relative each,
/// on values <= 1).
inline double fixed_point_bound(int w, int h) {
    return std::ldexp(1.0, -(spec_fraction_bits(w, h, 1.0) + 1)) + 1e-14;
}

struct Rect {
    double u0, v0, u1, v1;
};

inline std::string describe(const Rect& r) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "[%.17g, %.17g] x [%.17g, %.17g]", r.u0, r.u1, r.v0, r.v1);
    return buf;
}

/// One interval of an axis with `n` texels: log-uniform length from 1e-9 texel to
/// `max_tiles` tiles, starting in [-lo_range, lo_range]; one in five straddles a texel line
/// (the case where a careless partial-texel weight loses its precision).
inline void random_interval(std::mt19937_64& rng, int n, double max_tiles, double range, double* a,
                            double* b) {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double lmin = std::log(1e-9 / n), lmax = std::log(max_tiles);
    const double len = std::exp(lmin + (lmax - lmin) * u01(rng));
    double start = (2 * u01(rng) - 1) * range;
    if (u01(rng) < 0.2) {
        const double line = std::floor(start * n) / n;  // a texel line near start
        start = line - len * u01(rng);
    }
    *a = start;
    *b = start + len;
    if (!(*b > *a)) *b = std::nextafter(*a, 1e300);
}

inline Rect random_rect(std::mt19937_64& rng, int w, int h, double max_tiles, double range) {
    Rect r;
    random_interval(rng, w, max_tiles, range, &r.u0, &r.u1);
    random_interval(rng, h, max_tiles, range, &r.v0, &r.v1);
    return r;
}

/// The library's result, asserting success.
inline AreaIntegral lib_rect(const Texture& t, const Rect& r, const SampleOptions& o = {}) {
    AreaIntegral out;
    Error e;
    const Status s = t.integrate_rect(r.u0, r.v0, r.u1, r.v1, o, &out, &e);
    EXPECT_EQ(s, Status::ok) << describe(r) << ": " << e.message;
    return out;
}

/// Largest channel difference of the mean colours (infinite if any is NaN).
inline double mean_error(const AreaIntegral& got, const RefResult& ref) {
    double worst = 0;
    for (int c = 0; c < 4; ++c) {
        const double m = channel(got.integral, c) / got.area;
        const double d = std::fabs(m - ref.mean(c));
        if (std::isnan(d)) return HUGE_VAL;  // NaN must fail a "<=" check, not vanish in max
        worst = std::max(worst, d);
    }
    return worst;
}

}  // namespace areal::test
