// Polygons with collinear points on a node line of the tree (a rectangle given with its edge
// midpoints, a quad with three collinear corners). Clipped to the square beside that line,
// such a polygon leaves a zero-area sliver whose every edge lies on the square's boundary;
// the walk once took that for "covers the square" and added the neighbour's whole integral
// (polygon_clip.hpp's fills_square; found in review at stop 17, for internal nodes since the
// polygon walk existed and for vector leaves once covered leaves took their mean). Each case
// against an independent path: the rectangle's own integral (RectRegion) or the same
// polygon without its collinear points.
#include "packed_in_memory.hpp"
#include "vector_art.hpp"

#include <areal/areal.hpp>
#include <areal/packer/pack.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

namespace areal {
namespace {

// Opaque art with an edge in every quadrant (a disc over the centre, a bar across the top
// left), packed with a leaf budget of 4 segments so that the root splits: at finest level 1
// the quadrants are vector leaves, at 3 they are internal nodes.
const char* const ART = R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"
  viewBox="0 0 100 100">
  <rect width="100" height="100" fill="#ffffff"/>
  <circle cx="50" cy="50" r="30" fill="#202080"/>
  <rect x="5" y="10" width="30" height="4" fill="#c03010"/>
</svg>)svg";

AreaIntegral polygon(const Texture& t, const std::vector<Vec2>& p) {
    AreaIntegral out;
    Error e;
    EXPECT_EQ(t.integrate_polygon(p.data(), p.size(), SampleOptions{}, &out, &e), Status::ok)
        << e.message;
    return out;
}

// 1e-12: both sides are exact to the packed geometry; what separates them is the summation
// order over a few dozen segments (values below 1).
void expect_same(const AreaIntegral& a, const AreaIntegral& b, const char* what) {
    EXPECT_NEAR(a.integral.r, b.integral.r, 1e-12) << what;
    EXPECT_NEAR(a.integral.g, b.integral.g, 1e-12) << what;
    EXPECT_NEAR(a.integral.b, b.integral.b, 1e-12) << what;
    EXPECT_NEAR(a.integral.a, b.integral.a, 1e-12) << what;
    EXPECT_NEAR(a.area, b.area, 1e-15) << what;
}

TEST(PolygonOnNodeLines, RectangleWithEdgeMidpointsIsTheRectangle) {
    for (int level : {1, 3}) {
        const VectorArt art = pack_art(ART, level, 4);
        const Texture& t = *art.texture;
        AreaIntegral rect;
        ASSERT_EQ(t.integrate_rect(0, 0, 0.5, 0.5, SampleOptions{}, &rect), Status::ok);
        EXPECT_NEAR(rect.integral.a, 0.25, 1e-12);  // opaque art: alpha is the area
        const std::vector<Vec2> corners = {{0, 0}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
        const std::vector<Vec2> midpoints = {{0, 0},     {0.25, 0},   {0.5, 0}, {0.5, 0.25},
                                             {0.5, 0.5}, {0.25, 0.5}, {0, 0.5}, {0, 0.25}};
        expect_same(polygon(t, corners), rect, "corners");
        expect_same(polygon(t, midpoints), rect, "edge midpoints");
        // The other quadrants, whose neighbours are the texture's inside.
        AreaIntegral rect2;
        ASSERT_EQ(t.integrate_rect(0.5, 0.5, 1, 1, SampleOptions{}, &rect2), Status::ok);
        const std::vector<Vec2> midpoints2 = {{0.5, 0.5}, {0.75, 0.5}, {1, 0.5}, {1, 0.75},
                                              {1, 1},     {0.75, 1},   {0.5, 1}, {0.5, 0.75}};
        expect_same(polygon(t, midpoints2), rect2, "edge midpoints, bottom right");
    }
}

TEST(PolygonOnNodeLines, QuadWithThreeCollinearCornersIsItsTriangle) {
    for (int level : {1, 3}) {
        const VectorArt art = pack_art(ART, level, 4);
        const Texture& t = *art.texture;
        // Three corners on the node line u = 0.5: the quad is the triangle of the other three.
        const Vec2 quad[4] = {{0.5, 0}, {0.5, 0.25}, {0.5, 0.5}, {0.1, 0.25}};
        QuadResult exact;
        Error e;
        ASSERT_EQ(t.integrate_quad_exact(quad, SampleOptions{}, &exact, &e), Status::ok)
            << e.message;
        const AreaIntegral triangle = polygon(t, {{0.5, 0}, {0.5, 0.5}, {0.1, 0.25}});
        EXPECT_NEAR(triangle.integral.a, 0.1, 1e-12);  // base 0.5, height 0.4
        AreaIntegral q;
        q.integral = exact.integral;
        q.area = exact.area;
        expect_same(q, triangle, "integrate_quad_exact");
        // The default path (exact where cheaper, or the cover within delta) agrees within
        // delta x the value range (the art's channels lie in [0, 1]); alpha stays 1.
        QuadOptions o;
        o.delta = 0.05;
        QuadResult def;
        ASSERT_EQ(t.integrate_quad(quad, o, &def, &e), Status::ok) << e.message;
        EXPECT_NEAR(def.color.a, 1.0, 1e-9);
        EXPECT_NEAR(def.color.r, triangle.integral.r / triangle.area, 0.05);
    }
}

// The property behind both cases, on random polygons: inserting points on a polygon's own
// edges does not change its integral. Vertices are snapped to 1/16 (node lines of levels 1
// to 4) so that edges run along node lines and inserted points land on them, on a tree four
// levels deep; rectangles and trapezoids with their edges cut in 2, 3 or 4, and the cut
// polygon again reversed and started at another vertex. On the previous
// fills_square about 3,000 of these comparisons failed.
/// The property on texture t; returns how many polygons were compared.
int expect_insertions_change_nothing(const Texture& t, const char* what) {
    std::mt19937_64 rng(20261225);
    std::uniform_int_distribution<int> grid(0, 16);
    int checked = 0;
    for (int k = 0; k < 2000; ++k) {
        // An axis-aligned rectangle or a quad sharing two sides with one, on the 1/16 grid.
        const int a = grid(rng), b = grid(rng), c = grid(rng), d = grid(rng);
        if (a == b || c == d) continue;
        const double u0 = std::min(a, b) / 16.0, u1 = std::max(a, b) / 16.0;
        const double v0 = std::min(c, d) / 16.0, v1 = std::max(c, d) / 16.0;
        const double lean = (k % 3) * 0.25 * (u1 - u0);  // 0: rectangle; else a trapezoid
        const std::vector<Vec2> quad = {{u0, v0}, {u1, v0}, {u1 - lean, v1}, {u0, v1}};
        // 2, 3 or 4 points per edge: which of them leaves a sliver in the clip depends on
        // the count (2 did on the previous fills_square, 4 did not).
        const int per_edge = 2 + k % 3;
        std::vector<Vec2> dense;
        for (std::size_t i = 0; i < quad.size(); ++i) {
            const Vec2 p = quad[i], q = quad[(i + 1) % quad.size()];
            for (int j = 0; j < per_edge; ++j) {
                const double f = double(j) / per_edge;
                dense.push_back({p.x + (q.x - p.x) * f, p.y + (q.y - p.y) * f});
            }
        }
        const AreaIntegral plain = polygon(t, quad);
        expect_same(polygon(t, dense), plain, what);
        // The same region, its vertices the other way round and starting elsewhere.
        std::vector<Vec2> turned(dense.rbegin(), dense.rend());
        std::rotate(turned.begin(), turned.begin() + std::ptrdiff_t(k % turned.size()),
                    turned.end());
        expect_same(polygon(t, turned), plain, what);
        ++checked;
    }
    return checked;
}

TEST(PolygonOnNodeLines, PointsInsertedOnEdgesChangeNothing) {
    const VectorArt art = pack_art(ART, 4, 4);
    EXPECT_GT(expect_insertions_change_nothing(*art.texture, "vector tree"), 1500);
    // A raster tree too: the sprite's transparent surroundings are uniform leaves beside
    // blocked-raster leaves (RBLK, areal-pack's default), walked by the same tree walk.
    const PackedInMemory sprite = pack_raster(std::string(AREAL_SAMPLES_DIR) + "/sprite_rgba.png");
    ASSERT_GT(sprite.texture->info().node_count, 1u);  // a tree, not one root payload leaf
    EXPECT_GT(expect_insertions_change_nothing(*sprite.texture, "raster tree"), 1500);
}
}  // namespace
}  // namespace areal
