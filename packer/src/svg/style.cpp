#include "style.hpp"

#include <algorithm>
#include <cstring>

#include "length.hpp"
#include "number_scan.hpp"

namespace areal::packer::svg {

namespace {

std::string lower_trimmed(std::string_view s) {
    std::string r(trim(s));
    for (char& c : r) c = (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;
    return r;
}

bool parse_opacity(std::string_view text, double& out) {
    NumberScanner s(trim(text));
    double v = 0;
    if (!s.number(v)) return false;
    if (s.peek() == '%') {
        v /= 100;
        s.advance();
    }
    if (!s.at_end()) return false;
    out = std::min(1.0, std::max(0.0, v));
    return true;
}

bool parse_style_length(std::string_view text, StyleLength& out, bool allow_negative) {
    Length l;
    if (!parse_length(text, l) || (!allow_negative && l.value < 0)) return false;
    out = {l.value, l.percent};
    return true;
}

bool parse_dasharray(std::string_view text, std::vector<StyleLength>& out) {
    if (lower_trimmed(text) == "none") {
        out.clear();
        return true;
    }
    std::vector<StyleLength> values;
    std::string item;
    const std::string t(text);
    std::size_t i = 0;
    while (i <= t.size()) {
        if (i == t.size() || t[i] == ',' || is_svg_space(t[i])) {
            if (!trim(item).empty()) {
                StyleLength l;
                if (!parse_style_length(item, l, false)) return false;
                values.push_back(l);
            } else if (i < t.size() && t[i] == ',' && values.empty()) {
                return false;
            }
            item.clear();
        } else {
            item += t[i];
        }
        ++i;
    }
    if (values.empty()) return false;
    out = std::move(values);
    return true;
}

/// auto | sRGB | linearRGB (lower-cased); "auto" leaves the choice to the renderer: sRGB.
bool parse_color_interpolation(const std::string& v, bool& linear_rgb) {
    if (v != "auto" && v != "srgb" && v != "linearrgb") return false;
    linear_rgb = v == "linearrgb";
    return true;
}

/// Sets one property; false if the value is invalid (the declaration is then ignored).
/// `known` says whether `name` is a property this front end models.
bool apply(const std::string& name, const std::string& raw, ComputedStyle& s,
           const ComputedStyle& parent, bool& known) {
    known = true;
    const std::string v = lower_trimmed(raw);
    const bool inherit = v == "inherit";
    if (name == "fill") return inherit ? (s.fill = parent.fill, true) : parse_paint(raw, s.fill);
    if (name == "stroke")
        return inherit ? (s.stroke = parent.stroke, true) : parse_paint(raw, s.stroke);
    if (name == "fill-opacity")
        return inherit ? (s.fill_opacity = parent.fill_opacity, true)
                       : parse_opacity(v, s.fill_opacity);
    if (name == "stroke-opacity")
        return inherit ? (s.stroke_opacity = parent.stroke_opacity, true)
                       : parse_opacity(v, s.stroke_opacity);
    if (name == "opacity")
        return inherit ? (s.opacity = parent.opacity, true) : parse_opacity(v, s.opacity);
    if (name == "stop-opacity")
        return inherit ? (s.stop_opacity = parent.stop_opacity, true)
                       : parse_opacity(v, s.stop_opacity);
    if (name == "fill-rule") {
        if (inherit) s.fill_rule = parent.fill_rule;
        else if (v == "nonzero") s.fill_rule = FillRule::nonzero;
        else if (v == "evenodd") s.fill_rule = FillRule::evenodd;
        else return false;
        return true;
    }
    if (name == "stroke-width")
        return inherit ? (s.stroke_width = parent.stroke_width, true)
                       : parse_style_length(v, s.stroke_width, false);
    if (name == "stroke-dashoffset")
        return inherit ? (s.dashoffset = parent.dashoffset, true)
                       : parse_style_length(v, s.dashoffset, true);
    if (name == "stroke-dasharray")
        return inherit ? (s.dasharray = parent.dasharray, true) : parse_dasharray(v, s.dasharray);
    if (name == "stroke-miterlimit") {
        double m = 0;
        if (inherit) return s.miterlimit = parent.miterlimit, true;
        if (!parse_number(v, m) || m < 1) return false;
        s.miterlimit = m;
        return true;
    }
    if (name == "stroke-linecap") {
        if (inherit) s.linecap = parent.linecap;
        else if (v == "butt") s.linecap = LineCap::butt;
        else if (v == "round") s.linecap = LineCap::round;
        else if (v == "square") s.linecap = LineCap::square;
        else return false;
        return true;
    }
    if (name == "stroke-linejoin") {
        if (inherit) s.linejoin = parent.linejoin;
        // SVG 2's miter-clip and arcs degrade to miter, as SVG 2 allows for renderers
        // without them.
        else if (v == "miter" || v == "miter-clip" || v == "arcs") s.linejoin = LineJoin::miter;
        else if (v == "round") s.linejoin = LineJoin::round;
        else if (v == "bevel") s.linejoin = LineJoin::bevel;
        else return false;
        return true;
    }
    if (name == "color") {
        if (inherit || v == "currentcolor") return s.colour = parent.colour, true;
        return parse_colour(raw, s.colour);
    }
    if (name == "stop-color") {
        if (inherit) return s.stop_colour = parent.stop_colour, true;
        if (v == "currentcolor") return s.stop_colour = s.colour, true;
        return parse_colour(raw, s.stop_colour);
    }
    if (name == "visibility") {
        if (inherit) s.visible = parent.visible;
        else if (v == "visible") s.visible = true;
        else if (v == "hidden" || v == "collapse") s.visible = false;
        else return false;
        return true;
    }
    if (name == "color-interpolation") {
        if (inherit) return s.linear_rgb = parent.linear_rgb, true;
        return parse_color_interpolation(v, s.linear_rgb);
    }
    if (name == "display") {
        s.display_none = inherit ? parent.display_none : v == "none";
        return true;
    }
    known = false;
    return true;
}

/// Properties that change rendering but that this front end does not model: a warning
/// (an error under --strict) unless their value is the no-op "none"/"auto"/"normal".
bool unsupported_property(const std::string& name) {
    static const char* const NAMES[] = {"clip-path",     "mask",         "filter",
                                        "marker",        "marker-start", "marker-mid",
                                        "marker-end",    "paint-order",  "mix-blend-mode",
                                        "vector-effect", "isolation"};
    for (const char* n : NAMES)
        if (name == n) return true;
    return false;
}

void declare(const std::string& name, const std::string& value, ComputedStyle& s,
             const ComputedStyle& parent, const WarnFunction& warn) {
    bool known = false;
    if (!apply(name, value, s, parent, known)) {
        warn("invalid value '" + value.substr(0, 64) + "' for " + name + "; ignored");
        return;
    }
    if (!known && unsupported_property(name)) {
        const std::string v = lower_trimmed(value);
        if (v != "none" && v != "auto" && v != "normal" && v != "fill" && v != "isolate" &&
            !(name == "paint-order" && (v == "fill stroke" || v == "fill stroke markers")))
            warn(name + " is not supported; ignored");
    }
}

/// The declarations of a style attribute ("a: b; c: d"), comments and !important removed.
std::vector<std::pair<std::string, std::string>> style_declarations(const std::string& text) {
    std::string t;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text.compare(i, 2, "/*") == 0) {
            const std::size_t e = text.find("*/", i + 2);
            if (e == std::string::npos) break;
            i = e + 1;
        } else {
            t += text[i];
        }
    }
    std::vector<std::pair<std::string, std::string>> out;
    std::size_t start = 0;
    int depth = 0;
    for (std::size_t i = 0; i <= t.size(); ++i) {
        if (i < t.size() && t[i] == '(') ++depth;
        if (i < t.size() && t[i] == ')' && depth > 0) --depth;
        if (i == t.size() || (t[i] == ';' && depth == 0)) {
            const std::string decl = t.substr(start, i - start);
            start = i + 1;
            const std::size_t colon = decl.find(':');
            if (colon == std::string::npos) continue;
            std::string value(trim(std::string_view(decl).substr(colon + 1)));
            const std::size_t bang = value.find("!important");
            if (bang != std::string::npos)
                value = std::string(trim(std::string_view(value).substr(0, bang)));
            out.emplace_back(lower_trimmed(std::string_view(decl).substr(0, colon)), value);
        }
    }
    return out;
}

}  // namespace

bool parse_paint(const std::string& text, Paint& out) {
    const std::string v = lower_trimmed(text);
    Paint p;
    if (v == "none") {
        p.kind = Paint::Kind::none;
    } else if (v == "currentcolor") {
        p.kind = Paint::Kind::current_colour;
    } else if (v.compare(0, 4, "url(") == 0) {
        const std::string t(trim(text));
        const std::size_t close = t.find(')');
        if (close == std::string::npos) return false;
        std::string ref(trim(std::string_view(t).substr(4, close - 4)));
        if (ref.size() >= 2 && (ref.front() == '"' || ref.front() == '\''))
            ref = ref.substr(1, ref.size() - 2);
        if (ref.empty() || ref[0] != '#') return false;
        p.kind = Paint::Kind::url;
        p.url = ref.substr(1);
        const std::string rest(trim(std::string_view(t).substr(close + 1)));
        if (!rest.empty()) {
            Paint fb;
            if (!parse_paint(rest, fb) || fb.kind == Paint::Kind::url) return false;
            p.fallback_kind = fb.kind;
            p.fallback_colour = fb.colour;
        }
    } else {
        p.kind = Paint::Kind::colour;
        if (!parse_colour(text, p.colour)) return false;
    }
    out = p;
    return true;
}

namespace {
bool is_property(const std::string& name) {
    static const char* const NAMES[] = {"fill",
                                        "stroke",
                                        "fill-opacity",
                                        "stroke-opacity",
                                        "opacity",
                                        "stop-opacity",
                                        "fill-rule",
                                        "stroke-width",
                                        "stroke-dashoffset",
                                        "stroke-dasharray",
                                        "stroke-miterlimit",
                                        "stroke-linecap",
                                        "stroke-linejoin",
                                        "color",
                                        "stop-color",
                                        "visibility",
                                        "display",
                                        "color-interpolation",
                                        "clip-path",
                                        "mask",
                                        "filter",
                                        "marker",
                                        "marker-start",
                                        "marker-mid",
                                        "marker-end",
                                        "paint-order",
                                        "mix-blend-mode",
                                        "vector-effect",
                                        "isolation"};
    for (const char* n : NAMES)
        if (name == n) return true;
    return false;
}
}  // namespace

ComputedStyle compute_style(const pugi::xml_node& element, const ComputedStyle& parent,
                            const WarnFunction& warn) {
    ComputedStyle s = parent;
    const ComputedStyle initial;
    s.opacity = initial.opacity;
    s.display_none = initial.display_none;
    s.stop_colour = initial.stop_colour;
    s.stop_opacity = initial.stop_opacity;
    // `color` first: currentColor in the same element's stop-color refers to it.
    if (const pugi::xml_attribute c = element.attribute("color"))
        declare("color", c.value(), s, parent, warn);
    for (const pugi::xml_attribute& a : element.attributes()) {
        const std::string name = a.name();
        if (name == "color" || !is_property(name)) continue;
        declare(name, a.value(), s, parent, warn);
    }
    if (const pugi::xml_attribute st = element.attribute("style")) {
        const auto decls = style_declarations(st.value());
        for (const auto& d : decls)
            if (d.first == "color") declare(d.first, d.second, s, parent, warn);
        for (const auto& d : decls)
            if (d.first != "color" && is_property(d.first))
                declare(d.first, d.second, s, parent, warn);
    }
    return s;
}

}  // namespace areal::packer::svg

namespace areal::packer::svg {

bool linear_rgb_interpolation(const pugi::xml_node& element) {
    // Up the document tree to the first element whose own declaration decides: the same
    // precedence as compute_style (the style attribute's last valid declaration, else the
    // presentation attribute; "inherit" or nothing defers to the parent), for one inherited
    // property, without computing the rest.
    enum class Said { nothing, inherit, value };
    auto said = [](const std::string& raw, bool& linear) {
        const std::string v = lower_trimmed(raw);
        if (v == "inherit") return Said::inherit;
        return parse_color_interpolation(v, linear) ? Said::value : Said::nothing;
    };
    for (pugi::xml_node n = element; n && n.type() == pugi::node_element; n = n.parent()) {
        bool linear = false;
        Said decl = Said::nothing;
        if (const pugi::xml_attribute st = n.attribute("style")) {
            for (const auto& d : style_declarations(st.value())) {
                if (d.first != "color-interpolation") continue;
                bool l = false;
                const Said k = said(d.second, l);
                if (k != Said::nothing) decl = k, linear = l;
            }
        }
        if (decl == Said::nothing)
            if (const pugi::xml_attribute a = n.attribute("color-interpolation"))
                decl = said(a.value(), linear);
        if (decl == Said::value) return linear;
    }
    return false;
}

}  // namespace areal::packer::svg
