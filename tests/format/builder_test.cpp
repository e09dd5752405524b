// TextureBuilder: breadth-first layout, counts, f32/f64 means, NMEA, determinism, misuse.
// The layout is checked twice independently: by the validating reader (which enforces the
// SPEC.md 3.2 breadth-first rules on its own) and by walking the written nodes against the
// in-memory tree depth-first through first_child.
#include <areal/format/builder.hpp>
#include <areal/format/reader.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <vector>

#include "format_test_util.hpp"

namespace areal::format {
namespace {

BuildInfo vector_info() {
    BuildInfo info;
    info.record.kind = std::uint32_t(TextureKind::vector);
    info.record.source_width = 10;
    info.record.source_height = 20;
    info.record.source_channels = 4;
    info.record.source_format = std::uint32_t(SourceFormat::vector);
    info.record.source_transfer = std::uint32_t(SourceTransfer::srgb);
    info.record.source_alpha = std::uint32_t(SourceAlpha::straight);
    info.source_name = "art.svg";
    info.generator = "builder_test";
    return info;
}

/// A lopsided tree: the root splits, its child 1 splits, that one's child 1 splits, and the
/// root's child 2 splits. Means encode
/// a node's identity (its depth-first id), so the layout can be traced.
BuildNode lopsided_tree() {
    int id = 0;
    std::function<BuildNode(int)> make = [&](int depth_left) {
        BuildNode n;
        const double m = 1.0 / 3.0 + id++;  // not exact in f32: NMEA must keep the double
        n.mean[0] = m;
        n.mean[3] = 1;
        if (depth_left > 0)
            for (int c = 0; c < 4; ++c) n.children.push_back(make(c == 1 ? depth_left - 1 : 0));
        return n;
    };
    BuildNode root = make(3);
    // Child 2 of the root splits too (depth-first ids continue).
    for (int c = 0; c < 4; ++c) root.children[2].children.push_back(make(0));
    return root;
}

struct DfsChecker {
    const Node* nodes;
    const double* means;  // NMEA's f64[4] per node
    std::uint32_t count;
    int visited = 0;
    void check(const BuildNode& b, std::uint32_t index, std::uint32_t level,
               std::uint32_t* max_level) {
        ASSERT_LT(index, count);
        ++visited;
        *max_level = std::max(*max_level, level);
        const Node& n = nodes[index];
        for (int c = 0; c < 4; ++c) {
            EXPECT_EQ(n.mean[c], float(b.mean[c])) << "node " << index;
            EXPECT_EQ(means[4 * index + c], b.mean[c]) << "node " << index;
        }
        if (b.children.empty()) {
            EXPECT_EQ(n.first_child, 0u);
            EXPECT_EQ(n.payload, b.payload);
            return;
        }
        ASSERT_NE(n.first_child, 0u);
        for (std::uint32_t c = 0; c < 4; ++c)
            check(b.children[c], n.first_child + c, level + 1, max_level);
    }
};

TEST(Builder, LaysOutBreadthFirstAndWritesMeansInDouble) {
    BuildNode root = lopsided_tree();
    root.children[3].payload = make_payload(PayloadKind::none, 0);
    TextureBuilder builder(vector_info(), root);
    // 1 + 4 (root's) + 4 (child 1's) + 4 (child 1.1's) + 4 (child 2's) = 17 nodes, of which
    // 4 are internal; the deepest are child 1.1's children at level 3.
    EXPECT_EQ(builder.node_count(), 17u);
    EXPECT_EQ(builder.leaf_count(), 13u);
    EXPECT_EQ(builder.tree_depth(), 3u);
    const test::Bytes bytes = builder.bytes();
    EXPECT_EQ(bytes.size(), builder.file_size());

    TextureView view;
    std::string error;
    test::AlignedCopy keep;
    ASSERT_TRUE(test::read_bytes(bytes, &error, &view, {}, &keep)) << error;
    EXPECT_EQ(view.node_count, 17u);
    EXPECT_EQ(view.leaf_count, 13u);
    EXPECT_EQ(view.info->tree_depth, 3u);
    EXPECT_EQ(view.source_name, "art.svg");
    EXPECT_EQ(view.generator, "builder_test");
    EXPECT_EQ(view.info->source_width, 10u);

    // Find NMEA in the section table and check its record and every mean.
    const auto* h = reinterpret_cast<const FileHeader*>(keep.data());
    const auto* table = reinterpret_cast<const SectionEntry*>(
        static_cast<const std::uint8_t*>(keep.data()) + sizeof(FileHeader));
    const std::uint8_t* nmea = nullptr;
    std::uint64_t nmea_size = 0;
    for (std::uint32_t i = 0; i < h->section_count; ++i)
        if (table[i].tag == TAG_NMEA_BUILDER) {
            nmea = static_cast<const std::uint8_t*>(keep.data()) + table[i].offset;
            nmea_size = table[i].size;
        }
    ASSERT_NE(nmea, nullptr);
    ASSERT_EQ(nmea_size, 16u + 32u * 17u);
    NodeMeansRecord rec;
    std::memcpy(&rec, nmea, sizeof rec);
    EXPECT_EQ(rec.node_count, 17u);
    EXPECT_EQ(rec.reserved[0] | rec.reserved[1] | rec.reserved[2], 0u);

    DfsChecker dfs{view.nodes, reinterpret_cast<const double*>(nmea + 16), view.node_count};
    std::uint32_t max_level = 0;
    dfs.check(root, 0, 0, &max_level);
    EXPECT_EQ(dfs.visited, 17);
    EXPECT_EQ(max_level, 3u);
}

TEST(Builder, SingleNodeHasNoNmea) {
    BuildNode root;
    root.mean[0] = 0.25;
    TextureBuilder builder(vector_info(), root);
    const auto sections = builder.sections();
    ASSERT_EQ(sections.size(), 2u);
    EXPECT_EQ(sections[0].tag, TAG_INFO);
    EXPECT_EQ(sections[1].tag, TAG_TREE);
    std::string error;
    EXPECT_TRUE(test::read_bytes(builder.bytes(), &error)) << error;
}

TEST(Builder, ExtraSectionsFollowAndBytesAreDeterministic) {
    const BuildNode root = lopsided_tree();
    const std::vector<std::uint8_t> meta = {'k', '=', 'v'};
    TextureBuilder a(vector_info(), root), b(vector_info(), root);
    a.add_section(make_tag('M', 'E', 'T', 'A'), meta.data(), meta.size());
    b.add_section(make_tag('M', 'E', 'T', 'A'), meta.data(), meta.size());
    EXPECT_EQ(a.sections().back().tag, make_tag('M', 'E', 'T', 'A'));
    EXPECT_EQ(a.bytes(), b.bytes());
}

TEST(Builder, TreeDepthIsRaisedNotLowered) {
    BuildInfo info = vector_info();
    info.record.tree_depth = 9;
    EXPECT_EQ(TextureBuilder(info, lopsided_tree()).tree_depth(), 9u);
    info.record.tree_depth = 1;
    EXPECT_EQ(TextureBuilder(info, lopsided_tree()).tree_depth(), 3u);
}

TEST(Builder, RejectsMalformedTrees) {
    BuildNode three;
    three.children.resize(3);
    EXPECT_THROW(TextureBuilder(vector_info(), three), std::invalid_argument);

    BuildNode internal_payload;
    internal_payload.children.resize(4);
    internal_payload.payload = make_payload(PayloadKind::vector, 0);
    EXPECT_THROW(TextureBuilder(vector_info(), internal_payload), std::invalid_argument);

    BuildNode nan_mean;
    nan_mean.children.resize(4);
    nan_mean.children[2].mean[1] = std::nan("");
    EXPECT_THROW(TextureBuilder(vector_info(), nan_mean), std::invalid_argument);

    // A chain 49 levels deep: one level past MAX_TREE_DEPTH.
    BuildNode deep;
    BuildNode* at = &deep;
    for (std::uint32_t level = 0; level <= MAX_TREE_DEPTH; ++level) {
        at->children.resize(4);
        at = &at->children[0];
    }
    EXPECT_THROW(TextureBuilder(vector_info(), deep), std::invalid_argument);
}

TEST(Builder, LongNamesAreTruncated) {
    BuildInfo info = vector_info();
    info.source_name.assign(MAX_NAME_LENGTH + 10, 'n');
    info.generator.assign(MAX_GENERATOR_LENGTH + 10, 'g');
    TextureView view;
    std::string error;
    test::AlignedCopy keep;
    ASSERT_TRUE(
        test::read_bytes(TextureBuilder(info, BuildNode{}).bytes(), &error, &view, {}, &keep))
        << error;
    EXPECT_EQ(view.source_name.size(), MAX_NAME_LENGTH);
    EXPECT_EQ(view.generator.size(), MAX_GENERATOR_LENGTH);
}

}  // namespace
}  // namespace areal::format
