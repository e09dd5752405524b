#include "transform_parse.hpp"

#include <cmath>
#include <string>

#include "number_scan.hpp"

namespace areal::packer::svg {

namespace {

constexpr double PI = 3.14159265358979323846;

double radians(double degrees) {
    // Exact quarter turns: rotate(90) must be an exact permutation, not cos(pi/2) = 6e-17.
    const double r = std::fmod(degrees, 360.0);
    if (r == 0) return 0;
    return r * PI / 180;
}
double cos_deg(double degrees) {
    const double r = std::fmod(std::fabs(degrees), 360.0);
    if (r == 90 || r == 270) return 0;
    if (r == 180) return -1;
    return std::cos(radians(degrees));
}
double sin_deg(double degrees) {
    const double r = std::fmod(degrees, 360.0);
    if (r == 0 || r == 180 || r == -180) return 0;
    if (r == 90 || r == -270) return 1;
    if (r == -90 || r == 270) return -1;
    return std::sin(radians(degrees));
}

/// One function's arguments; `count` in [min, max] or false.
bool arguments(NumberScanner& s, double* v, int max, int& count) {
    s.skip_space();
    if (s.peek() != '(') return false;
    s.advance();
    s.skip_space();
    count = 0;
    while (s.peek() != ')') {
        if (count == max || !s.number(v[count])) return false;
        ++count;
        s.skip_comma_space();
    }
    s.advance();
    return true;
}

bool function(const std::string& name, const double* v, int n, Affine& m) {
    if (name == "matrix" && n == 6) {
        m = {v[0], v[1], v[2], v[3], v[4], v[5]};
    } else if (name == "translate" && (n == 1 || n == 2)) {
        m = Affine::translate(v[0], n == 2 ? v[1] : 0);
    } else if (name == "scale" && (n == 1 || n == 2)) {
        m = Affine::scale(v[0], n == 2 ? v[1] : v[0]);
    } else if (name == "rotate" && (n == 1 || n == 3)) {
        const double c = cos_deg(v[0]), s = sin_deg(v[0]);
        const Affine r{c, s, -s, c, 0, 0};
        m = n == 3 ? Affine::translate(v[1], v[2]) * r * Affine::translate(-v[1], -v[2]) : r;
    } else if (name == "skewX" && n == 1) {
        m = {1, 0, std::tan(radians(v[0])), 1, 0, 0};
    } else if (name == "skewY" && n == 1) {
        m = {1, std::tan(radians(v[0])), 0, 1, 0, 0};
    } else {
        return false;
    }
    return true;
}

}  // namespace

bool parse_transform(std::string_view text, Affine& out) {
    NumberScanner s(text);
    Affine total;
    s.skip_space();
    while (!s.at_end()) {
        std::string name;
        while (!s.at_end() &&
               ((s.peek() >= 'a' && s.peek() <= 'z') || (s.peek() >= 'A' && s.peek() <= 'Z'))) {
            name += s.peek();
            s.advance();
        }
        double v[6];
        int n = 0;
        Affine m;
        if (name.empty() || !arguments(s, v, 6, n) || !function(name, v, n, m)) return false;
        total = total * m;
        s.skip_comma_space();
    }
    out = total;
    return true;
}

}  // namespace areal::packer::svg
