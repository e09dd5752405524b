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
        const Rgba x = rb.integrate({std::min(a, b), std::min(c, d), std::max(a, b), std::max(c, d)});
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
        const Section s(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + std::ptrdiff_t(n)));
        std::string error;
        EXPECT_FALSE(check(s, &error)) << "size " << n;
        EXPECT_NE(error.find("RBLK"), std::string::npos) << error;
    }
}

/// Every byte of the record, directory and block headers flipped in turn: rejected, or (a
/// value field) accepted with a view that stays in bounds.
TEST(RblkReader, MutationsAreRejectedOrHarmless) {
    const std::vector<std::uint8_t> bytes = build(random_image(37, 23, 3, 3)).section;
    std::mt19937_64 rng(17);
    int rejected = 0, accepted = 0;
    for (std::size_t at = 0; at < bytes.size(); at += (at < 400 ? 1 : 7)) {
        for (const std::uint8_t mask : {std::uint8_t(0x01), std::uint8_t(0x80), std::uint8_t(0xFF)}) {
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
