// Exact rectangle integrals from the RSAT summed-area table (formats/SPEC.md 3.3).
//
// The table is untrusted (the reader checks its size, not its values): every difference of
// table entries is taken in unsigned 64-bit arithmetic, which wraps instead of overflowing,
// and every index is clamped into the table, so a hostile table gives garbage colours but
// never undefined behaviour.
#include "raster_sat.hpp"
#include "rgba_math.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace areal::detail {

namespace {

/// A coordinate t split into two halves of at most 26 significant bits (Veltkamp), so that
/// th * n and tl * n are exact products for any n <= 2^16 (17 bits): the exact (t + s) * n is
/// then available without a fused multiply-add (a library call on baseline x86-64).
struct Split {
    double hi, lo;
};

Split split(double t) {
    const double c = 134217729.0 * t;  // 2^27 + 1
    const double hi = c - (c - t);
    return {hi, t - hi};
}

/// (t + s) * n - k for an integer k (s * n - k passed as `offset`), rounded at most twice and
/// with the sign of the exact value: th * n + offset is exact when the result is small
/// (Sterbenz: th * n is then within a factor of two of -offset), and adding tl * n rounds
/// once. So a partial-texel extent of 1e-9 texel keeps its relative precision, where t * n
/// rounded first would carry an absolute error of an ulp of n (1e-13 texel for n = 1024).
double scaled_minus(const Split& t, double nd, double offset) {
    return (t.hi * nd + offset) + t.lo * nd;
}

/// The texel that t + s (in [0,1]) falls in: the rounded (t + s) * n could land on the
/// wrong side of a texel line; scaled_minus has the sign of the exact difference.
int texel_index(const Split& t, double sn, double nd, int n) {
    const double x = scaled_minus(t, nd, sn);
    int i = x > 0.0 ? int(x) : 0;  // x >= 0 up to rounding: truncation is floor
    if (i > n - 1) i = n - 1;
    if (i > 0 && scaled_minus(t, nd, sn - double(i)) < 0.0) --i;
    else if (i + 1 < n && scaled_minus(t, nd, sn - double(i + 1)) >= 0.0) ++i;
    return i;
}

/// axis_blocks for s == 0 on an axis whose texel count n is a power of two: t * n is then
/// exact (a scaling by a power of two), so the texel of t is int(t * n) with no correction
/// step, and the partial extents (i0 + 1) - t0 n and t1 n - i1 are each rounded once (where
/// scaled_minus may round twice). Same blocks as the general path, with weights at least as
/// exact. t0 < t1, both in [0,1].
RasterAxis axis_blocks_pow2(double t0, double t1, int n) {
    RasterAxis out;
    const double nd = double(n);
    const double x0 = t0 * nd, x1 = t1 * nd;
    const int i0 = std::min(int(x0), n - 1);  // x0 >= 0: truncation is floor
    int i1 = std::min(int(x1), n - 1);
    if (i1 > i0 && double(i1) == x1) --i1;  // t1 on a texel line ends the previous texel
    out.line[0] = i0;
    out.line[1] = i0 + 1;
    if (i0 == i1) {
        // Inside one texel: t1 - t0 is exact when t0, t1 are close (Sterbenz), so a
        // rectangle of 1e-9 texel keeps full relative precision.
        out.weight[0] = std::min((t1 - t0) * nd, 1.0);
        out.count = 1;
        out.length = out.weight[0];
        return out;
    }
    out.weight[0] = std::min(double(i0 + 1) - x0, 1.0);
    int b = 1;
    if (i1 > i0 + 1) {
        out.line[2] = i1;
        out.weight[1] = 1.0;
        b = 2;
    }
    out.line[b + 1] = i1 + 1;
    out.weight[b] = std::min(x1 - double(i1), 1.0);
    out.count = b + 1;
    out.length = out.weight[0] + double(i1 - i0 - 1) + out.weight[b];
    return out;
}

/// The blocks of [t0 + s, t1 + s] on an axis of n texels (s a small integer, see
/// integrate_shifted; 0 for integrate).
RasterAxis axis_blocks(double t0, double t1, double s, int n) {
    RasterAxis out;
    // Clamp into [0,1] (the contract); NaN fails both comparisons and becomes 0 / 1.
    const double lo = -s, hi = 1.0 - s;
    t0 = t0 > lo ? std::min(t0, hi) : lo;
    t1 = t1 < hi ? std::max(t1, lo) : hi;
    if (!(t1 > t0)) return out;
    if (s == 0.0 && (n & (n - 1)) == 0) return axis_blocks_pow2(t0, t1, n);
    const double nd = double(n), sn = s * nd;
    const Split s0 = split(t0), s1 = split(t1);
    const int i0 = texel_index(s0, sn, nd, n);
    // The last texel the interval reaches into: t1 on a texel line ends the previous one.
    int i1 = texel_index(s1, sn, nd, n);
    if (i1 > i0 && scaled_minus(s1, nd, sn - double(i1)) <= 0.0) --i1;
    if (i0 == i1) {
        // Inside one texel: t1 - t0 is exact when t0, t1 are close (Sterbenz), so a
        // rectangle of 1e-9 texel keeps full relative precision.
        out.line[0] = i0;
        out.line[1] = i0 + 1;
        out.weight[0] = std::min((t1 - t0) * nd, 1.0);
        out.count = 1;
        out.length = out.weight[0];
        return out;
    }
    // The partial extents (i0+1) - (t0+s)*n and (t1+s)*n - i1, each nearly exact.
    out.line[0] = i0;
    out.line[1] = i0 + 1;
    out.weight[0] = std::min(-scaled_minus(s0, nd, sn - double(i0 + 1)), 1.0);
    int b = 1;
    if (i1 > i0 + 1) {
        out.line[2] = i1;
        out.weight[1] = 1.0;
        b = 2;
    }
    out.line[b + 1] = i1 + 1;
    out.weight[b] = std::min(scaled_minus(s1, nd, sn - double(i1)), 1.0);
    out.count = b + 1;
    out.length = out.weight[0] + double(i1 - i0 - 1) + out.weight[b];
    return out;
}

/// block_sums for NU x NV blocks (see below).
template <int C, int NU, int NV>
void block_sums_fixed(const std::int64_t* table, std::size_t row, const RasterAxis& u,
                      const RasterAxis& v, double* sum) {
    std::uint64_t d[NV + 1][NU][C];
    for (int q = 0; q <= NV; ++q) {
        const std::int64_t* line = table + std::size_t(v.line[q]) * row * C;
        const std::int64_t* e = line + std::size_t(u.line[0]) * C;
        for (int p = 0; p < NU; ++p) {
            const std::int64_t* f = line + std::size_t(u.line[p + 1]) * C;
            for (int c = 0; c < C; ++c) d[q][p][c] = std::uint64_t(f[c]) - std::uint64_t(e[c]);
            e = f;
        }
    }
    double acc[C] = {};
    for (int q = 0; q < NV; ++q)
        for (int p = 0; p < NU; ++p) {
            const double w = u.weight[p] * v.weight[q];
            for (int c = 0; c < C; ++c)  // two's complement conversion of the wrapped sum
                acc[c] += w * double(std::int64_t(d[q + 1][p][c] - d[q][p][c]));
        }
    for (int c = 0; c < C; ++c) sum[c] = acc[c];
}

/// Eq. (3) per block: the weighted colour of a block is the exact integer sum of its texels
/// times the covered fraction on each axis. The sum is a difference of differences of table
/// entries (wrapping): D[q][p] = F[line_v q][line_u p+1] - F[line_v q][line_u p] once per
/// table row and u block, then block (p, q) = D[q+1][p] - D[q][p]. The channel count and
/// both block counts are template parameters, one instance per case, so that every loop
/// unrolls: a fragment inside one texel reads its 2 x 2 entries per channel and does one
/// product, one inside a texel row or column 2 x 3 or 2 x 4.
template <int C>
void block_sums(const std::int64_t* table, std::size_t row, const RasterAxis& u,
                const RasterAxis& v, double* sum) {
    switch (u.count * 4 + v.count) {
        case 1 * 4 + 1: block_sums_fixed<C, 1, 1>(table, row, u, v, sum); break;
        case 1 * 4 + 2: block_sums_fixed<C, 1, 2>(table, row, u, v, sum); break;
        case 1 * 4 + 3: block_sums_fixed<C, 1, 3>(table, row, u, v, sum); break;
        case 2 * 4 + 1: block_sums_fixed<C, 2, 1>(table, row, u, v, sum); break;
        case 2 * 4 + 2: block_sums_fixed<C, 2, 2>(table, row, u, v, sum); break;
        case 2 * 4 + 3: block_sums_fixed<C, 2, 3>(table, row, u, v, sum); break;
        case 3 * 4 + 1: block_sums_fixed<C, 3, 1>(table, row, u, v, sum); break;
        case 3 * 4 + 2: block_sums_fixed<C, 3, 2>(table, row, u, v, sum); break;
        default: block_sums_fixed<C, 3, 3>(table, row, u, v, sum); break;  // counts <= 3
    }
}

}  // namespace

RasterSat::RasterSat(const format::RasterSatRecord* record, const std::int64_t* table) {
    if (record == nullptr || table == nullptr) return;
    m_width = int(record->width);
    m_height = int(record->height);
    m_channels = int(record->channels);
    if (m_width < 1 || m_height < 1 || m_channels < 1 || m_channels > 4) {
        // The reader rejects this; stay invalid rather than index with it.
        m_width = m_height = m_channels = 0;
        return;
    }
    m_unit = std::ldexp(1.0, -record->fraction_bits);
    m_texel_area = 1.0 / (double(m_width) * double(m_height));  // of the unit texture
    m_table = table;
}

std::int64_t RasterSat::block_sum(int i0, int j0, int i1, int j1, int c) const {
    if (!valid() || c < 0 || c >= m_channels) return 0;
    i0 = std::clamp(i0, 0, m_width);
    i1 = std::clamp(i1, 0, m_width);
    j0 = std::clamp(j0, 0, m_height);
    j1 = std::clamp(j1, 0, m_height);
    const std::size_t row = std::size_t(m_width) + 1, ch = std::size_t(m_channels);
    auto at = [&](int x, int y) {
        return std::uint64_t(
            m_table[(std::size_t(y) * row + std::size_t(x)) * ch + std::size_t(c)]);
    };
    const std::uint64_t s = at(i1, j1) - at(i0, j1) - at(i1, j0) + at(i0, j0);
    return std::int64_t(s);  // two's complement (wrapping) conversion
}

namespace {

/// sum[c] = sum over texels t of w[t] * texel t's channel c, for texel rows j0 .. j0 + h - 1
/// and columns i0 .. i0 + w - 1 (C a template parameter so the channel loops unroll). Each
/// texel's value is the exact integer F[j+1][i+1] - F[j+1][i] - F[j][i+1] + F[j][i]
/// (wrapping); texels of weight 0 are skipped, and a run of texels of weight exactly 1 (the
/// inside of the cover) is one exact block sum of the same form, so the cost follows the
/// texels the cover's boundary crosses, not the block's area.
template <int C>
void weighted_sums(const std::int64_t* table, std::size_t row_entries, int i0, int j0, int w, int h,
                   const double* weights, double* sum) {
    double acc[C] = {};
    for (int j = 0; j < h; ++j) {
        const std::int64_t* top = table + std::size_t(j0 + j) * row_entries + std::size_t(i0) * C;
        const std::int64_t* bottom = top + row_entries;
        const double* wr = weights + std::size_t(j) * std::size_t(w);
        for (int i = 0; i < w;) {
            const double wt = wr[i];
            if (wt == 0.0) {
                ++i;
                continue;
            }
            int end = i + 1;  // texels [i, end) as one block: a run of weight 1, or one texel
            if (wt == 1.0)
                while (end < w && wr[end] == 1.0) ++end;
            const std::size_t a = std::size_t(i) * C, b = std::size_t(end) * C;
#pragma GCC unroll 4
            for (int c = 0; c < C; ++c) {  // two's complement conversion of the wrapped sum
                const std::uint64_t v =
                    (std::uint64_t(bottom[b + c]) - std::uint64_t(bottom[a + c])) -
                    (std::uint64_t(top[b + c]) - std::uint64_t(top[a + c]));
                acc[c] += wt * double(std::int64_t(v));
            }
            i = end;
        }
    }
    for (int c = 0; c < C; ++c) sum[c] = acc[c];
}

}  // namespace

bool RasterSat::integrate_weighted(int i0, int j0, int w, int h, const double* weights,
                                   Rgba* out) const {
    if (!valid() || w < 1 || w > PATCH_MAX_WIDTH || h < 1 || i0 < 0 || j0 < 0 || i0 > m_width - w ||
        j0 > m_height - h)
        return false;
    const std::size_t row = (std::size_t(m_width) + 1) * std::size_t(m_channels);
    double sum[4] = {0, 0, 0, 0};
    switch (m_channels) {
        case 1: weighted_sums<1>(m_table, row, i0, j0, w, h, weights, sum); break;
        case 2: weighted_sums<2>(m_table, row, i0, j0, w, h, weights, sum); break;
        case 3: weighted_sums<3>(m_table, row, i0, j0, w, h, weights, sum); break;
        default: weighted_sums<4>(m_table, row, i0, j0, w, h, weights, sum); break;
    }
    double covered = 0;  // in texels: the alpha of channels without one
    for (std::size_t t = 0, n = std::size_t(w) * std::size_t(h); t < n; ++t) covered += weights[t];
    const double scale = m_unit * m_texel_area;
    for (double& x : sum) x *= scale;
    *out = expand(sum, covered * m_texel_area);
    return true;
}

Rgba RasterSat::expand(const double* values, double alpha_one) const {
    return expand_channels(values, m_channels, alpha_one);
}

Rgba RasterSat::texel(int i, int j) const {
    if (!valid()) return {};
    i = std::clamp(i, 0, m_width - 1);
    j = std::clamp(j, 0, m_height - 1);
    double v[4] = {0, 0, 0, 0};
    for (int c = 0; c < m_channels; ++c) v[c] = double(block_sum(i, j, i + 1, j + 1, c)) * m_unit;
    return expand(v, 1.0);
}

Rgba RasterSat::integrate(const UnitRect& r) const { return integrate_shifted(r, 0.0, 0.0); }

Rgba RasterSat::integrate_shifted(const UnitRect& r, double su, double sv) const {
    if (!valid()) return {};
    return integrate_axes(axis_blocks(r.u0, r.u1, su, m_width),
                          axis_blocks(r.v0, r.v1, sv, m_height));
}

RasterAxis RasterSat::axis_u(double t0, double t1, double shift) const {
    return valid() ? axis_blocks(t0, t1, shift, m_width) : RasterAxis{};
}

RasterAxis RasterSat::axis_v(double t0, double t1, double shift) const {
    return valid() ? axis_blocks(t0, t1, shift, m_height) : RasterAxis{};
}

namespace {

/// A RasterAxis is safe to index the table with: 1..3 blocks, lines increasing within
/// [0, n]. Those from axis_blocks always are; this guards hand-made ones.
bool valid_axis(const RasterAxis& a, int n) {
    if (a.count < 1 || a.count > 3 || a.line[0] < 0 || a.line[a.count] > n) return false;
    for (int b = 0; b < a.count; ++b)
        if (a.line[b] >= a.line[b + 1]) return false;
    return true;
}

}  // namespace

Rgba RasterSat::integrate_axes(const RasterAxis& u, const RasterAxis& v) const {
    if (!valid() || !valid_axis(u, m_width) || !valid_axis(v, m_height)) return {};
    const std::size_t row = std::size_t(m_width) + 1;
    double sum[4] = {0, 0, 0, 0};
    switch (m_channels) {
        case 1: block_sums<1>(m_table, row, u, v, sum); break;
        case 2: block_sums<2>(m_table, row, u, v, sum); break;
        case 3: block_sums<3>(m_table, row, u, v, sum); break;
        default: block_sums<4>(m_table, row, u, v, sum); break;
    }
    const double scale = m_unit * m_texel_area;
    for (double& x : sum) x *= scale;
    return expand(sum, u.length * v.length * m_texel_area);
}

}  // namespace areal::detail
