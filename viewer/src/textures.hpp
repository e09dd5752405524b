// The scene's textures, opened from .areal files or packed on the fly from images (and SVG
// once the packer takes it), each packed once, as deep as the first frame's finest
// footprint asks for where the packer supports a depth limit.
#pragma once

#include "scene.hpp"

#include <areal/areal.hpp>

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace areal::view {

struct LoadedTexture {
    std::shared_ptr<const Texture> texture;
    std::vector<std::uint8_t> bytes;  ///< backing store when packed in memory
    bool packed_here = false;         ///< packed on the fly by the viewer
    double packed_for_footprint = 0;  ///< the finest footprint it was packed for (0: full depth)
    bool depth_limited = false;       ///< the packer honoured the footprint (PackOptions has it)
    std::uint64_t packed_bytes = 0;
};

class TextureSet {
  public:
    explicit TextureSet(const SceneDescription& scene) : m_scene(&scene) {
        m_loaded.resize(scene.textures.size());
    }
    /// Pack on the fly at full depth, ignoring the views' finest footprint (for comparisons).
    void set_full_depth(bool full) { m_full_depth = full; }
    /// Opens or packs texture i (once; later calls return the same). finest_footprint (unit-
    /// texture units, 0 = unknown) is passed to the packer when it packs on the fly. Throws
    /// SceneError naming the scene key and the file.
    const LoadedTexture& get(int i, double finest_footprint = 0);
    bool loaded(int i) const;
    /// Uses an already opened texture for slot i (tests, embedders).
    void set(int i, std::shared_ptr<const Texture> texture);

  private:
    const SceneDescription* m_scene;
    std::vector<std::unique_ptr<LoadedTexture>> m_loaded;
    mutable std::mutex m_mutex;
    bool m_full_depth = false;
};

}  // namespace areal::view
