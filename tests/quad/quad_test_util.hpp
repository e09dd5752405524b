// Shared helpers of the quad tests: independent references (the texture looked up straight
// from the in-memory image, a point-in-quad test, stratified supersampling with a rigorous
// error bound), textures with closed-form integrals, random quads.
#pragma once

#include "../runtime/reference.hpp"  // reference_rect (brute force in long double), channel()
#include "packed_texture_fixture.hpp"

#include <areal/areal.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace areal::test {

using Quad = std::array<Vec2, 4>;

inline std::string describe(const Quad& q) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "quad (%.17g, %.17g) (%.17g, %.17g) (%.17g, %.17g) (%.17g, %.17g)", q[0].x,
                  q[0].y, q[1].x, q[1].y, q[2].x, q[2].y, q[3].x, q[3].y);
    return buf;
}

/// Per-channel max - min over the image: the "value range" the delta bounds refer to.
inline std::array<double, 4> value_range(const Image& img) {
    std::array<double, 4> lo{1e300, 1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300, -1e300};
    for (int j = 0; j < img.height; ++j)
        for (int i = 0; i < img.width; ++i)
            for (int c = 0; c < 4; ++c) {
                lo[c] = std::min(lo[c], img.at(i, j, c));
                hi[c] = std::max(hi[c], img.at(i, j, c));
            }
    std::array<double, 4> r{};
    for (int c = 0; c < 4; ++c) r[c] = hi[c] - lo[c];
    return r;
}

// ---- An independent model of the wrapped texture plane (straight from the image) -------

/// Where plane coordinate x lands in the unit texture: the texel index, or -1 outside
/// (Wrap::border). Written from the definitions in areal.hpp, not from the runtime's code.
inline int wrap_texel(double x, Wrap w, int n) {
    double u = 0;
    switch (w) {
        case Wrap::periodic: u = x - std::floor(x); break;
        case Wrap::mirror: {
            const double t = std::floor(x);
            u = x - t;
            if (std::fmod(std::fabs(t), 2.0) == 1.0) u = 1.0 - u;
            break;
        }
        case Wrap::clamp: u = std::min(std::max(x, 0.0), 1.0); break;
        case Wrap::border:
            if (x < 0.0 || x >= 1.0) return -1;
            u = x;
            break;
    }
    return std::min(n - 1, std::max(0, int(std::floor(u * n))));
}

/// Texel key of a plane point: j * W + i, or -2 for the border colour.
inline std::int64_t texel_key(const Image& img, double x, double y, const SampleOptions& o) {
    const int i = wrap_texel(x, o.wrap_u, img.width), j = wrap_texel(y, o.wrap_v, img.height);
    if (i < 0 || j < 0) return -2;
    return std::int64_t(j) * img.width + i;
}

inline Rgba key_colour(const Image& img, std::int64_t key, const SampleOptions& o) {
    if (key == -2) return o.border;
    const int i = int(key % img.width), j = int(key / img.width);
    return {img.at(i, j, 0), img.at(i, j, 1), img.at(i, j, 2), img.at(i, j, 3)};
}

/// Even-odd point-in-quad: the interior of a simple quad, or the union of both lobes of a
/// bow-tie (the region areal integrates).
inline bool inside_quad(const Quad& q, double x, double y) {
    bool in = false;
    for (int i = 0, j = 3; i < 4; j = i++) {
        if ((q[i].y > y) != (q[j].y > y)) {
            const double xc = q[i].x + (y - q[i].y) * (q[j].x - q[i].x) / (q[j].y - q[i].y);
            if (x < xc) in = !in;
        }
    }
    return in;
}

// ---- Stratified supersampling with a rigorous tolerance ---------------------------------

struct Supersampled {
    double integral[4] = {0, 0, 0, 0};
    double tolerance[4] = {0, 0, 0, 0};
    double area = 0;  ///< sampled area estimate
    double cell = 0;  ///< area of one stratum
    std::int64_t samples = 0, boundary_strata = 0;
};

/// The integral over the quad by n x n jittered stratified samples of its bounding box.
///
/// Why the tolerance is rigorous: the integrand g = colour * 1[inside] is constant on every
/// stratum that no side of the quad and no texel line (or tile border) passes through. Such
/// strata are found conservatively: a stratum is a boundary stratum when its four corners do
/// not all have the same key (inside/outside and texel), or when a side of the quad passes
/// through it or a neighbour (the sides are sampled at a quarter of a stratum and every
/// stratum within one of a sample point is flagged: that catches thin wedges between two
/// sides that leave the corners unchanged). Non-boundary strata contribute exactly. Each
/// boundary stratum contributes an independent variable bounded in an interval of width
/// A * span (A the stratum's area, span = max(hi, 0) - min(lo, 0) of the channel), so by
/// Hoeffding's inequality P(|error| >= t) <= 2 exp(-2 t^2 / (N_b (A span)^2)); with
/// t = 4.5 sqrt(N_b) A span that is 2 e^-40.5 < 1e-17: the test cannot fail by chance.
inline Supersampled supersample(const Image& img, const Quad& q, const SampleOptions& o, int n,
                                std::uint64_t seed) {
    double x0 = q[0].x, x1 = q[0].x, y0 = q[0].y, y1 = q[0].y;
    for (const Vec2& p : q) {
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    const double hx = (x1 - x0) / n, hy = (y1 - y0) / n, cell = hx * hy;
    // Corner keys on the (n+1)^2 lattice: -1 outside the quad, else the texel key.
    std::vector<std::int64_t> key(std::size_t(n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double x = x0 + i * hx, y = y0 + j * hy;
            key[std::size_t(j) * (n + 1) + i] = inside_quad(q, x, y) ? texel_key(img, x, y, o) : -1;
        }
    std::vector<std::uint8_t> flag(std::size_t(n) * n, 0);
    for (int e = 0; e < 4; ++e) {
        const Vec2 a = q[e], b = q[(e + 1) % 4];
        const double len = std::max(std::fabs(b.x - a.x) / hx, std::fabs(b.y - a.y) / hy);
        const int steps = int(std::ceil(len * 4.0)) + 1;
        for (int s = 0; s <= steps; ++s) {
            const double t = double(s) / steps;
            const int ci = int(std::floor((a.x + t * (b.x - a.x) - x0) / hx));
            const int cj = int(std::floor((a.y + t * (b.y - a.y) - y0) / hy));
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di) {
                    const int i = ci + di, j = cj + dj;
                    if (i >= 0 && i < n && j >= 0 && j < n) flag[std::size_t(j) * n + i] = 1;
                }
        }
    }
    std::array<double, 4> lo{0, 0, 0, 0}, hi{0, 0, 0, 0};  // spans include 0 (outside)
    for (int j = 0; j < img.height; ++j)
        for (int i = 0; i < img.width; ++i)
            for (int c = 0; c < 4; ++c) {
                lo[c] = std::min(lo[c], img.at(i, j, c));
                hi[c] = std::max(hi[c], img.at(i, j, c));
            }
    for (int c = 0; c < 4; ++c) {
        lo[c] = std::min(lo[c], channel(o.border, c));
        hi[c] = std::max(hi[c], channel(o.border, c));
    }
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    Supersampled r;
    double sum[4] = {0, 0, 0, 0};
    double inside_count = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::size_t k00 = std::size_t(j) * (n + 1) + i;
            const bool boundary = flag[std::size_t(j) * n + i] || key[k00] != key[k00 + 1] ||
                                  key[k00] != key[k00 + n + 1] || key[k00] != key[k00 + n + 2];
            if (boundary) ++r.boundary_strata;
            const double x = x0 + (i + u01(rng)) * hx, y = y0 + (j + u01(rng)) * hy;
            ++r.samples;
            if (!inside_quad(q, x, y)) continue;
            inside_count += 1;
            const Rgba c = key_colour(img, texel_key(img, x, y, o), o);
            for (int k = 0; k < 4; ++k) sum[k] += channel(c, k);
        }
    for (int k = 0; k < 4; ++k) {
        r.integral[k] = sum[k] * cell;
        r.tolerance[k] = 4.5 * std::sqrt(double(r.boundary_strata)) * cell * (hi[k] - lo[k]) +
                         1e-12 * std::fabs(r.integral[k]);  // + summation rounding
    }
    r.area = inside_count * cell;
    r.cell = cell;
    return r;
}

// ---- Textures with closed forms ----------------------------------------------------------

inline Image constant_image(int w, int h, Rgba c) {
    Image img(w, h);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            img.at(i, j, 0) = c.r, img.at(i, j, 1) = c.g, img.at(i, j, 2) = c.b,
                         img.at(i, j, 3) = c.a;
        }
    return img;
}

/// 2 x 2 checker: texels (0,0) and (1,1) white (1,1,1,1), the others black (0,0,0,1).
inline Image checker_2x2() {
    Image img(2, 2);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const double v = (i + j) % 2 == 0 ? 1.0 : 0.0;
            img.at(i, j, 0) = img.at(i, j, 1) = img.at(i, j, 2) = v;
            img.at(i, j, 3) = 1.0;
        }
    return img;
}

/// W x 1 ramp: texel i has value (i + 0.5) / W in r, g, b (alpha 1). Values are multiples
/// of 2^-(log2 W + 1), exact in the table.
inline Image ramp_image(int w) {
    Image img(w, 1);
    for (int i = 0; i < w; ++i) {
        const double v = (i + 0.5) / w;
        img.at(i, 0, 0) = img.at(i, 0, 1) = img.at(i, 0, 2) = v;
        img.at(i, 0, 3) = 1.0;
    }
    return img;
}

// ---- Random quads ------------------------------------------------------------------------

/// A random quad: centre in [-range, range]^2, size log-uniform in [smin, smax] tiles, and a
/// shape drawn from convex (a jittered rotated rectangle), concave (one corner pushed inside)
/// and bow-tie (two corners swapped), with random anisotropy up to 1:20.
inline Quad random_quad(std::mt19937_64& rng, double range, double smin, double smax) {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double cx = (2 * u01(rng) - 1) * range, cy = (2 * u01(rng) - 1) * range;
    const double size = std::exp(std::log(smin) + (std::log(smax) - std::log(smin)) * u01(rng));
    const double aniso = std::exp(std::log(20.0) * u01(rng));
    const double ang = 6.283185307179586 * u01(rng);
    const double hw = size * 0.5, hh = size * 0.5 / aniso;
    const double base[4][2] = {{-hw, -hh}, {hw, -hh}, {hw, hh}, {-hw, hh}};
    Quad q;
    for (int k = 0; k < 4; ++k) {
        const double jx = base[k][0] + (u01(rng) - 0.5) * 0.6 * hw;
        const double jy = base[k][1] + (u01(rng) - 0.5) * 0.6 * hh;
        q[k] = {cx + jx * std::cos(ang) - jy * std::sin(ang),
                cy + jx * std::sin(ang) + jy * std::cos(ang)};
    }
    const double shape = u01(rng);
    if (shape < 0.2) {
        // Concave: pull corner 0 past the diagonal 1-3 towards corner 2.
        const double t = 0.55 + 0.3 * u01(rng);
        q[0] = {q[0].x + t * (q[2].x - q[0].x), q[0].y + t * (q[2].y - q[0].y)};
    } else if (shape < 0.35) {
        std::swap(q[1], q[2]);  // bow-tie
    }
    return q;
}

inline Status exact(const Texture& t, const Quad& q, const SampleOptions& o, QuadResult* r) {
    Error e;
    const Status s = t.integrate_quad_exact(q.data(), o, r, &e);
    EXPECT_EQ(s, Status::ok) << e.message << " for " << describe(q);
    return s;
}

/// integrate_quad through the article's cover (QuadOptions::cover_only), which these tests
/// check; the exact-when-cheaper switch has its own tests.
inline Status cover(const Texture& t, const Quad& q, const QuadOptions& o, QuadResult* r) {
    Error e;
    QuadOptions co = o;
    co.cover_only = true;
    const Status s = t.integrate_quad(q.data(), co, r, &e);
    EXPECT_EQ(s, Status::ok) << e.message << " for " << describe(q);
    return s;
}

}  // namespace areal::test
