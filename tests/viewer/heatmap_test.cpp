// The heat-map (--heatmap, the window's H): per pixel the largest |difference| over R, G, B
// through a ramp from black (0) to white (the scale), the ramp and its two labels along the
// bottom. Checked on frames with hand-placed differences whose right colours are known.
#include "heatmap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace areal::view {
namespace {

Frame flat(int w, int h, float v) {
    Frame f;
    f.width = w;
    f.height = h;
    f.rgb.assign(3 * std::size_t(w) * std::size_t(h), v);
    return f;
}

double luminance(const float* c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

TEST(HeatMap, RampRunsBlackToWhiteMonotoneInLuminance) {
    float c[3];
    heat_colour(0, c);
    EXPECT_EQ(c[0], 0.0f);
    EXPECT_EQ(c[1], 0.0f);
    EXPECT_EQ(c[2], 0.0f);
    heat_colour(1, c);
    EXPECT_FLOAT_EQ(c[0], 1.0f);
    EXPECT_FLOAT_EQ(c[1], 1.0f);
    EXPECT_FLOAT_EQ(c[2], 1.0f);
    double last = -1;
    for (int k = 0; k <= 400; ++k) {
        heat_colour(k / 400.0, c);
        const double y = luminance(c);
        EXPECT_GT(y, last) << k;  // reads in grey too: strictly brighter along the ramp
        last = y;
    }
    heat_colour(-3, c);  // clamped
    EXPECT_EQ(luminance(c), 0.0);
}

TEST(HeatMap, PixelsShowTheLargestChannelDifferenceOverTheScale) {
    const int W = 200, H = 100;
    const Frame ref = flat(W, H, 0.5f);
    Frame f = ref;
    f.at(150, 20)[1] = 0.7f;  // +0.2 in green
    f.at(50, 30)[0] = 0.4f;   // -0.1 in red
    f.at(50, 30)[2] = 0.45f;  // -0.05 in blue: the pixel shows the larger, 0.1
    const HeatMap h = heat_map(f, ref);
    EXPECT_NEAR(h.max_diff, 0.2, 1e-6);
    EXPECT_NEAR(h.scale, 0.2, 1e-6);  // default: the frame's own maximum
    const double n = 3.0 * W * H;
    EXPECT_NEAR(h.rmse, std::sqrt((0.04 + 0.01 + 0.0025) / n), 1e-7);
    EXPECT_NEAR(h.rmse, rmse(f, ref), 1e-12);
    // The maximum is white, no difference black, 0.1 of 0.2 the ramp's middle (red).
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(h.image.at(150, 20)[c], 1.0, 1e-5);
        EXPECT_EQ(h.image.at(10, 10)[c], 0.0f);
    }
    float mid[3];
    heat_colour(0.5, mid);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(h.image.at(50, 30)[c], mid[c], 1e-5);

    // A fixed scale: 0.2 of 0.4 is the middle, 0.1 a quarter.
    const HeatMap fixed = heat_map(f, ref, 0.4);
    EXPECT_DOUBLE_EQ(fixed.scale, 0.4);
    EXPECT_NEAR(fixed.max_diff, 0.2, 1e-6);
    float quarter[3];
    heat_colour(0.25, quarter);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(fixed.image.at(150, 20)[c], mid[c], 1e-5);
        EXPECT_NEAR(fixed.image.at(50, 30)[c], quarter[c], 1e-5);
    }
    // A difference beyond a fixed scale saturates at white.
    const HeatMap small = heat_map(f, ref, 0.05);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(small.image.at(150, 20)[c], 1.0, 1e-5);
}

TEST(HeatMap, LegendRampAndLabelsAlongTheBottom) {
    const int W = 240, H = 120;
    const Frame ref = flat(W, H, 0.25f);
    Frame f = ref;
    f.at(5, 5)[0] = 0.5f;
    const HeatMap h = heat_map(f, ref);
    // The bar: the ramp from left to right on the bottom rows, brighter along x.
    const int bar = H - 1;
    EXPECT_EQ(luminance(h.image.at(0, bar)), 0.0);
    EXPECT_NEAR(luminance(h.image.at(W - 1, bar)), 1.0, 1e-5);
    for (int x = 1; x < W; ++x)
        EXPECT_GE(luminance(h.image.at(x, bar)), luminance(h.image.at(x - 1, bar))) << x;
    // Labels "0" (left) and the scale (right), white on a dark outline, just above the bar,
    // in what is otherwise black (no difference there).
    auto white_in = [&](int x0, int x1) {
        int n = 0;
        for (int y = H / 2; y < H - std::max(4, H / 40); ++y)
            for (int x = x0; x < x1; ++x)
                n += h.image.at(x, y)[0] == 1.0f && h.image.at(x, y)[1] == 1.0f;
        return n;
    };
    EXPECT_GT(white_in(0, 12), 5);
    EXPECT_GT(white_in(W - 40, W), 10);
    EXPECT_EQ(white_in(60, 180), 0);  // nothing drawn between them
}

TEST(HeatMap, FramesOfDifferentSizesAreRefused) {
    EXPECT_THROW(heat_map(flat(4, 4, 0), flat(4, 5, 0)), std::invalid_argument);
    EXPECT_THROW(rmse(flat(4, 4, 0), flat(5, 4, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace areal::view
