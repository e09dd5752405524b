// Scene files: JSON (docs/VIEWER.md "Scene file"). Every key is checked: an unknown key, a
// wrong type or a bad value is a SceneError naming the file, the JSON pointer and what was
// expected, so a typo never silently falls back to a default.
#include "scene.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>

namespace areal::view {

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

const char* type_name(const Json& j) {
    switch (j.type()) {
        case Json::value_t::null: return "null";
        case Json::value_t::boolean: return "a boolean";
        case Json::value_t::string: return "a string";
        case Json::value_t::array: return "an array";
        case Json::value_t::object: return "an object";
        case Json::value_t::discarded: return "nothing";
        default: return "a number";
    }
}

/// One JSON value with its location, for checked access.
class Node {
  public:
    Node(const Json& j, std::string file, std::string pointer)
        : m_j(j), m_file(std::move(file)), m_pointer(std::move(pointer)) {}

    [[noreturn]] void fail(const std::string& expected) const {
        throw SceneError(m_file + ": " + (m_pointer.empty() ? "/" : m_pointer) + ": expected " +
                         expected + ", got " + describe());
    }
    std::string describe() const {
        if (m_j.is_string()) return "\"" + m_j.get<std::string>() + "\"";
        if (m_j.is_number() || m_j.is_boolean()) return m_j.dump();
        return type_name(m_j);
    }
    [[noreturn]] void error(const std::string& what) const {
        throw SceneError(m_file + ": " + (m_pointer.empty() ? "/" : m_pointer) + ": " + what);
    }
    const std::string& pointer() const { return m_pointer; }
    const Json& json() const { return m_j; }

    /// Rejects keys not in `allowed`.
    void only_keys(std::initializer_list<const char*> allowed) const {
        if (!m_j.is_object()) fail("an object");
        for (auto it = m_j.begin(); it != m_j.end(); ++it) {
            bool ok = false;
            for (const char* a : allowed) ok = ok || it.key() == a;
            if (ok) continue;
            std::string list;
            for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
            throw SceneError(m_file + ": " + m_pointer + "/" + it.key() +
                             ": unknown key (expected one of: " + list + ")");
        }
    }
    bool has(const char* key) const { return m_j.is_object() && m_j.contains(key); }
    Node at(const char* key) const {
        if (!has(key))
            throw SceneError(m_file + ": " + m_pointer + "/" + key + ": missing (required)");
        return Node(m_j.at(key), m_file, m_pointer + "/" + key);
    }
    Node at(std::size_t i) const {
        return Node(m_j.at(i), m_file, m_pointer + "/" + std::to_string(i));
    }

    double number() const {
        if (!m_j.is_number()) fail("a number");
        const double v = m_j.get<double>();
        if (!std::isfinite(v)) fail("a finite number");
        return v;
    }
    double positive() const {
        const double v = number();
        if (!(v > 0)) fail("a positive number");
        return v;
    }
    int positive_int(int max) const {
        if (!m_j.is_number_integer() || m_j.get<long long>() <= 0 || m_j.get<long long>() > max)
            fail("an integer in [1, " + std::to_string(max) + "]");
        return int(m_j.get<long long>());
    }
    std::string string() const {
        if (!m_j.is_string()) fail("a string");
        return m_j.get<std::string>();
    }
    std::vector<double> numbers(std::size_t n, const char* what) const {
        if (!m_j.is_array() || m_j.size() != n) fail(what);
        std::vector<double> out;
        for (std::size_t i = 0; i < n; ++i) out.push_back(at(i).number());
        return out;
    }
    Vec3 vec3() const {
        const auto v = numbers(3, "an array of 3 numbers");
        return {v[0], v[1], v[2]};
    }

  private:
    const Json& m_j;
    std::string m_file, m_pointer;
};

template <typename T>
T choose(const Node& n, std::initializer_list<std::pair<const char*, T>> options) {
    const std::string s = n.json().is_string() ? n.string() : std::string();
    std::string list;
    for (const auto& [name, value] : options) {
        if (s == name) return value;
        list += std::string(list.empty() ? "" : ", ") + name;
    }
    n.fail("one of " + list);
}

CameraSpec read_camera(const Node& n) {
    n.only_keys({"position", "look_at", "up", "fov_y", "resolution"});
    CameraSpec c;
    c.position = n.at("position").vec3();
    c.look_at = n.at("look_at").vec3();
    if (n.has("up")) c.up = n.at("up").vec3();
    if (n.has("fov_y")) {
        const Node f = n.at("fov_y");
        c.vfov_deg = f.number();
        if (!(c.vfov_deg > 0 && c.vfov_deg < 180)) f.fail("degrees in (0, 180)");
    }
    if (n.has("resolution")) {
        const Node r = n.at("resolution");
        if (!r.json().is_array() || r.json().size() != 2) r.fail("[width, height]");
        c.width = r.at(std::size_t(0)).positive_int(16384);
        c.height = r.at(std::size_t(1)).positive_int(16384);
    }
    try {
        (void)c.camera();
    } catch (const std::invalid_argument& e) {
        n.error(e.what());
    }
    return c;
}

Affine3 read_transform(const Node& n) {
    n.only_keys({"translate", "rotate", "scale"});
    Vec3 scale{1, 1, 1}, rotate{}, translate{};
    if (n.has("translate")) translate = n.at("translate").vec3();
    if (n.has("rotate")) rotate = n.at("rotate").vec3();
    if (n.has("scale")) {
        const Node s = n.at("scale");
        if (s.json().is_number()) {
            const double k = s.positive();
            scale = {k, k, k};
        } else {
            if (!s.json().is_array()) s.fail("a positive number or an array of 3");
            scale = s.vec3();
            if (!(scale.x > 0 && scale.y > 0 && scale.z > 0)) s.fail("3 positive numbers");
        }
    }
    return Affine3::compose(scale, rotate, translate);
}

Affine2 read_uv_transform(const Node& n) {
    n.only_keys({"scale", "rotate", "offset"});
    double su = 1, sv = 1, rot = 0, ou = 0, ov = 0;
    if (n.has("scale")) {
        const Node s = n.at("scale");
        if (s.json().is_number()) {
            su = sv = s.positive();
        } else {
            const auto v = s.numbers(2, "a positive number or [scale_u, scale_v]");
            su = v[0], sv = v[1];
            if (!(su > 0 && sv > 0)) s.fail("2 positive numbers");
        }
    }
    if (n.has("rotate")) rot = n.at("rotate").number();
    if (n.has("offset")) {
        const auto v = n.at("offset").numbers(2, "[offset_u, offset_v]");
        ou = v[0], ov = v[1];
    }
    return Affine2::compose(su, sv, rot, ou, ov);
}

Wrap read_wrap_one(const Node& n) {
    return choose<Wrap>(n, {{"periodic", Wrap::periodic},
                            {"clamp", Wrap::clamp},
                            {"mirror", Wrap::mirror},
                            {"border", Wrap::border}});
}

std::string resolve(const std::string& base_dir, const std::string& path) {
    const fs::path p(path);
    return p.is_absolute() ? path : (fs::path(base_dir) / p).lexically_normal().string();
}

int read_texture(const Node& n, const std::string& base_dir, SceneDescription& scene) {
    const std::string file = resolve(base_dir, n.string());
    for (std::size_t i = 0; i < scene.textures.size(); ++i)
        if (scene.textures[i].path == file) return int(i);
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) n.fail("an existing texture file (" + file + ")");
    TextureSource t;
    t.path = file;
    t.packed = fs::path(file).extension() == ".areal";
    t.pointer = n.pointer();
    scene.textures.push_back(t);
    return int(scene.textures.size() - 1);
}

SceneObject read_object(const Node& n, const std::string& base_dir, SceneDescription& scene) {
    n.only_keys({"name", "primitive", "mesh", "transform", "texture", "mapping", "uv_transform",
                 "wrap", "border"});
    SceneObject o;
    o.pointer = n.pointer();
    o.name = n.has("name") ? n.at("name").string() : o.pointer;
    o.kind = choose<PrimitiveKind>(n.at("primitive"), {{"plane", PrimitiveKind::plane},
                                                       {"quad", PrimitiveKind::quad},
                                                       {"sphere", PrimitiveKind::sphere},
                                                       {"cylinder", PrimitiveKind::cylinder},
                                                       {"mesh", PrimitiveKind::mesh}});
    if (o.kind == PrimitiveKind::mesh) {
        const Node m = n.at("mesh");
        o.mesh_path = resolve(base_dir, m.string());
        std::error_code ec;
        if (!fs::is_regular_file(o.mesh_path, ec))
            m.fail("an existing .drc, .obj or .ply file (" + o.mesh_path + ")");
    } else if (n.has("mesh")) {
        throw SceneError(scene.path + ": " + o.pointer + "/mesh: only for primitive \"mesh\"");
    }
    if (n.has("transform")) o.to_world = read_transform(n.at("transform"));
    try {
        o.to_object = o.to_world.inverse();
    } catch (const std::invalid_argument& e) {
        throw SceneError(scene.path + ": " + o.pointer + "/transform: " + e.what());
    }
    switch (o.kind) {
        case PrimitiveKind::plane:
        case PrimitiveKind::quad: o.mapping = Mapping::planar; break;
        case PrimitiveKind::sphere: o.mapping = Mapping::spherical; break;
        case PrimitiveKind::cylinder: o.mapping = Mapping::cylindrical; break;
        case PrimitiveKind::mesh: o.mapping = Mapping::uv; break;
    }
    if (n.has("mapping")) {
        const Node m = n.at("mapping");
        o.mapping = choose<Mapping>(m, {{"planar", Mapping::planar},
                                        {"cylindrical", Mapping::cylindrical},
                                        {"spherical", Mapping::spherical},
                                        {"uv", Mapping::uv}});
        if (o.mapping == Mapping::uv && o.kind != PrimitiveKind::mesh)
            m.fail("planar, cylindrical or spherical (\"uv\" needs a mesh)");
    }
    if (n.has("uv_transform")) o.uv_transform = read_uv_transform(n.at("uv_transform"));
    if (n.has("wrap")) {
        const Node w = n.at("wrap");
        if (w.json().is_array()) {
            if (w.json().size() != 2) w.fail("a wrap mode or [wrap_u, wrap_v]");
            o.wrap_u = read_wrap_one(w.at(std::size_t(0)));
            o.wrap_v = read_wrap_one(w.at(std::size_t(1)));
        } else {
            o.wrap_u = o.wrap_v = read_wrap_one(w);
        }
    }
    if (n.has("border")) {
        const auto c = n.at("border").numbers(4, "[r, g, b, a] (linear, premultiplied)");
        o.border = {c[0], c[1], c[2], c[3]};
    }
    o.texture = read_texture(n.at("texture"), base_dir, scene);
    return o;
}

SceneDescription read_root(const Json& j, const std::string& name, const std::string& base_dir) {
    const Node root(j, name, "");
    root.only_keys({"camera", "background", "objects", "comment"});
    SceneDescription scene;
    scene.path = name;
    scene.camera = read_camera(root.at("camera"));
    if (root.has("background")) {
        const auto c = root.at("background").numbers(3, "[r, g, b] (linear)");
        for (int i = 0; i < 3; ++i) scene.background[i] = c[std::size_t(i)];
    }
    const Node objects = root.at("objects");
    if (!objects.json().is_array()) objects.fail("an array of objects");
    for (std::size_t i = 0; i < objects.json().size(); ++i)
        scene.objects.push_back(read_object(objects.at(i), base_dir, scene));
    return scene;
}

}  // namespace

const char* primitive_name(PrimitiveKind k) {
    switch (k) {
        case PrimitiveKind::plane: return "plane";
        case PrimitiveKind::quad: return "quad";
        case PrimitiveKind::sphere: return "sphere";
        case PrimitiveKind::cylinder: return "cylinder";
        case PrimitiveKind::mesh: return "mesh";
    }
    return "?";
}

const char* mapping_name(Mapping m) {
    switch (m) {
        case Mapping::planar: return "planar";
        case Mapping::cylindrical: return "cylindrical";
        case Mapping::spherical: return "spherical";
        case Mapping::uv: return "uv";
    }
    return "?";
}

SceneDescription parse_scene(const std::string& text, const std::string& name,
                             const std::string& base_dir) {
    Json j;
    try {
        j = Json::parse(text);
    } catch (const Json::parse_error& e) {
        // Byte offset to line:column, so the message points into the file.
        std::size_t line = 1, col = 1;
        for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
            if (text[i] == '\n') ++line, col = 1;
            else ++col;
        }
        throw SceneError(name + ":" + std::to_string(line) + ":" + std::to_string(col) +
                         ": not valid JSON");
    }
    try {
        return read_root(j, name, base_dir);
    } catch (const SceneError&) {
        throw;
    } catch (const std::exception& e) {
        throw SceneError(name + ": " + e.what());
    }
}

SceneDescription read_scene_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path + ": cannot open the scene file");
    std::ostringstream text;
    text << in.rdbuf();
    if (!in.good() && !in.eof()) throw SceneError(path + ": read error");
    const std::string dir = fs::path(path).parent_path().string();
    return parse_scene(text.str(), path, dir.empty() ? "." : dir);
}

}  // namespace areal::view
