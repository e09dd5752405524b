// Raster depth limits: the kept level from the options, and the exact box averaging of the
// decoded image onto the kept texels (raster_depth.hpp).
#include "raster_depth.hpp"

#include "memory_budget.hpp"

#include <areal/format/layout.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace areal::packer {

namespace {

/// The most source texels a kept texel spans on one axis in one pass: a reduction by more
/// than 2^5 per axis runs as two passes (raster_kept_side's powers of two nest, so the box
/// average of box averages over equal squares is the box average).
constexpr int MAX_PASS_FACTOR = 32;

/// How the kept texels of one axis cover the source texels: kept texel k of m (a power of
/// two, or m = n: the axis is kept whole) is [k n / m, (k + 1) n / m) in source texel
/// coordinates. n / m is n 2^-L, so the ends are exact doubles and so are the covered
/// lengths min(b, i + 1) - max(a, i).
struct AxisSpans {
    std::vector<int> first, count;  ///< per kept texel: its first source texel, how many
    std::vector<double> weight;     ///< per kept texel, MAX_PASS_FACTOR + 1 covered lengths
    double step = 1;                ///< a kept texel's width in source texels

    AxisSpans(int n, int m) : first(std::size_t(m)), count(std::size_t(m)) {
        weight.assign(std::size_t(m) * (MAX_PASS_FACTOR + 1), 0.0);
        step = double(n) / double(m);
        for (int k = 0; k < m; ++k) {
            const double a = double(k) * step, b = double(k + 1) * step;
            const int i0 = int(std::floor(a)), i1 = std::min(n, int(std::ceil(b)));
            first[std::size_t(k)] = i0;
            count[std::size_t(k)] = i1 - i0;
            for (int i = i0; i < i1; ++i)
                weight[std::size_t(k) * (MAX_PASS_FACTOR + 1) + std::size_t(i - i0)] =
                    std::min(b, double(i + 1)) - std::max(a, double(i));
        }
    }
    const double* weights(int k) const {
        return weight.data() + std::size_t(k) * (MAX_PASS_FACTOR + 1);
    }
};

}  // namespace

std::uint32_t raster_full_level(int width, int height) {
    const auto side = std::uint32_t(std::max(width, height));
    std::uint32_t d = 0;
    while ((std::uint64_t(1) << d) < side) ++d;
    return d;
}

std::uint32_t raster_kept_level(const PackOptions& options, int width, int height) {
    const std::uint32_t full = raster_full_level(width, height);
    if (options.max_level >= 0) {
        if (options.max_level > int(format::MAX_TREE_DEPTH))
            throw PackError("--max-level " + std::to_string(options.max_level) + " is not 0..48");
        return std::min(full, std::uint32_t(options.max_level));
    }
    if (options.finest_footprint != 0) {
        if (!(options.finest_footprint > 0) || !(options.finest_footprint <= 1))
            throw PackError("--finest-footprint " + format_number(options.finest_footprint) +
                            " is not in (0, 1] (unit-texture units)");
        // One level finer than the first whose squares are no wider than the footprint (the
        // SVG rule, vector_pack.cpp, keeps exact geometry in its finest leaves; a raster's
        // kept texels are averages, so they get half the footprint's width: measured on the
        // 8-octave noise at 4096^2, footprints X..4X wide then stay within 0.004 of full
        // resolution, against 0.015 at the SVG rule; docs/BENCHMARKS.md). The 1e-12 keeps
        // an exact power of two from rounding up a level.
        const double level =
            std::ceil(std::log2(1.0 / options.finest_footprint) - 1e-12) + RASTER_FOOTPRINT_MARGIN;
        return std::min(full, std::uint32_t(std::max(0.0, level)));
    }
    return full;
}

int raster_kept_side(int n, std::uint32_t level) {
    return level >= 30 ? n : std::min(n, 1 << level);
}

void reduce_decoded(RasterTable& table, int width, int height, std::vector<RowStats>& stats,
                    const std::string& what) {
    const int W = table.width, H = table.height, C = table.channels;
    if (width == W && height == H) return;
    if (W > width * MAX_PASS_FACTOR || H > height * MAX_PASS_FACTOR) {
        reduce_decoded(table, std::min(W, width * MAX_PASS_FACTOR),
                       std::min(H, height * MAX_PASS_FACTOR), stats, what);
        reduce_decoded(table, width, height, stats, what);
        return;
    }
    RasterTable kept = allocate_table(width, height, C, what);
    const AxisSpans ax(W, width), ay(H, height);
    const double area = ax.step * ay.step;  // a kept texel, in source texels
    std::vector<RowStats> kept_stats(static_cast<std::size_t>(height));
    const std::size_t row_values = std::size_t(width) * std::size_t(C);
    tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& r) {
        std::vector<double> sum(row_values);
        for (int jk = r.begin(); jk < r.end(); ++jk) {
            // Kept row jk: its source rows, each source texel weighted by the area of it the
            // kept texel covers, summed in a fixed order (any thread count, same bytes).
            std::fill(sum.begin(), sum.end(), 0.0);
            const double* wy = ay.weights(jk);
            for (int t = 0; t < ay.count[std::size_t(jk)]; ++t) {
                const std::int64_t* src =
                    table.table() + std::size_t(ay.first[std::size_t(jk)] + t + 1) * table.row +
                    std::size_t(C);
                for (int ik = 0; ik < width; ++ik) {
                    const double* wx = ax.weights(ik);
                    const std::int64_t* px =
                        src + std::size_t(ax.first[std::size_t(ik)]) * std::size_t(C);
                    double* out = sum.data() + std::size_t(ik) * std::size_t(C);
                    for (int s = 0; s < ax.count[std::size_t(ik)]; ++s) {
                        const double w = wx[s] * wy[t];
                        for (int c = 0; c < C; ++c)
                            out[c] += w * load_double(px + std::size_t(s) * std::size_t(C) +
                                                      std::size_t(c));
                    }
                }
            }
            std::int64_t* row = kept.table() + std::size_t(jk + 1) * kept.row;
            for (int c = 0; c < C; ++c) row[c] = 0;  // column 0 of the table
            RowStats& s = kept_stats[std::size_t(jk)];
            for (std::size_t k = 0; k < row_values; ++k) {
                const double v = sum[k] / area;
                s.max_abs = std::max(s.max_abs, std::fabs(v));
                store_double(row + std::size_t(C) + k, v);
            }
        }
    });
    // Uniformity against kept texel (0, 0), as the decoder decides it (raster_source.cpp).
    double reference[4] = {0, 0, 0, 0};
    for (int c = 0; c < C; ++c)
        reference[c] = load_double(kept.table() + kept.row + std::size_t(C) + std::size_t(c));
    tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& r) {
        for (int jk = r.begin(); jk < r.end(); ++jk) {
            const std::int64_t* row =
                kept.table() + std::size_t(jk + 1) * kept.row + std::size_t(C);
            RowStats& s = kept_stats[std::size_t(jk)];
            for (std::size_t k = 0; k < row_values && s.uniform; ++k)
                s.uniform = load_double(row + k) == reference[k % std::size_t(C)];
        }
    });
    table = std::move(kept);
    stats = std::move(kept_stats);
}

}  // namespace areal::packer
