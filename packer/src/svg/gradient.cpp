#include "gradient.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "length.hpp"
#include "number_scan.hpp"
#include "scene_colour.hpp"
#include "style.hpp"
#include "transform_parse.hpp"
#include "xml_document.hpp"

namespace areal::packer::svg {

namespace {

constexpr std::size_t MAX_CHAIN = 32;

std::string href_of(const pugi::xml_node& n) {
    const pugi::xml_attribute a =
        n.attribute("href") ? n.attribute("href") : n.attribute("xlink:href");
    const std::string v(trim(a.value()));
    return v.size() > 1 && v[0] == '#' ? v.substr(1) : std::string();
}

bool is_gradient(const pugi::xml_node& n) {
    const std::string name = svg_local_name(n);
    return name == "linearGradient" || name == "radialGradient";
}

/// The element and the gradients its href chain reaches (cycles and depth cut off).
std::vector<pugi::xml_node> href_chain(const pugi::xml_node& element, const GradientContext& c) {
    std::vector<pugi::xml_node> chain{element};
    while (chain.size() < MAX_CHAIN) {
        const std::string id = href_of(chain.back());
        if (id.empty()) break;
        const auto it = c.ids->find(id);
        if (it == c.ids->end() || !is_gradient(it->second)) break;
        if (std::find(chain.begin(), chain.end(), it->second) != chain.end()) {
            c.warn(c.line_of(element), "gradient href cycle through '" + id + "'; cut");
            break;
        }
        chain.push_back(it->second);
    }
    return chain;
}

/// The attribute from the first element of the chain that has it (empty if none has).
const char* inherited(const std::vector<pugi::xml_node>& chain, const char* name) {
    for (const pugi::xml_node& n : chain)
        if (const pugi::xml_attribute a = n.attribute(name)) return a.value();
    return nullptr;
}

bool has_stops(const pugi::xml_node& n) {
    for (const pugi::xml_node& k : n.children())
        if (svg_local_name(k) == "stop") return true;
    return false;
}

std::vector<SceneGradientStop> stops_of(const std::vector<pugi::xml_node>& chain,
                                        const GradientContext& c) {
    std::vector<SceneGradientStop> out;
    for (const pugi::xml_node& n : chain) {
        if (!has_stops(n)) continue;
        const WarnFunction warn = [&](const std::string& m) { c.warn(c.line_of(n), m); };
        const ComputedStyle gradient_style = compute_style(n, ComputedStyle(), warn);
        double previous = 0;
        for (const pugi::xml_node& k : n.children()) {
            if (svg_local_name(k) != "stop") continue;
            const ComputedStyle s = compute_style(k, gradient_style, warn);
            Length off;
            double offset = 0;
            if (k.attribute("offset") && parse_length(k.attribute("offset").value(), off))
                offset = off.percent ? off.value / 100 : off.value;
            // SVG 1.1 13.2.4: clamp to [0, 1] and to no less than the previous offset.
            offset = std::max(previous, std::min(1.0, std::max(0.0, offset)));
            previous = offset;
            out.push_back({offset, linear_premultiplied(s.stop_colour, s.stop_opacity)});
        }
        break;
    }
    return out;
}

/// A gradient coordinate: a fraction of the bounding box (objectBoundingBox) or a user
/// length, percentages of `reference` (userSpaceOnUse).
double coordinate(const char* text, double fallback, bool bbox_units, double reference) {
    Length l;
    if (!text || !parse_length(text, l)) return fallback;
    if (bbox_units) return l.percent ? l.value / 100 : l.value;
    return l.resolve(reference);
}

}  // namespace

ResolvedPaint resolve_gradient(const pugi::xml_node& element, const BoundingBox& bbox,
                               const Affine& user_to_texture, double opacity,
                               const GradientContext& c) {
    ResolvedPaint out;
    const std::vector<pugi::xml_node> chain = href_chain(element, c);
    SceneGradient g;
    g.stops = stops_of(chain, c);
    g.opacity = opacity;
    // SVG 1.1 11.7.1: the referenced element's own (computed) value, not its template's.
    if (linear_rgb_interpolation(element))
        g.interpolation = SceneGradient::Interpolation::linear_rgb;
    if (g.stops.empty()) return out;  // SVG 1.1 13.2.4: no stops paint nothing
    const auto last_stop = [&]() {
        ResolvedPaint solid;
        solid.kind = ResolvedPaint::Kind::solid;
        const SceneColor s = g.stops.back().color;
        solid.colour = {s.r * opacity, s.g * opacity, s.b * opacity, s.a * opacity};
        return solid;
    };
    if (g.stops.size() == 1) return last_stop();

    const char* units = inherited(chain, "gradientUnits");
    const bool bbox_units = !(units && std::strcmp(units, "userSpaceOnUse") == 0);
    const double w = c.viewport_width, h = c.viewport_height;
    const double diag = std::sqrt((w * w + h * h) / 2);
    Affine to_user;  // gradient space -> user space
    if (bbox_units) {
        const double bw = bbox.x1 - bbox.x0, bh = bbox.y1 - bbox.y0;
        if (!(bw > 0) || !(bh > 0)) return out;  // SVG 1.1 7.11: not rendered
        to_user = {bw, 0, 0, bh, bbox.x0, bbox.y0};
    }
    Affine gt;
    if (const char* t = inherited(chain, "gradientTransform")) {
        if (!parse_transform(t, gt))
            c.warn(c.line_of(element), "invalid gradientTransform; ignored"), gt = Affine();
    }
    to_user = to_user * gt;
    const Affine to_texture = user_to_texture * to_user;
    if (!to_texture.invertible()) return out;  // collapsed: no area to paint
    const Affine inv = to_texture.inverse();
    const double m[6] = {inv.a, inv.b, inv.c, inv.d, inv.e, inv.f};
    std::copy_n(m, 6, g.to_gradient);
    const char* spread = inherited(chain, "spreadMethod");
    if (spread && std::strcmp(spread, "reflect") == 0) g.spread = SceneSpread::reflect;
    else if (spread && std::strcmp(spread, "repeat") == 0) g.spread = SceneSpread::repeat;

    if (svg_local_name(element) == "linearGradient") {
        g.kind = SceneGradient::Kind::linear;
        g.x1 = coordinate(inherited(chain, "x1"), 0, bbox_units, w);
        g.y1 = coordinate(inherited(chain, "y1"), 0, bbox_units, h);
        g.x2 = coordinate(inherited(chain, "x2"), bbox_units ? 1 : w, bbox_units, w);
        g.y2 = coordinate(inherited(chain, "y2"), 0, bbox_units, h);
        if (g.x1 == g.x2 && g.y1 == g.y2) return last_stop();  // SVG 1.1 13.2.2
    } else {
        g.kind = SceneGradient::Kind::radial;
        g.cx = coordinate(inherited(chain, "cx"), bbox_units ? 0.5 : w / 2, bbox_units, w);
        g.cy = coordinate(inherited(chain, "cy"), bbox_units ? 0.5 : h / 2, bbox_units, h);
        g.r = coordinate(inherited(chain, "r"), bbox_units ? 0.5 : diag / 2, bbox_units, diag);
        g.fx = coordinate(inherited(chain, "fx"), g.cx, bbox_units, w);
        g.fy = coordinate(inherited(chain, "fy"), g.cy, bbox_units, h);
        if (g.r < 0) {
            c.warn(c.line_of(element), "negative gradient radius; not painted");
            return out;
        }
        if (g.r == 0) return last_stop();  // SVG 1.1 13.2.3
        // SVG 1.1 13.2.3: a focus outside the circle moves onto it; just inside, so the
        // gradient stays a well-defined (non-degenerate) cone.
        const double fd = std::hypot(g.fx - g.cx, g.fy - g.cy);
        if (fd > g.r * 0.999) {
            const double k = g.r * 0.999 / fd;
            g.fx = g.cx + (g.fx - g.cx) * k;
            g.fy = g.cy + (g.fy - g.cy) * k;
        }
    }
    out.kind = ResolvedPaint::Kind::gradient;
    out.gradient = std::move(g);
    return out;
}

}  // namespace areal::packer::svg
