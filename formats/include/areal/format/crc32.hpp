// CRC-32 (ISO-HDLC: the zlib/PNG polynomial 0xEDB88320, reflected, init and xorout ~0).
#pragma once

#include <cstddef>
#include <cstdint>

namespace areal::format {

/// CRC-32 of `size` bytes, continuing from `crc` (pass the previous result to chain; 0 starts).
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0) noexcept;

/// The CRC-32 of the concatenation A+B from crc_a = crc32(A), crc_b = crc32(B) and B's
/// length (GF(2) matrix powers, O(log len_b)): lets a long buffer be checksummed in
/// parallel pieces and combined in order, with the same result as one pass.
std::uint32_t crc32_combine(std::uint32_t crc_a, std::uint32_t crc_b, std::uint64_t len_b) noexcept;

/// The header_crc32 of SPEC.md 2.1: CRC-32 of the 64-byte header `header` with its
/// header_crc32 field (bytes 44..47) taken as zero, followed by `table_size` bytes of section
/// table at `table`.
std::uint32_t header_crc32(const void* header, const void* table, std::size_t table_size) noexcept;

}  // namespace areal::format
