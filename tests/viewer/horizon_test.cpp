// The footprints next to an infinite plane's horizon (docs/VIEWER.md "Integration"): the
// exact mode's pieces against closed forms (lattice fundamental domains and whole periods
// integrate to the texture's brute-force mean), the areal mode's relaxed and capped
// footprints against the exact mode, and the frame's independence of the thread count.
#include "cells.hpp"
#include "exact_pieces.hpp"
#include "viewer_fixture.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

namespace areal::view {
namespace {

using test::Rig;
using test::TestScene;

/// Brute-force mean of channel c over texel rows [row0, row1) of the image.
double band_mean(const areal::test::Image& img, int row0, int row1, int c) {
    double sum = 0;
    for (int j = row0; j < row1; ++j)
        for (int i = 0; i < img.width; ++i) sum += img.at(i, j, c);
    return sum / (double(img.width) * (row1 - row0));
}

const areal::test::Image NOISE = areal::test::random_image(64, 64, 7);

TEST(ExactPieces, ALatticeFundamentalDomainIntegratesToTheMean) {
    // Edges (2000, 1) and (1, 0) span a parallelogram of area |det| = 1 whose translates by
    // the period lattice tile the plane, so over a periodic texture its integral is exactly
    // one period's: the mean. 2000 tiles long and 1/2000 wide, its exact work (~2^18 texel
    // lines) is over one piece's bound, so it is cut.
    const auto tex = areal::test::make_texture(NOISE);
    const std::array<Vec2, 4> q = {Vec2{0.3, 0.1}, Vec2{2000.3, 1.1}, Vec2{2001.3, 1.1},
                                   Vec2{1.3, 0.1}};
    ASSERT_GT(exact_work(q, tex.texture->info().tree_depth), EXACT_PIECE_WORK);
    QuadResult r;
    ASSERT_EQ(exact_in_pieces(*tex.texture, q, QuadOptions{}, tex.texture->info().tree_depth, &r),
              Status::ok);
    EXPECT_NEAR(r.area, 1.0, 1e-9);
    // Tolerance: the 64-bit table's values are exact to ~2^-40 per texel; summing ~30 pieces
    // of a 2000-tile sliver in double loses ~1e-12 relative per addition.
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR((&r.color.r)[c], band_mean(NOISE, 0, 64, c), 1e-9) << "channel " << c;
}

TEST(ExactPieces, WholePeriodsOfABandMatchBruteForce) {
    // [0.3, 1500.3] x [16/64, 48/64]: 1500 whole periods in u of texel rows 16..47.
    const auto tex = areal::test::make_texture(NOISE);
    const double v0 = 16.0 / 64, v1 = 48.0 / 64;
    const std::array<Vec2, 4> q = {Vec2{0.3, v0}, Vec2{1500.3, v0}, Vec2{1500.3, v1},
                                   Vec2{0.3, v1}};
    ASSERT_GT(exact_work(q, 6), EXACT_PIECE_WORK);
    QuadResult r;
    ASSERT_EQ(exact_in_pieces(*tex.texture, q, QuadOptions{}, 6, &r), Status::ok);
    EXPECT_NEAR(r.area, 1500 * (v1 - v0), 1e-9);
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR((&r.color.r)[c], band_mean(NOISE, 16, 48, c), 1e-9) << "channel " << c;
}

TEST(ExactPieces, DeclinesWhatItCannotTileOrAfford) {
    const auto tex = areal::test::make_texture(NOISE);
    QuadResult r;
    r.area = -1;
    const std::array<Vec2, 4> bow_tie = {Vec2{0, 0}, Vec2{1, 1}, Vec2{1, 0}, Vec2{0, 1}};
    EXPECT_EQ(exact_in_pieces(*tex.texture, bow_tie, QuadOptions{}, 6, &r), Status::unsupported);
    const double far = EXACT_TOTAL_WORK / 64;  // twice the total work bound
    const std::array<Vec2, 4> too_long = {Vec2{0, 0}, Vec2{far, 0}, Vec2{far, 0.5}, Vec2{0, 0.5}};
    EXPECT_EQ(exact_in_pieces(*tex.texture, too_long, QuadOptions{}, 6, &r), Status::unsupported);
    EXPECT_EQ(r.area, -1);  // nothing written
}

/// The plane_checker sample's view (a checkerboard plane to the horizon), small.
struct Horizon {
    TestScene scene;
    Camera camera = Camera::look_at({0, 1, 0}, {0.5, 0.75, 3}, {0, 1, 0}, 60, 64, 48);
    Horizon() {
        const int tex = scene.add_texture(test::checker_image(64, 8));
        SceneObject& o = scene.add(PrimitiveKind::plane, tex);
        o.uv_transform = Affine2::compose(0.25, 0.25, 30, 0, 0);
        scene.scene.background[0] = 0.55, scene.scene.background[1] = 0.7,
        scene.scene.background[2] = 0.9;
    }
};

double max_abs_diff(const Frame& a, const Frame& b) {
    double m = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        m = std::max(m, std::fabs(double(a.rgb[i]) - b.rgb[i]));
    return m;
}

TEST(Horizon, ArealFootprintsOverTheWorkBoundStayCloseToExact) {
    const Horizon h;
    const Rig rig(h.scene);
    RenderOptions exact;
    exact.mode = Mode::exact;
    const Frame ref = rig.render(h.camera, exact);
    EXPECT_EQ(ref.stats.relaxed, 0u);
    EXPECT_EQ(ref.stats.capped, 0u);
    RenderOptions areal;
    areal.delta = 0.05;
    const Frame f = rig.render(h.camera, areal);
    EXPECT_GT(f.stats.relaxed, 0u);
    // Within delta x the checker's range (0.8) of exact, as the footprints inside the work
    // bound are guaranteed to be; the relaxed ones carry the relaxed delta's bound only, but
    // their colour is near the texture's mean either way (measured max 0.0006 here).
    EXPECT_LE(max_abs_diff(f, ref), 0.05 * 0.8);
}

TEST(Horizon, CappedSliversMatchTheirExactIntegralInPieces) {
    // The sample's view at its full 1024 x 768 (only the first 64 columns built): the
    // sub-pixel cells just under the horizon of a 256-texel checker are the capped
    // footprints. Each is integrated by the runtime within CAPPED_FRAGMENTS and exactly in
    // pieces; the mean over thousands of tiles differs from the exact integral by ~1e-4
    // (plane_checker, measured), so 2e-3 (a quarter of one 8-bit step at mid-grey) leaves
    // room yet fails a cover that sees only part of the sliver (the checker's squares are
    // 0.1 and 0.9).
    Horizon h;
    h.scene.textures.clear();
    const int tex = h.scene.add_texture(test::checker_image(256, 8));
    h.scene.scene.objects[0].texture = tex;
    const Rig rig(h.scene);
    const Camera cam = h.camera.resized(1024, 768);
    const CellBuilder builder(h.scene.scene, *rig.tracer, cam, 3);
    const Texture& texture = *h.scene.textures[std::size_t(tex)].texture;
    const int depth = texture.info().tree_depth;
    const double REFERENCE_WORK = 64 * EXACT_PIECE_WORK;  // ~64 pieces: a few ms each
    int checked = 0;
    for (int j = 0; j < cam.height() && checked < 12; ++j) {
        RowWork row;
        row.background.assign(64, 0.0);
        row.finest.assign(2, FinestFootprint{});
        for (int i = 0; i < 64; ++i)
            builder.pixel(i, j,
                          {rig.tracer->trace(cam.corner_ray(i, j)),
                           rig.tracer->trace(cam.corner_ray(i + 1, j)),
                           rig.tracer->trace(cam.corner_ray(i + 1, j + 1)),
                           rig.tracer->trace(cam.corner_ray(i, j + 1))},
                          row);
        for (const QuadJob& job : row.jobs) {
            const double work = exact_work(job.corners, depth);
            if (job.weight >= 1 || work <= 4 * EXACT_PIECE_WORK || work > REFERENCE_WORK ||
                checked >= 12)
                continue;
            QuadOptions capped;
            capped.max_fragments = CAPPED_FRAGMENTS;
            QuadResult fast, slow;
            ASSERT_EQ(texture.integrate_quad(job.corners.data(), capped, &fast), Status::ok);
            ASSERT_EQ(
                exact_in_pieces(texture, job.corners, QuadOptions{}, depth, &slow, REFERENCE_WORK),
                Status::ok);
            EXPECT_NEAR(fast.color.r, slow.color.r, 2e-3) << "row " << j << " work " << work;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 12);
}

TEST(Horizon, TheFrameDoesNotDependOnTheThreadCount) {
    const Horizon h;
    const Rig rig(h.scene);
    RenderOptions o;
    const Frame all = rig.render(h.camera, o);
    Frame one;
    {
        tbb::global_control only(tbb::global_control::max_allowed_parallelism, 1);
        one = rig.render(h.camera, o);
    }
    ASSERT_EQ(all.rgb.size(), one.rgb.size());
    for (std::size_t i = 0; i < all.rgb.size(); ++i) ASSERT_EQ(all.rgb[i], one.rgb[i]) << i;
}

}  // namespace
}  // namespace areal::view
