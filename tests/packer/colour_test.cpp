// The sRGB curves against high-precision values of the IEC 61966-2-1 formula and against the
// test's own independent implementation.
#include "packer_test_util.hpp"

#include <areal/packer/colour.hpp>

namespace areal::packer::test {
namespace {

TEST(Colour, EotfAgainstHighPrecisionValues) {
    // Reference values from the formula evaluated with 30 significant digits (mpmath).
    // Tolerance 2e-16: about one double ulp at these magnitudes.
    EXPECT_EQ(srgb_eotf(0.0), 0.0);
    EXPECT_EQ(srgb_eotf(1.0), 1.0);
    EXPECT_NEAR(srgb_eotf(0.5), 0.214041140482232442403080352478, 2e-16);
    EXPECT_NEAR(srgb_eotf(128.0 / 255.0), 0.215860500113899163761817647393, 2e-16);
    EXPECT_NEAR(srgb_eotf(200.0 / 255.0), 0.577580440429650479055561350184, 2e-16);
    EXPECT_NEAR(srgb_eotf(10.0 / 255.0), 0.00303526983548837491653007952407, 2e-18);
    // Odd symmetry for extended-range inputs.
    EXPECT_EQ(srgb_eotf(-0.5), -srgb_eotf(0.5));
}

TEST(Colour, EotfMatchesIndependentImplementationOnEveryCode) {
    // Every 8- and 16-bit code. The two implementations evaluate the power differently
    // (std::pow vs exp(2.4 log x); the latter amplifies log's rounding by 2.4 |log x| < 10),
    // so allow ten ulps: 2.5e-15 relative.
    for (int v = 0; v <= 255; ++v) {
        const double x = v / 255.0;
        EXPECT_NEAR(srgb_eotf(x), reference_eotf(x), 2.5e-15 * reference_eotf(x)) << v;
    }
    for (int v = 0; v <= 65535; ++v) {
        const double x = v / 65535.0;
        ASSERT_NEAR(srgb_eotf(x), reference_eotf(x), 2.5e-15 * reference_eotf(x)) << v;
    }
}

TEST(Colour, OetfInvertsEotf) {
    // Round trip error: a few ulps of the pow evaluations, 1e-14 absolute is ample.
    for (int k = 0; k <= 1000; ++k) {
        const double x = k / 1000.0;
        EXPECT_NEAR(srgb_oetf(srgb_eotf(x)), x, 1e-14) << x;
    }
    // The two segments meet where the standard says (continuity within 1e-7 is what the
    // rounded constants 0.04045 / 0.0031308 give).
    EXPECT_NEAR(srgb_eotf(0.04045), 0.04045 / 12.92, 1e-12);
    EXPECT_NEAR(std::pow((0.04045 + 0.055) / 1.055, 2.4), 0.04045 / 12.92, 1e-7);
    EXPECT_NEAR(srgb_oetf(0.0031308), 0.0031308 * 12.92, 1e-12);
}

}  // namespace
}  // namespace areal::packer::test
