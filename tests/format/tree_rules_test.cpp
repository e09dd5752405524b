// Record-level rules (SPEC.md 3 and 5.5) on hand-built files with correct CRCs, so the CRC
// check cannot be what rejects them.
#include "format_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace areal::format::test {
namespace {

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

std::string error_of(const TreeFile& t) {
    const Bytes f = t.build();
    const std::string e = read_error(f);
    // The structural error is found with CRC checks off too (they never hide or replace it).
    ReadOptions no_crc;
    no_crc.verify_checksums = false;
    EXPECT_EQ(read_error(f, no_crc), e);
    return e;
}

void expect_ok(const TreeFile& t, TextureView* view = nullptr, AlignedCopy* keep = nullptr) {
    std::string error;
    TextureView local;
    EXPECT_TRUE(read_bytes(t.build(), &error, view ? view : &local, {}, keep)) << error;
}

TEST(TreeRules, ValidTreesOfSeveralShapes) {
    TreeFile t;
    expect_ok(t);
    t.nodes = TreeFile::bfs_tree({0});
    TextureView v;
    expect_ok(t, &v);
    EXPECT_EQ(v.node_count, 5u);
    EXPECT_EQ(v.leaf_count, 4u);
    EXPECT_EQ(v.max_node_level, 1u);
    t.nodes = TreeFile::bfs_tree({0, 2, 4, 7, 9, 14});
    expect_ok(t, &v);
    EXPECT_EQ(v.node_count, 25u);
    EXPECT_EQ(v.leaf_count, 19u);
    // 0 splits into 1..4 (level 1); 2 and 4 into 5..12 (level 2); 7 and 9 into 13..20
    // (level 3); 14 into 21..24 (level 4).
    EXPECT_EQ(v.max_node_level, 4u);
    EXPECT_EQ(v.raster, nullptr);
}

TEST(TreeRules, NodeCountAndSize) {
    TreeFile t;
    t.nodes.clear();
    EXPECT_TRUE(contains(error_of(t), "node_count is 0"));
    // Size not 16 + 24n: append a stray node's worth of bytes by lying in the record.
    t.nodes = TreeFile::bfs_tree({0});
    Bytes f = t.build();
    const SectionEntry e = entry(f, *find_section(f, TAG_TREE));
    store<std::uint32_t>(f, e.offset, 4);  // record says 4 nodes, section holds 5
    refresh_checksums(f);
    EXPECT_TRUE(contains(read_error(f), "16 + 24 * node_count 4"));
}

TEST(TreeRules, ChildReferencesOnlyPointForward) {
    TreeFile t;
    t.nodes = TreeFile::bfs_tree({0, 1});  // 9 nodes: 0 -> 1..4, 1 -> 5..8
    t.nodes[1].first_child = 1;            // self
    std::string e = error_of(t);
    EXPECT_TRUE(contains(e, "node 1: first_child 1 is not after the node")) << e;
    EXPECT_TRUE(contains(e, "TREE section (offset ")) << e;

    t.nodes = TreeFile::bfs_tree({0, 2});
    t.nodes[2].first_child = 1;  // backward: a cycle 0 -> 1..4, 2 -> 1..4
    EXPECT_TRUE(contains(error_of(t), "node 2: first_child 1 is not after the node"));

    t.nodes = TreeFile::bfs_tree({0, 1});
    t.nodes[1].first_child = 7;  // 7 + 3 = 10 >= 9
    EXPECT_TRUE(contains(error_of(t), "node 1: first_child 7 + 3 is outside node_count 9"));
    t.nodes[1].first_child = std::numeric_limits<std::uint32_t>::max();  // no overflow in + 3
    EXPECT_TRUE(contains(error_of(t), "is outside node_count"));
}

TEST(TreeRules, BreadthFirstOrder) {
    TreeFile t;
    t.nodes = TreeFile::bfs_tree({0, 1, 2});  // 13 nodes: 1 -> 5..8, 2 -> 9..12
    std::swap(t.nodes[1].first_child,
              t.nodes[2].first_child);  // 1 -> 9, 2 -> 5: shares nothing, but not BFS
    EXPECT_TRUE(contains(error_of(t), "node 1: first_child 9, breadth-first order requires 5"));

    // Orphans: the root is a leaf but more nodes follow.
    t.nodes = TreeFile::bfs_tree({0});
    t.nodes[0].first_child = 0;
    std::string e = error_of(t);
    EXPECT_TRUE(contains(e, "node 1")) << e;
    EXPECT_TRUE(contains(e, "has no parent")) << e;

    // Extra nodes after the last level, count not 1 + 4m.
    t.nodes = TreeFile::bfs_tree({0, 1});
    t.nodes[1].first_child = 0;  // 9 nodes but only the root is internal
    EXPECT_TRUE(contains(error_of(t), "node 5")) << error_of(t);
}

TEST(TreeRules, Depth) {
    TreeFile t;
    t.info.tree_depth = 1;
    t.nodes = TreeFile::bfs_tree({0, 1});  // nodes 5..8 are at level 2
    std::string e = error_of(t);
    EXPECT_TRUE(contains(e, "node 5 is at level 2, deeper than tree_depth 1")) << e;
    t.info.tree_depth = 2;
    expect_ok(t);

    // A chain 49 levels deep with tree_depth 48 (the maximum).
    t.info.tree_depth = 48;
    std::vector<std::uint32_t> split;
    for (std::uint32_t level = 0; level < 49; ++level)
        split.push_back(level == 0 ? 0 : 1 + 4 * (level - 1));
    t.nodes = TreeFile::bfs_tree(split);
    ASSERT_EQ(t.nodes.size(), 1u + 4 * 49);
    e = error_of(t);
    EXPECT_TRUE(contains(e, "is at level 49, deeper than the limit 48")) << e;
    split.pop_back();
    t.nodes = TreeFile::bfs_tree(split);
    TextureView v;
    expect_ok(t, &v);
    EXPECT_EQ(v.max_node_level, 48u);

    t.info.tree_depth = 49;
    EXPECT_TRUE(contains(error_of(t), "tree_depth 49 at byte"));
}

TEST(TreeRules, MeansAreFinite) {
    for (float bad :
         {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
          -std::numeric_limits<float>::infinity()}) {
        TreeFile t;
        t.nodes = TreeFile::bfs_tree({0});
        t.nodes[3].mean[2] = bad;
        EXPECT_TRUE(contains(error_of(t), "node 3: mean[2] at byte")) << bad;
    }
}

TEST(TreeRules, Payloads) {
    TreeFile t;
    t.nodes = TreeFile::bfs_tree({0});
    t.nodes[0].payload = make_payload(PayloadKind::raster, 0);
    EXPECT_TRUE(contains(error_of(t), "node 0: an internal node carries payload"));

    // A raster payload answers the whole unit texture (SPEC.md 3.2): only the root leaf may
    // carry one, whether or not an RSAT section is there.
    t.nodes = TreeFile::bfs_tree({0});
    t.nodes[2].payload = make_payload(PayloadKind::raster, 0);
    EXPECT_TRUE(contains(error_of(t), "node 2: raster payload on a node other than the root"));
    t.rsat = zero_rsat(1, 1, 4);
    EXPECT_TRUE(contains(error_of(t), "node 2: raster payload on a node other than the root"));

    t.rsat.clear();
    t.info.kind = std::uint32_t(TextureKind::raster);
    t.info.source_width = t.info.source_height = 1;
    t.info.tree_depth = 0;  // ceil(log2(1)): INFO and RSAT state the depth both
    t.nodes = TreeFile::bfs_tree({});
    t.nodes[0].payload = make_payload(PayloadKind::raster, 0);
    EXPECT_TRUE(contains(error_of(t), "raster payload but the file has no RSAT section"));
    t.rsat = zero_rsat(1, 1, 4);
    TextureView v;
    expect_ok(t, &v);
    EXPECT_NE(v.raster, nullptr);

    t.nodes[0].payload = make_payload(PayloadKind::raster, 1);
    EXPECT_TRUE(contains(error_of(t), "node 0: raster payload index 1"));
    // An RSAT section that no payload uses, and a raster payload in a file of kind vector.
    t.nodes[0].payload = 0;
    EXPECT_TRUE(contains(error_of(t), "RSAT section")) << error_of(t);
    t.nodes[0].payload = make_payload(PayloadKind::raster, 0);
    t.info.kind = std::uint32_t(TextureKind::vector);
    EXPECT_TRUE(contains(error_of(t), "kind 2 but the tree carries a raster payload"));
    t.info.kind = std::uint32_t(TextureKind::raster);
    // Vector and unknown kinds, on a leaf below the root.
    t.rsat.clear();
    t.info.tree_depth = 8;
    t.nodes = TreeFile::bfs_tree({0});
    t.nodes[2].payload = make_payload(PayloadKind::vector, 0);
    std::string e = error_of(t);
    EXPECT_TRUE(contains(e, "vector payload but the file has no VGEO section")) << e;
    t.nodes[2].payload = make_payload(PayloadKind(4), 0);  // 3 is RBLK (SPEC.md 3.6)
    EXPECT_TRUE(contains(error_of(t), "unknown payload kind 4"));
}

TEST(TreeRules, RasterSatRecord) {
    TreeFile t;
    t.info.kind = 1;
    t.info.tree_depth = 3;
    t.info.source_width = 5;
    t.info.source_height = 7;
    t.info.source_channels = 3;  // RGB, no alpha: what a 3-channel table stores
    t.info.source_alpha = 0;
    t.nodes[0].payload = make_payload(PayloadKind::raster, 0);
    t.rsat = zero_rsat(5, 7, 3);
    expect_ok(t);

    t.rsat.push_back(0);  // size mismatch by one byte
    EXPECT_TRUE(contains(error_of(t), "a 5x7x3 table needs"));
    t.rsat.resize(t.rsat.size() - 9);  // and short by 8
    EXPECT_TRUE(contains(error_of(t), "a 5x7x3 table needs"));
    t.rsat.resize(40);  // shorter than the record
    EXPECT_TRUE(contains(error_of(t), "smaller than the 64-byte record"));

    struct Case {
        std::uint32_t w, h, c;
        std::int32_t s;
        const char* expect;
    };
    for (const Case& c : {Case{0, 7, 3, 10, "width 0"}, Case{65537, 1, 1, 10, "width 65537"},
                          Case{5, 0, 3, 10, "height 0"}, Case{5, 7, 0, 10, "channels 0"},
                          Case{5, 7, 5, 10, "channels 5"}, Case{5, 7, 3, -1, "fraction_bits -1"},
                          Case{5, 7, 3, 41, "fraction_bits 41"}}) {
        Bytes r = zero_rsat(1, 1, 1);
        RasterSatRecord rec{};
        rec.width = c.w;
        rec.height = c.h;
        rec.channels = c.c;
        rec.fraction_bits = c.s;
        std::memcpy(r.data(), &rec, sizeof rec);
        t.rsat = r;
        EXPECT_TRUE(contains(error_of(t), c.expect)) << c.expect;
    }
    // Extremes that are valid.
    t.rsat = zero_rsat(5, 7, 3, 0);
    expect_ok(t);
    t.rsat = zero_rsat(5, 7, 3, 40);
    expect_ok(t);
    // The raster's size must agree with INFO's.
    t.rsat = zero_rsat(7, 5, 3);
    EXPECT_TRUE(contains(error_of(t), "does not match the RSAT table's 7x5"));
}

TEST(TreeRules, InfoRecord) {
    TreeFile t;
    t.info.kind = 3;
    EXPECT_TRUE(contains(error_of(t), "kind 3"));
    t = TreeFile();
    t.fill_counts = false;
    t.info.node_count = 2;
    t.info.leaf_count = 1;
    EXPECT_TRUE(contains(error_of(t), "node_count 2 does not match"));
    t.info.node_count = 1;
    t.info.leaf_count = 0;
    EXPECT_TRUE(contains(error_of(t), "leaf_count 0 does not match"));
    t = TreeFile();
    t.name = std::string(4097, 'n');
    EXPECT_TRUE(contains(error_of(t), "name_length 4097"));
    t.name = std::string(4096, 'n');
    expect_ok(t);
    t = TreeFile();
    t.generator = std::string(257, 'g');
    EXPECT_TRUE(contains(error_of(t), "generator_length 257"));
    t = TreeFile();
    t.info.source_channels = 0;
    EXPECT_TRUE(contains(error_of(t), "source_channels 0"));
    t = TreeFile();
    t.info.source_format = 9;
    EXPECT_TRUE(contains(error_of(t), "source_format 9"));
    t = TreeFile();
    t.info.source_transfer = 0;
    EXPECT_TRUE(contains(error_of(t), "source_transfer 0"));
    t = TreeFile();
    t.info.source_alpha = 3;
    EXPECT_TRUE(contains(error_of(t), "source_alpha 3"));

    // Lengths that disagree with the section size.
    t = TreeFile();
    Bytes f = t.build();
    const SectionEntry e = entry(f, *find_section(f, TAG_INFO));
    store<std::uint32_t>(f, e.offset + 68, 3);  // name_length 3 (is 10)
    refresh_checksums(f);
    EXPECT_TRUE(contains(read_error(f), "but 128 + name_length 3"));
    // Strings come back as views of the right bytes.
    t = TreeFile();
    t.name = "brick.png";
    t.generator = "areal-pack 0.1.0";
    TextureView v;
    AlignedCopy keep;
    expect_ok(t, &v, &keep);
    EXPECT_EQ(v.source_name, "brick.png");
    EXPECT_EQ(v.generator, "areal-pack 0.1.0");
}

}  // namespace
}  // namespace areal::format::test
