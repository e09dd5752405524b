// The blocked raster payload's pack step: tree, presence of blocks, section, root.
#include "raster_blocked_build_pack.hpp"

#include "memory_budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <sys/mman.h>
#include <unistd.h>

namespace areal::packer {

namespace fmt = areal::format;

namespace {

constexpr int SIDE = int(fmt::RBLK_BLOCK_SIDE);

/// The classification tree of a raster on the fixed 2^-16 grid (SPEC.md 3.6.4): a square
/// whose texels all quantise to one colour is a uniform leaf; a square with detail is split
/// until it is no wider than a block, then it is a payload leaf, and four payload-leaf
/// children merge back into one (they would read the same blocks). Blocks holding a payload
/// leaf's texels are marked present. Node means are exact integrals of the stored values
/// divided by the square's area (a partial texel on a non-power-of-two edge counts by its
/// covered area), so a covered internal node contributes exactly what its leaves would.
class RasterTreeBuilder {
  public:
    RasterTreeBuilder(const RasterTable& table, std::uint32_t max_level)
        : m_t(table),
          m_W(table.width),
          m_H(table.height),
          m_C(table.channels),
          m_max_level(max_level),
          m_bw((m_W + SIDE - 1) / SIDE),
          m_bh((m_H + SIDE - 1) / SIDE) {
        present.assign(std::size_t(m_bw) * std::size_t(m_bh), 0);
    }

    /// The subtree of square (k, x, y); `integral` gets its colour integral (stored channels,
    /// unit-texture area units).
    fmt::BuildNode build(std::uint32_t k, std::uint64_t x, std::uint64_t y, double* integral) {
        Span s = span(k, x, y);
        fmt::BuildNode node;
        const double area = std::ldexp(1.0, -2 * int(k));
        std::int64_t first[4];
        if (uniform(s, first)) {
            double v[4] = {0, 0, 0, 0};
            for (int c = 0; c < m_C; ++c) {
                v[c] = std::ldexp(double(first[c]), -16);
                integral[c] = v[c] * area;
            }
            set_mean(v, &node);
            return node;
        }
        if (k >= m_max_level || (s.i1 - s.i0 <= SIDE && s.j1 - s.j0 <= SIDE)) {
            payload_leaf(k, x, y, s, integral, &node);
            return node;
        }
        for (int c = 0; c < m_C; ++c) integral[c] = 0;
        node.children.resize(4);
        for (std::uint32_t q = 0; q < 4; ++q) {
            double sub[4] = {0, 0, 0, 0};
            node.children[q] = build(k + 1, 2 * x + (q & 1u), 2 * y + (q >> 1), sub);
            for (int c = 0; c < m_C; ++c) integral[c] += sub[c];
        }
        if (all_present(s)) {
            // Every block this square needs is stored anyway: one payload leaf reads the
            // same bytes with fewer nodes (and a shorter walk).
            node.children.clear();
            node.payload = fmt::make_payload(fmt::PayloadKind::raster_blocked, 0);
        }
        double v[4] = {0, 0, 0, 0};
        for (int c = 0; c < m_C; ++c) v[c] = integral[c] / area;
        set_mean(v, &node);
        return node;
    }

    std::vector<std::uint8_t> present;
    std::uint64_t payload_leaves = 0;  ///< before merging; 0: a tree of uniform leaves only

  private:
    struct Span {
        int i0, i1, j0, j1;     ///< texels overlapping the square
        double x0, x1, y0, y1;  ///< the square in texel coordinates (dyadic: exact)
    };

    Span span(std::uint32_t k, std::uint64_t x, std::uint64_t y) const {
        Span s;
        const double scale = std::ldexp(1.0, -int(k));
        s.x0 = double(x) * double(m_W) * scale;
        s.x1 = double(x + 1) * double(m_W) * scale;
        s.y0 = double(y) * double(m_H) * scale;
        s.y1 = double(y + 1) * double(m_H) * scale;
        s.i0 = int(std::floor(s.x0));
        s.i1 = std::min(m_W, int(std::ceil(s.x1)));
        s.j0 = int(std::floor(s.y0));
        s.j1 = std::min(m_H, int(std::ceil(s.y1)));
        return s;
    }

    bool all_present(const Span& s) const {
        for (int by = s.j0 / SIDE; by <= (s.j1 - 1) / SIDE; ++by)
            for (int bx = s.i0 / SIDE; bx <= (s.i1 - 1) / SIDE; ++bx)
                if (!present[std::size_t(by) * std::size_t(m_bw) + std::size_t(bx)]) return false;
        return true;
    }

    std::int64_t q(int i, int j, int c) const {
        if (m_q32)  // decoded onto the grid already (RasterTable::q32)
            return m_q32[(std::size_t(j) * std::size_t(m_W) + std::size_t(i)) * std::size_t(m_C) +
                         std::size_t(c)];
        const std::int64_t* slot = m_t.table() + std::size_t(j + 1) * m_t.row +
                                   std::size_t(i + 1) * std::size_t(m_C) + std::size_t(c);
        return round_half_away(load_double(slot) * 65536.0);  // SPEC.md 3.6 fixed grid
    }

    bool uniform(const Span& s, std::int64_t* first) const {
        for (int c = 0; c < m_C; ++c) first[c] = q(s.i0, s.j0, c);
        for (int j = s.j0; j < s.j1; ++j)
            for (int i = s.i0; i < s.i1; ++i)
                for (int c = 0; c < m_C; ++c)
                    if (q(i, j, c) != first[c]) return false;
        return true;
    }

    void payload_leaf(std::uint32_t, std::uint64_t, std::uint64_t, const Span& s, double* integral,
                      fmt::BuildNode* node) {
        const double texel_area = 1.0 / (double(m_W) * double(m_H));
        for (int c = 0; c < m_C; ++c) integral[c] = 0;
        for (int j = s.j0; j < s.j1; ++j) {
            const double wy = std::min(s.y1, double(j + 1)) - std::max(s.y0, double(j));
            for (int i = s.i0; i < s.i1; ++i) {
                const double wx = std::min(s.x1, double(i + 1)) - std::max(s.x0, double(i));
                for (int c = 0; c < m_C; ++c)
                    integral[c] += wx * wy * (double(q(i, j, c)) / 65536.0) * texel_area;
            }
        }
        for (int by = s.j0 / SIDE; by <= (s.j1 - 1) / SIDE; ++by)
            for (int bx = s.i0 / SIDE; bx <= (s.i1 - 1) / SIDE; ++bx)
                present[std::size_t(by) * std::size_t(m_bw) + std::size_t(bx)] = 1;
        ++payload_leaves;
        node->payload = fmt::make_payload(fmt::PayloadKind::raster_blocked, 0);
    }

    void set_mean(const double* v, fmt::BuildNode* node) const {
        double* m = node->mean;
        if (m_C == 1) m[0] = m[1] = m[2] = v[0], m[3] = 1;
        else if (m_C == 2) m[0] = m[1] = m[2] = v[0], m[3] = v[1];
        else if (m_C == 3) m[0] = v[0], m[1] = v[1], m[2] = v[2], m[3] = 1;
        else
            for (int c = 0; c < 4; ++c) m[c] = v[c];
    }

    const RasterTable& m_t;
    const std::int32_t* m_q32 = m_t.q32.get();
    int m_W, m_H, m_C;
    std::uint32_t m_max_level;
    int m_bw, m_bh;
};

/// Returns the whole pages of the decoded buffer (`total` bytes at `buffer`) in
/// [*released, end) to the system (madvise(MADV_DONTNEED): their contents are not needed
/// again) and advances *released.
void release_pages(const void* buffer, std::size_t total, std::size_t end, std::size_t* released) {
    static const std::size_t page = std::size_t(::sysconf(_SC_PAGESIZE));
    const auto base = reinterpret_cast<std::uintptr_t>(buffer);
    end = std::min(end, total);
    const std::uintptr_t first = (base + *released + page - 1) / page * page;
    const std::uintptr_t last = (base + end) / page * page;
    if (last >= first + (std::size_t(1) << 20)) {  // in steps of at least 1 MiB
        ::madvise(reinterpret_cast<void*>(first), last - first, MADV_DONTNEED);
        *released = last - base;
    }
}

std::uint32_t ceil_log2(std::uint32_t v) {
    std::uint32_t d = 0;
    while ((std::uint64_t(1) << d) < v) ++d;
    return d;
}

}  // namespace

bool pack_blocked(const std::string& input, const PackOptions& options,
                  const std::vector<RowStats>& stats, RasterTable& table,
                  fmt::SourceFormat source_format, fmt::BuildNode* root,
                  std::vector<std::uint8_t>* section, PackSummary* summary) {
    if (options.payload != RasterPayloadChoice::blocked || (!table.words && !table.q32))
        return false;
    double max_abs = 0;
    bool uniform = true;
    for (const RowStats& s : stats) {
        if (s.first_bad >= 0) return false;  // the 64-bit path names the texel
        max_abs = std::max(max_abs, s.max_abs);
        uniform = uniform && s.uniform;
    }
    if (uniform) return false;  // one uniform leaf, no table at all
    const int W = table.width, H = table.height, C = table.channels;
    const BlockedGrid grid =
        blocked_grid_for(source_format, std::uint64_t(W) * std::uint64_t(H), max_abs);
    if (grid.fraction_bits < 0)
        throw PackError("'" + input + "': values up to " + format_number(max_abs) +
                        " are too large for the blocked raster table (use --payload exact64)");
    BlockedImage image;
    image.width = W;
    image.height = H;
    image.channels = C;
    std::size_t released = 0;  // bytes at the table's start already given back
    image.row = [&table, &released, W, C](int j, double* out) {
        const std::size_t n = std::size_t(W) * std::size_t(C);
        // Rows are asked for once each, in order, so the pages before the next row are done
        // with: give them back as the section grows (peak memory about one table, not a
        // table plus the output). The table is freed whole afterwards.
        if (table.q32) {
            // q / 2^16 is exact, and the builder's rounding gives q back (SPEC.md 3.6); a
            // multiplication by 2^-16, not a libm ldexp per sample.
            const std::int32_t* q = table.q32.get() + std::size_t(j) * n;
            for (std::size_t k = 0; k < n; ++k) out[k] = double(q[k]) * (1.0 / 65536.0);
            release_pages(table.q32.get(), std::size_t(table.quantised_bytes()),
                          (std::size_t(j) + 1) * n * sizeof(std::int32_t), &released);
            return;
        }
        // Pass 1 stored texel (i, j) as a double in slot F[j+1][i+1] (raster_source.hpp).
        const std::int64_t* slots = table.table() + std::size_t(j + 1) * table.row + std::size_t(C);
        std::memcpy(out, slots, n * sizeof(double));
        release_pages(table.words.get(), std::size_t(table.bytes()),
                      (std::size_t(j + 2) * table.row + 8) * sizeof(std::int64_t), &released);
    };
    // The tree of uniform and detailed squares (fixed grid: one quantisation everywhere).
    std::vector<std::uint8_t> present;
    fmt::BuildNode tree;
    if (grid.grid == fmt::RblkGrid::fixed16) {
        RasterTreeBuilder tb(table, ceil_log2(std::uint32_t(std::max(W, H))));
        double integral[4];
        tree = tb.build(0, 0, 0, integral);
        if (!tree.children.empty()) present = std::move(tb.present);
        if (!tree.children.empty() && tb.payload_leaves == 0) {
            // Every leaf is uniform (a checkerboard of flat squares): no table at all.
            table.words.reset();
            table.q32.reset();
            table.word_count = 0;
            section->clear();
            *root = std::move(tree);
            summary->fraction_bits = grid.fraction_bits;
            summary->uniform = false;
            return true;
        }
    }
    image.max_section_bytes = options.max_output_bytes;
    BlockedTable built;
    try {
        built = build_raster_blocked(image, grid, present);
    } catch (const PackError& e) {
        throw PackError("'" + input + "': " + e.what());
    }
    table.words.reset();
    table.q32.reset();
    table.word_count = 0;
    *section = std::move(built.section);
    const double* v = built.mean;
    double rgba[4];
    if (C == 1) rgba[0] = rgba[1] = rgba[2] = v[0], rgba[3] = 1;
    else if (C == 2) rgba[0] = rgba[1] = rgba[2] = v[0], rgba[3] = v[1];
    else if (C == 3) rgba[0] = v[0], rgba[1] = v[1], rgba[2] = v[2], rgba[3] = 1;
    else
        for (int c = 0; c < 4; ++c) rgba[c] = v[c];
    if (!tree.children.empty()) {
        *root = std::move(tree);  // means from the stored values, square by square
    } else {
        for (int c = 0; c < 4; ++c) root->mean[c] = rgba[c];
        root->payload = fmt::make_payload(fmt::PayloadKind::raster_blocked, 0);
        root->children.clear();
    }
    summary->fraction_bits = grid.fraction_bits;
    summary->uniform = false;
    return true;
}

}  // namespace areal::packer
