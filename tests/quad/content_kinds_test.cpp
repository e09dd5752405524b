// Every quad and polygon query over every content kind (content_fixtures.hpp: a raster leaf,
// a uniform leaf, a multi-level tree with NMEA, the same tree as format 1.0) and every wrap
// mode, against independent references:
//   - stratified supersampling of the content's model image (rigorous Hoeffding tolerance,
//     quad_test_util.hpp), for the exact integral;
//   - the model image packed as a raster (a different payload and walk: one RSAT leaf and
//     Green's theorem), for the exact integral to a tight tolerance;
//   - the exact integral itself, for the cover (eq. 5: |colour error| <= delta * range) and
//     for integrate_polygon (the same region by another entry point).
#include "content_fixtures.hpp"
#include "quad_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <tuple>

namespace areal::test {
namespace {

/// The model packed as a raster leaf: its fixed point holds values to 2^-40 per texel
/// (spec_fraction_bits for an 8 x 8 image of values in [0,1]).
constexpr double TWIN_TOLERANCE = 1e-10;

/// A covered node contributes mean x area; with NMEA the mean is the exact double average,
/// without it (format 1.0) it is rounded to float: relative 2^-24 per node, bounded here by
/// 1e-7 of the region's area (values <= 1).
double twin_tolerance(ContentKind k) { return k == ContentKind::tree_1_0 ? 1e-7 : TWIN_TOLERANCE; }

using Param = std::tuple<ContentKind, Wrap, Wrap>;

class ContentKinds : public ::testing::TestWithParam<Param> {};

SampleOptions options_for(const Param& p) {
    SampleOptions o;
    o.wrap_u = std::get<1>(p);
    o.wrap_v = std::get<2>(p);
    o.border = {0.2 * 0.6, 0.3 * 0.6, 0.1 * 0.6, 0.6};
    return o;
}

double max_range(const Image& img, const SampleOptions& o) {
    double r = 0;
    const auto range = value_range(img);
    for (int c = 0; c < 4; ++c) {
        double lo = channel(o.border, c), hi = lo;
        for (int j = 0; j < img.height; ++j)
            for (int i = 0; i < img.width; ++i)
                lo = std::min(lo, img.at(i, j, c)), hi = std::max(hi, img.at(i, j, c));
        r = std::max(r, std::max(range[std::size_t(c)], hi - lo));
    }
    return r;
}

TEST_P(ContentKinds, ExactMatchesSupersamplingAndTheRasterTwin) {
    const Param p = GetParam();
    const ContentFixture f = make_content(std::get<0>(p));
    const PackedTexture twin = make_texture(f.model);
    const SampleOptions o = options_for(p);
    std::mt19937_64 rng(1000 + std::uint64_t(std::get<1>(p)) * 4 + std::uint64_t(std::get<2>(p)));
    for (int k = 0; k < 8; ++k) {
        const Quad q = random_quad(rng, 2.5, 0.05, 3.0);
        QuadResult r, t;
        if (exact(*f.texture.texture, q, o, &r) != Status::ok) continue;
        if (r.stats.flags & QUAD_DEGENERATE) continue;
        ASSERT_EQ(exact(*twin.texture, q, o, &t), Status::ok);
        const Supersampled s = supersample(f.model, q, o, 300, 7 + std::uint64_t(k));
        for (int c = 0; c < 4; ++c) {
            EXPECT_NEAR(channel(r.integral, c), s.integral[c], s.tolerance[c])
                << content_name(f.kind) << " channel " << c << " " << describe(q);
            EXPECT_NEAR(channel(r.integral, c), channel(t.integral, c),
                        twin_tolerance(f.kind) * (r.area + 1e-300) + 1e-15)
                << content_name(f.kind) << " channel " << c << " " << describe(q);
        }
    }
}

TEST_P(ContentKinds, CoverAndDefaultMeetDeltaAgainstExact) {
    const Param p = GetParam();
    const ContentFixture f = make_content(std::get<0>(p));
    QuadOptions o;
    static_cast<SampleOptions&>(o) = options_for(p);
    o.delta = 0.05;
    const double range = max_range(f.model, o);
    std::mt19937_64 rng(2000 + std::uint64_t(std::get<1>(p)) * 4 + std::uint64_t(std::get<2>(p)));
    for (int k = 0; k < 30; ++k) {
        const Quad q = random_quad(rng, 3.0, 0.01, 5.0);
        QuadResult e, c, d;
        ASSERT_EQ(exact(*f.texture.texture, q, o, &e), Status::ok);
        if (e.stats.flags & QUAD_DEGENERATE) continue;
        ASSERT_EQ(cover(*f.texture.texture, q, o, &c), Status::ok);
        ASSERT_EQ(f.texture.texture->integrate_quad(q.data(), o, &d), Status::ok);
        // The balanced cover alone (the default takes the exact path where it is cheaper).
        QuadOptions ob = o;
        ob.fragment_shape = FragmentShape::balanced;
        QuadResult b;
        ASSERT_EQ(cover(*f.texture.texture, q, ob, &b), Status::ok);
        // Eq. (5) bounds the colour's error by the achieved area error times the range (for
        // balanced fragments, the excess area's: CoverShape); a capped or fallen-back cover
        // reports what it achieved.
        const double bound_c = std::max(o.delta, c.stats.area_error) * range + 1e-12;
        const double bound_d = std::max(o.delta, d.stats.area_error) * range + 1e-12;
        const double bound_b = std::max(o.delta, b.stats.area_error) * range + 1e-12;
        for (int ch = 0; ch < 4; ++ch) {
            EXPECT_NEAR(channel(b.color, ch), channel(e.color, ch), bound_b)
                << content_name(f.kind) << " balanced cover " << describe(q);
            EXPECT_NEAR(channel(c.color, ch), channel(e.color, ch), bound_c)
                << content_name(f.kind) << " cover " << describe(q);
            EXPECT_NEAR(channel(d.color, ch), channel(e.color, ch), bound_d)
                << content_name(f.kind) << " default " << describe(q);
        }
    }
}

TEST_P(ContentKinds, PolygonEntryPointMatchesTheQuad) {
    const Param p = GetParam();
    const ContentFixture f = make_content(std::get<0>(p));
    const SampleOptions o = options_for(p);
    std::mt19937_64 rng(3000 + std::uint64_t(std::get<1>(p)) * 4 + std::uint64_t(std::get<2>(p)));
    for (int k = 0; k < 20; ++k) {
        const Quad q = random_quad(rng, 3.0, 0.01, 4.0);
        QuadResult e;
        ASSERT_EQ(exact(*f.texture.texture, q, o, &e), Status::ok);
        if (e.stats.flags & (QUAD_DEGENERATE | QUAD_SELF_INTERSECTING)) continue;
        AreaIntegral a;
        Error err;
        ASSERT_EQ(f.texture.texture->integrate_polygon(q.data(), 4, o, &a, &err), Status::ok)
            << err.message;
        EXPECT_NEAR(a.area, e.area, 1e-12 * e.area);
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(channel(a.integral, c), channel(e.integral, c), 1e-12 * (e.area + 1))
                << content_name(f.kind) << " " << describe(q);
    }
}

/// A star-shaped polygon of n vertices around (cx, cy), radii in [0.3, 1] * r.
std::vector<Vec2> star(std::mt19937_64& rng, int n, double cx, double cy, double r) {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<Vec2> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double a = 6.283185307179586 * (i + 0.8 * u01(rng)) / n;
        const double rad = r * (0.3 + 0.7 * u01(rng));
        v[std::size_t(i)] = {cx + rad * std::cos(a), cy + rad * std::sin(a)};
    }
    return v;
}

// A polygon of many vertices is the sum of the triangles of a fan from its centre (signed
// integrals add); its integral is also the raster twin's.
TEST_P(ContentKinds, PolygonsAreAdditiveAndMatchTheTwin) {
    const Param p = GetParam();
    const ContentFixture f = make_content(std::get<0>(p));
    const PackedTexture twin = make_texture(f.model);
    const SampleOptions o = options_for(p);
    std::mt19937_64 rng(4000 + std::uint64_t(std::get<1>(p)) * 4 + std::uint64_t(std::get<2>(p)));
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int k = 0; k < 6; ++k) {
        const int n = 5 + int(u01(rng) * 40);
        const double cx = (u01(rng) * 2 - 1) * 2, cy = (u01(rng) * 2 - 1) * 2;
        const std::vector<Vec2> v = star(rng, n, cx, cy, 0.05 + 1.5 * u01(rng));
        AreaIntegral whole, twin_whole;
        Error err;
        ASSERT_EQ(f.texture.texture->integrate_polygon(v.data(), v.size(), o, &whole, &err),
                  Status::ok)
            << err.message;
        ASSERT_EQ(twin.texture->integrate_polygon(v.data(), v.size(), o, &twin_whole, &err),
                  Status::ok)
            << err.message;
        Rgba parts;
        double area = 0;
        for (int i = 0; i < n; ++i) {
            const Vec2 t[3] = {{cx, cy}, v[std::size_t(i)], v[std::size_t((i + 1) % n)]};
            AreaIntegral a;
            ASSERT_EQ(f.texture.texture->integrate_polygon(t, 3, o, &a, &err), Status::ok)
                << err.message;
            parts.r += a.integral.r, parts.g += a.integral.g, parts.b += a.integral.b,
                parts.a += a.integral.a;
            area += a.area;
        }
        EXPECT_NEAR(whole.area, area, 1e-12 * area);
        // Additivity to double rounding: each piece's integral is exact to a few ulps of
        // its own magnitude (<= its area), n pieces. Without NMEA (format 1.0) a covered
        // node's float mean is not the mean of its leaves, so pieces that cover a node and
        // pieces that descend into it differ at float precision.
        const double additive = f.kind == ContentKind::tree_1_0 ? 1e-7 : 1e-12;
        for (int c = 0; c < 4; ++c) {
            EXPECT_NEAR(channel(whole.integral, c), channel(parts, c), additive * (area + 1))
                << content_name(f.kind) << " n " << n;
            EXPECT_NEAR(channel(whole.integral, c), channel(twin_whole.integral, c),
                        twin_tolerance(f.kind) * (area + 1e-300) + 1e-15)
                << content_name(f.kind) << " n " << n;
        }
    }
}

std::string param_name(const ::testing::TestParamInfo<Param>& info) {
    static const char* const W[] = {"periodic", "clamp", "mirror", "border"};
    return std::string(content_name(std::get<0>(info.param))) + "_" +
           W[int(std::get<1>(info.param))] + "_" + W[int(std::get<2>(info.param))];
}

INSTANTIATE_TEST_SUITE_P(
    AllKinds, ContentKinds,
    ::testing::Combine(::testing::Values(ContentKind::raster, ContentKind::uniform,
                                         ContentKind::tree, ContentKind::tree_1_0),
                       ::testing::Values(Wrap::periodic, Wrap::clamp, Wrap::mirror, Wrap::border),
                       ::testing::Values(Wrap::periodic, Wrap::clamp)),
    param_name);

// The wrong answer of the issue that started this suite: a 9-node tree under clamp, a quad
// right of the unit texture. Before the fix the exact mode gave 0 (the band mapping started
// its minimum at 1, so the piece landed outside the band).
TEST(ContentKindsClamp, NineNodeTreeRightOfTheTexture) {
    TreeSpec root;
    root.kids.resize(4);
    const double leaf[4][4] = {
        {0.9, 0.9, 0.9, 0.9}, {0.9, 0.9, 0.9, 0.9}, {0.1, 0.1, 0.1, 1.0}, {0.5, 0.2, 0.1, 0.6}};
    for (int k = 0; k < 4; ++k)
        for (int c = 0; c < 4; ++c) root.kids[std::size_t(k)].colour[c] = leaf[k][c];
    root.kids[1].kids.resize(4);  // 9 nodes: a split top-right child
    for (auto& g : root.kids[1].kids)
        for (int c = 0; c < 4; ++c) g.colour[c] = 0.9;
    for (int c = 0; c < 4; ++c) {
        double s = 0;
        for (const auto& k : root.kids) s += k.colour[c];
        root.colour[c] = s * 0.25;
    }
    const PackedTexture t = open_bytes(tree_bytes(root, true));
    ASSERT_EQ(t.texture->info().node_count, 9u);
    SampleOptions o;
    o.wrap_u = o.wrap_v = Wrap::clamp;
    for (double x0 : {2.1, 1.5}) {
        const Quad q = {Vec2{x0, 0.1}, Vec2{2.5, 0.1}, Vec2{2.5, 0.4}, Vec2{x0, 0.4}};
        QuadResult e;
        ASSERT_EQ(exact(*t.texture, q, o, &e), Status::ok);
        AreaIntegral r;
        ASSERT_EQ(t.texture->integrate_rect(x0, 0.1, 2.5, 0.4, o, &r), Status::ok);
        // The right edge there is the top-right child's colour, 0.9 in every channel.
        EXPECT_NEAR(e.color.r, 0.9, 1e-15) << x0;
        EXPECT_NEAR(e.integral.r, r.integral.r, 1e-15) << x0;
        QuadOptions co;
        static_cast<SampleOptions&>(co) = o;
        QuadResult c;
        ASSERT_EQ(cover(*t.texture, q, co, &c), Status::ok);
        EXPECT_NEAR(c.color.r, 0.9, 1e-15) << x0;
    }
}

// A v1.0 file (no NMEA) stays readable and integrates with its float means.
TEST(ContentKindsFormat, Version10TreeReadsWithFloatMeans) {
    const ContentFixture f = make_content(ContentKind::tree_1_0);
    AreaIntegral a;
    ASSERT_EQ(f.texture.texture->integrate_rect(0, 0, 1, 1, {}, &a), Status::ok);
    EXPECT_EQ(a.integral.r, double(float(f.tree.colour[0])));
}

// With NMEA a region is the sum of its parts to double rounding, on non-dyadic content
// (float means lose this at 1e-8: the float mean of a quarter is not the sum of the float
// means of its leaves).
TEST(ContentKindsFormat, TreeIntegralsAreAdditive) {
    const ContentFixture f = make_content(ContentKind::tree, 11);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        double u0 = u01(rng), u1 = u01(rng), v0 = u01(rng), v1 = u01(rng);
        if (u0 > u1) std::swap(u0, u1);
        if (v0 > v1) std::swap(v0, v1);
        const double um = u0 + (u1 - u0) * u01(rng), vm = v0 + (v1 - v0) * u01(rng);
        AreaIntegral whole, a, b, c, d;
        const Texture& t = *f.texture.texture;
        ASSERT_EQ(t.integrate_rect(u0, v0, u1, v1, {}, &whole), Status::ok);
        ASSERT_EQ(t.integrate_rect(u0, v0, um, vm, {}, &a), Status::ok);
        ASSERT_EQ(t.integrate_rect(um, v0, u1, vm, {}, &b), Status::ok);
        ASSERT_EQ(t.integrate_rect(u0, vm, um, v1, {}, &c), Status::ok);
        ASSERT_EQ(t.integrate_rect(um, vm, u1, v1, {}, &d), Status::ok);
        // Each integral is a sum of at most ~4 * 2^3 * 4 terms of magnitude <= its area,
        // each exact to an ulp: 1e-14 of the area is generous and 1e6 x tighter than float.
        const double sum = a.integral.g + b.integral.g + c.integral.g + d.integral.g;
        EXPECT_NEAR(whole.integral.g, sum, 1e-14) << k;
    }
    // The quarter of the probe: the root's quarter against its leaves.
    AreaIntegral q;
    ASSERT_EQ(f.texture.texture->integrate_rect(0, 0, 0.5, 0.5, {}, &q), Status::ok);
    EXPECT_NEAR(q.integral.r, f.tree.kids[0].colour[0] * 0.25, 1e-17);
}

}  // namespace
}  // namespace areal::test
