// Helpers for the format tests: aligned reading, section-table access, hand-built trees.
#pragma once

#include <areal/format/layout.hpp>
#include <areal/format/reader.hpp>
#include <areal/format/writer.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace areal::format::test {

using Bytes = std::vector<std::uint8_t>;

/// Reads `bytes` from an 8-byte aligned copy (the reader requires that alignment). The copy
/// has exactly bytes.size() bytes of meaning; the reader must not look past them (ASan
/// cannot see an overrun into the last word's slack, so the fuzz test also reads from
/// exact-size heap blocks, see fuzz_test.cpp).
struct AlignedCopy {
    std::vector<std::uint64_t> words;
    std::size_t size = 0;
    AlignedCopy() = default;
    explicit AlignedCopy(const Bytes& b) : words((b.size() + 7) / 8 + 1, 0), size(b.size()) {
        if (!b.empty()) std::memcpy(words.data(), b.data(), b.size());
    }
    const void* data() const { return words.data(); }
};

/// Reads `b`; a returned view points into the copy, so pass `keep` to keep the copy alive
/// while the view's pointers and strings are used.
inline bool read_bytes(const Bytes& b, std::string* error, TextureView* view = nullptr,
                       ReadOptions options = {}, AlignedCopy* keep = nullptr) {
    AlignedCopy local;
    AlignedCopy& copy = keep ? *keep : local;
    copy = AlignedCopy(b);
    TextureView unused;
    return read_texture(copy.data(), copy.size, options, view ? view : &unused, error);
}

/// The reader's error for `b`, which must be rejected; also checks the message is one
/// non-empty line.
inline std::string read_error(const Bytes& b, ReadOptions options = {}) {
    std::string error;
    TextureView view;
    AlignedCopy copy(b);
    const bool ok = read_texture(copy.data(), copy.size, options, &view, &error);
    EXPECT_FALSE(ok) << "file was accepted";
    EXPECT_FALSE(error.empty());
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    return error;
}

inline FileHeader header_of(const Bytes& b) {
    FileHeader h;
    std::memcpy(&h, b.data(), sizeof h);
    return h;
}
inline void set_header(Bytes& b, const FileHeader& h) { std::memcpy(b.data(), &h, sizeof h); }

inline SectionEntry entry(const Bytes& b, std::size_t i) {
    SectionEntry e;
    std::memcpy(&e, b.data() + sizeof(FileHeader) + i * sizeof(SectionEntry), sizeof e);
    return e;
}
inline void set_entry(Bytes& b, std::size_t i, const SectionEntry& e) {
    std::memcpy(b.data() + sizeof(FileHeader) + i * sizeof(SectionEntry), &e, sizeof e);
}
inline std::size_t section_count(const Bytes& b) { return header_of(b).section_count; }
inline std::optional<std::size_t> find_section(const Bytes& b, std::uint32_t tag) {
    for (std::size_t i = 0; i < section_count(b); ++i)
        if (entry(b, i).tag == tag) return i;
    return std::nullopt;
}
inline std::string tag_text(std::uint32_t tag) {
    std::string s(4, ' ');
    for (int i = 0; i < 4; ++i) s[std::size_t(i)] = char((tag >> (8 * i)) & 0xFF);
    return s;
}

template <class T>
T load(const Bytes& b, std::size_t at) {
    T v;
    std::memcpy(&v, b.data() + at, sizeof v);
    return v;
}
template <class T>
void store(Bytes& b, std::size_t at, T v) {
    std::memcpy(b.data() + at, &v, sizeof v);
}

/// A hand-built file: nodes, the INFO record (counts filled from the nodes unless told not
/// to) and an optional RSAT section. build() assembles it with correct CRCs.
struct TreeFile {
    std::vector<Node> nodes;
    InfoRecord info{};
    bool fill_counts = true;
    std::string name = "hand-built", generator = "format_test";
    Bytes rsat;                                          // empty: no RSAT section
    std::vector<std::pair<std::uint32_t, Bytes>> extra;  // more sections, appended

    TreeFile() {
        info.kind = std::uint32_t(TextureKind::vector);
        info.tree_depth = 8;
        info.source_width = 1;
        info.source_height = 1;
        info.source_channels = 4;
        info.source_format = std::uint32_t(SourceFormat::vector);
        info.source_transfer = std::uint32_t(SourceTransfer::linear);
        info.source_alpha = std::uint32_t(SourceAlpha::premultiplied);
        nodes.push_back(leaf(0.5f));
    }
    static Node leaf(float v, std::uint32_t payload = 0) {
        Node n{};
        for (float& m : n.mean) m = v;
        n.first_child = 0;
        n.payload = payload;
        return n;
    }
    static Node internal(std::uint32_t first_child) {
        Node n = leaf(0.25f);
        n.first_child = first_child;
        return n;
    }
    /// A complete tree in breadth-first order where node `split[i]` (in index order) is
    /// split: splits are given as the indices of nodes to make internal, ascending.
    static std::vector<Node> bfs_tree(const std::vector<std::uint32_t>& split) {
        std::vector<Node> out{leaf(0.5f)};
        std::uint32_t m = 0;
        for (std::size_t i = 0; i < out.size(); ++i) {
            bool is_split = false;
            for (std::uint32_t s : split) is_split |= (s == i);
            if (is_split) {
                out[i].first_child = 1 + 4 * m++;
                for (int c = 0; c < 4; ++c) out.push_back(leaf(0.1f * float(c + 1)));
            }
        }
        return out;
    }
    Bytes build() const {
        InfoRecord ir = info;
        if (fill_counts) {
            ir.node_count = std::uint32_t(nodes.size());
            std::uint32_t leaves = 0;
            for (const Node& n : nodes) leaves += n.first_child == 0;
            ir.leaf_count = leaves;
        }
        ir.name_length = std::uint32_t(name.size());
        ir.generator_length = std::uint32_t(generator.size());
        Bytes info_bytes(sizeof ir + name.size() + generator.size());
        std::memcpy(info_bytes.data(), &ir, sizeof ir);
        std::memcpy(info_bytes.data() + sizeof ir, name.data(), name.size());
        std::memcpy(info_bytes.data() + sizeof ir + name.size(), generator.data(),
                    generator.size());
        Bytes tree(sizeof(TreeRecord) + sizeof(Node) * nodes.size(), 0);
        TreeRecord tr{};
        tr.node_count = std::uint32_t(nodes.size());
        std::memcpy(tree.data(), &tr, sizeof tr);
        if (!nodes.empty())
            std::memcpy(tree.data() + sizeof tr, nodes.data(), sizeof(Node) * nodes.size());
        std::vector<SectionSpan> spans{{TAG_INFO, info_bytes.data(), info_bytes.size()},
                                       {TAG_TREE, tree.data(), tree.size()}};
        if (!rsat.empty()) spans.push_back({TAG_RSAT, rsat.data(), rsat.size()});
        for (const auto& [tag, b] : extra) spans.push_back({tag, b.data(), b.size()});
        return assemble_file(spans);
    }
};

/// An RSAT section of W x H x C with all-zero table.
inline Bytes zero_rsat(std::uint32_t w, std::uint32_t h, std::uint32_t c, std::int32_t s = 20) {
    Bytes b(raster_sat_section_size(w, h, c), 0);
    RasterSatRecord r{};
    r.width = w;
    r.height = h;
    r.channels = c;
    r.fraction_bits = s;
    std::memcpy(b.data(), &r, sizeof r);
    return b;
}

/// A valid single-root raster file of a random W x H x C image (values in [0,1], the table
/// built as SPEC.md 3.3 says). The format tests build their own files rather than use
/// tests/support/packed_texture_fixture.hpp so they depend on nothing but the format code.
inline Bytes raster_file(std::uint32_t w, std::uint32_t h, std::uint32_t c, std::uint32_t seed) {
    TreeFile t;
    t.name = "fixture";
    t.generator = "areal tests";
    t.info.kind = std::uint32_t(TextureKind::raster);
    std::uint32_t depth = 0;
    while ((1u << depth) < std::max(w, h)) ++depth;
    t.info.tree_depth = depth;
    t.info.source_width = w;
    t.info.source_height = h;
    t.info.source_channels = c;
    t.info.source_format = std::uint32_t(SourceFormat::f32);
    t.info.source_alpha =
        std::uint32_t(c % 2 == 0 ? SourceAlpha::premultiplied : SourceAlpha::none);
    t.info.source_bytes = std::uint64_t(w) * h * c * 4;
    t.rsat = zero_rsat(w, h, c, 30);
    auto* F = reinterpret_cast<std::int64_t*>(t.rsat.data() + sizeof(RasterSatRecord));
    const std::size_t row = std::size_t(w + 1) * c;
    std::uint32_t state = seed * 2654435761u + 1;
    for (std::uint32_t j = 0; j < h; ++j)
        for (std::uint32_t i = 0; i < w; ++i)
            for (std::uint32_t k = 0; k < c; ++k) {
                state = state * 1664525u + 1013904223u;
                const std::int64_t q = std::int64_t(state >> 2);  // [0, 2^30): values in [0, 1)
                const std::size_t at = std::size_t(j + 1) * row + std::size_t(i + 1) * c + k;
                F[at] = q + F[at - c] + F[at - row] - F[at - row - c];
            }
    t.nodes[0] = TreeFile::leaf(0.5f, make_payload(PayloadKind::raster, 0));
    return t.build();
}

}  // namespace areal::format::test
