// CRC-32 (ISO-HDLC), slicing-by-8.
//
// Raster tables run to hundreds of megabytes and both the writer and the reader (at open)
// checksum every byte, so the byte-at-a-time loop (~0.5 GB/s) would dominate opening a file;
// slicing-by-8 processes eight bytes per step with eight 256-entry tables (~2-3 GB/s).
#include <areal/format/crc32.hpp>

#include <array>
#include <cstring>

namespace areal::format {
namespace {

constexpr std::uint32_t POLYNOMIAL = 0xEDB88320u;  // reflected 0x04C11DB7

using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

constexpr Tables make_tables() {
    Tables t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? (POLYNOMIAL ^ (c >> 1)) : (c >> 1);
        t[0][i] = c;
    }
    // t[k][i] is the CRC of byte i followed by k zero bytes.
    for (std::size_t k = 1; k < 8; ++k)
        for (std::size_t i = 0; i < 256; ++i)
            t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFFu];
    return t;
}

constexpr Tables TABLES = make_tables();

}  // namespace

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) noexcept {
    const auto* p = static_cast<const std::uint8_t*>(data);
    std::uint32_t c = ~crc;
    // Byte steps until p is 8-aligned, so the word loads below are aligned.
    while (size > 0 && (reinterpret_cast<std::uintptr_t>(p) & 7u) != 0) {
        c = TABLES[0][(c ^ *p++) & 0xFFu] ^ (c >> 8);
        --size;
    }
    while (size >= 8) {
        // The format is little-endian and so are all supported hosts; assemble the words from
        // bytes anyway so the code is correct on any host (compilers turn this into one load).
        std::uint32_t lo = std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) |
                           (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24);
        std::uint32_t hi = std::uint32_t(p[4]) | (std::uint32_t(p[5]) << 8) |
                           (std::uint32_t(p[6]) << 16) | (std::uint32_t(p[7]) << 24);
        lo ^= c;
        c = TABLES[7][lo & 0xFFu] ^ TABLES[6][(lo >> 8) & 0xFFu] ^ TABLES[5][(lo >> 16) & 0xFFu] ^
            TABLES[4][lo >> 24] ^ TABLES[3][hi & 0xFFu] ^ TABLES[2][(hi >> 8) & 0xFFu] ^
            TABLES[1][(hi >> 16) & 0xFFu] ^ TABLES[0][hi >> 24];
        p += 8;
        size -= 8;
    }
    while (size > 0) {
        c = TABLES[0][(c ^ *p++) & 0xFFu] ^ (c >> 8);
        --size;
    }
    return ~c;
}

}  // namespace areal::format

namespace areal::format {

std::uint32_t header_crc32(const void* header, const void* table, std::size_t table_size) noexcept {
    // The field sits at bytes 44..47 of the header (layout.hpp asserts the offset).
    static const std::uint8_t ZERO[4] = {0, 0, 0, 0};
    const auto* h = static_cast<const std::uint8_t*>(header);
    std::uint32_t c = crc32(h, 44);
    c = crc32(ZERO, 4, c);
    c = crc32(h + 48, 16, c);
    return crc32(table, table_size, c);
}

}  // namespace areal::format

namespace areal::format {
namespace {

/// Multiplies the 32x32 GF(2) matrix `mat` (column n = image of bit n) by `vec`.
std::uint32_t gf2_times(const std::uint32_t* mat, std::uint32_t vec) {
    std::uint32_t sum = 0;
    for (int i = 0; vec != 0; ++i, vec >>= 1)
        if (vec & 1u) sum ^= mat[i];
    return sum;
}

void gf2_square(std::uint32_t* square, const std::uint32_t* mat) {
    for (int n = 0; n < 32; ++n) square[n] = gf2_times(mat, mat[n]);
}

}  // namespace

std::uint32_t crc32_combine(std::uint32_t crc_a, std::uint32_t crc_b,
                            std::uint64_t len_b) noexcept {
    // Appending len_b zero bytes to A advances its (pre- and post-conditioned) CRC register
    // by a linear map; crc(A+B) = zeros^len_b(crc(A)) ^ crc(B). The map for one zero bit is
    // the reflected shift-and-reduce; square it up to the bits of len_b (in bytes).
    if (len_b == 0) return crc_a;
    std::uint32_t odd[32], even[32];
    odd[0] = POLYNOMIAL;
    for (int n = 1; n < 32; ++n) odd[n] = 1u << (n - 1);
    gf2_square(even, odd);  // two zero bits
    gf2_square(odd, even);  // four zero bits
    do {
        gf2_square(even, odd);  // first pass: one zero byte
        if (len_b & 1u) crc_a = gf2_times(even, crc_a);
        len_b >>= 1;
        if (len_b == 0) break;
        gf2_square(odd, even);
        if (len_b & 1u) crc_a = gf2_times(odd, crc_a);
        len_b >>= 1;
    } while (len_b != 0);
    return crc_a ^ crc_b;
}

}  // namespace areal::format
