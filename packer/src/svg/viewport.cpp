#include "viewport.hpp"

#include <algorithm>
#include <string>

#include "number_scan.hpp"

namespace areal::packer::svg {

bool parse_view_box(std::string_view text, ViewBox& out) {
    NumberScanner s(text);
    double v[4];
    s.skip_space();
    for (int i = 0; i < 4; ++i) {
        if (i > 0) s.skip_comma_space();
        if (!s.number(v[i])) return false;
    }
    s.skip_space();
    if (!s.at_end()) return false;
    out = {v[0], v[1], v[2], v[3]};
    return true;
}

bool parse_aspect_ratio(std::string_view text, AspectRatio& out) {
    std::string words[3];
    int n = 0;
    std::string t(trim(text));
    std::size_t i = 0;
    while (i < t.size()) {
        while (i < t.size() && is_svg_space(t[i])) ++i;
        std::string w;
        while (i < t.size() && !is_svg_space(t[i])) w += t[i++];
        if (w.empty()) break;
        if (n == 3) return false;
        words[n++] = w;
    }
    int k = 0;
    if (k < n && words[k] == "defer") ++k;
    if (k >= n) return false;
    AspectRatio r;
    const std::string& align = words[k++];
    if (align == "none") {
        r.none = true;
    } else {
        if (align.size() != 8 || align[0] != 'x' || align[4] != 'Y') return false;
        auto axis = [](const std::string& a, double& v) {
            if (a == "Min") v = 0;
            else if (a == "Mid") v = 0.5;
            else if (a == "Max") v = 1;
            else return false;
            return true;
        };
        if (!axis(align.substr(1, 3), r.align_x) || !axis(align.substr(5, 3), r.align_y))
            return false;
    }
    if (k < n) {
        if (words[k] == "slice") r.slice = true;
        else if (words[k] != "meet") return false;
        ++k;
    }
    if (k != n) return false;
    out = r;
    return true;
}

Affine view_box_transform(const ViewBox& b, const AspectRatio& ar, double width, double height) {
    double sx = width / b.width, sy = height / b.height;
    if (!ar.none) sx = sy = ar.slice ? std::max(sx, sy) : std::min(sx, sy);
    const double tx = -b.x * sx + (width - b.width * sx) * ar.align_x;
    const double ty = -b.y * sy + (height - b.height * sy) * ar.align_y;
    if (ar.none) return {sx, 0, 0, sy, -b.x * sx, -b.y * sy};
    return {sx, 0, 0, sy, tx, ty};
}

}  // namespace areal::packer::svg
