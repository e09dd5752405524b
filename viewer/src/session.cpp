#include "session.hpp"

#include "mesh.hpp"

#include <cinttypes>

namespace areal::view {

std::unique_ptr<Session> load_session(const std::string& scene_path) {
    auto s = std::make_unique<Session>();
    s->scene = read_scene_file(scene_path);
    std::vector<TriangleMesh> meshes(s->scene.objects.size());
    for (std::size_t i = 0; i < s->scene.objects.size(); ++i) {
        const SceneObject& o = s->scene.objects[i];
        if (o.kind != PrimitiveKind::mesh) continue;
        try {
            meshes[i] = load_mesh(o.mesh_path);
        } catch (const SceneError& e) {
            throw SceneError(s->scene.path + ": " + o.pointer + "/mesh: " + e.what());
        }
        if (o.mapping == Mapping::uv && meshes[i].uvs.empty())
            throw SceneError(s->scene.path + ": " + o.pointer + "/mapping: \"uv\" but " +
                             o.mesh_path + " has no texture coordinates");
    }
    s->tracer = std::make_unique<Tracer>(s->scene, std::move(meshes));
    s->textures = std::make_unique<TextureSet>(s->scene);
    s->renderer = std::make_unique<Renderer>(s->scene, *s->tracer, *s->textures);
    return s;
}

void print_footprints(const Session& session, const FrameStats& stats, std::FILE* out) {
    for (std::size_t t = 0; t < session.scene.textures.size() && t < stats.finest.size(); ++t) {
        const FinestFootprint& f = stats.finest[t];
        const TextureSource& src = session.scene.textures[t];
        if (session.textures->loaded(int(t))) {
            const LoadedTexture& lt = session.textures->get(int(t));
            if (lt.packed_here)
                std::fprintf(out, "packed %s on the fly: %llu bytes, %s\n", src.path.c_str(),
                             static_cast<unsigned long long>(lt.packed_bytes),
                             lt.depth_limited ? "to the finest footprint below" : "full depth");
        }
        if (f.count() == 0) {
            std::fprintf(out, "footprint %s: not seen in this frame\n", src.path.c_str());
            continue;
        }
        // %.3g rounds to 3 digits; rounded down so the texture is packed at least that fine.
        std::fprintf(out,
                     "footprint %s: finest %.3g unit-texture units (minor axis; over %zu quads; "
                     "narrowest width %.3g) -> areal-pack pack --finest-footprint %.3g\n",
                     src.path.c_str(), f.finest_minor(), f.count(), f.finest_width(),
                     f.finest_minor() * 0.999);
    }
}

void print_timings(const FrameStats& st, const RenderOptions& o, std::FILE* out) {
    std::fprintf(out,
                 "frame: mode %s%s, %.3f s wall (%.3f s CPU): rays %.3f s, quads %.3f s, "
                 "integration %.3f s; "
                 "%" PRIu64 " rays, %" PRIu64 " quads, %" PRIu64 " mixed pixels, %" PRIu64
                 " refused, %" PRIu64 " over the work bound (delta up to %.3g), %" PRIu64
                 " capped, %" PRIu64 " exact in pieces\n",
                 mode_name(o.mode), o.mode == Mode::areal && o.cover_only ? " (cover only)" : "",
                 st.total_wall, st.total_cpu, st.rays_wall, st.quads_wall, st.integrate_wall,
                 st.rays, st.quads, st.mixed_pixels, st.refused, st.relaxed, st.relaxed_delta_max,
                 st.capped, st.exact_pieces);
}

}  // namespace areal::view
