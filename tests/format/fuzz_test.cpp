// Random mutations of valid files: the reader must never crash, read out of bounds (the
// sanitizer preset runs this under AddressSanitizer, with each input in an exact-size heap
// block) or accept a file whose view it cannot back up.
#include "format_test_util.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <new>
#include <random>

namespace areal::format::test {
namespace {

/// A heap block of exactly `size` bytes (8-aligned), so ASan flags any read past the end.
struct ExactBlock {
    std::uint8_t* p = nullptr;
    std::size_t size = 0;
    explicit ExactBlock(const Bytes& b) : size(b.size()) {
        p = static_cast<std::uint8_t*>(::operator new(size ? size : 1, std::align_val_t(8)));
        if (size) std::memcpy(p, b.data(), size);
    }
    ~ExactBlock() { ::operator delete(p, std::align_val_t(8)); }
    ExactBlock(const ExactBlock&) = delete;
    ExactBlock& operator=(const ExactBlock&) = delete;
};

/// Reads every byte an accepted view points at (ASan checks them) and returns a checksum
/// so the reads are not optimised away.
std::uint64_t touch(const TextureView& v) {
    std::uint64_t sum = 0;
    for (char ch : v.source_name) sum += std::uint8_t(ch);
    for (char ch : v.generator) sum += std::uint8_t(ch);
    for (std::uint32_t i = 0; i < v.node_count; ++i)
        sum += v.nodes[i].first_child + v.nodes[i].payload;
    if (v.raster) {
        const std::uint64_t count =
            std::uint64_t(v.raster->width + 1) * (v.raster->height + 1) * v.raster->channels;
        sum += std::uint64_t(v.raster_table[0]) + std::uint64_t(v.raster_table[count - 1]);
    }
    return sum;
}

std::vector<Bytes> seeds() {
    std::vector<Bytes> out;
    out.push_back(raster_file(4, 3, 4, 5));
    out.push_back(raster_file(1, 7, 1, 6));
    TreeFile t;  // a deep tree of uniform leaves (vector-like shape) with an unknown section
    t.nodes = TreeFile::bfs_tree({0, 2, 4, 7, 9, 14});
    t.extra.push_back({make_tag('X', 'T', 'R', 'A'), Bytes(70, 3)});  // no reader knows XTRA
    out.push_back(t.build());
    return out;
}

TEST(Fuzz, RandomMutationsNeverCrash) {
    const std::vector<Bytes> base = seeds();
    for (const Bytes& b : base) {
        std::string error;
        ASSERT_TRUE(read_bytes(b, &error)) << error;
    }
    std::mt19937_64 rng(20240601);
    const std::uint64_t interesting[] = {0,
                                         1,
                                         2,
                                         3,
                                         4,
                                         16,
                                         24,
                                         48,
                                         63,
                                         64,
                                         65,
                                         0x7FFFFFFF,
                                         0x80000000,
                                         0xFFFFFFFF,
                                         0xFFFFFFFFFFFFFFC0ull,
                                         0xFFFFFFFFFFFFFFFFull};
    int accepted = 0, rejected = 0;
    std::uint64_t sink = 0;
    const int ITERATIONS = 100000;  // ~0.1 s in a RelWithDebInfo build, about 1 s under ASan
    for (int it = 0; it < ITERATIONS; ++it) {
        Bytes f = base[std::size_t(it) % base.size()];
        const int kind = int(rng() % 5);
        const int count = 1 + int(rng() % 4);
        for (int k = 0; k < count; ++k) {
            // Mostly hit the header, table and record fields, where the structure lives.
            const std::size_t limit = (rng() % 2) ? std::min<std::size_t>(f.size(), 400) : f.size();
            if (limit == 0) break;
            const std::size_t at = std::size_t(rng() % limit);
            switch (kind) {
                case 0: f[at] ^= std::uint8_t(1u << (rng() % 8)); break;
                case 1: f[at] = std::uint8_t(rng()); break;
                case 2:
                    if (at + 4 <= f.size())
                        store<std::uint32_t>(f, at & ~std::size_t(3),
                                             std::uint32_t(interesting[rng() % 16]));
                    break;
                case 3:
                    if ((at & ~std::size_t(7)) + 8 <= f.size())
                        store<std::uint64_t>(f, at & ~std::size_t(7), interesting[rng() % 16]);
                    break;
                default: f.resize(std::size_t(rng() % (f.size() + 64)), 0); break;
            }
        }
        // Half the time re-seal the CRCs so mutations reach the structural checks.
        if (rng() % 2) refresh_checksums(f);
        if (rng() % 4 == 0 && f.size() >= 24) store<std::uint64_t>(f, 16, f.size());
        if (rng() % 4 == 0) refresh_checksums(f);

        ExactBlock block(f);
        TextureView view;
        std::string error;
        ReadOptions options;
        options.verify_checksums = (rng() % 3) != 0;
        if (read_texture(block.p, block.size, options, &view, &error)) {
            ++accepted;
            sink += touch(view);
        } else {
            ++rejected;
            ASSERT_FALSE(error.empty());
            ASSERT_EQ(error.find('\n'), std::string::npos) << error;
        }
    }
    // Both outcomes must actually occur, or the loop is not exercising the reader.
    EXPECT_GT(accepted, 100) << sink;
    EXPECT_GT(rejected, ITERATIONS / 2);
}

}  // namespace
}  // namespace areal::format::test
