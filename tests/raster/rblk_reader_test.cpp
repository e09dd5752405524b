// Validation of the RBLK section (formats/SPEC.md 3.6): good sections pass, every truncation
// fails, every structural field's corruption fails with a message naming RBLK, and any
// mutation the checks accept still gives a view whose queries stay inside the section
// (run under AddressSanitizer in the asan preset to make "inside" observable).
#include "blocked_test_util.hpp"

#include <areal/format/rblk_reader.hpp>

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace areal::test {
namespace {

namespace fmt = areal::format;

bool check(const Section& s, std::string* error) {
    return fmt::check_rblk(s.data(), s.size, 4096, error);
}

/// Queries a section that passed the checks everywhere; must not crash or read outside.
void exercise(const Section& s, std::mt19937_64& rng) {
    const detail::RasterBlocked rb = s.view();
    if (!rb.valid()) return;
    for (int k = 0; k < 50; ++k) {
        const double a = double(rng() % 1000) / 1000.0, b = double(rng() % 1000) / 1000.0;
        const double c = double(rng() % 1000) / 1000.0, d = double(rng() % 1000) / 1000.0;
        const Rgba x =
            rb.integrate({std::min(a, b), std::min(c, d), std::max(a, b), std::max(c, d)});
        (void)x;
        std::int64_t row[4];
        rb.row_prefix(int(rng() % 40), int(rng() % 40), row);
    }
}

TEST(RblkReader, GoodSectionsPass) {
    for (const int c : {1, 2, 3, 4}) {
        const Section s(build(random_image(37, 23, c, 1)).section);
        std::string error;
        EXPECT_TRUE(check(s, &error)) << error;
    }
    Image flat{40, 40, 3, std::vector<double>(40 * 40 * 3, 0.5)};
    std::vector<std::uint8_t> present(9, 0);
    present[4] = 1;
    const Section s(build(flat, {}, present).section);
    std::string error;
    EXPECT_TRUE(check(s, &error)) << error;
    EXPECT_TRUE(fmt::rblk_covers(s.data(), 16, 16, 32, 32));
    EXPECT_FALSE(fmt::rblk_covers(s.data(), 15, 16, 32, 32));
}

TEST(RblkReader, EveryTruncationFails) {
    const std::vector<std::uint8_t> bytes = build(random_image(37, 23, 4, 2)).section;
    for (std::size_t n = 0; n < bytes.size(); n += (n < 200 ? 1 : 13)) {
        const Section s(
            std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + std::ptrdiff_t(n)));
        std::string error;
        EXPECT_FALSE(check(s, &error)) << "size " << n;
        EXPECT_NE(error.find("RBLK"), std::string::npos) << error;
    }
}

/// Every byte of the record, directory and block headers flipped in turn: rejected, or (a
/// value field) accepted with a view that stays in bounds. Both block layouts (SPEC.md
/// 3.6.2: bit-packed predictors, and the first files' i64 arrays).
class RblkLayouts : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(RblkLayouts, MutationsAreRejectedOrHarmless) {
    packer::BlockedGrid grid;
    grid.layout = GetParam();
    const std::vector<std::uint8_t> bytes = build(random_image(37, 23, 3, 3), grid).section;
    std::mt19937_64 rng(17);
    int rejected = 0, accepted = 0;
    for (std::size_t at = 0; at < bytes.size(); at += (at < 400 ? 1 : 7)) {
        for (const std::uint8_t mask :
             {std::uint8_t(0x01), std::uint8_t(0x80), std::uint8_t(0xFF)}) {
            std::vector<std::uint8_t> m = bytes;
            m[at] ^= mask;
            const Section s(m);
            std::string error;
            if (check(s, &error)) {
                ++accepted;
                exercise(s, rng);
            } else {
                ++rejected;
                EXPECT_NE(error.find("RBLK"), std::string::npos) << error;
            }
        }
    }
    std::printf("mutations: %d rejected, %d accepted (value fields)\n", rejected, accepted);
    EXPECT_GT(rejected, 0);
}

INSTANTIATE_TEST_SUITE_P(BothLayouts, RblkLayouts,
                         ::testing::Values(fmt::RBLK_LAYOUT_PACKED, fmt::RBLK_LAYOUT_WORDS));

/// Layout 1's own fields: the record's layout number, predictor widths (used channels
/// 1..57, unused 0) and the zero bits after the predictor fields; a layout-0 section that
/// claims layout 1 (its widths are 0) and a layout-1 section read as layout 0 (widths not 0).
TEST(RblkReader, HostilePredictorFieldsFail) {
    // An image whose first block's predictor fields end inside a byte (5 sum(p) mod 8 != 0),
    // so that the padding check has bits to see.
    std::vector<std::uint8_t> bytes;
    const std::size_t h = 64 + 8 * 6;  // 37 x 23: 3 x 2 blocks; block 0 starts the data area
    for (std::uint64_t seed = 4; bytes.empty() && seed < 64; ++seed) {
        std::vector<std::uint8_t> b = build(random_image(37, 23, 2, seed)).section;
        if ((5 * (unsigned(b[h + 12]) + b[h + 13])) % 8 != 0) bytes = b;
    }
    ASSERT_FALSE(bytes.empty());
    auto mutated = [&](std::size_t at, std::uint64_t value, std::size_t width) {
        std::vector<std::uint8_t> m = bytes;
        std::memcpy(m.data() + at, &value, width);
        return Section(m);
    };
    std::string error;
    ASSERT_TRUE(check(Section(bytes), &error)) << error;
    EXPECT_FALSE(check(mutated(36, 2, 4), &error));
    EXPECT_NE(error.find("layout 2"), std::string::npos) << error;
    EXPECT_FALSE(check(mutated(36, 0, 4), &error)) << "layout 1 read as layout 0";
    EXPECT_FALSE(check(mutated(h + 12, 0, 1), &error));
    EXPECT_NE(error.find("predictor bits 0"), std::string::npos) << error;
    EXPECT_FALSE(check(mutated(h + 12, 58, 1), &error));
    EXPECT_FALSE(check(mutated(h + 13, 255, 1), &error));
    EXPECT_FALSE(check(mutated(h + 14, 3, 1), &error)) << "an unused channel's predictor width";
    const unsigned sum = unsigned(bytes[h + 12]) + bytes[h + 13];
    const std::size_t last = h + 16 + 8 * 2 + (5 * sum + 7) / 8 - 1;  // last predictor byte
    EXPECT_FALSE(check(mutated(last, std::uint64_t(bytes[last]) | 0x80u, 1), &error));
    EXPECT_NE(error.find("padding"), std::string::npos) << error;

    packer::BlockedGrid words;
    words.layout = fmt::RBLK_LAYOUT_WORDS;
    std::vector<std::uint8_t> old = build(random_image(37, 23, 2, 4), words).section;
    const std::uint32_t packed = fmt::RBLK_LAYOUT_PACKED;
    std::memcpy(old.data() + 36, &packed, 4);
    EXPECT_FALSE(check(Section(old), &error)) << "layout 0 read as layout 1";
}

TEST(RblkReader, HostileDirectoryAndWidthsFail) {
    const std::vector<std::uint8_t> bytes = build(random_image(37, 23, 2, 4)).section;
    auto mutated = [&](std::size_t at, std::uint64_t value, std::size_t width) {
        std::vector<std::uint8_t> m = bytes;
        std::memcpy(m.data() + at, &value, width);
        return Section(m);
    };
    std::string error;
    // Directory entry of block 1 pointing far away, at block 0, or absent with a count kept.
    EXPECT_FALSE(check(mutated(64 + 8, std::uint64_t(1) << 40, 8), &error));
    EXPECT_FALSE(check(mutated(64 + 8, 0, 8), &error));
    EXPECT_FALSE(check(mutated(64 + 8, fmt::RBLK_ABSENT, 8), &error));
    // Block 0's header (data area after 64 + 8 * 6): local bits 0 and 60, edge bits 57.
    const std::size_t h = 64 + 8 * 6;
    EXPECT_FALSE(check(mutated(h + 4, 0, 1), &error));
    EXPECT_FALSE(check(mutated(h + 4, 60, 1), &error));
    EXPECT_FALSE(check(mutated(h + 8, 57, 1), &error));
    EXPECT_FALSE(check(mutated(h + 0, 1, 1), &error)) << "a shift on the fixed grid";
    EXPECT_FALSE(check(mutated(h + 6, 3, 1), &error)) << "an unused channel's width";
    // Record: width, block side, grid, fraction bits, data_size.
    EXPECT_FALSE(check(mutated(0, 0, 4), &error));
    EXPECT_FALSE(check(mutated(12, 8, 4), &error));
    EXPECT_FALSE(check(mutated(20, 3, 4), &error));
    EXPECT_FALSE(check(mutated(16, 17, 4), &error));
    EXPECT_FALSE(check(mutated(40, 1, 8), &error));
    EXPECT_FALSE(check(mutated(40, ~std::uint64_t(0), 8), &error));
}

}  // namespace
}  // namespace areal::test
