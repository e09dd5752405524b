// Writer for packed textures: lays out the header, section table, alignment padding and
// CRCs of formats/SPEC.md, and writes atomically. Used by the packer (and by tests that
// need hand-made files); the runtime never links it.
#pragma once

#include <areal/format/layout.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace areal::format {

/// One section to write: its tag and bytes (not owned: they must outlive the write).
struct SectionSpan {
    std::uint32_t tag = 0;
    const void* data = nullptr;
    std::size_t size = 0;
};

/// Serialises the whole file into memory, sections in the order given, each 64-aligned.
std::vector<std::uint8_t> assemble_file(const std::vector<SectionSpan>& sections);

/// Writes the same bytes assemble_file would, streaming, to a temporary file beside `path`,
/// flushes it and renames it over `path`. On any failure removes the temporary file, leaves
/// `path` untouched, sets *error to one line and returns false.
bool write_file_atomic(const std::string& path, const std::vector<SectionSpan>& sections,
                       std::string* error);

}  // namespace areal::format
