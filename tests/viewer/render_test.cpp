// Every render mode against independent references: closed forms (uniform textures, point
// samples computed by hand, partition of unity at silhouettes), the exact mode (the areal
// mode's delta bound), dense supersampling of the analytic scene (silhouettes, poles), and an
// analytic quad against the same quad as a Draco-read mesh.
#include "cells.hpp"
#include "heatmap.hpp"
#include "mesh.hpp"
#include "unique_temp_path.hpp"
#include "viewer_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace areal::view {
namespace {

using test::Rig;
using test::TestScene;

double max_abs_diff(const Frame& a, const Frame& b) {
    double m = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        m = std::max(m, std::fabs(double(a.rgb[i]) - b.rgb[i]));
    return m;
}

RenderOptions mode(Mode m, double delta = 0.05) {
    RenderOptions o;
    o.mode = m;
    o.delta = delta;
    return o;
}

/// N x N point supersampling: the independent reference of these tests.
RenderOptions supersampling(int n) {
    RenderOptions o = mode(Mode::supersample);
    o.supersample = n;
    return o;
}

/// A checkerboard plane seen obliquely from 1 unit above, no horizon in view.
TestScene checker_plane(int squares = 8) {
    TestScene t;
    const int tex = t.add_texture(test::checker_image(64, squares));
    SceneObject& o = t.add(PrimitiveKind::plane, tex);
    o.uv_transform = Affine2::compose(0.5, 0.5, 20, 0.1, 0.3);
    return t;
}
const Camera OBLIQUE = Camera::look_at({0, 1, 0}, {0.3, 0, 1.2}, {0, 1, 0}, 50, 32, 24);

TEST(RenderModes, UniformTextureIsExactInEveryMode) {
    TestScene t;
    const int tex = t.add_texture(test::uniform_image(0.2, 0.4, 0.6));
    t.add(PrimitiveKind::plane, tex);
    const Rig rig(t);
    const Camera cam = Camera::look_at({0, 1, 0}, {0, 0, 0.5}, {0, 1, 0}, 40, 16, 12);
    const RenderOptions ss = supersampling(3);
    for (const RenderOptions& o : {mode(Mode::point), ss, mode(Mode::areal), mode(Mode::exact)}) {
        const Frame f = rig.render(cam, o);
        for (std::size_t p = 0; p < f.rgb.size(); p += 3) {
            ASSERT_NEAR(f.rgb[p], 0.2, 1e-6) << mode_name(o.mode) << " pixel " << p / 3;
            ASSERT_NEAR(f.rgb[p + 2], 0.6, 1e-6) << mode_name(o.mode);
        }
        EXPECT_EQ(f.stats.refused, 0u);
    }
}

TEST(RenderModes, ArealStaysWithinDeltaOfExact) {
    // The runtime's guarantee: each channel within delta x (value range) of the exact
    // integral; the checker's range is 0.8. Float output adds 1e-6.
    const TestScene scene = checker_plane();
    const Rig rig(scene);
    const Frame exact = rig.render(OBLIQUE, mode(Mode::exact));
    EXPECT_EQ(exact.stats.relaxed, 0u);
    for (const double delta : {0.2, 0.05, 0.01}) {
        for (const bool cover_only : {false, true}) {
            RenderOptions o = mode(Mode::areal, delta);
            o.cover_only = cover_only;
            const Frame f = rig.render(OBLIQUE, o);
            EXPECT_EQ(f.stats.relaxed, 0u);
            EXPECT_LE(max_abs_diff(f, exact), delta * 0.8 + 1e-6) << delta << " " << cover_only;
        }
    }
}

TEST(RenderModes, ExactAgreesWithDenseSupersampling) {
    // Supersampling converges to the pixel's screen-area mean; the footprint quad's texture-
    // area mean differs from it only by the variation of the perspective Jacobian inside a
    // pixel (the plane's projection of a pixel is exactly a quad), a few percent of the
    // contrast at 32x24 over this view: RMSE well under 0.01 is the bound we hold.
    const TestScene scene = checker_plane();
    const Rig rig(scene);
    const RenderOptions ss = supersampling(32);
    const Frame reference = rig.render(OBLIQUE, ss);
    const Frame exact = rig.render(OBLIQUE, mode(Mode::exact));
    const Frame point = rig.render(OBLIQUE, mode(Mode::point));
    EXPECT_LT(rmse(exact, reference), 0.01);
    // Point sampling aliases: far from the reference where squares shrink below a pixel.
    EXPECT_GT(rmse(point, reference), 5 * rmse(exact, reference));
}

TEST(RenderModes, EveryWrapModeAgreesWithDenseSupersampling) {
    // The plane of ExactAgreesWithDenseSupersampling with a texture that is not symmetric
    // (a plain checker is, so mirror's flips would not show: a bright band along its left
    // side breaks that), under each wrap mode and on both axes: the exact and areal frames against
    // 32x32 point supersampling of the same wrap (the runtime's point lookup, an independent path),
    // within the same RMSE bound; and the modes give different frames, so the mode reaches
    // the runtime.
    std::vector<Frame> exact_frames;
    for (const Wrap w : {Wrap::periodic, Wrap::mirror, Wrap::clamp, Wrap::border}) {
        TestScene t;
        auto img = test::checker_image(64, 8);
        for (int j = 0; j < 64; ++j)  // a bright left column band breaks the symmetry
            for (int i = 0; i < 6; ++i) img.at(i, j, 0) = 1.0, img.at(i, j, 1) = 0.2;
        const int tex = t.add_texture(img);
        SceneObject& o = t.add(PrimitiveKind::plane, tex);
        o.uv_transform = Affine2::compose(0.5, 0.5, 20, 0.1, 0.3);
        o.wrap_u = o.wrap_v = w;
        o.border = Rgba{0.1, 0.5, 0.2, 1};
        const Rig rig(t);
        const RenderOptions ss = supersampling(32);
        const Frame reference = rig.render(OBLIQUE, ss);
        const Frame exact = rig.render(OBLIQUE, mode(Mode::exact));
        const Frame areal = rig.render(OBLIQUE, mode(Mode::areal));
        EXPECT_LT(rmse(exact, reference), 0.01) << int(w);
        EXPECT_LT(rmse(areal, reference), 0.01) << int(w);
        EXPECT_EQ(exact.stats.refused + areal.stats.refused, 0u) << int(w);
        exact_frames.push_back(exact);
    }
    for (std::size_t a = 0; a < exact_frames.size(); ++a)
        for (std::size_t b = a + 1; b < exact_frames.size(); ++b)
            EXPECT_GT(rmse(exact_frames[a], exact_frames[b]), 0.02) << a << " " << b;
}

TEST(RenderModes, PointModeSamplesThePixelCentre) {
    // Closed form: a camera straight above the plane; the centre ray of pixel (i, j) meets
    // y = 0 at a point computed here, and the checker square there decides the colour.
    const int squares = 4;
    TestScene t;
    const int tex = t.add_texture(test::checker_image(64, squares));
    t.add(PrimitiveKind::plane, tex);
    const Rig rig(t);
    const Camera cam = Camera::look_at({0.37, 2, 0.61}, {0.37, 0, 0.61}, {0, 0, -1}, 60, 20, 16);
    const Frame f = rig.render(cam, mode(Mode::point));
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 20; ++i) {
            const Ray r = cam.centre_ray(i, j);
            const double s = -r.origin.y / r.direction.y;
            const double u = r.origin.x + s * r.direction.x, v = r.origin.z + s * r.direction.z;
            const double fu = u - std::floor(u), fv = v - std::floor(v);
            const int k = (int(fu * squares) + int(fv * squares)) % 2;
            ASSERT_NEAR(f.at(i, j)[0], k ? 0.9 : 0.1, 1e-6) << i << "," << j;
        }
}

/// The disc coverage of pixel (i, j) by the unit sphere, by 64 x 64 closed-form ray tests.
double sphere_coverage(const Camera& cam, int i, int j) {
    int in = 0;
    for (int b = 0; b < 64; ++b)
        for (int a = 0; a < 64; ++a) {
            const Ray r = cam.ray_through(i + (a + 0.5) / 64, j + (b + 0.5) / 64);
            const double p = dot(r.origin, r.direction);
            in += dot(r.origin, r.origin) - p * p < 1;
        }
    return in / 4096.0;
}

TEST(Silhouettes, CoverageMatchesTheAnalyticDisc) {
    // A white sphere on black: each pixel's value is the sphere's share of it. Depth 3 leaves
    // only the cells the edge crosses at 1/8 pixel to a point sample, so a pixel is off by at
    // most about (cells on the edge) x (1/64) / 2: we hold max 0.06 and mean over edge pixels
    // 0.01 against 64x64 closed-form coverage (itself within 1/128 of the true area).
    TestScene t;
    const int tex = t.add_texture(test::uniform_image(1, 1, 1));
    t.add(PrimitiveKind::sphere, tex);
    const Rig rig(t);
    const Camera cam = Camera::look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 40, 24, 24);
    const Frame f = rig.render(cam, mode(Mode::exact));
    EXPECT_GT(f.stats.mixed_pixels, 20u);
    double worst = 0, sum = 0;
    int edge = 0;
    for (int j = 0; j < 24; ++j)
        for (int i = 0; i < 24; ++i) {
            const double c = sphere_coverage(cam, i, j);
            const double d = std::fabs(f.at(i, j)[0] - c);
            worst = std::max(worst, d);
            if (c > 0 && c < 1) sum += d, ++edge;
        }
    EXPECT_LT(worst, 0.06);
    EXPECT_LT(sum / edge, 0.01);
    // Depth 0: no subdivision, a mixed pixel is its centre's point sample: worse.
    RenderOptions o = mode(Mode::exact);
    o.silhouette_depth = 0;
    const Frame coarse = rig.render(cam, o);
    double coarse_sum = 0;
    for (int j = 0; j < 24; ++j)
        for (int i = 0; i < 24; ++i) {
            const double c = sphere_coverage(cam, i, j);
            if (c > 0 && c < 1) coarse_sum += std::fabs(coarse.at(i, j)[0] - c);
        }
    EXPECT_GT(coarse_sum, 3 * sum);
}

TEST(Silhouettes, MixedPixelsArePartitionsOfUnity) {
    // A red sphere in front of a blue plane that fills the rest of the view: every pixel is
    // red share + blue share = 1, whatever the subdivision did.
    TestScene t;
    const int red = t.add_texture(test::uniform_image(1, 0, 0));
    const int blue = t.add_texture(test::uniform_image(0, 0, 1));
    t.add(PrimitiveKind::sphere, red, Affine3::compose({0.5, 0.5, 0.5}, {}, {0, 0.5, 0}));
    t.add(PrimitiveKind::plane, blue);
    const Rig rig(t);
    const Camera cam = Camera::look_at({0, 1.5, 2}, {0, 0.3, 0}, {0, 1, 0}, 50, 24, 18);
    for (const Mode m : {Mode::areal, Mode::exact}) {
        const Frame f = rig.render(cam, mode(m));
        EXPECT_GT(f.stats.mixed_pixels, 10u);
        int mixed = 0;
        for (int j = 0; j < 18; ++j)
            for (int i = 0; i < 24; ++i) {
                ASSERT_NEAR(f.at(i, j)[0] + f.at(i, j)[2], 1.0, 1e-6) << i << "," << j;
                mixed += f.at(i, j)[0] > 0.01 && f.at(i, j)[0] < 0.99;
            }
        EXPECT_GT(mixed, 10);
    }
}

TEST(Seams, QuadsAcrossTheSeamStayCompact) {
    TestScene t;
    const int tex = t.add_texture(test::uniform_image(1, 1, 1));
    t.add(PrimitiveKind::sphere, tex);
    const Tracer tracer(t.scene, t.meshes);
    const Camera cam = Camera::look_at({0, 0, -3}, {0, 0, 0}, {0, 1, 0}, 30, 8, 8);
    const CellBuilder b(t.scene, tracer, cam, 3);
    // The seam (u = 0 = 1) faces a camera on -z; corners either side of it.
    std::array<SurfaceHit, 4> c{
        tracer.trace(cam.corner_ray(3, 3)), tracer.trace(cam.corner_ray(5, 3)),
        tracer.trace(cam.corner_ray(5, 5)), tracer.trace(cam.corner_ray(3, 5))};
    EXPECT_GT(std::fabs(c[0].f1.x - c[1].f1.x), 0.5);  // raw F1 u jumps across the seam
    bool winds = true;
    ASSERT_TRUE(b.coherent(c, &winds));
    const auto q = b.footprint(c);
    for (std::size_t k = 1; k < 4; ++k) EXPECT_LT(std::fabs(q[k].x - q[0].x), 0.1) << k;
}

TEST(Seams, SeamPixelsNeverIntegrateTheLongWayRound) {
    // Red just after the seam (u < 0.05), green just before it (u > 0.95), blue elsewhere: a
    // pixel across the seam integrated the long way round would be mostly blue.
    TestScene t;
    const int tex = t.add_texture(test::image_of(400, 8, [](double u, double, double* c) {
        c[0] = u<0.05, c[1] = u> 0.95, c[2] = u >= 0.05 && u <= 0.95;
    }));
    t.add(PrimitiveKind::sphere, tex);
    const Rig rig(t);
    const Camera cam = Camera::look_at({0, 0, -3}, {0, 0, 0}, {0, 1, 0}, 20, 32, 32);
    for (const Mode m : {Mode::areal, Mode::exact}) {
        const Frame f = rig.render(cam, mode(m));
        // The seam runs down the middle column pair; the sphere's centre rows are well inside.
        for (int j = 8; j < 24; ++j)
            for (int i = 15; i <= 16; ++i) {
                EXPECT_LT(f.at(i, j)[2], 0.01) << mode_name(m) << " " << i << "," << j;
                EXPECT_GT(f.at(i, j)[0] + f.at(i, j)[1], 0.99);
            }
    }
}

TEST(Poles, PixelsAroundThePoleMatchSupersampling) {
    // A latitude ramp (colour = v, 0 at the north pole) seen from straight above the pole: the
    // pixel whose corners wind round the pole is one polygon, the band from its boundary to
    // the pole's line; its neighbours are quads. Against 32x32
    // supersampling (the ramp is smooth, so supersampling converges fast): within 0.01 everywhere.
    TestScene t;
    const int tex = t.add_texture(
        test::image_of(8, 256, [](double, double v, double* c) { c[0] = c[1] = c[2] = v; }));
    SceneObject& o = t.add(PrimitiveKind::sphere, tex);
    o.wrap_v = Wrap::clamp;
    const Rig rig(t);
    const Camera cam = Camera::look_at({0.001, 3, 0.002}, {0, 0, 0}, {0, 0, -1}, 20, 17, 17);
    const Frame f = rig.render(cam, mode(Mode::exact));
    EXPECT_EQ(f.stats.axis_cells, 1u);
    EXPECT_EQ(f.stats.pole_polygons, 1u);
    EXPECT_EQ(f.stats.point_cells, 0u);  // nothing point sampled: the sphere fills the view
    EXPECT_EQ(f.stats.refused, 0u);
    const RenderOptions ss = supersampling(32);
    const Frame reference = rig.render(cam, ss);
    EXPECT_LT(max_abs_diff(f, reference), 0.01);
}

/// Even-odd point-in-polygon test.
bool inside_polygon(const std::vector<Vec2>& poly, double x, double y) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
        if ((poly[i].y > y) != (poly[j].y > y) &&
            x < (poly[j].x - poly[i].x) * (y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
            in = !in;
    return in;
}

TEST(Poles, ThePolePixelIsItsBandPolygonIntegratedExactly) {
    // A longitude wave (0.5 + 0.5 cos(2 pi u), 256 x 8 texels) seen from above the pole,
    // the pole off the pixel's centre. (1) The band polygon of the pole pixel (its traced
    // boundary loop) integrated by the runtime equals a brute-force mean of the texels over
    // the same region: 1000 x 1000 points of its bounding box, point in polygon, texel
    // lookup (boundary error ~ perimeter / 1000 of the box: bound 2e-3). (2) In the frame
    // that pixel is within 0.01 of 64x64 supersampling (whose own error is ~1e-4). What
    // remains is the article's weighting, texture area rather than screen area, which near
    // a pole weights each longitude by the band's reach rather than its square: 0.0071
    // measured here (0.0096 from the four corners alone, without the boundary loop).
    // Subdividing the pixel into quads instead (as before) was 0.068 off: quads of cells
    // next to the pole cut across longitudes with straight sides.
    TestScene t;
    const int tex = t.add_texture(test::image_of(256, 8, [](double u, double, double* c) {
        c[0] = c[1] = c[2] = 0.5 + 0.5 * std::cos(2 * PI * u);
    }));
    SceneObject& o = t.add(PrimitiveKind::sphere, tex);
    o.wrap_v = Wrap::clamp;
    const Rig rig(t);
    const Camera cam = Camera::look_at({0.001, 3, 0.002}, {0, 0, 0}, {0, 0, -1}, 20, 17, 17);

    const CellBuilder builder(t.scene, *rig.tracer, cam, 3);
    const std::array<SurfaceHit, 4> hits = {
        rig.tracer->trace(cam.corner_ray(8, 8)), rig.tracer->trace(cam.corner_ray(9, 8)),
        rig.tracer->trace(cam.corner_ray(9, 9)), rig.tracer->trace(cam.corner_ray(8, 9))};
    bool winds = false;
    ASSERT_FALSE(builder.coherent(hits, &winds));
    ASSERT_TRUE(winds);  // the set-up: pixel (8, 8) holds the pole
    std::vector<SurfaceHit> loop;
    RowWork row;
    ASSERT_TRUE(builder.pole_loop(8, 8, 1, hits, &loop, row));
    EXPECT_EQ(loop.size(), 4u * POLE_SIDE_POINTS);
    const std::vector<Vec2> band = builder.pole_band(loop);
    AreaIntegral a;
    ASSERT_EQ(rig.textures->get(tex).texture->integrate_polygon(
                  band.data(), band.size(), SampleOptions{Wrap::periodic, Wrap::clamp}, &a),
              Status::ok);
    const std::vector<Vec2>& poly = band;
    double x0 = poly[0].x, x1 = x0, y0 = poly[0].y, y1 = y0;
    for (const Vec2& p : poly)
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y),
        y1 = std::max(y1, p.y);
    const int n = 1000;
    double sum = 0;
    int count = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double x = x0 + (i + 0.5) * (x1 - x0) / n, y = y0 + (j + 0.5) * (y1 - y0) / n;
            if (!inside_polygon(poly, x, y)) continue;
            const double u = x - std::floor(x);
            const int texel = std::min(255, int(u * 256));
            sum += 0.5 + 0.5 * std::cos(2 * PI * (texel + 0.5) / 256);
            ++count;
        }
    ASSERT_GT(count, n * n / 10);
    EXPECT_NEAR(a.integral.r / a.area, sum / count, 2e-3);
    EXPECT_NEAR(a.area, (x1 - x0) * (y1 - y0) * count / (double(n) * n), 2e-3 * a.area);

    const RenderOptions ss = supersampling(64);
    const Frame reference = rig.render(cam, ss);
    for (const RenderOptions& r : {mode(Mode::exact), mode(Mode::areal, 0.05)}) {
        const Frame f = rig.render(cam, r);
        EXPECT_EQ(f.stats.pole_polygons, 1u);
        EXPECT_EQ(f.stats.point_cells, 0u);
        EXPECT_EQ(f.stats.refused, 0u);
        EXPECT_NEAR(f.at(8, 8)[0], reference.at(8, 8)[0], 0.01) << mode_name(r.mode);
    }
}

/// The unit quad written as a mesh file (`name`, `contents`), read through Draco and placed
/// like the analytic quad, against the analytic quad: the same footprints, the same frame
/// (exact mode, 1e-5). `planar`: the mesh takes the planar mapping instead of its UVs.
void expect_mesh_renders_like_the_analytic_quad(const std::string& name,
                                                const std::string& contents, bool planar) {
    const std::filesystem::path dir = ::test::unique_temp_path("areal_view_mesh_test", "");
    std::filesystem::create_directories(dir);
    const std::string path = (dir / name).string();
    std::ofstream(path) << contents;
    const Affine3 place = Affine3::compose({2, 1, 2}, {0, 10, 0}, {-1, 0, -1});
    TestScene analytic, mesh;
    for (TestScene* t : {&analytic, &mesh}) t->add_texture(test::checker_image(64, 4));
    analytic.add(PrimitiveKind::quad, 0, place);
    SceneObject& o = mesh.add(PrimitiveKind::mesh, 0, place);
    if (planar) o.mapping = Mapping::planar;
    mesh.meshes[0] = load_mesh(path);
    if (!planar) {
        EXPECT_EQ(mesh.meshes[0].chart_count, 1u);
    }
    const Camera cam = Camera::look_at({0.2, 1.5, 2}, {0, 0, 0}, {0, 1, 0}, 60, 24, 18);
    const Frame a = Rig(analytic).render(cam, mode(Mode::exact));
    const Frame m = Rig(mesh).render(cam, mode(Mode::exact));
    EXPECT_LT(max_abs_diff(a, m), 1e-5) << name;
    const Frame black{a.width, a.height, std::vector<float>(a.rgb.size(), 0.0f), {}};
    EXPECT_GT(max_abs_diff(a, black), 0.1) << "the quad is in view";
    std::filesystem::remove_all(dir);
}

TEST(Meshes, AMeshQuadRendersLikeTheAnalyticQuad) {
    // Two triangles in an OBJ, UVs (x, 1 - z) so that the loader's v flip gives the planar
    // mapping's (x, z).
    expect_mesh_renders_like_the_analytic_quad(
        "quad.obj",
        "v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nvt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\n"
        "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n",
        false);
}

TEST(Meshes, APlyMeshWithPlanarMappingRendersLikeTheAnalyticQuad) {
    // Debian 12's Draco (1.5) reads positions and faces from PLY but no texture coordinates,
    // so a PLY mesh takes a computed mapping (here planar: (u, v) = (x, z) in object space,
    // as the analytic quad's); documented in VIEWER.md's scene table.
    expect_mesh_renders_like_the_analytic_quad(
        "quad.ply",
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
        "end_header\n0 0 0\n1 0 0\n1 0 1\n0 0 1\n3 0 1 2\n3 0 2 3\n",
        true);
}

TEST(Footprints, FinestFootprintMatchesTheClosedForm) {
    // Straight down from height h with vertical fov v over H rows: the pixel under the eye
    // spans h * 2 tan(v/2) / H world units; with F2 scale s that is the minor axis of the
    // finest footprint, in unit-texture units (the pixels off-centre are larger).
    TestScene t;
    const int tex = t.add_texture(test::checker_image(16, 2));
    SceneObject& o = t.add(PrimitiveKind::plane, tex);
    o.uv_transform = Affine2::compose(0.25, 0.25, 0, 0, 0);
    const Rig rig(t);
    const double h = 3, v = 40 * PI / 180;
    const Camera cam = Camera::look_at({0, h, 0}, {0, 0, 0}, {0, 0, -1}, 40, 32, 32);
    const Frame f = rig.render(cam, mode(Mode::areal));
    const double expected = h * 2 * std::tan(v / 2) / 32 * 0.25;
    EXPECT_NEAR(f.stats.finest[0].finest_minor(), expected, expected * 0.01);
}

TEST(Footprints, SilhouetteCellsCountAtTheirPixelsScale) {
    // The same view with a sphere's silhouette across the plane: its sub-pixel cells (1/8
    // pixel at depth 3) are measured at their pixel's scale, so the finest footprint is
    // still the plane's pixel under the eye (within the 1% of the closed form above), not
    // an eighth of it. Depth 0 (no sub-cells) gives the same.
    TestScene t;
    const int tex = t.add_texture(test::checker_image(16, 2));
    SceneObject& o = t.add(PrimitiveKind::plane, tex);
    o.uv_transform = Affine2::compose(0.25, 0.25, 0, 0, 0);
    t.add(PrimitiveKind::sphere, t.add_texture(test::uniform_image(0.5, 0.5, 0.5)),
          Affine3::compose({0.3, 0.3, 0.3}, {}, {0.2, 0.5, 0.1}));
    const Rig rig(t);
    const double h = 3, v = 40 * PI / 180;
    const Camera cam = Camera::look_at({0, h, 0}, {0, 0, 0}, {0, 0, -1}, 40, 32, 32);
    const Frame f = rig.render(cam, mode(Mode::areal));
    EXPECT_GT(f.stats.mixed_pixels, 0u);
    const double expected = h * 2 * std::tan(v / 2) / 32 * 0.25;
    EXPECT_NEAR(f.stats.finest[0].finest_minor(), expected, expected * 0.01);
}

}  // namespace
}  // namespace areal::view
