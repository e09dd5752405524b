// TextureBuilder: breadth-first layout of an in-memory tree into TREE and NMEA (SPEC.md 3.2).
#include <areal/format/builder.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>

namespace areal::format {
namespace {

template <class T>
void put(std::vector<std::uint8_t>& out, std::size_t at, const T& value) {
    std::memcpy(out.data() + at, &value, sizeof value);
}

}  // namespace

TextureBuilder::TextureBuilder(const BuildInfo& info, const BuildNode& root) : m_info(info.record) {
    // Breadth-first order (SPEC.md 3.2): the m-th internal node's children are 1 + 4m .. 4 + 4m.
    // A queue of (node, level) in index order is that order by construction.
    std::vector<std::pair<const BuildNode*, std::uint32_t>> order;
    order.emplace_back(&root, 0u);
    std::uint32_t deepest = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const BuildNode& n = *order[i].first;
        const std::uint32_t level = order[i].second;
        deepest = std::max(deepest, level);
        if (level > MAX_TREE_DEPTH)
            throw std::invalid_argument("texture builder: node deeper than level " +
                                        std::to_string(MAX_TREE_DEPTH));
        for (double m : n.mean)
            if (!std::isfinite(m))
                throw std::invalid_argument("texture builder: node " + std::to_string(i) +
                                            " has a non-finite mean");
        if (n.children.empty()) continue;
        if (n.children.size() != 4)
            throw std::invalid_argument("texture builder: node " + std::to_string(i) + " has " +
                                        std::to_string(n.children.size()) +
                                        " children (must be 0 or 4)");
        if (n.payload != 0)
            throw std::invalid_argument("texture builder: internal node " + std::to_string(i) +
                                        " carries a payload");
        if (order.size() + 4 > std::numeric_limits<std::uint32_t>::max())
            throw std::invalid_argument("texture builder: more than 2^32 - 1 nodes");
        for (const BuildNode& c : n.children) order.emplace_back(&c, level + 1);
    }
    m_node_count = std::uint32_t(order.size());

    m_tree_bytes.assign(sizeof(TreeRecord) + sizeof(Node) * order.size(), 0);
    TreeRecord tr{};
    tr.node_count = m_node_count;
    put(m_tree_bytes, 0, tr);
    const bool with_means = m_node_count > 1;
    if (with_means) {
        m_means_bytes.assign(sizeof(NodeMeansRecord) + 32 * order.size(), 0);
        NodeMeansRecord mr{};
        mr.node_count = m_node_count;
        put(m_means_bytes, 0, mr);
    }
    std::uint32_t internal = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const BuildNode& n = *order[i].first;
        Node out{};
        for (int c = 0; c < 4; ++c) out.mean[c] = float(n.mean[c]);
        if (n.children.empty()) {
            ++m_leaf_count;
            out.payload = n.payload;
        } else {
            out.first_child = 1 + 4 * internal++;
        }
        put(m_tree_bytes, sizeof(TreeRecord) + sizeof(Node) * i, out);
        if (with_means) put(m_means_bytes, sizeof(NodeMeansRecord) + 32 * i, n.mean);
    }

    std::string name = info.source_name.substr(0, MAX_NAME_LENGTH);
    std::string generator = info.generator.substr(0, MAX_GENERATOR_LENGTH);
    m_info.node_count = m_node_count;
    m_info.leaf_count = m_leaf_count;
    m_info.tree_depth = std::max(m_info.tree_depth, deepest);
    m_info.name_length = std::uint32_t(name.size());
    m_info.generator_length = std::uint32_t(generator.size());
    m_info_bytes.assign(sizeof(InfoRecord) + name.size() + generator.size(), 0);
    put(m_info_bytes, 0, m_info);
    std::memcpy(m_info_bytes.data() + sizeof(InfoRecord), name.data(), name.size());
    std::memcpy(m_info_bytes.data() + sizeof(InfoRecord) + name.size(), generator.data(),
                generator.size());
}

void TextureBuilder::add_section(std::uint32_t tag, const void* data, std::size_t size) {
    m_extra.push_back({tag, data, size});
}

std::vector<SectionSpan> TextureBuilder::sections() const {
    std::vector<SectionSpan> s{{TAG_INFO, m_info_bytes.data(), m_info_bytes.size()},
                               {TAG_TREE, m_tree_bytes.data(), m_tree_bytes.size()}};
    if (!m_means_bytes.empty())
        s.push_back({TAG_NMEA_BUILDER, m_means_bytes.data(), m_means_bytes.size()});
    s.insert(s.end(), m_extra.begin(), m_extra.end());
    return s;
}

std::uint64_t TextureBuilder::file_size() const { return assembled_size(sections()); }

std::vector<std::uint8_t> TextureBuilder::bytes() const { return assemble_file(sections()); }

bool TextureBuilder::write_atomic(const std::string& path, std::string* error, bool sync) const {
    return write_file_atomic(path, sections(), error, sync);
}

}  // namespace areal::format
