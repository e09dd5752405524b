// Composition with one CGAL arrangement (exact predicates and constructions): every ring edge
// of every painted shape, clipped to the unit square, is inserted at once (a sweep); each
// curve carries the (shape instance, direction) pairs of the input edges it came from, merged
// where edges overlap. A walk over the faces from the unbounded one tracks every instance's
// winding number across edges; a face's colour is the painter's-order, layer-by-layer
// composition of the instances whose fill rule says the face is inside. Overlapping,
// collinear and duplicate edges are one arrangement edge, so abutting shapes leave no seam;
// self-intersections and zero-area subpaths are just more edges.
#include "compose.hpp"

#include "gradient_cut.hpp"

#include <areal/packer/pack.hpp>

#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <unordered_map>
#include <utility>

namespace areal::packer::vector {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using SegmentTraits = CGAL::Arr_segment_traits_2<Kernel>;

/// Input edges a curve came from: +(instance + 1) when the input edge runs left to right
/// (lexicographically increasing, as CGAL orders points), -(instance + 1) otherwise.
using EdgeRefs = std::vector<std::int32_t>;
struct MergeRefs {
    EdgeRefs operator()(const EdgeRefs& a, const EdgeRefs& b) const {
        EdgeRefs out(a);
        out.insert(out.end(), b.begin(), b.end());
        return out;
    }
};
using Traits = CGAL::Arr_curve_data_traits_2<SegmentTraits, EdgeRefs, MergeRefs>;
using Dcel = CGAL::Arr_face_extended_dcel<Traits, std::size_t>;
using Arrangement = CGAL::Arrangement_2<Traits, Dcel>;
using Point = Kernel::Point_2;

constexpr std::size_t UNVISITED = std::size_t(-1);

// SVG composes in sRGB-encoded values (color-interpolation defaults to sRGB), so shapes and
// groups are composed on premultiplied sRGB-encoded colours and each region's result is
// converted back to linear premultiplied (SPEC.md 1.2) for storage; averages over areas stay
// in linear light. A region of an opaque shape is unaffected (the conversion round-trips).
// (premultiplied_srgb / premultiplied_linear: gradient_cut.cpp.)

/// One painted occurrence of a shape: its painter's position is its index.
struct Instance {
    std::uint32_t shape;
    std::vector<std::uint32_t> layers;  ///< layer occurrences from the root down
    SceneColor color;   ///< sRGB-encoded; a gradient's mean (the fallback when not cut)
    int gradient = -1;  ///< index into VectorScene::gradients, or -1 for a solid colour
};

struct LayerOccurrence {
    double opacity;
};

struct Flattened {
    std::vector<Instance> instances;
    std::vector<LayerOccurrence> layers;  ///< occurrence 0 is the root layer
};

SceneColor gradient_mean(const SceneGradient& g) {
    // Mean of the stop function over t in [0, 1] (pad spread: the end stops extend).
    SceneColor mean;
    auto add = [&](const SceneColor& c, double w) {
        mean.r += c.r * w;
        mean.g += c.g * w;
        mean.b += c.b * w;
        mean.a += c.a * w;
    };
    const auto& s = g.stops;
    if (s.empty()) return mean;
    const double first = std::clamp(s.front().offset, 0.0, 1.0);
    add(s.front().color, first);
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
        const double a = std::clamp(s[i].offset, 0.0, 1.0);
        const double b = std::clamp(s[i + 1].offset, a, 1.0);
        add(s[i].color, 0.5 * (b - a));
        add(s[i + 1].color, 0.5 * (b - a));
    }
    add(s.back().color, 1.0 - std::clamp(s.back().offset, 0.0, 1.0));
    mean.r *= g.opacity;
    mean.g *= g.opacity;
    mean.b *= g.opacity;
    mean.a *= g.opacity;
    return mean;
}

Flattened flatten_layers(const VectorScene& scene) {
    Flattened f;
    if (scene.layers.empty()) return f;
    struct Frame {
        std::uint32_t layer;
        std::size_t next;
        std::uint32_t occurrence;
    };
    std::vector<Frame> stack;
    std::vector<std::uint32_t> path;
    f.layers.push_back({scene.layers[0].opacity});
    stack.push_back({0, 0, 0});
    path.push_back(0);
    std::uint64_t steps = 0;
    while (!stack.empty()) {
        Frame& top = stack.back();
        const SceneLayer& layer = scene.layers[top.layer];
        if (top.next == layer.items.size()) {
            stack.pop_back();
            path.pop_back();
            continue;
        }
        const SceneItem item = layer.items[top.next++];
        if (++steps > (std::uint64_t(1) << 26))
            throw PackError("vector scene: more than 2^26 painted items (layer cycle?)");
        if (item.kind == SceneItem::Kind::layer) {
            if (item.index >= scene.layers.size())
                throw PackError("vector scene: layer index " + std::to_string(item.index) +
                                " out of range");
            if (stack.size() > 1024)
                throw PackError("vector scene: layers nested more than 1024 deep (a cycle?)");
            const auto occurrence = std::uint32_t(f.layers.size());
            f.layers.push_back({std::clamp(scene.layers[item.index].opacity, 0.0, 1.0)});
            stack.push_back({item.index, 0, occurrence});
            path.push_back(occurrence);
            continue;
        }
        if (item.index >= scene.shapes.size())
            throw PackError("vector scene: shape index " + std::to_string(item.index) +
                            " out of range");
        const SceneShape& shape = scene.shapes[item.index];
        Instance inst{item.index, path, shape.paint.color};
        if (shape.paint.kind == ScenePaint::Kind::gradient) {
            if (shape.paint.gradient >= scene.gradients.size())
                throw PackError("vector scene: gradient index out of range");
            inst.color = gradient_mean(scene.gradients[shape.paint.gradient]);
            inst.gradient = int(shape.paint.gradient);
        }
        inst.color = premultiplied_srgb(inst.color);
        f.instances.push_back(std::move(inst));
    }
    return f;
}

struct XY {
    long double x, y;
};

/// Sutherland-Hodgman against one side of the unit square. Clipping a closed polygon to a
/// half-plane keeps its winding number at every point of the half-plane (the cut-off parts
/// are replaced by runs along the clip line), so fill rules still decide correctly inside.
/// Long double: its exponent range makes the crossing points of 1e308 coordinates finite.
template <class Inside, class Cross>
void clip_side(std::vector<XY>& poly, Inside inside, Cross cross) {
    if (poly.empty()) return;
    std::vector<XY> out;
    out.reserve(poly.size() + 4);
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const XY& p = poly[i];
        const XY& q = poly[(i + 1) % poly.size()];
        const bool pin = inside(p), qin = inside(q);
        if (pin) out.push_back(p);
        if (pin != qin) out.push_back(cross(p, q));
    }
    poly.swap(out);
}

std::vector<ScenePoint> clip_to_unit_square(const SceneRing& ring) {
    std::vector<XY> poly;
    poly.reserve(ring.size());
    for (const ScenePoint& p : ring) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return {};
        poly.push_back({p.x, p.y});
    }
    auto at_x = [](long double x) {
        return [x](const XY& p, const XY& q) {
            const long double t = (x - p.x) / (q.x - p.x);
            return XY{x, p.y + (q.y - p.y) * t};
        };
    };
    auto at_y = [](long double y) {
        return [y](const XY& p, const XY& q) {
            const long double t = (y - p.y) / (q.y - p.y);
            return XY{p.x + (q.x - p.x) * t, y};
        };
    };
    clip_side(
        poly, [](const XY& p) { return p.x >= 0; }, at_x(0));
    clip_side(
        poly, [](const XY& p) { return p.x <= 1; }, at_x(1));
    clip_side(
        poly, [](const XY& p) { return p.y >= 0; }, at_y(0));
    clip_side(
        poly, [](const XY& p) { return p.y <= 1; }, at_y(1));
    std::vector<ScenePoint> out;
    out.reserve(poly.size());
    for (const XY& p : poly) {
        const ScenePoint d{std::clamp(double(p.x), 0.0, 1.0), std::clamp(double(p.y), 0.0, 1.0)};
        if (!out.empty() && out.back().x == d.x && out.back().y == d.y) continue;
        out.push_back(d);
    }
    while (out.size() > 1 && out.back().x == out.front().x && out.back().y == out.front().y)
        out.pop_back();
    // Runs along one side of the square (what clipping left of outside geometry) collapse to
    // their ends: three consecutive points on the same side line drop the middle one. The
    // winding number inside the square is unchanged (the run stays on the line).
    auto same_side = [](const ScenePoint& a, const ScenePoint& b, const ScenePoint& c) {
        return (a.x == 0 && b.x == 0 && c.x == 0) || (a.x == 1 && b.x == 1 && c.x == 1) ||
               (a.y == 0 && b.y == 0 && c.y == 0) || (a.y == 1 && b.y == 1 && c.y == 1);
    };
    std::vector<ScenePoint> simple;
    simple.reserve(out.size());
    for (const ScenePoint& p : out) {
        while (simple.size() >= 2 && same_side(simple[simple.size() - 2], simple.back(), p))
            simple.pop_back();
        simple.push_back(p);
    }
    while (simple.size() >= 3 && same_side(simple[simple.size() - 2], simple.back(), simple[0]))
        simple.pop_back();
    while (simple.size() >= 3 && same_side(simple.back(), simple[0], simple[1]))
        simple.erase(simple.begin());
    if (simple.size() < 3) return {};
    return simple;
}

bool lexicographically_less(const ScenePoint& a, const ScenePoint& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
}

/// Sparse winding numbers of one face: (instance, winding), sorted, non-zero only.
using Windings = std::vector<std::pair<std::uint32_t, std::int32_t>>;

Windings apply_crossing(const Windings& from, const EdgeRefs& refs, int sign) {
    Windings delta;
    delta.reserve(refs.size());
    for (std::int32_t r : refs) {
        const auto inst = std::uint32_t(std::abs(r) - 1);
        delta.push_back({inst, (r > 0 ? 1 : -1) * sign});
    }
    std::sort(delta.begin(), delta.end());
    Windings out;
    out.reserve(from.size() + delta.size());
    std::size_t i = 0, j = 0;
    while (i < from.size() || j < delta.size()) {
        std::pair<std::uint32_t, std::int32_t> next;
        if (j == delta.size() || (i < from.size() && from[i].first < delta[j].first)) {
            next = from[i++];
        } else {
            next = delta[j++];
            while (j < delta.size() && delta[j].first == next.first)
                next.second += delta[j++].second;
            if (i < from.size() && from[i].first == next.first) next.second += from[i++].second;
        }
        if (next.second != 0) out.push_back(next);
    }
    return out;
}

SceneColor over(const SceneColor& src, const SceneColor& dst) {
    const double k = 1.0 - src.a;
    return {src.r + k * dst.r, src.g + k * dst.g, src.b + k * dst.b, src.a + k * dst.a};
}

SceneColor scaled(const SceneColor& c, double s) { return {c.r * s, c.g * s, c.b * s, c.a * s}; }

/// An instance's sRGB-encoded colour at one point of a face (gradient instances).
using Overrides = std::vector<std::pair<std::uint32_t, SceneColor>>;

bool inside_face(const Instance& inst, std::int32_t winding, const VectorScene& scene) {
    return scene.shapes[inst.shape].rule == FillRule::nonzero ? winding != 0 : (winding % 2) != 0;
}

/// The colour of a face: the instances inside it, composed in painter's order; a layer's
/// instances are composed on their own, then blended over what lies below with its opacity
/// (SVG group opacity). Layers none of whose instances cover the face contribute nothing.
/// A gradient instance paints its colour from `ov` (its value at the point in question).
SceneColor face_color(const Windings& w, const Flattened& f, const VectorScene& scene,
                      const Overrides& ov) {
    struct Open {
        std::uint32_t layer;
        SceneColor color;
    };
    std::vector<Open> open{{0, SceneColor{}}};
    for (const auto& [inst_index, winding] : w) {
        const Instance& inst = f.instances[inst_index];
        if (!inside_face(inst, winding, scene)) continue;
        SceneColor paint = inst.color;
        for (const auto& [i, c] : ov)
            if (i == inst_index) paint = c;
        std::size_t common = 0;
        while (common < open.size() && common < inst.layers.size() &&
               open[common].layer == inst.layers[common])
            ++common;
        while (open.size() > common && open.size() > 1) {
            const Open done = open.back();
            open.pop_back();
            open.back().color =
                over(scaled(done.color, f.layers[done.layer].opacity), open.back().color);
        }
        for (std::size_t k = open.size(); k < inst.layers.size(); ++k)
            open.push_back({inst.layers[k], SceneColor{}});
        open.back().color = over(paint, open.back().color);  // sRGB-encoded
    }
    while (open.size() > 1) {
        const Open done = open.back();
        open.pop_back();
        open.back().color =
            over(scaled(done.color, f.layers[done.layer].opacity), open.back().color);
    }
    return premultiplied_linear(
        scaled(open[0].color, f.layers.empty() ? 1.0 : f.layers[0].opacity));
}

// The nearest double to a coordinate. A point made from input doubles has a one-point
// interval that is already the exact value; only constructed points (intersections) need
// the exact number, whose first evaluation is a std::call_once (a futex syscall per point:
// half the sweep's time for a 10^6-point ring).
double to_double(const Kernel::FT& v) {
    const CGAL::Interval_nt<false>& a = v.approx();
    if (a.inf() == a.sup()) return a.inf();
    return CGAL::to_double(v.exact());
}

std::int64_t fixed(double v, double limit) {
    if (!std::isfinite(v)) return 0;
    return std::int64_t(std::llround(std::clamp(v, -limit, limit) * WEIGHT_ONE));
}

/// c(u, v) = c0 + cu*u + cv*v per channel in fixed point.
Weight affine_weight(const double c0[4], const double cu[4], const double cv[4]) {
    Weight w{};
    for (std::size_t c = 0; c < 4; ++c) {
        w[c] = fixed(c0[c], 16.0 + 2.0 * MAX_SLOPE);
        w[4 + c] = fixed(cu[c], MAX_SLOPE);
        w[8 + c] = fixed(cv[c], MAX_SLOPE);
    }
    return w;
}

double channel(const SceneColor& c, std::size_t k) {
    return k == 0 ? c.r : k == 1 ? c.g : k == 2 ? c.b : c.a;
}

/// The stored colour of a face with gradient instances in it (gradient_cut.hpp). Each
/// gradient's piece around the face gives parameters p_j, affine on the plane, and the
/// gradient's encoded colour at the piece's corners; the face's linear-light colour is the
/// affine function through its exact values at the corners:
///     c = C(base) + sum_j (C(base + d_j) - C(base)) * (p_j - lo_j) / (hi_j - lo_j),
/// C the composition (face_color). With one gradient in the face the corners are the
/// piece's own (its two bounding lines, or its triangle's vertices), so neighbouring
/// pieces agree on their common side. `at` is a point of the face's closure (the mean of its
/// vertices: every piece is convex, so it lies in the face's piece).
Weight gradient_face_weight(const Windings& w, const Flattened& f, const VectorScene& scene,
                            const std::vector<std::unique_ptr<GradientCut>>& cuts,
                            const ScenePoint& at) {
    struct Used {
        std::uint32_t inst;
        GradientPiece piece;
    };
    std::vector<Used> used;
    for (const auto& [inst, winding] : w)
        if (cuts[inst] && inside_face(f.instances[inst], winding, scene))
            used.push_back({inst, cuts[inst]->piece_at(at.x, at.y)});
    Overrides base;
    for (const Used& u : used) base.push_back({u.inst, u.piece.base});
    const SceneColor c_base = face_color(w, f, scene, base);
    double c0[4], cu[4] = {0, 0, 0, 0}, cv[4] = {0, 0, 0, 0};
    for (std::size_t k = 0; k < 4; ++k) c0[k] = channel(c_base, k);
    for (std::size_t i = 0; i < used.size(); ++i) {
        for (int j = 0; j < used[i].piece.params; ++j) {
            const AffineParam& p = used[i].piece.p[j];
            Overrides corner = base;
            const SceneColor& d = used[i].piece.d[j];
            SceneColor& e = corner[i].second;
            e = {e.r + d.r, e.g + d.g, e.b + d.b, e.a + d.a};
            const SceneColor c_corner = face_color(w, f, scene, corner);
            for (std::size_t k = 0; k < 4; ++k) {
                const double slope = (channel(c_corner, k) - channel(c_base, k)) / (p.hi - p.lo);
                c0[k] += slope * (p.p0 - p.lo);
                cu[k] += slope * p.pu;
                cv[k] += slope * p.pv;
            }
        }
    }
    bool steep = false;
    for (std::size_t k = 0; k < 4; ++k)
        steep = steep || !(std::fabs(cu[k]) <= MAX_SLOPE && std::fabs(cv[k]) <= MAX_SLOPE);
    if (steep) {
        // A piece steeper than MAX_SLOPE (narrower than 2^-12 of the texture per unit of
        // colour) is stored constant: the exact colour at the point (see compose.hpp).
        Overrides exact;
        for (const Used& u : used)
            exact.push_back(
                {u.inst,
                 gradient_encoded_at(
                     scene.gradients[std::size_t(f.instances[u.inst].gradient)],
                     gradient_parameter(scene.gradients[std::size_t(f.instances[u.inst].gradient)],
                                        at.x, at.y))});
        return to_weight(face_color(w, f, scene, exact));
    }
    return affine_weight(c0, cu, cv);
}

}  // namespace

Weight to_weight(const SceneColor& c) {
    Weight w{};
    for (std::size_t k = 0; k < 4; ++k) w[k] = fixed(channel(c, k), 16.0);
    return w;
}

Composition compose(const VectorScene& scene) {
    Composition out;
    Flattened flat = flatten_layers(scene);
    if (flat.instances.size() >= std::size_t(INT32_MAX))
        throw PackError("vector scene: too many painted shapes");

    std::vector<Traits::Curve_2> curves;
    std::vector<std::unique_ptr<GradientCut>> cuts(flat.instances.size());
    std::vector<bool> warned_gradient(scene.shapes.size(), false);
    for (std::size_t i = 0; i < flat.instances.size(); ++i) {
        Instance& inst = flat.instances[i];
        const SceneShape& shape = scene.shapes[inst.shape];
        const SceneColor& c = inst.color;
        if (!(c.a > 0) && !(c.r != 0 || c.g != 0 || c.b != 0)) continue;  // paints nothing
        Box box{1, 1, 0, 0};
        std::vector<ScenePoint> points;  // a gradient's shape's points (its extent)
        for (const SceneRing& ring : shape.rings) {
            const std::vector<ScenePoint> pts = clip_to_unit_square(ring);
            for (const ScenePoint& p : pts) {
                box.x0 = std::min(box.x0, p.x);
                box.y0 = std::min(box.y0, p.y);
                box.x1 = std::max(box.x1, p.x);
                box.y1 = std::max(box.y1, p.y);
            }
            if (inst.gradient >= 0) points.insert(points.end(), pts.begin(), pts.end());
            for (std::size_t k = 0; k < pts.size(); ++k) {
                const ScenePoint& p = pts[k];
                const ScenePoint& q = pts[(k + 1) % pts.size()];
                if (p.x == q.x && p.y == q.y) continue;
                const bool ltr = lexicographically_less(p, q);
                const auto ref = std::int32_t(i + 1);
                curves.emplace_back(SegmentTraits::Curve_2(Point(p.x, p.y), Point(q.x, q.y)),
                                    EdgeRefs{ltr ? ref : -ref});
            }
        }
        if (inst.gradient < 0 || !(box.x1 > box.x0) || !(box.y1 > box.y0)) continue;
        // Cut lines carry no instance: crossing one changes no winding number, it only
        // splits faces into the gradient's affine pieces.
        auto cut =
            std::make_unique<GradientCut>(scene.gradients[std::size_t(inst.gradient)], box, points);
        if (!cut->ok()) {
            inst.gradient = -1;  // painted with its mean colour
            if (!warned_gradient[inst.shape]) {
                warned_gradient[inst.shape] = true;
                out.warnings.push_back(
                    {shape.source_line,
                     "gradient fill approximated by its mean colour (it would need more than " +
                         std::to_string(GRADIENT_MAX_CUTS) + " cut lines over the shape)"});
            }
            continue;
        }
        for (const CutLine& l : cut->lines()) {
            if (l.x0 == l.x1 && l.y0 == l.y1) continue;
            curves.emplace_back(SegmentTraits::Curve_2(Point(l.x0, l.y0), Point(l.x1, l.y1)),
                                EdgeRefs{});
        }
        cuts[i] = std::move(cut);
    }
    out.input_segments = curves.size();

    Arrangement arr;
    CGAL::insert(arr, curves.begin(), curves.end());
    curves.clear();
    curves.shrink_to_fit();
    out.arrangement_faces = arr.number_of_faces();
    out.arrangement_edges = arr.number_of_edges();

    // Walk the faces breadth-first from the unbounded one (winding 0 for everyone). Crossing
    // halfedge h from its left face (CGAL keeps a face on the left of its boundary's
    // halfedges) to its right: an input edge in h's direction has its +1 side on the left.
    for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) f->set_data(UNVISITED);
    std::vector<Windings> windings;
    std::vector<Weight> colors;
    std::deque<Arrangement::Face_handle> queue;
    const Arrangement::Face_handle unbounded = arr.unbounded_face();
    unbounded->set_data(0);
    windings.emplace_back();
    colors.push_back(Weight{});
    queue.push_back(unbounded);
    auto face_weight = [&](const Windings& w, Arrangement::Face_handle g) {
        bool gradient = false;
        for (const auto& [inst, winding] : w)
            gradient =
                gradient || (cuts[inst] && inside_face(flat.instances[inst], winding, scene));
        if (!gradient) return to_weight(face_color(w, flat, scene, {}));
        // A bounded face (the unbounded one has no instance inside): its vertices' mean.
        double sx = 0, sy = 0, n = 0;
        auto first = g->outer_ccb(), h = first;
        do {
            sx += to_double(h->source()->point().x());
            sy += to_double(h->source()->point().y());
            n += 1;
        } while (++h != first);
        return gradient_face_weight(w, flat, scene, cuts, {sx / n, sy / n});
    };
    auto visit_ccb = [&](Arrangement::Ccb_halfedge_circulator first, std::size_t from) {
        auto h = first;
        do {
            const Arrangement::Face_handle g = h->twin()->face();
            if (g->data() == UNVISITED) {
                const int sign = h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? -1 : 1;
                Windings w = apply_crossing(windings[from], h->curve().data(), sign);
                g->set_data(windings.size());
                colors.push_back(face_weight(w, g));
                windings.push_back(std::move(w));
                queue.push_back(g);
            }
        } while (++h != first);
    };
    while (!queue.empty()) {
        const Arrangement::Face_handle f = queue.front();
        queue.pop_front();
        const std::size_t from = f->data();
        if (!f->is_unbounded()) visit_ccb(f->outer_ccb(), from);
        for (auto hole = f->holes_begin(); hole != f->holes_end(); ++hole) visit_ccb(*hole, from);
        // The windings of a face are needed only until its neighbours are discovered.
        Windings().swap(windings[from]);
    }

    // Boundaries: edges between faces of different colour, oriented left to right; the face
    // on the left of a left-to-right halfedge is below it in texture space (v down).
    struct Boundary {
        Arrangement::Halfedge_handle h;  // left to right
        Weight w;
    };
    std::vector<Boundary> bounds;
    std::unordered_map<const void*, std::size_t> bound_of;  // either halfedge -> index
    for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
        Arrangement::Halfedge_handle h = e;
        if (h->direction() != CGAL::ARR_LEFT_TO_RIGHT) h = h->twin();
        const Weight& below = colors[h->face()->data()];
        const Weight& above = colors[h->twin()->face()->data()];
        if (below == above) continue;
        Weight w;
        for (std::size_t c = 0; c < w.size(); ++c) w[c] = above[c] - below[c];
        bound_of[&*h] = bounds.size();
        bound_of[&*h->twin()] = bounds.size();
        bounds.push_back({h, w});
    }
    // Collinear boundary edges of one weight meeting at a vertex that no other boundary
    // touches are one segment (the arrangement splits edges wherever any input vertex lies,
    // e.g. where abutting shapes meet): merge such chains, exactly.
    std::vector<std::size_t> parent(bounds.size());
    for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
    auto root = [&](std::size_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    };
    for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
        if (v->is_isolated()) continue;
        std::size_t found[2] = {0, 0};
        int n = 0;
        auto first = v->incident_halfedges(), h = first;
        do {
            const auto it = bound_of.find(&*h);
            if (it != bound_of.end()) {
                if (n < 2) found[n] = it->second;
                ++n;
            }
        } while (++h != first);
        if (n != 2) continue;
        const Boundary& a = bounds[found[0]];
        const Boundary& b = bounds[found[1]];
        if (a.w != b.w) continue;
        const Point& pa =
            a.h->source()->point() == v->point() ? a.h->target()->point() : a.h->source()->point();
        const Point& pb =
            b.h->source()->point() == v->point() ? b.h->target()->point() : b.h->source()->point();
        if (!CGAL::collinear(pa, v->point(), pb)) continue;
        parent[root(found[0])] = root(found[1]);
    }
    std::vector<std::pair<Point, Point>> extent(bounds.size());
    std::vector<bool> seen(bounds.size(), false);
    for (std::size_t i = 0; i < bounds.size(); ++i) {
        const std::size_t r = root(i);
        const Point& s = bounds[i].h->source()->point();
        const Point& t = bounds[i].h->target()->point();
        if (!seen[r]) {
            seen[r] = true;
            extent[r] = {s, t};
            continue;
        }
        if (CGAL::compare_xy(s, extent[r].first) == CGAL::SMALLER) extent[r].first = s;
        if (CGAL::compare_xy(t, extent[r].second) == CGAL::LARGER) extent[r].second = t;
    }
    for (std::size_t i = 0; i < bounds.size(); ++i) {
        if (root(i) != i) continue;
        const ColourEdge ce{to_double(extent[i].first.x()), to_double(extent[i].first.y()),
                            to_double(extent[i].second.x()), to_double(extent[i].second.y()),
                            bounds[i].w};
        if (!(ce.x1 > ce.x0)) continue;  // vertical (or rounded to it): no segment needed
        out.edges.push_back(ce);
    }
    std::sort(out.edges.begin(), out.edges.end(), [](const ColourEdge& a, const ColourEdge& b) {
        if (a.x0 != b.x0) return a.x0 < b.x0;
        if (a.y0 != b.y0) return a.y0 < b.y0;
        if (a.x1 != b.x1) return a.x1 < b.x1;
        if (a.y1 != b.y1) return a.y1 < b.y1;
        return a.w < b.w;
    });
    return out;
}

}  // namespace areal::packer::vector
