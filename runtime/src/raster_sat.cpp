// Exact rectangle integrals from the RSAT summed-area table (formats/SPEC.md 3.3).
//
// The table is untrusted (the reader checks its size, not its values): every difference of
// table entries is taken in unsigned 64-bit arithmetic, which wraps instead of overflowing,
// and every index is clamped into the table, so a hostile table gives garbage colours but
// never undefined behaviour.
#include "raster_sat.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace areal::detail {

namespace {

/// One axis of a rectangle in texel units: up to three blocks of texels, block b covering
/// texels [line[b], line[b+1]), each with the fraction of it the rectangle covers. A partial
/// first texel, the whole texels between (weight 1) and a partial last texel: the weights
/// are positive extents, never differences of large numbers, so nothing cancels.
struct AxisBlocks {
    int line[4] = {0, 0, 0, 0};
    double weight[3] = {0, 0, 0};
    int count = 0;
};

/// The texel that t (in [0,1]) falls in, from the exact product t * n: t * n rounded could
/// land on the wrong side of a texel line, fma(t, n, -i) has the sign of the exact t*n - i.
int texel_index(double t, double nd, int n) {
    int i = int(std::floor(t * nd));
    if (i > 0 && std::fma(t, nd, -double(i)) < 0.0) --i;
    else if (i + 1 < n && std::fma(t, nd, -double(i + 1)) >= 0.0) ++i;
    return std::clamp(i, 0, n - 1);
}

AxisBlocks axis_blocks(double t0, double t1, int n) {
    AxisBlocks out;
    // Clamp into [0,1] (the contract); NaN fails both comparisons and becomes 0 / 1.
    t0 = t0 > 0.0 ? std::min(t0, 1.0) : 0.0;
    t1 = t1 < 1.0 ? std::max(t1, 0.0) : 1.0;
    if (!(t1 > t0)) return out;
    const double nd = double(n);
    const int i0 = texel_index(t0, nd, n);
    // The last texel the interval reaches into: t1 on a texel line ends the previous one.
    int i1 = texel_index(t1, nd, n);
    if (i1 > i0 && std::fma(t1, nd, -double(i1)) <= 0.0) --i1;
    if (i0 == i1) {
        // Inside one texel: t1 - t0 is exact when t0, t1 are close (Sterbenz), so a
        // rectangle of 1e-9 texel keeps full relative precision.
        out.line[0] = i0;
        out.line[1] = i0 + 1;
        out.weight[0] = std::min((t1 - t0) * nd, 1.0);
        out.count = 1;
        return out;
    }
    // The partial extents from fma: (i0+1) - t0*n and t1*n - i1 rounded once each, so an
    // interval of 1e-9 texel that straddles a texel line keeps its relative precision too
    // (t*n rounded first would carry an absolute error of an ulp of n, 1e-13 texel).
    out.line[0] = i0;
    out.line[1] = i0 + 1;
    out.weight[0] = std::min(-std::fma(t0, nd, -double(i0 + 1)), 1.0);
    int b = 1;
    if (i1 > i0 + 1) {
        out.line[2] = i1;
        out.weight[1] = 1.0;
        b = 2;
    }
    out.line[b + 1] = i1 + 1;
    out.weight[b] = std::min(std::fma(t1, nd, -double(i1)), 1.0);
    out.count = b + 1;
    return out;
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
        return std::uint64_t(m_table[(std::size_t(y) * row + std::size_t(x)) * ch + std::size_t(c)]);
    };
    const std::uint64_t s = at(i1, j1) - at(i0, j1) - at(i1, j0) + at(i0, j0);
    return std::int64_t(s);  // two's complement (wrapping) conversion
}

Rgba RasterSat::expand(const double* values, double alpha_one) const {
    Rgba out;
    switch (m_channels) {
        case 1: out = {values[0], values[0], values[0], alpha_one}; break;
        case 2: out = {values[0], values[0], values[0], values[1]}; break;
        case 3: out = {values[0], values[1], values[2], alpha_one}; break;
        case 4: out = {values[0], values[1], values[2], values[3]}; break;
        default: break;
    }
    return out;
}

Rgba RasterSat::texel(int i, int j) const {
    if (!valid()) return {};
    i = std::clamp(i, 0, m_width - 1);
    j = std::clamp(j, 0, m_height - 1);
    double v[4] = {0, 0, 0, 0};
    for (int c = 0; c < m_channels; ++c) v[c] = double(block_sum(i, j, i + 1, j + 1, c)) * m_unit;
    return expand(v, 1.0);
}

Rgba RasterSat::integrate(const UnitRect& r) const {
    if (!valid()) return {};
    const AxisBlocks bu = axis_blocks(r.u0, r.u1, m_width);
    const AxisBlocks bv = axis_blocks(r.v0, r.v1, m_height);
    if (bu.count == 0 || bv.count == 0) return {};

    // Read the (count+1) x (count+1) grid of table entries at the block lines once (at most
    // 16 corners per channel instead of 36), then difference them per block.
    const int C = m_channels;
    const std::size_t row = std::size_t(m_width) + 1;
    std::uint64_t corner[4][4][4];
    for (int q = 0; q <= bv.count; ++q)
        for (int p = 0; p <= bu.count; ++p) {
            const std::int64_t* e =
                m_table + (std::size_t(bv.line[q]) * row + std::size_t(bu.line[p])) * std::size_t(C);
            for (int c = 0; c < C; ++c) corner[q][p][c] = std::uint64_t(e[c]);
        }

    // Eq. (3) per block: the weighted colour is the exact integer sum of its texels times
    // the covered fraction on each axis; texel area is 1/(W*H) of the unit texture.
    double sum[4] = {0, 0, 0, 0};
    for (int q = 0; q < bv.count; ++q)
        for (int p = 0; p < bu.count; ++p) {
            const double w = bu.weight[p] * bv.weight[q];
            for (int c = 0; c < C; ++c) {
                const std::uint64_t s = corner[q + 1][p + 1][c] - corner[q][p + 1][c] -
                                        corner[q + 1][p][c] + corner[q][p][c];
                sum[c] += w * double(std::int64_t(s));
            }
        }
    const double scale = m_unit / (double(m_width) * double(m_height));
    double area_texels = 0;  // covered area in texels, for the implied alpha of 1
    {
        double su = 0, sv = 0;
        for (int p = 0; p < bu.count; ++p) su += bu.weight[p] * double(bu.line[p + 1] - bu.line[p]);
        for (int q = 0; q < bv.count; ++q) sv += bv.weight[q] * double(bv.line[q + 1] - bv.line[q]);
        area_texels = su * sv;
    }
    for (int c = 0; c < C; ++c) sum[c] *= scale;
    return expand(sum, area_texels / (double(m_width) * double(m_height)));
}

}  // namespace areal::detail
