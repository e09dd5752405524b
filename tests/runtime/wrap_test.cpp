// Every wrap mode, on each axis independently, against the brute-force reference, plus
// closed forms that pin down what each mode means.
#include "test_util.hpp"

#include <cstdio>

namespace areal::test {
namespace {

const char* wrap_name(Wrap w) {
    switch (w) {
        case Wrap::periodic: return "periodic";
        case Wrap::clamp: return "clamp";
        case Wrap::mirror: return "mirror";
        case Wrap::border: return "border";
    }
    return "?";
}

using WrapPair = std::tuple<Wrap, Wrap>;

class WrapVsBruteForce : public ::testing::TestWithParam<WrapPair> {};

// Rectangles from 1e-9 texel to 10^4 tiles, starting in [-6, 6]^2 so that they reach
// outside the unit texture on every side, on a non-power-of-two image.
TEST_P(WrapVsBruteForce, RandomRectanglesMatchBruteForce) {
    const auto [wu, wv] = GetParam();
    const int W = 19, H = 14;
    const Image img = random_image(W, H, 77);
    const PackedTexture p = make_texture(img);
    std::mt19937_64 rng(std::uint64_t(wu) * 4 + std::uint64_t(wv) + 100);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    SampleOptions o;
    o.wrap_u = wu;
    o.wrap_v = wv;
    const double alpha = u01(rng);
    o.border = {0.3 * alpha, 0.5 * alpha, 0.9 * alpha, alpha};
    double worst = 0;
    for (int k = 0; k < 300; ++k) {
        const Rect r = random_rect(rng, W, H, 1e4, 6.0);
        const AreaIntegral got = lib_rect(*p.texture, r, o);
        const RefResult ref = reference_rect(img, 4, r.u0, r.v0, r.u1, r.v1, o);
        const double err = mean_error(got, ref);
        EXPECT_LE(err, MEAN_TOLERANCE)
            << wrap_name(wu) << "/" << wrap_name(wv) << " " << describe(r);
        EXPECT_LE(err, fixed_point_bound(W, H))
            << wrap_name(wu) << "/" << wrap_name(wv) << " " << describe(r);
        worst = std::max(worst, err);
    }
    std::printf("[ info ] %s/%s: largest mean-colour error %.3g\n", wrap_name(wu), wrap_name(wv),
                worst);
}

INSTANTIATE_TEST_SUITE_P(
    AllModes, WrapVsBruteForce,
    ::testing::Combine(::testing::Values(Wrap::periodic, Wrap::clamp, Wrap::mirror, Wrap::border),
                       ::testing::Values(Wrap::periodic, Wrap::clamp, Wrap::mirror, Wrap::border)),
    [](const ::testing::TestParamInfo<WrapPair>& param_info) {
        return std::string(wrap_name(std::get<0>(param_info.param))) + "_" +
               wrap_name(std::get<1>(param_info.param));
    });

// A 4x1 image with columns 0.1, 0.2, 0.3, 0.4 (red) makes each mode's meaning explicit.
// Texel lines k/4 are exact doubles; 0.1 .. 0.4 are stored to 2^-41 ~ 4.5e-13 (s = 40):
// tolerance 1e-12.
class WrapClosedForm : public ::testing::Test {
  protected:
    void SetUp() override {
        Image img(4, 1);
        for (int i = 0; i < 4; ++i) {
            img.at(i, 0, 0) = 0.1 * (i + 1);
            img.at(i, 0, 3) = 1;
        }
        m_p = make_texture(img);
    }
    double mean_red(double u0, double u1, Wrap w, Rgba border = {}) const {
        SampleOptions o;
        o.wrap_u = w;
        o.border = border;
        const AreaIntegral r = lib_rect(*m_p.texture, {u0, 0.25, u1, 0.75}, o);
        return r.integral.r / r.area;
    }
    PackedTexture m_p;
};

TEST_F(WrapClosedForm, Periodic) {
    EXPECT_NEAR(mean_red(-0.25, 0.0, Wrap::periodic), 0.4, 1e-12);  // the last column
    EXPECT_NEAR(mean_red(1.0, 1.25, Wrap::periodic), 0.1, 1e-12);
    EXPECT_NEAR(mean_red(-7.0, 5.0, Wrap::periodic), 0.25, 1e-12);
}

TEST_F(WrapClosedForm, Mirror) {
    // Tile -1 is the reflection: its last quarter [-0.25, 0] is column 0.
    EXPECT_NEAR(mean_red(-0.25, 0.0, Wrap::mirror), 0.1, 1e-12);
    EXPECT_NEAR(mean_red(-1.0, -0.75, Wrap::mirror), 0.4, 1e-12);
    EXPECT_NEAR(mean_red(1.0, 1.25, Wrap::mirror), 0.4, 1e-12);   // tile 1 starts at column 3
    EXPECT_NEAR(mean_red(2.0, 2.25, Wrap::mirror), 0.1, 1e-12);   // tile 2 is the texture again
    EXPECT_NEAR(mean_red(0.75, 1.25, Wrap::mirror), 0.4, 1e-12);  // seamless across the edge
    EXPECT_NEAR(mean_red(-6.0, 6.0, Wrap::mirror), 0.25, 1e-12);
}

TEST_F(WrapClosedForm, Clamp) {
    EXPECT_NEAR(mean_red(-1000.0, -999.0, Wrap::clamp), 0.1, 1e-12);  // the edge column
    EXPECT_NEAR(mean_red(5.0, 1e6, Wrap::clamp), 0.4, 1e-12);
    // [-1, 1]: one unit of column 0, then the texture: (0.1 + 0.25) / 2.
    EXPECT_NEAR(mean_red(-1.0, 1.0, Wrap::clamp), (0.1 + 0.25) / 2, 1e-12);
    // [0.75, 3]: column 3 over 2.25 units.
    EXPECT_NEAR(mean_red(0.75, 3.0, Wrap::clamp), 0.4, 1e-12);
}

TEST_F(WrapClosedForm, Border) {
    const Rgba b{0.9, 0, 0, 1};
    EXPECT_NEAR(mean_red(-3.0, -1.0, Wrap::border, b), 0.9, 1e-12);
    EXPECT_NEAR(mean_red(1.0, 1.5, Wrap::border, b), 0.9, 1e-12);
    // [-1, 2]: one unit of texture (mean 0.25) and two of border.
    EXPECT_NEAR(mean_red(-1.0, 2.0, Wrap::border, b), (0.25 + 2 * 0.9) / 3, 1e-12);
    EXPECT_NEAR(mean_red(-1.0, 2.0, Wrap::border), 0.25 / 3, 1e-12);  // transparent black
}

}  // namespace
}  // namespace areal::test
