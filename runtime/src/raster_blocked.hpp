// The blocked raster payload (payload kind 3): exact integrals from the RBLK section
// (formats/SPEC.md 3.6), a quarter of RSAT's bytes, still O(1) for any rectangle.
//
// The summed-area table F(X, Y) of SPEC.md 3.3 is not stored; per 16 x 16 block it is
//   F(X0 + x, Y0 + y) = corner + top(x) + x tslope + left(y) + y lslope
//                       + ((local(x, y) + P(x, y)) << shift)
// with corner = F(X0, Y0), top(x) + x tslope = F(X0 + x, Y0) - corner, left(y) + y lslope =
// F(X0, Y0 + y) - corner (global units, 1..56-bit residual fields), P(x, y) the block's sum
// over [0, x) x [0, y) of its planar predictor bias + sx i + sy j, in closed form
//   P = bias x y + sx y x (x - 1) / 2 + sy x y (y - 1) / 2,
// and local(x, y) the block's prefix sums of (texel - predictor) in block units (1..32-bit
// fields), x, y in [0, 16] (0 is implicit zero). The predictors only make the fields narrow;
// the sum is exact whatever they are.
// Every term is read with a handful of loads and the sum is taken modulo 2^64, so a hostile
// table gives garbage colours but never undefined behaviour; the reader (rblk_reader.cpp)
// has checked that every field lies inside the section.
#pragma once

#include "leaf_square.hpp"
#include "raster_sat.hpp"

#include <areal/areal.hpp>
#include <areal/format/rblk_layout.hpp>

#include <cstddef>
#include <cstdint>

namespace areal::detail {

/// A non-owning view of a validated RBLK section.
class RasterBlocked {
  public:
    RasterBlocked() = default;
    /// `section` points at the RBLK record, `size` is the section's size; both validated by
    /// format::check_rblk. An invalid view (valid() false) answers zero everywhere.
    RasterBlocked(const void* section, std::uint64_t size);

    bool valid() const { return m_data != nullptr; }
    int width() const { return m_width; }
    int height() const { return m_height; }
    int channels() const { return m_channels; }
    /// 2^-fraction_bits: the value of one global unit.
    double unit() const { return m_unit; }
    /// 1 / (width * height): the area of one texel in the unit texture.
    double texel_area() const { return m_texel_area; }

    /// Exact sums of the whole texels [i0, i1) x [j0, j1), every channel, in global units
    /// (wrapping). Clamped into the image; false (out zero) when a block the rectangle
    /// touches is absent (a uniform area of a collapsed tree, SPEC.md 3.6).
    bool block_sums(int i0, int j0, int i1, int j1, std::int64_t* out) const;
    /// One channel of block_sums, RasterSat::block_sum's form.
    std::int64_t block_sum(int i0, int j0, int i1, int j1, int c) const;

    /// The texel split of RasterSat (the same blocks and weights, so both payloads cut a
    /// rectangle identically and differ only in the stored values).
    RasterAxis axis_u(double t0, double t1, double shift = 0) const {
        return m_axes.axis_u(t0, t1, shift);
    }
    RasterAxis axis_v(double t0, double t1, double shift = 0) const {
        return m_axes.axis_v(t0, t1, shift);
    }

    /// Starts loading the directory entries integrate_axes(u, v) will read, so that a caller
    /// with several products to sum overlaps their first memory round trips.
    void prefetch_axes(const RasterAxis& u, const RasterAxis& v) const;
    /// Exact integral (weighted colour, eq. 3) over the product of two axes.
    Rgba integrate_axes(const RasterAxis& u, const RasterAxis& v) const;
    /// Exact integral over r (inside [0,1]^2), in unit-texture area units.
    Rgba integrate(const UnitRect& r) const;
    /// integrate() of r shifted by small integers (RasterSat::integrate_shifted).
    Rgba integrate_shifted(const UnitRect& r, double su, double sv) const;

    /// Colour of texel (i, j), clamped into range.
    Rgba texel(int i, int j) const;

    /// out[c] = F(i, j + 1) - F(i, j): the prefix of texel row j up to column line i, up to
    /// a constant per row (RasterSat::row_prefix; Green's theorem takes only differences).
    void row_prefix(int i, int j, std::int64_t* out) const;
    /// The same, evaluated in the block of texel (tx, j) (tx = i or i - 1: a block holds the
    /// lattice lines on both of its sides). A leaf's right edge must be read in the leaf's
    /// own block: the block right of it may be absent (SPEC 3.6, blocks no leaf needs).
    void row_prefix(int i, int j, int tx, std::int64_t* out) const;

    /// RasterSat::integrate_weighted: sum of per-texel weights times texel values.
    bool integrate_weighted(int i0, int j0, int w, int h, const double* weights, Rgba* out) const;

    /// Line integral of colour along the texel column at u (a side of a leaf square) or row
    /// at v, from t0 to t1 (unit-texture coordinates): what clamp extends to infinity.
    /// side: 0 left, 1 right, 2 top, 3 bottom of the square [x0, x1] x [y0, y1].
    Rgba edge_integral(double x0, double y0, double x1, double y1, int side, double t0,
                       double t1) const;

    /// Signed integral over the polygon v[0..n) (unit-texture coordinates inside the image,
    /// implicit closing edge; counter-clockwise in (u, v) positive), by Green's theorem:
    /// the integral is the boundary integral of G dv with G(u) the row's running integral
    /// from a reference column left of the polygon, G exact per texel from row sums, linear
    /// inside a texel; each boundary piece inside one texel adds (G(start) + G(end))/2 dv.
    /// Cost: O(texel-line crossings of the boundary). Missing alpha is the signed area.
    Rgba integrate_polygon(const Vec2* v, int n) const;

    /// Expands stored channels (Y, YA, RGB, RGBA) into RGBA; missing alpha is `alpha_one`.
    Rgba expand(const double* values, double alpha_one) const;

    /// Payload bytes per texel (section size / texels), for reports.
    double bytes_per_texel() const { return m_bytes_per_texel; }

  private:
    /// One present block, decoded enough to evaluate F anywhere in it. load_block fills the
    /// entries of channels < C; no initialisers, so an array of them costs nothing to declare.
    struct Block {
        const std::uint8_t* bits;  ///< start of the block's bit stream
        std::uint64_t corner[4], bias[4], slope_x[4], slope_y[4], top_slope[4], left_slope[4];
        unsigned shift[4], edge_bits[4], local_bits[4], edge_offset[4], local_offset[4];
        unsigned edge_stride, local_stride;  ///< bits per entry, all channels
    };
    /// The start of block (bx, by)'s bytes, or null when it is absent or out of range.
    const std::uint8_t* block_start(int bx, int by) const;
    /// Prefetches the cache line of local entry (x, y) of every channel of block b.
    void prefetch_local(const Block& b, int x, int y) const;
    /// The weighted sum of the block sums of an F lattice (differences shifted by `shift`).
    template <int C>
    Rgba combine(const std::uint64_t (&F)[4][4][4], const RasterAxis& u, const RasterAxis& v,
                 const unsigned* shift) const;
    /// Decodes block (bx, by); false when it is absent or out of range.
    template <int C>
    bool load_block(int bx, int by, Block* b) const;
    /// F(X0 + x, Y0 + y) of block b for every channel, x, y in [0, 16].
    template <int C>
    void prefix(const Block& b, int x, int y, std::uint64_t* out) const;
    /// prefix()'s top-edge part, corner + top(x) + x top_slope, and its left-edge part,
    /// left(y) + y left_slope (prefix = top + left + inner << shift).
    template <int C>
    void top_part(const Block& b, int x, std::uint64_t* out) const;
    template <int C>
    void left_part(const Block& b, int y, std::uint64_t* out) const;
    /// The block's own part of F, local(x, y) + P(x, y) (block units, before the shift):
    /// corner and edges cancel in any rectangle whose four corners share the block.
    template <int C>
    void inner(const Block& b, int x, int y, std::uint64_t* out) const;
    /// F at lattice point (X, Y), evaluated in the block of texel (tx, ty) (which must hold
    /// the point on its boundary or inside): false when that block is absent.
    template <int C>
    bool lattice(int X, int Y, int tx, int ty, std::uint64_t* out) const;

    struct DecodedBlocks;
    /// This thread's decoded-block cache, one for all tables (entries carry m_identity):
    /// 64 blocks, about 20 KB of thread-local storage per thread.
    static DecodedBlocks& decoded_blocks();
    /// Block (bx, by), decoded: from this thread's cache of recently decoded blocks, decoded
    /// into it on a miss; null when absent or out of range. Queries evaluate F at many points
    /// of few blocks (a cover's fragments share them, neighbouring footprints too, and the
    /// polygon walk takes three row prefixes per boundary piece), so a block's header is
    /// decoded once for many of them. The pointer is valid until this thread's next
    /// decoded() call.
    template <int C>
    const Block* decoded(int bx, int by) const;
    /// The same with the thread's cache already at hand (a walk fetches it once).
    template <int C>
    const Block* decoded(DecodedBlocks& cache, int bx, int by) const;
    /// row_prefix(i, j, tx, out) of a valid table, through decoded().
    /// The edge part of a row prefix, left(y + 1) - left(y) + left_slope, of the block row
    /// last evaluated: every column of that row in that block shares it.
    struct RowEdge {
        int bx = -1, by = -1, y = -1;
        std::uint64_t left[4] = {0, 0, 0, 0};
    };
    template <int C>
    void row_prefix_decoded(DecodedBlocks& cache, RowEdge* row, int i, int j, int tx,
                            std::int64_t* out) const;
    /// F(X0 + x, Y0 + y + 1) - F(X0 + x, Y0 + y) of block b (y + 1 <= 16): the corner and
    /// top-edge terms cancel, leaving the row's edge part `left` (left_step, kept by the
    /// caller across the columns of a row) and two local fields, not prefix()'s six fields.
    template <int C>
    void column_step(const Block& b, int x, int y, const std::uint64_t* left,
                     std::uint64_t* out) const;
    /// column_step's edge part for row y of block b (the same for every x).
    template <int C>
    void left_step(const Block& b, int y, std::uint64_t* out) const;

    /// The public queries with the channel count C (1..4) a compile-time constant, so that
    /// every per-channel loop of the decode unrolls (they are most of a query's work).
    template <int C>
    bool block_sums_c(int i0, int j0, int i1, int j1, std::int64_t* out) const;
    template <int C>
    Rgba integrate_axes_c(const RasterAxis& u, const RasterAxis& v) const;
    template <int C>
    Rgba integrate_polygon_c(const Vec2* v, int n) const;
    /// integrate_polygon's shortcut for a vertical edge at x (texel units) from y0 to y1
    /// (unit coordinates) of more than VERTICAL_ROWS rows: one rectangle query, added to acc
    /// in the walk's units, instead of a piece per row (clipping to tiles and leaf squares
    /// makes such edges).
    static constexpr double VERTICAL_ROWS = 4.0;
    template <int C>
    void vertical_edge(int ref, double x, double y0, double y1, double* acc) const;
    /// fn(std::integral_constant<int, C>{}) for this table's channel count.
    template <class Fn>
    decltype(auto) with_channels(Fn&& fn) const;

    /// Tells this table's blocks apart from other tables' in the decoded-block cache: unique
    /// per constructed table (copies share it, and the bytes).
    std::uint64_t m_identity = 0;
    const std::uint64_t* m_directory = nullptr;
    const std::uint8_t* m_data = nullptr;
    std::uint64_t m_data_size = 0;
    int m_width = 0, m_height = 0, m_channels = 0, m_blocks_x = 0, m_blocks_y = 0;
    std::uint32_t m_layout = 0;  ///< RasterBlockedRecord::layout (SPEC.md 3.6.2)
    double m_unit = 0, m_texel_area = 0, m_bytes_per_texel = 0;
    RasterSat m_axes;  ///< texel splitting only (its table is never read)
};

/// The blocked raster as a payload kind (payload.hpp, kind 3): one table for the whole unit
/// texture, so a leaf's square needs no mapping; leaves of a collapsed tree (SPEC.md 3.6)
/// share it, each reading only the blocks of its own texels.
class RasterBlockedPayload {
  public:
    RasterBlockedPayload() = default;
    RasterBlockedPayload(const void* section, std::uint64_t size) : m_table(section, size) {}

    bool valid() const { return m_table.valid(); }
    const RasterBlocked& table() const { return m_table; }

    Rgba integrate_rect(std::uint32_t, const LeafSquare&, const UnitRect& r) const {
        return m_table.integrate(r);
    }
    Rgba integrate_polygon(std::uint32_t index, const LeafSquare& sq, const Vec2* pts,
                           std::size_t n) const;
    Rgba point(std::uint32_t index, const LeafSquare& sq, double u, double v) const;
    Rgba edge_integral(std::uint32_t, const LeafSquare& sq, int side, double t0, double t1) const {
        return m_table.edge_integral(sq.x0, sq.y0, sq.x0 + sq.size, sq.y0 + sq.size, side, t0, t1);
    }
    /// Texel-line crossings of a boundary round the whole leaf.
    double work(std::uint32_t) const;

  private:
    RasterBlocked m_table;
};

}  // namespace areal::detail
