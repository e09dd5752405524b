#include "textures.hpp"

#include "image_io.hpp"

#include <areal/packer/pack.hpp>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <utility>

namespace areal::view {

namespace {

namespace fs = std::filesystem;

/// See on_the_fly_payload: 64 MiB, a 2048^2 RGBA image.
constexpr std::uint64_t EXACT64_MAX_BYTES = std::uint64_t(64) << 20;

// The packer's depth options (PackOptions::finest_footprint) and in-memory entry point
// (pack_to_memory) arrive from other work in progress; these overloads use them when the
// packer header declares them and fall back otherwise, so the viewer builds either way.
template <typename O>
auto set_finest_footprint(O& options, double footprint, int)
    -> decltype(options.finest_footprint = footprint, bool()) {
    options.finest_footprint = footprint;
    return true;
}
template <typename O>
bool set_finest_footprint(O&, double, long) {
    return false;
}

template <typename O>
auto pack_in_memory(const std::string& input, const O& options, std::vector<std::uint8_t>* out, int)
    -> decltype(pack_to_memory(input, options), bool()) {
    *out = pack_to_memory(input, options);
    return true;
}
template <typename O>
bool pack_in_memory(const std::string&, const O&, std::vector<std::uint8_t>*, long) {
    return false;
}

/// Packs through a temporary file, opens (maps) it and unlinks it: the mapping outlives the
/// name on POSIX systems.
std::shared_ptr<const Texture> pack_via_file(const std::string& input,
                                             const packer::PackOptions& options, Error* err,
                                             std::uint64_t* bytes) {
    static std::atomic<unsigned> counter{0};
    const fs::path tmp = fs::temp_directory_path() / ("areal-view-" + std::to_string(::getpid()) +
                                                      "-" + std::to_string(counter++) + ".areal");
    const packer::PackSummary summary = packer::pack_file(input, tmp.string(), options);
    *bytes = summary.packed_bytes;
    auto texture = Texture::open(tmp.string(), err);
    std::error_code ec;
    fs::remove(tmp, ec);
    return texture;
}

/// The exact 64-bit table for images whose table is small: the quad integral's raster fast
/// paths (one-texel patches, quads inside one tile) read it directly, and on the blocked
/// payload (RBLK) every footprint takes the general tree walk instead, ~6x slower per quad on
/// the horizon frame (median 460 vs 2,865 ns, docs/VIEWER.md). The blocked payload, a third
/// of the bytes or less, above EXACT64_MAX_BYTES.
packer::RasterPayloadChoice on_the_fly_payload(const std::string& path) {
    const std::uint64_t table_bytes = 8 * image_texel_channels(path);
    return table_bytes > 0 && table_bytes <= EXACT64_MAX_BYTES
               ? packer::RasterPayloadChoice::exact64
               : packer::RasterPayloadChoice::blocked;
}

}  // namespace

bool TextureSet::loaded(int i) const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_loaded[std::size_t(i)] != nullptr;
}

void TextureSet::set(int i, std::shared_ptr<const Texture> texture) {
    std::lock_guard<std::mutex> lock(m_mutex);
    auto t = std::make_unique<LoadedTexture>();
    t->packed_bytes = texture->info().file_bytes;
    t->texture = std::move(texture);
    m_loaded[std::size_t(i)] = std::move(t);
}

const LoadedTexture& TextureSet::get(int i, double finest_footprint) {
    std::lock_guard<std::mutex> lock(m_mutex);
    auto& slot = m_loaded[std::size_t(i)];
    if (slot) return *slot;
    const TextureSource& src = m_scene->textures[std::size_t(i)];
    auto t = std::make_unique<LoadedTexture>();
    Error err;
    if (src.packed) {
        t->texture = Texture::open(src.path, &err);
    } else {
        packer::PackOptions options;
        options.payload = on_the_fly_payload(src.path);
        if (finest_footprint > 0 && !m_full_depth)
            t->depth_limited = set_finest_footprint(options, finest_footprint, 0);
        t->packed_here = true;
        t->packed_for_footprint = t->depth_limited ? finest_footprint : 0;
        try {
            if (pack_in_memory(src.path, options, &t->bytes, 0)) {
                t->packed_bytes = t->bytes.size();
                t->texture = Texture::open_memory(t->bytes.data(), t->bytes.size(), &err);
            } else {
                t->texture = pack_via_file(src.path, options, &err, &t->packed_bytes);
            }
        } catch (const packer::PackError& e) {
            throw SceneError(m_scene->path + ": " + src.pointer + ": cannot pack: " + e.what());
        }
    }
    if (!t->texture)
        throw SceneError(m_scene->path + ": " + src.pointer + ": " + src.path + ": " + err.message);
    if (!t->packed_bytes) t->packed_bytes = t->texture->info().file_bytes;
    slot = std::move(t);
    return *slot;
}

}  // namespace areal::view
