// Test support: a texture the packer made, held in memory (8-byte aligned, as
// Texture::open_memory needs) and opened through the runtime.
#pragma once

#include <areal/areal.hpp>
#include <areal/packer/pack.hpp>

#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace areal {

struct PackedInMemory {
    std::vector<std::uint64_t> words;  ///< the packed bytes, 8-byte aligned
    std::shared_ptr<const Texture> texture;
};

/// Opens packed bytes from an aligned copy; throws on failure.
inline PackedInMemory open_packed(const std::vector<std::uint8_t>& bytes) {
    PackedInMemory p;
    p.words.resize((bytes.size() + 7) / 8);
    std::memcpy(p.words.data(), bytes.data(), bytes.size());
    Error e;
    p.texture = Texture::open_memory(p.words.data(), bytes.size(), &e);
    if (!p.texture) throw std::runtime_error(e.message);
    return p;
}

/// Packs the image at `path` with the given raster payload (areal-pack's default: blocked).
inline PackedInMemory pack_raster(
    const std::string& path,
    packer::RasterPayloadChoice payload = packer::RasterPayloadChoice::blocked) {
    packer::PackOptions o;
    o.payload = payload;
    return open_packed(packer::pack_to_memory(path, o));
}

}  // namespace areal
