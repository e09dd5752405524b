// The balanced cover (QuadOptions::fragment_shape, fragment_cover.hpp CoverShape): its
// geometry against an independent clipper, and its colour error bound against the exact
// mode and against dense supersampling, on random and adversarial quads.
//
// The claim under test: for balanced fragments, with E the area the fragments hold outside
// the quad and D the area of the quad they leave out, plan_cover's error figure is |E| / S_PP
// (balanced_excess in closed form), |D| <= |E|, and the colour is within
// (|E| / S_PP) x value range <= delta x range of the exact colour, per channel.
#include "quad_test_util.hpp"

#include "fragment_cover.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace areal::test {
namespace {

using detail::CoverShape;
using detail::StripAxis;

/// Sutherland-Hodgman: a simple polygon (convex or concave) clipped by an axis-aligned
/// rectangle; the shoelace of the result is the area of the intersection (a concave subject
/// may give zero-width bridges along the rectangle's sides, which add no area). Independent
/// of the runtime's clipper (polygon_clip.hpp).
double clipped_area(const std::vector<Vec2>& poly, double x0, double y0, double x1, double y1) {
    std::vector<Vec2> p = poly, q;
    auto clip = [&](auto inside, auto cut) {
        q.clear();
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec2 a = p[i], b = p[(i + 1) % p.size()];
            const bool ia = inside(a), ib = inside(b);
            if (ia) q.push_back(a);
            if (ia != ib) q.push_back(cut(a, b));
        }
        p.swap(q);
    };
    auto at_x = [](Vec2 a, Vec2 b, double x) {
        const double t = (x - a.x) / (b.x - a.x);
        return Vec2{x, a.y + t * (b.y - a.y)};
    };
    auto at_y = [](Vec2 a, Vec2 b, double y) {
        const double t = (y - a.y) / (b.y - a.y);
        return Vec2{a.x + t * (b.x - a.x), y};
    };
    clip([&](Vec2 v) { return v.x >= x0; }, [&](Vec2 a, Vec2 b) { return at_x(a, b, x0); });
    clip([&](Vec2 v) { return v.x <= x1; }, [&](Vec2 a, Vec2 b) { return at_x(a, b, x1); });
    clip([&](Vec2 v) { return v.y >= y0; }, [&](Vec2 a, Vec2 b) { return at_y(a, b, y0); });
    clip([&](Vec2 v) { return v.y <= y1; }, [&](Vec2 a, Vec2 b) { return at_y(a, b, y1); });
    long double s = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2 a = p[i], b = p[(i + 1) % p.size()];
        s += (long double)a.x * b.y - (long double)b.x * a.y;
    }
    return double(std::fabs(s) / 2);
}

/// The region of a quad as simple polygons (a bow-tie: its two lobes), from the geometry's
/// own split (the split is tested in fragment_cover_test.cpp).
std::vector<std::vector<Vec2>> regions(const detail::QuadGeometry& g) {
    std::vector<std::vector<Vec2>> r;
    for (int p = 0; p < g.polygon_count; ++p)
        r.emplace_back(g.polygon[p], g.polygon[p] + g.polygon_size[p]);
    return r;
}

TEST(BalancedCover, ExcessAndDeficitWithinTheClosedFormBound) {
    // Random convex, concave and bow-tie quads, both axes, levels from a few strips to a few
    // hundred. Measured by clipping each balanced fragment with the quad: the fragments'
    // total area, their area outside the quad (E) and the quad's area outside them (D).
    // Expected:
    //  - the area equals the closed form S_fr - (L - S_PP) (a clean strip's balanced
    //    rectangle has the area of the cross-section band, so the cover holds at least the
    //    quad's area: E >= D);
    //  - E <= balanced_excess's closed form (the planner's figure, F): per clean strip F
    //    counts h^2 |m| / 8 per side, which E reaches unless the quad's cross-section is
    //    narrower than a side's travel across the strip (near a corner), where the regions
    //    overlap the other side and E is smaller;
    //  - the bound is not loose: over all cases E sums to at least 90% of F.
    // Tolerance 1e-9 of the quad's area: closed forms against sums of up to a few hundred
    // clipped pieces, each rounding at ~1e-16 of the coordinates' scale.
    std::mt19937_64 rng(2026);
    int checked = 0;
    double sum_e = 0, sum_f = 0;
    for (int n = 0; n < 300; ++n) {
        const Quad q = random_quad(rng, 2.0, 1e-2, 1.0);
        const detail::QuadGeometry g =
            detail::make_quad_geometry(q.data(), Wrap::clamp, Wrap::clamp);
        if (g.degenerate) continue;
        const auto polys = regions(g);
        const int k_first = detail::level_floor(g) + 2;
        for (int k = k_first; k < k_first + 8; k += 3)
            for (const StripAxis axis : {StripAxis::columns, StripAxis::rows}) {
                const detail::CoverAxis a = detail::make_cover_axis(g, axis);
                double area = 0, inside = 0;
                detail::for_each_fragment(
                    a, k, axis,
                    [&](double x0, double y0, double x1, double y1) {
                        area += (x1 - x0) * (y1 - y0);
                        for (const auto& p : polys) inside += clipped_area(p, x0, y0, x1, y1);
                    },
                    CoverShape::balanced);
                const double e = area - inside, d = g.area - inside;
                const double s_fr = detail::cover_area_closed(a, k);
                const double lower = detail::cover_area_lower_bound(a, k, g.area);
                const double f = detail::balanced_excess(s_fr, lower, g.area);
                const double tol = 1e-9 * g.area;
                EXPECT_NEAR(area, s_fr - (lower - g.area), tol) << describe(q) << " level " << k;
                EXPECT_LE(e, f + tol) << describe(q) << " level " << k;
                EXPECT_LE(d, e + tol) << describe(q) << " level " << k;
                sum_e += e;
                sum_f += f;
                ++checked;
            }
    }
    std::printf("[ balanced ] %d covers: E / F = %.4f\n", checked, sum_e / sum_f);
    EXPECT_GT(checked, 1000);
    EXPECT_GE(sum_e, 0.9 * sum_f);
}

/// A texture that makes the balanced cover's error as large as it can be: one-texel
/// checkers, so the excess and deficit triangles of a strip lie on texels of either colour.
Image texel_checker(int n) {
    Image img(n, n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < 4; ++c) img.at(i, j, c) = ((i + j) & 1) ? 1.0 : 0.0;
    return img;
}

/// Long, thin, rotated quads over many tiles: the footprints the balanced cover is for.
Quad needle(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    const double angle = 6.283185307179586 * u(rng);
    const double length = std::exp(std::log(0.05) + u(rng) * std::log(400.0));  // 0.05..20 tiles
    const double aniso = std::exp(u(rng) * std::log(300.0));                    // 1..300
    const double width = length / aniso, taper = 0.3 + 0.7 * u(rng);
    const double cx = -30 + 60 * u(rng), cy = -30 + 60 * u(rng);
    const double ca = std::cos(angle), sa = std::sin(angle);
    const Vec2 local[4] = {{-length / 2, -width / 2},
                           {length / 2, -width * taper / 2},
                           {length / 2, width * taper / 2},
                           {-length / 2, width / 2}};
    Quad q;
    for (int i = 0; i < 4; ++i)
        q[std::size_t(i)] = {cx + local[i].x * ca - local[i].y * sa,
                             cy + local[i].x * sa + local[i].y * ca};
    return q;
}

TEST(BalancedCover, ColourErrorWithinDeltaTimesRange) {
    // Every wrap mode, each delta in {0.5 .. 0.01}, on uniform noise and on the one-texel
    // checker, over random quads (convex, concave, bow-tie) and needles (long thin rotated
    // quads over up to 20 tiles). Reference: the exact mode. Expected per channel: colour
    // error <= area_error x range <= delta x range (+1e-12 for rounding), unless
    // QUAD_LEVEL_CAPPED; and |cover_area - area| / area <= area_error (the cover's area is the
    // quad's plus E - D, with 0 <= E - D <= E). Both the pure balanced cover (cover_only) and
    // the default path are checked.
    struct Case {
        const char* name;
        Image img;
    };
    const Case cases[] = {{"noise", random_image(32, 32, 7)}, {"texel checker", texel_checker(32)}};
    std::mt19937_64 rng(77);
    double worst = 0;
    int total = 0;
    for (const Case& c : cases) {
        const PackedTexture t = make_texture(c.img);
        const auto range = value_range(c.img);
        for (int n = 0; n < 120; ++n) {
            const Quad q = n % 2 ? needle(rng) : random_quad(rng, 4.0, 1e-3, 3.0);
            const Wrap w = Wrap(n % 4);
            SampleOptions so;
            so.wrap_u = so.wrap_v = w;
            so.border = {0.0, 1.0, 0.5, 1.0};  // inside [0, 1]: the range stays the texture's
            QuadResult x;
            if (exact(*t.texture, q, so, &x) != Status::ok) continue;
            if (x.stats.flags & QUAD_DEGENERATE) continue;
            for (const double delta : {0.5, 0.2, 0.1, 0.05, 0.02, 0.01})
                for (const bool cover_only : {true, false}) {
                    QuadOptions o;
                    static_cast<SampleOptions&>(o) = so;
                    o.delta = delta;
                    o.cover_only = cover_only;
                    o.fragment_shape = FragmentShape::balanced;
                    QuadResult r;
                    Error e;
                    ASSERT_EQ(t.texture->integrate_quad(q.data(), o, &r, &e), Status::ok)
                        << e.message << " " << describe(q);
                    ++total;
                    if (r.stats.flags & QUAD_LEVEL_CAPPED) continue;
                    EXPECT_LE(r.stats.area_error, delta) << describe(q);
                    if (r.stats.set != FragmentSet::none) {
                        EXPECT_LE(std::fabs(r.cover_area - r.area) / r.area,
                                  r.stats.area_error * (1 + 1e-9) + 1e-12)
                            << describe(q);
                    }
                    for (int k = 0; k < 4; ++k) {
                        const double err = std::fabs(channel(r.color, k) - channel(x.color, k));
                        const double bound = r.stats.area_error * range[std::size_t(k)];
                        EXPECT_LE(err, bound + 1e-12)
                            << c.name << " " << describe(q) << " delta " << delta;
                        if (range[std::size_t(k)] > 0)
                            worst = std::max(worst, err / (delta * range[std::size_t(k)]));
                    }
                }
        }
    }
    std::printf("[ balanced ] %d covers: worst colour error %.3f of delta x range\n", total, worst);
    EXPECT_GT(total, 2000);
}

TEST(BalancedCover, AgreesWithDenseSupersampling) {
    // An independent reference for the whole path: 1024 x 1024 stratified point samples of
    // the image over the quad (supersample, quad_test_util.hpp), whose own error on a
    // piecewise-constant image is about (boundary texel area) / samples: far below the
    // 0.05 x range the cover may use. Expected: |cover - supersampled| <= 0.05 x range +
    // the supersampling's own rigorous tolerance (quad_test_util.hpp).
    const Image img = random_image(16, 16, 31);
    const PackedTexture t = make_texture(img);
    const auto range = value_range(img);
    std::mt19937_64 rng(5);
    for (int n = 0; n < 6; ++n) {
        const Quad q = needle(rng);
        SampleOptions so;  // periodic
        QuadOptions o;
        o.delta = 0.05;
        o.cover_only = true;
        o.fragment_shape = FragmentShape::balanced;
        QuadResult r;
        ASSERT_EQ(t.texture->integrate_quad(q.data(), o, &r), Status::ok);
        if (r.stats.flags & (QUAD_DEGENERATE | QUAD_LEVEL_CAPPED)) continue;
        const Supersampled ref = supersample(img, q, so, 1024, 11 + std::uint64_t(n));
        for (int k = 0; k < 4; ++k) {
            // The colour: the supersampled integral over the quad's exact area (S_PP).
            const double colour = ref.integral[k] / r.area, tol = ref.tolerance[k] / r.area;
            EXPECT_LE(std::fabs(channel(r.color, k) - colour), 0.05 * range[std::size_t(k)] + tol)
                << describe(q);
        }
    }
}

}  // namespace
}  // namespace areal::test
