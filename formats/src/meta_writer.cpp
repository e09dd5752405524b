// Writes a META section (formats/SPEC.md 3.4). The writer checks its own output with the
// reader's validator, so it can never produce what a reader rejects.
#include <areal/format/meta.hpp>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace areal::format {

std::vector<std::uint8_t> encode_meta(std::vector<std::pair<std::string, std::string>> entries) {
    if (entries.empty()) return {};
    // Canonical order: the bytes do not depend on the order a caller collected the pairs in.
    std::sort(entries.begin(), entries.end());
    std::vector<std::uint8_t> out(META_RECORD_SIZE, 0);
    const auto put_u32 = [&out](std::size_t value) {
        const auto v = std::uint32_t(value);
        std::uint8_t b[4];
        std::memcpy(b, &v, 4);
        out.insert(out.end(), b, b + 4);
    };
    for (const auto& [key, value] : entries) {
        if (key.size() > MAX_META_KEY_LENGTH || value.size() > MAX_META_VALUE_LENGTH)
            throw std::invalid_argument("META entry '" + key.substr(0, 80) + "' is too long");
        put_u32(key.size());
        put_u32(value.size());
        out.insert(out.end(), key.begin(), key.end());
        out.insert(out.end(), value.begin(), value.end());
    }
    const auto count = std::uint32_t(entries.size());
    std::memcpy(out.data(), &count, 4);
    std::string error;
    if (!check_meta_section(out.data(), 0, out.size(), &error))
        throw std::invalid_argument("cannot write metadata: " + error);
    return out;
}

}  // namespace areal::format
