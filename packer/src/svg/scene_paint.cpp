// The SceneBuilder's shapes: an element's path filled and stroked into scene shapes, with
// its paints resolved (colours, currentColor, gradients, fallbacks) and opacity folded in
// or made a layer.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ring_clip.hpp"
#include "scene_builder.hpp"
#include "scene_colour.hpp"
#include "shapes.hpp"
#include "stroke.hpp"
#include "svg_error.hpp"

namespace areal::packer::svg {

namespace {

constexpr double MAX_COORDINATE = 1e300;

double resolve_length(const StyleLength& l, double diagonal) {
    return l.percent ? l.value / 100 * diagonal : l.value;
}

BoundingBox user_bbox(const Path& path, double tol, std::uint64_t max_points, std::uint32_t line) {
    // A separate budget: the box is a by-product, bounded by the same limit.
    PointBudget budget(max_points);
    BoundingBox b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity()};
    for (const SubPath& s : path.subpaths) {
        const FlatPolyline f = flatten_subpath(s, Affine(), tol, budget, line);
        for (const Vec2& p : f.points) {
            b.x0 = std::min(b.x0, p.x), b.y0 = std::min(b.y0, p.y);
            b.x1 = std::max(b.x1, p.x), b.y1 = std::max(b.y1, p.y);
        }
    }
    return b;
}

}  // namespace

bool SceneBuilder::resolve(const Paint& paint, const ComputedStyle& style, double opacity,
                           const Path& path, const Context& c, std::uint32_t line,
                           ScenePaint& out) {
    Paint::Kind kind = paint.kind;
    EncodedColour colour = paint.colour;
    if (kind == Paint::Kind::url) {
        const auto it = m_ids.find(paint.url);
        const std::string target = it == m_ids.end() ? std::string() : svg_local_name(it->second);
        if (target == "linearGradient" || target == "radialGradient") {
            GradientContext g;
            g.ids = &m_ids;
            g.viewport_width = c.viewport.width;
            g.viewport_height = c.viewport.height;
            g.warn = [this](std::uint32_t l, const std::string& m) { warn(l, m); };
            g.line_of = [this](const pugi::xml_node& n) { return m_doc.line_of(n); };
            const double sigma = c.ctm.max_stretch();
            const double tol = sigma > 0 ? m_options.flatten_tolerance / sigma : 1.0;
            const ResolvedPaint r = resolve_gradient(
                it->second, user_bbox(path, tol, m_options.max_points, line), c.ctm, opacity, g);
            if (r.kind == ResolvedPaint::Kind::none) return false;
            if (r.kind == ResolvedPaint::Kind::solid) {
                out.kind = ScenePaint::Kind::solid;
                out.color = r.colour;
                return out.color.a > 0;
            }
            out.kind = ScenePaint::Kind::gradient;
            out.gradient = std::uint32_t(m_scene.gradients.size());
            m_scene.gradients.push_back(r.gradient);
            return true;
        }
        warn(line,
             it == m_ids.end()
                 ? "paint server '#" + paint.url.substr(0, 64) + "' not found; using the fallback"
                 : "<" + target + "> paint is not supported; using the fallback");
        kind = paint.fallback_kind == Paint::Kind::url ? Paint::Kind::none : paint.fallback_kind;
        colour = paint.fallback_colour;
    }
    if (kind == Paint::Kind::none) return false;
    if (kind == Paint::Kind::current_colour) colour = style.colour;
    out.kind = ScenePaint::Kind::solid;
    out.color = linear_premultiplied(colour, opacity);
    return out.color.a > 0;
}

void SceneBuilder::shape(const std::string& name, const pugi::xml_node& element, const Context& c) {
    const std::uint32_t line = m_doc.line_of(element);
    const ShapeResult r =
        shape_path(name, element, c.viewport.width, c.viewport.height,
                   std::size_t(std::min<std::uint64_t>(m_budget.remaining(), SIZE_MAX)));
    if (!r.error.empty()) warn(line, "<" + name + ">: " + r.error);
    if (r.path.subpaths.empty() || !c.style.visible || c.style.opacity == 0) return;
    const ComputedStyle& s = c.style;
    const double diagonal = std::sqrt(
        (c.viewport.width * c.viewport.width + c.viewport.height * c.viewport.height) / 2);
    const bool fills = r.fillable && s.fill.kind != Paint::Kind::none;
    const bool strokes =
        s.stroke.kind != Paint::Kind::none && resolve_length(s.stroke_width, diagonal) > 0;
    // SVG 1.1 14.5: opacity composes the element as a group; with one painted part that is
    // the same as folding it into the paint, with two the overlap needs a layer.
    std::uint32_t layer = c.layer;
    double folded = s.opacity;
    if (fills && strokes && s.opacity < 1) {
        layer = new_layer(c.layer, s.opacity);
        warn_linear_compositing(s, true, line);
        folded = 1;
    }
    try {
        ScenePaint paint;
        if (fills && resolve(s.fill, s, s.fill_opacity * folded, r.path, c, line, paint))
            emit_fill(r.path, paint, c, layer, line);
        if (strokes && resolve(s.stroke, s, s.stroke_opacity * folded, r.path, c, line, paint))
            emit_stroke(r.path, paint, c, layer, line);
    } catch (const SvgOverflow& e) {
        warn(line, "<" + name + ">: " + e.what() + "; shape skipped");
    }
}

void SceneBuilder::emit_fill(const Path& path, const ScenePaint& paint, const Context& c,
                             std::uint32_t layer, std::uint32_t line) {
    std::vector<SceneRing> rings;
    for (const SubPath& s : path.subpaths) {
        const FlatPolyline f =
            flatten_subpath(s, c.ctm, m_options.flatten_tolerance, m_budget, line);
        SceneRing ring;
        ring.reserve(f.points.size());
        for (const Vec2& p : f.points) ring.push_back({p.x, p.y});
        rings.push_back(std::move(ring));
    }
    warn_linear_compositing(c.style, translucent(paint), line);
    add_shape(std::move(rings), c.style.fill_rule, paint, layer, line);
}

bool SceneBuilder::translucent(const ScenePaint& paint) const {
    if (paint.kind == ScenePaint::Kind::solid) return paint.color.a < 1;
    const SceneGradient& g = m_scene.gradients.at(paint.gradient);
    bool any = g.opacity < 1;
    for (const SceneGradientStop& s : g.stops) any = any || s.color.a < 1;
    return any;
}

void SceneBuilder::emit_stroke(const Path& path, const ScenePaint& paint, const Context& c,
                               std::uint32_t layer, std::uint32_t line) {
    const ComputedStyle& s = c.style;
    const double diagonal = std::sqrt(
        (c.viewport.width * c.viewport.width + c.viewport.height * c.viewport.height) / 2);
    StrokeGeometry g;
    g.width = resolve_length(s.stroke_width, diagonal);
    g.cap = s.linecap;
    g.join = s.linejoin;
    g.miterlimit = s.miterlimit;
    double dash_sum = 0;
    for (const StyleLength& d : s.dasharray) {
        g.dashes.push_back(resolve_length(d, diagonal));
        dash_sum += g.dashes.back();
    }
    if (g.dashes.size() % 2 == 1) g.dashes.insert(g.dashes.end(), g.dashes.begin(), g.dashes.end());
    if (!(dash_sum > 0) || !std::isfinite(dash_sum)) g.dashes.clear();  // SVG: solid
    g.dash_offset = resolve_length(s.dashoffset, diagonal);
    // The outline is built in user space and mapped afterwards; lengths there are at most
    // sigma = max_stretch times longer, and the stroke's error is the centreline's plus the
    // round joins' (stroke.hpp), so each gets half the tolerance.
    const double sigma = c.ctm.max_stretch();
    if (!(sigma > 0)) return;  // the whole plane collapses to a point: no area
    if (!std::isfinite(sigma)) throw SvgOverflow(line, "the transform overflows");
    const double tol = m_options.flatten_tolerance / (2 * sigma);
    std::vector<std::vector<Vec2>> user_rings;
    for (const SubPath& sp : path.subpaths) {
        const FlatPolyline f = flatten_subpath(sp, Affine(), tol, m_budget, line);
        if (g.dashes.empty()) {
            stroke_polyline(f, g, tol, m_budget, line, user_rings);
            continue;
        }
        for (const FlatPolyline& d : dash_polyline(f, g.dashes, g.dash_offset, m_budget, line))
            stroke_polyline(d, g, tol, m_budget, line, user_rings);
    }
    // The user-space rings wind negatively (stroke.hpp); a map with positive determinant
    // keeps that, so reverse them to hand over positively wound pieces.
    const bool reverse = c.ctm.det() > 0;
    std::vector<SceneRing> rings;
    rings.reserve(user_rings.size());
    for (std::vector<Vec2>& u : user_rings) {
        if (reverse) std::reverse(u.begin(), u.end());
        SceneRing ring;
        ring.reserve(u.size());
        for (const Vec2& p : u) {
            const Vec2 t = c.ctm.apply(p);
            ring.push_back({t.x, t.y});
        }
        rings.push_back(std::move(ring));
    }
    warn_linear_compositing(c.style, translucent(paint), line);
    add_shape(std::move(rings), FillRule::nonzero, paint, layer, line);
}

void SceneBuilder::add_shape(std::vector<SceneRing> rings, FillRule rule, const ScenePaint& paint,
                             std::uint32_t layer, std::uint32_t line) {
    SceneShape shape;
    for (SceneRing& ring : rings) {
        for (const ScenePoint& p : ring)
            if (!(std::fabs(p.x) <= MAX_COORDINATE) || !(std::fabs(p.y) <= MAX_COORDINATE))
                throw SvgOverflow(line, "coordinates overflow after transforms");
        bound_ring(ring);
        // Fewer than three points enclose no area under either rule.
        if (ring.size() >= 3) shape.rings.push_back(std::move(ring));
    }
    if (shape.rings.empty()) return;
    shape.rule = rule;
    shape.paint = paint;
    shape.source_line = line;
    m_scene.layers[layer].items.push_back(
        {SceneItem::Kind::shape, std::uint32_t(m_scene.shapes.size())});
    m_scene.shapes.push_back(std::move(shape));
}

}  // namespace areal::packer::svg
