// Test support: one texture of every content kind the format has, each with an independent
// model of its colour (an Image whose texels are the content's finest squares), built
// straight from SPEC.md through the format writer (not the packer, not the builder):
//   raster    a single RSAT payload leaf over a random non-power-of-two image;
//   uniform   a single uniform leaf with a non-dyadic mean;
//   tree      a multi-level tree of uniform leaves with non-dyadic means, with NMEA (1.1);
//   tree_1_0  the same shape without NMEA, written as format 1.0 (float means only).
// A tree of uniform leaves of depth D is, as a function of the plane, the 2^D x 2^D image
// whose texels its leaves paint; Wrap::clamp's edge band is then that image's edge texel.
#pragma once

#include "packed_texture_fixture.hpp"

#include <areal/format/crc32.hpp>
#include <areal/format/layout.hpp>
#include <areal/format/writer.hpp>

#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace areal::test {

/// A node of an in-memory quadtree: a leaf with a colour, or four children (order of SPEC
/// 1.3: top-left, top-right, bottom-left, bottom-right).
struct TreeSpec {
    double colour[4] = {0, 0, 0, 0};  ///< leaves: the colour; internal: the children's mean
    std::vector<TreeSpec> kids;       ///< empty or 4
};

/// A random tree: each node above max_depth splits with probability `split`; the root
/// always splits. Leaf colours are premultiplied, non-dyadic (random doubles).
inline TreeSpec random_tree(std::mt19937_64& rng, int max_depth, double split, int level = 0) {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    TreeSpec t;
    if (level < max_depth && (level == 0 || u01(rng) < split)) {
        t.kids.resize(4);
        for (auto& k : t.kids) k = random_tree(rng, max_depth, split, level + 1);
        for (int c = 0; c < 4; ++c) {
            double s = 0;
            for (const auto& k : t.kids) s += k.colour[c];
            t.colour[c] = s * 0.25;
        }
    } else {
        const double a = 0.2 + 0.8 * u01(rng);
        for (int c = 0; c < 3; ++c) t.colour[c] = a * u01(rng);
        t.colour[3] = a;
    }
    return t;
}

inline int tree_depth(const TreeSpec& t) {
    int d = 0;
    for (const auto& k : t.kids) d = std::max(d, 1 + tree_depth(k));
    return d;
}

/// The tree's colour as a 2^D x 2^D image (D = its depth); `as_float` rounds the leaf
/// colours to float (what a reader without NMEA sees).
inline Image rasterize(const TreeSpec& t, bool as_float) {
    const int D = tree_depth(t), n = 1 << D;
    Image img(n, n);
    std::function<void(const TreeSpec&, int, int, int)> paint = [&](const TreeSpec& s, int x, int y,
                                                                    int size) {
        if (s.kids.empty()) {
            for (int j = y; j < y + size; ++j)
                for (int i = x; i < x + size; ++i)
                    for (int c = 0; c < 4; ++c)
                        img.at(i, j, c) = as_float ? double(float(s.colour[c])) : s.colour[c];
            return;
        }
        const int h = size / 2;
        for (int k = 0; k < 4; ++k)
            paint(s.kids[std::size_t(k)], x + (k & 1) * h, y + (k >> 1) * h, h);
    };
    paint(t, 0, 0, n);
    return img;
}

/// The packed bytes of a tree of uniform leaves: INFO + TREE, and NMEA when `nmea`.
/// `minor` is the header's minor version (0: a format 1.0 file).
inline std::vector<std::uint8_t> tree_bytes(const TreeSpec& root, bool nmea, int minor = -1) {
    using namespace areal::format;
    std::vector<const TreeSpec*> order{&root};  // breadth-first
    for (std::size_t i = 0; i < order.size(); ++i)
        for (const auto& k : order[i]->kids) order.push_back(&k);
    std::vector<Node> nodes(order.size());
    std::vector<double> means(order.size() * 4);
    std::uint32_t internal = 0, leaves = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
        Node& n = nodes[i];
        for (int c = 0; c < 4; ++c) {
            n.mean[c] = float(order[i]->colour[c]);
            means[i * 4 + std::size_t(c)] = order[i]->colour[c];
        }
        n.payload = 0;
        if (order[i]->kids.empty()) {
            n.first_child = 0;
            ++leaves;
        } else {
            n.first_child = 1 + 4 * internal++;
        }
    }
    const auto count = std::uint32_t(nodes.size());
    std::vector<std::uint8_t> tree(sizeof(TreeRecord) + sizeof(Node) * nodes.size(), 0);
    TreeRecord tr{};
    tr.node_count = count;
    std::memcpy(tree.data(), &tr, sizeof tr);
    std::memcpy(tree.data() + sizeof tr, nodes.data(), sizeof(Node) * nodes.size());
    std::vector<std::uint8_t> nm(sizeof(MeansRecord) + 8 * means.size(), 0);
    MeansRecord mr{};
    mr.node_count = count;
    std::memcpy(nm.data(), &mr, sizeof mr);
    std::memcpy(nm.data() + sizeof mr, means.data(), 8 * means.size());

    const std::string name = "tree fixture", generator = "areal tests";
    std::vector<std::uint8_t> info(sizeof(InfoRecord) + name.size() + generator.size(), 0);
    InfoRecord ir{};
    ir.kind = std::uint32_t(format::TextureKind::vector);
    ir.tree_depth = std::uint32_t(tree_depth(root));
    ir.node_count = count;
    ir.leaf_count = leaves;
    ir.source_width = ir.source_height = 1u << ir.tree_depth;
    ir.source_channels = 4;
    ir.source_format = std::uint32_t(SourceFormat::vector);
    ir.source_transfer = std::uint32_t(SourceTransfer::linear);
    ir.source_alpha = std::uint32_t(SourceAlpha::premultiplied);
    ir.source_extent[0] = ir.source_extent[1] = 1;
    ir.name_length = std::uint32_t(name.size());
    ir.generator_length = std::uint32_t(generator.size());
    std::memcpy(info.data(), &ir, sizeof ir);
    std::memcpy(info.data() + sizeof ir, name.data(), name.size());
    std::memcpy(info.data() + sizeof ir + name.size(), generator.data(), generator.size());

    std::vector<SectionSpan> sections{{TAG_INFO, info.data(), info.size()},
                                      {TAG_TREE, tree.data(), tree.size()}};
    if (nmea) sections.push_back({TAG_NMEA, nm.data(), nm.size()});
    std::vector<std::uint8_t> bytes = assemble_file(sections);
    if (minor >= 0) {
        // The header's minor version and its CRC (SPEC.md 2: CRC over the header with the
        // CRC field zero, then the section table).
        FileHeader h;
        std::memcpy(&h, bytes.data(), sizeof h);
        h.version_minor = std::uint16_t(minor);
        std::memcpy(bytes.data(), &h, sizeof h);
        h.header_crc32 = header_crc32(bytes.data(), bytes.data() + sizeof h,
                                      std::size_t(h.section_count) * sizeof(SectionEntry));
        std::memcpy(bytes.data(), &h, sizeof h);
    }
    return bytes;
}

/// Opens packed bytes held in an 8-byte aligned buffer.
inline PackedTexture open_bytes(const std::vector<std::uint8_t>& bytes) {
    PackedTexture p;
    p.size = bytes.size();
    p.storage.resize((bytes.size() + 7) / 8);
    std::memcpy(p.storage.data(), bytes.data(), bytes.size());
    Error err;
    p.texture = Texture::open_memory(p.storage.data(), p.size, &err);
    if (!p.texture) throw std::runtime_error("fixture texture failed to open: " + err.message);
    return p;
}

enum class ContentKind { raster, uniform, tree, tree_1_0 };

inline const char* content_name(ContentKind k) {
    switch (k) {
        case ContentKind::raster: return "raster";
        case ContentKind::uniform: return "uniform";
        case ContentKind::tree: return "tree";
        case ContentKind::tree_1_0: return "tree_1_0";
    }
    return "?";
}

/// A texture of one content kind and its model.
struct ContentFixture {
    ContentKind kind;
    Image model;  ///< the colour of the unit texture, texel by texel
    PackedTexture texture;
    TreeSpec tree;  ///< tree kinds
};

inline ContentFixture make_content(ContentKind kind, std::uint64_t seed = 5) {
    ContentFixture f{kind, {}, {}, {}};
    std::mt19937_64 rng(seed);
    switch (kind) {
        case ContentKind::raster:
            f.model = random_image(7, 5, std::uint32_t(seed));
            f.texture = make_texture(f.model);
            break;
        case ContentKind::uniform: {
            f.tree.colour[0] = 0.3 * 0.7, f.tree.colour[1] = 0.1 * 0.7,
            f.tree.colour[2] = 0.6 * 0.7, f.tree.colour[3] = 0.7;
            f.model = rasterize(f.tree, true);  // one node: TREE's float mean is the colour
            f.texture = open_bytes(tree_bytes(f.tree, false));
            break;
        }
        case ContentKind::tree:
        case ContentKind::tree_1_0: {
            f.tree = random_tree(rng, 3, 0.6);
            const bool v10 = kind == ContentKind::tree_1_0;
            f.model = rasterize(f.tree, v10);
            f.texture = open_bytes(tree_bytes(f.tree, !v10, v10 ? 0 : -1));
            break;
        }
    }
    return f;
}

}  // namespace areal::test
