// The exact integral of a polygon of the texture plane through the wrap (plane_polygon.hpp):
// the plane cut into unit tiles, runs of whole tiles counted once, each boundary-tile piece
// mapped into the unit texture by the wrap mode and handed to the content's walk.
#include "plane_polygon.hpp"

#include "polygon_clip.hpp"
#include "raster_green.hpp"  // band_integral: clamp's raster edge profile
#include "rgba_math.hpp"
#include "wrap_axis.hpp"  // floor_exact, ceil_exact, odd_integer

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace areal::detail {

namespace {

class PlaneIntegrator {
  public:
    PlaneIntegrator(const Content& content, const SampleOptions& options,
                    const WalkOptions& walk_options)
        : m_content(content), m_options(options), m_walk_options(walk_options) {}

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
    const WalkTally& tally() const { return m_tally; }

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
        // A side enters one run of columns per row (it is straight) and at most one splitter:
        // at most POLYGON_CAPACITY of each.
        Interval iv[POLYGON_CAPACITY];
        double split[POLYGON_CAPACITY];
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
                if (ns < POLYGON_CAPACITY) split[ns++] = lo;  // lo == hi, an integer: a tile border
                continue;
            }
            if (n < POLYGON_CAPACITY) iv[n++] = {c0, c1};
        }
        // Few of each: insertion sorts.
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
        add(&m_sum,
            m_content.integrate_polygon(mapped, std::size_t(t.n), m_walk_options, &m_tally));
    }

    /// Wrap::clamp outside [0,1] on one axis or both (mapped: tile-local coordinates, plane
    /// coordinates along the squeezed axes): the texture there is the edge band extended,
    /// constant along the squeezed axis.
    void squeezed_piece(const Vec2* mapped, int n, const AxisMap& mx, const AxisMap& my) {
        const double area = std::fabs(signed_area(mapped, n));
        const bool sx = mx.squeezed(), sy = my.squeezed();
        if (sx && sy) {
            // A corner of the plane: the colour of the texture's corner point.
            add_scaled(&m_sum,
                       m_content.point(mx.offset > 0 ? 1.0 : 0.0, my.offset > 0 ? 1.0 : 0.0), area);
            ++m_tally.visited;
            return;
        }
        if (m_content.raster_root()) {
            // The raster payload's edge column (row) profile, integrated by Green's theorem
            // directly: squeezing a small piece into the band near 1 - band would cost it
            // precision (the ulp there is large against the piece).
            const RasterSat& sat = m_content.raster();
            const int edge =
                sx ? (mx.offset > 0 ? sat.width() - 1 : 0) : (my.offset > 0 ? sat.height() - 1 : 0);
            add(&m_sum, band_integral(sat, mapped, n, sx, edge));
            ++m_tally.visited;
            return;
        }
        if (!m_content.band_clamp()) {
            // Colour varying across the band (vector leaves): the edge's profile itself, over
            // the piece (mapped has EdgeBandRegion's coordinates).
            const int side = sx ? (mx.offset > 0 ? 1 : 0) : (my.offset > 0 ? 3 : 2);
            add(&m_sum, m_content.edge_polygon(side, mapped, n, m_walk_options, &m_tally));
            return;
        }
        // Tree content: squeeze the piece into the band from its own smallest coordinate
        // along the squeezed axis (a piece lies in one tile, so its extent there is <= 1 and
        // the squeezed piece <= the band), integrate it there and scale back.
        Vec2 band[POLYGON_CAPACITY];
        double lo_x = mapped[0].x, lo_y = mapped[0].y;
        for (int i = 1; i < n; ++i)
            lo_x = std::min(lo_x, mapped[i].x), lo_y = std::min(lo_y, mapped[i].y);
        for (int i = 0; i < n; ++i) {
            band[i] = mapped[i];
            if (sx) band[i].x = std::min(mx.offset + (mapped[i].x - lo_x) * mx.scale, 1.0);
            if (sy) band[i].y = std::min(my.offset + (mapped[i].y - lo_y) * my.scale, 1.0);
        }
        WalkTally tally;
        const Rgba c = m_content.integrate_polygon(band, std::size_t(n), m_walk_options, &tally);
        add_scaled(&m_sum, c, 1.0 / (mx.scale * my.scale));  // the band is `scale` narrower
        merge(tally, 1.0 / (mx.scale * my.scale));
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
        WalkTally tally;  // one tile's; the run stands for `count` of them
        if (mx.scale == 1.0 && my.scale == 1.0) {
            tile = m_content.total();
        } else if (!m_content.band_clamp()) {
            // Content varying across the band: the corner's colour, or the edge's profile
            // over the whole side, per tile (of area 1).
            if (mx.squeezed() && my.squeezed()) {
                tile = m_content.point(mx.offset > 0 ? 1.0 : 0.0, my.offset > 0 ? 1.0 : 0.0);
                ++tally.visited;
            } else if (mx.squeezed()) {
                tile = m_content.edge_rect(mx.offset > 0 ? 1 : 0, 0.0, 1.0, m_walk_options, &tally);
            } else {
                tile = m_content.edge_rect(my.offset > 0 ? 3 : 2, 0.0, 1.0, m_walk_options, &tally);
            }
            merge(tally, count);
        } else {
            tile = m_content.integrate_rect(UnitRect{mx.lo(), my.lo(), mx.hi(), my.hi()},
                                            m_walk_options, &tally);
            tile = scaled(tile, 1.0 / (mx.scale * my.scale));
            merge(tally, count / (mx.scale * my.scale));
        }
        add_scaled(&m_sum, tile, count);
    }

    /// Adds a piece's tally, its error area standing for `copies` of it in the plane.
    void merge(const WalkTally& t, double copies) {
        m_tally.visited += t.visited;
        m_tally.approx_area += t.approx_area * copies;
        m_tally.overflow = m_tally.overflow || t.overflow;
    }

    const Content& m_content;
    const SampleOptions& m_options;
    const WalkOptions& m_walk_options;
    Rgba m_sum{};
    std::uint64_t m_pieces = 0;
    WalkTally m_tally;
};

}  // namespace

double exact_work_estimate(const Content& content, const Vec2* points, int count) {
    // Work per texture width of boundary (the payloads': texel lines for raster) along each
    // axis, the crossings of the sides, and of the tile borders that clipping adds along
    // each boundary tile.
    const double w = content.work_per_length_u(), h = content.work_per_length_v();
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
                             const SampleOptions& options, const WalkOptions& walk_options,
                             WalkCounters* counters) {
    if (points == nullptr || count < 3) return {};
    if (count > POLYGON_CAPACITY) {
        if (counters != nullptr) counters->overflow = true;
        return {};
    }
    double xmin = points[0].x, xmax = points[0].x, ymin = points[0].y, ymax = points[0].y;
    for (int i = 1; i < count; ++i) {
        xmin = std::min(xmin, points[i].x), xmax = std::max(xmax, points[i].x);
        ymin = std::min(ymin, points[i].y), ymax = std::max(ymax, points[i].y);
    }
    if (xmin >= 0.0 && xmax <= 1.0 && ymin >= 0.0 && ymax <= 1.0) {
        // Inside tile 0, which every wrap mode maps to itself: the one piece is the polygon
        // (what the tiling below comes to for it), straight to the walk.
        WalkTally tally;
        const Rgba sum =
            content.integrate_polygon(points, std::size_t(count), walk_options, &tally);
        if (counters != nullptr) {
            counters->child_fragments += 1;
            counters->nodes_visited += tally.visited;
            counters->approx_area += tally.approx_area;
            counters->overflow = counters->overflow || tally.overflow;
        }
        return sum;
    }
    Poly p;
    for (int i = 0; i < count; ++i) push(&p, points[i]);
    close_poly(&p);
    if (p.n < 3) return {};
    PlaneIntegrator integrator(content, options, walk_options);
    integrator.polygon(p);
    if (counters != nullptr) {
        counters->child_fragments += integrator.pieces();
        counters->nodes_visited += integrator.tally().visited;
        counters->approx_area += integrator.tally().approx_area;
        counters->overflow = counters->overflow || integrator.tally().overflow;
    }
    return integrator.sum();
}

}  // namespace areal::detail
