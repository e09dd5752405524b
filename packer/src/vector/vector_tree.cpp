// Recursive subdivision of the composed field (vector_tree.hpp).
//
// A square is described by what determines its field (vgeo.hpp: the colour at a point is the
// sum of the weights of the segments below it): the parts of the boundary segments inside
// it, and a "profile" along its bottom side, the piecewise-constant sum of everything below
// the square in its column. A child gets the parent's segments cut to its column and rows:
// parts above it are dropped (they add to nothing in it), parts below it join its profile,
// parts inside stay segments. Geometry narrower than 2^-44 of a square's side is dropped
// (its effect on any integral is below 2^-44 of the square's area times its weight): it is
// what rounding of crossing points leaves behind, and it would otherwise keep squares that
// are uniform up to rounding from being recognised as uniform.
#include "vector_tree.hpp"

#include <areal/format/vgeo.hpp>

#include <tbb/task_group.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace areal::packer::vector {
namespace {

constexpr int EPS_BITS = 44;

struct Seg {
    double x0, y0, x1, y1;
    Weight w;
    double at(double x) const {
        const double t = (x - x0) / (x1 - x0);
        return t <= 0.5 ? y0 + (y1 - y0) * t : y1 + (y0 - y1) * (1.0 - t);
    }
};

struct Piece {
    double x0, x1;
    Weight w;
};

struct Cell {
    std::vector<Seg> segs;
    std::vector<Piece> profile;  ///< sorted, disjoint, non-zero, neighbours differ
};

struct Square {
    int level;
    double x0, y0, side;
};

Weight plus(const Weight& a, const Weight& b) {
    Weight s;
    for (std::size_t c = 0; c < s.size(); ++c) s[c] = a[c] + b[c];
    return s;
}
Weight minus(const Weight& a, const Weight& b) {
    Weight s;
    for (std::size_t c = 0; c < s.size(); ++c) s[c] = a[c] - b[c];
    return s;
}

/// Sums overlapping pieces into a sorted, disjoint profile. Breakpoints closer than eps are
/// one breakpoint, so rounding in the crossing points leaves no slivers.
std::vector<Piece> merge_profile(std::vector<Piece>& pieces, double eps) {
    struct Event {
        double x;
        Weight dw;
    };
    std::vector<Event> ev;
    ev.reserve(2 * pieces.size());
    for (const Piece& p : pieces) {
        ev.push_back({p.x0, p.w});
        ev.push_back({p.x1, minus(Weight{}, p.w)});
    }
    std::sort(ev.begin(), ev.end(), [](const Event& a, const Event& b) {
        return a.x < b.x || (a.x == b.x && a.dw < b.dw);
    });
    std::vector<Piece> out;
    Weight sum{};
    std::size_t i = 0;
    while (i < ev.size()) {
        const double x = ev[i].x;
        while (i < ev.size() && ev[i].x - x <= eps) sum = plus(sum, ev[i++].dw);
        if (i == ev.size()) break;
        const double next = ev[i].x;
        if (is_zero(sum)) continue;
        if (!out.empty() && out.back().w == sum && out.back().x1 == x) {
            out.back().x1 = next;
        } else {
            out.push_back({x, next, sum});
        }
    }
    return out;
}

/// The child square's cell from its parent's.
Cell child_cell(const Cell& parent, const Square& c) {
    const double cx1 = c.x0 + c.side, cy1 = c.y0 + c.side;
    const double eps = std::ldexp(c.side, -EPS_BITS);
    Cell out;
    std::vector<Piece> pieces;
    for (const Piece& p : parent.profile) {
        const double lo = std::max(p.x0, c.x0), hi = std::min(p.x1, cx1);
        if (hi - lo > eps) pieces.push_back({lo, hi, p.w});
    }
    for (const Seg& s : parent.segs) {
        const double lo = std::max(s.x0, c.x0), hi = std::min(s.x1, cx1);
        if (!(hi - lo > eps)) continue;
        const double ylo = lo == s.x0 ? s.y0 : s.at(lo);
        const double yhi = hi == s.x1 ? s.y1 : s.at(hi);
        // Cut where the segment crosses the child's top and bottom lines.
        double xs[4] = {lo, 0, 0, hi}, ys[4] = {ylo, 0, 0, yhi};
        int n = 1;
        for (const double line : {c.y0, cy1}) {
            if ((ylo - line) * (yhi - line) < 0) {
                const double t = (line - ylo) / (yhi - ylo);
                xs[n] = lo + (hi - lo) * t;
                ys[n] = line;
                ++n;
            }
        }
        if (n == 3 && xs[2] < xs[1]) {
            std::swap(xs[1], xs[2]);
            std::swap(ys[1], ys[2]);
        }
        xs[n] = hi;
        ys[n] = yhi;
        for (int k = 0; k < n; ++k) {
            const double xa = std::max(xs[k], lo), xb = std::min(xs[k + 1], hi);
            if (!(xb - xa > eps)) continue;
            const double mid = 0.5 * (ys[k] + ys[k + 1]);
            if (mid <= c.y0) continue;  // above the child: adds nothing inside it
            if (mid >= cy1) {
                pieces.push_back({xa, xb, s.w});  // below: part of the profile
                continue;
            }
            out.segs.push_back(
                {xa, std::clamp(ys[k], c.y0, cy1), xb, std::clamp(ys[k + 1], c.y0, cy1), s.w});
        }
    }
    out.profile = merge_profile(pieces, eps);
    return out;
}

bool uniform_profile(const Cell& cell, const Square& sq, Weight* color) {
    if (!cell.segs.empty()) return false;
    const double eps = std::ldexp(sq.side, -EPS_BITS);
    if (cell.profile.empty()) {
        *color = Weight{};
        return true;
    }
    if (cell.profile.size() == 1 && !is_affine(cell.profile[0].w) &&
        cell.profile[0].x0 <= sq.x0 + eps && cell.profile[0].x1 >= sq.x0 + sq.side - eps) {
        *color = cell.profile[0].w;
        return true;
    }
    return false;
}

void set_uniform(VectorNode& node, const Weight& color) {
    node.uniform = true;
    node.color = color;
    node.segments.clear();
    for (int c = 0; c < 4; ++c) node.mean[c] = double(color[std::size_t(c)]) / WEIGHT_ONE;
}

double local(double t) { return std::clamp(t, 0.0, 1.0); }

/// A vector leaf from the cell, in leaf-local coordinates ((x - x0) / side: exact); its mean
/// from those (the field the runtime integrates). Collapses to a uniform leaf when only a
/// full-width bottom segment of one weight (or nothing) is left.
void make_leaf(VectorNode& node, const Cell& cell, const Square& sq) {
    const double inv = 1.0 / sq.side;
    std::vector<LeafSegment> segs;
    segs.reserve(cell.segs.size() + cell.profile.size());
    for (const Seg& s : cell.segs) {
        const LeafSegment q{local((s.x0 - sq.x0) * inv), local((s.y0 - sq.y0) * inv),
                            local((s.x1 - sq.x0) * inv), local((s.y1 - sq.y0) * inv), s.w};
        if (q.x0 < q.x1) segs.push_back(q);
    }
    for (const Piece& p : cell.profile) {
        const LeafSegment q{local((p.x0 - sq.x0) * inv), 1.0, local((p.x1 - sq.x0) * inv), 1.0,
                            p.w};
        if (q.x0 < q.x1) segs.push_back(q);
    }
    if (segs.empty()) {
        set_uniform(node, Weight{});
        return;
    }
    if (segs.size() == 1 && segs[0].x0 == 0 && segs[0].x1 == 1 && segs[0].y0 == 1 &&
        segs[0].y1 == 1 && !is_affine(segs[0].w)) {
        set_uniform(node, segs[0].w);
        return;
    }
    node.uniform = false;
    double mean[4] = {0, 0, 0, 0};
    for (const LeafSegment& s : segs) {
        if (is_affine(s.w)) {
            // Gradient piece: the weight's leaf-local form integrated over the slab above
            // the segment (vgeo.hpp, as the runtime does from the same stored doubles).
            double w12[12];
            for (std::size_t c = 0; c < 12; ++c) w12[c] = double(s.w[c]) / WEIGHT_ONE;
            const format::LocalAffine l = format::local_affine(w12, sq.x0, sq.y0, sq.side);
            const format::Moments m =
                format::segment_rect_moments({s.x0, s.y0, s.x1, s.y1}, 0.0, 1.0, 0.0, 1.0);
            for (int c = 0; c < 4; ++c) mean[c] += l.a[c] * m.m0 + l.bx[c] * m.mx + l.by[c] * m.my;
            continue;
        }
        const double area = format::segment_leaf_area({s.x0, s.y0, s.x1, s.y1});
        for (int c = 0; c < 4; ++c) mean[c] += double(s.w[std::size_t(c)]) / WEIGHT_ONE * area;
    }
    for (int c = 0; c < 4; ++c) node.mean[c] = mean[c];
    node.segments = std::move(segs);
}

constexpr std::size_t PARALLEL_SEGMENTS = 256;

void build(VectorNode& node, Cell cell, const Square& sq, const TreeOptions& opt) {
    Weight color;
    if (uniform_profile(cell, sq, &color)) {
        set_uniform(node, color);
        return;
    }
    if (sq.level >= opt.max_level || cell.segs.size() + cell.profile.size() <= opt.leaf_budget) {
        make_leaf(node, cell, sq);
        return;
    }
    node.children.resize(4);
    const double half = sq.side * 0.5;
    Square child_sq[4];
    Cell child[4];
    for (int c = 0; c < 4; ++c) {
        child_sq[c] = {sq.level + 1, sq.x0 + ((c & 1) ? half : 0.0), sq.y0 + ((c & 2) ? half : 0.0),
                       half};
        child[c] = child_cell(cell, child_sq[c]);
    }
    const bool parallel = cell.segs.size() > PARALLEL_SEGMENTS;
    Cell().segs.swap(cell.segs);
    cell = Cell();
    if (parallel) {
        tbb::task_group g;
        for (int c = 0; c < 4; ++c)
            g.run([&, c] {
                build(node.children[std::size_t(c)], std::move(child[c]), child_sq[c], opt);
            });
        g.wait();
    } else {
        for (int c = 0; c < 4; ++c)
            build(node.children[std::size_t(c)], std::move(child[c]), child_sq[c], opt);
    }
    bool same = true;
    for (int c = 0; c < 4; ++c) {
        const VectorNode& ch = node.children[std::size_t(c)];
        same = same && ch.children.empty() && ch.uniform && ch.color == node.children[0].color;
    }
    if (same) {
        const Weight w = node.children[0].color;
        node.children.clear();
        set_uniform(node, w);
        return;
    }
    node.uniform = false;
    for (int k = 0; k < 4; ++k) {
        double m = 0;
        for (int c = 0; c < 4; ++c) m += node.children[std::size_t(c)].mean[k];
        node.mean[k] = 0.25 * m;
    }
}

void stats(const VectorNode& n, std::uint32_t level, TreeStats* s) {
    ++s->nodes;
    s->depth = std::max(s->depth, level);
    if (!n.children.empty()) {
        for (const VectorNode& c : n.children) stats(c, level + 1, s);
        return;
    }
    if (n.uniform) {
        ++s->uniform_leaves;
    } else {
        ++s->vector_leaves;
        s->segments += n.segments.size();
        s->max_leaf_segments = std::max(s->max_leaf_segments, std::uint32_t(n.segments.size()));
    }
}

}  // namespace

VectorNode build_vector_tree(const std::vector<ColourEdge>& edges, const TreeOptions& options) {
    // The root: the unit square. Below it the colour is 0, so its profile is empty; edges on
    // its bottom line become profile through the same cut as any child's.
    Cell all;
    all.segs.reserve(edges.size());
    for (const ColourEdge& e : edges) all.segs.push_back({e.x0, e.y0, e.x1, e.y1, e.w});
    const Square unit{0, 0.0, 0.0, 1.0};
    Cell root = child_cell(all, unit);
    Cell().segs.swap(all.segs);
    VectorNode node;
    build(node, std::move(root), unit, options);
    return node;
}

TreeStats tree_stats(const VectorNode& root) {
    TreeStats s;
    stats(root, 0, &s);
    return s;
}

}  // namespace areal::packer::vector
