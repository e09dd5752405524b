#include "heatmap.hpp"

#include "bitmap_font.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace areal::view {

double rmse(const Frame& a, const Frame& b) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("rmse: frames of different sizes");
    double sum = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) {
        const double d = double(a.rgb[i]) - double(b.rgb[i]);
        sum += d * d;
    }
    return a.rgb.empty() ? 0 : std::sqrt(sum / double(a.rgb.size()));
}

void heat_colour(double t, float rgb[3]) {
    // Black, violet, red, yellow, white: monotone in luminance, so the map reads in grey too.
    static const float STOPS[5][3] = {
        {0, 0, 0}, {0.25f, 0.0f, 0.45f}, {0.85f, 0.05f, 0.05f}, {1.0f, 0.85f, 0.0f}, {1, 1, 1}};
    t = std::clamp(t, 0.0, 1.0) * 4;
    const int k = std::min(3, int(t));
    const float f = float(t - k);
    for (int c = 0; c < 3; ++c) rgb[c] = STOPS[k][c] + f * (STOPS[k + 1][c] - STOPS[k][c]);
}

void draw_label(Frame& frame, const std::string& text, int x, int y, int scale) {
    auto put = [&](int px, int py, float v) {
        if (px < 0 || py < 0 || px >= frame.width || py >= frame.height) return;
        float* p = frame.at(px, py);
        p[0] = p[1] = p[2] = v;
    };
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            draw_text(text, x + dx, y + dy, scale, [&](int px, int py) { put(px, py, 0.0f); });
    draw_text(text, x, y, scale, [&](int px, int py) { put(px, py, 1.0f); });
}

HeatMap heat_map(const Frame& frame, const Frame& reference, double scale) {
    HeatMap h;
    h.rmse = rmse(frame, reference);
    std::vector<double> diff(std::size_t(frame.width) * std::size_t(frame.height));
    for (std::size_t p = 0; p < diff.size(); ++p) {
        double d = 0;
        for (std::size_t c = 0; c < 3; ++c)
            d = std::max(
                d, std::fabs(double(frame.rgb[3 * p + c]) - double(reference.rgb[3 * p + c])));
        diff[p] = d;
        h.max_diff = std::max(h.max_diff, d);
    }
    h.scale = scale > 0 ? scale : (h.max_diff > 0 ? h.max_diff : 1);
    h.image.width = frame.width;
    h.image.height = frame.height;
    h.image.rgb.resize(frame.rgb.size());
    for (std::size_t p = 0; p < diff.size(); ++p)
        heat_colour(diff[p] / h.scale, &h.image.rgb[3 * p]);
    // The legend: the ramp along the bottom, labelled 0 and the scale.
    const int bar_h = std::max(4, frame.height / 40);
    const int y0 = frame.height - bar_h;
    for (int y = std::max(0, y0); y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x)
            heat_colour(frame.width > 1 ? double(x) / (frame.width - 1) : 0, h.image.at(x, y));
    const int s = frame.width >= 512 ? 2 : 1;
    char label[64];
    std::snprintf(label, sizeof label, "%.3g", h.scale);
    const int ty = y0 - GLYPH_H * s - 3;
    draw_label(h.image, "0", 2, ty, s);
    draw_label(h.image, label, frame.width - text_width(label, s) - 2, ty, s);
    return h;
}

}  // namespace areal::view
