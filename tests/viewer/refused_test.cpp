// The refused-quad path: a footprint the runtime refuses (here non-finite, from an object
// whose texture transform overflows) is drawn in REFUSED_RGB and counted, the pixels around
// it keep their colours, and the frame finishes.
#include "viewer_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace areal::view {
namespace {

using test::Rig;
using test::TestScene;

constexpr double GROUND[3] = {0.2, 0.4, 0.6};
constexpr double LIFT = 0.25;  ///< the bad quad's height above the ground plane

/// Ground plane with a uniform texture; above it the unit quad [0,1]^2 at y = LIFT whose F2
/// has an infinite offset, so every footprint on it has non-finite corners.
TestScene scene_with_a_bad_object() {
    TestScene t;
    const int ground = t.add_texture(test::uniform_image(GROUND[0], GROUND[1], GROUND[2]));
    const int other = t.add_texture(test::uniform_image(0.9, 0.9, 0.9));
    t.add(PrimitiveKind::plane, ground);
    SceneObject& bad =
        t.add(PrimitiveKind::quad, other, Affine3::compose({1, 1, 1}, {}, {0, LIFT, 0}));
    bad.uv_transform.ox = std::numeric_limits<double>::infinity();
    return t;
}

/// Straight down from (0.47, 2, 0.47): a pixel corner's ray meets height y at a closed-form
/// point, so which pixels lie wholly on the bad quad is known without the tracer. The quad's
/// edges fall 0.29 - 0.42 of a pixel from the corner columns and rows, away from the
/// silhouette cells' point samples.
const Camera DOWN = Camera::look_at({0.47, 2, 0.47}, {0.47, 0, 0.47}, {0, 0, -1}, 60, 24, 24);

bool corner_on_bad_quad(int i, int j) {
    const Ray r = DOWN.corner_ray(i, j);
    const double t = (LIFT - r.origin.y) / r.direction.y;
    const Vec3 p = r.origin + r.direction * t;
    return p.x > 0 && p.x < 1 && p.z > 0 && p.z < 1;
}

TEST(RefusedQuads, AreMagentaCountedAndTheFrameFinishes) {
    const TestScene t = scene_with_a_bad_object();
    const Rig rig(t);
    int inside = 0;  // pixels whose four corners all lie on the bad quad (it is convex)
    for (int j = 0; j < DOWN.height(); ++j)
        for (int i = 0; i < DOWN.width(); ++i)
            inside += corner_on_bad_quad(i, j) && corner_on_bad_quad(i + 1, j) &&
                      corner_on_bad_quad(i + 1, j + 1) && corner_on_bad_quad(i, j + 1);
    ASSERT_GT(inside, 20);  // the set-up: the quad covers a block of whole pixels

    for (const Mode m : {Mode::areal, Mode::exact}) {
        RenderOptions o;
        o.mode = m;
        Frame f;
        ASSERT_TRUE(rig.renderer->render(DOWN, o, &f)) << mode_name(m);
        ASSERT_EQ(f.rgb.size(), 3u * 24 * 24);
        int magenta = 0, ground = 0;
        for (int y = 0; y < f.height; ++y)
            for (int x = 0; x < f.width; ++x) {
                const float* px = f.at(x, y);
                // Every pixel is w x REFUSED_RGB + (1 - w) x ground for its refused share w
                // (silhouette cells are weighted by area): green gives w, red and blue
                // must agree with it. Float output: 1e-5.
                const double w = 1 - px[1] / GROUND[1];
                ASSERT_GE(w, -1e-5) << x << "," << y;
                ASSERT_LE(w, 1 + 1e-5) << x << "," << y;
                for (const int k : {0, 2})
                    ASSERT_NEAR(px[k], w * REFUSED_RGB[k] + (1 - w) * GROUND[k], 1e-5)
                        << mode_name(m) << " pixel " << x << "," << y << " channel " << k;
                magenta += w > 1 - 1e-5;
                ground += w < 1e-5;
            }
        EXPECT_EQ(magenta, inside) << mode_name(m);
        EXPECT_GT(ground, 0) << mode_name(m);
        // One refused quad per whole pixel on the quad, more for the silhouette's cells.
        EXPECT_GE(f.stats.refused, std::uint64_t(inside)) << mode_name(m);
        EXPECT_LT(f.stats.refused, std::uint64_t(f.width * f.height) * 64) << mode_name(m);
    }
}

}  // namespace
}  // namespace areal::view
