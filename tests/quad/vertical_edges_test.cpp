// Polygons with long vertical edges on raster files. The exact raster walks (raster_green.cpp
// for RSAT, RasterBlocked::integrate_polygon for RBLK) take a vertical edge of more than a
// few texel rows as one rectangle query instead of a piece per row; clipping to tile
// borders and leaf squares makes such edges. Each case against an independent path:
//   - an axis-aligned rectangle as a polygon (two long vertical edges) against
//     integrate_rect, the summed-area table's own rectangle sum;
//   - trapezoids, pentagons and polygons over tile borders against the same polygon with
//     points inserted on its vertical edges every 3 texel rows or less, which the walk takes
//     piece by piece.
// On both payloads, on the 256 x 256 half-float zone plate, the 320 x 240 RGB16 gradient and the
// sprite (a collapsed tree: uniform leaves and payload leaves, so the walk also clips to leaf
// squares), in periodic wrap (edges cross tile borders).
//
// Tolerance 1e-12 of the polygon's area (colours and alpha are at most 1): both sides sum the
// same exact integer table values with double weights; what separates them is the rounding
// of a few hundred such terms, below 1e-13 of the area here.
#include "packed_in_memory.hpp"

#include <areal/areal.hpp>
#include <areal/packer/pack.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace areal {
namespace {

struct Case {
    std::string file;
    packer::RasterPayloadChoice payload;
};

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.file << (c.payload == packer::RasterPayloadChoice::blocked ? " blocked" : " exact64");
}

class VerticalEdges : public ::testing::TestWithParam<Case> {};

double worst_difference(const AreaIntegral& a, const AreaIntegral& b) {
    return std::max({std::fabs(a.integral.r - b.integral.r), std::fabs(a.integral.g - b.integral.g),
                     std::fabs(a.integral.b - b.integral.b),
                     std::fabs(a.integral.a - b.integral.a)});
}

/// p with points inserted on each vertical edge, at most `step` plane units apart.
std::vector<Vec2> split_vertical_edges(const std::vector<Vec2>& p, double step) {
    std::vector<Vec2> out;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const Vec2 a = p[k], b = p[(k + 1) % p.size()];
        out.push_back(a);
        if (a.x != b.x) continue;
        const int pieces = int(std::ceil(std::fabs(b.y - a.y) / step));
        for (int s = 1; s < pieces; ++s)
            out.push_back({a.x, a.y + (b.y - a.y) * double(s) / double(pieces)});
    }
    return out;
}

TEST_P(VerticalEdges, RectanglesMatchTheRectangleSum) {
    const PackedInMemory t =
        pack_raster(std::string(AREAL_SAMPLES_DIR) + "/" + GetParam().file, GetParam().payload);
    SampleOptions o;
    o.wrap_u = o.wrap_v = Wrap::periodic;
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u(-1.5, 1.5), len(0.02, 0.9);
    double worst = 0;
    for (int k = 0; k < 300; ++k) {
        const double u0 = u(rng), v0 = u(rng), u1 = u0 + len(rng), v1 = v0 + len(rng);
        const Vec2 p[4] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
        AreaIntegral a, b;
        ASSERT_EQ(t.texture->integrate_polygon(p, 4, o, &a), Status::ok);
        ASSERT_EQ(t.texture->integrate_rect(u0, v0, u1, v1, o, &b), Status::ok);
        const double d = worst_difference(a, b) / b.area;
        worst = std::max(worst, d);
        ASSERT_LE(d, 1e-12) << "rectangle " << k << ": [" << u0 << ", " << u1 << "] x [" << v0
                            << ", " << v1 << "]";
    }
    std::printf("[ vertical ] rectangles: worst difference %.3g of the area\n", worst);
}

TEST_P(VerticalEdges, ShortcutEqualsTheWalk) {
    const PackedInMemory t =
        pack_raster(std::string(AREAL_SAMPLES_DIR) + "/" + GetParam().file, GetParam().payload);
    const double rows = double(t.texture->info().source_height);
    SampleOptions o;
    o.wrap_u = o.wrap_v = Wrap::periodic;
    std::mt19937_64 rng(22);
    std::uniform_real_distribution<double> u(-1.5, 1.5), len(0.03, 0.8), jitter(-0.2, 0.2);
    double worst = 0;
    for (int k = 0; k < 300; ++k) {
        const double x0 = u(rng), y0 = u(rng), w = len(rng), h = len(rng);
        std::vector<Vec2> p;
        switch (k % 3) {
            case 0:  // trapezoid: vertical left and right sides, slanted top and bottom
                p = {{x0, y0}, {x0 + w, y0 + h * jitter(rng)}, {x0 + w, y0 + h}, {x0, y0 + h}};
                break;
            case 1:  // pentagon with one vertical side, on the right
                p = {{x0, y0},
                     {x0 + w, y0 + h * 0.1},
                     {x0 + w, y0 + h},
                     {x0 + w * 0.5, y0 + h * 1.3},
                     {x0 - w * 0.3, y0 + h * 0.6}};
                break;
            default:  // a vertical side on a tile border, the rest across it
                p = {{std::floor(x0), y0},
                     {std::floor(x0) + w, y0 + h * jitter(rng)},
                     {std::floor(x0) + w * 0.6, y0 + h},
                     {std::floor(x0), y0 + h}};
                break;
        }
        const std::vector<Vec2> q = split_vertical_edges(p, 3.0 / rows);
        ASSERT_GT(q.size(), p.size()) << "case " << k << " has no long vertical edge";
        AreaIntegral a, b;
        ASSERT_EQ(t.texture->integrate_polygon(p.data(), p.size(), o, &a), Status::ok);
        ASSERT_EQ(t.texture->integrate_polygon(q.data(), q.size(), o, &b), Status::ok);
        ASSERT_NEAR(a.area, b.area, 1e-12 * b.area);
        const double d = worst_difference(a, b) / b.area;
        worst = std::max(worst, d);
        ASSERT_LE(d, 1e-12) << "polygon " << k;
    }
    std::printf("[ vertical ] polygons: worst difference %.3g of the area\n", worst);
}

INSTANTIATE_TEST_SUITE_P(
    Files, VerticalEdges,
    ::testing::Values(Case{"zoneplate_half.exr", packer::RasterPayloadChoice::blocked},
                      Case{"zoneplate_half.exr", packer::RasterPayloadChoice::exact64},
                      Case{"gradient16.tif", packer::RasterPayloadChoice::blocked},
                      Case{"gradient16.tif", packer::RasterPayloadChoice::exact64},
                      Case{"sprite_rgba.png", packer::RasterPayloadChoice::blocked},
                      Case{"sprite_rgba.png", packer::RasterPayloadChoice::exact64}));

}  // namespace
}  // namespace areal
