// A deliberately simple reference rasteriser of a VectorScene for the tests: point
// sampling with the rings' winding numbers (area_support.hpp), painter's order, layers
// composed on their own, gradients evaluated per point. No code shared with the packer.
#pragma once

#include <areal/packer/vector_scene.hpp>

#include <vector>

namespace areal::packer::svg::test {

enum class Blending {
    linear,  ///< the scene contract: linear light, premultiplied (SPEC.md 1.2)
    srgb,    ///< what librsvg/cairo do: blend, interpolate and anti-alias encoded values
};

struct Raster {
    int width = 0, height = 0;
    std::vector<unsigned char> rgba;  ///< 8-bit sRGB-encoded, straight alpha (a PNG's)
    /// Per pixel: whether all s x s samples of it and of its 8 neighbours had one colour.
    std::vector<bool> interior;
};

/// Each pixel the mean of s x s point samples.
Raster render(const VectorScene& scene, int width, int height, int s, Blending blending);

}  // namespace areal::packer::svg::test
