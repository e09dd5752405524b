// An independent brute-force reference for rectangle integrals of a raster image through a
// wrap mode, written without the runtime's code or ideas beyond the definitions of SPEC.md:
// texel (i, j) of a W x H image is the constant rectangle [i/W,(i+1)/W) x [j/H,(j+1)/H), and
// the wrap modes of areal.hpp.
//
// The integral is separable: every wrap mode maps each axis on its own, so the integral of
// [a,b] x [c,d] is sum_i sum_j wu[i] wv[j] value[i][j] where wu[i] is the length of [a,b]
// that lands in texel column i. The reference computes those lengths in long double (x87,
// 64-bit significand) in plane texel units: a double coordinate times n <= 2048 is exact
// there and texel lines are integers, so a 1e-9-texel interval straddling a texel line or a
// tile border keeps its relative precision. Whole tiles are counted with a simple loop when there
// are few, and by their number (each adds 1/n to every column) when there are many.
#pragma once

#include "packed_texture_fixture.hpp"

#include <areal/areal.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

namespace areal::test {

using Real = long double;

/// Lengths (plane units) of an interval that land in each texel column of one axis.
struct AxisLengths {
    std::vector<Real> in;  ///< per texel
    Real outside = 0;      ///< Wrap::border: length outside [0,1]
    Real total = 0;        ///< b - a
};

/// Adds the part [lo, hi] of the plane that lies in tile t (t <= lo <= hi <= t + 1) to `w`:
/// in plane texel units X = x * n (exact in long double for a double x and n <= 2048) the
/// texel lines are the integers, so each overlap min(X1, k+1) - max(X0, k) is exact too; the
/// plane texel k is column k - t*n of the tile, reflected (n - 1 - column) when `reflect`.
inline void add_in_tile(std::vector<Real>& w, Real t, Real lo, Real hi, bool reflect) {
    const int n = int(w.size());
    const Real x0 = lo * n, x1 = hi * n, base = t * n;
    for (Real k = std::floor(x0); k < x1; k += 1) {
        const Real a = x0 > k ? x0 : k;
        const Real b = x1 < k + 1 ? x1 : k + 1;
        if (!(b > a)) continue;
        int col = int(k - base);
        if (col < 0 || col >= n) continue;  // only at lo == t + 1 or hi == t (empty)
        if (reflect) col = n - 1 - col;
        w[std::size_t(col)] += (b - a) / n;
    }
}

inline AxisLengths axis_lengths(double a_in, double b_in, Wrap wrap, int n) {
    AxisLengths out;
    out.in.assign(std::size_t(n), 0);
    const Real a = a_in, b = b_in;
    out.total = b - a;
    if (!(b > a)) return out;
    if (wrap == Wrap::clamp || wrap == Wrap::border) {
        const Real lo = a > 0 ? a : 0, hi = b < 1 ? b : 1;
        if (hi > lo) add_in_tile(out.in, 0, lo, hi, false);
        const Real left = a < 0 ? (b < 0 ? b : 0) - a : 0;
        const Real right = b > 1 ? b - (a > 1 ? a : 1) : 0;
        if (wrap == Wrap::clamp) {
            out.in[0] += left;  // the edge column extends to infinity
            out.in[std::size_t(n) - 1] += right;
        } else {
            out.outside = left + right;
        }
        return out;
    }
    // Periodic or mirror: tile by tile.
    const Real ta = std::floor(a), tb = std::floor(b);
    auto tile = [&](Real t, Real lo, Real hi) {
        // Mirror reflects the odd tiles. fmod on long double is exact.
        const bool odd = wrap == Wrap::mirror && std::fabs(std::fmod(t, Real(2))) == 1;
        add_in_tile(out.in, t, lo, hi, odd);
    };
    if (ta == tb) {
        tile(ta, a, b);
        return out;
    }
    tile(ta, a, ta + 1);
    tile(tb, tb, b);
    const Real whole = tb - ta - 1;
    if (whole <= 64) {
        for (Real t = ta + 1; t < tb; t += 1) tile(t, t, t + 1);
    } else {
        // Many whole tiles: each covers every column once, reflected or not.
        for (Real& w : out.in) w += whole / n;
    }
    return out;
}

/// Stored value of texel (i, j) for `channels` stored channels, expanded to RGBA as SPEC.md
/// 3.3 says (Y: r = g = b = Y; missing alpha: 1).
inline Rgba expanded_texel(const Image& img, int i, int j, int channels) {
    const double y = img.at(i, j, 0);
    switch (channels) {
        case 1: return {y, y, y, 1.0};
        case 2: return {y, y, y, img.at(i, j, 3)};
        case 3: return {img.at(i, j, 0), img.at(i, j, 1), img.at(i, j, 2), 1.0};
        default: return {img.at(i, j, 0), img.at(i, j, 1), img.at(i, j, 2), img.at(i, j, 3)};
    }
}

struct RefResult {
    Real integral[4] = {0, 0, 0, 0};
    Real area = 0;
    /// The mean colour, channel c (integral / area).
    double mean(int c) const { return double(integral[c] / area); }
};

/// Brute-force integral of img over [u0,u1] x [v0,v1] of the plane.
inline RefResult reference_rect(const Image& img, int channels, double u0, double v0, double u1,
                                double v1, const SampleOptions& o = {}) {
    const AxisLengths lu = axis_lengths(u0, u1, o.wrap_u, img.width);
    const AxisLengths lv = axis_lengths(v0, v1, o.wrap_v, img.height);
    RefResult r;
    r.area = lu.total * lv.total;
    Real inside_u = 0, inside_v = 0;
    for (Real w : lu.in) inside_u += w;
    for (Real w : lv.in) inside_v += w;
    for (int j = 0; j < img.height; ++j) {
        if (lv.in[std::size_t(j)] == 0) continue;
        for (int i = 0; i < img.width; ++i) {
            const Real w = lu.in[std::size_t(i)] * lv.in[std::size_t(j)];
            if (w == 0) continue;
            const Rgba t = expanded_texel(img, i, j, channels);
            r.integral[0] += w * t.r;
            r.integral[1] += w * t.g;
            r.integral[2] += w * t.b;
            r.integral[3] += w * t.a;
        }
    }
    // Border: everything not inside on both axes has the border colour.
    const Real border_area = r.area - inside_u * inside_v;
    if (o.wrap_u == Wrap::border || o.wrap_v == Wrap::border) {
        r.integral[0] += border_area * o.border.r;
        r.integral[1] += border_area * o.border.g;
        r.integral[2] += border_area * o.border.b;
        r.integral[3] += border_area * o.border.a;
    }
    return r;
}

inline double channel(const Rgba& c, int k) {
    return k == 0 ? c.r : k == 1 ? c.g : k == 2 ? c.b : c.a;
}

}  // namespace areal::test
