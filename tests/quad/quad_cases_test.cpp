// The hard cases of issue 3, each a test with its expected behaviour written down, through
// the public API (Texture::integrate_quad, integrate_quad_exact, integrate_quads).
#include "quad_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace areal::test {
namespace {

const Image& image16() {
    static const Image img = random_image(16, 16, 7);
    return img;
}
const Texture& tex16() {
    static const PackedTexture t = make_texture(image16());
    return *t.texture;
}

Rgba texel(const Image& img, int i, int j) {
    return {img.at(i, j, 0), img.at(i, j, 1), img.at(i, j, 2), img.at(i, j, 3)};
}

Rgba image_mean(const Image& img) {
    Rgba m;
    for (int j = 0; j < img.height; ++j)
        for (int i = 0; i < img.width; ++i) {
            m.r += img.at(i, j, 0), m.g += img.at(i, j, 1), m.b += img.at(i, j, 2),
                m.a += img.at(i, j, 3);
        }
    const double n = double(img.width) * img.height;
    return {m.r / n, m.g / n, m.b / n, m.a / n};
}

void expect_near(const Rgba& a, const Rgba& b, double tol, const std::string& what) {
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(channel(a, k), channel(b, k), tol) << what << ", channel " << k;
}

/// Bit-identical results (every field).
void expect_identical(const QuadResult& a, const QuadResult& b, const std::string& what) {
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(channel(a.color, k), channel(b.color, k)) << what << ", colour channel " << k;
        EXPECT_EQ(channel(a.integral, k), channel(b.integral, k)) << what << ", integral " << k;
    }
    EXPECT_EQ(a.area, b.area) << what;
    EXPECT_EQ(a.cover_area, b.cover_area) << what;
    EXPECT_EQ(a.stats.level, b.stats.level) << what;
    EXPECT_EQ(a.stats.level_eq9, b.stats.level_eq9) << what;
    EXPECT_EQ(a.stats.set, b.stats.set) << what;
    EXPECT_EQ(a.stats.fragments, b.stats.fragments) << what;
    EXPECT_EQ(a.stats.child_fragments, b.stats.child_fragments) << what;
    EXPECT_EQ(a.stats.refinements, b.stats.refinements) << what;
    EXPECT_EQ(a.stats.area_error, b.stats.area_error) << what;
    EXPECT_EQ(a.stats.flags, b.stats.flags) << what;
}

/// Options for the article's cover (cover_only: these tests check the cover itself).
QuadOptions with_delta(double delta, Wrap w = Wrap::periodic) {
    QuadOptions o;
    o.cover_only = true;
    o.delta = delta;
    o.wrap_u = o.wrap_v = w;
    return o;
}

/// The cover's colour error against the exact mode is at most delta times the value range:
/// colour = (S c_Q + e S c_E) / (S (1 + e)) with e the achieved error (5) <= delta, so
/// |colour - c_Q| = e |c_E - c_Q| / (1 + e) < delta * range. 1e-12 absorbs rounding.
void expect_within_delta(const QuadResult& c, const QuadResult& x, double delta,
                         const std::array<double, 4>& range, const std::string& what) {
    for (int k = 0; k < 4; ++k)
        EXPECT_LE(std::fabs(channel(c.color, k) - channel(x.color, k)), delta * range[k] + 1e-12)
            << what << ", channel " << k << ", area error " << c.stats.area_error;
}

/// Exact mode against stratified supersampling (1500^2 = 2.25e6 samples), per channel, with
/// the Hoeffding tolerance of supersample() (quad_test_util.hpp).
void expect_matches_supersampling(const Image& img, const Texture& t, const Quad& q,
                                  const SampleOptions& o, const std::string& what) {
    QuadResult x;
    ASSERT_EQ(exact(t, q, o, &x), Status::ok);
    const Supersampled s = supersample(img, q, o, 1500, 99);
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(channel(x.integral, k), s.integral[k], s.tolerance[k])
            << what << ", channel " << k << ", " << s.boundary_strata << " boundary strata";
}

// ---- Degenerate quads ----------------------------------------------------------------------
// Expected: status ok, QUAD_DEGENERATE, area = cover_area = 0, integral 0, and the colour is
// the point sample at the corners' centroid (the mean over a vanishing region around it),
// in the exact mode and in the cover mode alike.

void expect_point_sample(const Quad& q, const Rgba& expected, const SampleOptions& o = {}) {
    QuadOptions co;
    static_cast<SampleOptions&>(co) = o;
    QuadResult c, x;
    ASSERT_EQ(cover(tex16(), q, co, &c), Status::ok);
    ASSERT_EQ(exact(tex16(), q, o, &x), Status::ok);
    for (const QuadResult* r : {&c, &x}) {
        EXPECT_TRUE(r->stats.flags & QUAD_DEGENERATE) << describe(q);
        EXPECT_EQ(r->area, 0.0);
        EXPECT_EQ(r->cover_area, 0.0);
        EXPECT_EQ(r->integral.r, 0.0);
        EXPECT_EQ(r->stats.set, FragmentSet::none);
        expect_near(r->color, expected, 1e-12, describe(q));
    }
}

TEST(Degenerate, AllCornersEqual) {
    // (0.3, 0.7) is in texel (4, 11) of the 16 x 16 image; 1e7 tiles away, the same texel.
    expect_point_sample({{{0.3, 0.7}, {0.3, 0.7}, {0.3, 0.7}, {0.3, 0.7}}},
                        texel(image16(), 4, 11));
    expect_point_sample({{{1e7 + 0.3, 0.7}, {1e7 + 0.3, 0.7}, {1e7 + 0.3, 0.7}, {1e7 + 0.3, 0.7}}},
                        texel(image16(), 4, 11));
}

TEST(Degenerate, CollinearCorners) {
    // Centroid (0.25, 0.25): texel (4, 4).
    expect_point_sample({{{0.1, 0.1}, {0.2, 0.2}, {0.4, 0.4}, {0.3, 0.3}}}, texel(image16(), 4, 4));
}

TEST(Degenerate, ZeroAreaSliver) {
    // A sliver folded onto itself, a-b-a-b: centroid (0.5, 0.45), texel (8, 7).
    expect_point_sample({{{0.1, 0.7}, {0.9, 0.2}, {0.1, 0.7}, {0.9, 0.2}}}, texel(image16(), 8, 7));
    // Border wrap: a point outside [0,1)^2 samples the border colour.
    SampleOptions o;
    o.wrap_u = o.wrap_v = Wrap::border;
    o.border = {0.25, 0.5, 0.125, 1.0};
    expect_point_sample({{{1.5, 0.5}, {1.5, 0.5}, {1.5, 0.5}, {1.5, 0.5}}}, o.border, o);
}

// ---- Concave and self-intersecting quads ---------------------------------------------------

TEST(Shapes, ConcaveQuad) {
    // A dart, concave at (0.35, 0.5). Expected: not flagged; exact mode matches
    // supersampling; the cover is within delta of the exact mode; S_PP is the shoelace area.
    const Quad q{{{0.1, 0.1}, {0.9, 0.4}, {0.1, 0.9}, {0.35, 0.5}}};
    const double shoelace = 0.5 * std::fabs((0.9 - 0.1) * (0.9 - 0.1) - (0.1 - 0.1) * (0.4 - 0.1) +
                                            (0.1 - 0.1) * (0.5 - 0.1) - (0.35 - 0.1) * (0.9 - 0.1));
    expect_matches_supersampling(image16(), tex16(), q, {}, describe(q));
    const auto range = value_range(image16());
    QuadResult x;
    exact(tex16(), q, {}, &x);
    EXPECT_EQ(x.stats.flags, 0u);
    EXPECT_NEAR(x.area, shoelace, 1e-15);
    for (double delta : {0.5, 0.1, 0.02}) {
        QuadResult c;
        cover(tex16(), q, with_delta(delta), &c);
        EXPECT_EQ(c.stats.flags, 0u);
        EXPECT_LE(c.stats.area_error, delta);
        expect_within_delta(c, x, delta, range, describe(q));
    }
}

TEST(Shapes, BowTie) {
    // Sides (0.1,0.1)-(0.9,0.8) and (0.9,0.1)-(0.1,0.8) cross at (0.5, 0.45); each lobe is a
    // triangle of base 0.7 and height 0.4: S = 2 * 0.14 = 0.28 (the shoelace would give 0).
    // Expected: QUAD_SELF_INTERSECTING, area 0.28, the union of both lobes integrated.
    const Quad q{{{0.1, 0.1}, {0.9, 0.8}, {0.9, 0.1}, {0.1, 0.8}}};
    QuadResult x;
    exact(tex16(), q, {}, &x);
    EXPECT_TRUE(x.stats.flags & QUAD_SELF_INTERSECTING);
    EXPECT_NEAR(x.area, 0.28, 1e-15);
    expect_matches_supersampling(image16(), tex16(), q, {}, describe(q));
    const auto range = value_range(image16());
    for (double delta : {0.5, 0.1, 0.02}) {
        QuadResult c;
        cover(tex16(), q, with_delta(delta), &c);
        EXPECT_TRUE(c.stats.flags & QUAD_SELF_INTERSECTING);
        EXPECT_NEAR(c.area, 0.28, 1e-15);
        EXPECT_LE(c.stats.area_error, delta);
        expect_within_delta(c, x, delta, range, describe(q));
    }
}

TEST(Shapes, BothOrientationsAndAnyStartGiveTheSameResult) {
    // Expected: the 8 ways of listing the same quad (4 starting corners x 2 orientations)
    // give bit-identical results, cover and exact mode (the corners are put in a canonical
    // order before anything is computed).
    std::mt19937_64 rng(21);
    for (int n = 0; n < 40; ++n) {
        const Quad q = random_quad(rng, 2.0, 0.01, 1.5);
        QuadResult c0, x0;
        cover(tex16(), q, with_delta(0.05), &c0);
        exact(tex16(), q, {}, &x0);
        for (int start = 0; start < 4; ++start)
            for (int dir : {1, -1}) {
                Quad p;
                for (int m = 0; m < 4; ++m) p[m] = q[((start + dir * m) % 4 + 4) % 4];
                QuadResult c, x;
                cover(tex16(), p, with_delta(0.05), &c);
                exact(tex16(), p, {}, &x);
                expect_identical(c, c0, describe(p));
                expect_identical(x, x0, describe(p));
            }
    }
}

TEST(Shapes, SpikeFoldedAlongATileBorder) {
    // (3,2) (3,5.5) (1.5,2) (4,2): the triangle (3,2), (3,5.5), (1.5,2) and a zero-width
    // spike folded back along the tile border y = 2 out to (4,2). Expected: area 2.625 (the
    // spike has none) and the triangle's integral to 1e-12: in tile row 2 the spike makes the
    // row reach tile column 3, which lies outside; the vertical side on the tile border x = 3
    // separates it from the whole tile to its left, which lies inside.
    const Quad spike{{{3, 2}, {3, 5.5}, {1.5, 2}, {4, 2}}};
    const Quad triangle{{{3, 2}, {3, 5.5}, {1.5, 2}, {1.5, 2}}};
    QuadResult a, b;
    exact(tex16(), spike, {}, &a);
    exact(tex16(), triangle, {}, &b);
    EXPECT_EQ(a.area, 2.625);
    expect_near(a.integral, b.integral, 1e-12, "spike");
    expect_matches_supersampling(image16(), tex16(), spike, {}, "spike");
}

// ---- Quads over 10^6 tiles -----------------------------------------------------------------

TEST(Large, AxisAlignedMillionTiles) {
    // [0, 1000]^2 on tile borders, periodic: 10^6 whole tiles. Expected: integral = 10^6 x
    // the unit texture's, colour = the image mean (1e-12: one product per channel), and few
    // fragments: eq. (9) gives k = ceil(log2(4000 / (0.05 * 10^6)) - 1) = -4, strips of 16
    // tiles (the level goes below 0, so the cost does not grow with the tile count), with
    // area error 0 at every level; so plan_cover coarsens MAX_COARSENINGS = 4 levels, to
    // k = -8: strips of 256 tiles, [0,256] .. [768,1000], 4 fragments.
    const Quad q{{{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}}};
    const Rgba mean = image_mean(image16());
    QuadResult x, c;
    exact(tex16(), q, {}, &x);
    cover(tex16(), q, with_delta(0.05), &c);
    expect_near(x.color, mean, 1e-12, "exact");
    expect_near(c.color, mean, 1e-12, "cover");
    EXPECT_NEAR(x.integral.g, 1e6 * mean.g, 1e-6);
    EXPECT_EQ(x.area, 1e6);
    EXPECT_EQ(c.stats.level_eq9, -4);
    EXPECT_EQ(c.stats.level, -8);
    EXPECT_EQ(c.stats.fragments, 4u);
    EXPECT_EQ(c.stats.area_error, 0.0);
    EXPECT_LE(x.stats.child_fragments, 4000u);  // boundary tiles and runs, not 10^6 tiles
}

TEST(Large, RotatedMillionTiles) {
    // A 1000 x 1000 square rotated by 30 degrees (S = 10^6 tiles). Expected: the colour is
    // the image mean to within the share of the tiles its boundary passes through (at most
    // sum |dx| + |dy| + 1 per side = 4 * 1000 * (cos 30 + sin 30) + 4 ~ 5468 tiles, each
    // off by at most the value range: 5468 / 10^6); the cover at delta 0.01 is within delta
    // of the exact mode; neither costs a step per interior tile.
    const double c30 = std::cos(0.5235987755982988), s30 = std::sin(0.5235987755982988);
    const Vec2 o{3.3, -7.1};
    Quad q;
    const double sq[4][2] = {{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}};
    for (int k = 0; k < 4; ++k)
        q[k] = {o.x + sq[k][0] * c30 - sq[k][1] * s30, o.y + sq[k][0] * s30 + sq[k][1] * c30};
    const Rgba mean = image_mean(image16());
    const auto range = value_range(image16());
    QuadResult x, c;
    exact(tex16(), q, {}, &x);
    cover(tex16(), q, with_delta(0.01), &c);
    EXPECT_NEAR(x.area, 1e6, 1e-6);
    for (int k = 0; k < 4; ++k)
        EXPECT_LE(std::fabs(channel(x.color, k) - channel(mean, k)), 5468.0 / 1e6 * range[k]);
    expect_within_delta(c, x, 0.01, range, "rotated 10^6 tiles");
    EXPECT_LT(x.stats.child_fragments, 20000u);
    EXPECT_LT(c.stats.fragments, 2000u);
    EXPECT_EQ(c.stats.flags, 0u);
}

// ---- Far from the origin -------------------------------------------------------------------

TEST(Far, TenMillionPlusFractionEqualsNearOrigin) {
    // Corners with at most 29 fraction bits, so 1e7 + f is exact (ulp(1e7) = 2^-29).
    // Expected: periodic and mirror wrap (1e7 and 2^22 are even) give bit-identical results
    // for the quad at f and at (1e7 + f.x, 2^22 + f.y), in the cover and the exact mode.
    std::mt19937_64 rng(8);
    std::uniform_int_distribution<std::int64_t> frac(0, (std::int64_t(1) << 30) - 1);
    for (int n = 0; n < 25; ++n) {
        Quad near;
        const double cx = std::ldexp(double(frac(rng) >> 1), -29),
                     cy = std::ldexp(double(frac(rng) >> 1), -29);
        for (Vec2& p : near)
            p = {cx + std::ldexp(double(frac(rng) >> 8), -29),
                 cy + std::ldexp(double(frac(rng) >> 8), -29)};
        Quad far = near;
        for (Vec2& p : far) p.x += 1e7, p.y += 4194304.0;
        for (Wrap w : {Wrap::periodic, Wrap::mirror}) {
            for (double delta : {0.05, 0.01, 0.0}) {
                QuadResult a, b;
                cover(tex16(), near, with_delta(delta, w), &a);
                cover(tex16(), far, with_delta(delta, w), &b);
                expect_identical(a, b, describe(far));
            }
        }
    }
}

// ---- Quads of 1e-9 of a texel --------------------------------------------------------------

TEST(Tiny, InsideOneTexel) {
    // A square of side 2^-34 (~0.93e-9 texel of a 16 x 16 texture) rotated by 0.3 rad, inside
    // texel (4, 11). Expected: the colour is that texel's (1e-12: the integral is the texel
    // value times the area, computed with full relative precision), area = the corners'
    // shoelace area (long double, relative to corner a) to 1e-12 relative; the cover mode gives the
    // same colour (its level is capped well below the quad's size, the cap flag may be set, but
    // every fragment lies in the same texel).
    const double s = std::ldexp(1.0, -34), c = std::cos(0.3), sn = std::sin(0.3);
    const Vec2 o{0.3, 0.7};
    const Quad q{{o,
                  {o.x + s * c, o.y + s * sn},
                  {o.x + s * c - s * sn, o.y + s * sn + s * c},
                  {o.x - s * sn, o.y + s * c}}};
    const Rgba t = texel(image16(), 4, 11);
    QuadResult x;
    exact(tex16(), q, {}, &x);
    expect_near(x.color, t, 1e-12, "exact");
    long double ref = 0;
    for (int k = 1; k < 3; ++k)
        ref += (static_cast<long double>(q[k].x) - q[0].x) *
                   (static_cast<long double>(q[k + 1].y) - q[0].y) -
               (static_cast<long double>(q[k + 1].x) - q[0].x) *
                   (static_cast<long double>(q[k].y) - q[0].y);
    EXPECT_NEAR(x.area / double(0.5L * ref), 1.0, 1e-12);
    for (double delta : {0.5, 0.05, 0.01}) {
        QuadResult cv;
        cover(tex16(), q, with_delta(delta), &cv);
        expect_near(cv.color, t, 1e-12, "cover");
        if (cv.stats.area_error > delta) {
            EXPECT_TRUE(cv.stats.flags & QUAD_LEVEL_CAPPED);
        }
    }
}

TEST(Tiny, StraddlingATexelLine) {
    // A diamond of half-diagonal 2^-35 centred on the texel line x = 1/4 (texels 3 | 4 of
    // row 11), all coordinates binary fractions: by symmetry half its area lies in each
    // texel. Expected: exact colour = the two texels' average, to 1e-12 (texel lines are
    // placed relative to the quad, so nothing is lost to the ulp of the coordinates); the
    // cover is within its own achieved error of it.
    const double s = std::ldexp(1.0, -35), y0 = 0.6875 + std::ldexp(1.0, -10);
    const Quad q{{{0.25 - s, y0}, {0.25, y0 - s}, {0.25 + s, y0}, {0.25, y0 + s}}};
    const Rgba a = texel(image16(), 3, 11), b = texel(image16(), 4, 11);
    const Rgba avg{(a.r + b.r) / 2, (a.g + b.g) / 2, (a.b + b.b) / 2, (a.a + b.a) / 2};
    QuadResult x;
    exact(tex16(), q, {}, &x);
    expect_near(x.color, avg, 1e-12, "exact");
    const auto range = value_range(image16());
    for (double delta : {0.5, 0.05}) {
        QuadResult cv;
        cover(tex16(), q, with_delta(delta), &cv);
        expect_within_delta(cv, x, std::max(delta, cv.stats.area_error), range, "cover");
    }
}

TEST(Tiny, StraddlingANonRepresentableTexelLine) {
    // 37 x 23 texture: the texel line x = 5/37 is not a double. An axis-aligned rectangle of
    // 1e-9 texel from 5/37 - w/4 to 5/37 + 3w/4 (w = 1e-9 / 37) has a quarter of its area in
    // texel 4 and three quarters in texel 5 of its row. Expected: the exact colour is that
    // mix, to within the uncertainty of where the line is (ulp(5/37) / w ~ 1e-6 of the
    // difference of the two texels), so 4e-6.
    const Image img = random_image(37, 23, 4);
    const PackedTexture t = make_texture(img);
    const double line = 5.0 / 37.0, w = 1e-9 / 37.0, y0 = 10.5 / 23.0, h = 1e-9 / 23.0;
    const Quad q{{{line - w / 4, y0},
                  {line + 3 * w / 4, y0},
                  {line + 3 * w / 4, y0 + h},
                  {line - w / 4, y0 + h}}};
    const Rgba a = texel(img, 4, 10), b = texel(img, 5, 10);
    QuadResult x;
    exact(*t.texture, q, {}, &x);
    expect_near(x.color,
                {0.25 * a.r + 0.75 * b.r, 0.25 * a.g + 0.75 * b.g, 0.25 * a.b + 0.75 * b.b,
                 0.25 * a.a + 0.75 * b.a},
                4e-6, "exact");
}

// ---- Corners and sides on grid lines and tile borders --------------------------------------

TEST(Lines, WholeTileOnTileBorders) {
    // The unit tile itself and the 2 x 2 tiles [1,3] x [-2,0]: corners on tile borders.
    // Expected: colour = image mean (1e-12); the cover is exact (area error 0) at every
    // level, so it is coarsened by MAX_COARSENINGS = 4 levels from eq. (9)'s: k = 8 - 4 for
    // the unit tile (P/S = 4, delta 0.01), 16 columns; k = 7 - 4 for the 2 x 2 tiles
    // (P/S = 2), 2 * 8 columns.
    const Rgba mean = image_mean(image16());
    for (const Quad& q :
         {Quad{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, Quad{{{1, -2}, {3, -2}, {3, 0}, {1, 0}}}}) {
        QuadResult x, c;
        exact(tex16(), q, {}, &x);
        cover(tex16(), q, with_delta(0.01), &c);
        expect_near(x.color, mean, 1e-12, describe(q));
        expect_near(c.color, mean, 1e-12, describe(q));
        EXPECT_EQ(c.stats.area_error, 0.0);
        EXPECT_EQ(c.stats.fragments, 16u);
        EXPECT_EQ(c.stats.level, c.stats.level_eq9 - 4);
    }
}

TEST(Lines, CornersOnLevelKGridLines) {
    // The diamond (0.5,0.25), (0.75,0.5), (0.5,0.75), (0.25,0.5): its corners lie on grid
    // lines of every level >= 2 and on texel lines. Expected: exact mode matches
    // supersampling; at each delta the achieved error is <= delta and the colour within
    // delta * range of the exact mode.
    const Quad q{{{0.5, 0.25}, {0.75, 0.5}, {0.5, 0.75}, {0.25, 0.5}}};
    expect_matches_supersampling(image16(), tex16(), q, {}, describe(q));
    const auto range = value_range(image16());
    QuadResult x;
    exact(tex16(), q, {}, &x);
    EXPECT_DOUBLE_EQ(x.area, 0.125);
    for (double delta : {0.5, 0.2, 0.1, 0.05, 0.02, 0.01}) {
        QuadResult c;
        cover(tex16(), q, with_delta(delta), &c);
        EXPECT_LE(c.stats.area_error, delta);
        expect_within_delta(c, x, delta, range, describe(q));
    }
}

TEST(Lines, SidesAlongTileBordersAndTexelLines) {
    // Sides lying on the tile borders x = 1 and x = 3 and on the texel line y = 0.5, the
    // quad crossing two tile borders; and a quad with corners on texel corners and a side
    // along a texel line. Expected: exact mode matches supersampling; cover within delta.
    const auto range = value_range(image16());
    for (const Quad& q : {Quad{{{1, 0.5}, {3, 0.5}, {3, 1.25}, {1, 2.0}}},
                          Quad{{{0.25, 0.25}, {0.75, 0.25}, {0.5, 0.75}, {0.25, 0.75}}}}) {
        expect_matches_supersampling(image16(), tex16(), q, {}, describe(q));
        QuadResult x, c;
        exact(tex16(), q, {}, &x);
        cover(tex16(), q, with_delta(0.05), &c);
        EXPECT_LE(c.stats.area_error, 0.05);
        expect_within_delta(c, x, 0.05, range, describe(q));
    }
}

// ---- Anisotropy 1:10^5 ---------------------------------------------------------------------

TEST(Anisotropy, AxisAligned) {
    // [0.1, 0.6] x [0.3, 0.3 + 5e-6]: 1:10^5, inside texel row 4 (0.3 * 16 = 4.8). Closed
    // form: texels 1 (0.4 of it), 2..8 (whole) and 9 (0.6) of row 4, over 8 texel widths.
    // Expected: exact colour = that (1e-12); the cover chooses rows (Gz), whose fragments
    // are the rectangle itself, so its area error is 0 and its colour the same.
    const Quad q{{{0.1, 0.3}, {0.6, 0.3}, {0.6, 0.3 + 5e-6}, {0.1, 0.3 + 5e-6}}};
    const Image& img = image16();
    Rgba expect;
    for (int i = 1; i <= 9; ++i) {
        const double w = i == 1 ? 0.4 : i == 9 ? 0.6 : 1.0;
        expect.r += w * img.at(i, 4, 0), expect.g += w * img.at(i, 4, 1);
        expect.b += w * img.at(i, 4, 2), expect.a += w * img.at(i, 4, 3);
    }
    expect = {expect.r / 8, expect.g / 8, expect.b / 8, expect.a / 8};
    QuadResult x, c;
    exact(tex16(), q, {}, &x);
    cover(tex16(), q, with_delta(0.05), &c);
    expect_near(x.color, expect, 1e-12, "exact");
    expect_near(c.color, expect, 1e-12, "cover");
    EXPECT_EQ(c.stats.set, FragmentSet::rows);
    EXPECT_LE(c.stats.area_error, 1e-9);
    EXPECT_LE(c.stats.fragments, 64u);
    EXPECT_EQ(c.stats.flags, 0u);
}

TEST(Anisotropy, Rotated) {
    // Length 0.5, width 5e-6, rotated by 0.5 rad: 1:10^5 and not axis-aligned, so every
    // strip's fragment is much taller than the quad is wide. Expected:
    //  - delta 0.2: eq. (9) gives k = 20; the cover (~2.5e5 rows) is built within a
    //    max_fragments of 2^22 (over the default's 2^15, which would take the exact
    //    fallback, tested below), area error <= 0.2, colour within 0.2 * range of exact;
    //  - delta 0.01: the cover would need > 4M fragments in either set: the exact integral is
    //    used (QUAD_FALLBACK_EXACT), bit-identical to the exact mode, no level reported;
    //  - max_fragments = 1000 at delta 0.2: the same fallback.
    const double L = 0.5, W = 5e-6, c = std::cos(0.5), s = std::sin(0.5);
    const Vec2 o{0.2, 0.1};
    const Quad q{{o,
                  {o.x + L * c, o.y + L * s},
                  {o.x + L * c - W * s, o.y + L * s + W * c},
                  {o.x - W * s, o.y + W * c}}};
    const auto range = value_range(image16());
    QuadResult x;
    exact(tex16(), q, {}, &x);
    QuadResult a;
    QuadOptions big = with_delta(0.2);
    big.max_fragments = std::uint64_t(1) << 22;
    cover(tex16(), q, big, &a);
    EXPECT_EQ(a.stats.flags, 0u);
    EXPECT_EQ(a.stats.level_eq9, 20);
    EXPECT_LE(a.stats.area_error, 0.2);
    EXPECT_GT(a.stats.fragments, 100000u);
    expect_within_delta(a, x, 0.2, range, "delta 0.2");

    QuadResult b;
    cover(tex16(), q, with_delta(0.01), &b);
    EXPECT_EQ(b.stats.flags, std::uint32_t(QUAD_FALLBACK_EXACT));
    EXPECT_EQ(b.stats.set, FragmentSet::none);
    EXPECT_EQ(b.stats.level, -1);
    EXPECT_EQ(b.color.r, x.color.r);
    EXPECT_EQ(b.integral.g, x.integral.g);

    QuadOptions o2 = with_delta(0.2);
    o2.max_fragments = 1000;
    QuadResult d;
    cover(tex16(), q, o2, &d);
    EXPECT_EQ(d.stats.flags, std::uint32_t(QUAD_FALLBACK_EXACT));
    EXPECT_EQ(d.color.b, x.color.b);
}

// ---- Refining past the tree depth ----------------------------------------------------------

TEST(Levels, MagnifiedQuadRefinesPastTheTreeDepth) {
    // A rotated quad of 1e-3 texel inside one texel: meeting eq. (5) <= delta needs strips far
    // finer than the texels (tree depth 4 here). Expected: level > tree depth, area error
    // <= delta, no cap flag, and the colour is the texel's.
    const double s = 1e-3 / 16, c = std::cos(1.0), sn = std::sin(1.0);
    const Vec2 o{0.53, 0.21};
    const Quad q{{o,
                  {o.x + s * c, o.y + s * sn},
                  {o.x + s * c - 0.5 * s * sn, o.y + s * sn + 0.5 * s * c},
                  {o.x - 0.5 * s * sn, o.y + 0.5 * s * c}}};
    for (double delta : {0.1, 0.01}) {
        QuadResult r;
        cover(tex16(), q, with_delta(delta), &r);
        EXPECT_GT(r.stats.level, tex16().info().tree_depth);
        EXPECT_LE(r.stats.area_error, delta);
        EXPECT_EQ(r.stats.flags, 0u);
        expect_near(r.color, texel(image16(), 8, 3), 1e-12, "magnified");
    }
}

TEST(Levels, UserCapBinds) {
    // max_level = 3 on a quad whose cover needs level ~8 at delta 0.01. Expected: level 3,
    // QUAD_LEVEL_CAPPED, the achieved error reported (> delta), and the colour still within
    // that achieved error times the range of the exact mode (the bound of expect_within_delta
    // holds for any achieved error).
    const Quad q{{{0.1, 0.2}, {0.8, 0.3}, {0.7, 0.9}, {0.2, 0.7}}};
    QuadOptions o = with_delta(0.01);
    o.max_level = 3;
    QuadResult c, x;
    cover(tex16(), q, o, &c);
    exact(tex16(), q, {}, &x);
    EXPECT_EQ(c.stats.level, 3);
    EXPECT_TRUE(c.stats.flags & QUAD_LEVEL_CAPPED);
    EXPECT_GT(c.stats.area_error, 0.01);
    EXPECT_GT(c.stats.level_eq9, 3);
    expect_within_delta(c, x, c.stats.area_error, value_range(image16()), "capped");
}

TEST(Levels, ChildFragmentsAtTileBorders) {
    // A quad across the tile corner (1, 1): fragments crossing the tile borders split into
    // child fragments (Fig. 2d), so there are more child fragments than fragments, and the
    // raster root is visited once per child fragment that is not a whole tile.
    const Quad q{{{0.7, 0.8}, {1.4, 0.7}, {1.3, 1.3}, {0.8, 1.2}}};
    QuadResult c;
    cover(tex16(), q, with_delta(0.05), &c);
    EXPECT_GT(c.stats.child_fragments, c.stats.fragments);
    EXPECT_EQ(c.stats.nodes_visited, c.stats.child_fragments);
    EXPECT_EQ(c.stats.set == FragmentSet::columns || c.stats.set == FragmentSet::rows, true);
}

TEST(Far, ClampFarOutside) {
    // Clamp wrap, a quad 10^12 tiles to the right inside texel row 5 (v in [5/16, 6/16)):
    // there the texture is the last column extended. Expected: exact colour = texel (15, 5)
    // (1e-12; the band's profile is integrated from differences of the plane coordinates,
    // which keep the quad's precision); the cover within its achieved error of it.
    const double x0 = 1e12 + 0.25;
    const Quad q{{{x0, 0.32}, {x0 + 1e-3, 0.321}, {x0 + 0.5e-3, 0.33}, {x0 - 1e-4, 0.325}}};
    SampleOptions so;
    so.wrap_u = so.wrap_v = Wrap::clamp;
    QuadResult x;
    exact(tex16(), q, so, &x);
    expect_near(x.color, texel(image16(), 15, 5), 1e-12, "exact");
    QuadOptions o = with_delta(0.05, Wrap::clamp);
    QuadResult c;
    cover(tex16(), q, o, &c);
    expect_within_delta(c, x, std::max(0.05, c.stats.area_error), value_range(image16()), "cover");
}

// ---- Bad input -----------------------------------------------------------------------------

TEST(BadInput, NonFiniteCorners) {
    // Expected: invalid_argument naming the corner, never a crash; for every corner, both
    // coordinates, NaN and both infinities; through integrate_quad, the exact mode and the
    // batch (which names the quad).
    const double bad[3] = {std::nan(""), HUGE_VAL, -HUGE_VAL};
    for (int corner = 0; corner < 4; ++corner)
        for (int axis = 0; axis < 2; ++axis)
            for (double v : bad) {
                Quad q{{{0.1, 0.1}, {0.5, 0.1}, {0.5, 0.5}, {0.1, 0.5}}};
                (axis == 0 ? q[corner].x : q[corner].y) = v;
                QuadResult r;
                Error e;
                EXPECT_EQ(tex16().integrate_quad(q.data(), QuadOptions{}, &r, &e),
                          Status::invalid_argument);
                EXPECT_NE(e.message.find("corner " + std::to_string(corner)), std::string::npos)
                    << e.message;
                EXPECT_EQ(tex16().integrate_quad_exact(q.data(), SampleOptions{}, &r, &e),
                          Status::invalid_argument);
                std::vector<Vec2> batch(12, Vec2{0.2, 0.2});
                batch[0] = {0.1, 0.1}, batch[1] = {0.4, 0.1}, batch[2] = {0.4, 0.4},
                batch[3] = {0.1, 0.4};
                for (int k = 0; k < 4; ++k) batch[8 + k] = q[k];
                QuadResult rs[3];
                EXPECT_EQ(tex16().integrate_quads(batch.data(), 3, QuadOptions{}, rs, &e),
                          Status::invalid_argument);
                EXPECT_NE(e.message.find("quad 2"), std::string::npos) << e.message;
            }
}

TEST(BadInput, OptionsAndPointers) {
    // Expected: invalid_argument with a message, for null pointers, delta NaN / negative /
    // infinite, max_level < -1, an unknown wrap, a non-finite border colour, and corners
    // whose differences overflow a double.
    const Quad q{{{0.1, 0.1}, {0.5, 0.1}, {0.5, 0.5}, {0.1, 0.5}}};
    QuadResult r;
    Error e;
    EXPECT_EQ(tex16().integrate_quad(nullptr, QuadOptions{}, &r, &e), Status::invalid_argument);
    EXPECT_EQ(tex16().integrate_quad(q.data(), QuadOptions{}, nullptr, &e),
              Status::invalid_argument);
    EXPECT_EQ(tex16().integrate_quad_exact(q.data(), SampleOptions{}, nullptr, &e),
              Status::invalid_argument);
    EXPECT_EQ(tex16().integrate_quads(nullptr, 2, QuadOptions{}, &r, &e), Status::invalid_argument);
    EXPECT_EQ(tex16().integrate_quads(q.data(), 0, QuadOptions{}, nullptr, &e), Status::ok);
    for (double d : {std::nan(""), -0.5, HUGE_VAL}) {
        QuadOptions o;
        o.delta = d;
        EXPECT_EQ(tex16().integrate_quad(q.data(), o, &r, &e), Status::invalid_argument) << d;
        EXPECT_NE(e.message.find("delta"), std::string::npos);
    }
    QuadOptions o;
    o.max_level = -2;
    EXPECT_EQ(tex16().integrate_quad(q.data(), o, &r, &e), Status::invalid_argument);
    o = QuadOptions{};
    o.wrap_u = Wrap(7);
    EXPECT_EQ(tex16().integrate_quad(q.data(), o, &r, &e), Status::invalid_argument);
    o = QuadOptions{};
    o.border.g = std::nan("");
    EXPECT_EQ(tex16().integrate_quad(q.data(), o, &r, &e), Status::invalid_argument);
    const Quad huge{{{-1e308, 0}, {1e308, 0}, {1e308, 1}, {-1e308, 1}}};
    EXPECT_EQ(tex16().integrate_quad(huge.data(), QuadOptions{}, &r, &e), Status::invalid_argument);
    EXPECT_NE(e.message.find("overflows"), std::string::npos) << e.message;
    // Null error pointer: the status alone, no crash.
    EXPECT_EQ(tex16().integrate_quad(huge.data(), QuadOptions{}, &r, nullptr),
              Status::invalid_argument);
}

TEST(BadInput, ExactModeWorkBound) {
    // A quad 10^6 tiles on a side on a 16 x 16 texture: its boundary crosses ~10^8 texel
    // lines, above the exact mode's work bound. Expected: the exact mode returns unsupported
    // with a message (it does not run for minutes); integrate_quad still answers (its cover
    // has few fragments).
    const Quad q{{{0, 0}, {1e6, 3e4}, {9e5, 1e6}, {-2e4, 9.5e5}}};
    QuadResult r;
    Error e;
    EXPECT_EQ(tex16().integrate_quad_exact(q.data(), SampleOptions{}, &r, &e), Status::unsupported);
    EXPECT_NE(e.message.find("work bound"), std::string::npos) << e.message;
    EXPECT_EQ(tex16().integrate_quad(q.data(), with_delta(0.05), &r, &e), Status::ok) << e.message;
    EXPECT_LT(r.stats.fragments, 1000u);
    EXPECT_LE(r.stats.area_error, 0.05);
}

// ---- Batch and threads ---------------------------------------------------------------------

TEST(Batch, EqualsOneByOneAndIsThreadSafe) {
    // Expected: integrate_quads gives exactly the results of integrate_quad one by one, and
    // four threads running the batch on one texture at once get the same bits.
    std::mt19937_64 rng(17);
    const int n = 200;
    std::vector<Vec2> corners;
    for (int i = 0; i < n; ++i) {
        const Quad q = random_quad(rng, 3.0, 1e-3, 2.0);
        corners.insert(corners.end(), q.begin(), q.end());
    }
    const QuadOptions o = with_delta(0.05);
    std::vector<QuadResult> batch(n);
    Error e;
    ASSERT_EQ(tex16().integrate_quads(corners.data(), n, o, batch.data(), &e), Status::ok)
        << e.message;
    for (int i = 0; i < n; ++i) {
        QuadResult one;
        ASSERT_EQ(tex16().integrate_quad(&corners[4 * std::size_t(i)], o, &one, &e), Status::ok);
        expect_identical(one, batch[std::size_t(i)], "quad " + std::to_string(i));
    }
    std::vector<std::vector<QuadResult>> per_thread(4, std::vector<QuadResult>(n));
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (int rep = 0; rep < 3; ++rep)
                tex16().integrate_quads(corners.data(), n, o, per_thread[std::size_t(t)].data(),
                                        nullptr);
        });
    for (std::thread& t : threads) t.join();
    for (int t = 0; t < 4; ++t)
        for (int i = 0; i < n; i += 7)
            expect_identical(per_thread[std::size_t(t)][std::size_t(i)], batch[std::size_t(i)],
                             "thread " + std::to_string(t));
}

}  // namespace
}  // namespace areal::test
