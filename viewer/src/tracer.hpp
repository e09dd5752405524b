// Ray casting: Embree finds which object a ray meets first (analytic primitives as user
// geometries with closed-form intersections, meshes as triangle geometries), then the hit is
// recomputed in double precision on that object, so the texture-plane coordinates of corner
// rays are exact to double rounding even where Embree's single-precision rays are not (far
// down a plane to the horizon, adjacent corners differ in the 7th digit). Infinite planes
// have no finite bounds for Embree's BVH; they are intersected in closed form beside it.
#pragma once

#include "mesh.hpp"
#include "scene.hpp"

#include <areal/view/footprint.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace areal::view {

/// Where one ray ends.
struct SurfaceHit {
    int object = -1;  ///< index into the scene's objects; -1: the ray meets nothing
    /// Which connected piece of the object's texture mapping was hit: for a mesh its UV chart,
    /// times two plus one on the back side; a pixel is a single quad only when its corners
    /// share the object and the surface.
    std::uint32_t surface = 0;
    double t = 0;      ///< distance along the (unit) ray
    Point2 f1;         ///< F1 of the hit: texture-plane point before F2 (u periodic, period 1,
                       ///< for cylindrical and spherical mappings)
    double angle = 0;  ///< angle around the mapping's axis (angular mappings), radians
    Vec3 point;        ///< world-space hit point
    /// Meshes: sqrt(UV area / world area) of the hit triangle, the UV distance per unit of
    /// surface distance there (0 for analytic primitives).
    double uv_density = 0;
};

class Tracer {
  public:
    /// Builds the Embree scene; meshes[i] is the mesh of object i (empty for the others).
    /// Throws SceneError when Embree fails.
    Tracer(const SceneDescription& scene, std::vector<TriangleMesh> meshes);
    ~Tracer();
    Tracer(const Tracer&) = delete;
    Tracer& operator=(const Tracer&) = delete;

    SurfaceHit trace(const Ray& ray) const;

    struct State;

  private:
    std::unique_ptr<State> m_state;
};

/// F1 of an object-space point (and, for Mapping::uv, the interpolated mesh UV).
Point2 apply_mapping(Mapping mapping, Vec3 p, Point2 mesh_uv, double* angle);

}  // namespace areal::view
