// Exact rectangle integrals from the blocked RBLK table (formats/SPEC.md 3.6).
//
// A rectangle of whole texels [i0, i1) x [j0, j1) is F(i1, j1) - F(i0, j1) - F(i1, j0) +
// F(i0, j0), as for RSAT; each F is evaluated in one block with five field reads per channel
// (corner, bias, top, left, local). A lattice point on a block line belongs to two blocks
// (x = 16 of the left one is x = 0 of the right one, both stored); we always evaluate it in
// the block holding the rectangle's own corner texel, so a query never needs a block outside
// the texels it covers (the blocks of a collapsed tree's uniform squares may be absent).
#include "raster_blocked.hpp"
#include "rgba_math.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

namespace areal::detail {

namespace fmt = areal::format;

namespace {

constexpr int SIDE = int(fmt::RBLK_BLOCK_SIDE);

/// The signed n-bit field (1 <= n <= 57) at bit `bit` of a little-endian bit stream, as a
/// two's complement u64. One unaligned 8-byte load: the block's slack keeps it inside.
inline std::uint64_t field(const std::uint8_t* bits, std::uint64_t bit, unsigned n) {
    std::uint64_t w;
    std::memcpy(&w, bits + (bit >> 3), sizeof w);
    // The field's top bit to bit 63 (n + 7 <= 64: the shift is >= 0), then an arithmetic
    // shift back: two's complement sign extension in two shifts. (The u64 -> i64 conversion
    // and >> of a negative value are modular and arithmetic on every compiler we build with,
    // and defined so from C++20.)
    const unsigned up = 64u - n - unsigned(bit & 7u);
    return std::uint64_t(std::int64_t(w << up) >> (64u - n));
}

/// Only the texel split of RasterSat is used; it needs a non-null table to be valid.
const std::int64_t AXES_DUMMY_TABLE = 0;

}  // namespace

RasterBlocked::RasterBlocked(const void* section, std::uint64_t size) {
    if (section == nullptr || size < sizeof(fmt::RasterBlockedRecord)) return;
    fmt::RasterBlockedRecord rec;
    std::memcpy(&rec, section, sizeof rec);
    const std::uint64_t blocks = std::uint64_t(rec.blocks_x) * rec.blocks_y;
    if (rec.width < 1 || rec.height < 1 || rec.width > 65536 || rec.height > 65536 ||
        rec.channels < 1 || rec.channels > 4 || rec.blocks_x != (rec.width + SIDE - 1) / SIDE ||
        rec.blocks_y != (rec.height + SIDE - 1) / SIDE ||
        size != sizeof rec + 8 * blocks + rec.data_size || rec.layout > fmt::RBLK_LAYOUT_PACKED)
        return;  // the reader rejects all of this; stay invalid rather than index with it
    const auto* base = static_cast<const std::uint8_t*>(section);
    m_directory = reinterpret_cast<const std::uint64_t*>(base + sizeof rec);
    m_data = base + sizeof rec + 8 * blocks;
    m_data_size = rec.data_size;
    m_width = int(rec.width);
    m_height = int(rec.height);
    m_channels = int(rec.channels);
    m_blocks_x = int(rec.blocks_x);
    m_blocks_y = int(rec.blocks_y);
    m_layout = rec.layout;
    static std::atomic<std::uint64_t> next_identity{1};
    m_identity = next_identity.fetch_add(1, std::memory_order_relaxed);
    m_unit = std::ldexp(1.0, -rec.fraction_bits);
    m_texel_area = 1.0 / (double(m_width) * double(m_height));
    m_bytes_per_texel = double(size) * m_texel_area;
    fmt::RasterSatRecord axes{};
    axes.width = rec.width;
    axes.height = rec.height;
    axes.channels = rec.channels;
    m_axes = RasterSat(&axes, &AXES_DUMMY_TABLE);
}

const std::uint8_t* RasterBlocked::block_start(int bx, int by) const {
    if (bx < 0 || by < 0 || bx >= m_blocks_x || by >= m_blocks_y) return nullptr;
    const std::uint64_t offset =
        m_directory[std::size_t(by) * std::size_t(m_blocks_x) + std::size_t(bx)];
    // The reader checked every present block; this guard keeps a logic slip in bounds (the
    // smallest block of either layout is at least layout 0's header).
    const std::uint64_t header = fmt::rblk_header_bytes(std::uint32_t(m_channels));
    if (offset == fmt::RBLK_ABSENT || offset > m_data_size || m_data_size - offset < header)
        return nullptr;
    return m_data + offset;
}

void RasterBlocked::prefetch_local(const Block& b, int x, int y) const {
    if (x <= 0 || y <= 0) return;
    const std::uint64_t entry = std::uint64_t(y - 1) * SIDE + std::uint64_t(x - 1);
    const std::uint64_t bit =
        std::uint64_t(fmt::RBLK_EDGE_ENTRIES) * b.edge_stride + entry * b.local_stride;
    __builtin_prefetch(b.bits + (bit >> 3));
}

template <class Fn>
decltype(auto) RasterBlocked::with_channels(Fn&& fn) const {
    switch (m_channels) {
        case 1: return fn(std::integral_constant<int, 1>{});
        case 2: return fn(std::integral_constant<int, 2>{});
        case 3: return fn(std::integral_constant<int, 3>{});
        default: return fn(std::integral_constant<int, 4>{});
    }
}

template <int C>
bool RasterBlocked::load_block(int bx, int by, Block* b) const {
    const std::uint8_t* p = block_start(bx, by);
    if (p == nullptr) return false;
    fmt::RasterBlockHeader h;
    std::memcpy(&h, p, sizeof h);
    unsigned eo = 0, lo = 0;
    if (m_layout == fmt::RBLK_LAYOUT_PACKED) {
        // Five fields of predictor_bits[c] per channel after the corners (SPEC.md 3.6.2).
        const std::uint8_t* fields = p + sizeof h + 8 * std::size_t(C);
        unsigned width[4] = {1, 1, 1, 1}, offset[4] = {0, 0, 0, 0}, stride = 0;
        for (int c = 0; c < C; ++c) {
            width[c] = std::clamp<unsigned>(h.predictor_bits[c], 1, fmt::RBLK_MAX_PREDICTOR_BITS);
            offset[c] = stride;
            stride += width[c];
        }
        std::uint64_t* const out[fmt::RBLK_PREDICTOR_FIELDS] = {b->bias, b->slope_x, b->slope_y,
                                                                b->top_slope, b->left_slope};
        for (unsigned k = 0; k < fmt::RBLK_PREDICTOR_FIELDS; ++k)
            for (int c = 0; c < C; ++c)
                out[k][c] = field(fields, std::uint64_t(k) * stride + offset[c], width[c]);
        b->bits = fields + (std::uint64_t(fmt::RBLK_PREDICTOR_FIELDS) * stride + 7) / 8;
    } else {
        for (int c = 0; c < C; ++c) {
            const std::uint8_t* w = p + sizeof h + 8 * std::size_t(c);
            std::memcpy(&b->bias[c], w + 8 * std::size_t(C),
                        8);  // two's complement i64 read as u64
            std::memcpy(&b->slope_x[c], w + 16 * std::size_t(C), 8);
            std::memcpy(&b->slope_y[c], w + 24 * std::size_t(C), 8);
            std::memcpy(&b->top_slope[c], w + 32 * std::size_t(C), 8);
            std::memcpy(&b->left_slope[c], w + 40 * std::size_t(C), 8);
        }
        b->bits = p + fmt::rblk_header_bytes(std::uint32_t(C));
    }
    for (int c = 0; c < C; ++c) {
        std::memcpy(&b->corner[c], p + sizeof h + 8 * std::size_t(c), 8);
        b->shift[c] = h.shift[c] & 63u;
        b->edge_bits[c] = std::clamp<unsigned>(h.edge_bits[c], 1, fmt::RBLK_MAX_EDGE_BITS);
        b->local_bits[c] = std::clamp<unsigned>(h.local_bits[c], 1, fmt::RBLK_MAX_LOCAL_BITS);
        b->edge_offset[c] = eo;
        b->local_offset[c] = lo;
        eo += b->edge_bits[c];
        lo += b->local_bits[c];
    }
    b->edge_stride = eo;
    b->local_stride = lo;
    return true;
}

/// This thread's recently decoded blocks (RasterBlocked::decoded), direct-mapped by the
/// block's position modulo 8 x 8, so the blocks of any 8 x 8 neighbourhood coexist. Zero
/// (empty) at thread start; no constructor, so an access costs no initialisation check.
struct RasterBlocked::DecodedBlocks {
    static constexpr unsigned SIDE_SLOTS = 8, SLOTS = SIDE_SLOTS * SIDE_SLOTS;
    std::uint64_t identity[SLOTS];  ///< RasterBlocked::m_identity; 0: empty
    std::uint64_t index[SLOTS];     ///< by * blocks_x + bx
    bool present[SLOTS];
    Block block[SLOTS];
};

RasterBlocked::DecodedBlocks& RasterBlocked::decoded_blocks() {
    static thread_local DecodedBlocks cache;
    return cache;
}

template <int C>
const RasterBlocked::Block* RasterBlocked::decoded(int bx, int by) const {
    return decoded<C>(decoded_blocks(), bx, by);
}

template <int C>
const RasterBlocked::Block* RasterBlocked::decoded(DecodedBlocks& cache, int bx, int by) const {
    if (bx < 0 || by < 0 || bx >= m_blocks_x || by >= m_blocks_y) return nullptr;
    const unsigned slot = (unsigned(bx) % DecodedBlocks::SIDE_SLOTS) +
                          (unsigned(by) % DecodedBlocks::SIDE_SLOTS) * DecodedBlocks::SIDE_SLOTS;
    const std::uint64_t index = std::uint64_t(by) * std::uint64_t(m_blocks_x) + std::uint64_t(bx);
    if (cache.identity[slot] != m_identity || cache.index[slot] != index) {
        cache.present[slot] = load_block<C>(bx, by, &cache.block[slot]);
        cache.identity[slot] = m_identity;
        cache.index[slot] = index;
    }
    return cache.present[slot] ? &cache.block[slot] : nullptr;
}

template <int C>
void RasterBlocked::top_part(const Block& b, int x, std::uint64_t* out) const {
    const std::uint64_t ux = std::uint64_t(x);
    for (int c = 0; c < C; ++c) {
        std::uint64_t f = b.corner[c] + ux * b.top_slope[c];
        if (x > 0)  // top(x), entry x - 1
            f += field(b.bits, std::uint64_t(x - 1) * b.edge_stride + b.edge_offset[c],
                       b.edge_bits[c]);
        out[c] = f;
    }
}

template <int C>
void RasterBlocked::left_part(const Block& b, int y, std::uint64_t* out) const {
    const std::uint64_t uy = std::uint64_t(y);
    for (int c = 0; c < C; ++c) {
        std::uint64_t f = uy * b.left_slope[c];
        if (y > 0)  // left(y), entry 16 + y - 1
            f += field(b.bits, std::uint64_t(SIDE + y - 1) * b.edge_stride + b.edge_offset[c],
                       b.edge_bits[c]);
        out[c] = f;
    }
}

template <int C>
void RasterBlocked::inner(const Block& b, int x, int y, std::uint64_t* out) const {
    const std::uint64_t ux = std::uint64_t(x), uy = std::uint64_t(y), xy = ux * uy;
    const std::uint64_t tx = ux * (ux - 1) / 2 * uy, ty = uy * (uy - 1) / 2 * ux;
    const std::uint64_t edges = std::uint64_t(fmt::RBLK_EDGE_ENTRIES) * b.edge_stride;
    const std::uint64_t entry = xy > 0 ? std::uint64_t(y - 1) * SIDE + std::uint64_t(x - 1) : 0;
    for (int c = 0; c < C; ++c) {
        std::uint64_t f = xy * b.bias[c] + tx * b.slope_x[c] + ty * b.slope_y[c];
        if (xy > 0)
            f += field(b.bits, edges + entry * b.local_stride + b.local_offset[c], b.local_bits[c]);
        out[c] = f;
    }
}

template <int C>
void RasterBlocked::prefix(const Block& b, int x, int y, std::uint64_t* out) const {
    std::uint64_t top[4], left[4];
    top_part<C>(b, x, top);
    left_part<C>(b, y, left);
    inner<C>(b, x, y, out);
    for (int c = 0; c < C; ++c) out[c] = top[c] + left[c] + (out[c] << b.shift[c]);
}

template <int C>
bool RasterBlocked::lattice(int X, int Y, int tx, int ty, std::uint64_t* out) const {
    const int bx = tx / SIDE, by = ty / SIDE;
    const Block* b = decoded<C>(bx, by);
    if (b == nullptr) return false;
    prefix<C>(*b, X - bx * SIDE, Y - by * SIDE, out);
    return true;
}

bool RasterBlocked::block_sums(int i0, int j0, int i1, int j1, std::int64_t* out) const {
    for (int c = 0; c < 4; ++c) out[c] = 0;
    if (!valid()) return false;
    return with_channels([&](auto C) { return block_sums_c<C>(i0, j0, i1, j1, out); });
}

template <int C>
bool RasterBlocked::block_sums_c(int i0, int j0, int i1, int j1, std::int64_t* out) const {
    i0 = std::clamp(i0, 0, m_width);
    i1 = std::clamp(i1, 0, m_width);
    j0 = std::clamp(j0, 0, m_height);
    j1 = std::clamp(j1, 0, m_height);
    if (i1 <= i0 || j1 <= j0) return true;
    // Each corner in the block of the rectangle's own corner texel (see the file comment).
    std::uint64_t a[4], b[4], c[4], d[4];
    if (!lattice<C>(i0, j0, i0, j0, a) || !lattice<C>(i1, j0, i1 - 1, j0, b) ||
        !lattice<C>(i0, j1, i0, j1 - 1, c) || !lattice<C>(i1, j1, i1 - 1, j1 - 1, d))
        return false;
    for (int k = 0; k < C; ++k) out[k] = std::int64_t(d[k] - c[k] - b[k] + a[k]);
    return true;
}

std::int64_t RasterBlocked::block_sum(int i0, int j0, int i1, int j1, int c) const {
    std::int64_t s[4];
    block_sums(i0, j0, i1, j1, s);
    return c >= 0 && c < 4 ? s[c] : 0;
}

void RasterBlocked::prefetch_axes(const RasterAxis& u, const RasterAxis& v) const {
    if (!valid() || u.count < 1 || u.count > 3 || v.count < 1 || v.count > 3) return;
    // The blocks of the lattice's first and last lines (those between share one of them).
    const int bx[2] = {std::clamp(u.line[0] / SIDE, 0, m_blocks_x - 1),
                       std::clamp((u.line[u.count] - 1) / SIDE, 0, m_blocks_x - 1)};
    const int by[2] = {std::clamp(v.line[0] / SIDE, 0, m_blocks_y - 1),
                       std::clamp((v.line[v.count] - 1) / SIDE, 0, m_blocks_y - 1)};
    for (int b : by)
        for (int a : bx)
            __builtin_prefetch(m_directory + std::size_t(b) * std::size_t(m_blocks_x) +
                               std::size_t(a));
}

Rgba RasterBlocked::integrate_axes(const RasterAxis& u, const RasterAxis& v) const {
    if (!valid() || u.count < 1 || u.count > 3 || v.count < 1 || v.count > 3) return {};
    if (u.line[0] < 0 || u.line[u.count] > m_width || v.line[0] < 0 || v.line[v.count] > m_height)
        return {};
    for (int p = 0; p < u.count; ++p)
        if (u.line[p] >= u.line[p + 1]) return {};
    for (int q = 0; q < v.count; ++q)
        if (v.line[q] >= v.line[q + 1]) return {};
    return with_channels([&](auto C) { return integrate_axes_c<C>(u, v); });
}

template <int C>
Rgba RasterBlocked::integrate_axes_c(const RasterAxis& u, const RasterAxis& v) const {
    // F on the (count+1)^2 lattice; the last line of each axis is evaluated in the block of
    // the texel before it, every other line in the block of the texel after it. Consecutive
    // points usually share a block, decoded once.
    std::uint64_t F[4][4][4];
    const int bx0 = u.line[0] / SIDE, by0 = v.line[0] / SIDE;
    if ((u.line[u.count] - 1) / SIDE == bx0 && (v.line[v.count] - 1) / SIDE == by0) {
        // One block holds the whole rectangle: corner and edge terms cancel in every block
        // sum below, so only the block's own part is read (and shifted once at the end).
        const Block* block = decoded<C>(bx0, by0);
        if (block == nullptr) return {};
        for (int q = 0; q <= v.count; ++q)
            for (int p = 0; p <= u.count; ++p)
                inner<C>(*block, u.line[p] - bx0 * SIDE, v.line[q] - by0 * SIDE, F[q][p]);
        return combine<C>(F, u, v, block->shift);
    }
    // The lattice's lines fall in at most three blocks per axis (a partial first texel and
    // its neighbour, the last texel). The query is bound by memory latency, not arithmetic:
    // each block is a chain directory -> header -> fields of dependent loads. So the loads
    // of every block are issued together, stage by stage (prefetches), rather than block
    // after block: the misses of one stage overlap instead of adding up.
    int bxs[4], bys[4];
    for (int p = 0; p <= u.count; ++p) {
        const int X = u.line[p];
        bxs[p] = (p < u.count ? X : X - 1) / SIDE;
    }
    for (int q = 0; q <= v.count; ++q) {
        const int Y = v.line[q];
        bys[q] = (q < v.count ? Y : Y - 1) / SIDE;
    }
    int ux[4], uy[4], nx = 0, ny = 0, col[4], row[4];  // distinct block columns and rows
    for (int p = 0; p <= u.count; ++p) {
        int k = 0;
        while (k < nx && ux[k] != bxs[p]) ++k;
        if (k == nx) ux[nx++] = bxs[p];
        col[p] = k;
    }
    for (int q = 0; q <= v.count; ++q) {
        int k = 0;
        while (k < ny && uy[k] != bys[q]) ++k;
        if (k == ny) uy[ny++] = bys[q];
        row[q] = k;
    }
    for (int b = 0; b < ny; ++b)
        for (int a = 0; a < nx; ++a)
            __builtin_prefetch(m_directory + std::size_t(uy[b]) * std::size_t(m_blocks_x) +
                               std::size_t(ux[a]));
    // Each block's header and edge entries: its first few cache lines.
    const std::uint64_t head = fmt::rblk_header_bytes(std::uint32_t(C)) + 64;
    for (int b = 0; b < ny; ++b)
        for (int a = 0; a < nx; ++a)
            if (const std::uint8_t* start = block_start(ux[a], uy[b]))
                for (std::uint64_t at = 0; at < head + 4u * 64u; at += 64)
                    __builtin_prefetch(start + at);
    // From the decoded-block cache when the blocks take distinct slots (columns and rows
    // distinct modulo 8: the pointers stay valid while the others are fetched), else
    // decoded here.
    bool distinct = true;
    for (int a = 0; a < nx; ++a)
        for (int k = 0; k < a; ++k)
            distinct &= (ux[a] - ux[k]) % int(DecodedBlocks::SIDE_SLOTS) != 0;
    for (int b = 0; b < ny; ++b)
        for (int k = 0; k < b; ++k)
            distinct &= (uy[b] - uy[k]) % int(DecodedBlocks::SIDE_SLOTS) != 0;
    Block local[4][4];
    const Block* blocks[4][4];
    for (int b = 0; b < ny; ++b)
        for (int a = 0; a < nx; ++a) {
            if (distinct) {
                blocks[b][a] = decoded<C>(ux[a], uy[b]);
                if (blocks[b][a] == nullptr) return {};
            } else {
                if (!load_block<C>(ux[a], uy[b], &local[b][a])) return {};
                blocks[b][a] = &local[b][a];
            }
        }
    for (int q = 0; q <= v.count; ++q)
        for (int p = 0; p <= u.count; ++p)
            prefetch_local(*blocks[row[q]][col[p]], u.line[p] - bxs[p] * SIDE,
                           v.line[q] - bys[q] * SIDE);
    // prefix() term by term: the top-edge part depends on the point's column and block row
    // only, the left-edge part on its row and block column, so each is read once per pair
    // (a lattice of 16 points usually spans 2 x 2 blocks: half the edge reads).
    int x[4], y[4];
    for (int p = 0; p <= u.count; ++p) x[p] = u.line[p] - bxs[p] * SIDE;
    for (int q = 0; q <= v.count; ++q) y[q] = v.line[q] - bys[q] * SIDE;
    std::uint64_t top[4][4][4], left[4][4][4];  // [block row][p][c], [block column][q][c]
    for (int b = 0; b < ny; ++b)
        for (int p = 0; p <= u.count; ++p) top_part<C>(*blocks[b][col[p]], x[p], top[b][p]);
    for (int a = 0; a < nx; ++a)
        for (int q = 0; q <= v.count; ++q) left_part<C>(*blocks[row[q]][a], y[q], left[a][q]);
    for (int q = 0; q <= v.count; ++q)
        for (int p = 0; p <= u.count; ++p) {
            const Block& block = *blocks[row[q]][col[p]];
            inner<C>(block, x[p], y[q], F[q][p]);
            for (int c = 0; c < C; ++c)
                F[q][p][c] =
                    top[row[q]][p][c] + left[col[p]][q][c] + (F[q][p][c] << block.shift[c]);
        }
    const unsigned no_shift[4] = {0, 0, 0, 0};
    return combine<C>(F, u, v, no_shift);
}

template <int C>
Rgba RasterBlocked::combine(const std::uint64_t (&F)[4][4][4], const RasterAxis& u,
                            const RasterAxis& v, const unsigned* shift) const {
    double sum[4] = {0, 0, 0, 0};
    for (int q = 0; q < v.count; ++q)
        for (int p = 0; p < u.count; ++p) {
            const double w = u.weight[p] * v.weight[q];
            for (int c = 0; c < C; ++c) {
                const std::uint64_t s =
                    (F[q + 1][p + 1][c] - F[q + 1][p][c] - F[q][p + 1][c] + F[q][p][c]) << shift[c];
                sum[c] += w * double(std::int64_t(s));  // two's complement of the wrapped sum
            }
        }
    const double scale = m_unit * m_texel_area;
    for (double& x : sum) x *= scale;
    return expand(sum, u.length * v.length * m_texel_area);
}

Rgba RasterBlocked::integrate(const UnitRect& r) const { return integrate_shifted(r, 0.0, 0.0); }

Rgba RasterBlocked::integrate_shifted(const UnitRect& r, double su, double sv) const {
    if (!valid()) return {};
    return integrate_axes(axis_u(r.u0, r.u1, su), axis_v(r.v0, r.v1, sv));
}

Rgba RasterBlocked::texel(int i, int j) const {
    if (!valid()) return {};
    i = std::clamp(i, 0, m_width - 1);
    j = std::clamp(j, 0, m_height - 1);
    std::int64_t s[4];
    block_sums(i, j, i + 1, j + 1, s);
    double v[4] = {0, 0, 0, 0};
    for (int c = 0; c < m_channels; ++c) v[c] = double(s[c]) * m_unit;
    return expand(v, 1.0);
}

void RasterBlocked::row_prefix(int i, int j, std::int64_t* out) const {
    row_prefix(i, j, std::clamp(i, 0, m_width) < m_width ? i : i - 1, out);
}

void RasterBlocked::row_prefix(int i, int j, int tx, std::int64_t* out) const {
    for (int c = 0; c < m_channels; ++c) out[c] = 0;
    if (!valid()) return;
    RowEdge row;
    with_channels([&](auto C) { row_prefix_decoded<C>(decoded_blocks(), &row, i, j, tx, out); });
}

template <int C>
void RasterBlocked::row_prefix_decoded(DecodedBlocks& cache, RowEdge* row, int i, int j, int tx,
                                       std::int64_t* out) const {
    // row_prefix(i, j, tx, out): both points lie in the block of texel (tx, j).
    for (int c = 0; c < C; ++c) out[c] = 0;
    i = std::clamp(i, 0, m_width);
    j = std::clamp(j, 0, m_height - 1);
    tx = std::clamp(tx, std::max(i - 1, 0), std::min(i, m_width - 1));
    const int bx = tx / SIDE, by = j / SIDE;
    const Block* b = decoded<C>(cache, bx, by);
    if (b == nullptr) return;
    const int y = j - by * SIDE;
    if (row->bx != bx || row->by != by || row->y != y) {
        left_step<C>(*b, y, row->left);
        row->bx = bx, row->by = by, row->y = y;
    }
    std::uint64_t step[4];
    column_step<C>(*b, i - bx * SIDE, y, row->left, step);
    for (int c = 0; c < C; ++c) out[c] = std::int64_t(step[c]);
}

template <int C>
void RasterBlocked::column_step(const Block& b, int x, int y, const std::uint64_t* left,
                                std::uint64_t* out) const {
    // prefix(x, y + 1) - prefix(x, y), term by term (modulo 2^64, as prefix sums): the plane
    // term's difference is x bias + x (x - 1) / 2 sx + x y sy; local(x, y + 1) - local(x, y)
    // (zero for x = 0 or at y = 0); the row's edge part `left` (left_step).
    const std::uint64_t ux = std::uint64_t(x), uy = std::uint64_t(y);
    const std::uint64_t edges = std::uint64_t(fmt::RBLK_EDGE_ENTRIES) * b.edge_stride;
    for (int c = 0; c < C; ++c) {
        const std::uint64_t plane =
            ux * b.bias[c] + ux * (ux - 1) / 2 * b.slope_x[c] + ux * uy * b.slope_y[c];
        std::uint64_t local = 0;
        if (x > 0) {
            const std::uint64_t below = uy * SIDE + std::uint64_t(x - 1);
            local =
                field(b.bits, edges + below * b.local_stride + b.local_offset[c], b.local_bits[c]);
            if (y > 0)
                local -= field(b.bits, edges + (below - SIDE) * b.local_stride + b.local_offset[c],
                               b.local_bits[c]);
        }
        out[c] = left[c] + ((plane + local) << b.shift[c]);
    }
}

template <int C>
void RasterBlocked::left_step(const Block& b, int y, std::uint64_t* out) const {
    // left(y + 1) - left(y) + left_slope (left(0) = 0): the same for every column of the row.
    for (int c = 0; c < C; ++c) {
        std::uint64_t f = b.left_slope[c] +
                          field(b.bits, std::uint64_t(SIDE + y) * b.edge_stride + b.edge_offset[c],
                                b.edge_bits[c]);
        if (y > 0)
            f -= field(b.bits, std::uint64_t(SIDE + y - 1) * b.edge_stride + b.edge_offset[c],
                       b.edge_bits[c]);
        out[c] = f;
    }
}

bool RasterBlocked::integrate_weighted(int i0, int j0, int w, int h, const double* weights,
                                       Rgba* out) const {
    if (!valid() || w < 1 || w > PATCH_MAX_WIDTH || h < 1 || i0 < 0 || j0 < 0 || i0 > m_width - w ||
        j0 > m_height - h)
        return false;
    double sum[4] = {0, 0, 0, 0}, covered = 0;
    for (int j = 0; j < h; ++j) {
        const double* wr = weights + std::size_t(j) * std::size_t(w);
        for (int i = 0; i < w;) {
            const double wt = wr[i];
            covered += wt;
            if (wt == 0.0) {
                ++i;
                continue;
            }
            int end = i + 1;  // a run of weight 1 is one exact block sum
            if (wt == 1.0)
                while (end < w && wr[end] == 1.0) covered += wr[end++];
            std::int64_t s[4];
            if (!block_sums(i0 + i, j0 + j, i0 + end, j0 + j + 1, s)) return false;
            for (int c = 0; c < m_channels; ++c) sum[c] += wt * double(s[c]);
            i = end;
        }
    }
    const double scale = m_unit * m_texel_area;
    for (double& x : sum) x *= scale;
    *out = expand(sum, covered * m_texel_area);
    return true;
}

Rgba RasterBlocked::edge_integral(double x0, double y0, double x1, double y1, int side, double t0,
                                  double t1) const {
    if (!valid()) return {};
    // The texel column (sides 0, 1) or row (2, 3) just inside the side; the line integral is
    // that band's area integral divided by its width.
    const double du = 1.0 / double(m_width), dv = 1.0 / double(m_height);
    Rgba c;
    double width = 0;
    if (side == 0 || side == 1) {
        const double u = side == 0 ? x0 : x1;
        int i = int(std::floor(u * double(m_width)));
        if (side == 1 && double(i) * du >= u) --i;  // the column left of a right side
        i = std::clamp(i, 0, m_width - 1);
        c = integrate(UnitRect{double(i) * du, t0, double(i + 1) * du, t1});
        width = du;
    } else {
        const double v = side == 2 ? y0 : y1;
        int j = int(std::floor(v * double(m_height)));
        if (side == 3 && double(j) * dv >= v) --j;
        j = std::clamp(j, 0, m_height - 1);
        c = integrate(UnitRect{t0, double(j) * dv, t1, double(j + 1) * dv});
        width = dv;
    }
    return {c.r / width, c.g / width, c.b / width, c.a / width};
}

Rgba RasterBlocked::expand(const double* values, double alpha_one) const {
    return expand_channels(values, m_channels, alpha_one);
}

namespace {

/// Twice the signed area of v[0..n) (shoelace, relative to v[0] so nothing large cancels).
double twice_signed_area(const Vec2* v, int n) {
    double a = 0;
    for (int k = 1; k + 1 < n; ++k)
        a += (v[k].x - v[0].x) * (v[k + 1].y - v[0].y) - (v[k + 1].x - v[0].x) * (v[k].y - v[0].y);
    return a;
}

}  // namespace

template <int C>
void RasterBlocked::vertical_edge(int ref, double x, double y0, double y1, double* acc) const {
    // The edge's line integral of G (the row's integral from the reference column) is the
    // integral of the rectangle [ref, x] x [y0, y1], signed by the edge's direction: whole
    // texels from ref, then the partial texel x lies in. (The walk below gives the same sum
    // piece by piece: G(x) there is exactly this rectangle's row integral.) The u axis is built
    // here rather than by axis_u(ref / W, ...): ref is a texel line, which ref / W would only
    // approximate for a width that is not a power of two.
    const int i = std::min(int(std::floor(x)), m_width);
    const double frac = i < m_width ? x - double(i) : 0.0;
    RasterAxis u;
    u.line[0] = ref;
    if (i > ref) {
        u.line[1] = i;
        u.weight[0] = 1.0;
        u.count = 1;
        if (frac > 0.0) {
            u.line[2] = i + 1;
            u.weight[1] = frac;
            u.count = 2;
        }
        u.length = double(i - ref) + frac;
    } else {
        if (!(frac > 0.0)) return;  // on the reference line: G = 0
        u.line[1] = ref + 1;
        u.weight[0] = frac;
        u.count = 1;
        u.length = frac;
    }
    const RasterAxis w = m_axes.axis_v(std::min(y0, y1), std::max(y0, y1));
    if (w.count == 0) return;
    double values[4];
    stored_channels(integrate_axes_c<C>(u, w), C, values);
    const double scale = (y1 > y0 ? 1.0 : -1.0) / (m_unit * m_texel_area);
    for (int c = 0; c < C; ++c) acc[c] += values[c] * scale;
}

Rgba RasterBlocked::integrate_polygon(const Vec2* v, int n) const {
    if (!valid() || v == nullptr || n < 3) return {};
    return with_channels([&](auto C) { return integrate_polygon_c<C>(v, n); });
}

template <int C>
Rgba RasterBlocked::integrate_polygon_c(const Vec2* v, int n) const {
    const double Wd = double(m_width), Hd = double(m_height);
    // The reference column: left of every vertex, so G's magnitude follows the polygon's
    // width, not the image's (a small polygon far right stays as precise as one at u = 0).
    double min_x = v[0].x;
    for (int k = 1; k < n; ++k) min_x = std::min(min_x, v[k].x);
    const int ref = std::clamp(int(std::floor(min_x * Wd)), 0, m_width - 1);
    double acc[4] = {0, 0, 0, 0};
    // The row prefixes last evaluated, by lattice point: consecutive pieces share one (a
    // piece's right line is the next one's left) and a row's reference column is asked
    // every piece. A prefix is an exact integer, the same from either neighbouring block.
    struct Memo {
        int i = -1, j = -1;
        std::int64_t v[4] = {0, 0, 0, 0};
    } memo[4];
    int memo_next = 0;
    DecodedBlocks& cache = decoded_blocks();
    RowEdge row_edge;  // the edge part of the row last asked, shared by its columns
    auto prefix_at = [&](int i, int j, int tx, std::int64_t* out) {
        for (const Memo& m : memo)
            if (m.i == i && m.j == j) {
                std::copy(m.v, m.v + 4, out);
                return;
            }
        row_prefix_decoded<C>(cache, &row_edge, i, j, tx, out);
        Memo& m = memo[memo_next];
        memo_next = (memo_next + 1) & 3;
        m.i = i;
        m.j = j;
        std::copy(out, out + 4, m.v);
    };
    for (int k = 0; k < n; ++k) {
        const Vec2 a = v[k], b = v[(k + 1) % n];
        const double xa = std::clamp(a.x, 0.0, 1.0) * Wd, ya = std::clamp(a.y, 0.0, 1.0) * Hd;
        const double xb = std::clamp(b.x, 0.0, 1.0) * Wd, yb = std::clamp(b.y, 0.0, 1.0) * Hd;
        if (ya == yb) continue;  // dv = 0: nothing to add
        if (xa == xb && std::fabs(yb - ya) > VERTICAL_ROWS) {
            vertical_edge<C>(ref, xa, std::clamp(a.y, 0.0, 1.0), std::clamp(b.y, 0.0, 1.0), acc);
            continue;
        }
        // Walk the edge texel by texel: the next vertical and horizontal texel line it
        // crosses, as parameters along it; each piece between crossings lies in one texel.
        const double dx = xb - xa, dy = yb - ya;
        const double step_x = dx > 0 ? 1.0 : -1.0, step_y = dy > 0 ? 1.0 : -1.0;
        double line_x = dx > 0 ? std::floor(xa) + 1 : std::ceil(xa) - 1;
        double line_y = dy > 0 ? std::floor(ya) + 1 : std::ceil(ya) - 1;
        // The parameter at a texel line from one reciprocal per edge, not a division per
        // crossing (as raster_green.cpp): a few ulps of the edge's extent, which only order
        // the crossings and place the pieces' ends (pieces are integrated exactly wherever
        // those ends lie on the edge).
        // r = 0 stands for an axis the edge does not move along (dx = 0; dy != 0 here).
        const double rx = dx != 0.0 ? 1.0 / dx : 0.0, ry = 1.0 / dy;
        auto param = [](double line, double p0, double r) {
            return r != 0.0 ? (line - p0) * r : 2.0;
        };
        double tx = param(line_x, xa, rx), ty = param(line_y, ya, ry);
        double t0 = 0.0, x0 = xa, y0 = ya;
        while (t0 < 1.0) {
            const double t1 = std::min({tx, ty, 1.0});
            const double x1 = t1 >= 1.0 ? xb : xa + dx * t1;
            const double y1 = t1 >= 1.0 ? yb : ya + dy * t1;
            if (t1 > t0) {
                const double tm = 0.5 * (t0 + t1), xm = xa + dx * tm;
                // A piece on a texel line (a vertical side, such as the walk's clip to a
                // leaf's right edge) may be taken in either neighbour; the left one, unless
                // the piece is at the polygon's left end, so that the texel (and its block,
                // SPEC 3.6: blocks no leaf needs are absent) is the polygon's own.
                int i = int(std::floor(xm));
                if (double(i) == xm && xm > min_x * Wd) --i;
                i = std::clamp(i, 0, m_width - 1);
                const int j = std::clamp(int(std::floor(ya + dy * tm)), 0, m_height - 1);
                std::int64_t lo[4], hi[4], base[4];
                // The texel's right line in the texel's own block (a leaf's last column:
                // the block right of it may be absent); row_prefix(i, j)'s block choice
                // for the others.
                prefix_at(i, j, i < m_width ? i : i - 1, lo);
                prefix_at(i + 1, j, i, hi);
                prefix_at(ref, j, ref < m_width ? ref : ref - 1, base);
                const double frac = 0.5 * ((x0 - double(i)) + (x1 - double(i)));
                for (int c = 0; c < C; ++c) {
                    const double q = double(hi[c] - lo[c]), g = double(lo[c] - base[c]);
                    acc[c] += (g + frac * q) * (y1 - y0);
                }
            }
            if (tx <= t1) tx = param(line_x += step_x, xa, rx);
            if (ty <= t1) ty = param(line_y += step_y, ya, ry);
            t0 = t1;
            x0 = x1;
            y0 = y1;
        }
    }
    const double scale = m_unit * m_texel_area;
    for (double& x : acc) x *= scale;
    return expand(acc, 0.5 * twice_signed_area(v, n));
}

Rgba RasterBlockedPayload::integrate_polygon(std::uint32_t, const LeafSquare&, const Vec2* pts,
                                             std::size_t n) const {
    if (n < 3) return {};
    const Rgba s = m_table.integrate_polygon(pts, int(n));
    return twice_signed_area(pts, int(n)) < 0 ? Rgba{-s.r, -s.g, -s.b, -s.a} : s;
}

Rgba RasterBlockedPayload::point(std::uint32_t, const LeafSquare& sq, double u, double v) const {
    if (!valid()) return {};
    // The texel under (u, v), kept inside the square's own texels on its far sides.
    const double W = double(m_table.width()), H = double(m_table.height());
    int i = int(std::floor(std::clamp(u, 0.0, 1.0) * W));
    int j = int(std::floor(std::clamp(v, 0.0, 1.0) * H));
    if (u >= sq.x0 + sq.size) i = int(std::ceil((sq.x0 + sq.size) * W)) - 1;
    if (v >= sq.y0 + sq.size) j = int(std::ceil((sq.y0 + sq.size) * H)) - 1;
    return m_table.texel(i, j);
}

double RasterBlockedPayload::work(std::uint32_t) const {
    return 2.0 * (double(m_table.width()) + double(m_table.height())) + 4.0;
}

}  // namespace areal::detail
