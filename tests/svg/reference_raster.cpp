#include "reference_raster.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <areal/packer/colour.hpp>

#include "area_support.hpp"

namespace areal::packer::svg::test {

namespace {

using Colour = SceneColor;  // premultiplied, in the blending space

Colour lerp(const Colour& a, const Colour& b, double t) {
    return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t,
            a.a + (b.a - a.a) * t};
}

Colour scaled(const Colour& c, double k) { return {c.r * k, c.g * k, c.b * k, c.a * k}; }

double spread(double t, SceneSpread s) {
    if (s == SceneSpread::pad) return std::min(1.0, std::max(0.0, t));
    if (s == SceneSpread::repeat) return t - std::floor(t);
    const double m = t - 2 * std::floor(t / 2);
    return m <= 1 ? m : 2 - m;
}

Colour over(const Colour& top, const Colour& below) {
    const double k = 1 - top.a;
    return {top.r + below.r * k, top.g + below.g * k, top.b + below.b * k, top.a + below.a * k};
}

class Rasteriser {
  public:
    Rasteriser(const VectorScene& s, Blending b) : m_scene(s), m_blending(b) {
        for (const SceneShape& sh : s.shapes) {
            double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
            for (const SceneRing& r : sh.rings)
                for (const ScenePoint& p : r)
                    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
                    y1 = std::max(y1, p.y);
            m_boxes.push_back({x0, y0, x1, y1});
        }
    }
    Colour at(double u, double v) const { return layer(0, u, v); }

  private:
    /// A scene colour (linear premultiplied) in the blending space.
    Colour convert(const SceneColor& c) const {
        if (m_blending == Blending::linear || c.a <= 0) return c;
        return {srgb_oetf(c.r / c.a) * c.a, srgb_oetf(c.g / c.a) * c.a, srgb_oetf(c.b / c.a) * c.a,
                c.a};
    }
    Colour gradient(const SceneGradient& g, double u, double v) const {
        const double* m = g.to_gradient;
        const double x = m[0] * u + m[2] * v + m[4], y = m[1] * u + m[3] * v + m[5];
        double t = 0;
        if (g.kind == SceneGradient::Kind::linear) {
            const double dx = g.x2 - g.x1, dy = g.y2 - g.y1;
            t = ((x - g.x1) * dx + (y - g.y1) * dy) / (dx * dx + dy * dy);
        } else {
            // The circle centred at f + t (c - f) with radius t r through the point.
            const double px = x - g.fx, py = y - g.fy, cx = g.cx - g.fx, cy = g.cy - g.fy;
            const double a = cx * cx + cy * cy - g.r * g.r, pd = px * cx + py * cy,
                         pp = px * px + py * py;
            t = std::fabs(a) < 1e-15 ? pp / (2 * pd)
                                     : (pd - std::sqrt(std::max(0.0, pd * pd - a * pp))) / a;
        }
        t = spread(t, g.spread);
        const auto& st = g.stops;
        Colour c = convert(st.back().color);
        if (t <= st.front().offset) {
            c = convert(st.front().color);
        } else {
            for (std::size_t i = 0; i + 1 < st.size(); ++i) {
                if (t <= st[i + 1].offset) {
                    const double span = st[i + 1].offset - st[i].offset;
                    c = span > 0 ? lerp(convert(st[i].color), convert(st[i + 1].color),
                                        (t - st[i].offset) / span)
                                 : convert(st[i + 1].color);
                    break;
                }
            }
        }
        return scaled(c, g.opacity);
    }
    Colour layer(std::uint32_t index, double u, double v) const {
        Colour acc;
        for (const SceneItem& item : m_scene.layers[index].items) {
            if (item.kind == SceneItem::Kind::shape) {
                const auto& b = m_boxes[item.index];
                if (u < b[0] || u > b[2] || v < b[1] || v > b[3]) continue;
                const SceneShape& sh = m_scene.shapes[item.index];
                if (!inside(sh, u, v)) continue;
                acc = over(sh.paint.kind == ScenePaint::Kind::solid
                               ? convert(sh.paint.color)
                               : gradient(m_scene.gradients[sh.paint.gradient], u, v),
                           acc);
            } else {
                acc =
                    over(scaled(layer(item.index, u, v), m_scene.layers[item.index].opacity), acc);
            }
        }
        return acc;
    }

    const VectorScene& m_scene;
    Blending m_blending;
    std::vector<std::array<double, 4>> m_boxes;
};

unsigned char to8(double e) {
    return static_cast<unsigned char>(std::lround(std::min(1.0, std::max(0.0, e)) * 255));
}

}  // namespace

Raster render(const VectorScene& scene, int width, int height, int s, Blending blending) {
    const Rasteriser r(scene, blending);
    Raster out;
    out.width = width;
    out.height = height;
    out.rgba.resize(std::size_t(width) * height * 4);
    std::vector<bool> uniform(std::size_t(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            Colour sum, first;
            bool same = true;
            for (int j = 0; j < s; ++j)
                for (int i = 0; i < s; ++i) {
                    const Colour c =
                        r.at((x + (i + 0.5) / s) / width, (y + (j + 0.5) / s) / height);
                    if (i == 0 && j == 0) first = c;
                    same = same && c.r == first.r && c.g == first.g && c.b == first.b &&
                           c.a == first.a;
                    sum = {sum.r + c.r, sum.g + c.g, sum.b + c.b, sum.a + c.a};
                }
            const Colour m = scaled(sum, 1.0 / (double(s) * s));
            unsigned char* p = &out.rgba[(std::size_t(y) * width + x) * 4];
            const bool lin = blending == Blending::linear;
            for (int k = 0; k < 3; ++k) {
                const double ch = k == 0 ? m.r : k == 1 ? m.g : m.b;
                const double straight = m.a > 0 ? ch / m.a : 0;
                p[k] = to8(lin ? srgb_oetf(std::min(1.0, straight)) : straight);
            }
            p[3] = to8(m.a);
            uniform[std::size_t(y) * width + x] = same;
        }
    out.interior.assign(std::size_t(width) * height, false);
    for (int y = 1; y + 1 < height; ++y)
        for (int x = 1; x + 1 < width; ++x) {
            // Uniform pixels whose neighbours are uniform with the same encoded colour.
            bool in = true;
            const unsigned char* c0 = &out.rgba[(std::size_t(y) * width + x) * 4];
            for (int j = -1; j <= 1 && in; ++j)
                for (int i = -1; i <= 1 && in; ++i) {
                    const std::size_t n = std::size_t(y + j) * width + (x + i);
                    in = uniform[n] && std::equal(c0, c0 + 4, &out.rgba[n * 4]);
                }
            out.interior[std::size_t(y) * width + x] = in;
        }
    return out;
}

}  // namespace areal::packer::svg::test
