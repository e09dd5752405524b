// Building the RBLK section (formats/SPEC.md 3.6), one row of 16 x 16 blocks at a time.
//
// Per block row: (A, parallel over blocks) quantise each block's texels onto its grid, pick
// its bias and shift, and compute its local prefix sums and its column and row totals;
// (B, in block order) the exact corner, top and left sums from the running column totals of
// every row above and the row totals of the blocks to the left; (C, parallel) bit-pack each
// block. Every step is integer arithmetic whose result does not depend on how the work is
// split, so any thread count writes the same bytes. Working memory: 16 rows of values, one
// i64 per column and channel, and the output (written once, in place).
#include "raster_blocked_build.hpp"

#include "memory_budget.hpp"

#include <areal/packer/pack.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace areal::packer {

namespace fmt = areal::format;

namespace {

constexpr int SIDE = int(fmt::RBLK_BLOCK_SIDE);

/// v's magnitude for field widths: the bits above the sign bit that a two's complement field
/// must hold (v for v >= 0, ~v for v < 0). OR-ing these over many values gives the width
/// for all of them at once (signed_bits of the OR).
inline std::uint64_t magnitude(std::int64_t v) {
    return v < 0 ? ~std::uint64_t(v) : std::uint64_t(v);
}

/// Bits of the smallest two's complement field holding every value whose magnitudes were
/// OR-ed into m.
inline unsigned signed_bits_of(std::uint64_t m) {
    return m == 0 ? 1u : unsigned(65 - __builtin_clzll(m));
}

/// Bits of the smallest two's complement field holding v.
inline unsigned signed_bits(std::int64_t v) { return signed_bits_of(magnitude(v)); }

/// One block's channel after step A (and B for the edges).
struct BlockChannel {
    unsigned shift = 0, local_bits = 1, edge_bits = 1;
    std::int64_t corner = 0;
    std::int64_t bias = 0, slope_x = 0, slope_y = 0;  ///< planar predictor, block units
    std::int64_t top_slope = 0, left_slope = 0;       ///< edge predictors, global units
    std::array<std::int64_t, 256> local{};            ///< (y - 1) * 16 + (x - 1)
    std::array<std::int64_t, 32> edge{};              ///< top(1..16), left(1..16), global units
    std::array<std::int64_t, 16> column{};  ///< per block column: sum of its texels, global
    std::array<std::int64_t, 16> row{};     ///< per block row: sum of its texels, global
};

struct BlockWork {
    int width = 0, height = 0;  ///< texels of the block inside the image
    std::array<BlockChannel, 4> ch;
    double max_deviation = 0;
    std::vector<std::uint8_t> bytes;
};

/// The integer plane bias + slope_x i + slope_y j closest (least squares, then rounded) to
/// the block's quantised values: for a smooth block the locals then sum only what a plane
/// cannot follow, a few bits instead of the full range.
void fit_plane(const std::array<std::int64_t, 256>& q, int wb, int hb, BlockChannel& b) {
    double mean = 0, cx = 0, cy = 0;
    const double mi = (wb - 1) / 2.0, mj = (hb - 1) / 2.0, n = double(wb) * double(hb);
    for (int j = 0; j < hb; ++j)
        for (int i = 0; i < wb; ++i) mean += double(q[std::size_t(j * SIDE + i)]);
    mean /= n;
    for (int j = 0; j < hb; ++j)
        for (int i = 0; i < wb; ++i) {
            const double d = double(q[std::size_t(j * SIDE + i)]) - mean;
            cx += (i - mi) * d;
            cy += (j - mj) * d;
        }
    const double vx = n * (double(wb) * wb - 1) / 12.0, vy = n * (double(hb) * hb - 1) / 12.0;
    // Clamped to 2^54 (only the largest grid-2 values come near): any predictor keeps the
    // sums exact, and these keep every predictor field within 56 bits (SPEC.md 3.6).
    const double limit = std::ldexp(1.0, 54);
    auto clamped = [limit](double x) { return std::llround(std::clamp(x, -limit, limit)); };
    b.slope_x = wb > 1 ? clamped(cx / vx) : 0;
    b.slope_y = hb > 1 ? clamped(cy / vy) : 0;
    b.bias = clamped(mean - double(b.slope_x) * mi - double(b.slope_y) * mj);
}

/// Quantises one channel of a block at shift k and fills the predictor, locals, local_bits.
void quantise(const std::vector<double>& rows, int W, int C, int X0, int c, double scale,
              BlockWork& w, BlockChannel& b, std::array<std::int64_t, 256>& q) {
    for (int j = 0; j < w.height; ++j)
        for (int i = 0; i < w.width; ++i) {
            const double v =
                rows[(std::size_t(j) * std::size_t(W) + std::size_t(X0 + i)) * std::size_t(C) +
                     std::size_t(c)];
            const std::int64_t x = round_half_away(v * scale);
            q[std::size_t(j * SIDE + i)] = x;
        }
    // The predictor: the least-squares plane (smooth content leaves small residuals; a
    // mean or zero predictor was tried too and saved 0.01% on the sprite sample at 3x the
    // work, so it is not used).
    fit_plane(q, w.width, w.height, b);
    b.local.fill(0);
    std::uint64_t mag = 0;
    for (int y = 1; y <= w.height; ++y) {
        std::int64_t run = 0;  // this row's prefix of (q - predictor)
        const std::int64_t row_base = b.bias + b.slope_y * (y - 1);
        for (int x = 1; x <= w.width; ++x) {
            const std::size_t e = std::size_t((y - 1) * SIDE + x - 1);
            run += q[e] - (row_base + b.slope_x * (x - 1));
            b.local[e] = run + (y > 1 ? b.local[e - SIDE] : 0);
            mag |= magnitude(b.local[e]);
        }
    }
    b.local_bits = signed_bits_of(mag);
}

/// Step A for one block.
void analyse_block(const std::vector<double>& rows, int W, int C, int X0, const BlockedGrid& grid,
                   BlockWork& w) {
    std::array<std::int64_t, 256> q{};
    for (int c = 0; c < C; ++c) {
        BlockChannel& b = w.ch[std::size_t(c)];
        unsigned k = 0;
        for (;;) {
            const double scale = std::ldexp(1.0, grid.fraction_bits - int(k));
            quantise(rows, W, C, X0, c, scale, w, b, q);
            if (grid.grid == fmt::RblkGrid::fixed16 ||
                b.local_bits <= unsigned(grid.max_local_bits) || k >= fmt::RBLK_MAX_SHIFT)
                break;
            k += b.local_bits - unsigned(grid.max_local_bits);  // each bit of shift halves them
            k = std::min<unsigned>(k, fmt::RBLK_MAX_SHIFT);
        }
        b.shift = k;
        const std::int64_t unit = std::int64_t(1) << k;
        const double step = std::ldexp(1.0, int(k) - grid.fraction_bits);
        b.column.fill(0);
        b.row.fill(0);
        for (int j = 0; j < w.height; ++j)
            for (int i = 0; i < w.width; ++i) {
                const std::int64_t qv = q[std::size_t(j * SIDE + i)];
                const std::int64_t g = qv * unit;  // global units
                b.column[std::size_t(i)] += g;
                b.row[std::size_t(j)] += g;
                const double v =
                    rows[(std::size_t(j) * std::size_t(W) + std::size_t(X0 + i)) * std::size_t(C) +
                         std::size_t(c)];
                w.max_deviation = std::max(w.max_deviation, std::fabs(double(qv) * step - v));
            }
    }
}

/// Writes the low n bits of v at bit `bit` (the buffer is zeroed and has slack).
void put_field(std::uint8_t* bits, std::uint64_t bit, unsigned n, std::int64_t v) {
    std::uint64_t word;
    std::memcpy(&word, bits + (bit >> 3), sizeof word);
    const std::uint64_t mask = n >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << n) - 1;
    word |= (std::uint64_t(v) & mask) << (bit & 7u);
    std::memcpy(bits + (bit >> 3), &word, sizeof word);
}

/// The five predictors of a block's channel, in stream order (SPEC.md 3.6.2).
std::array<std::int64_t, fmt::RBLK_PREDICTOR_FIELDS> predictors(const BlockChannel& b) {
    return {b.bias, b.slope_x, b.slope_y, b.top_slope, b.left_slope};
}

/// Step C for one block: header, corners, predictors (i64 arrays in layout 0, bit fields of
/// one width per channel in layout 1), edge entries, local entries.
void encode_block(int C, std::uint32_t layout, BlockWork& w) {
    unsigned edge_sum = 0, local_sum = 0, predictor_sum = 0;
    unsigned predictor_bits[4] = {0, 0, 0, 0};
    for (int c = 0; c < C; ++c) {
        const BlockChannel& b = w.ch[std::size_t(c)];
        edge_sum += b.edge_bits;
        local_sum += b.local_bits;
        if (layout == fmt::RBLK_LAYOUT_PACKED) {
            std::uint64_t mag = 0;
            for (std::int64_t v : predictors(b)) mag |= magnitude(v);
            predictor_bits[c] = signed_bits_of(mag);  // <= 56: fit_plane clamps to 2^54
            if (predictor_bits[c] > fmt::RBLK_MAX_PREDICTOR_BITS)  // edge sums < 2^55: never
                throw PackError("blocked raster payload: a predictor needs " +
                                std::to_string(predictor_bits[c]) + " bits");
            predictor_sum += predictor_bits[c];
        }
    }
    w.bytes.assign(
        fmt::rblk_block_bytes(std::uint32_t(C), edge_sum, local_sum, layout, predictor_sum), 0);
    fmt::RasterBlockHeader h{};
    for (int c = 0; c < C; ++c) {
        h.shift[c] = std::uint8_t(w.ch[std::size_t(c)].shift);
        h.local_bits[c] = std::uint8_t(w.ch[std::size_t(c)].local_bits);
        h.edge_bits[c] = std::uint8_t(w.ch[std::size_t(c)].edge_bits);
        h.predictor_bits[c] = std::uint8_t(predictor_bits[c]);
    }
    std::uint8_t* p = w.bytes.data();
    std::memcpy(p, &h, sizeof h);
    for (int c = 0; c < C; ++c) {
        const BlockChannel& b = w.ch[std::size_t(c)];
        std::memcpy(p + sizeof h + 8 * std::size_t(c), &b.corner, 8);
        if (layout != fmt::RBLK_LAYOUT_WORDS) continue;
        const auto words = predictors(b);
        for (std::size_t k = 0; k < words.size(); ++k)
            std::memcpy(p + sizeof h + 8 * ((k + 1) * std::size_t(C) + std::size_t(c)), &words[k],
                        8);
    }
    if (layout == fmt::RBLK_LAYOUT_PACKED) {
        std::uint8_t* fields = p + sizeof h + 8 * std::size_t(C);
        std::uint64_t at = 0;
        for (std::size_t k = 0; k < fmt::RBLK_PREDICTOR_FIELDS; ++k)
            for (int c = 0; c < C; ++c) {
                put_field(fields, at, predictor_bits[c], predictors(w.ch[std::size_t(c)])[k]);
                at += predictor_bits[c];
            }
    }
    std::uint8_t* bits = p + fmt::rblk_header_bytes(std::uint32_t(C), layout, predictor_sum);
    std::uint64_t at = 0;
    for (std::size_t e = 0; e < fmt::RBLK_EDGE_ENTRIES; ++e)
        for (int c = 0; c < C; ++c) {
            const BlockChannel& b = w.ch[std::size_t(c)];
            put_field(bits, at, b.edge_bits, b.edge[e]);
            at += b.edge_bits;
        }
    for (std::size_t e = 0; e < fmt::RBLK_BLOCK_ENTRIES; ++e)
        for (int c = 0; c < C; ++c) {
            const BlockChannel& b = w.ch[std::size_t(c)];
            put_field(bits, at, b.local_bits, b.local[e]);
            at += b.local_bits;
        }
}

}  // namespace

BlockedGrid blocked_grid_for(fmt::SourceFormat source, std::uint64_t texels, double max_abs) {
    BlockedGrid g;
    if (source != fmt::SourceFormat::half && source != fmt::SourceFormat::f32) return g;
    g.grid = fmt::RblkGrid::block_shift;
    g.max_local_bits = source == fmt::SourceFormat::half ? 24 : 32;
    g.fraction_bits = -1;
    for (int s = fmt::RBLK_MAX_FRACTION_BITS; s >= 0; --s)
        if (double(texels) * std::ceil(std::ldexp(max_abs, s)) < std::ldexp(1.0, 55)) {
            g.fraction_bits = s;
            break;
        }
    return g;
}

BlockedTable build_raster_blocked(const BlockedImage& image, const BlockedGrid& grid,
                                  const std::vector<std::uint8_t>& present) {
    const int W = image.width, H = image.height, C = image.channels;
    if (W < 1 || H < 1 || W > 65536 || H > 65536 || C < 1 || C > 4 || grid.fraction_bits < 0 ||
        grid.fraction_bits > fmt::RBLK_MAX_FRACTION_BITS)
        throw PackError("blocked raster payload: bad image shape or grid");
    const int bw = (W + SIDE - 1) / SIDE, bh = (H + SIDE - 1) / SIDE;
    const std::size_t blocks = std::size_t(bw) * std::size_t(bh);
    if (!present.empty() && present.size() != blocks)
        throw PackError("blocked raster payload: presence mask of the wrong size");

    BlockedTable out;
    out.fraction_bits = grid.fraction_bits;
    std::vector<std::uint64_t> directory(blocks, fmt::RBLK_ABSENT);
    // The section is written in place, block row after block row, behind room for the record
    // and directory (filled in at the end): the output exists once, not as pieces plus a
    // concatenated copy. Its capacity is extrapolated from the first block row, so it rarely
    // grows (a growth would copy it once).
    const std::size_t data_start = sizeof(fmt::RasterBlockedRecord) + 8 * blocks;
    out.section.assign(data_start, 0);
    std::vector<std::int64_t> column_above(std::size_t(W) * std::size_t(C), 0);
    std::vector<double> rows(std::size_t(SIDE) * std::size_t(W) * std::size_t(C));
    std::vector<BlockWork> work{std::size_t(bw)};
    std::uint64_t data_size = 0;
    for (int by = 0; by < bh; ++by) {
        const int Y0 = by * SIDE, hb = std::min(SIDE, H - Y0);
        for (int j = 0; j < hb; ++j)
            image.row(Y0 + j, rows.data() + std::size_t(j) * std::size_t(W) * std::size_t(C));
        tbb::parallel_for(tbb::blocked_range<int>(0, bw), [&](const tbb::blocked_range<int>& r) {
            for (int bx = r.begin(); bx < r.end(); ++bx) {
                BlockWork& w = work[std::size_t(bx)];
                w.width = std::min(SIDE, W - bx * SIDE);
                w.height = hb;
                w.max_deviation = 0;
                analyse_block(rows, W, C, bx * SIDE, grid, w);
            }
        });
        // Step B, in block order: corner = F(X0, Y0), top(x), left(y) (SPEC.md 3.6).
        for (int c = 0; c < C; ++c) {
            std::int64_t corner = 0;
            std::array<std::int64_t, 16> left{};  // sum over blocks to the left, rows < y
            for (int bx = 0; bx < bw; ++bx) {
                BlockChannel& b = work[std::size_t(bx)].ch[std::size_t(c)];
                const int wb = work[std::size_t(bx)].width;
                b.corner = corner;
                b.edge.fill(0);
                std::int64_t top = 0, rows_sum = 0;
                unsigned bits = 1;
                for (int x = 1; x <= wb; ++x) {
                    top += column_above[std::size_t(bx * SIDE + x - 1) * std::size_t(C) +
                                        std::size_t(c)];
                    b.edge[std::size_t(x - 1)] = top;
                }
                for (int y = 1; y <= hb; ++y)
                    b.edge[std::size_t(SIDE + y - 1)] = left[std::size_t(y - 1)];
                // Edge predictors: the mean step along each edge; the fields keep the rest.
                b.top_slope = std::llround(double(top) / wb);
                b.left_slope = std::llround(double(left[std::size_t(hb - 1)]) / hb);
                for (int x = 1; x <= wb; ++x) b.edge[std::size_t(x - 1)] -= x * b.top_slope;
                for (int y = 1; y <= hb; ++y) b.edge[std::size_t(SIDE + y - 1)] -= y * b.left_slope;
                for (std::int64_t e : b.edge) bits = std::max(bits, signed_bits(e));
                b.edge_bits = bits;
                corner += top;
                for (int y = 1; y <= hb; ++y) {
                    rows_sum += b.row[std::size_t(y - 1)];
                    left[std::size_t(y - 1)] += rows_sum;
                }
            }
        }
        tbb::parallel_for(tbb::blocked_range<int>(0, bw), [&](const tbb::blocked_range<int>& r) {
            for (int bx = r.begin(); bx < r.end(); ++bx) {
                const std::size_t id = std::size_t(by) * std::size_t(bw) + std::size_t(bx);
                if (present.empty() || present[id])
                    encode_block(C, grid.layout, work[std::size_t(bx)]);
                else work[std::size_t(bx)].bytes.clear();
            }
        });
        for (int bx = 0; bx < bw; ++bx) {
            BlockWork& w = work[std::size_t(bx)];
            out.max_deviation = std::max(out.max_deviation, w.max_deviation);
            for (int c = 0; c < C; ++c)
                for (int i = 0; i < w.width; ++i)
                    column_above[std::size_t(bx * SIDE + i) * std::size_t(C) + std::size_t(c)] +=
                        w.ch[std::size_t(c)].column[std::size_t(i)];
            const std::size_t id = std::size_t(by) * std::size_t(bw) + std::size_t(bx);
            if (!present.empty() && !present[id]) continue;
            directory[id] = data_size;
            data_size += w.bytes.size();
            out.section.insert(out.section.end(), w.bytes.begin(), w.bytes.end());
            ++out.present_blocks;
        }
        if (out.section.size() > image.max_section_bytes)
            throw PackError("the packed file would be more than the limit of " +
                            format_bytes(image.max_section_bytes) +
                            " (--max-output-gib): its blocked raster table passes " +
                            format_bytes(out.section.size()) + " at block row " +
                            std::to_string(by + 1) + " of " + std::to_string(bh));
        if (by == 0 && bh > 1) {
            // Rows alike in cost: this row's bytes times the rows, plus an eighth.
            const std::size_t per_row = out.section.size() - data_start;
            const std::size_t estimate = data_start + per_row * std::size_t(bh) / 8 * 9 + 4096;
            out.section.reserve(std::max(out.section.capacity(), estimate));
        }
    }

    // The whole image's sums: the column totals of every row.
    std::int64_t total[4] = {0, 0, 0, 0};
    for (std::size_t i = 0; i < std::size_t(W); ++i)
        for (int c = 0; c < C; ++c) total[c] += column_above[i * std::size_t(C) + std::size_t(c)];
    for (int c = 0; c < C; ++c)
        out.mean[c] = std::ldexp(double(total[c]), -grid.fraction_bits) / (double(W) * double(H));

    fmt::RasterBlockedRecord rec{};
    rec.width = std::uint32_t(W);
    rec.height = std::uint32_t(H);
    rec.channels = std::uint32_t(C);
    rec.block_side = fmt::RBLK_BLOCK_SIDE;
    rec.fraction_bits = grid.fraction_bits;
    rec.grid = std::uint32_t(grid.grid);
    rec.blocks_x = std::uint32_t(bw);
    rec.blocks_y = std::uint32_t(bh);
    rec.present_blocks = std::uint32_t(out.present_blocks);
    rec.layout = grid.layout;
    rec.data_size = data_size;
    std::memcpy(out.section.data(), &rec, sizeof rec);
    std::memcpy(out.section.data() + sizeof rec, directory.data(), 8 * blocks);
    // Capacity beyond the size was never written, so it holds no memory (no shrink_to_fit:
    // that would copy the section).
    return out;
}

void describe_rblk(const fmt::TextureView& view, std::ostream* out) {
    if (view.raster_blocked == nullptr) return;
    fmt::RasterBlockedRecord r;
    std::memcpy(&r, view.raster_blocked, sizeof r);
    const double texels = double(r.width) * double(r.height);
    const double per_texel = double(view.raster_blocked_size) / texels;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "raster table: %ux%u, %u channel%s, blocked (RBLK, SPEC 3.6), %s, %u of %u "
                  "blocks stored\n"
                  "payload cost: %llu bytes, %.3f bytes per texel (%.3f per texel and channel)\n",
                  unsigned(r.width), unsigned(r.height), unsigned(r.channels),
                  r.channels == 1 ? "" : "s",
                  r.grid == std::uint32_t(fmt::RblkGrid::fixed16)
                      ? "texels on the 2^-16 grid (within 2^-17 of the decoded values)"
                      : "per-block grids (SPEC 3.6), fraction bits up to S",
                  unsigned(r.present_blocks), unsigned(r.blocks_x * r.blocks_y),
                  static_cast<unsigned long long>(view.raster_blocked_size), per_texel,
                  per_texel / double(r.channels));
    *out << buf;
    if (r.grid != std::uint32_t(fmt::RblkGrid::fixed16))
        *out << "              S = " << r.fraction_bits << "\n";
}

}  // namespace areal::packer
