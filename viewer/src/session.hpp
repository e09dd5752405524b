// A loaded scene ready to render: its description, meshes in an Embree scene, its textures.
#pragma once

#include "render.hpp"
#include "scene.hpp"
#include "textures.hpp"
#include "tracer.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace areal::view {

struct Session {
    SceneDescription scene;
    std::unique_ptr<Tracer> tracer;
    std::unique_ptr<TextureSet> textures;
    std::unique_ptr<Renderer> renderer;
};

/// Reads the scene file and its meshes and builds the tracer; textures open lazily at the
/// first frame. Throws SceneError.
std::unique_ptr<Session> load_session(const std::string& scene_path);

/// Prints, per texture, the finest footprint the frame produced, as the packer option.
void print_footprints(const Session& session, const FrameStats& stats, std::FILE* out);

/// Prints the frame's stage timings and counts.
void print_timings(const FrameStats& stats, const RenderOptions& options, std::FILE* out);

}  // namespace areal::view
