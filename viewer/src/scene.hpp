// The scene a viewer renders, as read from a scene file (docs/VIEWER.md, "Scene file").
#pragma once

#include "transform.hpp"

#include <areal/areal.hpp>
#include <areal/view/camera.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace areal::view {

/// A scene that cannot be used; what() is "FILE: /json/pointer: what was expected".
class SceneError : public std::runtime_error {
  public:
    explicit SceneError(const std::string& message) : std::runtime_error(message) {}
};

enum class PrimitiveKind { plane, quad, sphere, cylinder, mesh };

/// F1: how a hit point (object space) becomes a texture-plane point.
enum class Mapping {
    planar,       ///< (u, v) = (x, z)
    cylindrical,  ///< u = atan2(x, z) / 2pi + 1/2 (period 1, seam at -z), v = 1 - y
    spherical,    ///< same u; v = acos(y / |p|) / pi (poles at v = 0 and 1)
    uv,           ///< the mesh's texture coordinates
};

const char* primitive_name(PrimitiveKind kind);
const char* mapping_name(Mapping mapping);
/// The u coordinate of this mapping repeats with period 1 around its axis.
inline bool is_angular(Mapping m) { return m == Mapping::cylindrical || m == Mapping::spherical; }

struct TextureSource {
    std::string path;     ///< resolved against the scene file's folder
    bool packed = false;  ///< an .areal file (else an image or SVG, packed on the fly)
    std::string pointer;  ///< where the scene names it, for messages
};

struct SceneObject {
    std::string name;
    std::string pointer;  ///< "/objects/N"
    PrimitiveKind kind = PrimitiveKind::plane;
    std::string mesh_path;  ///< mesh only
    Affine3 to_world, to_object;
    Mapping mapping = Mapping::planar;
    Affine2 uv_transform;  ///< F2
    Wrap wrap_u = Wrap::periodic, wrap_v = Wrap::periodic;
    Rgba border{};
    int texture = -1;  ///< index into SceneDescription::textures
};

struct CameraSpec {
    Vec3 position{0, 1, 3}, look_at{0, 0, 0}, up{0, 1, 0};
    double vfov_deg = 45;
    int width = 640, height = 480;
    Camera camera() const {
        return Camera::look_at(position, look_at, up, vfov_deg, width, height);
    }
};

struct SceneDescription {
    std::string path;  ///< the scene file
    CameraSpec camera;
    double background[3] = {0, 0, 0};  ///< linear RGB
    std::vector<TextureSource> textures;
    std::vector<SceneObject> objects;
};

/// Reads and checks a scene file. Throws SceneError.
SceneDescription read_scene_file(const std::string& path);
/// The same from text (`name` stands for the file in messages; relative paths resolve
/// against `base_dir`).
SceneDescription parse_scene(const std::string& text, const std::string& name,
                             const std::string& base_dir);

}  // namespace areal::view
