// CRC-32 (ISO-HDLC: the zlib/PNG polynomial 0xEDB88320, reflected, init and xorout ~0).
#pragma once

#include <cstddef>
#include <cstdint>

namespace areal::format {

/// CRC-32 of `size` bytes, continuing from `crc` (pass the previous result to chain; 0 starts).
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0) noexcept;

}  // namespace areal::format
