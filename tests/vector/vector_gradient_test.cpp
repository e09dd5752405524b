// Gradients (linear and radial) in the vector packer and leaf, against the independent
// reference of vector_reference.hpp (gradient_color: SVG 1.1's definitions evaluated
// directly, in long double; integrate: slab decomposition).
//
// What is exact and what is bounded (packer/src/vector/gradient_cut.hpp):
// - The stored field is affine on every piece, and every integral of it is exact
//   (closed forms in vgeo.hpp) up to rounding.
// - It equals SVG's colour exactly wherever SVG's colour is affine in linear light. SVG
//   interpolates and composes in sRGB-encoded values, and the sRGB decoding is linear below
//   0.04045 (encoded), so a scene whose straight colours all stay there ("the affine
//   regime": dark colours, any opacities, one gradient per region) has an exactly affine
//   colour on each piece. Tests: 1e-9 relative against the reference's integral.
// - Elsewhere the stored colour is the chord of SVG's: within GRADIENT_TOLERANCE (linear) or
//   RADIAL_TOLERANCE (radial) of it at every point. Tests: random points against the
//   reference's point colour.
#include <areal/format/reader.hpp>
#include <areal/format/vgeo.hpp>
#include <areal/packer/svg.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <string>

#include "../../packer/src/vector/gradient_cut.hpp"
#include "../../runtime/src/vector_payload.hpp"
#include "vector_test_util.hpp"

namespace areal::vtest {
namespace {

using packer::SceneGradient;
using packer::SceneSpread;

std::uint32_t add_gradient_shape(VectorScene& sc, std::vector<packer::SceneRing> rings,
                                 const SceneGradient& g, std::uint32_t layer = 0) {
    const std::uint32_t s = add_shape(sc, std::move(rings), {}, packer::FillRule::nonzero, layer);
    sc.shapes[s].paint.kind = packer::ScenePaint::Kind::gradient;
    sc.shapes[s].paint.gradient = std::uint32_t(sc.gradients.size());
    sc.gradients.push_back(g);
    return s;
}

SceneGradient linear(double x1, double y1, double x2, double y2, SceneSpread spread,
                     std::vector<packer::SceneGradientStop> stops, double opacity = 1) {
    SceneGradient g;
    g.kind = SceneGradient::Kind::linear;
    g.x1 = x1, g.y1 = y1, g.x2 = x2, g.y2 = y2;
    g.spread = spread;
    g.stops = std::move(stops);
    g.opacity = opacity;
    return g;
}

/// Lines across the unit square where a linear gradient's colour changes formula: every
/// stop offset and its repeats/reflections (for the reference's slabs).
std::vector<Edge> stop_lines(const SceneGradient& g) {
    std::vector<Edge> out;
    const double* m = g.to_gradient;
    const double dx = g.x2 - g.x1, dy = g.y2 - g.y1, l2 = dx * dx + dy * dy;
    const double tu = (m[0] * dx + m[1] * dy) / l2, tv = (m[2] * dx + m[3] * dy) / l2;
    const double t0 = ((m[4] - g.x1) * dx + (m[5] - g.y1) * dy) / l2;
    double lo = 1e300, hi = -1e300;
    for (double u : {0.0, 1.0})
        for (double v : {0.0, 1.0}) {
            lo = std::min(lo, tu * u + tv * v + t0);
            hi = std::max(hi, tu * u + tv * v + t0);
        }
    std::vector<double> ts;
    for (double k = std::floor(lo) - 2; k <= hi + 2; k += 1)
        for (const auto& s : g.stops) {
            ts.push_back(k + s.offset);
            ts.push_back(k - s.offset);
            ts.push_back(k);
        }
    for (double t : ts) {
        if (t < lo || t > hi) continue;
        // t(u, v) = t: a long segment across the square.
        const double n2 = tu * tu + tv * tv;
        const double px = (t - t0) * tu / n2, py = (t - t0) * tv / n2;
        const double ux = -tv, uy = tu;
        out.push_back({px - 10 * ux, py - 10 * uy, px + 10 * ux, py + 10 * uy});
    }
    return out;
}

/// Random points and rectangles kept clear of the unit square's sides.
struct Rng {
    std::mt19937_64 gen{20261215};
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
};

/// The dark scene of the affine regime: straight colours below 0.04 (encoded), translucency,
/// varying stop opacity, a layer with opacity, spreads, a rotated gradient.
VectorScene dark_scene() {
    const double k = 0.0030;  // linear; encoded 12.92 * k = 0.039 < 0.04045
    VectorScene sc;
    add_shape(sc, {rect_ring(0.05, 0.05, 0.95, 0.95)}, premul(k, k * 0.5, k * 0.2, 1));
    add_gradient_shape(
        sc, {rect_ring(0.1, 0.1, 0.6, 0.45)},
        linear(
            0.15, 0.1, 0.5, 0.3, SceneSpread::pad,
            {{0.0, premul(k, 0, 0, 1)}, {0.4, premul(0, k, 0, 0.5)}, {1.0, premul(0, 0, k, 1)}}));
    add_gradient_shape(sc, {{{0.3, 0.5}, {0.9, 0.55}, {0.7, 0.92}, {0.35, 0.8}}},
                       linear(0.3, 0.5, 0.42, 0.62, SceneSpread::repeat,
                              {{0.2, premul(k, k, 0, 0.8)}, {0.7, premul(0, 0, k, 0.3)}}, 0.9));
    // A translucent solid over part of both gradients.
    add_shape(sc, {rect_ring(0.45, 0.3, 0.75, 0.7)}, premul(0, k * 0.7, k, 0.4));
    // A layer with opacity holding a reflected, rotated gradient.
    sc.layers.push_back({0.6, {}});
    sc.layers[0].items.push_back({packer::SceneItem::Kind::layer, 1});
    SceneGradient r = linear(0.0, 0.0, 0.1, 0.0, SceneSpread::reflect,
                             {{0.0, premul(k, 0, k, 1)}, {1.0, premul(0, k, 0, 0.6)}});
    // Rotated by 30 degrees about (0.2, 0.7): to_gradient is the inverse rotation.
    const double c = std::cos(0.5236), s = std::sin(0.5236);
    r.to_gradient[0] = c, r.to_gradient[1] = -s, r.to_gradient[2] = s, r.to_gradient[3] = c;
    r.to_gradient[4] = -(c * 0.2 + s * 0.7) + 0.2;
    r.to_gradient[5] = -(-s * 0.2 + c * 0.7) + 0.7;
    // (Apart from the other gradients: where two overlap the colour is bilinear, not affine.)
    add_gradient_shape(sc, {{{0.05, 0.5}, {0.28, 0.55}, {0.2, 0.9}}}, r, 1);
    return sc;
}

std::vector<Edge> all_stop_lines(const VectorScene& sc) {
    std::vector<Edge> out;
    for (const auto& g : sc.gradients) {
        const auto l = stop_lines(g);
        out.insert(out.end(), l.begin(), l.end());
    }
    return out;
}

/// Rectangles, exact quads and the root's mean (NMEA, from the stored geometry: the integral
/// over the whole square) against the long-double slab reference, to 1e-9 relative.
void expect_integrals_exact(const VectorScene& sc, const Packed& p) {
    const std::vector<Edge> lines = all_stop_lines(sc);
    Rng rng;
    for (int i = 0; i < 40; ++i) {
        const double u0 = rng.uniform(0, 0.9), v0 = rng.uniform(0, 0.9);
        const double u1 = u0 + rng.uniform(0.001, 0.1), v1 = v0 + rng.uniform(0.001, 0.1);
        const Col want = integrate(sc, {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}}, lines);
        expect_close(rect_integral(*p.texture, u0, v0, u1, v1), want, 1e-9, "rect");
    }
    for (int i = 0; i < 25; ++i) {
        const double cx = rng.uniform(0.2, 0.8), cy = rng.uniform(0.2, 0.8), r = 0.15;
        std::vector<ScenePoint> q;
        double ang = rng.uniform(0, 1.5);
        for (int k = 0; k < 4; ++k, ang += rng.uniform(0.6, 1.6))
            q.push_back({cx + r * std::cos(ang), cy + r * std::sin(ang)});
        const Col want = integrate(sc, q, lines);
        expect_close(quad_exact(*p.texture, q), want, 1e-9, "quad");
    }
    // The root's mean (NMEA) from the stored geometry: the integral over the whole square.
    const Col all = integrate(sc, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, lines);
    const double* m = p.summary.mean;
    expect_close({m[0], m[1], m[2], m[3]}, all, 1e-9, "root mean");
}

TEST(VectorGradient, AffineRegimeIntegralsAreExact) {
    const VectorScene sc = dark_scene();
    auto p = pack(sc);
    ASSERT_TRUE(p->texture);
    EXPECT_TRUE(p->summary.warnings.empty());
    expect_integrals_exact(sc, *p);
}

/// The leaf's edge_integral (a side's colour as the limit from inside, the payload
/// interface's clamp hook) with affine weights, against the field's definition evaluated
/// directly: along a side the colour is piecewise affine, with breaks where segments end
/// or cross, so the midpoint rule on those pieces is exact. A hand-built leaf, so that
/// every case (segments touching the side, crossing the top, on the bottom line) is there.
TEST(VectorGradient, LeafEdgeIntegralsAreTheLimitFromInside) {
    // Weights: one constant, two affine (texture-plane coefficients c0, cu, cv).
    const double constant[4] = {0.1, 0.2, 0.3, 0.4};
    const double affine[24] = {0.5,  0.1, 0.2, 0.6, 1.5, -0.5, 0.25, 0.0, -0.75, 2.0, 0.5, 1.0,
                               -0.2, 0.3, 0.0, 0.1, 0.0, 1.25, -1.0, 0.5, 0.5,   0.0, 2.0, -0.25};
    const format::VgeoSegment segs[5] = {
        {0.0, 0.3, 0.6, 0.0, 1, 0},   // from the left side up across the top
        {0.2, 0.9, 1.0, 0.4, 2, 0},   // ends on the right side
        {0.0, 0.7, 1.0, 0.8, 0, 0},   // constant, side to side
        {0.1, 1.0, 0.9, 1.0, 1, 0},   // on the bottom line
        {0.5, -0.0, 1.0, 0.2, 2, 0},  // from the top down to the right side
    };
    const format::VgeoLeaf leaf{0, 5};
    format::VgeoView view;
    view.weights = constant;
    view.affine_weights = affine;
    view.weight_count = 1;
    view.leaves = &leaf;
    view.segments = segs;
    view.leaf_count = 1;
    const detail::VectorPayload payload(view);
    const detail::LeafSquare sq{0.25, 0.5, 0.125};
    // The field at leaf-local (x, y), by definition (vgeo.hpp), in long double.
    auto field = [&](long double x, long double y) {
        long double c[4] = {0, 0, 0, 0};
        for (const auto& s : segs) {
            if (!(s.x0 <= x && x < s.x1)) continue;
            const long double ys = s.y0 + (s.y1 - s.y0) * (x - s.x0) / (s.x1 - s.x0);
            if (!(ys > y)) continue;
            const long double u = sq.x0 + sq.size * x, v = sq.y0 + sq.size * y;
            for (int k = 0; k < 4; ++k)
                c[k] += s.weight == 0 ? constant[k]
                                      : affine[12 * (s.weight - 1) + k] +
                                            affine[12 * (s.weight - 1) + 4 + k] * u +
                                            affine[12 * (s.weight - 1) + 8 + k] * v;
        }
        return std::array<long double, 4>{c[0], c[1], c[2], c[3]};
    };
    const long double in = 1e-15L;  // "from inside": a point this close to the side
    for (int side = 0; side < 4; ++side) {
        const double t0 = side < 2 ? sq.y0 + 0.1 * sq.size : sq.x0 + 0.05 * sq.size;
        const double t1 = side < 2 ? sq.y0 + 0.95 * sq.size : sq.x0 + 0.97 * sq.size;
        const Rgba got = payload.edge_integral(0, sq, side, t0, t1);
        // Breaks along the side: every segment's end or crossing of it, in local units.
        const long double lo = (t0 - (side < 2 ? sq.y0 : sq.x0)) / sq.size;
        const long double hi = (t1 - (side < 2 ? sq.y0 : sq.x0)) / sq.size;
        std::vector<long double> br{lo, hi};
        for (const auto& s : segs) {
            br.push_back(s.x0), br.push_back(s.x1), br.push_back(s.y0), br.push_back(s.y1);
            if ((s.y0 > 0) != (s.y1 > 0)) br.push_back(s.x0 + (s.x1 - s.x0) * s.y0 / (s.y0 - s.y1));
        }
        std::sort(br.begin(), br.end());
        long double want[4] = {0, 0, 0, 0};
        for (std::size_t i = 0; i + 1 < br.size(); ++i) {
            const long double a = std::max(br[i], lo), b = std::min(br[i + 1], hi);
            if (!(b > a)) continue;
            const long double m = 0.5L * (a + b);
            const auto c = side == 0   ? field(in, m)
                           : side == 1 ? field(1 - in, m)
                           : side == 2 ? field(m, in)
                                       : field(m, 1 - in);
            for (int k = 0; k < 4; ++k) want[k] += c[k] * (b - a) * sq.size;
        }
        expect_close(got, {want[0], want[1], want[2], want[3]}, 1e-9,
                     ("side " + std::to_string(side)).c_str());
    }
    // And the point query is the definition.
    for (double x : {0.05, 0.33, 0.71, 0.95})
        for (double y : {0.02, 0.5, 0.77, 0.99}) {
            const Rgba got = payload.point(0, sq, sq.x0 + sq.size * x, sq.y0 + sq.size * y);
            const auto c = field(x, y);
            expect_close(got, {c[0], c[1], c[2], c[3]}, 1e-12, "point");
        }
}

/// Max per-channel difference between the texture's colour at random points and the
/// reference's, over points of [lo, hi]^2.
double max_point_error(const Texture& t, const VectorScene& sc, int n, double lo, double hi) {
    Rng rng;
    double worst = 0;
    const double e = 1e-8;
    for (int i = 0; i < n; ++i) {
        const double u = rng.uniform(lo, hi), v = rng.uniform(lo, hi);
        const Rgba got = rect_integral(t, u, v, u + e, v + e);
        const Col want = point_color(sc, u + e / 2, v + e / 2);
        const double g[4] = {got.r / (e * e), got.g / (e * e), got.b / (e * e), got.a / (e * e)};
        const long double w[4] = {want.r, want.g, want.b, want.a};
        for (int c = 0; c < 4; ++c) {
            worst = std::max(worst, std::fabs(g[c] - double(w[c])));
        }
    }
    return worst;
}

TEST(VectorGradient, LinearWithinToleranceOfSvgColour) {
    // Bright colours (the sRGB decoding's curvature matters), several stops, every spread,
    // translucent stops over a solid, a translucent gradient under a solid.
    VectorScene sc;
    add_shape(sc, {rect_ring(0.0, 0.0, 1.0, 1.0)}, premul(1, 1, 1, 1));
    add_gradient_shape(sc, {rect_ring(0.05, 0.05, 0.95, 0.35)},
                       linear(0.1, 0.0, 0.9, 0.0, SceneSpread::pad,
                              {{0.0, premul(1, 0, 0, 1)},
                               {0.3, premul(0.2, 0.9, 0.1, 1)},
                               {0.6, premul(0.5, 0.5, 1, 0.3)},
                               {1.0, premul(0, 0, 0.05, 1)}}));
    add_gradient_shape(sc, {rect_ring(0.05, 0.4, 0.95, 0.65)},
                       linear(0.3, 0.4, 0.42, 0.5, SceneSpread::repeat,
                              {{0.0, premul(1, 1, 0, 1)}, {1.0, premul(0, 0.3, 1, 0.4)}}, 0.8));
    add_gradient_shape(sc, {rect_ring(0.05, 0.7, 0.95, 0.95)},
                       linear(0.2, 0.7, 0.35, 0.95, SceneSpread::reflect,
                              {{0.1, premul(0.9, 0.2, 0.6, 1)}, {0.8, premul(0.1, 1, 0.3, 1)}}));
    add_shape(sc, {rect_ring(0.6, 0.2, 0.8, 0.8)}, premul(0.3, 0.2, 0.9, 0.5));
    auto p = pack(sc);
    const double err = max_point_error(*p->texture, sc, 3000, 0.0, 1.0);
    RecordProperty("max_point_error", std::to_string(err));
    std::printf(
        "linear gradients: max point error %.3g (tolerance %.3g), %llu segments, %llu "
        "bytes\n",
        err, packer::vector::GRADIENT_TOLERANCE, (unsigned long long)p->summary.segments,
        (unsigned long long)p->summary.packed_bytes);
    EXPECT_LE(err, packer::vector::GRADIENT_TOLERANCE);
    // Not wastefully fine either: the chord error is a sizeable part of the budget.
    EXPECT_GE(err, packer::vector::GRADIENT_TOLERANCE / 16);
}

TEST(VectorGradient, RadialWithinToleranceOfSvgColour) {
    VectorScene sc;
    add_shape(sc, {rect_ring(0.0, 0.0, 1.0, 1.0)}, premul(0, 0, 0, 1));
    SceneGradient g;
    g.kind = SceneGradient::Kind::radial;
    g.cx = 0.25, g.cy = 0.25, g.r = 0.12, g.fx = 0.2, g.fy = 0.22;
    g.stops = {
        {0.0, premul(1, 1, 1, 1)}, {0.5, premul(1, 0.5, 0, 1)}, {1.0, premul(0.1, 0, 0.4, 1)}};
    add_gradient_shape(sc, {rect_ring(0.1, 0.1, 0.4, 0.4)}, g);
    SceneGradient h = g;
    h.cx = 0.7, h.cy = 0.72, h.r = 0.06, h.fx = 0.68, h.fy = 0.7;
    h.spread = SceneSpread::reflect;
    h.stops = {{0.0, premul(0.2, 0.8, 0.2, 0.7)}, {1.0, premul(0.9, 0.9, 0.1, 1)}};
    add_gradient_shape(sc, {rect_ring(0.6, 0.6, 0.8, 0.8)}, h);
    auto p = pack(sc);
    EXPECT_TRUE(p->summary.warnings.empty());
    const double err = max_point_error(*p->texture, sc, 3000, 0.0, 1.0);
    RecordProperty("max_point_error", std::to_string(err));
    std::printf(
        "radial gradients: max point error %.3g (tolerance %.3g), %llu segments, %llu "
        "bytes\n",
        err, packer::vector::RADIAL_TOLERANCE, (unsigned long long)p->summary.segments,
        (unsigned long long)p->summary.packed_bytes);
    EXPECT_LE(err, packer::vector::RADIAL_TOLERANCE);
}

// Two translucent gradients overlapping: the composed colour is a product of two affine
// functions (bilinear), which the packer linearises at the piece's corner (compose.cpp). No
// bound is claimed; the measured error (9.1e-4: the cross term over a piece of each
// gradient) is reported and kept within 2^-9.
TEST(VectorGradient, OverlappingGradientsMeasured) {
    VectorScene sc;
    add_shape(sc, {rect_ring(0.0, 0.0, 1.0, 1.0)}, premul(1, 1, 1, 1));
    add_gradient_shape(sc, {rect_ring(0.1, 0.1, 0.7, 0.9)},
                       linear(0.1, 0.0, 0.7, 0.0, SceneSpread::pad,
                              {{0.0, premul(1, 0, 0, 0.9)}, {1.0, premul(0, 0, 1, 0.2)}}));
    add_gradient_shape(sc, {rect_ring(0.3, 0.2, 0.9, 0.8)},
                       linear(0.0, 0.2, 0.0, 0.8, SceneSpread::pad,
                              {{0.0, premul(0, 1, 0, 0.3)}, {1.0, premul(1, 1, 0, 0.8)}}));
    auto p = pack(sc);
    const double err = max_point_error(*p->texture, sc, 3000, 0.0, 1.0);
    RecordProperty("max_point_error", std::to_string(err));
    std::printf("overlapping gradients: max point error %.3g\n", err);
    EXPECT_LE(err, 1.0 / 512);
}

// A ramp steeper than MAX_SLOPE (2^12 per texture width: here 1 over 1e-7) is stored
// constant piece by piece; everywhere else the colour stays within tolerance. A repeat
// whose period is far below the shape's size needs more than GRADIENT_MAX_CUTS lines: the
// shape keeps the gradient's mean colour and the packer says so.
TEST(VectorGradient, SteepRampsAndRunawayRepeats) {
    VectorScene sc;
    add_gradient_shape(sc, {rect_ring(0.1, 0.1, 0.9, 0.4)},
                       linear(0.0, 0.0, 1.0, 0.0, SceneSpread::pad,
                              {{0.5, premul(1, 0, 0, 1)}, {0.5000001, premul(0, 0, 1, 1)}}));
    packer::VectorPackOptions opt;
    opt.max_level = 10;  // the ramp's 40 lines in 1e-7 would otherwise keep level 16 leaves
    auto p = pack(sc, opt);
    EXPECT_TRUE(p->summary.warnings.empty());
    EXPECT_LE(max_point_error(*p->texture, sc, 500, 0.1, 0.49), packer::vector::GRADIENT_TOLERANCE);
    const Rgba right = rect_integral(*p->texture, 0.6, 0.2, 0.6 + 1e-8, 0.2 + 1e-8);
    EXPECT_NEAR(right.b / 1e-16, 1.0, 1e-6);

    VectorScene rep;
    add_gradient_shape(rep, {rect_ring(0.0, 0.0, 1.0, 1.0)},
                       linear(0.0, 0.0, 1e-6, 0.0, SceneSpread::repeat,
                              {{0.0, premul(1, 0, 0, 1)}, {1.0, premul(0, 0, 1, 1)}}));
    auto q = pack(rep);
    ASSERT_EQ(q->summary.warnings.size(), 1u);
    EXPECT_NE(q->summary.warnings[0].message.find("mean colour"), std::string::npos);
}

TEST(VectorGradient, FilesWithoutGradientsHaveNoAffineWeights) {
    VectorScene sc;
    add_shape(sc, {rect_ring(0.1, 0.1, 0.6, 0.7)}, premul(1, 0.5, 0, 1));
    add_shape(sc, {rect_ring(0.3, 0.2, 0.9, 0.5)}, premul(0, 0, 1, 0.5));
    auto p = pack(sc);
    const format::VgeoRecord* rec = nullptr;
    format::TextureView view;
    std::string error;
    ASSERT_TRUE(format::read_texture(p->words.data(), p->bytes.size(), {}, &view, &error)) << error;
    rec = view.vector_geometry.record;
    ASSERT_NE(rec, nullptr);
    EXPECT_EQ(rec->affine_weight_count, 0u);
    EXPECT_GT(rec->weight_count, 0u);
}

TEST(VectorGradient, OneThreadAndAllGiveTheSameBytes) {
    VectorScene sc = dark_scene();
    SceneGradient g;
    g.kind = SceneGradient::Kind::radial;
    g.cx = 0.5, g.cy = 0.5, g.r = 0.1, g.fx = 0.45, g.fy = 0.5;
    g.stops = {{0.0, premul(1, 1, 1, 1)}, {1.0, premul(1, 0.5, 0, 0.5)}};
    add_gradient_shape(sc, {rect_ring(0.42, 0.42, 0.58, 0.58)}, g);
    packer::VectorPackOptions one, all;
    one.threads = 1;
    all.threads = 0;
    const auto a = pack(sc, one), b = pack(sc, all);
    EXPECT_EQ(a->bytes, b->bytes);
}

SceneGradient linear_rgb(SceneGradient g) {
    g.interpolation = SceneGradient::Interpolation::linear_rgb;
    return g;
}

/// Bright, opaque linearRGB gradients (every spread, a rotated one) under an opaque solid:
/// SVG's colour is then affine in linear light between stop lines, so the stored field is
/// exact (1e-9 relative against the slab reference, whose slabs are cut at every stop line;
/// 1e-9 absolute pointwise) and needs no cuts but the stops'. The same scene in sRGB
/// interpolation, within GRADIENT_TOLERANCE, needs many more (measured, and required to be
/// at least 4x: the chord pieces).
VectorScene bright_linear_rgb_scene(bool linear_light) {
    auto pick = [&](SceneGradient g) { return linear_light ? linear_rgb(std::move(g)) : g; };
    VectorScene sc;
    add_shape(sc, {rect_ring(0.0, 0.0, 1.0, 1.0)}, premul(1, 1, 1, 1));
    add_gradient_shape(sc, {rect_ring(0.05, 0.05, 0.95, 0.35)},
                       pick(linear(0.1, 0.0, 0.9, 0.0, SceneSpread::pad,
                                   {{0.0, premul(1, 0, 0, 1)},
                                    {0.3, premul(0.2, 0.9, 0.1, 1)},
                                    {0.6, premul(0.5, 0.5, 1, 1)},
                                    {1.0, premul(0, 0, 0.05, 1)}})));
    add_gradient_shape(sc, {rect_ring(0.05, 0.4, 0.95, 0.65)},
                       pick(linear(0.3, 0.4, 0.42, 0.5, SceneSpread::repeat,
                                   {{0.0, premul(1, 1, 0, 1)}, {1.0, premul(0, 0.3, 1, 1)}})));
    SceneGradient r = linear(0.0, 0.0, 0.15, 0.0, SceneSpread::reflect,
                             {{0.1, premul(0.9, 0.2, 0.6, 1)}, {0.8, premul(0.1, 1, 0.3, 1)}});
    const double c = std::cos(0.4), s = std::sin(0.4);
    r.to_gradient[0] = c, r.to_gradient[1] = -s, r.to_gradient[2] = s, r.to_gradient[3] = c;
    add_gradient_shape(sc, {{{0.05, 0.7}, {0.95, 0.72}, {0.9, 0.95}, {0.1, 0.93}}}, pick(r));
    add_shape(sc, {rect_ring(0.6, 0.2, 0.8, 0.8)}, premul(0.3, 0.2, 0.9, 1));
    return sc;
}

TEST(VectorGradient, LinearRgbIsExactWhereOpaque) {
    const VectorScene sc = bright_linear_rgb_scene(true);
    auto p = pack(sc);
    ASSERT_TRUE(p->texture);
    EXPECT_TRUE(p->summary.warnings.empty());
    expect_integrals_exact(sc, *p);
    // Pointwise: the probe is a 1e-8 square against the colour at its centre, equal for an
    // affine colour; a stop line through the probe (a kink, or the repeat's wrap, whose jump
    // a probe straddles with probability ~1e-8 per line) moves it by at most the steepest
    // slope (~10 per unit) times 1e-8.
    const double err = max_point_error(*p->texture, sc, 3000, 0.0, 1.0);
    EXPECT_LE(err, 1e-7);

    auto srgb = pack(bright_linear_rgb_scene(false));
    std::printf(
        "linearRGB gradients: max point error %.3g, %llu segments, %llu bytes; the same in "
        "sRGB: %llu segments, %llu bytes\n",
        err, (unsigned long long)p->summary.segments, (unsigned long long)p->summary.packed_bytes,
        (unsigned long long)srgb->summary.segments, (unsigned long long)srgb->summary.packed_bytes);
    EXPECT_LE(4 * p->summary.segments, srgb->summary.segments);
}

/// linearRGB with translucency: the gradient composed over white and under a translucent
/// solid (SVG composes in sRGB, so the colour is curved again and the chords come back),
/// a translucent repeat, and a radial gradient: within the sRGB cases' tolerances.
TEST(VectorGradient, LinearRgbTranslucentWithinTolerance) {
    VectorScene sc;
    add_shape(sc, {rect_ring(0.0, 0.0, 1.0, 1.0)}, premul(1, 1, 1, 1));
    add_gradient_shape(sc, {rect_ring(0.05, 0.05, 0.95, 0.35)},
                       linear_rgb(linear(0.1, 0.0, 0.9, 0.0, SceneSpread::pad,
                                         {{0.0, premul(1, 0, 0, 1)},
                                          {0.5, premul(0.5, 0.5, 1, 0.3)},
                                          {1.0, premul(0, 0, 0.05, 1)}})));
    add_gradient_shape(
        sc, {rect_ring(0.05, 0.4, 0.55, 0.65)},
        linear_rgb(linear(0.3, 0.4, 0.42, 0.5, SceneSpread::repeat,
                          {{0.0, premul(1, 1, 0, 1)}, {1.0, premul(0, 0.3, 1, 0.4)}}, 0.8)));
    add_shape(sc, {rect_ring(0.6, 0.2, 0.8, 0.6)}, premul(0.3, 0.2, 0.9, 0.5));
    auto p = pack(sc);
    EXPECT_TRUE(p->summary.warnings.empty());
    const double err = max_point_error(*p->texture, sc, 3000, 0.0, 0.66);
    std::printf("translucent linearRGB gradients: max point error %.3g (tolerance %.3g)\n", err,
                packer::vector::GRADIENT_TOLERANCE);
    EXPECT_LE(err, packer::vector::GRADIENT_TOLERANCE);

    VectorScene rad;
    add_shape(rad, {rect_ring(0.0, 0.0, 1.0, 1.0)}, premul(0, 0, 0, 1));
    SceneGradient g;
    g.kind = SceneGradient::Kind::radial;
    g.cx = 0.5, g.cy = 0.5, g.r = 0.2, g.fx = 0.45, g.fy = 0.47;
    g.spread = SceneSpread::reflect;
    // (No channel near 0 where alpha < 1: composed over a background in sRGB, such a
    // channel's linear-light slope is steep and the sectors times the chords would pass
    // GRADIENT_MAX_CUTS; the packer then falls back to the mean with a warning.)
    g.stops = {{0.0, premul(1, 1, 1, 1)},
               {0.5, premul(1, 0.5, 0.2, 0.6)},
               {1.0, premul(0.1, 0.05, 0.4, 1)}};
    add_gradient_shape(rad, {rect_ring(0.2, 0.2, 0.8, 0.8)}, linear_rgb(g));
    auto q = pack(rad);
    EXPECT_TRUE(q->summary.warnings.empty());
    const double rerr = max_point_error(*q->texture, rad, 3000, 0.0, 1.0);
    std::printf("radial linearRGB gradient: max point error %.3g (tolerance %.3g), %llu bytes\n",
                rerr, packer::vector::RADIAL_TOLERANCE,
                (unsigned long long)q->summary.packed_bytes);
    EXPECT_LE(rerr, packer::vector::RADIAL_TOLERANCE);
}

/// From SVG text to the texture: red to blue across a rect, the middle is half of each in
/// linear light with linearRGB (0.5, 0, 0.5) and the decoding of the encoded half with sRGB
/// (0.214...), everywhere along the gradient within 1e-7 of the linear ramp (only the stop
/// lines' cuts: the colour is exactly affine).
TEST(VectorGradient, LinearRgbFromSvgText) {
    auto scene = [](const char* interpolation) {
        return packer::svg::parse_string(
            std::string("<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'>"
                        "<linearGradient id='g' color-interpolation='") +
                interpolation +
                "'><stop offset='0' stop-color='red'/><stop offset='1' stop-color='blue'/>"
                "</linearGradient><rect width='100' height='100' fill='url(#g)'/></svg>",
            "linear_rgb.svg");
    };
    auto lin = pack(scene("linearRGB")), srgb = pack(scene("sRGB"));
    const double e = 1e-6;
    auto at = [&](const Packed& p, double u) {
        const Rgba c = rect_integral(*p.texture, u, 0.5, u + e, 0.5 + e);
        return std::array<double, 4>{c.r / (e * e), c.g / (e * e), c.b / (e * e), c.a / (e * e)};
    };
    for (double u = 0.01; u < 0.99; u += 0.0731) {
        const auto c = at(*lin, u);
        const double x = u + e / 2;
        EXPECT_NEAR(c[0], 1 - x, 1e-7) << u;
        EXPECT_NEAR(c[2], x, 1e-7) << u;
        EXPECT_NEAR(c[3], 1, 1e-9) << u;
    }
    EXPECT_NEAR(at(*srgb, 0.5 - e / 2)[0], double(dec(0.5L)), 2.5e-4);  // within GRADIENT_TOLERANCE
    EXPECT_LT(lin->summary.segments * 4, srgb->summary.segments);
}

/// Radial sectors come in rings, wider towards the focus (gradient_cut.cpp, "Rings"). Across
/// a ring boundary the inner ring's chord meets the outer ring's narrower sectors, and
/// between the two the outer piece's chord is extrapolated: the bound must hold there too.
/// Dense sampling of that band (t from T (1 - 2^-5) to T (1 + 2^-5) around every boundary T,
/// 720 directions from the focus x 16 values of t) against the reference's SVG colour, for
/// a reflect radial like gradients.svg's (sRGB) and a linearRGB one; and the rings must be there.
TEST(VectorGradient, RadialRingBoundariesKeepTheBound) {
    for (const bool linear_light : {false, true}) {
        VectorScene sc;
        add_shape(sc, {rect_ring(0.0, 0.0, 1.0, 1.0)}, premul(0, 0, 0, 1));
        SceneGradient g;
        g.kind = SceneGradient::Kind::radial;
        g.cx = 0.5, g.cy = 0.5, g.r = 0.175, g.fx = 0.43, g.fy = 0.43;
        g.spread = SceneSpread::reflect;
        g.stops = {{0.0, premul(1, 1, 1, 1)}, {1.0, premul(1, 0.533, 0, 1)}};
        if (linear_light) g = linear_rgb(g);
        const std::vector<ScenePoint> ring = {
            {0.28, 0.28}, {0.72, 0.28}, {0.72, 0.72}, {0.28, 0.72}};
        add_gradient_shape(sc, {ring}, g);
        const packer::vector::GradientCut cut(g, {0.28, 0.28, 0.72, 0.72}, ring);
        const std::vector<double> rings = cut.ring_boundaries();
        EXPECT_GE(rings.size(), 2u) << linear_light;
        auto p = pack(sc);
        EXPECT_TRUE(p->summary.warnings.empty());
        double worst = 0;
        const double e = 1e-8;
        for (double T : rings)
            for (int a = 0; a < 720; ++a) {
                const double th = 2 * 3.14159265358979 * (a + 0.5) / 720;
                const double wx = g.cx - g.fx + g.r * std::cos(th),
                             wy = g.cy - g.fy + g.r * std::sin(th);
                for (int k = 0; k < 16; ++k) {
                    const double t = T * (1 + (k - 7.5) / 7.5 / 32);
                    const double u = g.fx + t * wx, v = g.fy + t * wy;
                    if (!(u > 0.281 && u < 0.719 && v > 0.281 && v < 0.719)) continue;
                    const Rgba got = rect_integral(*p->texture, u, v, u + e, v + e);
                    const Col want = point_color(sc, u + e / 2, v + e / 2);
                    worst = std::max({worst, std::fabs(got.r / (e * e) - double(want.r)),
                                      std::fabs(got.g / (e * e) - double(want.g)),
                                      std::fabs(got.b / (e * e) - double(want.b))});
                }
            }
        std::printf(
            "radial rings (%s): %zu boundaries, max error at them %.3g (tolerance %.3g), "
            "%llu bytes\n",
            linear_light ? "linearRGB" : "sRGB", rings.size(), worst,
            packer::vector::RADIAL_TOLERANCE, (unsigned long long)p->summary.packed_bytes);
        EXPECT_LE(worst, packer::vector::RADIAL_TOLERANCE);
    }
}

}  // namespace
}  // namespace areal::vtest
