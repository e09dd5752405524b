// META section validation (formats/SPEC.md 3.4), called from read_texture() for a file that
// carries one. Every byte is hostile: lengths are checked against what is left before they
// are used, so no sum can overflow and nothing is read past the section.
#include <areal/format/meta.hpp>
#include "reader_fail.hpp"

#include <areal/format/layout.hpp>

#include <cinttypes>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace areal::format {
namespace {

using detail::fail;  // reader_fail.hpp

std::uint32_t load_u32(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

bool is_key_char(std::uint8_t c, bool first) {
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) return true;
    return !first && (c == '.' || c == '_' || c == '-');
}

/// Length of the valid UTF-8 scalar (no overlong form, no surrogate, <= U+10FFFF, no C0
/// control or DEL) starting at p[0] with n > 0 bytes left, or 0 if there is none.
std::size_t utf8_scalar(const std::uint8_t* p, std::size_t n) {
    const std::uint8_t b0 = p[0];
    if (b0 < 0x80) return (b0 >= 0x20 && b0 != 0x7F) ? 1 : 0;
    std::size_t len;
    std::uint32_t cp, min;
    if ((b0 & 0xE0) == 0xC0) len = 2, cp = b0 & 0x1Fu, min = 0x80;
    else if ((b0 & 0xF0) == 0xE0) len = 3, cp = b0 & 0x0Fu, min = 0x800;
    else if ((b0 & 0xF8) == 0xF0) len = 4, cp = b0 & 0x07u, min = 0x10000;
    else return 0;
    if (n < len) return 0;
    for (std::size_t k = 1; k < len; ++k) {
        if ((p[k] & 0xC0) != 0x80) return 0;
        cp = (cp << 6) | (p[k] & 0x3Fu);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
    return len;
}

}  // namespace

bool check_meta_section(const std::uint8_t* data, std::uint64_t offset, std::uint64_t size,
                        std::string* error) {
    const unsigned long long at = offset;
    if (size < META_RECORD_SIZE)
        return fail(error,
                    "META section (offset %llu): size %llu is smaller than the %u-byte record", at,
                    (unsigned long long)size, unsigned(META_RECORD_SIZE));
    const std::uint32_t count = load_u32(data);
    for (int k = 1; k < 4; ++k)
        if (load_u32(data + 4 * k) != 0)
            return fail(error, "META section (offset %llu): reserved word at byte %llu is not zero",
                        at, at + 4ull * unsigned(k));
    if (count > MAX_META_ENTRIES)
        return fail(error, "META section (offset %llu): entry_count %" PRIu32 " exceeds %" PRIu32,
                    at, count, MAX_META_ENTRIES);
    std::uint64_t pos = META_RECORD_SIZE;
    std::string_view previous;
    for (std::uint32_t i = 0; i < count; ++i) {
        const unsigned long long entry_at = at + pos;
        if (size - pos < 8)
            return fail(error,
                        "META section (offset %llu): entry %" PRIu32
                        " at byte %llu: the section ends inside its lengths",
                        at, i, entry_at);
        const std::uint32_t key_length = load_u32(data + pos);
        const std::uint32_t value_length = load_u32(data + pos + 4);
        if (key_length < 1 || key_length > MAX_META_KEY_LENGTH)
            return fail(error,
                        "META section (offset %llu): entry %" PRIu32
                        " at byte %llu: key_length %" PRIu32 " is not 1..%" PRIu32,
                        at, i, entry_at, key_length, MAX_META_KEY_LENGTH);
        if (value_length > MAX_META_VALUE_LENGTH)
            return fail(error,
                        "META section (offset %llu): entry %" PRIu32
                        " at byte %llu: value_length %" PRIu32 " exceeds %" PRIu32,
                        at, i, entry_at, value_length, MAX_META_VALUE_LENGTH);
        pos += 8;
        if (size - pos < std::uint64_t(key_length) + value_length)
            return fail(error,
                        "META section (offset %llu): entry %" PRIu32
                        " at byte %llu: key and value (%" PRIu32 " + %" PRIu32
                        " bytes) run past the section's end",
                        at, i, entry_at, key_length, value_length);
        const std::uint8_t* key = data + pos;
        for (std::uint32_t k = 0; k < key_length; ++k)
            if (!is_key_char(key[k], k == 0))
                return fail(error,
                            "META section (offset %llu): entry %" PRIu32
                            ": key byte 0x%02X at byte %llu is not allowed (keys are [a-z0-9] "
                            "then [a-z0-9._-])",
                            at, i, unsigned(key[k]), at + pos + k);
        const std::string_view key_text(reinterpret_cast<const char*>(key), key_length);
        if (i > 0 && !(previous < key_text))
            return fail(error,
                        "META section (offset %llu): entry %" PRIu32
                        " at byte %llu: key '%.*s' is not after '%.*s' (keys are unique and in "
                        "ascending byte order)",
                        at, i, entry_at, int(key_text.size()), key_text.data(),
                        int(previous.size()), previous.data());
        previous = key_text;
        pos += key_length;
        const std::uint8_t* value = data + pos;
        for (std::uint32_t k = 0; k < value_length;) {
            const std::size_t len = utf8_scalar(value + k, value_length - k);
            if (len == 0)
                return fail(error,
                            "META section (offset %llu): entry %" PRIu32
                            " ('%.*s'): value byte 0x%02X at byte %llu is not printable UTF-8",
                            at, i, int(key_text.size()), key_text.data(), unsigned(value[k]),
                            at + pos + k);
            k += std::uint32_t(len);
        }
        pos += value_length;
    }
    if (pos != size)
        return fail(
            error, "META section (offset %llu): size %llu, but its %" PRIu32 " entries end at %llu",
            at, (unsigned long long)size, count, (unsigned long long)pos);
    return true;
}

std::uint32_t meta_entry_count(const std::uint8_t* data) noexcept { return load_u32(data); }

MetaEntry meta_entry(const std::uint8_t* data, std::uint32_t index) noexcept {
    std::uint64_t pos = META_RECORD_SIZE;
    for (std::uint32_t i = 0;; ++i) {
        const std::uint32_t key_length = load_u32(data + pos);
        const std::uint32_t value_length = load_u32(data + pos + 4);
        if (i == index) {
            const char* key = reinterpret_cast<const char*>(data + pos + 8);
            return {std::string_view(key, key_length),
                    std::string_view(key + key_length, value_length)};
        }
        pos += 8ull + key_length + value_length;
    }
}

bool find_section(const void* file, std::size_t file_size, std::uint32_t tag,
                  const std::uint8_t** data, std::uint64_t* size) noexcept {
    const auto* bytes = static_cast<const std::uint8_t*>(file);
    if (file_size < sizeof(FileHeader)) return false;
    FileHeader h;
    std::memcpy(&h, bytes, sizeof h);
    for (std::uint32_t i = 0; i < h.section_count; ++i) {
        SectionEntry e;
        std::memcpy(&e, bytes + h.section_table_offset + sizeof(SectionEntry) * i, sizeof e);
        if (e.tag == tag) {
            *data = bytes + e.offset;
            *size = e.size;
            return true;
        }
    }
    return false;
}

}  // namespace areal::format
