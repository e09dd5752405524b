// Exact polygon integrals: Content::integrate_polygon (inside the unit texture) and the
// plane-level integral through the wrap (quad_exact.hpp). The article integrates only over
// axis-aligned fragments; this exact mode is ours, the reference the cover is judged by.
#include "quad_exact.hpp"

#include "content.hpp"
#include "raster_sat.hpp"
#include "wrap_axis.hpp"  // floor_exact, ceil_exact, odd_integer

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace areal::detail {

namespace {

// ---------------------------------------------------------------------------------------
// Small polygons and Sutherland-Hodgman clipping against axis-parallel lines.

struct Poly {
    Vec2 v[POLYGON_CAPACITY];
    int n = 0;
};

void push(Poly* p, const Vec2& q) {
    if (p->n > 0 && p->v[p->n - 1].x == q.x && p->v[p->n - 1].y == q.y) return;
    // The capacity is far above what a quad clipped by axis-parallel lines can reach (see
    // quad_exact.hpp); the test only keeps a logic slip from writing past the buffer.
    if (p->n < POLYGON_CAPACITY) p->v[p->n++] = q;
}

void close_poly(Poly* p) {
    while (p->n > 1 && p->v[p->n - 1].x == p->v[0].x && p->v[p->n - 1].y == p->v[0].y) --p->n;
}

/// The point where p-q crosses the line coordinate == value (x when !y_axis). Computed from
/// the endpoint with the smaller coordinate, so the two polygons on either side of a tile or
/// node border get the same point for the same side. The cut coordinate is set exactly.
Vec2 cut(Vec2 p, Vec2 q, bool y_axis, double value) {
    auto a = [&](const Vec2& w) { return y_axis ? w.y : w.x; };
    auto b = [&](const Vec2& w) { return y_axis ? w.x : w.y; };
    if (a(q) < a(p) || (a(q) == a(p) && b(q) < b(p))) std::swap(p, q);
    const double t = (value - a(p)) / (a(q) - a(p));
    double other = b(p) + t * (b(q) - b(p));
    other = std::clamp(other, std::min(b(p), b(q)), std::max(b(p), b(q)));
    return y_axis ? Vec2{other, value} : Vec2{value, other};
}

/// Keeps the part of `in` with coordinate >= value (keep_above) or <= value. Points on the
/// line are kept. The result of clipping a simple polygon may contain zero-width bridges
/// along the line; every integral below is a boundary integral, for which they cancel.
void clip(const Poly& in, Poly* out, bool y_axis, double value, bool keep_above) {
    out->n = 0;
    auto inside = [&](const Vec2& w) {
        const double c = y_axis ? w.y : w.x;
        return keep_above ? c >= value : c <= value;
    };
    for (int i = 0; i < in.n; ++i) {
        const Vec2& p = in.v[i];
        const Vec2& q = in.v[(i + 1) % in.n];
        const bool pin = inside(p), qin = inside(q);
        if (pin) push(out, p);
        if (pin != qin) push(out, cut(p, q, y_axis, value));
    }
    close_poly(out);
}

/// Clip to lo <= coordinate <= hi.
void clip_band(const Poly& in, Poly* out, bool y_axis, double lo, double hi) {
    Poly tmp;
    clip(in, &tmp, y_axis, lo, true);
    clip(tmp, out, y_axis, hi, false);
}

/// Signed shoelace area, relative to the first vertex (precision for small, far polygons).
double signed_area(const Vec2* v, int n) {
    if (n < 3) return 0;
    double s = 0;
    for (int i = 1; i + 1 < n; ++i)
        s += (v[i].x - v[0].x) * (v[i + 1].y - v[0].y) - (v[i + 1].x - v[0].x) * (v[i].y - v[0].y);
    return 0.5 * s;
}

/// Even-odd point test (the point is never on the boundary where it is used: it is the
/// centre of a tile that no side passes through).
bool inside_polygon(const Vec2* v, int n, double x, double y) {
    bool in = false;
    for (int i = 0, j = n - 1; i < n; j = i++) {
        const Vec2& a = v[i];
        const Vec2& b = v[j];
        if ((a.y > y) != (b.y > y)) {
            const double xc = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (x < xc) in = !in;
        }
    }
    return in;
}

void add_scaled(Rgba* sum, const Rgba& c, double s) {
    sum->r += c.r * s;
    sum->g += c.g * s;
    sum->b += c.b * s;
    sum->a += c.a * s;
}

Rgba scaled(const Rgba& c, double s) { return {c.r * s, c.g * s, c.b * s, c.a * s}; }

// ---------------------------------------------------------------------------------------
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
        for (;;) {
            double tx = 2.0, ty = 2.0;
            if (ci != ib) tx = std::clamp((line_x(next_x) - da) * rx, 0.0, 1.0);
            if (cj != jb) ty = std::clamp((line_y(next_y) - ea) * ry, 0.0, 1.0);
            if (tx > 1.0 && ty > 1.0) {
                piece(ds, es, db, eb, ci, cj);
                return;
            }
            const double t = std::min(tx, ty);
            const double dn = tx <= ty ? line_x(next_x) : std::clamp(da + t * (db - da), dlo, dhi);
            const double en = ty <= tx ? line_y(next_y) : std::clamp(ea + t * (eb - ea), elo, ehi);
            piece(ds, es, dn, en, ci, cj);
            if (tx <= ty) ci += dirx, next_x += dirx;
            if (ty <= tx) cj += diry, next_y += diry;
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
    void prefix(int i, int j, std::int64_t* out) const { m_sat.row_prefix(i, j, out); }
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
            std::int64_t lo[4], hi[4];
            if (m_cell_i != INT_MIN && i == m_cell_i + 1) {
                std::copy(m_s_hi, m_s_hi + 4, lo);
                prefix(i + 1, j, hi);
            } else if (m_cell_i != INT_MIN && i + 1 == m_cell_i) {
                std::copy(m_s_lo, m_s_lo + 4, hi);
                prefix(i, j, lo);
            } else {
                if (i == m_io + 1) std::copy(m_s_io1, m_s_io1 + 4, lo);
                else prefix(i, j, lo);
                prefix(i + 1, j, hi);
            }
            m_li = line_x(i);
            for (int c = 0; c < C; ++c) {
                m_f[c] = diff(hi[c], lo[c]) * m_unit;
                m_a[c] = m_f0[c] * m_l1 + diff(lo[c], m_s_io1[c]) * m_unit;
            }
            std::copy(lo, lo + 4, m_s_lo);
            std::copy(hi, hi + 4, m_s_hi);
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

Rgba green_raster(const RasterSat& sat, const Poly& p) { return green_raster(sat, p.v, p.n); }

/// Every edge of p lies on the boundary of the square: p is the whole square (or nothing).
bool fills_square(const Poly& p, double x0, double y0, double x1, double y1) {
    for (int i = 0; i < p.n; ++i) {
        const Vec2& a = p.v[i];
        const Vec2& b = p.v[(i + 1) % p.n];
        const bool vertical = a.x == b.x && (a.x == x0 || a.x == x1);
        const bool horizontal = a.y == b.y && (a.y == y0 || a.y == y1);
        if (!vertical && !horizontal) return false;
    }
    return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// The tree walk for polygons (ours, as for rectangles in content.cpp): a payload leaf
// integrates the part of the polygon in its square with its own content (raster: Green's
// theorem above, O(texel crossings)); a uniform leaf gives mean * area; an internal node
// that the polygon fills gives mean * area without descending; otherwise the polygon is
// clipped to each child square. Raster files are one payload leaf (SPEC.md 3.2), so for them
// this is a single Green integral; tree content (vector art) goes through the same walk.

namespace {

struct PolygonWalk {
    const format::Node* nodes;
    std::uint32_t node_count;
    const RasterSat* raster;
    std::uint64_t visited = 0;

    /// Signed integral over p (inside the node's square).
    Rgba walk(std::uint32_t index, int level, double x0, double y0, double side, const Poly& p) {
        ++visited;
        if (index >= node_count) return {};
        const format::Node& node = nodes[index];
        const double area = signed_area(p.v, p.n);
        if (node.first_child == 0) {
            if (format::payload_kind(node.payload) == format::PayloadKind::raster &&
                raster->valid())
                return green_raster(*raster, p);
            // Uniform leaf (a vector payload cannot reach here: a v1.0 reader rejects it).
            return scaled(node_mean(node), area);
        }
        if (fills_square(p, x0, y0, x0 + side, y0 + side)) return scaled(node_mean(node), area);
        if (level >= int(format::MAX_TREE_DEPTH) || node.first_child + 3 >= node_count)
            return scaled(node_mean(node), area);  // the reader rules this out; stay finite
        Rgba sum;
        const double half = side * 0.5;
        for (std::uint32_t c = 0; c < 4; ++c) {
            const double cx = x0 + ((c & 1u) ? half : 0.0);
            const double cy = y0 + ((c & 2u) ? half : 0.0);
            Poly a, b;
            clip_band(p, &a, false, cx, cx + half);
            if (a.n < 3) continue;
            clip_band(a, &b, true, cy, cy + half);
            if (b.n < 3) continue;
            add_scaled(&sum, walk(node.first_child + c, level + 1, cx, cy, half, b), 1.0);
        }
        return sum;
    }
};

}  // namespace

Rgba Content::integrate_polygon(const Vec2* points, std::size_t count,
                                std::uint64_t* nodes_visited) const {
    if (m_nodes == nullptr || m_node_count == 0 || points == nullptr || count < 3) return {};
    PolygonWalk w{m_nodes, m_node_count, &m_raster};
    Rgba sum;
    double area = 0;
    if (count <= std::size_t(POLYGON_CAPACITY)) {
        Poly p;
        for (std::size_t i = 0; i < count; ++i) push(&p, points[i]);
        close_poly(&p);
        if (p.n >= 3) {
            sum = w.walk(0, 0, 0.0, 0.0, 1.0, p);
            area = signed_area(p.v, p.n);
        }
    } else {
        // Longer polygons: a fan of triangles from the first vertex; signed integrals add.
        for (std::size_t i = 1; i + 1 < count; ++i) {
            Poly t;
            push(&t, points[0]);
            push(&t, points[i]);
            push(&t, points[i + 1]);
            close_poly(&t);
            if (t.n < 3) continue;
            add_scaled(&sum, w.walk(0, 0, 0.0, 0.0, 1.0, t), 1.0);
            area += signed_area(t.v, t.n);
        }
    }
    if (nodes_visited != nullptr) *nodes_visited += w.visited;
    // The result is for the enclosed region: undo a clockwise orientation.
    return area < 0 ? scaled(sum, -1.0) : sum;
}

// ---------------------------------------------------------------------------------------
// The plane: tiles, runs of whole tiles, and the wrap (quad_exact.hpp, steps 1-2).

namespace {

bool odd_tile(double t) { return odd_integer(t); }

/// One axis of one tile mapped into the unit texture.
struct AxisMap {
    bool outside = false;  ///< Wrap::border outside [0,1]
    bool reflect = false;  ///< Wrap::mirror, odd tile
    double scale = 1;      ///< Wrap::clamp outside [0,1]: the edge band's width
    double offset = 0;     ///< ... and where the band starts
    double tile = 0;

    /// The coordinate of plane coordinate x inside this tile, in [0,1]. Exact (Sterbenz) for
    /// every tile the periodic and mirror wraps meet (reduced coordinates are >= 0; (t+1) - x
    /// in an odd tile t has x and t + 1 within a factor of 2), and for tile 0. Only x - t in
    /// tile -1 rounds; that is clamp's outside band (squeezed_piece keeps plane coordinates)
    /// or border's (whose area is taken from plane coordinates).
    double local(double x) const {
        const double u = reflect ? (tile + 1.0) - x : x - tile;
        return std::clamp(u, 0.0, 1.0);
    }
    bool squeezed() const { return scale != 1.0; }
    double lo() const { return offset; }
    double hi() const { return scale == 1.0 ? 1.0 : offset + scale; }
};

AxisMap axis_map(double tile, Wrap wrap, double edge_width) {
    AxisMap m;
    m.tile = tile;
    switch (wrap) {
        case Wrap::periodic: break;
        case Wrap::mirror: m.reflect = odd_tile(tile); break;
        case Wrap::clamp: {
            // Outside [0,1] the edge band (one texel: one colour across its width) extends
            // to infinity; a tile there is the band stretched by 1 / width.
            const double w = std::clamp(edge_width, 0.0, 1.0);
            if (tile != 0.0 && w > 0.0) {
                m.scale = w;
                m.offset = tile < 0.0 ? 0.0 : 1.0 - w;
            }
            break;
        }
        case Wrap::border: m.outside = tile != 0.0; break;
    }
    return m;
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

class PlaneIntegrator {
  public:
    PlaneIntegrator(const Content& content, const SampleOptions& options)
        : m_content(content), m_options(options) {}

    void polygon(const Poly& p) {
        double xmin = p.v[0].x, xmax = p.v[0].x, ymin = p.v[0].y, ymax = p.v[0].y;
        for (int i = 1; i < p.n; ++i) {
            xmin = std::min(xmin, p.v[i].x);
            xmax = std::max(xmax, p.v[i].x);
            ymin = std::min(ymin, p.v[i].y);
            ymax = std::max(ymax, p.v[i].y);
        }
        const double r0 = floor_exact(ymin), r1 = std::max(r0, ceil_exact(ymax) - 1.0);
        for (double j = r0; j <= r1; j += 1.0) {
            Poly q;
            if (r0 == r1) q = p;
            else clip_band(p, &q, true, j, j + 1.0);
            if (q.n < 3) continue;
            row(p, q, j);
        }
    }

    Rgba sum() const { return m_sum; }
    std::uint64_t pieces() const { return m_pieces; }
    std::uint64_t visited() const { return m_visited; }

  private:
    struct Interval {
        double c0, c1;
    };

    /// Tile row j: q is the polygon p clipped to j <= y <= j + 1.
    void row(const Poly& p, const Poly& q, double j) {
        // The columns q spans.
        double qx0 = q.v[0].x, qx1 = q.v[0].x;
        for (int i = 1; i < q.n; ++i) {
            qx0 = std::min(qx0, q.v[i].x);
            qx1 = std::max(qx1, q.v[i].x);
        }
        const double col0 = floor_exact(qx0), col1 = std::max(col0, ceil_exact(qx1) - 1.0);

        // Boundary tiles: the columns whose interior a side of p enters inside this row. A
        // side on the row's own border lines, or one that only touches them, enters none; a
        // vertical side exactly on a tile border enters neither neighbour but separates them,
        // so it splits the runs of whole tiles ("splitters").
        Interval iv[8];
        double split[8];
        int n = 0, ns = 0;
        for (int e = 0; e < p.n; ++e) {
            const Vec2& a = p.v[e];
            const Vec2& b = p.v[(e + 1) % p.n];
            const double ylo = std::min(a.y, b.y), yhi = std::max(a.y, b.y);
            double xa = a.x, xb = b.x;
            if (a.y == b.y) {
                if (!(a.y > j && a.y < j + 1.0)) continue;
            } else {
                if (!(yhi > j && ylo < j + 1.0)) continue;
                xa = x_at(a, b, std::max(ylo, j));
                xb = x_at(a, b, std::min(yhi, j + 1.0));
            }
            const double lo = std::min(xa, xb), hi = std::max(xa, xb);
            const double c0 = floor_exact(lo), c1 = ceil_exact(hi) - 1.0;
            if (c1 < c0) {
                if (ns < 8) split[ns++] = lo;  // lo == hi, an integer: a tile border
                continue;
            }
            if (n < 8) iv[n++] = {c0, c1};
        }
        // At most 8 of each: insertion sorts.
        for (int i = 1; i < n; ++i)
            for (int k = i; k > 0 && iv[k].c0 < iv[k - 1].c0; --k) std::swap(iv[k], iv[k - 1]);
        for (int i = 1; i < ns; ++i)
            for (int k = i; k > 0 && split[k] < split[k - 1]; --k)
                std::swap(split[k], split[k - 1]);
        int m = 0;
        for (int i = 1; i < n; ++i) {
            if (iv[i].c0 <= iv[m].c1 + 1.0) iv[m].c1 = std::max(iv[m].c1, iv[i].c1);
            else iv[++m] = iv[i];
        }
        if (n > 0) n = m + 1;

        const AxisMap my = axis_map(j, m_options.wrap_v, m_content.edge_width_v());
        // Columns col0..col1 in order: boundary intervals, and the gaps between them.
        double c = col0;
        for (int k = 0; k <= n && c <= col1; ++k) {
            const double gap_end = k < n ? std::min(iv[k].c0 - 1.0, col1) : col1;
            if (c <= gap_end) gap(p, c, gap_end, j, split, ns, my);
            if (k == n) break;
            // Boundary tiles: clip and integrate each (q itself when it is one column).
            const double b0 = std::max(iv[k].c0, col0), b1 = std::min(iv[k].c1, col1);
            for (double t = b0; t <= b1; t += 1.0) {
                Poly piece_poly;
                if (col0 == col1) piece_poly = q;
                else clip_band(q, &piece_poly, false, t, t + 1.0);
                if (piece_poly.n >= 3)
                    piece(piece_poly, axis_map(t, m_options.wrap_u, m_content.edge_width_u()), my);
            }
            c = std::max(c, b1 + 1.0);
        }
    }

    /// Tiles [a, b] of row j that no side enters: each run between splitters is wholly
    /// inside or wholly outside p, decided by one point test at a tile centre (never on a
    /// side: no side passes through the tile), and integrated whole.
    void gap(const Poly& p, double a, double b, double j, const double* split, int ns,
             const AxisMap& my) {
        double start = a;
        for (int s = 0; s <= ns; ++s) {
            double end = b;
            if (s < ns) {
                if (!(split[s] > start && split[s] <= b)) continue;
                end = split[s] - 1.0;
            }
            if (start <= end && inside_polygon(p.v, p.n, start + 0.5, j + 0.5)) run(start, end, my);
            if (s < ns) start = split[s];
        }
    }

    static double x_at(const Vec2& a, const Vec2& b, double y) {
        if (y == a.y) return a.x;
        if (y == b.y) return b.x;
        const double x = a.x + (y - a.y) * ((b.x - a.x) / (b.y - a.y));
        return std::clamp(x, std::min(a.x, b.x), std::max(a.x, b.x));
    }

    /// One boundary-tile piece (plane coordinates), mapped into the unit texture.
    void piece(const Poly& t, const AxisMap& mx, const AxisMap& my) {
        ++m_pieces;
        if (mx.outside || my.outside) {
            // Wrap::border: the border colour over the piece's area (the shoelace works on
            // differences of the plane coordinates, which keep a small piece's precision).
            add_scaled(&m_sum, m_options.border, std::fabs(signed_area(t.v, t.n)));
            return;
        }
        Vec2 mapped[POLYGON_CAPACITY];
        for (int i = 0; i < t.n; ++i) mapped[i] = {mx.local(t.v[i].x), my.local(t.v[i].y)};
        if (mx.squeezed() || my.squeezed()) {
            // Along a squeezed axis only differences matter: keep the plane coordinate (x + 1
            // in tile -1 would round; differences of nearby plane coordinates do not).
            for (int i = 0; i < t.n; ++i) {
                if (mx.squeezed()) mapped[i].x = t.v[i].x;
                if (my.squeezed()) mapped[i].y = t.v[i].y;
            }
            squeezed_piece(mapped, t.n, mx, my);
            return;
        }
        add_scaled(&m_sum, m_content.integrate_polygon(mapped, std::size_t(t.n), &m_visited), 1.0);
    }

    /// Wrap::clamp outside [0,1] on one axis or both (mapped: tile-local coordinates, plane
    /// coordinates along the squeezed axes). The
    /// texture there is the edge band extended: constant along the squeezed axis. Squeezing
    /// the piece into the band and integrating it there would put a small piece at
    /// coordinates near 1 - band (for the right or bottom band), where the ulp is large
    /// against the piece: instead the raster case integrates the band's profile directly.
    void squeezed_piece(const Vec2* mapped, int n, const AxisMap& mx, const AxisMap& my) {
        const RasterSat& sat = m_content.raster();
        const double area = std::fabs(signed_area(mapped, n));
        const bool sx = mx.squeezed(), sy = my.squeezed();
        if (sat.valid()) {
            const int ei = mx.offset > 0 ? sat.width() - 1 : 0;   // edge column (if sx)
            const int ej = my.offset > 0 ? sat.height() - 1 : 0;  // edge row (if sy)
            if (sx && sy) {
                add_scaled(&m_sum, sat.texel(ei, ej), area);  // a corner: one texel's colour
            } else {
                add_scaled(&m_sum, band_integral(sat, mapped, n, sx, sx ? ei : ej), 1.0);
            }
            ++m_visited;
            return;
        }
        const format::Node* nodes = m_content.nodes();
        if (nodes != nullptr && nodes[0].first_child == 0) {
            add_scaled(&m_sum, node_mean(nodes[0]), area);  // one uniform leaf
            ++m_visited;
            return;
        }
        // Tree content: squeeze the piece's own offsets (from its smallest coordinate, not the
        // tile's) into the band and integrate it there (approximate for a tiny piece in the
        // right or bottom band: see above; raster and uniform content are exact).
        Vec2 band[POLYGON_CAPACITY];
        double lo_x = 1, lo_y = 1;
        for (int i = 0; i < n; ++i)
            lo_x = std::min(lo_x, mapped[i].x), lo_y = std::min(lo_y, mapped[i].y);
        for (int i = 0; i < n; ++i) {
            band[i] = mapped[i];
            if (sx) band[i].x = std::min(mx.offset + (mapped[i].x - lo_x) * mx.scale, 1.0);
            if (sy) band[i].y = std::min(my.offset + (mapped[i].y - lo_y) * my.scale, 1.0);
        }
        const Rgba c = m_content.integrate_polygon(band, std::size_t(n), &m_visited);
        add_scaled(&m_sum, c, 1.0 / (mx.scale * my.scale));  // the band is `scale` narrower
    }

    /// Whole tiles [a, b] of the current row.
    void run(double a, double b, const AxisMap& my) {
        const Wrap wu = m_options.wrap_u;
        if (wu == Wrap::periodic || wu == Wrap::mirror) {
            // Every whole tile is the whole unit texture (reflected or not): one product.
            whole_tiles(axis_map(a, wu, m_content.edge_width_u()), my, b - a + 1.0);
            return;
        }
        // Clamp and border differ left of, on and right of tile 0.
        const double parts[3][2] = {
            {a, std::min(b, -1.0)}, {std::max(a, 0.0), std::min(b, 0.0)}, {std::max(a, 1.0), b}};
        for (const auto& part : parts)
            if (part[0] <= part[1])
                whole_tiles(axis_map(part[0], wu, m_content.edge_width_u()), my,
                            part[1] - part[0] + 1.0);
    }

    void whole_tiles(const AxisMap& mx, const AxisMap& my, double count) {
        ++m_pieces;
        if (mx.outside || my.outside) {
            add_scaled(&m_sum, m_options.border, count);
            return;
        }
        Rgba tile;
        if (mx.scale == 1.0 && my.scale == 1.0) {
            tile = m_content.total();
        } else {
            tile =
                m_content.integrate_rect(UnitRect{mx.lo(), my.lo(), mx.hi(), my.hi()}, &m_visited);
            tile = scaled(tile, 1.0 / (mx.scale * my.scale));
        }
        add_scaled(&m_sum, tile, count);
    }

    const Content& m_content;
    const SampleOptions& m_options;
    Rgba m_sum{};
    std::uint64_t m_pieces = 0;
    std::uint64_t m_visited = 0;
};

}  // namespace

double exact_work_estimate(const Content& content, const Vec2* points, int count) {
    // Texels per tile side (the content's finest band), texel-line crossings of the sides,
    // and of the tile borders that clipping adds along each boundary tile.
    const double w = 1.0 / std::max(content.edge_width_u(), 1e-300);
    const double h = 1.0 / std::max(content.edge_width_v(), 1e-300);
    double ymin = points[0].y, ymax = points[0].y, work = 0;
    for (int i = 0; i < count; ++i) {
        const Vec2& a = points[i];
        const Vec2& b = points[(i + 1) % count];
        const double dx = std::fabs(b.x - a.x), dy = std::fabs(b.y - a.y);
        work += dx * w + dy * h + (dx + dy + 2.0) * (w + h + 1.0);
        ymin = std::min(ymin, a.y);
        ymax = std::max(ymax, a.y);
    }
    work += ymax - ymin + 1.0;
    // The tile walk steps by whole tiles in double: past 2^52 a step of 1 is lost (j + 1 == j)
    // and it would never end. Periodic and mirror quads arrive reduced near the origin; clamp
    // and border ones keep their coordinates, so such a quad is refused here (integrate_quad
    // then takes the cover, whose level is capped by the coordinates' magnitude).
    constexpr double MAX_WALKABLE = 4503599627370496.0;  // 2^52
    for (int i = 0; i < count; ++i)
        if (!(std::fabs(points[i].x) < MAX_WALKABLE && std::fabs(points[i].y) < MAX_WALKABLE))
            return HUGE_VAL;
    return std::isnan(work) ? HUGE_VAL : work;
}

Rgba integrate_plane_polygon(const Content& content, const Vec2* points, int count,
                             const SampleOptions& options, WalkCounters* counters) {
    if (points == nullptr || count < 3 || count > POLYGON_CAPACITY) return {};
    if (content.raster_root()) {
        // Inside tile 0 (reduced coordinates), which every wrap mode maps to itself: the one
        // piece is the polygon and the one node its raster payload, so Green's theorem
        // applies to it directly (what the tiling below comes to for such a polygon).
        double xmin = points[0].x, xmax = points[0].x, ymin = points[0].y, ymax = points[0].y;
        for (int i = 1; i < count; ++i) {
            xmin = std::min(xmin, points[i].x), xmax = std::max(xmax, points[i].x);
            ymin = std::min(ymin, points[i].y), ymax = std::max(ymax, points[i].y);
        }
        if (xmin >= 0.0 && xmax <= 1.0 && ymin >= 0.0 && ymax <= 1.0) {
            if (counters != nullptr) {
                counters->child_fragments += 1;
                counters->nodes_visited += 1;
            }
            const Rgba sum = green_raster(content.raster(), points, count);
            return signed_area(points, count) < 0 ? scaled(sum, -1.0) : sum;
        }
    }
    Poly p;
    for (int i = 0; i < count; ++i) push(&p, points[i]);
    close_poly(&p);
    if (p.n < 3) return {};
    PlaneIntegrator integrator(content, options);
    integrator.polygon(p);
    if (counters != nullptr) {
        counters->child_fragments += integrator.pieces();
        counters->nodes_visited += integrator.visited();
    }
    return integrator.sum();
}

}  // namespace areal::detail
