// Scene files: a good one reads as written; every kind of bad one is one SceneError naming
// the file, the JSON pointer and what was expected; corrupt meshes never crash.
#include "mesh.hpp"
#include "scene.hpp"
#include "session.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace areal::view {
namespace {

namespace fs = std::filesystem;

class SceneFileTest : public ::testing::Test {
  protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() /
                ("areal_view_scene_" +
                 std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(m_dir);
        write("tex.png", "not really a png, but the scene only checks that it exists");
    }
    void TearDown() override { fs::remove_all(m_dir); }
    std::string write(const std::string& name, const std::string& text) {
        const fs::path p = m_dir / name;
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }
    /// The SceneError message of parsing `text`, or "" if it parsed.
    std::string error_of(const std::string& text) {
        try {
            parse_scene(text, "s.json", m_dir.string());
        } catch (const SceneError& e) {
            return e.what();
        }
        return "";
    }
    static std::string with_object(const std::string& object) {
        return R"({"camera": {"position": [0, 1, 3], "look_at": [0, 0, 0]}, "objects": [)" +
               object + "]}";
    }
    fs::path m_dir;
};

TEST_F(SceneFileTest, AGoodSceneReadsAsWritten) {
    const SceneDescription s = parse_scene(R"({
      "camera": {"position": [0, 1, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 50,
                 "resolution": [320, 200]},
      "background": [0.1, 0.2, 0.3],
      "objects": [
        {"name": "g", "primitive": "plane", "texture": "tex.png",
         "uv_transform": {"scale": [2, 4], "rotate": 90, "offset": [0.5, 0.25]},
         "wrap": ["clamp", "mirror"]},
        {"primitive": "sphere", "texture": "tex.png", "transform": {"scale": 2, "translate": [1, 2, 3]}}
      ]})",
                                           "s.json", m_dir.string());
    EXPECT_EQ(s.camera.width, 320);
    EXPECT_EQ(s.camera.vfov_deg, 50);
    EXPECT_EQ(s.background[2], 0.3);
    ASSERT_EQ(s.objects.size(), 2u);
    EXPECT_EQ(s.textures.size(), 1u);  // the same file is one texture
    EXPECT_EQ(s.objects[0].wrap_u, Wrap::clamp);
    EXPECT_EQ(s.objects[0].wrap_v, Wrap::mirror);
    EXPECT_EQ(s.objects[1].mapping, Mapping::spherical);
    EXPECT_EQ(s.objects[1].name, "/objects/1");
    EXPECT_NEAR(s.objects[1].to_world.point({1, 0, 0}).x, 3, 1e-15);
    const Point2 p = s.objects[0].uv_transform.apply({1, 0});  // scale (2, 0), rotate: (0, 2)
    EXPECT_NEAR(p.x, 0.5, 1e-15);
    EXPECT_NEAR(p.y, 2.25, 1e-15);
}

TEST_F(SceneFileTest, ErrorsNameFileKeyAndExpectation) {
    struct Case {
        std::string text, expected;
    };
    const std::vector<Case> cases = {
        {"{", "s.json:1:2: not valid JSON"},
        {"[]", "s.json: /: expected an object"},
        {R"({"objects": []})", "s.json: /camera: missing"},
        {R"({"camera": {"position": [0, 1], "look_at": [0, 0, 0]}, "objects": []})",
         "s.json: /camera/position: expected an array of 3 numbers"},
        {R"({"camera": {"position": [0, 0, 0], "look_at": [0, 0, 0]}, "objects": []})",
         "s.json: /camera: view direction is zero"},
        {R"({"camera": {"position": [0, 1, 3], "look_at": [0, 0, 0], "fov_y": 200}, "objects": []})",
         "s.json: /camera/fov_y: expected degrees in (0, 180), got 200"},
        {R"({"camera": {"position": [0, 1, 3], "look_at": [0, 0, 0], "zoom": 2}, "objects": []})",
         "s.json: /camera/zoom: unknown key"},
        {with_object(R"({"primitive": "cone", "texture": "tex.png"})"),
         "s.json: /objects/0/primitive: expected one of plane, quad, sphere, cylinder, mesh, got "
         "\"cone\""},
        {with_object(R"({"primitive": "plane"})"), "s.json: /objects/0/texture: missing"},
        {with_object(R"({"primitive": "plane", "texture": "nope.png"})"),
         "s.json: /objects/0/texture: expected an existing texture file"},
        {with_object(R"({"primitive": "plane", "texture": 3})"),
         "s.json: /objects/0/texture: expected a string, got 3"},
        {with_object(R"({"primitive": "plane", "texture": "tex.png", "mapping": "uv"})"),
         "s.json: /objects/0/mapping: expected planar, cylindrical or spherical"},
        {with_object(R"({"primitive": "plane", "texture": "tex.png", "wrap": "repeat"})"),
         "s.json: /objects/0/wrap: expected one of periodic, clamp, mirror, border"},
        {with_object(R"({"primitive": "plane", "texture": "tex.png", "transform": {"scale": 0}})"),
         "s.json: /objects/0/transform/scale: expected a positive number"},
        {with_object(
             R"({"primitive": "plane", "texture": "tex.png", "uv_transform": {"skew": 1}})"),
         "s.json: /objects/0/uv_transform/skew: unknown key"},
        {with_object(R"({"primitive": "mesh", "texture": "tex.png"})"),
         "s.json: /objects/0/mesh: missing"},
        {with_object(R"({"primitive": "sphere", "mesh": "x.drc", "texture": "tex.png"})"),
         "s.json: /objects/0/mesh: only for primitive \"mesh\""},
    };
    for (const Case& c : cases) {
        const std::string e = error_of(c.text);
        EXPECT_EQ(e.rfind(c.expected, 0), 0u)
            << "scene: " << c.text << "\n  got: " << e << "\n  expected to start: " << c.expected;
    }
}

TEST_F(SceneFileTest, CorruptAndUnusableMeshesAreErrorsNotCrashes) {
    const std::string garbage =
        write("bad.drc", std::string("DRACO\x02\x02\x01\x01\x00\x00\xff\xff\xff", 14));
    EXPECT_THROW(load_mesh(garbage), SceneError);
    for (std::size_t n = 0; n < 64; ++n) {
        // Truncations and byte flips of a real Draco file.
        std::ifstream in(std::string(AREAL_VIEW_SAMPLES) + "/torus.drc", std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        ASSERT_GT(bytes.size(), 100u);
        if (n < 32) bytes.resize(bytes.size() * n / 32);
        else bytes[(n * 2654435761u) % bytes.size()] ^= char(0x5a);
        const std::string p = write("cut.drc", bytes);
        try {
            const TriangleMesh m = load_mesh(p);
            // A flip that still decodes must give a mesh whose indices are in range.
            for (const auto& t : m.triangles)
                for (auto i : t) ASSERT_LT(i, m.positions.size());
        } catch (const SceneError& e) {
            EXPECT_NE(std::string(e.what()).find("cut.drc"), std::string::npos) << e.what();
        }
    }
    const std::string obj = write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n");
    const std::string scene =
        write("m.json", with_object(R"({"primitive": "mesh", "mesh": "flat.obj",
                                                              "texture": "tex.png"})"));
    try {
        load_session(scene);
        ADD_FAILURE() << "a mesh without UVs under mapping uv must be refused";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("/objects/0/mapping: \"uv\" but"), std::string::npos)
            << e.what();
    }
}

TEST_F(SceneFileTest, ChartsSplitAtUvSeams) {
    // Two triangles sharing an edge by position: one chart when they share the points, two
    // when the OBJ gives the shared edge different texture coordinates (a seam).
    const std::string joined =
        write("joined.obj",
              "v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
              "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
    const std::string seam =
        write("seam.obj",
              "v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
              "vt 0.5 0.5\nvt 0.2 0.2\n"
              "f 1/1 2/2 3/3\nf 1/5 3/6 4/4\n");
    EXPECT_EQ(load_mesh(joined).chart_count, 1u);
    EXPECT_EQ(load_mesh(seam).chart_count, 2u);
}

}  // namespace
}  // namespace areal::view
