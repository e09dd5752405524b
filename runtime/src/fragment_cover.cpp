// The article's fragment cover (Fig. 2; steps 1-8, eqs. 5-9). See fragment_cover.hpp for
// the sweep that implements steps 3-7 and why it is the article's sort-and-group.
#include "fragment_cover.hpp"

#include <cfloat>
#include <cstring>

namespace areal::detail {

namespace {

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

/// Orientation of r against the line p -> q (sign of the cross product), relative to p so
/// that far-from-origin inputs keep their precision.
double orient(const Vec2& p, const Vec2& q, const Vec2& r) {
    return cross(q.x - p.x, q.y - p.y, r.x - p.x, r.y - p.y);
}

/// Segments p1-p2 and p3-p4 cross at a single point interior to both (a proper crossing:
/// a touch at an endpoint or a collinear overlap is not a bow-tie, it is a quad with a
/// zero-width spike, which the shoelace formula measures correctly).
bool proper_crossing(const Vec2& p1, const Vec2& p2, const Vec2& p3, const Vec2& p4) {
    const double d1 = orient(p3, p4, p1), d2 = orient(p3, p4, p2);
    const double d3 = orient(p1, p2, p3), d4 = orient(p1, p2, p4);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

Vec2 crossing_point(const Vec2& p1, const Vec2& p2, const Vec2& p3, const Vec2& p4) {
    const double rx = p2.x - p1.x, ry = p2.y - p1.y, sx = p4.x - p3.x, sy = p4.y - p3.y;
    const double t = cross(p3.x - p1.x, p3.y - p1.y, sx, sy) / cross(rx, ry, sx, sy);
    const double tc = std::clamp(t, 0.0, 1.0);  // a proper crossing has t in (0,1)
    return {p1.x + tc * rx, p1.y + tc * ry};
}

double triangle_area(const Vec2& a, const Vec2& b, const Vec2& c) {
    return 0.5 * std::fabs(orient(a, b, c));
}

bool lex_less(const Vec2 a[4], const Vec2 b[4]) {
    for (int m = 0; m < 4; ++m) {
        if (a[m].x != b[m].x) return a[m].x < b[m].x;
        if (a[m].y != b[m].y) return a[m].y < b[m].y;
    }
    return false;
}

/// floor(log2 |x|) for normal x without a library call (std::ilogb is one): the exponent
/// bits. Zero, subnormals, inf and NaN go to std::ilogb.
int exponent_of(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int e = int((bits >> 52) & 0x7ff);
    if (e == 0 || e == 0x7ff) return std::ilogb(x);
    return e - 1023;
}

/// sqrt(dx^2 + dy^2): within 1.5 ulp where nothing over- or underflows, std::hypot (a
/// library call) otherwise. The perimeter only feeds eq. (9), an estimate.
double length(double dx, double dy) {
    const double s = dx * dx + dy * dy;
    if (s < HUGE_VAL && s > 1e-290) return std::sqrt(s);
    return std::hypot(dx, dy);
}

}  // namespace

QuadGeometry make_quad_geometry(const Vec2 corners[4], Wrap wrap_u, Wrap wrap_v) {
    QuadGeometry g;
    // Reduction (our design; the article works in one tile's normalised coordinates, Fig. 2d):
    // the shift depends on the smallest corner, not the first, so that it is the same for
    // every order of the same corners.
    double mx = corners[0].x, my = corners[0].y;
    for (int i = 1; i < 4; ++i) {
        mx = std::min(mx, corners[i].x);
        my = std::min(my, corners[i].y);
    }
    g.shift = {period_shift(mx, wrap_u), period_shift(my, wrap_v)};
    Vec2 c[4];
    for (int i = 0; i < 4; ++i) c[i] = {corners[i].x - g.shift.x, corners[i].y - g.shift.y};

    // Canonical order: the smallest of the 8 cyclic sequences (both orientations). It starts
    // at the smallest corner; when that corner is unique (all but degenerate quads), only
    // its two orientations are candidates.
    Vec2 best[4];
    int first = 0, copies = 1;
    for (int i = 1; i < 4; ++i) {
        if (c[i].x < c[first].x || (c[i].x == c[first].x && c[i].y < c[first].y)) {
            first = i;
            copies = 1;
        } else if (c[i].x == c[first].x && c[i].y == c[first].y) {
            ++copies;
        }
    }
    if (copies == 1) {
        Vec2 fwd[4], bwd[4];
        for (int m = 0; m < 4; ++m) {
            fwd[m] = c[(first + m) & 3];
            bwd[m] = c[(first - m + 4) & 3];
        }
        const Vec2* pick = lex_less(bwd, fwd) ? bwd : fwd;
        std::copy(pick, pick + 4, best);
    } else {
        bool have = false;
        for (int start = 0; start < 4; ++start)
            for (int dir = -1; dir <= 1; dir += 2) {
                Vec2 seq[4];
                for (int m = 0; m < 4; ++m) seq[m] = c[((start + dir * m) % 4 + 4) % 4];
                if (!have || lex_less(seq, best)) {
                    std::copy(seq, seq + 4, best);
                    have = true;
                }
            }
    }
    std::copy(best, best + 4, g.corner);
    const Vec2* p = g.corner;

    g.x_min = g.x_max = p[0].x;
    g.y_min = g.y_max = p[0].y;
    for (int i = 0; i < 4; ++i) {
        g.x_min = std::min(g.x_min, p[i].x);
        g.x_max = std::max(g.x_max, p[i].x);
        g.y_min = std::min(g.y_min, p[i].y);
        g.y_max = std::max(g.y_max, p[i].y);
        g.max_abs = std::max(g.max_abs, std::max(std::fabs(p[i].x), std::fabs(p[i].y)));
        g.perimeter += length(p[(i + 1) % 4].x - p[i].x, p[(i + 1) % 4].y - p[i].y);
    }

    // S_PP. A bow-tie (opposite sides cross) is split at the crossing X into its two lobes,
    // each a triangle; the region is their union (they meet only at X), so S_PP is the sum
    // of the lobes' areas, not the shoelace (which would give their difference).
    if (proper_crossing(p[0], p[1], p[2], p[3])) {
        const Vec2 x = crossing_point(p[0], p[1], p[2], p[3]);
        g.self_intersecting = true;
        g.polygon_count = 2;
        g.polygon_size[0] = g.polygon_size[1] = 3;
        g.polygon[0][0] = x, g.polygon[0][1] = p[1], g.polygon[0][2] = p[2];
        g.polygon[1][0] = x, g.polygon[1][1] = p[3], g.polygon[1][2] = p[0];
    } else if (proper_crossing(p[1], p[2], p[3], p[0])) {
        const Vec2 x = crossing_point(p[1], p[2], p[3], p[0]);
        g.self_intersecting = true;
        g.polygon_count = 2;
        g.polygon_size[0] = g.polygon_size[1] = 3;
        g.polygon[0][0] = x, g.polygon[0][1] = p[2], g.polygon[0][2] = p[3];
        g.polygon[1][0] = x, g.polygon[1][1] = p[0], g.polygon[1][2] = p[1];
    } else {
        // Simple (convex or concave, either orientation): |shoelace|, relative to p[0].
        g.polygon_count = 1;
        g.polygon_size[0] = 4;
        std::copy(p, p + 4, g.polygon[0]);
    }
    if (g.self_intersecting) {
        g.area = triangle_area(g.polygon[0][0], g.polygon[0][1], g.polygon[0][2]) +
                 triangle_area(g.polygon[1][0], g.polygon[1][1], g.polygon[1][2]);
    } else {
        g.area = 0.5 * std::fabs(orient(p[0], p[1], p[2]) + orient(p[0], p[2], p[3]));
    }

    // Zero area: all corners equal, collinear corners, a sliver folded onto itself. The
    // shoelace of collinear corners is not exactly 0 in floating point; an area below its
    // rounding noise (16 eps E^2, E the larger extent) is taken as zero (our threshold: an
    // anisotropy beyond ~10^14 has no meaningful area in double precision). Compared as
    // S / E against 16 eps E: E^2 overflows for E beyond ~1e154, which made every such quad
    // "degenerate" (an infinite area then read as zero).
    const double extent = std::max(g.x_max - g.x_min, g.y_max - g.y_min);
    g.degenerate = !(extent > 0) || !(g.area / extent > 16.0 * DBL_EPSILON * extent);
    if (g.degenerate) g.area = 0;
    return g;
}

int level_eq9(double perimeter, double area, double delta) {
    // Eq. (9), guarded: the ratio may overflow (S -> 0), be NaN, or underflow.
    const double ratio = perimeter / (delta * area);
    if (std::isnan(ratio) || !(ratio < HUGE_VAL)) return LEVEL_LIMIT;
    if (!(ratio > 0)) return -LEVEL_LIMIT;
    // ceil(log2(r) - 1) = ceil(log2 r) - 1, exactly and without log2 (a library call whose
    // rounding could move the ceiling at a power of two): r = m 2^e with m in [1, 2) has
    // ceil(log2 r) = e when m = 1 and e + 1 otherwise.
    int k;
    if (ratio >= DBL_MIN) {
        std::uint64_t bits;
        std::memcpy(&bits, &ratio, sizeof bits);
        const int e = int((bits >> 52) & 0x7ff) - 1023;
        const bool power_of_two = (bits & ((std::uint64_t(1) << 52) - 1)) == 0;
        k = (power_of_two ? e : e + 1) - 1;
    } else {
        int e;
        const double m = std::frexp(ratio, &e);  // r = m 2^e, m in [1/2, 1)
        k = (m == 0.5 ? e - 1 : e) - 1;
    }
    return std::clamp(k, -LEVEL_LIMIT, LEVEL_LIMIT);
}

int level_cap(const QuadGeometry& g, int tree_depth, int max_level) {
    // Clamping k into [0, depth] would leave a magnified quad (inside one texel, so inside
    // one leaf) unable ever to meet eq. (5) <= delta. The grid lines of
    // levels below the leaves subdivide the leaves virtually (the fragments are still
    // integrated exactly by the leaf's payload), so k may go past the tree depth: by default
    // up to depth + 24, and never so far that 2^-k nears the ulp of the quad's coordinates.
    int cap = max_level >= 0 ? max_level : tree_depth + AUTO_LEVELS_BELOW_LEAVES;
    const int e = exponent_of(std::max(g.max_abs, 1.0));
    cap = std::min(cap, 52 - ULP_GUARD_BITS - e);
    return std::clamp(cap, -LEVEL_LIMIT, LEVEL_LIMIT);
}

int level_floor(const QuadGeometry& g) {
    // Levels below 0 (squares of 2^-k tiles) are ours too: eq. (9) asks for them when the
    // quad spans many tiles, and clamping at 0 would cost a fragment per tile column; with
    // them the number of fragments at a fixed delta does not grow with the quad's size.
    // Nothing is gained below the level where one strip spans the whole extent.
    const double extent = std::max(g.x_max - g.x_min, g.y_max - g.y_min);
    if (!(extent > 0)) return 0;
    return std::clamp(-(exponent_of(extent) + 2), -LEVEL_LIMIT, LEVEL_LIMIT);
}

double strip_count(const QuadGeometry& g, int k, StripAxis axis) {
    const bool cols = axis == StripAxis::columns;
    const double lo = cols ? g.x_min : g.y_min, hi = cols ? g.x_max : g.y_max;
    if (!(hi > lo)) return 0;
    double i0, i1;
    cover_internal::strip_range(lo, hi, k, &i0, &i1);
    return i1 - i0 + 1.0;
}

double cover_area(const QuadGeometry& g, int k, StripAxis axis, double give_up_above) {
    // The same strips as for_each_fragment, summed in the same order (so the cover
    // integrated later has exactly this area), with an early exit.
    double sum = 0;
    cover_internal::sweep(g, k, axis, [&](double a, double b, double lo, double hi) {
        sum += (b - a) * (hi - lo);
        return !(sum > give_up_above);
    });
    return sum;
}

// ---- The cover's area in closed form ---------------------------------------------------
//
// plan_cover measures both sets at several levels; a sweep costs one step per strip, as
// much as building the cover. The sweep's area has a closed form instead (our derivation;
// the article only estimates it, eqs. 6-8). On one axis, with s along the strips and t
// across, let the breakpoints be the corners' s (and a bow-tie's crossing), and
// HI(s) / LO(s) the top and bottom of the quad's cross-section at s. Between two
// breakpoints no side ends and no two sides cross, so HI and LO are each one side there:
// linear. The sweep's fragment in strip [a, b] spans [min LO, max HI] over [a, b] (the ends
// of the sides clipped to the strip).
//  - A strip strictly inside one interval (a "clean" strip): max HI = max(HI(a), HI(b)) =
//    (HI(a) + HI(b))/2 + |m_hi| (b - a)/2, likewise min LO, so its area is the integral of
//    HI - LO over it plus (|m_hi| + |m_lo|) h^2 / 2: half the rectangle each of the two sides
//    crosses in the strip (eq. 7's "half of every perimeter square", here exact). A run of c
//    clean strips [A, B] sums to the trapezoid (B - A)(W(A) + W(B))/2 of the width
//    W = HI - LO, plus c (|m_hi| + |m_lo|) h^2 / 2: O(1) for any number of strips.
//  - Any other strip touches a breakpoint (contains it, or ends on it: a side may end or a
//    vertical side stand exactly on a strip line). There are at most two per breakpoint;
//    each is measured as the sweep does, with max HI over the strip taken at its ends and
//    at the breakpoints inside it (HI is piecewise linear).
// So S_fr costs O(breakpoints) per level, and equals the sweep's sum up to rounding (a
// test checks this on random convex, concave and bow-tie quads against cover_area).
// Concave quads need nothing special: HI and LO are the outer ends of the cross-section,
// the gap between two parts of it is in the fragment as the sweep has it.

/// Largest side slope make_cover_axis keeps (2^500).
constexpr double MAX_SLOPE = 3.273390607896142e150;

CoverAxis make_cover_axis(const QuadGeometry& g, StripAxis axis) {
    CoverAxis a;
    const bool cols = axis == StripAxis::columns;
    // Corners and sides in sweep coordinates: side e runs from corner e to corner e + 1; its
    // line is t = t0 + (s - s0) m from its end of smaller s, as the sweep's side_t has it.
    double cs[4], ct[4];
    for (int e = 0; e < 4; ++e) {
        cs[e] = cols ? g.corner[e].x : g.corner[e].y;
        ct[e] = cols ? g.corner[e].y : g.corner[e].x;
    }
    double s0[4], s1[4], t0[4], tlo[4], thi[4], m[4];
    for (int e = 0; e < 4; ++e) {
        const int f = (e + 1) & 3;
        const bool fwd = cs[f] > cs[e] || (cs[f] == cs[e] && ct[f] >= ct[e]);
        const int p = fwd ? e : f, q = fwd ? f : e;
        s0[e] = cs[p];
        s1[e] = cs[q];
        t0[e] = ct[p];
        tlo[e] = std::min(ct[p], ct[q]);
        thi[e] = std::max(ct[p], ct[q]);
        // A side whose s-extent is subnormal against its t-extent has a slope that
        // overflows (1e-309 across, 3.5 along): capped at MAX_SLOPE, it stays finite, so
        // every side spanning an interval below compares as a number and the interval gets
        // both its bounding sides. The cap changes the line only across an s-extent below
        // |dt| / MAX_SLOPE (under 2^-500 of the quad), where no strip of a level the cap
        // allows has room: no cover area moves.
        m[e] = s1[e] > s0[e] ? std::clamp((ct[q] - ct[p]) / (s1[e] - s0[e]), -MAX_SLOPE, MAX_SLOPE)
                             : 0.0;
    }
    auto line = [&](int e, double s) {  // side_t inside the side's s-range
        return std::clamp(t0[e] + (s - s0[e]) * m[e], tlo[e], thi[e]);
    };
    a.smin = cols ? g.x_min : g.y_min;
    a.smax = cols ? g.x_max : g.y_max;
    // Breakpoints: the corners' s, sorted (a sorting network), distinct; and a bow-tie's
    // crossing, where HI or LO changes side.
    double b[5] = {cs[0], cs[1], cs[2], cs[3], HUGE_VAL};
    auto order = [&](int i, int j) {
        const double lo = std::min(b[i], b[j]), hi = std::max(b[i], b[j]);
        b[i] = lo;
        b[j] = hi;
    };
    order(0, 1), order(2, 3), order(0, 2), order(1, 3), order(1, 2);
    int n = 4;
    if (g.self_intersecting) {
        const double sx = cols ? g.polygon[0][0].x : g.polygon[0][0].y;
        if (sx > a.smin && sx < a.smax) {
            int i = n++;
            for (; i > 0 && b[i - 1] > sx; --i) b[i] = b[i - 1];
            b[i] = sx;
        }
    }
    a.breaks = 0;
    for (int i = 0; i < n; ++i)
        if (a.breaks == 0 || b[i] > a.bp[a.breaks - 1]) {
            a.bp[a.breaks] = b[i];
            a.bp_lo[a.breaks] = HUGE_VAL;
            a.bp_hi[a.breaks] = -HUGE_VAL;
            ++a.breaks;
        }
    // The cross-section at each breakpoint: every side reaching it, as the sweep takes them
    // at a strip's end: the corners there (the ends of the sides that end there, vertical
    // ones included) and the sides passing over it. A corner's own two sides end at it; only
    // the other two can pass over it.
    auto section = [&](double x, double t) {
        int k = 0;
        while (a.bp[k] != x) ++k;  // x is a breakpoint
        a.bp_lo[k] = std::min(a.bp_lo[k], t);
        a.bp_hi[k] = std::max(a.bp_hi[k], t);
    };
    for (int c = 0; c < 4; ++c) {
        const double x = cs[c];
        section(x, ct[c]);
        for (const int e : {(c + 1) & 3, (c + 2) & 3})
            if (s0[e] < x && x < s1[e]) section(x, line(e, x));
    }
    if (n == 5) {  // the bow-tie's crossing: no corner there, sides pass over it
        const double x = cols ? g.polygon[0][0].x : g.polygon[0][0].y;
        for (int e = 0; e < 4; ++e)
            if (s0[e] < x && x < s1[e]) section(x, line(e, x));
    }
    // Each interval's bottom and top side: the sides spanning it are ordered the same way
    // all across it, so the order at its midpoint decides.
    for (int j = 0; j + 1 < a.breaks; ++j) {
        const double mid = 0.5 * (a.bp[j] + a.bp[j + 1]);
        int lo_side = -1, hi_side = -1;
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (int e = 0; e < 4; ++e) {
            if (!(s0[e] <= a.bp[j] && s1[e] >= a.bp[j + 1])) continue;
            const double t = t0[e] + (mid - s0[e]) * m[e];
            if (t < lo) lo = t, lo_side = e;
            if (t > hi) hi = t, hi_side = e;
        }
        // Both or neither: every t is finite (capped slopes), so the first spanning side
        // sets both; a NaN could not reach here, and an index of -1 never reaches line().
        a.empty[j] = lo_side < 0 || hi_side < 0;
        if (a.empty[j]) continue;
        a.lo_t[j] = line(lo_side, a.bp[j]);
        a.lo_m[j] = m[lo_side];
        a.hi_t[j] = line(hi_side, a.bp[j]);
        a.hi_m[j] = m[hi_side];
    }
    return a;
}

namespace cover_internal {

double closed_area(const CoverAxis& a, const AxisGrid& grid) {
    if (!(a.smax > a.smin) || a.breaks < 2) return 0;
    const double h = grid.h;
    double area = 0;
    // Runs of clean strips: strips fl[j] + 1 .. ce[j+1] - 2 lie strictly inside
    // (bp[j], bp[j+1]); c clamped to 0 makes the terms vanish when there are none.
    for (int j = 0; j + 1 < a.breaks; ++j) {
        if (a.empty[j]) continue;
        const double first = grid.fl[j] + 1.0;
        const double c = std::max(0.0, grid.ce[j + 1] - 1.0 - first);
        const double A = first * h, B = A + c * h;
        const double w0 = a.hi_t[j] - a.lo_t[j], dm = a.hi_m[j] - a.lo_m[j];
        const double wa = w0 + (A - a.bp[j]) * dm, wb = w0 + (B - a.bp[j]) * dm;
        area += c * h * ((wa + wb) + h * (std::fabs(a.hi_m[j]) + std::fabs(a.lo_m[j]))) * 0.5;
    }
    int q0 = 0;
    for (int p = 0; p < grid.specials; ++p) {
        const double i = grid.special[p];
        const double sa = std::max(a.smin, i * h), sb = std::min(a.smax, (i + 1.0) * h);
        double lo, hi;
        special_extent(a, sa, sb, &q0, &lo, &hi);
        if (hi > lo) area += (sb - sa) * (hi - lo);
    }
    return area;
}

double lower_bound(const CoverAxis& a, const AxisGrid& grid, double quad_area) {
    if (!(a.smax > a.smin) || a.breaks < 2) return quad_area;
    double excess = 0;
    for (int j = 0; j + 1 < a.breaks; ++j) {
        const double c = std::max(0.0, grid.ce[j + 1] - 2.0 - grid.fl[j]);  // clean strips
        if (!a.empty[j]) excess += c * (std::fabs(a.hi_m[j]) + std::fabs(a.lo_m[j]));
    }
    return quad_area + excess * grid.h * grid.h * 0.5;
}

}  // namespace cover_internal

double cover_area_closed(const CoverAxis& a, int k) {
    if (!(a.smax > a.smin) || a.breaks < 2) return 0;
    cover_internal::AxisGrid grid;
    cover_internal::make_grid(a, k, &grid);
    return cover_internal::closed_area(a, grid);
}

double cover_area_lower_bound(const CoverAxis& a, int k, double quad_area) {
    if (!(a.smax > a.smin) || a.breaks < 2) return quad_area;
    cover_internal::AxisGrid grid;
    cover_internal::make_grid(a, k, &grid);
    return cover_internal::lower_bound(a, grid, quad_area);
}

namespace {

/// One level's two sets (0: columns, 1: rows) as far as plan_cover has measured them.
struct LevelSets {
    int level = 0;
    double strips[2] = {0, 0};
    bool fits[2] = {false, false};
    bool measured[2] = {false, false};
    double area[2] = {HUGE_VAL, HUGE_VAL};           ///< S_fr where measured
    double err[2] = {HUGE_VAL, HUGE_VAL};            ///< the shape's error bound where measured
    double balanced_area[2] = {HUGE_VAL, HUGE_VAL};  ///< the balanced cover's area
    bool gridded[2] = {false, false};
    cover_internal::AxisGrid grid[2];  ///< the level's strips on each axis, where made
};

/// Measures sets lazily: a set is measured (cover_area_closed) only when a decision needs
/// its area, and a set whose lower bound (cover_area_lower_bound) already fails delta is
/// never measured to find that it fails.
class SetSearch {
  public:
    SetSearch(const QuadGeometry& g, const CoverAxis axes[2], double delta, double max_fragments,
              CoverShape shape)
        : m_g(g),
          m_delta(delta),
          m_max(max_fragments),
          m_axes(axes),
          m_balanced(shape == CoverShape::balanced) {}

    LevelSets level(int k) const {
        LevelSets s;
        s.level = k;
        for (int i = 0; i < 2; ++i) {
            // The strips meeting the extent (strip_range; the grid itself is made when a
            // bound or an area needs it).
            double i0, i1;
            cover_internal::strip_range(m_axes[i].smin, m_axes[i].smax, k, &i0, &i1);
            s.strips[i] = i1 - i0 + 1.0;
        }
        s.fits[0] = s.strips[0] <= m_max;
        s.fits[1] = s.strips[1] <= m_max;
        return s;
    }

    /// The set with fewer strips (columns on ties): measured first, as the cheaper one to
    /// build if it wins.
    static int fewer_strips(const LevelSets& s) { return s.strips[1] < s.strips[0] ? 1 : 0; }

    /// Eq. (5) for an area.
    double error(double area) const { return std::max(0.0, (area - m_g.area) / m_g.area); }

    /// The error of a lower bound L on S_fr as a lower bound on the shape's error: eq. (5)
    /// of L, or, balanced, the clean strips' remaining excess (L - S_PP) / 4 over S_PP.
    double error_lower_bound(double lower) const {
        const double e = error(lower);
        return m_balanced ? 0.25 * e : e;
    }

    /// Whether a set of level s within the budget meets delta; set `first` is tried first.
    /// A set is measured unless its lower bound already fails delta; `likely` (the caller
    /// expects the first set to meet it) skips that bound for the first set, where it would
    /// only cost time.
    bool meets(LevelSets* s, int first, bool likely) const {
        for (int pass = 0; pass < 2; ++pass) {
            const int i = pass == 0 ? first : 1 - first;
            if (!s->fits[i]) continue;
            if (!s->measured[i]) {
                if (!(likely && pass == 0) && !(error_lower_bound(cover_internal::lower_bound(
                                                    m_axes[i], grid(s, i), m_g.area)) <= m_delta))
                    continue;
                measure(s, i);
            }
            if (s->err[i] <= m_delta) return true;
        }
        return false;
    }

    /// Step 8 at level s: the set with the smaller total area among those within the budget
    /// (ties: columns); balanced, the smaller error bound (for bounding fragments the two
    /// orders are the same). A set not yet measured is measured unless it is known to lose:
    /// its lower bound exceeds the other's. Returns false when no set fits.
    bool choose(LevelSets* s, CoverPlan* plan) const {
        if (!s->fits[0] && !s->fits[1]) return false;
        const int first = s->fits[0] && s->fits[1] ? fewer_strips(*s) : (s->fits[0] ? 0 : 1);
        for (int pass = 0; pass < 2; ++pass) {
            const int i = pass == 0 ? first : 1 - first, o = 1 - i;
            if (!s->fits[i] || s->measured[i]) continue;
            if (s->fits[o] && s->measured[o]) {
                // No cover is smaller than the quad: when the other set's area equals S_PP
                // to the rounding (an axis-aligned rectangle, say), it cannot be beaten.
                if (s->area[o] <= m_g.area * (1.0 + 1e-12)) continue;
                if (error_lower_bound(
                        cover_internal::lower_bound(m_axes[i], grid(s, i), m_g.area)) > s->err[o])
                    continue;
            }
            measure(s, i);
        }
        int win = s->measured[0] ? 0 : 1;
        if (s->measured[0] && s->measured[1] && s->err[1] < s->err[0]) win = 1;
        plan->level = s->level;
        plan->axis = win == 0 ? StripAxis::columns : StripAxis::rows;
        plan->shape = m_balanced ? CoverShape::balanced : CoverShape::bounding;
        plan->cover_area = m_balanced ? s->balanced_area[win] : s->area[win];
        plan->strips = s->strips[win];
        plan->area_error = s->err[win];  // >= 0 up to rounding
        return true;
    }

    /// The index of the measured set that meets delta (the first when both do).
    int meeting(const LevelSets& s) const { return s.measured[0] && s.err[0] <= m_delta ? 0 : 1; }

    const CoverAxis& axis(int i) const { return m_axes[i]; }

  private:
    const cover_internal::AxisGrid& grid(LevelSets* s, int i) const {
        if (!s->gridded[i]) {
            cover_internal::make_grid(m_axes[i], s->level, &s->grid[i]);
            s->gridded[i] = true;
        }
        return s->grid[i];
    }

    void measure(LevelSets* s, int i) const {
        s->area[i] = cover_internal::closed_area(m_axes[i], grid(s, i));
        if (m_balanced) {
            const double lower = cover_internal::lower_bound(m_axes[i], grid(s, i), m_g.area);
            s->err[i] = balanced_excess(s->area[i], lower, m_g.area) / m_g.area;
            s->balanced_area[i] = s->area[i] - (lower - m_g.area);
        } else {
            s->err[i] = error(s->area[i]);
        }
        s->measured[i] = true;
    }

    const QuadGeometry& m_g;
    double m_delta, m_max;
    const CoverAxis* m_axes;
    bool m_balanced;
};

}  // namespace

CoverPlan plan_cover(const QuadGeometry& g, double delta, int cap, double max_fragments,
                     CoverShape shape) {
    const CoverAxis axes[2] = {make_cover_axis(g, StripAxis::columns),
                               make_cover_axis(g, StripAxis::rows)};
    return plan_cover(g, axes, delta, cap, max_fragments, shape);
}

CoverPlan plan_cover(const QuadGeometry& g, const CoverAxis axes[2], double delta, int cap,
                     double max_fragments, CoverShape shape) {
    CoverPlan plan;
    plan.shape = shape;
    plan.level_eq9 = level_eq9(g.perimeter, g.area, delta);
    const SetSearch search(g, axes, delta, max_fragments, shape);
    const int floor_level = level_floor(g);
    const int k0 = std::min(std::max(plan.level_eq9, floor_level), cap);

    // Coarsening (our design beyond the article): eq. (8) counts half of every perimeter
    // square as error, but the cover's excess over the quad is only what the sides cut off
    // the strips' corners (cover_area_closed), so eq. (9)'s level usually achieves well
    // under delta (about delta / 2 for random convex quads) and the next coarser level,
    // with half the fragments, often still meets it. While it does (at most MAX_COARSENINGS
    // levels, not below level_floor), it is taken: the guarantee (achieved error <= delta)
    // is unchanged, and the cover is the coarsest level within the searched range that
    // meets it. Measured (bench/quad_micro.cpp, delta 0.05, mean fragments per quad): 84 ->
    // 45 for quads of about one texel, 102 -> 49 for 10..100 texels, 1865 -> 664 for long
    // thin quads near a horizon, 252 -> 104 and 136 -> 43 on quad_bench's plane and sphere
    // footprints. The price: at a given delta the achieved error moves from about delta / 2
    // towards delta, so the RMS colour error about doubles (still within delta * range);
    // at equal RMS error the cover costs a third to a fifth of what it did. Level k0 - 1
    // is probed first: a set's area never shrinks from level k to
    // k - 1 (each fragment of level k - 1 contains the fragments of its strip's two halves:
    // its extent is taken over the same sides on a wider strip), so when k0 - 1 meets
    // delta, so does k0, and the search is the one that starts at k0 (no refinement),
    // without measuring k0.
    const int coarsenings =
        shape == CoverShape::balanced ? MAX_COARSENINGS_BALANCED : MAX_COARSENINGS;
    const int coarsest = std::max(floor_level, k0 - coarsenings);  // the searched range
    if (k0 - 1 >= coarsest) {
        LevelSets best = search.level(k0 - 1);
        if (search.meets(&best, SetSearch::fewer_strips(best), true)) {
            // The coarsest level in [coarsest, k0 - 1] that meets delta: levels below `fail`
            // fail or lie outside the range, `best` meets. The error roughly doubles per
            // coarser level (eq. 8: it is proportional to the strip width), so the level
            // floor(log2(delta / e)) coarser than best (error e) is probed next: a good guess
            // saves the probes in between, a bad one costs a probe (levels are monotone, so
            // any probe order finds the same level).
            int fail = coarsest - 1;
            while (best.level - 1 > fail) {
                const int i = search.meeting(best);
                const double e = best.err[i];
                int step = 1;
                for (double r = delta / 2; step < best.level - 1 - fail && e <= r; r *= 0.5) ++step;
                LevelSets probe =
                    search.level(std::max(fail + 1, best.level - (step > 1 ? step - 1 : 1)));
                // A probe that the guess expects to meet delta is measured at once; one
                // expected to fail is first tried against its lower bound.
                if (search.meets(&probe, i, step > 1)) best = probe;
                else fail = probe.level;
            }
            plan.coarsenings = std::uint32_t(k0 - best.level);
            search.choose(&best, &plan);
            plan.build = true;
            return plan;
        }
    }

    int k = k0;
    // Errors of the last levels, newest last, and each level's smaller strip count.
    double history[STALL_REFINEMENTS + 1], strips[STALL_REFINEMENTS + 1];
    int have = 0;
    for (;;) {
        LevelSets sets = search.level(k);
        const bool meets = search.meets(&sets, SetSearch::fewer_strips(sets), true);
        if (!search.choose(&sets, &plan)) {
            // The work bound: the set eq. (5) needs would exceed max_fragments.
            plan.level = k;
            plan.build = false;
            plan.over_budget = true;
            return plan;
        }
        plan.build = true;
        if (meets) return plan;
        if (k >= cap) {
            plan.capped = true;
            return plan;
        }
        // A cover that stopped converging (our guard; the article assumes eq. (8) holds):
        // a strip that meets a concave quad twice has a bounding rectangle spanning the gap
        // between the two parts at every level, so its error tends to the gap's area, not 0.
        // Eq. (8) makes the error proportional to l(k); when STALL_REFINEMENTS levels (8x
        // narrower strips) have not brought it below STALL_RATIO of what it was, no level
        // will meet delta within any work bound: the exact integral is taken instead.
        // Measured over 20000 random convex quads, anisotropy up to 1:100: from a level with
        // >= 8 strips in each set, 3 levels shrink the error to at most 0.47 of what it was
        // (from coarser levels, with 1 or 2 strips, it may not shrink at all, hence the
        // minimum); a stalled concave quad keeps >= 0.7.
        if (have == STALL_REFINEMENTS + 1) {
            for (int i = 0; i < STALL_REFINEMENTS; ++i) {
                history[i] = history[i + 1];
                strips[i] = strips[i + 1];
            }
            --have;
        }
        history[have] = plan.area_error;
        strips[have++] = std::min(sets.strips[0], sets.strips[1]);
        if (have == STALL_REFINEMENTS + 1 && strips[0] >= STALL_MIN_STRIPS &&
            plan.area_error > STALL_RATIO * history[0]) {
            plan.build = false;
            plan.stalled = true;
            return plan;
        }
        // Eq. (8) is an estimate; the achieved error (5) decides: refine to the next level.
        ++k;
        ++plan.refinements;
    }
}

CoverPlan plan_affordable_cover(const QuadGeometry& g, int from, double max_fragments,
                                CoverShape shape) {
    CoverPlan plan;
    plan.shape = shape;
    plan.level_eq9 = from;
    const CoverAxis axes[2] = {make_cover_axis(g, StripAxis::columns),
                               make_cover_axis(g, StripAxis::rows)};
    const SetSearch search(g, axes, HUGE_VAL, max_fragments, shape);
    const int floor_level = level_floor(g);
    for (int k = from; k >= std::min(floor_level, from); --k) {
        LevelSets sets = search.level(k);
        if (search.choose(&sets, &plan)) {
            plan.build = true;
            plan.capped = true;
            return plan;
        }
    }
    plan.build = false;
    plan.over_budget = true;
    return plan;
}

}  // namespace areal::detail
