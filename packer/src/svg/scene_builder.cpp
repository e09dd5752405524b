#include "scene_builder.hpp"

#include <algorithm>
#include <cmath>

#include "length.hpp"
#include "number_scan.hpp"
#include "ring_clip.hpp"
#include "scene_colour.hpp"
#include "shapes.hpp"
#include "stroke.hpp"
#include "svg_error.hpp"
#include "transform_parse.hpp"
#include "viewport.hpp"

namespace areal::packer::svg {

namespace {

bool one_of(const std::string& name, std::initializer_list<const char*> names) {
    for (const char* n : names)
        if (name == n) return true;
    return false;
}

std::string href_of(const pugi::xml_node& n) {
    const pugi::xml_attribute a =
        n.attribute("href") ? n.attribute("href") : n.attribute("xlink:href");
    return std::string(trim(a.value()));
}

}  // namespace

SceneBuilder::SceneBuilder(const XmlDocument& doc, const ParseOptions& options)
    : m_doc(doc), m_options(options), m_budget(options.max_points) {}

void SceneBuilder::warn(std::uint32_t line, const std::string& message) {
    if (m_options.strict) throw SvgError(line, message + " (strict)");
    if (m_scene.warnings.size() < MAX_WARNINGS) m_scene.warnings.push_back({line, message});
    else ++m_dropped_warnings;
}

void SceneBuilder::index_ids() {
    // Iterative pre-order walk: the document may nest deeper than the stack allows.
    const pugi::xml_node root = m_doc.root();
    pugi::xml_node n = root;
    while (n) {
        if (n.type() == pugi::node_element) {
            const pugi::xml_attribute id = n.attribute("id");
            if (id && *id.value()) m_ids.emplace(id.value(), n);  // the first one wins
        }
        if (n.first_child()) {
            n = n.first_child();
            continue;
        }
        while (n && n != root && !n.next_sibling()) n = n.parent();
        if (!n || n == root) break;
        n = n.next_sibling();
    }
}

VectorScene SceneBuilder::build() {
    const pugi::xml_node root = m_doc.root();
    if (svg_local_name(root) != "svg")
        throw SvgError(m_doc.line_of(root),
                       std::string("the root element is <") + root.name() + ">, not <svg>");
    if (!(m_options.flatten_tolerance > 0) || !std::isfinite(m_options.flatten_tolerance))
        throw SvgError(1, "flatten tolerance must be a positive number");
    index_ids();
    m_scene.layers.push_back(SceneLayer{});
    setup_root();
    const std::uint32_t line = m_doc.line_of(root);
    const WarnFunction w = [&](const std::string& m) { warn(line, m); };
    Context c = m_root;
    c.style = compute_style(root, ComputedStyle(), w);
    if (c.style.display_none) return std::move(m_scene);
    if (const pugi::xml_attribute t = root.attribute("transform")) {
        Affine m;
        if (parse_transform(t.value(), m)) c.ctm = c.ctm * m;
        else warn(line, "invalid transform; ignored");
    }
    group(root, c);
    if (m_dropped_warnings > 0)
        m_scene.warnings.push_back({0, std::to_string(m_dropped_warnings) + " more warnings"});
    return std::move(m_scene);
}

void SceneBuilder::setup_root() {
    const pugi::xml_node root = m_doc.root();
    const std::uint32_t line = m_doc.line_of(root);
    ViewBox vb;
    bool has_vb = false;
    if (const pugi::xml_attribute a = root.attribute("viewBox")) {
        has_vb = parse_view_box(a.value(), vb);
        if (!has_vb) warn(line, "invalid viewBox; ignored");
        else if (!(vb.width > 0) || !(vb.height > 0))
            throw SvgError(line, "viewBox width and height must be positive");
    }
    AspectRatio ar;
    if (const pugi::xml_attribute a = root.attribute("preserveAspectRatio"))
        if (!parse_aspect_ratio(a.value(), ar)) warn(line, "invalid preserveAspectRatio; ignored");
    auto size = [&](const char* name, double& out) {
        Length l;
        const pugi::xml_attribute a = root.attribute(name);
        if (!a || std::string(trim(a.value())) == "auto") return false;
        if (!parse_length(a.value(), l)) {
            warn(line, std::string("invalid ") + name + "; ignored");
            return false;
        }
        if (l.percent) return false;  // no containing block: fall back on the viewBox
        out = l.value;
        return true;
    };
    double w = 0, h = 0;
    const bool has_w = size("width", w), has_h = size("height", h);
    if (has_vb) {
        if (!has_w && !has_h) w = vb.width, h = vb.height;
        else if (!has_w) w = h * vb.width / vb.height;
        else if (!has_h) h = w * vb.height / vb.width;
    } else if (!has_w || !has_h) {
        warn(line, "no width/height and no viewBox: using 300 x 150 (the CSS default)");
        if (!has_w) w = 300;
        if (!has_h) h = 150;
    }
    if (!(w > 0) || !(h > 0) || !std::isfinite(w) || !std::isfinite(h))
        throw SvgError(line, "the document's width and height must be positive and finite");
    const Affine inner = has_vb ? view_box_transform(vb, ar, w, h) : Affine();
    m_root.ctm = Affine::scale(1 / w, 1 / h) * inner;
    m_root.viewport = has_vb ? Viewport{vb.width, vb.height} : Viewport{w, h};
    m_scene.extent_width = has_vb ? vb.width : w;
    m_scene.extent_height = has_vb ? vb.height : h;
    constexpr double MAX_PIXELS = 1 << 20;
    if (w > MAX_PIXELS || h > MAX_PIXELS)
        warn(line, "the document's pixel size is clamped to 1048576 for the default render size");
    m_scene.pixel_width = std::uint32_t(std::min(MAX_PIXELS, std::max(1.0, std::round(w))));
    m_scene.pixel_height = std::uint32_t(std::min(MAX_PIXELS, std::max(1.0, std::round(h))));
}

void SceneBuilder::walk_children(const pugi::xml_node& element, const Context& context) {
    for (const pugi::xml_node& child : element.children()) walk(child, context);
}

void SceneBuilder::walk(const pugi::xml_node& element, const Context& parent) {
    if (element.type() != pugi::node_element) return;
    const std::string name = svg_local_name(element);
    if (name.empty()) return;  // foreign namespace (inkscape:, sodipodi:, ...): not rendered
    const std::uint32_t line = m_doc.line_of(element);
    if (parent.depth + 1 > MAX_ELEMENT_DEPTH)
        throw SvgError(
            line, "elements nest deeper than " + std::to_string(MAX_ELEMENT_DEPTH) + " levels");
    // Elements that render only when referenced, or never.
    if (one_of(name, {"defs", "symbol", "linearGradient", "radialGradient", "stop", "title", "desc",
                      "metadata", "clipPath", "mask", "pattern", "marker", "filter", "view",
                      "cursor", "font", "font-face", "color-profile"}))
        return;
    if (one_of(name, {"style", "script"})) {
        warn(line, "<" + name + "> is not supported (no stylesheets or scripts); ignored");
        return;
    }
    const WarnFunction w = [&](const std::string& m) { warn(line, m); };
    Context c = parent;
    c.style = compute_style(element, parent.style, w);
    ++c.depth;
    if (c.style.display_none) return;
    if (const pugi::xml_attribute t = element.attribute("transform")) {
        Affine m;
        if (parse_transform(t.value(), m)) c.ctm = c.ctm * m;
        else warn(line, "invalid transform; ignored");
    }
    if (name == "g" || name == "a") return group(element, c);
    if (name == "svg") return nested_viewport(element, c, pugi::xml_node());
    if (name == "use") return use(element, c);
    if (one_of(name, {"path", "rect", "circle", "ellipse", "line", "polyline", "polygon"}))
        return shape(name, element, c);
    if (name == "switch") return switch_element(element, c);
    if (one_of(name,
               {"text", "tspan", "textPath", "image", "foreignObject", "video", "audio", "canvas",
                "iframe", "animate", "set", "animateMotion", "animateTransform", "feImage"}))
        return warn(line, "<" + name + "> is not supported; skipped");
    warn(line, "unknown element <" + name + ">; skipped");
}

namespace {

/// SVG 1.1 5.8.5: the conditional processing attributes of a <switch> child. No extension
/// is supported; SVG 2 dropped requiredFeatures (always true); systemLanguage matches
/// English, the language the packer's messages use.
bool conditions_hold(const pugi::xml_node& e) {
    if (e.attribute("requiredExtensions")) return false;
    if (const pugi::xml_attribute lang = e.attribute("systemLanguage")) {
        const std::string v = lang.value();
        std::size_t start = 0;
        while (start <= v.size()) {
            std::size_t end = v.find(',', start);
            if (end == std::string::npos) end = v.size();
            const std::string_view tag = trim(std::string_view(v).substr(start, end - start));
            if (tag == "en" || tag.substr(0, 3) == "en-") return true;
            start = end + 1;
        }
        return false;
    }
    return true;
}

}  // namespace

void SceneBuilder::switch_element(const pugi::xml_node& element, Context c) {
    // Renders the first direct child element whose conditions hold (SVG 1.1 5.8.2), as
    // Illustrator's exports need (a foreignObject with requiredExtensions, then the art).
    if (c.style.opacity == 0) return;
    if (c.style.opacity < 1) c.layer = new_layer(c.layer, c.style.opacity);
    if (c.style.opacity < 1) warn_linear_compositing(c.style, true, m_doc.line_of(element));
    m_stack.push_back(element);
    for (const pugi::xml_node& child : element.children()) {
        if (child.type() != pugi::node_element || svg_local_name(child).empty()) continue;
        if (!conditions_hold(child)) continue;
        walk(child, c);
        break;
    }
    m_stack.pop_back();
}

void SceneBuilder::warn_linear_compositing(const ComputedStyle& style, bool translucent,
                                           std::uint32_t line) {
    // SVG 1.1 11.7.1 also asks linearRGB of alpha compositing; only gradients honour it (an
    // opaque element composes the same in either space, so only translucency is reported).
    if (style.linear_rgb && translucent)
        warn(line,
             "color-interpolation: linearRGB is supported on gradients only; this "
             "element is composed in sRGB");
}

std::uint32_t SceneBuilder::new_layer(std::uint32_t parent, double opacity) {
    const std::uint32_t index = std::uint32_t(m_scene.layers.size());
    SceneLayer layer;
    layer.opacity = opacity;
    m_scene.layers.push_back(std::move(layer));
    m_scene.layers[parent].items.push_back({SceneItem::Kind::layer, index});
    return index;
}

void SceneBuilder::group(const pugi::xml_node& element, Context c) {
    if (c.style.opacity == 0) return;  // paints nothing at all
    if (c.style.opacity < 1) c.layer = new_layer(c.layer, c.style.opacity);
    if (c.style.opacity < 1) warn_linear_compositing(c.style, true, m_doc.line_of(element));
    m_stack.push_back(element);
    walk_children(element, c);
    m_stack.pop_back();
}

void SceneBuilder::nested_viewport(const pugi::xml_node& element, Context c,
                                   const pugi::xml_node& use_element) {
    const std::uint32_t line = m_doc.line_of(element);
    auto len = [&](const pugi::xml_node& e, const char* name, double reference, double fallback) {
        Length l;
        if (!e || !e.attribute(name) || !parse_length(e.attribute(name).value(), l))
            return fallback;
        return l.resolve(reference);
    };
    const Viewport& vp = c.viewport;
    double x = 0, y = 0;
    if (!use_element) x = len(element, "x", vp.width, 0), y = len(element, "y", vp.height, 0);
    double w = len(element, "width", vp.width, vp.width),
           h = len(element, "height", vp.height, vp.height);
    w = len(use_element, "width", vp.width, w);
    h = len(use_element, "height", vp.height, h);
    if (!(w > 0) || !(h > 0)) return;  // a zero-size viewport renders nothing
    c.ctm = c.ctm * Affine::translate(x, y);
    c.viewport = {w, h};
    ViewBox vb;
    if (const pugi::xml_attribute a = element.attribute("viewBox")) {
        if (parse_view_box(a.value(), vb) && vb.width > 0 && vb.height > 0) {
            AspectRatio ar;
            if (const pugi::xml_attribute p = element.attribute("preserveAspectRatio"))
                parse_aspect_ratio(p.value(), ar);
            c.ctm = c.ctm * view_box_transform(vb, ar, w, h);
            c.viewport = {vb.width, vb.height};
        } else {
            warn(line, "invalid viewBox; ignored");
        }
    }
    warn(line, "<" + svg_local_name(element) + ">: clipping to its viewport is not applied");
    group(element, c);
}

void SceneBuilder::use(const pugi::xml_node& element, const Context& context) {
    const std::uint32_t line = m_doc.line_of(element);
    const std::string href = href_of(element);
    const auto it = href.size() > 1 && href[0] == '#' ? m_ids.find(href.substr(1)) : m_ids.end();
    if (it == m_ids.end()) {
        warn(line, "<use> references '" + href.substr(0, 64) +
                       "', which is not an element of this document; skipped");
        return;
    }
    if (++m_use_instances > m_options.max_use_instances)
        throw SvgError(line, "more than " + std::to_string(m_options.max_use_instances) +
                                 " <use> instances (ParseOptions::max_use_instances)");
    if (context.use_depth + 1 > m_options.max_use_depth)
        throw SvgError(line, "<use> references nest deeper than " +
                                 std::to_string(m_options.max_use_depth) +
                                 " (ParseOptions::max_use_depth)");
    const pugi::xml_node target = it->second;
    if (std::find(m_stack.begin(), m_stack.end(), target) != m_stack.end() || target == element) {
        warn(line, "<use> of '" + href.substr(0, 64) + "' refers to itself (a cycle); skipped");
        return;
    }
    Context c = context;
    ++c.use_depth;
    Length lx, ly;
    const double x =
        parse_length(element.attribute("x").value(), lx) ? lx.resolve(c.viewport.width) : 0;
    const double y =
        parse_length(element.attribute("y").value(), ly) ? ly.resolve(c.viewport.height) : 0;
    c.ctm = c.ctm * Affine::translate(x, y);
    if (c.style.opacity == 0) return;
    if (c.style.opacity < 1) c.layer = new_layer(c.layer, c.style.opacity);
    if (c.style.opacity < 1) warn_linear_compositing(c.style, true, m_doc.line_of(element));
    m_stack.push_back(element);
    const std::string name = svg_local_name(target);
    if (name == "symbol" || name == "svg") {
        const WarnFunction w = [&](const std::string& m) { warn(m_doc.line_of(target), m); };
        Context t = c;
        t.style = compute_style(target, c.style, w);
        ++t.depth;
        if (!t.style.display_none) nested_viewport(target, t, element);
    } else {
        walk(target, c);
    }
    m_stack.pop_back();
}

}  // namespace areal::packer::svg
