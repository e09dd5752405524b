// The raster payload: exact integrals from the RSAT summed-area table (formats/SPEC.md 3.3).
#pragma once

#include "leaf_square.hpp"

#include <areal/areal.hpp>
#include <areal/format/layout.hpp>

#include <cstddef>
#include <cstdint>

namespace areal::detail {

/// Widest block RasterSat::integrate_weighted takes (texels).
inline constexpr int PATCH_MAX_WIDTH = 64;

/// One axis of a rectangle in texel units (RasterSat::axis_u / axis_v): up to three blocks of
/// texels, block b covering texels [line[b], line[b+1]) with the fraction weight[b] of each
/// covered. A partial first texel, the whole texels between (weight 1) and a partial last
/// texel: the weights are positive extents, never differences of large numbers, so nothing
/// cancels.
struct RasterAxis {
    int line[4] = {0, 0, 0, 0};
    double weight[3] = {0, 0, 0};
    int count = 0;      ///< blocks; 0: the interval is empty
    double length = 0;  ///< covered length in texels, sum of weight[b] * texels in block b
};

/// A non-owning view of an RSAT section. Values of the table are untrusted: every integer
/// difference wraps (no UB), every index is in range.
class RasterSat {
  public:
    RasterSat() = default;
    RasterSat(const format::RasterSatRecord* record, const std::int64_t* table);

    bool valid() const { return m_table != nullptr; }
    int width() const { return m_width; }
    int height() const { return m_height; }
    int channels() const { return m_channels; }

    /// Exact integral (weighted colour, eq. 3) over r, in unit-texture area units.
    /// Splits r per axis into a partial first texel, whole texels and a partial last texel;
    /// the nine blocks are exact integer sums weighted by their (positive) fractional extents,
    /// so nothing cancels: a rectangle of 1e-9 texel is as exact as a whole tile.
    Rgba integrate(const UnitRect& r) const;

    /// integrate() over [r.u0 + su, r.u1 + su] x [r.v0 + sv, r.v1 + sv] for small integers
    /// su, sv, where those sums need not be doubles: texel coordinates come from
    /// fma(t, n, s * n), rounded once, so a rectangle just left of or above a tile border
    /// (plane coordinates in (-1/2, 0), AxisPiece::shifted) keeps its full precision.
    Rgba integrate_shifted(const UnitRect& r, double su, double sv) const;

    /// The axes of integrate_shifted on their own, so that a caller combining several
    /// pieces per axis (rect_integral.cpp: up to 3 x 3 child fragments) computes each once.
    RasterAxis axis_u(double t0, double t1, double shift = 0) const;
    RasterAxis axis_v(double t0, double t1, double shift = 0) const;

    /// Exact integral over the product of two axes (what integrate_shifted returns).
    Rgba integrate_axes(const RasterAxis& u, const RasterAxis& v) const;

    /// Colour of texel (i, j) (column i, row j from the top), clamped into range.
    Rgba texel(int i, int j) const;

    /// Exact sum of the whole texels [i0,i1) x [j0,j1), in fixed point, channel c.
    /// 0 <= i0 <= i1 <= width, 0 <= j0 <= j1 <= height.
    std::int64_t block_sum(int i0, int j0, int i1, int j1, int c) const;

    /// The weighted colour of texels [i0, i0 + w) x [j0, j0 + h) with per-texel weights
    /// (covered area in texels, row-major, weights[j * w + i] for texel (i0 + i, j0 + j)):
    /// sum of weight x texel value, each texel's value an exact integer sum from the table
    /// (the same arithmetic as integrate_axes, texel by texel). Missing alpha is the covered
    /// area. 1 <= w <= PATCH_MAX_WIDTH; false (nothing written) when the block is not inside
    /// the table.
    bool integrate_weighted(int i0, int j0, int w, int h, const double* weights, Rgba* out) const;

    /// 1 / (width * height): the area of one texel in the unit texture.
    double texel_area() const { return m_texel_area; }

    /// The prefix sums of texel row j at column line i, all channels: out[c] = F[j+1][i] -
    /// F[j][i] (wrapping), the sum of texels [0, i) of row j up to a constant per row that
    /// cancels in any difference of two of them. i is clamped into [0, width], j into
    /// [0, height - 1]. (Green's theorem in raster_green.cpp takes only such differences.)
    void row_prefix(int i, int j, std::int64_t* out) const {
        if (!valid()) return;
        switch (m_channels) {
            case 1: return row_prefix_c<1>(i, j, out);
            case 2: return row_prefix_c<2>(i, j, out);
            case 3: return row_prefix_c<3>(i, j, out);
            default: return row_prefix_c<4>(i, j, out);
        }
    }
    /// row_prefix of a valid table whose channel count is C (the Green walk's, whose channel
    /// loops are unrolled for it): the same clamps and reads.
    template <int C>
    void row_prefix_c(int i, int j, std::int64_t* out) const {
        i = i < 0 ? 0 : (i > m_width ? m_width : i);
        j = j < 0 ? 0 : (j > m_height - 1 ? m_height - 1 : j);
        const std::size_t row = (std::size_t(m_width) + 1) * std::size_t(C);
        const std::int64_t* top = m_table + std::size_t(j) * row + std::size_t(i) * std::size_t(C);
        const std::int64_t* bottom = top + row;
        for (int c = 0; c < C; ++c)
            out[c] = std::int64_t(std::uint64_t(bottom[c]) - std::uint64_t(top[c]));
    }

    /// 2^-fraction_bits: the value of one stored unit.
    double unit() const { return m_unit; }

    /// Expands stored channels (Y, YA, RGB, RGBA) into RGBA; missing alpha is `alpha_one`.
    Rgba expand(const double* values, double alpha_one) const;

  private:
    const std::int64_t* m_table = nullptr;
    int m_width = 0, m_height = 0, m_channels = 0;
    double m_unit = 0;
    double m_texel_area = 0;
};

}  // namespace areal::detail
