// Shared helpers of the blocked raster tests: random images, the builder, and two
// independent references: a brute-force 64-bit summed-area table of the 2^-16 grid (the
// values the fixed grid must store, exactly) and RSAT (SPEC.md 3.3) of the same doubles.
#pragma once

#include "raster_blocked.hpp"
#include "raster_blocked_build.hpp"
#include "raster_sat.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

namespace areal::test {

struct Image {
    int width = 0, height = 0, channels = 0;
    std::vector<double> v;  ///< row-major, channel-interleaved
    double at(int i, int j, int c) const {
        return v[(std::size_t(j) * std::size_t(width) + std::size_t(i)) * std::size_t(channels) +
                 std::size_t(c)];
    }
};

/// Values in [0, 1] like a decoded 8/16-bit source: random, with runs of exact 0 and 1 (the
/// extremes of the range argument) and a smooth part.
inline Image random_image(int w, int h, int c, std::uint64_t seed, double lo = 0, double hi = 1) {
    Image im{w, h, c, std::vector<double>(std::size_t(w) * std::size_t(h) * std::size_t(c))};
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(lo, hi);
    for (std::size_t k = 0; k < im.v.size(); ++k) {
        const double r = u(rng);
        const std::size_t t = k / std::size_t(c);
        im.v[k] = (t % 7 == 0) ? hi : (t % 11 == 0) ? lo : r;
    }
    return im;
}

/// Builds the RBLK section of `im` (8-byte aligned copy in `storage`).
inline packer::BlockedTable build(const Image& im, const packer::BlockedGrid& grid = {},
                                  const std::vector<std::uint8_t>& present = {}) {
    packer::BlockedImage b;
    b.width = im.width;
    b.height = im.height;
    b.channels = im.channels;
    b.row = [&im](int j, double* out) {
        const std::size_t n = std::size_t(im.width) * std::size_t(im.channels);
        std::memcpy(out, im.v.data() + std::size_t(j) * n, n * sizeof(double));
    };
    return packer::build_raster_blocked(b, grid, present);
}

/// An 8-aligned view of a section's bytes.
struct Section {
    std::vector<std::uint64_t> words;
    std::uint64_t size = 0;
    explicit Section(const std::vector<std::uint8_t>& bytes)
        : words((bytes.size() + 7) / 8), size(bytes.size()) {
        if (!bytes.empty()) std::memcpy(words.data(), bytes.data(), bytes.size());
    }
    const std::uint8_t* data() const { return reinterpret_cast<const std::uint8_t*>(words.data()); }
    std::uint8_t* data() { return reinterpret_cast<std::uint8_t*>(words.data()); }
    detail::RasterBlocked view() const { return detail::RasterBlocked(data(), size); }
};

/// Brute-force exact table of q = round(v * 2^s): F[(Y * (W + 1) + X) * C + c].
struct ExactTable {
    int width = 0, height = 0, channels = 0;
    std::vector<std::int64_t> F;
    ExactTable(const Image& im, int s)
        : width(im.width),
          height(im.height),
          channels(im.channels),
          F(std::size_t(im.width + 1) * std::size_t(im.height + 1) * std::size_t(im.channels), 0) {
        const std::size_t C = std::size_t(channels), row = std::size_t(width + 1) * C;
        for (int j = 0; j < height; ++j)
            for (int i = 0; i < width; ++i)
                for (std::size_t c = 0; c < C; ++c) {
                    const std::int64_t q = std::llround(std::ldexp(im.at(i, j, int(c)), s));
                    F[std::size_t(j + 1) * row + std::size_t(i + 1) * C + c] =
                        q + F[std::size_t(j) * row + std::size_t(i + 1) * C + c] +
                        F[std::size_t(j + 1) * row + std::size_t(i) * C + c] -
                        F[std::size_t(j) * row + std::size_t(i) * C + c];
                }
    }
    std::int64_t sum(int i0, int j0, int i1, int j1, int c) const {
        const std::size_t C = std::size_t(channels), row = std::size_t(width + 1) * C;
        auto at = [&](int x, int y) {
            return F[std::size_t(y) * row + std::size_t(x) * C + std::size_t(c)];
        };
        return at(i1, j1) - at(i0, j1) - at(i1, j0) + at(i0, j0);
    }
};

/// RSAT of the same doubles at the fraction bits SPEC.md 3.3 chooses for values in [0, 1].
struct RsatReference {
    format::RasterSatRecord record{};
    ExactTable table;
    detail::RasterSat sat;
    explicit RsatReference(const Image& im, int s) : table(im, s) {
        record.width = std::uint32_t(im.width);
        record.height = std::uint32_t(im.height);
        record.channels = std::uint32_t(im.channels);
        record.fraction_bits = s;
        sat = detail::RasterSat(&record, table.F.data());
    }
};

/// SPEC.md 3.3's fraction bits for values in [0, 1] (an exact 1.0 costs a bit at 2^n texels).
inline int rsat_fraction_bits(int w, int h) {
    const std::uint64_t texels = std::uint64_t(w) * std::uint64_t(h);
    int s = 40;
    while (s > 0 && double(texels) * std::ldexp(1.0, s) >= std::ldexp(1.0, 62)) --s;
    return s;
}

}  // namespace areal::test
