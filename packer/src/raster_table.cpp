// Quantisation and prefix sums of the summed-area table (SPEC.md 3.3).
//
// Determinism: every parallel step writes disjoint slots and integer sums are associative,
// so any thread count gives the same bytes.
#include "raster_table.hpp"

#include "memory_budget.hpp"

#include <areal/format/layout.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>

namespace areal::packer {

namespace fmt = areal::format;

std::uint64_t raster_table_bytes(int width, int height, int channels) {
    return fmt::raster_sat_section_size(std::uint64_t(width), std::uint64_t(height),
                                        std::uint64_t(channels));
}

RasterTable allocate_table(int width, int height, int channels, const std::string& what) {
    RasterTable t;
    t.width = width;
    t.height = height;
    t.channels = channels;
    t.row = std::size_t(width + 1) * std::size_t(channels);
    t.word_count = 8 + t.row * std::size_t(height + 1);
    try {
        t.words.reset(new std::int64_t[t.word_count]);  // default-initialised: not touched
    } catch (const std::bad_alloc&) {
        throw_out_of_memory(what, t.bytes(), "--max-memory");
    }
    std::memset(t.words.get(), 0, 8 * sizeof(std::int64_t) + t.row * sizeof(std::int64_t));
    return t;
}

RasterTable allocate_quantised(int width, int height, int channels, const std::string& what) {
    RasterTable t;
    t.width = width;
    t.height = height;
    t.channels = channels;
    try {
        t.q32.reset(new std::int32_t[std::size_t(width) * std::size_t(height) *
                                     std::size_t(channels)]);  // not touched
    } catch (const std::bad_alloc&) {
        throw_out_of_memory(what, t.quantised_bytes(), "--max-memory");
    }
    return t;
}

void store_double(std::int64_t* slot, double v) { std::memcpy(slot, &v, sizeof v); }
double load_double(const std::int64_t* slot) {
    double v;
    std::memcpy(&v, slot, sizeof v);
    return v;
}

// An exact 1.0 in an image of 2^k texels costs one bit against the spec's
// 62 - ceil(log2(W*H)), since there the bound |F| <= W*H*max|q| would be met with equality.
int choose_fraction_bits(std::uint64_t texels, double max_abs) {
    const std::uint64_t limit = ((std::uint64_t(1) << 62) - 1) / texels;  // max allowed q
    for (int s = fmt::MAX_FRACTION_BITS; s >= 0; --s) {
        const double scaled = std::ldexp(max_abs, s);
        if (scaled >= std::ldexp(1.0, 62)) continue;
        const auto q = std::uint64_t(std::llround(scaled));
        if (q <= limit) return s;
    }
    return -1;
}

void finish_table(RasterTable& t, int s, double* mean) {
    const int W = t.width, H = t.height, C = t.channels;
    const std::size_t row = t.row;
    std::int64_t* table = t.table();
    const double scale = std::ldexp(1.0, s);
    // Rows in parallel: quantise and turn each row into its running sum along x.
    tbb::parallel_for(tbb::blocked_range<int>(1, H + 1), [&](const tbb::blocked_range<int>& r) {
        for (int j = r.begin(); j < r.end(); ++j) {
            std::int64_t* p = table + std::size_t(j) * row;
            std::int64_t run[4] = {0, 0, 0, 0};
            for (int i = 1; i <= W; ++i)
                for (int c = 0; c < C; ++c) {
                    std::int64_t& slot = p[std::size_t(i) * std::size_t(C) + std::size_t(c)];
                    run[c] += std::llround(load_double(&slot) * scale);
                    slot = run[c];
                }
        }
    });
    // Column blocks in parallel: accumulate down y, F[j][x] += F[j-1][x].
    const std::size_t BLOCK = 512;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, (row + BLOCK - 1) / BLOCK),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t blk = r.begin(); blk < r.end(); ++blk) {
                              const std::size_t x0 = blk * BLOCK;
                              const std::size_t x1 = std::min(row, x0 + BLOCK);
                              for (int j = 2; j <= H; ++j) {
                                  std::int64_t* cur = table + std::size_t(j) * row;
                                  const std::int64_t* prev = cur - row;
                                  for (std::size_t x = x0; x < x1; ++x) cur[x] += prev[x];
                              }
                          }
                      });
    const std::int64_t* total = table + std::size_t(H) * row + std::size_t(W) * std::size_t(C);
    const double texels = double(W) * double(H);
    for (int c = 0; c < C; ++c) mean[c] = double(total[c]) / scale / texels;
    fmt::RasterSatRecord rec{};
    rec.width = std::uint32_t(W);
    rec.height = std::uint32_t(H);
    rec.channels = std::uint32_t(C);
    rec.fraction_bits = s;
    std::memcpy(t.words.get(), &rec, sizeof rec);
}

}  // namespace areal::packer
