#include "colour_parse.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "named_colours.hpp"
#include "number_scan.hpp"

namespace areal::packer::svg {

namespace {

std::string lower(std::string_view s) {
    std::string r(s);
    for (char& c : r) c = (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;
    return r;
}

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

bool parse_hex(std::string_view h, EncodedColour& out) {
    if (h.size() != 3 && h.size() != 4 && h.size() != 6 && h.size() != 8) return false;
    for (char c : h)
        if (hex_digit(c) < 0) return false;
    double ch[4] = {0, 0, 0, 1};
    const bool short_form = h.size() <= 4;
    const std::size_t count = short_form ? h.size() : h.size() / 2;
    for (std::size_t i = 0; i < count; ++i) {
        const int v =
            short_form ? hex_digit(h[i]) * 17 : hex_digit(h[2 * i]) * 16 + hex_digit(h[2 * i + 1]);
        ch[i] = v / 255.0;
    }
    out = {ch[0], ch[1], ch[2], ch[3]};
    return true;
}

double clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }

/// The comma- or space-separated arguments of a functional notation, each a number with an
/// optional '%'; "/" before the last (alpha) in the space syntax.
bool function_arguments(std::string_view body, double* values, bool* percent, int& count) {
    NumberScanner s(body);
    count = 0;
    s.skip_space();
    while (!s.at_end()) {
        if (count == 4) return false;
        if (!s.number(values[count])) return false;
        percent[count] = s.peek() == '%';
        if (percent[count]) s.advance();
        ++count;
        s.skip_space();
        if (s.peek() == ',' || s.peek() == '/') {
            s.advance();
            s.skip_space();
            if (s.at_end()) return false;
        }
    }
    return count >= 3;
}

double hue_to_rgb(double m1, double m2, double h) {
    h -= std::floor(h);
    if (h * 6 < 1) return m1 + (m2 - m1) * h * 6;
    if (h * 2 < 1) return m2;
    if (h * 3 < 2) return m1 + (m2 - m1) * (2.0 / 3 - h) * 6;
    return m1;
}

bool parse_function(const std::string& text, EncodedColour& out) {
    const std::size_t open = text.find('(');
    if (open == std::string::npos || text.back() != ')') return false;
    const std::string name = std::string(trim(std::string_view(text).substr(0, open)));
    double v[4] = {0, 0, 0, 1};
    bool pct[4] = {false, false, false, false};
    int n = 0;
    if (!function_arguments(std::string_view(text).substr(open + 1, text.size() - open - 2), v, pct,
                            n))
        return false;
    const double alpha = n == 4 ? clamp01(pct[3] ? v[3] / 100 : v[3]) : 1.0;
    if (name == "rgb" || name == "rgba") {
        double c[3];
        for (int i = 0; i < 3; ++i) c[i] = clamp01(pct[i] ? v[i] / 100 : v[i] / 255);
        out = {c[0], c[1], c[2], alpha};
        return true;
    }
    if (name == "hsl" || name == "hsla") {
        if (pct[0] || !pct[1] || !pct[2]) return false;
        const double h = v[0] / 360, s = clamp01(v[1] / 100), l = clamp01(v[2] / 100);
        const double m2 = l <= 0.5 ? l * (s + 1) : l + s - l * s, m1 = l * 2 - m2;
        out = {hue_to_rgb(m1, m2, h + 1.0 / 3), hue_to_rgb(m1, m2, h),
               hue_to_rgb(m1, m2, h - 1.0 / 3), alpha};
        return true;
    }
    return false;
}

}  // namespace

bool parse_colour(std::string_view raw, EncodedColour& out) {
    const std::string_view t = trim(raw);
    if (t.empty()) return false;
    if (t[0] == '#') return parse_hex(t.substr(1), out);
    const std::string text = lower(t);
    if (text.find('(') != std::string::npos) return parse_function(text, out);
    if (text == "transparent") {
        out = {0, 0, 0, 0};
        return true;
    }
    const auto* begin = std::begin(NAMED_COLOURS);
    const auto* end = std::end(NAMED_COLOURS);
    const auto* it =
        std::lower_bound(begin, end, text, [](const NamedColour& c, const std::string& k) {
            return std::strcmp(c.name, k.c_str()) < 0;
        });
    if (it == end || text != it->name) return false;
    out = {((it->rgb >> 16) & 0xff) / 255.0, ((it->rgb >> 8) & 0xff) / 255.0,
           (it->rgb & 0xff) / 255.0, 1.0};
    return true;
}

}  // namespace areal::packer::svg
