// Rgba arithmetic shared by the walk, the tiling and the quad integral.
#pragma once

#include <areal/areal.hpp>

namespace areal::detail {

inline Rgba scaled(const Rgba& c, double s) { return {c.r * s, c.g * s, c.b * s, c.a * s}; }

inline Rgba divided(const Rgba& c, double s) { return {c.r / s, c.g / s, c.b / s, c.a / s}; }

inline void add(Rgba* sum, const Rgba& c) {
    sum->r += c.r;
    sum->g += c.g;
    sum->b += c.b;
    sum->a += c.a;
}

inline void add_scaled(Rgba* sum, const Rgba& c, double s) {
    sum->r += c.r * s;
    sum->g += c.g * s;
    sum->b += c.b * s;
    sum->a += c.a * s;
}

/// sum += c * wx * wy, as (c * wx) * wy, not c * (wx * wy): clamp's stretch weights
/// L / edge_width can be huge on both axes while the piece's own integral is small.
inline void add_weighted(Rgba* sum, const Rgba& c, double wx, double wy) {
    sum->r += c.r * wx * wy;
    sum->g += c.g * wx * wy;
    sum->b += c.b * wx * wy;
    sum->a += c.a * wx * wy;
}

/// A stored texel's channels (1 = Y, 2 = Y+A, 3 = RGB, 4 = RGBA; SPEC.md 3.3) as RGBA, with
/// `alpha_one` standing for the alpha of a source without one (the covered area, for sums).
inline Rgba expand_channels(const double* values, int channels, double alpha_one) {
    switch (channels) {
        case 1: return {values[0], values[0], values[0], alpha_one};
        case 2: return {values[0], values[0], values[0], values[1]};
        case 3: return {values[0], values[1], values[2], alpha_one};
        case 4: return {values[0], values[1], values[2], values[3]};
        default: return {};
    }
}

/// The inverse of expand_channels: the stored channels of an expanded colour (Y from r, A
/// from a, as expand_channels put them there).
inline void stored_channels(const Rgba& c, int channels, double* out) {
    switch (channels) {
        case 1: out[0] = c.r; return;
        case 2: out[0] = c.r, out[1] = c.a; return;
        case 3: out[0] = c.r, out[1] = c.g, out[2] = c.b; return;
        default: out[0] = c.r, out[1] = c.g, out[2] = c.b, out[3] = c.a; return;
    }
}

}  // namespace areal::detail
