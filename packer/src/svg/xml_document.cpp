#include "xml_document.hpp"

#include <algorithm>

#include "svg_error.hpp"

namespace areal::packer::svg {

XmlDocument::XmlDocument(const std::string& text) {
    m_line_starts.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') m_line_starts.push_back(i + 1);
    // parse_default keeps offsets into the source buffer (no in-place modification); no
    // parse_doctype, so a DOCTYPE is skipped without its internal subset being honoured.
    const pugi::xml_parse_result r =
        m_doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!r) {
        throw SvgError(line_of_offset(r.offset), "malformed XML at column " +
                                                     std::to_string(column_of_offset(r.offset)) +
                                                     ": " + r.description());
    }
    if (!root()) throw SvgError(1, "no root element");
}

std::uint32_t XmlDocument::line_of_offset(std::ptrdiff_t offset) const {
    const std::size_t o = offset < 0 ? 0 : std::size_t(offset);
    const auto it = std::upper_bound(m_line_starts.begin(), m_line_starts.end(), o);
    return std::uint32_t(it - m_line_starts.begin());
}

std::uint32_t XmlDocument::column_of_offset(std::ptrdiff_t offset) const {
    const std::size_t o = offset < 0 ? 0 : std::size_t(offset);
    const std::uint32_t line = line_of_offset(offset);
    return std::uint32_t(o - m_line_starts[line - 1] + 1);
}

std::uint32_t XmlDocument::line_of(const pugi::xml_node& node) const {
    return line_of_offset(node.offset_debug());
}

std::string svg_local_name(const pugi::xml_node& node) {
    const std::string name = node.name();
    const std::size_t colon = name.find(':');
    if (colon == std::string::npos) return name;
    if (name.compare(0, colon, "svg") == 0) return name.substr(colon + 1);
    return std::string();
}

}  // namespace areal::packer::svg
