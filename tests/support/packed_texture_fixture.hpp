// Test support: packs an in-memory image straight into the format (through the format
// writer, not the packer), so runtime tests need neither OpenImageIO nor the packer, and the
// image's values are known exactly.
#pragma once

#include <areal/areal.hpp>
#include <areal/format/layout.hpp>
#include <areal/format/writer.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace areal::test {

/// A W x H image of linear premultiplied RGBA doubles, row 0 at the top (v = 0).
struct Image {
    int width = 0, height = 0;
    std::vector<double> rgba;  // 4 per texel

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(std::size_t(w) * h * 4, 0.0) {}
    double& at(int i, int j, int c) { return rgba[(std::size_t(j) * width + i) * 4 + c]; }
    double at(int i, int j, int c) const { return rgba[(std::size_t(j) * width + i) * 4 + c]; }
};

/// Random image, channels in [0,1] with alpha >= colour (valid premultiplied colour).
inline Image random_image(int w, int h, std::uint32_t seed) {
    Image img(w, h);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            double a = u(rng);
            for (int c = 0; c < 3; ++c) img.at(i, j, c) = u(rng) * a;
            img.at(i, j, 3) = a;
        }
    return img;
}

/// The fraction bits SPEC.md 3.3 prescribes for values in [-1, 1]: as many as keep |F| < 2^62.
inline int spec_fraction_bits(int w, int h, double max_abs) {
    double cells = double(w) * double(h);
    int bits = 62 - int(std::ceil(std::log2(std::max(1.0, cells)))) -
               int(std::ceil(std::log2(std::max(1.0, max_abs))));
    return std::min(40, std::max(0, bits));
}

/// A packed texture held in memory (8-byte aligned), and the Texture opened on it.
struct PackedTexture {
    std::vector<std::uint64_t> storage;
    std::size_t size = 0;
    std::shared_ptr<const Texture> texture;
    const void* data() const { return storage.data(); }
};

/// The bytes of a packed raster texture for `img`, stored with `channels` (1..4: Y, YA, RGB,
/// RGBA; the image's first channels are used, Y from channel 0).
inline std::vector<std::uint8_t> pack_bytes(const Image& img, int channels = 4) {
    using namespace areal::format;
    const int w = img.width, h = img.height, C = channels;
    auto stored = [&](int i, int j, int c) {
        if (C == 2 && c == 1) return img.at(i, j, 3);
        return img.at(i, j, c);
    };
    double max_abs = 0;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            for (int c = 0; c < C; ++c) max_abs = std::max(max_abs, std::fabs(stored(i, j, c)));
    const int s = spec_fraction_bits(w, h, max_abs);
    const double scale = std::ldexp(1.0, s);

    std::vector<std::uint8_t> rsat(raster_sat_section_size(w, h, C), 0);
    RasterSatRecord rec{};
    rec.width = std::uint32_t(w);
    rec.height = std::uint32_t(h);
    rec.channels = std::uint32_t(C);
    rec.fraction_bits = s;
    std::memcpy(rsat.data(), &rec, sizeof rec);
    auto* F = reinterpret_cast<std::int64_t*>(rsat.data() + sizeof rec);
    const std::size_t row = std::size_t(w + 1) * C;
    double total[4] = {0, 0, 0, 0};
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            for (int c = 0; c < C; ++c) {
                std::int64_t q = std::llround(stored(i, j, c) * scale);
                std::size_t at = std::size_t(j + 1) * row + std::size_t(i + 1) * C + c;
                F[at] = q + F[at - C] + F[at - row] - F[at - row - C];
            }
    for (int c = 0; c < C; ++c)
        total[c] =
            double(F[std::size_t(h) * row + std::size_t(w) * C + c]) / scale / (double(w) * h);

    Node root{};
    double mean[4];
    if (C == 1) mean[0] = mean[1] = mean[2] = total[0], mean[3] = 1;
    else if (C == 2) mean[0] = mean[1] = mean[2] = total[0], mean[3] = total[1];
    else if (C == 3) mean[0] = total[0], mean[1] = total[1], mean[2] = total[2], mean[3] = 1;
    else
        for (int c = 0; c < 4; ++c) mean[c] = total[c];
    for (int c = 0; c < 4; ++c) root.mean[c] = float(mean[c]);
    root.first_child = 0;
    root.payload = make_payload(PayloadKind::raster, 0);

    std::vector<std::uint8_t> tree(sizeof(TreeRecord) + sizeof(Node), 0);
    TreeRecord tr{};
    tr.node_count = 1;
    std::memcpy(tree.data(), &tr, sizeof tr);
    std::memcpy(tree.data() + sizeof tr, &root, sizeof root);

    const std::string name = "fixture", generator = "areal tests";
    std::vector<std::uint8_t> info(sizeof(InfoRecord) + name.size() + generator.size(), 0);
    InfoRecord ir{};
    ir.kind = std::uint32_t(format::TextureKind::raster);
    int depth = 0;
    while ((1 << depth) < std::max(w, h)) ++depth;
    ir.tree_depth = std::uint32_t(depth);
    ir.node_count = 1;
    ir.leaf_count = 1;
    ir.source_width = std::uint32_t(w);
    ir.source_height = std::uint32_t(h);
    ir.source_channels = std::uint32_t(C);
    ir.source_format = std::uint32_t(SourceFormat::f32);
    ir.source_transfer = std::uint32_t(SourceTransfer::linear);
    ir.source_alpha =
        std::uint32_t(C == 2 || C == 4 ? SourceAlpha::premultiplied : SourceAlpha::none);
    ir.source_bytes = std::uint64_t(w) * h * C * 4;
    ir.source_extent[0] = w;
    ir.source_extent[1] = h;
    ir.packer_version = 0;
    ir.name_length = std::uint32_t(name.size());
    ir.generator_length = std::uint32_t(generator.size());
    std::memcpy(info.data(), &ir, sizeof ir);
    std::memcpy(info.data() + sizeof ir, name.data(), name.size());
    std::memcpy(info.data() + sizeof ir + name.size(), generator.data(), generator.size());

    return assemble_file({{TAG_INFO, info.data(), info.size()},
                          {TAG_TREE, tree.data(), tree.size()},
                          {TAG_RSAT, rsat.data(), rsat.size()}});
}

/// Packs `img` and opens it; throws std::runtime_error (tests only) if opening fails.
inline PackedTexture make_texture(const Image& img, int channels = 4) {
    PackedTexture p;
    std::vector<std::uint8_t> bytes = pack_bytes(img, channels);
    p.size = bytes.size();
    p.storage.resize((bytes.size() + 7) / 8);
    std::memcpy(p.storage.data(), bytes.data(), bytes.size());
    Error err;
    p.texture = Texture::open_memory(p.storage.data(), p.size, &err);
    if (!p.texture) throw std::runtime_error("fixture texture failed to open: " + err.message);
    return p;
}

}  // namespace areal::test
