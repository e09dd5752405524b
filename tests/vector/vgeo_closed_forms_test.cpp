// The VGEO closed forms' shortcuts (vgeo.hpp): a segment wholly above, below or beside the
// rectangle or polygon is decided from its end heights and the region's box, without the
// heights along it. Each shortcut against the full computation (bit for bit where the
// comment promises it, within 1e-15 where the full loop sums rounding noise to what is
// exactly zero) and both against an independent reference: the region above the segment
// clipped out of the rectangle or polygon in long double (Sutherland-Hodgman), its shoelace
// area. Segments are drawn to land in every case (above, below, beside, crossing).
#include <areal/format/vgeo.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "long_double_polygon.hpp"

namespace {

using areal::format::LocalSegment;

using areal::vtest::ld::clip;
using areal::vtest::ld::P;
using areal::vtest::ld::shoelace;

/// The unit-weight field of s over the convex polygon: the area of its part with
/// x0 <= x <= x1 and y below the segment's line (y < y_s(x), y downwards).
long double reference(const LocalSegment& s, std::vector<P> poly) {
    const long double x0 = s.x0, y0 = s.y0, x1 = s.x1, y1 = s.y1;
    poly = clip(poly, [&](P p) { return p.x - x0; });
    poly = clip(poly, [&](P p) { return x1 - p.x; });
    poly = clip(poly, [&](P p) { return (y0 + (y1 - y0) * (p.x - x0) / (x1 - x0)) - p.y; });
    return poly.size() < 3 ? 0 : shoelace(poly);
}

struct Draw {
    std::mt19937_64 rng{20261225};
    double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

    /// A small convex quad (a jittered rectangle) inside [0.3, 0.7]^2.
    std::vector<double> quad() {
        const double cx = u(0.35, 0.65), cy = u(0.35, 0.65), w = u(0.01, 0.1), h = u(0.01, 0.1);
        const double j = 0.2 * std::min(w, h);
        return {cx - w + u(0, j), cy - h + u(0, j), cx + w - u(0, j), cy - h + u(0, j),
                cx + w - u(0, j), cy + h - u(0, j), cx - w + u(0, j), cy + h - u(0, j)};
    }
    /// A segment in one of five places against [0.2, 0.8]^2's middle: 0 above it, 1 below
    /// it, 2 beside it, 3 crossing it, 4 anywhere.
    LocalSegment segment(int where) {
        double x0 = u(0, 0.9), x1 = x0 + u(0.01, 1 - x0);
        double y0 = u(0, 1), y1 = u(0, 1);
        if (where == 0) y0 = u(0, 0.25), y1 = u(0, 0.25);
        if (where == 1) y0 = u(0.75, 1), y1 = u(0.75, 1);
        if (where == 2) x0 = u(0, 0.2), x1 = x0 + u(0.01, 0.25 - x0);
        if (where == 3) y0 = u(0, 0.3), y1 = u(0.7, 1);
        return {x0, y0, x1, y1};
    }
};

std::vector<P> points(const std::vector<double>& xy) {
    std::vector<P> p;
    for (std::size_t i = 0; i + 1 < xy.size(); i += 2) p.push_back({xy[i], xy[i + 1]});
    return p;
}

TEST(VgeoClosedForms, PolygonShortcutsMatchTheLoopAndTheClippedReference) {
    Draw d;
    int cases[4] = {0, 0, 0, 0};  // beside, above, below, crossing
    for (int k = 0; k < 20000; ++k) {
        const int where = k % 5;
        const LocalSegment s = d.segment(where);
        const std::vector<double> xy = d.quad();
        const std::size_t n = xy.size() / 2;
        const areal::format::PolygonBox box = areal::format::polygon_box(xy.data(), n);
        const double loop = areal::format::segment_polygon_signed(s, xy.data(), n);
        const double fast = areal::format::segment_polygon_signed(s, xy.data(), n, box);
        const bool beside = s.x1 <= box.x0 || s.x0 >= box.x1;
        const bool above = std::max(s.y0, s.y1) <= box.y0;
        const bool below = std::min(s.y0, s.y1) >= box.y1;
        // (Where no shortcut applies both sides are the loop itself: nothing to compare.)
        if (beside || below) {
            EXPECT_EQ(fast, loop) << k;  // the same terms in the same order
        } else if (above) {
            EXPECT_EQ(fast, 0.0) << k;
            EXPECT_LE(std::fabs(loop), 1e-15) << k;  // what the loop's cancellation leaves
        }
        cases[beside ? 0 : above ? 1 : below ? 2 : 3]++;
        // Independent: the polygon is counter-clockwise in (x, y), so the enclosed region's
        // integral is -fast (the sign rule of segment_polygon_signed). Quad areas are up to
        // 0.04: 1e-15 absolute is 2.5e-14 of the largest, about 25 times the rounding of a
        // few dozen double terms, and far below the area a wrong shortcut would add or drop;
        // the long-double reference is finer still.
        const long double ref = reference(s, points(xy));
        EXPECT_NEAR(-fast, double(ref), 1e-15) << k << " case " << where;
        // The moments' m0 is the same integral.
        const areal::format::Moments m =
            areal::format::segment_polygon_moments(s, xy.data(), n, box);
        const areal::format::Moments ml = areal::format::segment_polygon_moments(s, xy.data(), n);
        if (beside || above) {
            EXPECT_EQ(m.m0, 0.0);
            EXPECT_EQ(m.mx, 0.0);
            EXPECT_EQ(m.my, 0.0);
            EXPECT_LE(std::fabs(ml.m0), 1e-15);
            EXPECT_LE(std::fabs(ml.mx), 1e-15);
            EXPECT_LE(std::fabs(ml.my), 1e-15);
        }
        EXPECT_NEAR(-m.m0, double(ref), 1e-15) << k;
    }
    // Every branch was taken many times (the draw is fixed, so this guards the draw).
    for (int c : cases) EXPECT_GT(c, 1000);
}

TEST(VgeoClosedForms, RectangleShortcutsMatchClampedAreaAndTheClippedReference) {
    Draw d;
    int above = 0, below = 0;
    for (int k = 0; k < 20000; ++k) {
        const LocalSegment s = d.segment(k % 5);
        const double a = d.u(0.2, 0.5), b = a + d.u(0.001, 0.3);
        const double c = d.u(0.3, 0.5), e = c + d.u(0.001, 0.2);
        const double fast = areal::format::segment_rect(s, a, b, c, e);
        // The full computation, as segment_rect was before its shortcuts.
        const double lo = std::max(a, s.x0), hi = std::min(b, s.x1);
        const double full =
            hi > lo ? areal::format::clamped_area(lo, hi, s.at(lo), s.at(hi), c, e) : 0.0;
        EXPECT_EQ(fast, full) << k;  // bit for bit, shortcut or not
        above += hi > lo && std::max(s.y0, s.y1) <= c;
        below += hi > lo && std::min(s.y0, s.y1) >= e;
        const long double ref = reference(s, {{a, c}, {b, c}, {b, e}, {a, e}});
        EXPECT_NEAR(fast, double(ref), 1e-15) << k;
        // The moments: m0 is the same area, and the shortcut (wholly above: zero) and the
        // stored end heights (at_in) leave the loop's value bit for bit.
        const areal::format::Moments m = areal::format::segment_rect_moments(s, a, b, c, e);
        EXPECT_NEAR(m.m0, double(ref), 1e-15) << k;
        if (hi > lo && std::max(s.y0, s.y1) > c) {
            const double ya = s.at(lo), yb = s.at(hi);
            if (!(ya <= c && yb <= c)) {
                areal::format::Moments loop;  // segment_rect_moments' loop, with at()
                const double dy = yb - ya;
                areal::format::for_each_clamp_piece(ya, yb, c, e, [&](double t0, double t1) {
                    const double ym = ya + dy * (0.5 * (t0 + t1));
                    if (ym <= c) return;
                    const double h0 = ym >= e ? e : std::min(std::max(ya + dy * t0, c), e);
                    const double h1 = ym >= e ? e : std::min(std::max(ya + dy * t1, c), e);
                    areal::format::add_slab(&loop, lo + (hi - lo) * t0, lo + (hi - lo) * t1, h0, h1,
                                            c);
                });
                EXPECT_EQ(m.m0, loop.m0) << k;
                EXPECT_EQ(m.mx, loop.mx) << k;
                EXPECT_EQ(m.my, loop.my) << k;
            }
        } else {
            EXPECT_EQ(m.m0, 0.0);
            EXPECT_EQ(m.mx, 0.0);
            EXPECT_EQ(m.my, 0.0);
        }
    }
    EXPECT_GT(above, 1000);
    EXPECT_GT(below, 1000);
}

}  // namespace
