// Assembles a packed texture from an in-memory tree (formats/SPEC.md 3.1, 3.2, NMEA): the
// packers hand over INFO fields, a recursive tree and their payload sections; the builder
// lays the tree out breadth-first with forward-only children, counts nodes and leaves, writes
// TREE (f32 means) and, for trees of more than one node, NMEA (the same means in double), and
// returns the bytes or writes them atomically through writer.hpp. Deterministic: the bytes
// depend only on what is handed over.
#pragma once

#include <areal/format/layout.hpp>
#include <areal/format/writer.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace areal::format {

/// One classification square of the tree being built.
struct BuildNode {
    /// The exact mean colour of the square (linear premultiplied RGBA), in double: written
    /// as is to NMEA and rounded to f32 for TREE.
    double mean[4] = {0, 0, 0, 0};
    /// Leaves only: 0 (uniform leaf) or kind << 28 | index (make_payload).
    std::uint32_t payload = 0;
    /// Empty for a leaf, else exactly four, in the order of SPEC.md 1.3 (c = cy * 2 + cx).
    std::vector<BuildNode> children;
};

/// INFO as the packer knows it. The builder fills in node_count, leaf_count, name_length and
/// generator_length, and raises tree_depth to the deepest node's level if the tree is deeper.
struct BuildInfo {
    InfoRecord record{};
    std::string source_name;  ///< truncated to MAX_NAME_LENGTH bytes
    std::string generator;    ///< truncated to MAX_GENERATOR_LENGTH bytes
};

/// NMEA, node means in double (PLAN Contract 3): this record, then node_count x f64[4] in
/// TREE order.
inline constexpr std::uint32_t TAG_NMEA_BUILDER = make_tag('N', 'M', 'E', 'A');
struct NodeMeansRecord {
    std::uint32_t node_count;
    std::uint32_t reserved[3];
};
static_assert(sizeof(NodeMeansRecord) == 16);

class TextureBuilder {
  public:
    /// Lays the tree out. Throws std::invalid_argument for a malformed tree (a node with
    /// other than 0 or 4 children, a payload on an internal node, a non-finite mean, a node
    /// deeper than MAX_TREE_DEPTH, more than 2^32 - 1 nodes): a programming error of the
    /// packer, not bad input.
    TextureBuilder(const BuildInfo& info, const BuildNode& root);

    /// Adds a payload or extra section (RSAT, VGEO, META, ...), after INFO, TREE and NMEA in
    /// the file. The bytes are not copied: they must outlive bytes() / write_atomic().
    void add_section(std::uint32_t tag, const void* data, std::size_t size);

    std::uint32_t node_count() const { return m_node_count; }
    std::uint32_t leaf_count() const { return m_leaf_count; }
    std::uint32_t tree_depth() const { return m_info.tree_depth; }

    /// The sections in file order (INFO, TREE, NMEA when more than one node, then the added).
    std::vector<SectionSpan> sections() const;
    /// The size of the file bytes() would return.
    std::uint64_t file_size() const;
    /// The whole file in memory.
    std::vector<std::uint8_t> bytes() const;
    /// write_file_atomic() of the same bytes: false and *error on failure, nothing left.
    bool write_atomic(const std::string& path, std::string* error, bool sync = false) const;

  private:
    InfoRecord m_info{};
    std::vector<std::uint8_t> m_info_bytes, m_tree_bytes, m_means_bytes;
    std::vector<SectionSpan> m_extra;
    std::uint32_t m_node_count = 0, m_leaf_count = 0;
};

}  // namespace areal::format
