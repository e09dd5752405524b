#include "area_support.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace areal::packer::svg::test {

double signed_area(const SceneRing& r) {
    double a = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
        const ScenePoint& p = r[i];
        const ScenePoint& q = r[(i + 1) % r.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return a / 2;
}

double signed_area(const SceneShape& s) {
    double a = 0;
    for (const SceneRing& r : s.rings) a += signed_area(r);
    return a;
}

int winding(const SceneShape& s, double x, double y) {
    int w = 0;
    for (const SceneRing& r : s.rings) {
        for (std::size_t i = 0; i < r.size(); ++i) {
            const ScenePoint& a = r[i];
            const ScenePoint& b = r[(i + 1) % r.size()];
            // Upward crossing of the horizontal ray to +x, counted +1 when the point is to
            // the left of the edge; downward, -1 (Sunday's winding number algorithm).
            const double side = (b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y);
            if (a.y <= y) {
                if (b.y > y && side > 0) ++w;
            } else if (b.y <= y && side < 0) {
                --w;
            }
        }
    }
    return w;
}

bool inside(const SceneShape& s, double x, double y) {
    const int w = winding(s, x, y);
    return s.rule == FillRule::nonzero ? w != 0 : (w % 2) != 0;
}

double filled_area(const SceneShape& s, double x0, double y0, double x1, double y1, int n) {
    const double dx = (x1 - x0) / n, dy = (y1 - y0) / n;
    long count = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) count += inside(s, x0 + (i + 0.5) * dx, y0 + (j + 0.5) * dy);
    return double(count) * dx * dy;
}

double scanline_area(const SceneShape& s, double y0, double y1, int n) {
    const double dy = (y1 - y0) / n;
    double total = 0;
    std::vector<std::pair<double, int>> crossings;
    for (int j = 0; j < n; ++j) {
        const double y = y0 + (j + 0.5) * dy;
        crossings.clear();
        for (const SceneRing& r : s.rings) {
            for (std::size_t i = 0; i < r.size(); ++i) {
                const ScenePoint& a = r[i];
                const ScenePoint& b = r[(i + 1) % r.size()];
                if ((a.y <= y) == (b.y <= y)) continue;
                const double x = a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x);
                crossings.emplace_back(x, b.y > a.y ? 1 : -1);
            }
        }
        std::sort(crossings.begin(), crossings.end());
        int w = 0;
        for (std::size_t k = 0; k + 1 < crossings.size(); ++k) {
            w += crossings[k].second;
            const bool in = s.rule == FillRule::nonzero ? w != 0 : (w % 2) != 0;
            if (in) total += (crossings[k + 1].first - crossings[k].first) * dy;
        }
    }
    return total;
}

std::string data_path(const std::string& name) {
    return std::string(AREAL_SVG_DATA_DIR) + "/" + name;
}

}  // namespace areal::packer::svg::test
