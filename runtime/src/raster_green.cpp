// Green's theorem over the RSAT raster (raster_green.hpp).
#include "raster_green.hpp"

#include "rgba_math.hpp"
#include "wrap_axis.hpp"  // floor_exact

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>

namespace areal::detail {

namespace {

// Raster payload: the exact integral of a polygon by Green's theorem.
//
//   integral over P of f dA = closed line integral over the boundary of R(x, y) dy,
//   R(x, y) = integral from x_o to x of f(t, y) dt   (any fixed x_o: a function of y alone
//   integrates to zero round a closed curve).
//
// f is constant on each texel, so inside one texel cell R is linear in x, and along a straight
// piece of an edge inside one cell x is linear in y: the trapezoid rule is exact per piece.
// Each edge is split where it crosses texel columns and rows; R at the start of a texel
// column is an exact integer row sum from the summed-area table (RasterSat::block_sum).
// Horizontal pieces (dy = 0) contribute nothing and are skipped. Cost: O(texel-line
// crossings of the boundary), independent of the polygon's area.
//
// Precision: coordinates are taken relative to the polygon's own corner (x_o, y_o) = its
// bounding box's minimum, in texel units, and texel lines are placed relative to it with
// fma (i - x_o * W rounded once), so a polygon of 1e-9 of a texel keeps full relative
// precision (absolute texel coordinates would carry an error of an ulp of W). R is measured
// from x_o, so its magnitude is the polygon's width, not the row's.

/// t * n - i, with the sign of the exact value and rounded once wherever it is small against
/// i (where relative precision matters: t near texel line i). For n a power of two the
/// product is exact and the plain difference is the fused one. Otherwise t is split into two
/// halves of at most 26 significant bits (Veltkamp), whose products with n <= 2^16 are exact
/// (as RasterSat's scaled_minus does): th n - i is exact when small (Sterbenz) and adding
/// tl n rounds once; far from the line it may round twice, within an ulp of the result.
/// Wider textures take std::fma, a library call on baseline x86-64.
inline double mul_sub(double t, double nd, double i, bool pow2) {
    if (pow2) return t * nd - i;
    if (nd <= 65536.0) {
        const double c = 134217729.0 * t;  // 2^27 + 1
        const double th = c - (c - t), tl = t - th;
        return (th * nd - i) + tl * nd;
    }
    return std::fma(t, nd, -i);
}

bool power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

/// The texel that t (in [0,1]) falls in, decided on the exact product t * n (as RasterSat
/// does): t * n rounded could land on the wrong side of a texel line (never for a power of
/// two n: then t * n is exact and the corrections cannot fire).
inline int texel_index(double t, double nd, int n) {
    const bool pow2 = power_of_two(n);
    int i = int(floor_exact(t * nd));
    if (!pow2) {
        if (i > 0 && mul_sub(t, nd, double(i), false) < 0.0) --i;
        else if (i + 1 < n && mul_sub(t, nd, double(i + 1), false) >= 0.0) ++i;
    }
    return std::clamp(i, 0, n - 1);
}

bool on_line(double t, double nd, int i) {
    return mul_sub(t, nd, double(i), power_of_two(int(nd))) == 0.0;
}

/// C: the raster's channel count, a template parameter so that the channel loops unroll.
template <int C>
class GreenRaster {
  public:
    GreenRaster(const RasterSat& sat, double u_o, double v_o)
        : m_sat(sat),
          m_w(sat.width()),
          m_h(sat.height()),
          m_wd(double(sat.width())),
          m_hd(double(sat.height())),
          m_unit(sat.unit()),
          m_uo(u_o),
          m_vo(v_o),
          m_pow2_w(power_of_two(sat.width())),
          m_pow2_h(power_of_two(sat.height())) {
        m_io = texel_index(std::clamp(u_o, 0.0, 1.0), m_wd, m_w);
    }

    /// Adds the edge a -> b (unit-texture coordinates inside [0,1]^2).
    void edge(Vec2 a, Vec2 b) {
        a = {std::clamp(a.x, 0.0, 1.0), std::clamp(a.y, 0.0, 1.0)};
        b = {std::clamp(b.x, 0.0, 1.0), std::clamp(b.y, 0.0, 1.0)};
        const double ea = (a.y - m_vo) * m_hd, eb = (b.y - m_vo) * m_hd;
        if (ea == eb) return;  // horizontal: dy = 0 throughout
        const double da = std::max(0.0, (a.x - m_uo) * m_wd);
        const double db = std::max(0.0, (b.x - m_uo) * m_wd);
        if (da == 0.0 && db == 0.0) return;  // on the line x = x_o, where R = 0
        if (a.x == b.x && std::fabs(eb - ea) > VERTICAL_ROWS) {
            vertical(a.x, a.y, b.y, eb - ea, da);
            return;
        }

        const int dirx = (db > da) - (db < da);
        const int diry = (eb > ea) - (eb < ea);
        // Cells of the ends: a vertex on a texel line belongs, at the start, to the cell the
        // edge moves into and, at the end, to the cell it arrives from.
        int ia = index(a.x, m_wd, m_w, m_pow2_w), ib = index(b.x, m_wd, m_w, m_pow2_w);
        if (dirx < 0 && on_line(a.x, m_wd, ia, m_pow2_w)) --ia;
        if (dirx > 0 && on_line(b.x, m_wd, ib, m_pow2_w)) --ib;
        int ja = index(a.y, m_hd, m_h, m_pow2_h), jb = index(b.y, m_hd, m_h, m_pow2_h);
        if (diry < 0 && on_line(a.y, m_hd, ja, m_pow2_h)) --ja;
        if (diry > 0 && on_line(b.y, m_hd, jb, m_pow2_h)) --jb;
        ia = std::clamp(ia, m_io, m_w - 1), ib = std::clamp(ib, m_io, m_w - 1);
        ja = std::clamp(ja, 0, m_h - 1), jb = std::clamp(jb, 0, m_h - 1);
        if (dirx == 0) ib = ia;
        if ((dirx > 0 && ib < ia) || (dirx < 0 && ib > ia)) ib = ia;  // rounding at a line
        if ((diry > 0 && jb < ja) || (diry < 0 && jb > ja)) jb = ja;

        // Walk the cells in order along the edge, merging the column and row crossings.
        int ci = ia, cj = ja;
        int next_x = dirx > 0 ? ci + 1 : ci;  // the texel line crossed to leave the cell
        int next_y = diry > 0 ? cj + 1 : cj;
        double ds = da, es = ea;
        const double dlo = std::min(da, db), dhi = std::max(da, db);
        const double elo = std::min(ea, eb), ehi = std::max(ea, eb);
        // The edge's parameter at a texel line, (line - da) / (db - da), from one reciprocal
        // per edge instead of a division per crossing: two roundings instead of one, a few
        // ulps of the edge's own extent. The parameter only orders the crossings and places
        // the other coordinate, clamped into the edge's range; the coordinate on the line
        // crossed is the line itself.
        const double rx = ci != ib ? 1.0 / (db - da) : 0.0;
        const double ry = cj != jb ? 1.0 / (eb - ea) : 0.0;
        // The next line of each axis and its parameter, recomputed only when that line has
        // been crossed (a crossing of the other axis leaves them as they are).
        double lx = 0, ly = 0, tx = 2.0, ty = 2.0;
        bool new_x = true, new_y = true;
        for (;;) {
            if (new_x)
                tx = ci != ib ? (lx = line_x(next_x), std::clamp((lx - da) * rx, 0.0, 1.0)) : 2.0;
            if (new_y)
                ty = cj != jb ? (ly = line_y(next_y), std::clamp((ly - ea) * ry, 0.0, 1.0)) : 2.0;
            if (tx > 1.0 && ty > 1.0) {
                piece(ds, es, db, eb, ci, cj);
                return;
            }
            const double t = std::min(tx, ty);
            const double dn = tx <= ty ? lx : std::clamp(da + t * (db - da), dlo, dhi);
            const double en = ty <= tx ? ly : std::clamp(ea + t * (eb - ea), elo, ehi);
            piece(ds, es, dn, en, ci, cj);
            new_x = tx <= ty;
            new_y = ty <= tx;
            if (new_x) ci += dirx, next_x += dirx;
            if (new_y) cj += diry, next_y += diry;
            ds = dn;
            es = en;
        }
    }

    /// The signed integral (orientation of the edges), in unit-texture area units; alpha is
    /// the signed area where the raster has none.
    Rgba result() const {
        const double texel_area = 1.0 / (m_wd * m_hd);
        double v[4] = {0, 0, 0, 0};
        for (int c = 0; c < C; ++c) v[c] = m_sum[c] * texel_area;
        return m_sat.expand(v, m_area * texel_area);
    }

  private:
    /// A vertical edge's line integral of R is the integral of the rectangle between x_o
    /// and the edge, over the edge's rows: R(x, y) = integral of f from x_o to x, so
    /// integral of R dy from y0 to y1 = +-(integral of f over [x_o, x] x [y0, y1]). One O(1)
    /// table query instead of a texel-row crossing per row (clipping to tile borders and
    /// leaf squares makes such edges, up to a tile high). Worth it from a few rows on.
    static constexpr double VERTICAL_ROWS = 4.0;
    void vertical(double x, double y0, double y1, double de, double d) {
        const Rgba r = m_sat.integrate(UnitRect{m_uo, std::min(y0, y1), x, std::max(y0, y1)});
        double v[4];
        stored_channels(r, C, v);
        // Unit-texture area to the texel units of m_sum, with the edge's direction.
        const double scale = (y1 > y0 ? 1.0 : -1.0) * m_wd * m_hd;
        for (int c = 0; c < C; ++c) m_sum[c] += v[c] * scale;
        m_area += de * d;
    }

    /// texel_index and on_line with the axis's power-of-two test made once: for a power of
    /// two n, t * n (t in [0,1]) is exact, so truncation is the index and equality with the
    /// line is the exact test.
    static int index(double t, double nd, int n, bool pow2) {
        if (pow2) return std::min(int(t * nd), n - 1);
        return texel_index(t, nd, n);
    }
    static bool on_line(double t, double nd, int i, bool pow2) {
        return pow2 ? t * nd == double(i) : mul_sub(t, nd, double(i), false) == 0.0;
    }

    /// Position of texel column line i relative to x_o, in texels: i - x_o * W, one rounding.
    double line_x(int i) const { return -mul_sub(m_uo, m_wd, double(i), m_pow2_w); }
    double line_y(int j) const { return -mul_sub(m_vo, m_hd, double(j), m_pow2_h); }

    /// Row prefix sums S(i) = sum of texels [0, i) of row j (exact integers, one per
    /// channel, up to a constant per row); every quantity below is a difference of two of
    /// the same row, so the constant cancels (RasterSat::row_prefix).
    void prefix(int i, int j, std::int64_t* out) const { m_sat.row_prefix_c<C>(i, j, out); }
    static double diff(std::int64_t a, std::int64_t b) {
        return double(std::int64_t(std::uint64_t(a) - std::uint64_t(b)));  // wraps, no UB
    }

    /// R in cell (i, j) is m_a + m_f * (d - m_li): m_a the row integral from x_o to the cell's
    /// left line m_li; in the polygon's first column (i == i_o) R = f * d (m_a = 0, m_li = 0).
    /// Walking an edge moves one cell at a time, so the prefix sums of the previous cell's
    /// lines are reused when the row stays the same.
    void set_cell(int i, int j) {
        if (i == m_cell_i && j == m_cell_j) return;
        if (j != m_row) {
            prefix(m_io, j, m_s_io);
            prefix(m_io + 1, j, m_s_io1);
            for (int c = 0; c < C; ++c) m_f0[c] = diff(m_s_io1[c], m_s_io[c]) * m_unit;
            m_l1 = line_x(m_io + 1);
            m_row = j;
            m_cell_i = INT_MIN;
        }
        if (i <= m_io) {
            for (int c = 0; c < C; ++c) {
                m_a[c] = 0;
                m_f[c] = m_f0[c];
            }
            m_li = 0;
        } else {
            std::int64_t lo[4] = {0, 0, 0, 0},
                         hi[4] = {0, 0, 0, 0};  // (g++ 12 cannot tell every path writes C)
            if (m_cell_i != INT_MIN && i == m_cell_i + 1) {
                std::copy(m_s_hi, m_s_hi + C, lo);
                prefix(i + 1, j, hi);
            } else if (m_cell_i != INT_MIN && i + 1 == m_cell_i) {
                std::copy(m_s_lo, m_s_lo + C, hi);
                prefix(i, j, lo);
            } else {
                if (i == m_io + 1) std::copy(m_s_io1, m_s_io1 + C, lo);
                else prefix(i, j, lo);
                prefix(i + 1, j, hi);
            }
            m_li = line_x(i);
            for (int c = 0; c < C; ++c) {
                m_f[c] = diff(hi[c], lo[c]) * m_unit;
                m_a[c] = m_f0[c] * m_l1 + diff(lo[c], m_s_io1[c]) * m_unit;
            }
            std::copy(lo, lo + C, m_s_lo);
            std::copy(hi, hi + C, m_s_hi);
        }
        m_cell_i = i;
        m_cell_j = j;
        if (i <= m_io) m_cell_i = INT_MIN + 1;  // prefix pair not held: do not reuse
    }

    /// One straight piece inside cell (i, j): trapezoid rule, exact because R is linear.
    void piece(double d0, double e0, double d1, double e1, int i, int j) {
        const double de = e1 - e0;
        if (de == 0.0) return;
        set_cell(i, j);
        const double mid = 0.5 * ((d0 - m_li) + (d1 - m_li));
        for (int c = 0; c < C; ++c) m_sum[c] += de * (m_a[c] + m_f[c] * mid);
        m_area += de * 0.5 * (d0 + d1);
    }

    const RasterSat& m_sat;
    int m_w, m_h;
    double m_wd, m_hd, m_unit;
    double m_uo, m_vo;
    bool m_pow2_w, m_pow2_h;
    int m_io = 0;  // texel column of x_o
    double m_sum[4] = {0, 0, 0, 0};
    double m_area = 0;  // signed area in texels, the same boundary integral with f = 1
    int m_row = INT_MIN, m_cell_i = INT_MIN, m_cell_j = INT_MIN;
    double m_f0[4] = {0, 0, 0, 0}, m_l1 = 0;
    double m_a[4] = {0, 0, 0, 0}, m_f[4] = {0, 0, 0, 0}, m_li = 0;
    std::int64_t m_s_io[4] = {0, 0, 0, 0}, m_s_io1[4] = {0, 0, 0, 0};  // S(i_o), S(i_o + 1)
    std::int64_t m_s_lo[4] = {0, 0, 0, 0}, m_s_hi[4] = {0, 0, 0, 0};   // S(i), S(i + 1)
};

template <int C>
Rgba green_raster_c(const RasterSat& sat, const Vec2* v, int n, double uo, double vo) {
    GreenRaster<C> g(sat, uo, vo);
    for (int i = 0; i < n; ++i) g.edge(v[i], v[i + 1 < n ? i + 1 : 0]);
    return g.result();
}

/// The signed integral over the polygon v[0..n) (inside [0,1]^2; repeated vertices are
/// harmless: a zero-length edge adds nothing).
}  // namespace

Rgba green_raster(const RasterSat& sat, const Vec2* v, int n) {
    double uo = v[0].x, vo = v[0].y;
    for (int i = 1; i < n; ++i) {
        uo = std::min(uo, v[i].x);
        vo = std::min(vo, v[i].y);
    }
    uo = std::clamp(uo, 0.0, 1.0);
    vo = std::clamp(vo, 0.0, 1.0);
    switch (sat.channels()) {
        case 1: return green_raster_c<1>(sat, v, n, uo, vo);
        case 2: return green_raster_c<2>(sat, v, n, uo, vo);
        case 3: return green_raster_c<3>(sat, v, n, uo, vo);
        default: return green_raster_c<4>(sat, v, n, uo, vo);
    }
}

/// The integral over a polygon (tile-local coordinates) of the edge column `edge` of the
/// raster extended along x (x_squeezed; else the edge row extended along y): f depends on
/// the other axis t only, so by Green's theorem the integral is the closed line integral of
/// (s - s_o) f(t) dt, s the squeezed axis; each edge is split at texel lines of t, and per
/// piece the trapezoid rule is exact. s is taken relative to the polygon's smallest s and t
/// lines are placed relative to its smallest t (fma), so a small piece keeps its relative
/// precision. Alpha, where the raster has none, is the area.
Rgba band_integral(const RasterSat& sat, const Vec2* v, int n, bool x_squeezed, int edge) {
    const int nt = x_squeezed ? sat.height() : sat.width();
    const double ntd = double(nt);
    const int C = sat.channels();
    auto s_of = [&](const Vec2& p) { return x_squeezed ? p.x : p.y; };
    auto t_of = [&](const Vec2& p) { return x_squeezed ? p.y : p.x; };
    double so = s_of(v[0]), to = t_of(v[0]);
    for (int i = 1; i < n; ++i) so = std::min(so, s_of(v[i])), to = std::min(to, t_of(v[i]));
    double sum[4] = {0, 0, 0, 0}, area = 0;
    int row = INT_MIN;
    double f[4] = {0, 0, 0, 0};
    auto piece = [&](double s0, double e0, double s1, double e1, int j) {
        const double de = e1 - e0;
        if (de == 0.0) return;
        if (j != row) {
            for (int c = 0; c < C; ++c) {
                const std::int64_t q = x_squeezed ? sat.block_sum(edge, j, edge + 1, j + 1, c)
                                                  : sat.block_sum(j, edge, j + 1, edge + 1, c);
                f[c] = double(q) * sat.unit();
            }
            row = j;
        }
        const double mid = 0.5 * (s0 + s1);
        for (int c = 0; c < C; ++c) sum[c] += de * mid * f[c];
        area += de * mid;
    };
    for (int k = 0; k < n; ++k) {
        const Vec2& a = v[k];
        const Vec2& b = v[(k + 1) % n];
        const double ta = t_of(a), tb = t_of(b);
        if (ta == tb) continue;
        const double sa = s_of(a) - so, sb = s_of(b) - so;
        const double ea = (ta - to) * ntd, eb = (tb - to) * ntd;
        const int dir = tb > ta ? 1 : -1;
        int ja = texel_index(ta, ntd, nt), jb = texel_index(tb, ntd, nt);
        if (dir < 0 && on_line(ta, ntd, ja)) --ja;
        if (dir > 0 && on_line(tb, ntd, jb)) --jb;
        ja = std::clamp(ja, 0, nt - 1), jb = std::clamp(jb, 0, nt - 1);
        if ((dir > 0 && jb < ja) || (dir < 0 && jb > ja)) jb = ja;
        double s0 = sa, e0 = ea;
        for (int j = ja; j != jb; j += dir) {
            const double line = -mul_sub(to, ntd, double(dir > 0 ? j + 1 : j), power_of_two(nt));
            const double tau = std::clamp((line - ea) / (eb - ea), 0.0, 1.0);
            const double s1 = std::clamp(sa + tau * (sb - sa), std::min(sa, sb), std::max(sa, sb));
            piece(s0, e0, s1, line, j);
            s0 = s1;
            e0 = line;
        }
        piece(s0, e0, sb, eb, jb);
    }
    // Units: s in unit-texture lengths, e in texels of t (1/nt each).
    double out[4] = {0, 0, 0, 0};
    // Sum and area have the orientation's sign (in the (s, t) frame): the region's integral
    // is positive.
    const double sign = area < 0 ? -1.0 : 1.0;
    for (int c = 0; c < C; ++c) out[c] = sign * sum[c] / ntd;
    return sat.expand(out, std::fabs(area) / ntd);
}

}  // namespace areal::detail
