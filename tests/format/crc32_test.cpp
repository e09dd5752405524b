// CRC-32 against the published check value and an independent bitwise implementation.
#include <areal/format/crc32.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace {

/// The textbook bit-at-a-time CRC-32 (ISO-HDLC), independent of the table code under test.
std::uint32_t bitwise_crc(const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
}

TEST(Crc32, CheckValue) {
    // The CRC catalogue's check value for CRC-32/ISO-HDLC over "123456789".
    const char* s = "123456789";
    EXPECT_EQ(areal::format::crc32(s, 9), 0xCBF43926u);
    EXPECT_EQ(areal::format::crc32(s, 0), 0u);
}

TEST(Crc32, MatchesBitwiseAtEveryAlignmentAndLength) {
    std::mt19937 rng(7);
    std::vector<std::uint8_t> buf(300);
    for (auto& b : buf) b = std::uint8_t(rng());
    for (std::size_t start = 0; start < 16; ++start)
        for (std::size_t len = 0; len + start <= buf.size(); len += 7)
            ASSERT_EQ(areal::format::crc32(buf.data() + start, len),
                      bitwise_crc(buf.data() + start, len))
                << "start " << start << " len " << len;
}

TEST(Crc32, Chains) {
    std::vector<std::uint8_t> buf(1000);
    for (std::size_t i = 0; i < buf.size(); ++i) buf[i] = std::uint8_t(i * 31 + 7);
    for (std::size_t cut : {0, 1, 5, 8, 333, 999, 1000}) {
        std::uint32_t c = areal::format::crc32(buf.data(), cut);
        c = areal::format::crc32(buf.data() + cut, buf.size() - cut, c);
        EXPECT_EQ(c, bitwise_crc(buf.data(), buf.size())) << cut;
    }
}

}  // namespace

#include <areal/format/writer.hpp>

namespace {

TEST(Crc32, CombineEqualsOnePass) {
    std::mt19937 rng(3);
    std::vector<std::uint8_t> buf(5000);
    for (auto& b : buf) b = std::uint8_t(rng());
    for (std::size_t cut : {0, 1, 7, 64, 2500, 4999, 5000}) {
        const std::uint32_t a = areal::format::crc32(buf.data(), cut);
        const std::uint32_t b = areal::format::crc32(buf.data() + cut, buf.size() - cut);
        EXPECT_EQ(areal::format::crc32_combine(a, b, buf.size() - cut),
                  bitwise_crc(buf.data(), buf.size()))
            << cut;
    }
}

TEST(Crc32, ParallelEqualsSerialAtAnyThreadCount) {
    // Above the 8 MiB serial threshold, with an odd length so pieces are uneven.
    std::vector<std::uint8_t> buf((std::size_t(21) << 20) + 12345);
    std::uint32_t x = 1;
    for (auto& b : buf) b = std::uint8_t((x = x * 1103515245u + 12345u) >> 24);
    const std::uint32_t serial = areal::format::crc32(buf.data(), buf.size());
    for (unsigned threads : {0u, 1u, 2u, 3u, 7u})
        EXPECT_EQ(areal::format::crc32_parallel(buf.data(), buf.size(), threads), serial)
            << threads;
    EXPECT_EQ(areal::format::crc32_parallel(buf.data(), 1000, 4),
              areal::format::crc32(buf.data(), 1000));
}

}  // namespace
