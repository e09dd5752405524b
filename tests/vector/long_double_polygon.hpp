// Test support: polygons in long double, for references that share nothing with the packer
// or the runtime: the shoelace area and Sutherland-Hodgman clipping to a half-plane.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace areal::vtest::ld {

struct P {
    long double x, y;
};

/// The enclosed area of a simple polygon (either orientation).
inline long double shoelace(const std::vector<P>& poly) {
    long double twice = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const P& a = poly[i];
        const P& b = poly[(i + 1) % poly.size()];
        twice += a.x * b.y - b.x * a.y;
    }
    return std::fabs(twice) / 2;
}

/// Clips to one half-plane keep(p) >= 0 (keep affine), with the crossing on the line
/// keep = 0.
template <class Keep>
std::vector<P> clip(const std::vector<P>& in, Keep keep) {
    std::vector<P> out;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const P& a = in[i];
        const P& b = in[(i + 1) % in.size()];
        const long double ka = keep(a), kb = keep(b);
        if (ka >= 0) out.push_back(a);
        if ((ka >= 0) != (kb >= 0)) {
            const long double t = ka / (ka - kb);
            out.push_back({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t});
        }
    }
    return out;
}

}  // namespace areal::vtest::ld
