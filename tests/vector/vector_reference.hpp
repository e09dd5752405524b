// An independent reference for vector scenes: the colour at a point straight from the
// VectorScene (crossing-number winding per ring, fill rule, painter's order, group opacity
// by recursion over the layers), and the exact integral over a polygon by vertical slab
// decomposition in long double: cut the plane at every vertex and every pairwise edge
// crossing, so that inside a slab no edges cross; between consecutive edges of a slab the
// colour is constant (evaluated at the trapezoid's midpoint), and the trapezoid's area is
// exact. It shares no code or idea with the packer (no arrangement, no weighted segments).
#pragma once

#include <areal/packer/vector_scene.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace areal::vtest {

using packer::SceneColor;
using packer::ScenePoint;
using packer::VectorScene;

struct Col {
    long double r = 0, g = 0, b = 0, a = 0;
};

// SVG composes in sRGB-encoded values (color-interpolation: sRGB); scene colours are linear
// premultiplied, so the reference converts each to premultiplied sRGB, composes, and
// converts the result back.
inline long double enc(long double c) {
    if (!(c > 0)) return 0;
    return c <= 0.0031308L ? 12.92L * c : 1.055L * std::pow(c, 1 / 2.4L) - 0.055L;
}
inline long double dec(long double c) {
    if (!(c > 0)) return 0;
    return c <= 0.04045L ? c / 12.92L : std::pow((c + 0.055L) / 1.055L, 2.4L);
}
inline Col to_srgb(const Col& c) {
    if (!(c.a > 0)) return {};
    return {enc(c.r / c.a) * c.a, enc(c.g / c.a) * c.a, enc(c.b / c.a) * c.a, c.a};
}
inline Col to_linear(const Col& c) {
    if (!(c.a > 0)) return {};
    return {dec(c.r / c.a) * c.a, dec(c.g / c.a) * c.a, dec(c.b / c.a) * c.a, c.a};
}

inline Col over(const Col& s, const Col& d) {
    const long double k = 1 - s.a;
    return {s.r + k * d.r, s.g + k * d.g, s.b + k * d.b, s.a + k * d.a};
}

inline long double winding(const packer::SceneRing& ring, long double x, long double y) {
    long double w = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const ScenePoint& p = ring[i];
        const ScenePoint& q = ring[(i + 1) % ring.size()];
        if ((p.y <= y) != (q.y <= y)) {
            const long double t = (y - p.y) / ((long double)q.y - p.y);
            const long double xc = p.x + t * ((long double)q.x - p.x);
            if (xc > x) w += q.y > p.y ? 1 : -1;
        }
    }
    return w;
}

inline bool inside(const packer::SceneShape& s, long double x, long double y) {
    long double w = 0;
    for (const auto& r : s.rings) w += winding(r, x, y);
    const long long wi = std::llround((double)w);
    return s.rule == packer::FillRule::nonzero ? wi != 0 : (wi % 2) != 0;
}

/// A gradient's parameter at a texture point, straight from SVG 1.1 13.2: linear, the
/// projection onto x1,y1 -> x2,y2 in gradient space; radial, the t whose circle (centre
/// f + t (c - f), radius t r) passes through the point, found by bisection (t(p) is the
/// gauge of the circle about the focus: the circle of t contains p iff t >= t(p)).
inline long double gradient_t(const packer::SceneGradient& g, long double x, long double y) {
    const double* m = g.to_gradient;
    const long double gx = m[0] * x + m[2] * y + m[4], gy = m[1] * x + m[3] * y + m[5];
    if (g.kind == packer::SceneGradient::Kind::linear) {
        const long double dx = g.x2 - g.x1, dy = g.y2 - g.y1;
        return ((gx - g.x1) * dx + (gy - g.y1) * dy) / (dx * dx + dy * dy);
    }
    auto contains = [&](long double t) {
        const long double cx = g.fx + t * (g.cx - g.fx), cy = g.fy + t * (g.cy - g.fy);
        return std::hypot(gx - cx, gy - cy) <= t * g.r;
    };
    long double lo = 0, hi = 1;
    while (!contains(hi)) hi *= 2;
    for (int i = 0; i < 200 && hi - lo > 1e-19L * hi; ++i) {
        const long double mid = 0.5L * (lo + hi);
        (contains(mid) ? hi : lo) = mid;
    }
    return 0.5L * (lo + hi);
}

/// The gradient's colour at a point in SVG's composition space (premultiplied sRGB-encoded,
/// stops interpolated premultiplied, the paint's opacity applied). color-interpolation
/// linearRGB (SVG 1.1 11.7.1): the stops are interpolated in linear light, then encoded.
inline Col gradient_color(const packer::SceneGradient& g, long double x, long double y) {
    long double t = gradient_t(g, x, y);
    if (g.spread == packer::SceneSpread::repeat) t -= std::floor(t);
    if (g.spread == packer::SceneSpread::reflect) {
        t = std::fmod(std::fabs(t), 2.0L);
        if (t > 1) t = 2 - t;
    }
    t = std::clamp(t, 0.0L, 1.0L);
    const auto& st = g.stops;
    const bool linear = g.interpolation == packer::SceneGradient::Interpolation::linear_rgb;
    auto enc_stop = [&](std::size_t k) {
        const SceneColor& c = st[k].color;
        return linear ? Col{c.r, c.g, c.b, c.a} : to_srgb({c.r, c.g, c.b, c.a});
    };
    Col c = enc_stop(st.size() - 1);
    if (t < st[0].offset) c = enc_stop(0);
    for (std::size_t k = 0; k + 1 < st.size(); ++k) {
        const long double a = st[k].offset, b = st[k + 1].offset;
        if (t >= a && t < b) {
            const long double f = (t - a) / (b - a);
            const Col p = enc_stop(k), q = enc_stop(k + 1);
            c = {p.r + (q.r - p.r) * f, p.g + (q.g - p.g) * f, p.b + (q.b - p.b) * f,
                 p.a + (q.a - p.a) * f};
        }
    }
    if (linear) c = to_srgb(c);
    const long double o = g.opacity;
    return {c.r * o, c.g * o, c.b * o, c.a * o};
}

inline Col layer_color(const VectorScene& sc, std::uint32_t layer, long double x, long double y) {
    Col c;
    for (const packer::SceneItem& it : sc.layers[layer].items) {
        if (it.kind == packer::SceneItem::Kind::shape) {
            const packer::SceneShape& s = sc.shapes[it.index];
            if (inside(s, x, y)) {
                const SceneColor& k = s.paint.color;
                const Col paint = s.paint.kind == packer::ScenePaint::Kind::gradient
                                      ? gradient_color(sc.gradients[s.paint.gradient], x, y)
                                      : to_srgb({k.r, k.g, k.b, k.a});
                c = over(paint, c);
            }
        } else {
            Col l = layer_color(sc, it.index, x, y);
            const long double o = sc.layers[it.index].opacity;
            c = over({l.r * o, l.g * o, l.b * o, l.a * o}, c);
        }
    }
    return c;
}

/// The scene's colour at a point (0 outside the unit square).
inline Col point_color(const VectorScene& sc, long double x, long double y) {
    if (x < 0 || x > 1 || y < 0 || y > 1) return {};
    return to_linear(layer_color(sc, 0, x, y));
}

struct Edge {
    long double x0, y0, x1, y1;
};

inline void ring_edges(const packer::SceneRing& r, std::vector<Edge>* out) {
    for (std::size_t i = 0; i < r.size(); ++i) {
        const ScenePoint& p = r[i];
        const ScenePoint& q = r[(i + 1) % r.size()];
        out->push_back({p.x, p.y, q.x, q.y});
    }
}

/// Exact integral of the scene's colour over the polygon `query` (a simple polygon). With
/// gradients the colour inside a slab's trapezoid is affine only when the scene is in the
/// affine regime (see vector_gradient_test.cpp) and `extra` holds every line across which
/// it changes formula (the stop lines); then the trapezoid's integral is its area times the
/// colour at its centroid, which is what is summed.
inline Col integrate(const VectorScene& sc, const std::vector<ScenePoint>& query,
                     const std::vector<Edge>& extra = {}) {
    std::vector<Edge> edges(extra);
    for (const auto& s : sc.shapes)
        for (const auto& r : s.rings) ring_edges(r, &edges);
    ring_edges(query, &edges);
    ring_edges({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, &edges);
    long double qx0 = 1e30L, qx1 = -1e30L;
    for (const ScenePoint& p : query) {
        qx0 = std::min<long double>(qx0, p.x);
        qx1 = std::max<long double>(qx1, p.x);
    }
    std::vector<long double> xs{qx0, qx1};
    for (const Edge& e : edges) {
        xs.push_back(e.x0);
        xs.push_back(e.x1);
    }
    for (std::size_t i = 0; i < edges.size(); ++i)
        for (std::size_t j = i + 1; j < edges.size(); ++j) {
            const Edge& a = edges[i];
            const Edge& b = edges[j];
            const long double dxa = a.x1 - a.x0, dya = a.y1 - a.y0;
            const long double dxb = b.x1 - b.x0, dyb = b.y1 - b.y0;
            const long double den = dxa * dyb - dya * dxb;
            if (den == 0) continue;
            const long double t = ((b.x0 - a.x0) * dyb - (b.y0 - a.y0) * dxb) / den;
            const long double u = ((b.x0 - a.x0) * dya - (b.y0 - a.y0) * dxa) / den;
            if (t >= 0 && t <= 1 && u >= 0 && u <= 1) xs.push_back(a.x0 + t * dxa);
        }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    Col total;
    std::vector<std::pair<long double, long double>> ys;  // (y at xa, y at xb)
    for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
        const long double xa = xs[k], xb = xs[k + 1];
        if (xa < qx0 || xb > qx1 || !(xb > xa)) continue;
        const long double xm = 0.5L * (xa + xb);
        ys.clear();
        for (const Edge& e : edges) {
            const long double lo = std::min(e.x0, e.x1), hi = std::max(e.x0, e.x1);
            if (!(lo <= xa && hi >= xb) || e.x0 == e.x1) continue;
            auto at = [&](long double x) {
                return e.y0 + (e.y1 - e.y0) * ((x - e.x0) / (e.x1 - e.x0));
            };
            ys.push_back({at(xa), at(xb)});
        }
        std::sort(ys.begin(), ys.end(), [](const auto& p, const auto& q) {
            return p.first + p.second < q.first + q.second;
        });
        for (std::size_t i = 0; i + 1 < ys.size(); ++i) {
            const long double ha = ys[i + 1].first - ys[i].first;
            const long double hb = ys[i + 1].second - ys[i].second;
            const long double area = 0.5L * (ha + hb) * (xb - xa);
            if (!(area > 0)) continue;
            const long double ym =
                0.25L * (ys[i].first + ys[i].second + ys[i + 1].first + ys[i + 1].second);
            if (std::fabs(winding(query, xm, ym)) < 0.5L) continue;
            // With gradients, the centroid: int x h dx and int (top^2 - bottom^2) / 2 dx by
            // Simpson's rule (exact for these quadratics), h = top - bottom linear. Without,
            // the colour is constant and the midpoint is the more robust point (slivers).
            const long double lm = 0.5L * (ys[i].first + ys[i].second);
            const long double um = 0.5L * (ys[i + 1].first + ys[i + 1].second);
            const long double w6 = (xb - xa) / 6;
            const long double mx = w6 * (xa * ha + 4 * xm * (um - lm) + xb * hb);
            auto half_sq = [](long double lo, long double hi) {
                return 0.5L * (hi - lo) * (hi + lo);
            };
            const long double my =
                w6 * (half_sq(ys[i].first, ys[i + 1].first) + 4 * half_sq(lm, um) +
                      half_sq(ys[i].second, ys[i + 1].second));
            const Col c = sc.gradients.empty() ? point_color(sc, xm, ym)
                                               : point_color(sc, mx / area, my / area);
            total.r += c.r * area;
            total.g += c.g * area;
            total.b += c.b * area;
            total.a += c.a * area;
        }
    }
    return total;
}

// ---- scene construction helpers ----

inline std::uint32_t add_shape(VectorScene& sc, std::vector<packer::SceneRing> rings,
                               SceneColor color, packer::FillRule rule = packer::FillRule::nonzero,
                               std::uint32_t layer = 0) {
    if (sc.layers.empty()) sc.layers.emplace_back();
    packer::SceneShape s;
    s.rings = std::move(rings);
    s.rule = rule;
    s.paint.color = color;
    sc.shapes.push_back(std::move(s));
    const auto index = std::uint32_t(sc.shapes.size() - 1);
    sc.layers[layer].items.push_back({packer::SceneItem::Kind::shape, index});
    return index;
}

inline packer::SceneRing rect_ring(double x0, double y0, double x1, double y1) {
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

/// Premultiplied colour from straight components.
inline SceneColor premul(double r, double g, double b, double a) {
    return {r * a, g * a, b * a, a};
}

}  // namespace areal::vtest
