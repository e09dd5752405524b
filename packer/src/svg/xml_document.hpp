// The XML layer: pugixml over the source text, with byte offsets turned into line numbers
// for messages. pugixml expands only the five predefined entities and character
// references (no DTD entities), so the XML billion-laughs attack has nothing to expand.
#pragma once

#include <pugixml.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace areal::packer::svg {

class XmlDocument {
  public:
    /// Parses `text`; throws SvgError(line, what) with pugixml's description on malformed
    /// XML (the column is part of the message).
    explicit XmlDocument(const std::string& text);
    pugi::xml_node root() const { return m_doc.document_element(); }
    /// 1-based line of a node's start in the source.
    std::uint32_t line_of(const pugi::xml_node& node) const;
    std::uint32_t line_of_offset(std::ptrdiff_t offset) const;
    std::uint32_t column_of_offset(std::ptrdiff_t offset) const;

  private:
    pugi::xml_document m_doc;
    std::vector<std::size_t> m_line_starts;  // byte offset of each line's first character
};

/// The element's name without an "svg:" prefix; empty for foreign-namespace elements
/// ("inkscape:foo"), which SVG renders nothing for.
std::string svg_local_name(const pugi::xml_node& node);

}  // namespace areal::packer::svg
