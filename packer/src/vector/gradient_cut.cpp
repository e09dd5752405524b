// Cut lines and affine pieces of gradient paints (gradient_cut.hpp).
#include "gradient_cut.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace areal::packer::vector {
namespace {

constexpr double PI = 3.14159265358979323846;

double srgb_encode(double c) {
    if (!(c > 0)) return 0;
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}
double srgb_decode(double c) {
    if (!(c > 0)) return 0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

SceneColor lerp(const SceneColor& a, const SceneColor& b, double t) {
    return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t,
            a.a + (b.a - a.a) * t};
}
SceneColor minus(const SceneColor& a, const SceneColor& b) {
    return {a.r - b.r, a.g - b.g, a.b - b.b, a.a - b.a};
}
double max_diff(const SceneColor& a, const SceneColor& b) {
    return std::max(
        {std::fabs(a.r - b.r), std::fabs(a.g - b.g), std::fabs(a.b - b.b), std::fabs(a.a - b.a)});
}
SceneColor over_white(const SceneColor& e) {
    const double k = 1 - e.a;
    return {e.r + k, e.g + k, e.b + k, 1};
}
SceneColor over_black(const SceneColor& e) { return {e.r, e.g, e.b, 1}; }

/// The gradient's colour between two stops in its interpolation space (gradient_space_at):
/// affine there, so known from two samples, and encoded on demand. `at(x)` is the encoded
/// colour at x in [0, 1] of [lo, hi] (x outside it extrapolates the affine function).
struct StopInterval {
    const SceneGradient* g;
    SceneColor s0, s1;  ///< in the interpolation space at the interval's ends
    StopInterval(const SceneGradient& grad, double lo, double hi) : g(&grad) {
        // Two interior samples extrapolated to the ends (the ends themselves may sit on a
        // jump: a stop with the same offset, a repeat's wrap).
        const SceneColor a = gradient_space_at(grad, lo + 0.25 * (hi - lo));
        const SceneColor b = gradient_space_at(grad, lo + 0.75 * (hi - lo));
        s0 = lerp(a, b, -0.5);
        s1 = lerp(a, b, 1.5);
    }
    SceneColor at(double x) const { return gradient_encoded_from_space(*g, lerp(s0, s1, x)); }
    SceneColor end0() const { return gradient_encoded_from_space(*g, s0); }
    SceneColor end1() const { return gradient_encoded_from_space(*g, s1); }
};

/// The largest pointwise difference, in linear light, between the colour at x in [x0, x1]
/// of an interval's encoded colour and the chord of its linear-light values over [x0, x1],
/// sampled at `samples` interior points, alone and over opaque white and black.
double chord_error(const StopInterval& f, double x0, double x1, int samples) {
    double worst = 0;
    const SceneColor sa = lerp(f.s0, f.s1, x0), sb = lerp(f.s0, f.s1, x1);
    const SceneColor ea = gradient_encoded_from_space(*f.g, sa);
    const SceneColor eb = gradient_encoded_from_space(*f.g, sb);
    for (int bg = 0; bg < 3; ++bg) {
        auto put = [bg](const SceneColor& e) {
            return premultiplied_linear(bg == 0 ? e : bg == 1 ? over_white(e) : over_black(e));
        };
        const SceneColor la = put(ea), lb = put(eb);
        for (int k = 1; k <= samples; ++k) {
            const double x = double(k) / (samples + 1);
            const SceneColor e = gradient_encoded_from_space(*f.g, lerp(sa, sb, x));
            worst = std::max(worst, max_diff(put(e), lerp(la, lb, x)));
        }
    }
    return worst;
}

/// Clips the segment p -> q to the box (Liang-Barsky); false when nothing is left. An end cut
/// by a side of the box lies on that side exactly (snapped), so a cut line meets a shape
/// edge that runs along the box (a rectangle's) instead of stopping a rounding short of it.
bool clip_to_box(const Box& b, double px, double py, double qx, double qy, CutLine* out) {
    double t0 = 0, t1 = 1;
    int side0 = -1, side1 = -1;
    const double dx = qx - px, dy = qy - py;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {px - b.x0, b.x1 - px, py - b.y0, b.y1 - py};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0) {
            if (q[i] < 0) return false;
            continue;
        }
        const double r = q[i] / p[i];
        if (p[i] < 0 && r > t0) t0 = r, side0 = i;
        if (p[i] > 0 && r < t1) t1 = r, side1 = i;
    }
    if (!(t1 > t0)) return false;
    *out = {px + dx * t0, py + dy * t0, px + dx * t1, py + dy * t1};
    const double bound[4] = {b.x0, b.x1, b.y0, b.y1};
    auto snap = [&](int side, double* x, double* y) {
        if (side < 0) return;
        (side < 2 ? *x : *y) = bound[side];
        *x = std::clamp(*x, b.x0, b.x1);
        *y = std::clamp(*y, b.y0, b.y1);
    };
    if (side0 < 0) out->x0 = px, out->y0 = py;
    if (side1 < 0) out->x1 = qx, out->y1 = qy;
    snap(side0, &out->x0, &out->y0);
    snap(side1, &out->x1, &out->y1);
    return !(out->x0 == out->x1 && out->y0 == out->y1);
}

/// Values of s in [0, 1] where the stop function needs a cut: every stop offset, and
/// between consecutive stops enough points that each chord is within tolerance.
std::vector<double> stop_breaks(const SceneGradient& g, double tol) {
    std::vector<double> out;
    const auto& s = g.stops;
    for (std::size_t k = 0; k < s.size(); ++k) {
        const double a = std::clamp(s[k].offset, 0.0, 1.0);
        out.push_back(a);
        if (k + 1 == s.size()) break;
        const double b = std::clamp(s[k + 1].offset, a, 1.0);
        if (!(b > a)) continue;
        const StopInterval f(g, a, b);
        const SceneColor e0 = f.end0(), e1 = f.end1();
        // The chord of a function with |f''| <= M over a piece of length h is within
        // h^2 M / 8 of it; the sRGB decoding has |dec''| <= 3.1, so with straight colours
        // changing by D across the interval, n = D sqrt(3.1 / (8 tol)) equal pieces suffice
        // at constant alpha. The curvature varies along the interval (it is small towards
        // black, and varying alpha has no such simple bound), so the pieces are chosen
        // greedily instead: from each break, the longest piece that passes the sampled
        // check (8 interior points, alone, over white and over black), found by doubling
        // from the uniform estimate and then bisecting; never shorter than 2^-12 of it.
        // (linearRGB: the colour is affine in linear light, so alone or opaque an interval
        // passes whole; only translucency over a background, composed in sRGB, curves it.)
        const double D = max_diff(e1, e0) + std::fabs(e1.a - e0.a);
        const double h0 = std::clamp(1.0 / std::max(1.0, std::ceil(D * std::sqrt(3.1 / (8 * tol)))),
                                     1.0 / 4096, 1.0);
        // 0.9 tol: the samples miss up to ~1.2 % of a piece's largest chord error (at 4/9 and
        // 5/9 of a concave bump peaking at 1/2), and compositions other than the three
        // checked (under a translucent shape) shift it a little.
        auto passes = [&](double x0, double x1) { return chord_error(f, x0, x1, 8) <= 0.9 * tol; };
        double x = 0;
        while (x < 1) {
            double lo = std::min(h0, 1 - x);
            if (passes(x, x + lo)) {
                double hi = lo;
                while (x + hi < 1 && passes(x, std::min(1.0, x + 2 * hi))) hi = 2 * hi;
                lo = std::min(hi, 1 - x);
                if (x + hi < 1) {
                    double top = std::min(2 * hi, 1 - x);
                    for (int it = 0; it < 8; ++it) {
                        const double mid = 0.5 * (lo + top);
                        (passes(x, x + mid) ? lo : top) = mid;
                    }
                }
            } else {
                double top = lo;
                while (lo > 1.0 / 4096 && !passes(x, x + lo)) top = lo, lo *= 0.5;
                lo = std::max(lo, 1.0 / 4096);
                for (int it = 0; it < 8 && top > lo; ++it) {
                    const double mid = 0.5 * (lo + top);
                    (passes(x, x + mid) ? lo : top) = mid;
                }
            }
            // No sliver at the end (two close lines make deep leaves): a remainder shorter
            // than half this piece is shared with it (two pieces no longer than this one).
            if (x + lo < 1 && 1 - (x + lo) < 0.5 * lo) lo = 0.5 * (1 - x);
            x = x + lo >= 1 - 1e-12 ? 1 : x + lo;
            if (x < 1) out.push_back(a + (b - a) * x);
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace

SceneColor premultiplied_srgb(const SceneColor& lin) {
    if (!(lin.a > 0)) return {};
    return {srgb_encode(lin.r / lin.a) * lin.a, srgb_encode(lin.g / lin.a) * lin.a,
            srgb_encode(lin.b / lin.a) * lin.a, lin.a};
}
SceneColor premultiplied_linear(const SceneColor& enc) {
    if (!(enc.a > 0)) return {};
    return {srgb_decode(enc.r / enc.a) * enc.a, srgb_decode(enc.g / enc.a) * enc.a,
            srgb_decode(enc.b / enc.a) * enc.a, enc.a};
}

SceneColor gradient_space_at(const SceneGradient& g, double t) {
    double s = t;
    if (g.spread == SceneSpread::repeat) {
        s = t - std::floor(t);
    } else if (g.spread == SceneSpread::reflect) {
        const double m = t - 2 * std::floor(t / 2);
        s = m <= 1 ? m : 2 - m;
    }
    s = std::clamp(s, 0.0, 1.0);
    const auto& st = g.stops;
    if (st.empty()) return {};
    // The last stop at or before s (so a later stop at the same offset wins, as SVG says).
    std::size_t k = 0;
    while (k + 1 < st.size() && std::clamp(st[k + 1].offset, 0.0, 1.0) <= s) ++k;
    const bool linear = g.interpolation == SceneGradient::Interpolation::linear_rgb;
    auto stop = [&](std::size_t i) {
        return linear ? st[i].color : premultiplied_srgb(st[i].color);
    };
    SceneColor c;
    const double a = std::clamp(st[k].offset, 0.0, 1.0);
    if (k + 1 == st.size() || s < a) {
        c = stop(s < a ? 0 : k);
    } else {
        const double b = std::clamp(st[k + 1].offset, 0.0, 1.0);
        c = lerp(stop(k), stop(k + 1), b > a ? (s - a) / (b - a) : 1.0);
    }
    return {c.r * g.opacity, c.g * g.opacity, c.b * g.opacity, c.a * g.opacity};
}

SceneColor gradient_encoded_from_space(const SceneGradient& g, const SceneColor& c) {
    return g.interpolation == SceneGradient::Interpolation::linear_rgb ? premultiplied_srgb(c) : c;
}

SceneColor gradient_encoded_at(const SceneGradient& g, double t) {
    return gradient_encoded_from_space(g, gradient_space_at(g, t));
}

double gradient_parameter(const SceneGradient& g, double u, double v) {
    const double* m = g.to_gradient;
    const double gx = m[0] * u + m[2] * v + m[4], gy = m[1] * u + m[3] * v + m[5];
    if (g.kind == SceneGradient::Kind::linear) {
        const double dx = g.x2 - g.x1, dy = g.y2 - g.y1;
        return ((gx - g.x1) * dx + (gy - g.y1) * dy) / (dx * dx + dy * dy);
    }
    // The circle of centre f + t (c - f) and radius t r through the point: with d = g - f,
    // e = c - f, A = e.e - r^2 < 0 (the focus is inside): t^2 A - 2 t d.e + d.d = 0, whose
    // root t >= 0 is d.d / (d.e + sqrt((d.e)^2 - A d.d)) (no cancellation).
    const double dx = gx - g.fx, dy = gy - g.fy, ex = g.cx - g.fx, ey = g.cy - g.fy;
    const double A = ex * ex + ey * ey - g.r * g.r;
    const double B = dx * ex + dy * ey, C = dx * dx + dy * dy;
    const double den = B + std::sqrt(std::max(0.0, B * B - A * C));
    return den > 0 ? C / den : 0.0;
}

GradientCut::GradientCut(const SceneGradient& g, const Box& box,
                         const std::vector<ScenePoint>& points)
    : m_g(&g) {
    if (points.empty()) {
        m_ok = false;
        return;
    }
    if (g.kind == SceneGradient::Kind::linear) cut_linear(box, points);
    else cut_radial(box, points);
}

void GradientCut::cut_linear(const Box& box, const std::vector<ScenePoint>& points) {
    const SceneGradient& g = *m_g;
    const double* m = g.to_gradient;
    const double dx = g.x2 - g.x1, dy = g.y2 - g.y1, l2 = dx * dx + dy * dy;
    m_tu = (m[0] * dx + m[1] * dy) / l2;
    m_tv = (m[2] * dx + m[3] * dy) / l2;
    m_t0 = ((m[4] - g.x1) * dx + (m[5] - g.y1) * dy) / l2;
    // t is affine: its range over the shape is its range over the rings' points.
    m_tmin = m_tmax = m_tu * points[0].x + m_tv * points[0].y + m_t0;
    for (const ScenePoint& p : points) {
        const double t = m_tu * p.x + m_tv * p.y + m_t0;
        m_tmin = std::min(m_tmin, t);
        m_tmax = std::max(m_tmax, t);
    }
    const double n2 = m_tu * m_tu + m_tv * m_tv;
    if (!(n2 > 0) || !std::isfinite(n2) || !std::isfinite(m_tmin) || !std::isfinite(m_tmax)) {
        m_ok = false;
        return;
    }
    std::vector<double> s = stop_breaks(g, GRADIENT_TOLERANCE);
    if (g.spread != SceneSpread::pad) {
        s.push_back(0);
        s.push_back(1);
    }
    // Periods to cover; checked before enumerating so a tiny period cannot run away.
    const double period = g.spread == SceneSpread::reflect ? 2.0 : 1.0;
    if (g.spread != SceneSpread::pad) {
        const double periods = (m_tmax - m_tmin) / period + 2;
        if (!(periods * double(s.size()) <= double(GRADIENT_MAX_CUTS))) {
            m_ok = false;
            return;
        }
        std::vector<double> all;
        const double first = std::floor(m_tmin / period) * period;
        for (double base = first; base <= m_tmax; base += period)
            for (double b : s) {
                all.push_back(base + b);
                if (g.spread == SceneSpread::reflect) all.push_back(base + 2 - b);
            }
        s.swap(all);
    }
    for (double t : s)
        if (t > m_tmin && t < m_tmax) m_breaks.push_back(t);
    std::sort(m_breaks.begin(), m_breaks.end());
    m_breaks.erase(std::unique(m_breaks.begin(), m_breaks.end()), m_breaks.end());
    if (m_breaks.size() > GRADIENT_MAX_CUTS) {
        m_ok = false;
        return;
    }
    // The line t(u, v) = T: its point nearest the origin, along (-tv, tu), clipped to the box.
    const double span = 2 * (box.x1 - box.x0 + box.y1 - box.y0) + 1;
    const double len = std::sqrt(n2);
    const double ux = -m_tv / len, uy = m_tu / len;
    for (double t : m_breaks) {
        const double px = (t - m_t0) * m_tu / n2, py = (t - m_t0) * m_tv / n2;
        // Start from the point of the line nearest the box's centre so the clip is short.
        const double cx = 0.5 * (box.x0 + box.x1) - px, cy = 0.5 * (box.y0 + box.y1) - py;
        const double along = cx * ux + cy * uy;
        const double ox = px + along * ux, oy = py + along * uy;
        CutLine l;
        if (clip_to_box(box, ox - span * ux, oy - span * uy, ox + span * ux, oy + span * uy, &l))
            m_lines.push_back(l);
    }
}

GradientPiece GradientCut::linear_piece(double u, double v) const {
    const double t = m_tu * u + m_tv * v + m_t0;
    const std::size_t k =
        std::size_t(std::upper_bound(m_breaks.begin(), m_breaks.end(), t) - m_breaks.begin());
    const double lo = k == 0 ? m_tmin : m_breaks[k - 1];
    const double hi = k == m_breaks.size() ? m_tmax : m_breaks[k];
    GradientPiece p;
    if (!(hi > lo)) {
        p.base = gradient_encoded_at(*m_g, t);
        return p;
    }
    // Affine inside the piece (in the interpolation space): its ends from two interior samples.
    const StopInterval f(*m_g, lo, hi);
    p.params = 1;
    p.p[0] = {m_tu, m_tv, m_t0, lo, hi};
    p.base = f.end0();
    p.d[0] = minus(f.end1(), p.base);
    return p;
}

GradientPiece GradientCut::piece_at(double u, double v) const {
    return m_g->kind == SceneGradient::Kind::linear ? linear_piece(u, v) : radial_piece(u, v);
}

// ---- radial ----
//
// In gradient space the circle of parameter t has centre f + t e (e = c - f) and radius t r,
// so the point of angle theta on it is f + t w(theta), w(theta) = e + r (cos, sin)(theta):
// along each ray from the focus, t is proportional to the distance. The packer cuts the
// plane into N sectors at theta_j = 2 pi j / N. In sector j, replace the arcs by their chords:
// the chords at every t are parallel (a homothety about f), so the "chord parameter"
//     t~(g) = n . (g - f) / n . w_j,   n normal to w_{j+1} - w_j,
// is affine, equals t on the two rays, and the sector is a linear gradient in t~: cut by
// chords at the same break values as a linear gradient and stored affine between them.
// The only new error is t~ - t = t (rho - 1), rho = n.w(theta) / n.w_j in [1, 1 + sag /
// (n.w_j)], sag = r (1 - cos(pi / N)) the arc's sagitta; N is doubled until
// max|dC/dt| t_max (rho_max - 1) <= RADIAL_ANGLE_TOLERANCE. Near a jump of the stop function
// (equal stop offsets, a repeat's wrap) the sliver between chord and arc, of width at most
// t (rho - 1) in t, takes the colour of the chord's side instead.

namespace {

/// The radial bound's two halves: the chord of the sRGB decoding along t and the arcs
/// replaced by chords (RADIAL_TOLERANCE in all, gradient_cut.hpp).
constexpr double RADIAL_DECODE_TOLERANCE = 0.5 * RADIAL_TOLERANCE;
constexpr double RADIAL_ANGLE_TOLERANCE = 0.5 * RADIAL_TOLERANCE;
constexpr int RADIAL_MAX_SECTORS = 4096;

/// |dC/dt| in linear light, the most over the stop function: measured by differences over
/// 64 steps of every stop interval (alone, over white and over black), with a 25 % margin
/// for the largest slope falling between two steps (C is smooth inside an interval).
double max_parameter_slope(const SceneGradient& g) {
    double slope = 0;
    const auto& st = g.stops;
    for (std::size_t k = 0; k + 1 < st.size(); ++k) {
        const double a = std::clamp(st[k].offset, 0.0, 1.0);
        const double b = std::clamp(st[k + 1].offset, a, 1.0);
        if (!(b > a)) continue;  // a jump: on a cut line (see above)
        const StopInterval f(g, a, b);
        for (int bg = 0; bg < 3; ++bg) {
            auto put = [bg](const SceneColor& e) {
                return premultiplied_linear(bg == 0 ? e : bg == 1 ? over_white(e) : over_black(e));
            };
            SceneColor prev = put(f.end0());
            for (int i = 1; i <= 64; ++i) {
                const SceneColor c = put(f.at(i / 64.0));
                slope = std::max(slope, max_diff(c, prev) / ((b - a) / 64));
                prev = c;
            }
        }
    }
    return 1.25 * slope;
}

}  // namespace

void GradientCut::cut_radial(const Box& box, const std::vector<ScenePoint>& points) {
    const SceneGradient& g = *m_g;
    const double* m = g.to_gradient;
    // texture = inverse(to_gradient) (g - b)
    const double det = m[0] * m[3] - m[2] * m[1];
    if (!(std::fabs(det) > 0) || !std::isfinite(det)) {
        m_ok = false;
        return;
    }
    m_inv[0] = m[3] / det;
    m_inv[1] = -m[1] / det;
    m_inv[2] = -m[2] / det;
    m_inv[3] = m[0] / det;
    auto to_texture = [&](double gx, double gy, double* u, double* v) {
        const double x = gx - m[4], y = gy - m[5];
        *u = m_inv[0] * x + m_inv[2] * y;
        *v = m_inv[1] * x + m_inv[3] * y;
    };
    // t is convex (the gauge of the unit circle about the focus): its maximum over the
    // shape is its maximum over the rings' points.
    m_tmax = 0;
    for (const ScenePoint& p : points) m_tmax = std::max(m_tmax, gradient_parameter(g, p.x, p.y));
    if (!(m_tmax > 0) || !std::isfinite(m_tmax)) {
        m_ok = false;
        return;
    }
    const double ex = g.cx - g.fx, ey = g.cy - g.fy, elen = std::hypot(ex, ey);
    const double t_eff = g.spread == SceneSpread::pad ? std::min(m_tmax, 1.0) : m_tmax;
    const double need = max_parameter_slope(g) * t_eff;
    // Sector [theta, theta + d]: sag = r (1 - cos(d/2)), and the focus's distance to the
    // chord is dist = r cos(d/2) + e . u(theta + d/2) (the chord's line lies at r cos(d/2)
    // from the circle's centre e, along the mid direction). Sectors are as wide as
    // sag / dist <= q allows, q = RADIAL_ANGLE_TOLERANCE / need: narrow where the focus is
    // near the circle, wide across from it. The narrowest any sector needs is the uniform
    // worst case (dist >= r cos(d/2) - |e|): cos(d/2) >= (r + q |e|) / (r (1 + q)).
    const double q = need > 0 ? RADIAL_ANGLE_TOLERANCE / need : 1.0;
    const double cos_min = (g.r + q * elen) / (g.r * (1 + q));
    const double d_min = cos_min < 1 ? 2 * std::acos(cos_min) : PI / 4;
    if (!(d_min > 2 * PI / RADIAL_MAX_SECTORS)) {
        m_ok = false;
        return;
    }
    auto fits_within = [&](double theta, double d, double qq) {
        const double mid = theta + d / 2;
        const double dist = g.r * std::cos(d / 2) + ex * std::cos(mid) + ey * std::sin(mid);
        return dist > 0 && g.r * (1 - std::cos(d / 2)) <= qq * dist;
    };
    auto fits = [&](double theta, double d) { return fits_within(theta, d, q); };
    std::vector<double> theta_outer;
    for (double theta = 0; theta < 2 * PI;) {
        theta_outer.push_back(theta);
        double lo = std::min(d_min, PI / 4), hi = lo;
        while (hi < PI / 4 && fits(theta, std::min(2 * hi, PI / 4))) hi = std::min(2 * hi, PI / 4);
        if (hi > lo) {
            lo = hi / 2;
            for (int it = 0; it < 20; ++it) {
                const double mid = 0.5 * (lo + hi);
                (fits(theta, mid) ? lo : hi) = mid;
            }
            if (fits(theta, hi)) lo = hi;
        }
        theta += lo;
        if (2 * PI - theta < 0.25 * lo) break;  // a sliver left: the last sector takes it
    }
    theta_outer.push_back(2 * PI);
    m_sectors = int(theta_outer.size()) - 1;
    // Chord parameters exceed t by the factor rho <= 1 + sag / dist <= 1 + q.
    const double t_reach = m_tmax * (1 + std::min(q, 1.0));
    m_treach = t_reach;
    std::vector<double> s = stop_breaks(g, RADIAL_DECODE_TOLERANCE);
    const double period = g.spread == SceneSpread::reflect ? 2.0 : 1.0;
    // Values of s over every period up to t_reach (pad: s itself).
    auto over_periods = [&](std::vector<double> base) {
        std::vector<double> out;
        if (g.spread == SceneSpread::pad) {
            out = std::move(base);
        } else {
            base.push_back(0);
            base.push_back(1);
            for (double b0 = 0; b0 <= t_reach; b0 += period)
                for (double b : base) {
                    out.push_back(b0 + b);
                    if (g.spread == SceneSpread::reflect) out.push_back(b0 + 2 - b);
                }
        }
        std::vector<double> kept;
        for (double t : out)
            if (t > 0 && t < t_reach) kept.push_back(t);
        std::sort(kept.begin(), kept.end());
        kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
        return kept;
    };
    // Checked before enumerating so a tiny period cannot run away.
    if (g.spread != SceneSpread::pad &&
        !((t_reach / period + 2) * double(s.size() + 2) <= double(GRADIENT_MAX_CUTS))) {
        m_ok = false;
        return;
    }
    m_breaks = over_periods(s);
    if (double(m_breaks.size() + 1) * m_sectors > double(GRADIENT_MAX_CUTS)) {
        m_ok = false;
        return;
    }
    // Rings. The arc error t (rho - 1) grows with t, so a sector can be wider where t is
    // smaller: inside a ring boundary T (a chord line) the sectors only need
    // q_T = RADIAL_ANGLE_TOLERANCE / (slope min(T, t_eff)), and the outer ring's sectors,
    // merged greedily while they fit q_T, are used there (nested, so every outer ray
    // continues an inner one or starts on the boundary chord). The pieces are sectors x
    // chords, so fewer sectors inside cut the pieces and the segments bounding them (the
    // reflect circle of gradients.svg: 167 sectors outside, 36 in the innermost of 6 rings,
    // 4.10 -> 2.08 MB). A ring boundary is a
    // chord of the inner ring's sectors at a break T where the colour is smooth (not a stop
    // offset, its repeat or reflection: between the inner chord and the outer sectors' arcs
    // the outer piece's chord is extrapolated by at most T q_T along t), with the breaks
    // around it farther than 8 T q_T (so the extrapolation stays within the piece's chord
    // bound); how far apart the rings are: below.
    const std::vector<double> kinks = over_periods([&] {
        std::vector<double> o;
        for (const auto& st : g.stops) o.push_back(std::clamp(st.offset, 0.0, 1.0));
        return o;
    }());
    const double slope = need > 0 ? need / t_eff : 0.0;
    auto ring_q = [&](double T) {
        const double need_t = slope * std::min(T, t_eff);
        return need_t > 0 ? RADIAL_ANGLE_TOLERANCE / need_t : 1.0;
    };
    struct Layout {
        std::vector<RadialRing> rings;
        std::vector<double> ring_q, breaks;
    };
    // One layout: each ring boundary the smooth break nearest to `target` x the ring above
    // within [lo, hi] x it, or with `add_breaks` a new break there when none qualifies.
    auto layout = [&](double lo, double hi, double target, bool add_breaks) {
        Layout out;
        out.breaks = m_breaks;
        out.rings.push_back({0.0, std::numeric_limits<double>::infinity(), theta_outer});
        std::vector<double>& br = out.breaks;
        // Whether a boundary at T keeps 8 T q_T clear of the breaks next to it.
        auto clear = [&](double T) {
            const double gap = 8 * T * std::min(ring_q(T), 1.0);
            const auto above = std::upper_bound(br.begin(), br.end(), T);
            const auto below = std::lower_bound(br.begin(), br.end(), T);
            if (below != br.begin() && !(*(below - 1) < T - gap)) return false;
            return above == br.end() || *above > T + gap;
        };
        for (double upper = m_tmax; out.rings.size() < 16;) {
            const std::vector<double>& outer_theta = out.rings.front().theta;
            double best = -1;
            for (double T : br) {
                if (!(T >= upper * lo && T <= upper * hi)) continue;
                if (std::binary_search(kinks.begin(), kinks.end(), T) || !clear(T)) continue;
                if (best < 0 || std::fabs(T - upper * target) < std::fabs(best - upper * target))
                    best = T;
            }
            if (best < 0 && add_breaks) {
                // A new break (a chord more per sector inside; a piece cut in two stays
                // within its chord bound).
                for (double f : {1.0, 0.9, 1.1, 0.8, 1.2}) {
                    const double T = upper * target * f;
                    if (T > 0 && !std::binary_search(kinks.begin(), kinks.end(), T) && clear(T)) {
                        br.insert(std::upper_bound(br.begin(), br.end(), T), T);
                        best = T;
                        break;
                    }
                }
            }
            if (best < 0) break;
            const double qt = ring_q(best);
            std::vector<double> merged{outer_theta.front()};
            for (std::size_t k = 1; k + 1 < outer_theta.size(); ++k) {
                const double d = outer_theta[k + 1] - merged.back();
                if (d > PI / 4 || !fits_within(merged.back(), d, qt))
                    merged.push_back(outer_theta[k]);
            }
            merged.push_back(2 * PI);
            if (merged.size() >= outer_theta.size()) break;  // no wider sectors: no gain
            out.rings.front().t_in = best;
            out.rings.insert(out.rings.begin(), {0.0, best, std::move(merged)});
            out.ring_q.insert(out.ring_q.begin(), qt);
            upper = best;
        }
        return out;
    };
    // Ring boundaries at existing breaks halving t (the sectors are uneven, so some merge at
    // every step); failing that, at breaks quartering t, new ones where needed (even sectors
    // merge in pairs only when q_T is 4x); else no rings. Measured (bytes of the packed test
    // scenes: gradients.svg's reflect circle, RadialWithinToleranceOfSvgColour's two
    // circles, LinearRgbTranslucentWithinTolerance's radial): no rings 4.10 / 6.62 / 3.87 MB,
    // halving 2.08 / 3.34 / (no rings found), quartering 2.37 / 3.63 / 2.36 MB.
    Layout chosen = layout(1.0 / 3, 1 / 1.5, 0.5, false);
    if (chosen.rings.size() == 1) chosen = layout(1.0 / 6, 1.0 / 3, 0.25, true);
    m_rings = std::move(chosen.rings);
    m_ring_q = std::move(chosen.ring_q);
    m_breaks = std::move(chosen.breaks);
    auto add = [&](double gx0, double gy0, double gx1, double gy1) {
        double u0, v0, u1, v1;
        to_texture(gx0, gy0, &u0, &v0);
        to_texture(gx1, gy1, &u1, &v1);
        CutLine l;
        if (clip_to_box(box, u0, v0, u1, v1, &l)) m_lines.push_back(l);
    };
    const double far = t_reach + 1;
    for (std::size_t r = 0; r < m_rings.size(); ++r) {
        const RadialRing& ring = m_rings[r];
        const std::vector<double>& th = ring.theta;
        // A ray new in this ring starts inside the ring below (an antenna there, which
        // changes no face) so that it crosses the boundary chord: at T / (1 + 2 q_T).
        const std::vector<double>* inner = r > 0 ? &m_rings[r - 1].theta : nullptr;
        const double start = r > 0 ? ring.t_in / (1 + 2 * std::min(m_ring_q[r - 1], 1.0)) : 0.0;
        for (std::size_t j = 0; j + 1 < th.size(); ++j) {
            const double wx = ex + g.r * std::cos(th[j]), wy = ey + g.r * std::sin(th[j]);
            const double vx = ex + g.r * std::cos(th[j + 1]), vy = ey + g.r * std::sin(th[j + 1]);
            if (!inner || !std::binary_search(inner->begin(), inner->end(), th[j]))
                add(g.fx + start * wx, g.fy + start * wy, g.fx + far * wx, g.fy + far * wy);
            // A chord's ends lie on the two rays only up to rounding: overshoot by 2^-24 of
            // its length so it crosses them (ending a rounding short would leave it dangling
            // and merge two pieces into one face). The overshoot is an antenna inside the
            // neighbouring piece, which changes no face.
            const double o = std::ldexp(1.0, -24);
            const double ax = wx - o * (vx - wx), ay = wy - o * (vy - wy);
            const double bx = vx + o * (vx - wx), by = vy + o * (vy - wy);
            for (double t : m_breaks)
                if (t > ring.t_in && t <= ring.t_out)
                    add(g.fx + t * ax, g.fy + t * ay, g.fx + t * bx, g.fy + t * by);
        }
    }
}

std::vector<double> GradientCut::ring_boundaries() const {
    std::vector<double> out;
    for (std::size_t r = 1; r < m_rings.size(); ++r) out.push_back(m_rings[r].t_in);
    return out;
}

GradientPiece GradientCut::radial_piece(double u, double v) const {
    const SceneGradient& g = *m_g;
    const double* m = g.to_gradient;
    const double gx = m[0] * u + m[2] * v + m[4], gy = m[1] * u + m[3] * v + m[5];
    const double ex = g.cx - g.fx, ey = g.cy - g.fy;
    // The sector: the angle theta with g - f = t w(theta).
    const double t = gradient_parameter(g, u, v);
    double th = 0;
    if (t > 0) {
        const double theta = std::atan2((gy - g.fy) / t - ey, (gx - g.fx) / t - ex);
        th = theta < 0 ? theta + 2 * PI : theta;
    }
    // The ring: the innermost whose chord parameter at the point is below its outer
    // boundary (the boundary is that ring's chord).
    double pu = 0, pv = 0, p0 = 0, tt = 0;
    std::size_t r = 0;
    for (;; ++r) {
        const std::vector<double>& theta = m_rings[r].theta;
        int j = int(std::upper_bound(theta.begin(), theta.end(), th) - theta.begin()) - 1;
        j = std::clamp(j, 0, int(theta.size()) - 2);
        const double wx = ex + g.r * std::cos(theta[std::size_t(j)]);
        const double wy = ey + g.r * std::sin(theta[std::size_t(j)]);
        const double vx = ex + g.r * std::cos(theta[std::size_t(j) + 1]);
        const double vy = ey + g.r * std::sin(theta[std::size_t(j) + 1]);
        const double nx = -(vy - wy), ny = vx - wx;
        const double den = nx * wx + ny * wy;
        // t~ as an affine function of the texture point.
        pu = (nx * m[0] + ny * m[1]) / den, pv = (nx * m[2] + ny * m[3]) / den;
        p0 = (nx * (m[4] - g.fx) + ny * (m[5] - g.fy)) / den;
        tt = pu * u + pv * v + p0;
        if (r + 1 == m_rings.size() || tt < m_rings[r].t_out) break;
    }
    // Between the inner ring's boundary chord and this ring's arcs t~ may be below t_in:
    // that sliver belongs to the piece beginning at t_in (no chord of this ring there).
    const double key = std::max(tt, m_rings[r].t_in);
    const std::size_t k =
        std::size_t(std::upper_bound(m_breaks.begin(), m_breaks.end(), key) - m_breaks.begin());
    const double lo = k == 0 ? 0.0 : m_breaks[k - 1];
    // Every break below t_reach is kept, so [lo, t_reach] holds none: one affine piece.
    const double hi = k == m_breaks.size() ? std::max(m_treach, lo + 1e-9) : m_breaks[k];
    GradientPiece p;
    const StopInterval f(g, lo, hi);
    p.params = 1;
    p.p[0] = {pu, pv, p0, lo, hi};
    p.base = f.end0();
    p.d[0] = minus(f.end1(), p.base);
    return p;
}

}  // namespace areal::packer::vector
