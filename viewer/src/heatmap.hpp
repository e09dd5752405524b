// The heat-map of one frame's difference from a reference (the exact mode): per pixel the
// largest absolute difference over R, G, B (linear), through a colour ramp from black (0) to
// white (the scale), with the ramp and its scale drawn along the bottom of the image.
#pragma once

#include "render.hpp"

namespace areal::view {

struct HeatMap {
    Frame image;
    double scale = 0;     ///< the difference shown as white
    double max_diff = 0;  ///< largest per-pixel difference
    double rmse = 0;      ///< over all pixels and the three channels
};

/// Root-mean-square difference over all pixels and channels (frames of equal size).
double rmse(const Frame& a, const Frame& b);

/// scale <= 0: the frame's own maximum difference.
HeatMap heat_map(const Frame& frame, const Frame& reference, double scale = 0);

/// The ramp at t in [0, 1], linear RGB.
void heat_colour(double t, float rgb[3]);

/// Draws `text` in white with a dark outline into a frame (clipped), for labels.
void draw_label(Frame& frame, const std::string& text, int x, int y, int scale);

}  // namespace areal::view
