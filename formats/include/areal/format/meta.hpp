// The META section (formats/SPEC.md 3.4): free key/value metadata, UTF-8, in canonical order.
//
// The reader side (check_meta_section, meta_entry, find_section) is dependency- and
// allocation-free apart from the error message, like the rest of the reader; encode_meta is
// for writers.
#pragma once

#include <areal/format/layout.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace areal::format {

inline constexpr std::uint32_t TAG_META = make_tag('M', 'E', 'T', 'A');
inline constexpr std::uint32_t MAX_META_ENTRIES = 64;
inline constexpr std::uint32_t MAX_META_KEY_LENGTH = 64;
inline constexpr std::uint32_t MAX_META_VALUE_LENGTH = 4096;
inline constexpr std::uint32_t META_RECORD_SIZE = 16;  ///< {u32 entry_count; u32 reserved[3]}

struct MetaEntry {
    std::string_view key;
    std::string_view value;
};

/// Validates a META section's `size` bytes at `data` (file offset `offset`, for messages)
/// against every rule of SPEC.md 3.4. On failure sets *error to one line naming the entry
/// and byte offset and returns false.
bool check_meta_section(const std::uint8_t* data, std::uint64_t offset, std::uint64_t size,
                        std::string* error);

/// Entries of a section that passed check_meta_section.
std::uint32_t meta_entry_count(const std::uint8_t* data) noexcept;
/// Entry `index` (< meta_entry_count) of a validated section: an O(index) walk.
MetaEntry meta_entry(const std::uint8_t* data, std::uint32_t index) noexcept;

/// The section tagged `tag` of a file that read_texture() accepted: true and its bytes, or
/// false when the file has no such section.
bool find_section(const void* file, std::size_t file_size, std::uint32_t tag,
                  const std::uint8_t** data, std::uint64_t* size) noexcept;

/// A META section for `entries` (sorted by key here, so the caller's order does not matter).
/// Throws std::invalid_argument naming the offending key when an entry breaks SPEC.md 3.4
/// (the writer refuses what the reader would reject). An empty list gives an empty vector:
/// write no section at all.
std::vector<std::uint8_t> encode_meta(std::vector<std::pair<std::string, std::string>> entries);

}  // namespace areal::format
