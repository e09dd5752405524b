// Small valid packed textures for the fuzz harnesses (built in memory with the format's
// builder): every content kind the format has that the harnesses can make without a packer.
#pragma once

#include <areal/format/builder.hpp>
#include <areal/format/layout.hpp>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

namespace areal::fuzz {

/// 8-byte aligned file bytes (the reader and runtime view them in place).
struct AlignedFile {
    std::vector<std::uint64_t> words;
    std::size_t size = 0;
    const void* data() const { return words.data(); }
};

inline AlignedFile aligned(const std::vector<std::uint8_t>& bytes) {
    AlignedFile f;
    f.size = bytes.size();
    f.words.resize((bytes.size() + 7) / 8);
    if (!bytes.empty()) std::memcpy(f.words.data(), bytes.data(), bytes.size());
    return f;
}

inline format::BuildInfo info_for(std::uint32_t w, std::uint32_t h, std::uint32_t channels) {
    format::BuildInfo info;
    info.record.kind = std::uint32_t(format::TextureKind::raster);
    info.record.source_width = w;
    info.record.source_height = h;
    info.record.source_channels = channels;
    info.record.source_format = std::uint32_t(format::SourceFormat::u8);
    info.record.source_transfer = std::uint32_t(format::SourceTransfer::linear);
    info.record.source_alpha = channels == 2 || channels == 4 ? 2 : 0;
    info.record.source_bytes = std::uint64_t(w) * h * channels;
    info.record.source_extent[0] = double(w);
    info.record.source_extent[1] = double(h);
    std::uint32_t d = 0;
    while ((1u << d) < (w > h ? w : h)) ++d;
    info.record.tree_depth = d;
    info.source_name = "fuzz";
    info.generator = "areal fuzz seeds";
    return info;
}

/// A W x H x C raster leaf on the root with random 8-bit values at fraction bits 8.
inline std::vector<std::uint8_t> raster_texture(std::uint32_t w, std::uint32_t h, std::uint32_t c,
                                                std::uint32_t seed) {
    std::mt19937 rng(seed);
    const std::size_t row = std::size_t(w + 1) * c;
    std::vector<std::int64_t> rsat(8 + row * (h + 1), 0);
    std::int64_t* F = rsat.data() + 8;
    double total[4] = {0, 0, 0, 0};
    for (std::uint32_t j = 1; j <= h; ++j)
        for (std::uint32_t i = 1; i <= w; ++i)
            for (std::uint32_t k = 0; k < c; ++k) {
                const std::int64_t q = std::int64_t(rng() % 256);  // value q / 2^8
                total[k] += double(q);
                F[j * row + i * c + k] = q + F[(j - 1) * row + i * c + k] +
                                         F[j * row + (i - 1) * c + k] -
                                         F[(j - 1) * row + (i - 1) * c + k];
            }
    format::RasterSatRecord rec{};
    rec.width = w;
    rec.height = h;
    rec.channels = c;
    rec.fraction_bits = 8;
    std::memcpy(rsat.data(), &rec, sizeof rec);
    format::BuildNode root;
    const double texels = double(w) * double(h) * 256.0;
    double v[4] = {total[0] / texels, total[1] / texels, total[2] / texels, total[3] / texels};
    if (c == 1) root.mean[0] = root.mean[1] = root.mean[2] = v[0], root.mean[3] = 1;
    else if (c == 2) root.mean[0] = root.mean[1] = root.mean[2] = v[0], root.mean[3] = v[1];
    else if (c == 3)
        root.mean[0] = v[0], root.mean[1] = v[1], root.mean[2] = v[2], root.mean[3] = 1;
    else
        for (int k = 0; k < 4; ++k) root.mean[k] = v[k];
    root.payload = format::make_payload(format::PayloadKind::raster, 0);
    format::TextureBuilder b(info_for(w, h, c), root);
    b.add_section(format::TAG_RSAT, rsat.data(), rsat.size() * sizeof(std::int64_t));
    return b.bytes();
}

/// One uniform leaf of a non-dyadic colour.
inline std::vector<std::uint8_t> uniform_texture() {
    format::BuildNode root;
    root.mean[0] = 0.1, root.mean[1] = 0.2, root.mean[2] = 0.7, root.mean[3] = 0.9;
    return format::TextureBuilder(info_for(1, 1, 4), root).bytes();
}

/// A tree of uniform leaves, `levels` deep along one corner, non-dyadic means; each internal
/// node's mean is its children's average, as the format requires.
inline format::BuildNode tree_node(int levels, std::uint32_t seed) {
    format::BuildNode n;
    if (levels == 0) {
        std::mt19937 rng(seed);
        for (int k = 0; k < 3; ++k) n.mean[k] = double(rng() % 1000) / 999.0 * 0.8;
        n.mean[3] = 0.8 + double(rng() % 100) / 500.0;
        for (int k = 0; k < 3; ++k) n.mean[k] *= n.mean[3];
        return n;
    }
    n.children.resize(4);
    for (int c = 0; c < 4; ++c)
        n.children[std::size_t(c)] =
            tree_node(c == 0 ? levels - 1 : 0, seed * 4 + std::uint32_t(c) + 1);
    for (int k = 0; k < 4; ++k) {
        double s = 0;
        for (const auto& ch : n.children) s += ch.mean[k];
        n.mean[k] = s / 4;
    }
    return n;
}

inline std::vector<std::uint8_t> tree_texture(int levels) {
    format::BuildInfo info = info_for(1u << levels, 1u << levels, 4);
    info.record.kind = std::uint32_t(format::TextureKind::vector);
    info.record.source_format = std::uint32_t(format::SourceFormat::vector);
    return format::TextureBuilder(info, tree_node(levels, 1)).bytes();
}

/// Every texture the harnesses start from.
inline std::vector<std::vector<std::uint8_t>> seed_textures() {
    return {raster_texture(7, 5, 4, 1),
            raster_texture(1, 9, 1, 2),
            raster_texture(16, 16, 3, 3),
            uniform_texture(),
            tree_texture(3),
            tree_texture(6)};
}

}  // namespace areal::fuzz
