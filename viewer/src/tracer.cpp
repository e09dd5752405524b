#include "tracer.hpp"

#include "primitives.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace areal::view {

namespace {

constexpr double INF = std::numeric_limits<double>::infinity();
constexpr double TWO_PI = 6.28318530717958647692;

/// What an analytic user geometry's callbacks need.
struct UserPrimitive {
    PrimitiveKind kind;
    Affine3 to_world, to_object;
};

void bounds_callback(const RTCBoundsFunctionArguments* args) {
    const auto* prim = static_cast<const UserPrimitive*>(args->geometryUserPtr);
    Vec3 lo, hi;
    analytic_bounds(prim->kind, &lo, &hi);
    Vec3 wlo{INF, INF, INF}, whi{-INF, -INF, -INF};
    for (int c = 0; c < 8; ++c) {
        const Vec3 p = prim->to_world.point(
            {(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z});
        wlo = {std::min(wlo.x, p.x), std::min(wlo.y, p.y), std::min(wlo.z, p.z)};
        whi = {std::max(whi.x, p.x), std::max(whi.y, p.y), std::max(whi.z, p.z)};
    }
    // Pad by float rounding so the float box contains the double surface.
    const double pad =
        1e-5 * (1 + std::max({std::fabs(wlo.x), std::fabs(wlo.y), std::fabs(wlo.z),
                              std::fabs(whi.x), std::fabs(whi.y), std::fabs(whi.z)}));
    RTCBounds* b = args->bounds_o;
    b->lower_x = float(wlo.x - pad), b->lower_y = float(wlo.y - pad),
    b->lower_z = float(wlo.z - pad);
    b->upper_x = float(whi.x + pad), b->upper_y = float(whi.y + pad),
    b->upper_z = float(whi.z + pad);
}

void intersect_callback(const RTCIntersectFunctionNArguments* args) {
    const auto* prim = static_cast<const UserPrimitive*>(args->geometryUserPtr);
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const Ray world{{RTCRayN_org_x(rays, args->N, i), RTCRayN_org_y(rays, args->N, i),
                         RTCRayN_org_z(rays, args->N, i)},
                        {RTCRayN_dir_x(rays, args->N, i), RTCRayN_dir_y(rays, args->N, i),
                         RTCRayN_dir_z(rays, args->N, i)}};
        PrimitiveHit h;
        if (!intersect_analytic(prim->kind, prim->to_object.ray(world),
                                RTCRayN_tnear(rays, args->N, i), RTCRayN_tfar(rays, args->N, i),
                                &h))
            continue;
        RTCRayN_tfar(rays, args->N, i) = float(h.t);
        RTCHitN_geomID(hits, args->N, i) = args->geomID;
        RTCHitN_primID(hits, args->N, i) = args->primID;
        RTCHitN_instID(hits, args->N, i, 0) = RTC_INVALID_GEOMETRY_ID;
        RTCHitN_u(hits, args->N, i) = 0;
        RTCHitN_v(hits, args->N, i) = 0;
        RTCHitN_Ng_x(hits, args->N, i) = 0;
        RTCHitN_Ng_y(hits, args->N, i) = 1;
        RTCHitN_Ng_z(hits, args->N, i) = 0;
    }
}

void occluded_callback(const RTCOccludedFunctionNArguments* args) {
    const auto* prim = static_cast<const UserPrimitive*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const Ray world{{RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
                         RTCRayN_org_z(args->ray, args->N, i)},
                        {RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                         RTCRayN_dir_z(args->ray, args->N, i)}};
        PrimitiveHit h;
        if (intersect_analytic(prim->kind, prim->to_object.ray(world),
                               RTCRayN_tnear(args->ray, args->N, i),
                               RTCRayN_tfar(args->ray, args->N, i), &h))
            RTCRayN_tfar(args->ray, args->N, i) = -INFINITY;
    }
}

}  // namespace

Point2 apply_mapping(Mapping mapping, Vec3 p, Point2 mesh_uv, double* angle) {
    *angle = 0;
    switch (mapping) {
        case Mapping::planar: return {p.x, p.z};
        case Mapping::uv: return mesh_uv;
        case Mapping::cylindrical:
        case Mapping::spherical: break;
    }
    // u = 1/2 faces +z and increases towards +x; the seam (u = 0 = 1) is at -z.
    const double phi = std::atan2(p.x, p.z);
    *angle = phi;
    const double u = phi / TWO_PI + 0.5;
    if (mapping == Mapping::cylindrical) return {u, 1.0 - p.y};
    const double r = length(p);
    const double v = r > 0 ? std::acos(std::clamp(p.y / r, -1.0, 1.0)) / 3.14159265358979323846 : 0;
    return {u, v};
}

struct Tracer::State {
    const SceneDescription* scene = nullptr;
    RTCDevice device = nullptr;
    RTCScene rtc = nullptr;
    std::vector<std::unique_ptr<UserPrimitive>> user;  ///< kept alive for the callbacks
    std::vector<int> object_of_geometry;
    std::vector<int> planes;  ///< objects that are infinite planes
    std::vector<TriangleMesh> meshes;
    std::vector<std::vector<Vec3>> world_positions;  ///< per object (meshes), double
    std::vector<std::vector<double>> uv_density;     ///< per object (meshes), per triangle

    ~State() {
        if (rtc) rtcReleaseScene(rtc);
        if (device) rtcReleaseDevice(device);
    }

    void add_user(int index, const SceneObject& o) {
        auto prim = std::make_unique<UserPrimitive>(UserPrimitive{o.kind, o.to_world, o.to_object});
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(g, 1);
        rtcSetGeometryUserData(g, prim.get());
        rtcSetGeometryBoundsFunction(g, bounds_callback, nullptr);
        rtcSetGeometryIntersectFunction(g, intersect_callback);
        rtcSetGeometryOccludedFunction(g, occluded_callback);
        rtcCommitGeometry(g);
        attach(g, index);
        user.push_back(std::move(prim));
    }

    void add_mesh(int index, const SceneObject& o) {
        const TriangleMesh& m = meshes[std::size_t(index)];
        std::vector<Vec3>& world = world_positions[std::size_t(index)];
        world.reserve(m.positions.size());
        for (const Vec3& p : m.positions) world.push_back(o.to_world.point(p));
        std::vector<double>& density = uv_density[std::size_t(index)];
        density.reserve(m.triangles.size());
        for (const auto& t : m.triangles) {
            const double world_area =
                length(cross(world[t[1]] - world[t[0]], world[t[2]] - world[t[0]]));
            double uv_area = 0;
            if (!m.uvs.empty()) {
                const Point2 a = m.uvs[t[0]], b = m.uvs[t[1]], c = m.uvs[t[2]];
                uv_area = std::fabs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
            }
            density.push_back(world_area > 0 ? std::sqrt(uv_area / world_area) : 0);
        }
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), world.size()));
        auto* t = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(unsigned), m.triangles.size()));
        if (!v || !t) {
            rtcReleaseGeometry(g);
            throw SceneError(o.mesh_path + ": Embree could not allocate the mesh buffers");
        }
        for (std::size_t i = 0; i < world.size(); ++i)
            v[3 * i] = float(world[i].x), v[3 * i + 1] = float(world[i].y),
                  v[3 * i + 2] = float(world[i].z);
        for (std::size_t i = 0; i < m.triangles.size(); ++i)
            for (std::size_t k = 0; k < 3; ++k) t[3 * i + k] = m.triangles[i][k];
        rtcCommitGeometry(g);
        attach(g, index);
    }

    void attach(RTCGeometry g, int index) {
        const unsigned id = rtcAttachGeometry(rtc, g);
        rtcReleaseGeometry(g);
        if (object_of_geometry.size() <= id) object_of_geometry.resize(id + 1, -1);
        object_of_geometry[id] = index;
    }

    SurfaceHit refine_mesh(int index, unsigned prim, const Ray& ray, float tf, float bu,
                           float bv) const {
        const SceneObject& o = scene->objects[std::size_t(index)];
        const TriangleMesh& m = meshes[std::size_t(index)];
        const auto& tri = m.triangles[prim];
        const auto& w = world_positions[std::size_t(index)];
        double t = tf, b1 = bu, b2 = bv;
        double tt = 0, u = 0, v = 0;
        if (intersect_triangle(ray, w[tri[0]], w[tri[1]], w[tri[2]], 0, INF, &tt, &u, &v))
            t = tt, b1 = u, b2 = v;  // else Embree's float hit (an edge the double test misses)
        const double b0 = 1 - b1 - b2;
        const Vec3 world_p = ray.origin + ray.direction * t;
        Point2 uv{};
        if (!m.uvs.empty()) {
            const Point2 a = m.uvs[tri[0]], b = m.uvs[tri[1]], c = m.uvs[tri[2]];
            uv = {b0 * a.x + b1 * b.x + b2 * c.x, b0 * a.y + b1 * b.y + b2 * c.y};
        }
        const Vec3 n = cross(w[tri[1]] - w[tri[0]], w[tri[2]] - w[tri[0]]);
        SurfaceHit h;
        h.object = index;
        h.t = t;
        h.surface = m.chart[prim] * 2 + (dot(n, ray.direction) > 0 ? 1 : 0);
        h.point = world_p;
        h.uv_density = uv_density[std::size_t(index)][prim];
        h.f1 = apply_mapping(o.mapping, o.to_object.point(world_p), uv, &h.angle);
        return h;
    }

    SurfaceHit refine_analytic(int index, const Ray& ray) const {
        const SceneObject& o = scene->objects[std::size_t(index)];
        PrimitiveHit ph;
        SurfaceHit h;
        if (!intersect_analytic(o.kind, o.to_object.ray(ray), 0, INF, &ph)) return h;
        h.object = index;
        h.t = ph.t;
        h.surface = ph.back ? 1 : 0;
        h.point = ray.origin + ray.direction * ph.t;
        h.f1 = apply_mapping(o.mapping, ph.point, {}, &h.angle);
        return h;
    }
};

Tracer::Tracer(const SceneDescription& scene, std::vector<TriangleMesh> meshes)
    : m_state(std::make_unique<State>()) {
    State& s = *m_state;
    s.scene = &scene;
    s.meshes = std::move(meshes);
    s.meshes.resize(scene.objects.size());
    s.world_positions.resize(scene.objects.size());
    s.uv_density.resize(scene.objects.size());
    s.device = rtcNewDevice(nullptr);
    if (!s.device) throw SceneError("Embree: cannot create a device");
    s.rtc = rtcNewScene(s.device);
    rtcSetSceneBuildQuality(s.rtc, RTC_BUILD_QUALITY_HIGH);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& o = scene.objects[i];
        if (o.kind == PrimitiveKind::plane) s.planes.push_back(int(i));
        else if (o.kind == PrimitiveKind::mesh) s.add_mesh(int(i), o);
        else s.add_user(int(i), o);
    }
    rtcCommitScene(s.rtc);
    if (rtcGetDeviceError(s.device) != RTC_ERROR_NONE)
        throw SceneError("Embree: building the scene failed (code " +
                         std::to_string(int(rtcGetDeviceError(s.device))) + ")");
}

Tracer::~Tracer() = default;

SurfaceHit Tracer::trace(const Ray& ray) const {
    const State& s = *m_state;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray.org_x = float(ray.origin.x), rh.ray.org_y = float(ray.origin.y),
    rh.ray.org_z = float(ray.origin.z);
    rh.ray.dir_x = float(ray.direction.x), rh.ray.dir_y = float(ray.direction.y),
    rh.ray.dir_z = float(ray.direction.z);
    rh.ray.tnear = 0;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(s.rtc, &ctx, &rh);

    SurfaceHit best;
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID && rh.hit.geomID < s.object_of_geometry.size()) {
        const int index = s.object_of_geometry[rh.hit.geomID];
        if (s.scene->objects[std::size_t(index)].kind == PrimitiveKind::mesh)
            best = s.refine_mesh(index, rh.hit.primID, ray, rh.ray.tfar, rh.hit.u, rh.hit.v);
        else best = s.refine_analytic(index, ray);
    }
    for (const int index : s.planes) {
        const SurfaceHit h = s.refine_analytic(index, ray);
        if (h.object >= 0 && (best.object < 0 || h.t < best.t)) best = h;
    }
    return best;
}

}  // namespace areal::view
