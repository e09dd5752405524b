// The integral colour of a pixel's footprint quad (the article's method, Fig. 2, eqs. 3-9),
// its exact mode, and the batch entry point.
//
// integrate_quad, step by step:
//   0. Validate; reduce the corners by an exact integer shift (periodic / mirror), order them
//      canonically and measure S_PP, P_PP (fragment_cover.hpp). Zero area: point sample.
//   1-2. delta is the caller's; k from eq. (9), clamped into [level_floor, cap].
//   3-8. The fragment sets Gx (columns) and Gz (rows) at level k; their total areas come in
//      closed form (fragment_cover.hpp, cover_area_closed: O(corners) per level, not a step
//      per strip); the set with the smaller total area is kept; while its achieved error
//      eq. (5) exceeds delta, k + 1 (eq. (8) is only an estimate); while the next coarser
//      level still meets delta, k - 1 (up to MAX_COARSENINGS levels: our design, since
//      eq. (8) overestimates; see plan_cover). A set over max_fragments is not built; when
//      no set fits, the exact integral is taken instead (QUAD_FALLBACK_EXACT). Only the
//      chosen set is built, strip by strip (for_each_fragment).
//      Fragments are the article's bounding rectangles with cover_only (the method as
//      published); by default they are balanced (fragment_cover.hpp, CoverShape): a strip
//      without a corner takes the rectangle of its middle cross-section, whose excess and
//      deficit cancel in area, and eq. (5)'s role is played by the excess that remains, a
//      quarter of the bounding rectangle's per strip, so delta is met about two levels
//      coarser, with a quarter of the fragments, and the same bound on the colour error.
//   Fig. 2d. Each fragment is integrated exactly through the wrap by integrate_plane_rect:
//      its child fragments are the products of the two axes' tile pieces, whole tiles
//      counted once with a multiplicity (a fragment over 10^6 tiles costs what one over two
//      does). Each child fragment's weighted colour, eq. (3), comes from the content walk.
//      The walk is ours (the article defers it): a raster file is one payload leaf backed by
//      an exact summed-area table, so a child fragment of any size costs O(1), and the cost
//      trap (a strip one level-k column wide gets no help from coarser nodes,
//      so a naive walk costs its height in level-k cells) does not arise: the format avoids
//      it. Tree content (vector art) uses the same walk, whose covered nodes contribute
//      mean * area without descending.
//      A fragment inside one tile is its own single child fragment and goes straight to the
//      content (for a raster root, the summed-area table); only fragments that cross a tile
//      border go through integrate_plane_rect's split. A quad inside tile 0 whose bounding
//      box spans a small block of texels takes the patch path instead (patch_integral): its
//      fragments only add up their areas per texel, and the block is read once.
//   (4) colour = (sum of weighted colours) / (sum of fragment areas).
// Where the article is silent we add: the level may go below 0 (squares of many tiles) and
// past the tree depth (see level_cap); a cover whose error stops shrinking with k (a concave
// quad whose strips meet it twice) is abandoned for the exact integral (plan_cover).
//
// Nothing here allocates (messages are built only on failure): a quad costs O(fragments)
// time and O(1) memory.
#include "fragment_cover.hpp"
#include "plane_polygon.hpp"
#include "rect_integral.hpp"
#include "rgba_math.hpp"
#include "texture_impl.hpp"

#include <areal/areal.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <new>
#include <string>

namespace areal {

namespace {

using detail::QuadGeometry;

/// Sets *error (when given) and returns the status. The message is built only on failure.
Status fail(Error* error, Status status, const char* where, const std::string& what) {
    if (error != nullptr) {
        error->status = status;
        error->message = std::string(where) + ": " + what;
    }
    return status;
}

std::string number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

bool valid_wrap(Wrap w) { return int(w) >= int(Wrap::periodic) && int(w) <= int(Wrap::border); }

bool finite_rgba(const Rgba& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

/// Checks pointers, corners and the shared options; returns ok or invalid_argument.
Status check_common(const Vec2* corners, const SampleOptions& options, const void* out,
                    const char* where, Error* error) {
    if (corners == nullptr) return fail(error, Status::invalid_argument, where, "corners is null");
    if (out == nullptr) return fail(error, Status::invalid_argument, where, "out is null");
    static const char NAMES[4] = {'a', 'b', 'c', 'd'};
    for (int i = 0; i < 4; ++i)
        if (!std::isfinite(corners[i].x) || !std::isfinite(corners[i].y))
            return fail(error, Status::invalid_argument, where,
                        std::string("corner ") + std::to_string(i) + " (" + NAMES[i] +
                            ") is not finite: (" + number(corners[i].x) + ", " +
                            number(corners[i].y) + ")");
    if (!valid_wrap(options.wrap_u))
        return fail(error, Status::invalid_argument, where, "wrap_u is not a Wrap value (0..3)");
    if (!valid_wrap(options.wrap_v))
        return fail(error, Status::invalid_argument, where, "wrap_v is not a Wrap value (0..3)");
    if (!finite_rgba(options.border))
        return fail(error, Status::invalid_argument, where, "border colour is not finite");
    return Status::ok;
}

using detail::add;
using detail::divided;

/// A plane coordinate mapped into [0,1] by the wrap, for the point sample of a degenerate
/// quad; *outside is set for Wrap::border outside [0,1).
double wrap_coordinate(double x, Wrap wrap, bool* outside) {
    switch (wrap) {
        case Wrap::periodic: {
            const double f = x - detail::floor_exact(x);
            return f < 1.0 ? f : 0.0;
        }
        case Wrap::mirror: {
            const double t = detail::floor_exact(x);
            const bool odd = detail::odd_integer(t);
            const double f = odd ? (t + 1.0) - x : x - t;
            return std::clamp(f, 0.0, 1.0);
        }
        case Wrap::clamp: return std::clamp(x, 0.0, 1.0);
        case Wrap::border:
            if (x < 0.0 || x >= 1.0) *outside = true;
            return std::clamp(x, 0.0, 1.0);
    }
    return 0.0;
}

/// Zero-area quads (all corners equal, collinear corners, a folded sliver): an area
/// integral is 0/0, so the colour is the point sample at the corners' centroid (our choice:
/// the limit of the mean over ever thinner quads around a point of continuity), area 0.
void point_sample(const detail::Content& content, const QuadGeometry& g,
                  const SampleOptions& options, QuadResult* r) {
    // The centroid in reduced coordinates (equivalent under periodic / mirror wrap; clamp
    // and border are not reduced).
    const double cx = ((g.corner[0].x + g.corner[1].x) + (g.corner[2].x + g.corner[3].x)) * 0.25;
    const double cy = ((g.corner[0].y + g.corner[1].y) + (g.corner[2].y + g.corner[3].y)) * 0.25;
    bool outside = false;
    const double u = wrap_coordinate(cx, options.wrap_u, &outside);
    const double v = wrap_coordinate(cy, options.wrap_v, &outside);
    r->color = outside ? options.border : content.point(u, v);
    r->integral = Rgba{};
    r->area = 0;
    r->cover_area = 0;
    r->stats.flags |= QUAD_DEGENERATE;
}

/// exact_is_cheaper's allowance: crossings <= BASE + PER_FRAGMENT * fragments(eq. 9).
/// PER_FRAGMENT was 1 for the article's bounding fragments; balanced ones meet delta with
/// about a quarter of eq. (9)'s count, so the cover got cheaper against the exact path.
/// Replayed over the quad bench's plane footprints (256 x 192, uniform noise, both paths
/// timed per quad, the rule applied afterwards): total time with PER_FRAGMENT 1 / 0.5 /
/// 0.25 was 48.3 / 46.7 / 46.5 ms at delta 0.05 and 127.5 / 119.0 / 121.0 ms at 0.01, the
/// per-quad cheaper path 46.3 and 118.0 ms; 0.5 is within 1% of that at both.
constexpr double EXACT_SWITCH_BASE = 32.0;
constexpr double EXACT_SWITCH_PER_FRAGMENT = 0.5;

/// The region's exact integral (exact mode and the cover's fallback). Returns false when
/// the work estimate is beyond EXACT_WORK_LIMIT.
bool exact_integral(const detail::Content& content, const QuadGeometry& g,
                    const SampleOptions& options, QuadResult* r,
                    double work_limit = detail::EXACT_WORK_LIMIT) {
    double work = 0;
    for (int p = 0; p < g.polygon_count; ++p)
        work += detail::exact_work_estimate(content, g.polygon[p], g.polygon_size[p]);
    if (!(work <= work_limit)) return false;
    detail::WalkCounters counters;
    Rgba sum;
    // Reduced coordinates: the integral is the plane's (the shift is a whole period).
    for (int p = 0; p < g.polygon_count; ++p)
        add(&sum, detail::integrate_plane_polygon(content, g.polygon[p], g.polygon_size[p], options,
                                                  detail::WalkOptions{}, &counters));
    r->integral = sum;
    r->area = g.area;
    r->cover_area = g.area;
    r->color = divided(sum, g.area);
    r->stats.child_fragments += counters.child_fragments;
    r->stats.nodes_visited += counters.nodes_visited;
    r->stats.area_error = 0;
    return true;
}

/// Our design beyond the article: the cover exists to make the integral cheap, and on raster
/// content the exact integral (Green's theorem, quad_exact.hpp) costs a few ns per texel-line
/// crossing of the quad's sides after a fixed ~0.3 us, while the cover costs ~9 ns per
/// fragment after a fixed ~0.5 us, and eq. (9) asks for dozens of fragments whatever the
/// footprint's size (the count depends on delta and the quad's shape, not its scale). So a
/// footprint that crosses few texel lines (magnified or small: most pixels of a typical view)
/// is integrated exactly, which meets any delta with zero error; large and anisotropic
/// footprints (horizon, minification), where crossings grow with the footprint but the cover
/// does not, keep the article's cover. The rule compares texel-line crossings with the
/// fragment count eq. (9) gives before coarsening (about twice the count built), with an
/// allowance for the cover's larger fixed cost; measured with bench/quad_micro.cpp (the
/// break-even: ~0.3 us + a few ns per crossing exactly against ~0.45 us + ~9 ns per fragment
/// for the cover). Uniform content is always cheaper exactly (mean * area).
bool exact_is_cheaper(const detail::Content& content, const QuadGeometry& g, double delta) {
    if (content.uniform_root()) return true;
    // Every content kind: texel-line crossings for raster (RSAT and RBLK), node-line
    // crossings at the finest level for trees. On the vector samples (plane, interleaved
    // A/B) the rule took medians from 3.1-3.4 to 2.2-2.3 us at delta 0.05 and from 8.4-13.7
    // to 2.3-3.2 us at 0.01, means 1-10% lower, p99 unchanged.
    const double w = content.work_per_length_u(), h = content.work_per_length_v();
    const double ex = g.x_max - g.x_min, ey = g.y_max - g.y_min;
    // Texel-line crossings of the boundary: at most 2 per texel column and row it spans.
    const double crossings = 2.0 * (ex * w + ey * h) + 4.0;
    const int k9 = detail::level_eq9(g.perimeter, g.area, delta);
    const double fragments = std::min(ex, ey) * std::ldexp(1.0, std::clamp(k9, -60, 60)) + 1.0;
    return crossings <= EXACT_SWITCH_BASE + EXACT_SWITCH_PER_FRAGMENT * fragments;
}

/// [a, b] (a < b) inside one tile whose mapping into the unit texture is a translation or
/// a reflection (axis_map: periodic and mirror tiles, and tile 0 of every mode): its
/// normalised interval. Periodic and mirror coordinates are reduced (>= 0), so x - t and
/// (t + 1) - x are exact (Sterbenz); clamp's stretched edge bands and border's outside
/// tiles are not one of these (integrate_plane_rect takes them).
/// `edge_width`: the content's clamp band (axis_map).
bool in_one_tile(double a, double b, Wrap wrap, double edge_width, double* lo, double* hi) {
    const double t = detail::floor_exact(a);
    if (!(b <= t + 1.0)) return false;
    const detail::AxisMap m = detail::axis_map(t, wrap, edge_width);
    if (m.outside || m.squeezed()) return false;
    *lo = m.local(m.reflect ? b : a);
    *hi = m.local(m.reflect ? a : b);
    return true;
}

/// The texels [first, last] that [t0, t1] (0 <= t0 < t1 <= 1) covers on an axis of n texels,
/// n a power of two, and the covered fractions of the two end ones: RasterSat's power-of-
/// two axis path (the same texels and weights: t n exact, partial extents rounded once, a
/// span inside one texel from (t1 - t0) n), inline (patch_integral's texel_span).
struct Span {
    int first, last;
    double w_first, w_last;  ///< when first == last, both are the one texel's fraction
};

/// Texels the patch path's weights may cover (8 KiB of doubles on the stack).
constexpr int PATCH_TEXELS = 1024;

/// The patch path for a raster root (our design; the article leaves the summation of eq. (3)
/// open): when the quad lies inside tile 0 (the caller checks) and its bounding box spans a
/// small block of texels, every fragment is its own single child fragment inside that
/// block, and eq. (3) summed over the cover is: sum over fragments f and texels t of (area
/// of f in t) x value(t) = sum over t of value(t) x (sum over f of area of f in t). So each
/// fragment only adds its per-texel areas (the weights of its texel blocks, as
/// RasterSat::axis_u / axis_v give them for integrate_axes) to a small array, with no
/// texture access, and the block of texels is read once at the end
/// (RasterSat::integrate_weighted). Per-texel areas are sums of positive terms, so nothing
/// cancels; the colour sum then rounds once per texel where the per-fragment path rounds
/// once per block of each fragment: the same accuracy. Returns false (nothing done) when
/// the quad does not qualify.
/// Table: RasterSat (RSAT) or RasterBlocked (RBLK), which split axes identically and both
/// sum weighted texel blocks exactly (integrate_weighted).
template <class Table, class Fragments>
bool patch_integral(const Table& raster, const QuadGeometry& g, double strips,
                    Fragments&& fragments, Rgba* sum, double* cover_area, std::uint64_t* count) {
    const int tw = raster.width(), th = raster.height();
    const bool pow2 = (tw & (tw - 1)) == 0 && (th & (th - 1)) == 0;
    // A lambda, so that it is inlined in the per-fragment loop (see Span).
    auto texel_span = [](double t0, double t1, double nd, int n) {
        Span sp;
        const double a = t0 * nd, b = t1 * nd;
        sp.first = std::min(int(a), n - 1);
        sp.last = std::min(int(b), n - 1);
        if (sp.last > sp.first && double(sp.last) == b) --sp.last;
        if (sp.first == sp.last) {
            sp.w_first = sp.w_last = std::min((t1 - t0) * nd, 1.0);
        } else {
            sp.w_first = std::min(double(sp.first + 1) - a, 1.0);
            sp.w_last = std::min(b - double(sp.last), 1.0);
        }
        return sp;
    };
    int i0, j0, w, h;
    if (pow2) {
        const Span bu = texel_span(g.x_min, g.x_max, double(tw), tw);
        const Span bv = texel_span(g.y_min, g.y_max, double(th), th);
        i0 = bu.first, j0 = bv.first, w = bu.last - bu.first + 1, h = bv.last - bv.first + 1;
    } else {
        const detail::RasterAxis bu = raster.axis_u(g.x_min, g.x_max);
        const detail::RasterAxis bv = raster.axis_v(g.y_min, g.y_max);
        if (bu.count == 0 || bv.count == 0) return false;
        i0 = bu.line[0], j0 = bv.line[0];
        w = bu.line[bu.count] - i0, h = bv.line[bv.count] - j0;
    }
    // The block is read once at the end (~(w+1)(h+1) table entries per channel); a fragment
    // through the summed-area table reads up to 16. Beyond ~4 texels per fragment the
    // per-fragment path is the cheaper one.
    if (w > detail::PATCH_MAX_WIDTH || double(w) * double(h) > PATCH_TEXELS ||
        double(w) * double(h) > 4.0 * strips + 64.0)
        return false;
    const std::size_t texels = std::size_t(w) * std::size_t(h);
    double weights[PATCH_TEXELS];
    std::fill(weights, weights + texels, 0.0);
    double area = 0;
    std::uint64_t n = 0;
    bool inside = true;
    if (pow2) {
        // Power-of-two sides: each fragment's texels from texel_span, added to the weights
        // texel by texel.
        const double wd = double(tw), hd = double(th);
        fragments([&](double x0, double y0, double x1, double y1) {
            ++n;
            area += (x1 - x0) * (y1 - y0);
            // Inside the block: the fragment lies in the quad's bounding box (checked all the
            // same, so that no index can leave the array).
            const Span u = texel_span(x0, x1, wd, tw), v = texel_span(y0, y1, hd, th);
            if (u.first < i0 || u.last >= i0 + w || v.first < j0 || v.last >= j0 + h) {
                inside = false;
                return;
            }
            const std::size_t first = std::size_t(u.first - i0), last = std::size_t(u.last - i0);
            for (int j = v.first; j <= v.last; ++j) {
                const double wv = j == v.first ? v.w_first : j == v.last ? v.w_last : 1.0;
                double* row = weights + std::size_t(j - j0) * std::size_t(w);
                if (first == last) {
                    row[first] += u.w_first * wv;
                    continue;
                }
                row[first] += u.w_first * wv;
                for (std::size_t i = first + 1; i < last; ++i) row[i] += wv;
                row[last] += u.w_last * wv;
            }
        });
        if (!inside) return false;  // unreachable (see above); the caller redoes it
        Rgba c;
        if (!raster.integrate_weighted(i0, j0, w, h, weights, &c)) return false;
        *sum = c;
        *cover_area = area;
        *count = n;
        return true;
    }
    fragments([&](double x0, double y0, double x1, double y1) {
        ++n;
        area += (x1 - x0) * (y1 - y0);
        const detail::RasterAxis u = raster.axis_u(x0, x1), v = raster.axis_v(y0, y1);
        // A fragment lies in the quad's bounding box, so its texels lie in the block; checked
        // all the same, so that no index can leave the array.
        if (u.count == 0 || v.count == 0 || u.line[0] < i0 || u.line[u.count] > i0 + w ||
            v.line[0] < j0 || v.line[v.count] > j0 + h) {
            inside = inside && (u.count == 0 || v.count == 0);
            return;
        }
        for (int q = 0; q < v.count; ++q)
            for (int j = v.line[q]; j < v.line[q + 1]; ++j) {
                double* row = weights + std::size_t(j - j0) * std::size_t(w);
                for (int p = 0; p < u.count; ++p) {
                    const double wt = u.weight[p] * v.weight[q];
                    for (int i = u.line[p]; i < u.line[p + 1]; ++i) row[i - i0] += wt;
                }
            }
    });
    if (!inside) return false;  // unreachable (see above); the caller redoes it block by block
    Rgba c;
    if (!raster.integrate_weighted(i0, j0, w, h, weights, &c)) return false;
    *sum = c;
    *cover_area = area;
    *count = n;
    return true;
}

/// Integrates the planned cover: eq. (3) per child fragment, eq. (4) for the colour.
void cover_integral(const detail::Content& content, const QuadGeometry& g,
                    const detail::CoverAxis axes[2], const detail::CoverPlan& plan,
                    const SampleOptions& options, const detail::WalkOptions& walk, QuadResult* r) {
    detail::WalkCounters counters;
    Rgba sum;
    double cover_area = 0;
    std::uint64_t fragments = 0;
    const detail::CoverAxis& axis = axes[plan.axis == detail::StripAxis::columns ? 0 : 1];
    auto each_fragment = [&](auto&& f) {
        detail::for_each_fragment(axis, plan.level, plan.axis, f, plan.shape);
    };
    // Inside tile 0 (reduced coordinates), which every wrap mode maps to itself, every
    // fragment is its own single child fragment at its own coordinates (Fig. 2d).
    const bool tile0 = g.x_min >= 0.0 && g.x_max <= 1.0 && g.y_min >= 0.0 && g.y_max <= 1.0;
    // A raster file is a single root node, a payload leaf (SPEC.md 3.2, 3.6): the walk of a
    // child fragment visits that one node and asks its table, O(1) for any size.
    auto raster_tile0 = [&](const auto& raster) {
        if (!patch_integral(raster, g, plan.strips, each_fragment, &sum, &cover_area, &fragments)) {
            each_fragment([&](double x0, double y0, double x1, double y1) {
                ++fragments;
                cover_area += (x1 - x0) * (y1 - y0);
                add(&sum, raster.integrate(detail::UnitRect{x0, y0, x1, y1}));
            });
        }
        // Each fragment is one child fragment, answered by the one raster node.
        counters.child_fragments = fragments;
        counters.nodes_visited = fragments;
    };
    if (tile0 && content.raster_root()) {
        raster_tile0(content.raster());
    } else if (tile0 && content.blocked_root()) {
        raster_tile0(content.payloads().raster_blocked().table());
    } else {
        each_fragment([&](double x0, double y0, double x1, double y1) {
            ++fragments;
            cover_area += (x1 - x0) * (y1 - y0);
            // A fragment inside one tile is its own single child fragment (Fig. 2d): its
            // normalised coordinates are exact (x - t, Sterbenz) and it goes straight to the
            // content walk; others are split at the tile borders by integrate_plane_rect.
            detail::UnitRect local;
            if (in_one_tile(x0, x1, options.wrap_u, content.edge_width_u(), &local.u0, &local.u1) &&
                in_one_tile(y0, y1, options.wrap_v, content.edge_width_v(), &local.v0, &local.v1)) {
                ++counters.child_fragments;
                detail::WalkTally tally;
                add(&sum, content.integrate_rect(local, walk, &tally));
                counters.nodes_visited += tally.visited;
                counters.approx_area += tally.approx_area;
                return;
            }
            add(&sum,
                detail::integrate_plane_rect(content, x0, y0, x1, y1, options, &counters, walk));
        });
    }
    r->integral = sum;
    r->area = g.area;
    r->cover_area = cover_area;
    r->color = divided(sum, cover_area);  // eq. (4)
    r->stats.level = plan.level;
    r->stats.set =
        plan.axis == detail::StripAxis::columns ? FragmentSet::columns : FragmentSet::rows;
    r->stats.fragments = fragments;
    r->stats.child_fragments += counters.child_fragments;
    r->stats.nodes_visited += counters.nodes_visited;
    r->stats.refinements = plan.refinements;
    // The walk's approximation (walk_approximation) adds its tallied error area.
    r->stats.area_error = plan.area_error + counters.approx_area / g.area;
    if (plan.capped) r->stats.flags |= QUAD_LEVEL_CAPPED;
}

/// The tree walk's approximation for a cover on tree content (tree_walk.hpp, WalkOptions):
/// the cost trap of deep trees is a fragment whose boundary crosses many fine nodes (and each
/// vector leaf costs its segments). Nodes at level L or deeper that a fragment only partly
/// covers contribute mean * overlap, with an error area of at most half a node per node
/// its boundary crosses: about P * 2^-L / 2 over a cover of total fragment perimeter P
/// (P = 2 N w + 2 S_fr / w for N strips of width w). The cover is planned for delta / 2 and
/// L chosen so that this is at most (delta / 2) S_PP, one level finer for margin; the
/// walk's tally is the rigorous bound, checked after (cover_with_walk). -1: no
/// approximation (raster roots, the article's cover_only, or L at or below the tree's
/// depth anyway).
int walk_approximation(const detail::Content& content, const QuadGeometry& g,
                       const detail::CoverPlan& plan, double delta, int tree_depth) {
    if (content.raster_root() || content.blocked_root() || content.uniform_root()) return -1;
    const double w = std::ldexp(1.0, -plan.level);
    const double perimeter = 2.0 * plan.strips * w + 2.0 * plan.cover_area / w;
    const double ratio = perimeter / (0.5 * delta * g.area);
    if (!(ratio > 0) || !std::isfinite(ratio)) return -1;
    const int level = std::max(0, int(std::ceil(std::log2(ratio))) + 1);
    return level < tree_depth ? level : -1;
}

/// Integrates the cover with the walk's approximation when it pays (walk_approximation),
/// within the delta the caller asked for: the approximated integral is kept when the cover's
/// bound plus the walk's tallied error area stays within delta, else the cover is walked
/// exactly. `plan` was made for delta / 2 when approx_level >= 0.
void cover_with_walk(const detail::Content& content, const QuadGeometry& g,
                     const detail::CoverAxis axes[2], const detail::CoverPlan& plan,
                     const QuadOptions& options, int approx_level, QuadResult* r) {
    if (approx_level < 0) {  // the usual case: one exact walk, nothing to keep
        cover_integral(content, g, axes, plan, options, detail::WalkOptions{}, r);
        return;
    }
    detail::WalkOptions walk;
    walk.approx_level = approx_level;
    const QuadResult before = *r;
    cover_integral(content, g, axes, plan, options, walk, r);
    if (r->stats.area_error <= options.delta) return;
    *r = before;
    cover_integral(content, g, axes, plan, options, detail::WalkOptions{}, r);
}

Status too_much_work(Error* error, const char* where, const QuadGeometry& g) {
    return fail(error, Status::unsupported, where,
                "the exact integral of this quad (extent " + number(g.x_max - g.x_min) + " x " +
                    number(g.y_max - g.y_min) +
                    " tiles) would cross more texel lines than the exact mode's work bound; "
                    "use integrate_quad with delta > 0");
}

/// The largest bounding-box area a quad may have (see integrate).
constexpr double MAX_BOX_AREA = 0x1p1000;

/// Both entry points: exact (delta == 0 or integrate_quad_exact) or the article's cover.
Status integrate(const Texture::Impl& impl, const Vec2 corners[4], const QuadOptions& options,
                 bool exact, QuadResult* out, const char* where, Error* error) {
    const QuadGeometry g = detail::make_quad_geometry(corners, options.wrap_u, options.wrap_v);
    // The cover's areas are sums of fragments inside the quad's bounding box; its area must
    // leave room for them (and for their weighted colours), so a box beyond 2^1000 (about
    // 1e301 square tile widths: sides of 1e150 tiles) is refused, as an overflowing extent
    // is. Within it every sum the cover and the exact mode form stays finite.
    const double box = (g.x_max - g.x_min) * (g.y_max - g.y_min);
    if (!std::isfinite(g.area) || !std::isfinite(g.perimeter) || !(box <= MAX_BOX_AREA))
        return fail(error, Status::invalid_argument, where,
                    "the quad's extent overflows a double (corners too far apart: bounding box " +
                        number(g.x_max - g.x_min) + " x " + number(g.y_max - g.y_min) +
                        ", at most 2^1000 in area)");
    QuadResult r;
    if (g.self_intersecting) r.stats.flags |= QUAD_SELF_INTERSECTING;
    if (g.degenerate) {
        point_sample(impl.content, g, options, &r);
        *out = r;
        return Status::ok;
    }
    if (!exact && !options.cover_only && exact_is_cheaper(impl.content, g, options.delta)) {
        // Within the per-call bound of the cover's fallback (~1 ms), not the exact mode's:
        // at a small delta eq. (9)'s fragment count, and so the allowance, can be huge.
        if (exact_integral(impl.content, g, options, &r, detail::FALLBACK_WORK_LIMIT)) {
            r.stats.level_eq9 = detail::level_eq9(g.perimeter, g.area, options.delta);
            r.stats.flags |= QUAD_EXACT_CHEAPER;
            *out = r;
            return Status::ok;
        }
    }
    if (!exact) {
        const int cap = detail::level_cap(g, impl.info.tree_depth, options.max_level);
        const double budget = double(options.max_fragments);
        const detail::CoverAxis axes[2] = {detail::make_cover_axis(g, detail::StripAxis::columns),
                                           detail::make_cover_axis(g, detail::StripAxis::rows)};
        // The article's bounding fragments for cover_only; by default balanced ones, whose
        // excess and deficit cancel, meeting delta with about a quarter of the fragments
        // (fragment_cover.hpp, CoverShape).
        const bool bounding =
            options.fragment_shape == FragmentShape::bounding ||
            (options.fragment_shape == FragmentShape::automatic && options.cover_only);
        const detail::CoverShape shape =
            bounding ? detail::CoverShape::bounding : detail::CoverShape::balanced;
        // On tree content the walk may approximate below the cover's level (cover_with_walk):
        // the cover then gets half of delta and the walk the other half. Not for the
        // article's cover_only, whose fragments are integrated exactly as published.
        const bool tree = !impl.content.raster_root() && !impl.content.blocked_root() &&
                          !impl.content.uniform_root() && !options.cover_only;
        int approx_level = -1;
        detail::CoverPlan plan;
        if (tree) {
            plan = detail::plan_cover(g, axes, 0.5 * options.delta, cap, budget, shape);
            if (plan.build && !plan.capped)
                approx_level =
                    walk_approximation(impl.content, g, plan, options.delta, impl.info.tree_depth);
        }
        // Without the approximation the cover takes all of delta.
        if (approx_level < 0) plan = detail::plan_cover(g, axes, options.delta, cap, budget, shape);
        r.stats.level_eq9 = plan.level_eq9;
        if (!plan.build) {
            // Work bound: the cover eq. (5) needs is over max_fragments (or, for a concave
            // quad whose cover stopped converging, over any bound). The exact integral
            // instead, whose cost is the boundary's, not the cover's.
            if (options.exact_fallback &&
                exact_integral(impl.content, g, options, &r, detail::FALLBACK_WORK_LIMIT)) {
                r.stats.flags |= QUAD_FALLBACK_EXACT;
                *out = r;
                return Status::ok;
            }
            // Both over their bounds (a huge, thin quad): the finest cover within budget,
            // flagged as capped (its error is reported in stats.area_error).
            const int eq9 = plan.level_eq9;
            plan = detail::plan_affordable_cover(g, plan.level, budget, shape);
            plan.level_eq9 = eq9;
            if (!plan.build) return too_much_work(error, where, g);
        }
        cover_with_walk(impl.content, g, axes, plan, options, approx_level, &r);
        *out = r;
        return Status::ok;
    }
    if (!exact_integral(impl.content, g, options, &r)) return too_much_work(error, where, g);
    *out = r;
    return Status::ok;
}

Status out_of_memory(Error* error, const char* where) noexcept {
    if (error != nullptr) {
        error->status = Status::out_of_memory;
        try {
            error->message = std::string(where) + ": out of memory";
        } catch (...) {
            error->message.clear();
        }
    }
    return Status::out_of_memory;
}

Status internal_error(Error* error, const char* where) noexcept {
    if (error != nullptr) {
        error->status = Status::internal_error;
        try {
            error->message = std::string(where) + ": internal error";
        } catch (...) {
            error->message.clear();
        }
    }
    return Status::internal_error;
}

}  // namespace

Status Texture::integrate_quad(const Vec2 corners[4], const QuadOptions& options, QuadResult* out,
                               Error* error) const noexcept {
    static const char* const WHERE = "integrate_quad";
    try {
        const Status s = check_common(corners, options, out, WHERE, error);
        if (s != Status::ok) return s;
        if (!(options.delta >= 0.0) || !std::isfinite(options.delta))
            return fail(error, Status::invalid_argument, WHERE,
                        "delta must be finite and >= 0 (got " + number(options.delta) + ")");
        const int shape = int(options.fragment_shape);
        if (shape < int(FragmentShape::automatic) || shape > int(FragmentShape::balanced))
            return fail(
                error, Status::invalid_argument, WHERE,
                "fragment_shape is not a FragmentShape value (0..2): " + std::to_string(shape));
        if (options.max_level < -1)
            return fail(error, Status::invalid_argument, WHERE,
                        "max_level must be >= 0, or -1 for automatic (got " +
                            std::to_string(options.max_level) + ")");
        return integrate(*m_impl, corners, options, options.delta == 0.0, out, WHERE, error);
    } catch (const std::bad_alloc&) {
        return out_of_memory(error, WHERE);
    } catch (...) {
        return internal_error(error, WHERE);
    }
}

Status Texture::integrate_quad_exact(const Vec2 corners[4], const SampleOptions& options,
                                     QuadResult* out, Error* error) const noexcept {
    static const char* const WHERE = "integrate_quad_exact";
    try {
        const Status s = check_common(corners, options, out, WHERE, error);
        if (s != Status::ok) return s;
        QuadOptions o;
        static_cast<SampleOptions&>(o) = options;
        o.delta = 0;
        return integrate(*m_impl, corners, o, true, out, WHERE, error);
    } catch (const std::bad_alloc&) {
        return out_of_memory(error, WHERE);
    } catch (...) {
        return internal_error(error, WHERE);
    }
}

Status Texture::integrate_quads(const Vec2* corners, std::size_t count, const QuadOptions& options,
                                QuadResult* results, Error* error) const noexcept {
    if (count == 0) return Status::ok;
    try {
        if (corners == nullptr)
            return fail(error, Status::invalid_argument, "integrate_quads", "corners is null");
        if (results == nullptr)
            return fail(error, Status::invalid_argument, "integrate_quads", "results is null");
        // One quad at a time: no state is shared between quads or calls, so any number of
        // threads may run batches on one texture at once. A failure is the quad's own.
        std::size_t failures = 0, first = 0;
        Error first_error;
        for (std::size_t i = 0; i < count; ++i) {
            Error e;
            const Status s = integrate_quad(corners + 4 * i, options, results + i,
                                            error != nullptr && failures == 0 ? &e : nullptr);
            if (s == Status::ok) continue;
            results[i] = QuadResult{};
            results[i].status = s;
            if (failures++ == 0) {
                first = i;
                first_error = std::move(e);
                first_error.status = s;
            }
        }
        if (failures > 0) {
            if (error != nullptr) {
                error->status = first_error.status;
                error->message = "integrate_quads: " + std::to_string(failures) + " of " +
                                 std::to_string(count) + " quads failed; first, quad " +
                                 std::to_string(first) + ": " + first_error.message;
            }
            return first_error.status;
        }
        return Status::ok;
    } catch (const std::bad_alloc&) {
        return out_of_memory(error, "integrate_quads");
    } catch (...) {
        return internal_error(error, "integrate_quads");
    }
}

}  // namespace areal
