#include "shapes.hpp"

#include <cmath>

#include "length.hpp"
#include "number_scan.hpp"
#include "path_data.hpp"

namespace areal::packer::svg {

namespace {

/// An attribute as a user length; `present` false when absent or invalid.
double length_attr(const pugi::xml_node& e, const char* name, double reference, bool& present,
                   std::string& error) {
    present = false;
    const pugi::xml_attribute a = e.attribute(name);
    if (!a) return 0;
    Length l;
    if (!parse_length(a.value(), l)) {
        error = std::string("invalid ") + name + " '" + std::string(a.value()).substr(0, 32) + "'";
        return 0;
    }
    present = true;
    return l.resolve(reference);
}

double length_attr(const pugi::xml_node& e, const char* name, double reference,
                   std::string& error) {
    bool present = false;
    return length_attr(e, name, reference, present, error);
}

void rect(const pugi::xml_node& e, double vw, double vh, ShapeResult& r) {
    const double x = length_attr(e, "x", vw, r.error), y = length_attr(e, "y", vh, r.error);
    const double w = length_attr(e, "width", vw, r.error),
                 h = length_attr(e, "height", vh, r.error);
    if (w < 0 || h < 0) r.error = "negative rect width or height";
    if (!(w > 0) || !(h > 0)) return;
    // SVG 1.1 9.2: an absent (or invalid/negative) rx takes ry's value and vice versa,
    // then each is clamped to half the side.
    bool has_rx = false, has_ry = false;
    double rx = length_attr(e, "rx", vw, has_rx, r.error),
           ry = length_attr(e, "ry", vh, has_ry, r.error);
    if (has_rx && rx < 0) has_rx = false;
    if (has_ry && ry < 0) has_ry = false;
    if (!has_rx) rx = has_ry ? ry : 0;
    if (!has_ry) ry = has_rx ? rx : 0;
    rx = std::min(rx, w / 2);
    ry = std::min(ry, h / 2);
    PathBuilder b;
    b.move_to({x + rx, y});
    b.line_to({x + w - rx, y});
    if (rx > 0 && ry > 0) b.arc_to(rx, ry, 0, false, true, {x + w, y + ry});
    b.line_to({x + w, y + h - ry});
    if (rx > 0 && ry > 0) b.arc_to(rx, ry, 0, false, true, {x + w - rx, y + h});
    b.line_to({x + rx, y + h});
    if (rx > 0 && ry > 0) b.arc_to(rx, ry, 0, false, true, {x, y + h - ry});
    b.line_to({x, y + ry});
    if (rx > 0 && ry > 0) b.arc_to(rx, ry, 0, false, true, {x + rx, y});
    b.close();
    r.path = b.take();
}

void ellipse(double cx, double cy, double rx, double ry, ShapeResult& r) {
    if (!(rx > 0) || !(ry > 0)) return;
    // SVG 1.1 9.3/9.4: from (cx + rx, cy), clockwise on screen (increasing angle, y down).
    constexpr double TWO_PI = 6.283185307179586476925;
    PathBuilder b;
    b.move_to({cx + rx, cy});
    b.arc_centre({cx, cy}, {rx, 0}, {0, ry}, 0, TWO_PI, {cx + rx, cy});
    b.close();
    r.path = b.take();
}

void points(const pugi::xml_node& e, bool close, std::size_t max_segments, ShapeResult& r) {
    NumberScanner s(e.attribute("points").value());
    PathBuilder b;
    s.skip_space();
    while (!s.at_end()) {
        double x = 0, y = 0;
        if (!s.number(x)) {
            r.error = "bad number in points";
            break;
        }
        s.skip_comma_space();
        if (!s.number(y)) {
            r.error = "odd number of coordinates or bad number in points";
            break;
        }
        if (b.segments() >= max_segments) {
            r.error = "more points than the point limit allows";
            break;
        }
        if (b.has_current()) b.line_to({x, y});
        else b.move_to({x, y});
        s.skip_comma_space();
    }
    if (close && b.has_current()) b.close();
    r.path = b.take();
}

}  // namespace

ShapeResult shape_path(const std::string& name, const pugi::xml_node& e, double vw, double vh,
                       std::size_t max_segments) {
    ShapeResult r;
    const double diag = std::sqrt((vw * vw + vh * vh) / 2);
    if (name == "path") {
        PathDataResult p = parse_path_data(e.attribute("d").value(), max_segments);
        if (!p.error.empty())
            r.error = "path data error at character " + std::to_string(p.error_offset + 1) + ": " +
                      p.error + "; drawn up to the error";
        r.path = std::move(p.path);
    } else if (name == "rect") {
        rect(e, vw, vh, r);
    } else if (name == "circle") {
        const double rad = length_attr(e, "r", diag, r.error);
        if (rad < 0) r.error = "negative circle radius";
        ellipse(length_attr(e, "cx", vw, r.error), length_attr(e, "cy", vh, r.error), rad, rad, r);
    } else if (name == "ellipse") {
        const double rx = length_attr(e, "rx", vw, r.error), ry = length_attr(e, "ry", vh, r.error);
        if (rx < 0 || ry < 0) r.error = "negative ellipse radius";
        ellipse(length_attr(e, "cx", vw, r.error), length_attr(e, "cy", vh, r.error), rx, ry, r);
    } else if (name == "line") {
        PathBuilder b;
        b.move_to({length_attr(e, "x1", vw, r.error), length_attr(e, "y1", vh, r.error)});
        b.line_to({length_attr(e, "x2", vw, r.error), length_attr(e, "y2", vh, r.error)});
        r.path = b.take();
        r.fillable = false;
    } else if (name == "polyline" || name == "polygon") {
        points(e, name == "polygon", max_segments, r);
    }
    return r;
}

}  // namespace areal::packer::svg
