// `areal-pack info` reports what the format reader sees, and refuses corrupt files.
#include "packer_test_util.hpp"

#include <areal/format/crc32.hpp>
#include <areal/packer/inspect.hpp>
#include <areal/packer/pack.hpp>

#include <sstream>

namespace areal::packer::test {
namespace {

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

TEST(Inspect, ReportsHeaderSectionsTreeAndSource) {
    TempDir dir;
    write_image(dir / "brick.png", random_raw(30, 20, 3, OIIO::TypeDesc::UINT8, 1));
    const PackSummary s = pack_file(dir / "brick.png", dir / "b.areal", exact64());
    const std::string r = describe_file(dir / "b.areal");
    const Packed p(dir / "b.areal");
    const std::string version = "areal packed texture " +
                                std::to_string(areal::format::VERSION_MAJOR) + "." +
                                std::to_string(areal::format::VERSION_MINOR);
    EXPECT_TRUE(contains(r, version)) << r;
    // Every section with its offset, size and CRC as the table holds them.
    for (std::uint32_t i = 0; i < p.view.header->section_count; ++i) {
        areal::format::SectionEntry e;
        std::memcpy(&e, reinterpret_cast<const std::uint8_t*>(p.words.data()) + 64 + 32 * i,
                    sizeof e);
        char line[128];
        std::snprintf(line, sizeof line, "offset %12llu  size %12llu  crc32 0x%08X",
                      (unsigned long long)e.offset, (unsigned long long)e.size, e.crc32);
        EXPECT_TRUE(contains(r, line)) << line << "\n" << r;
    }
    EXPECT_TRUE(contains(r, "  INFO  ")) << r;
    EXPECT_TRUE(contains(r, "  TREE  ")) << r;
    EXPECT_TRUE(contains(r, "  RSAT  ")) << r;
    EXPECT_TRUE(contains(r, "depth 5, 1 node (1 leaf)")) << r;
    EXPECT_TRUE(contains(r, "brick.png: 30x20, 3 channels, u8, sRGB, no alpha")) << r;
    EXPECT_TRUE(contains(r, "1800 bytes uncompressed")) << r;
    EXPECT_TRUE(contains(r, "fraction bits 40")) << r;
    char ratio[128];
    std::snprintf(ratio, sizeof ratio, "%zu bytes = %.2fx", p.size, double(p.size) / 1800.0);
    EXPECT_TRUE(contains(r, ratio)) << ratio << "\n" << r;
    EXPECT_EQ(s.packed_bytes, p.size);
    EXPECT_TRUE(contains(r, std::string("areal-pack ") + version_string())) << r;

    // The default payload: the RBLK section, its grid and its cost per texel.
    const PackSummary sb = pack_file(dir / "brick.png", dir / "k.areal");
    const std::string rb = describe_file(dir / "k.areal");
    const Packed pb(dir / "k.areal");
    EXPECT_TRUE(contains(rb, "  RBLK  ")) << rb;
    EXPECT_FALSE(contains(rb, "  RSAT  ")) << rb;
    EXPECT_TRUE(contains(rb, "blocked (RBLK, SPEC 3.6)")) << rb;
    EXPECT_TRUE(contains(rb, "2^-16 grid")) << rb;
    // 30 x 20 texels: 2 x 2 blocks, all stored (random texels: no uniform square).
    EXPECT_TRUE(contains(rb, "4 of 4 blocks stored")) << rb;
    std::snprintf(ratio, sizeof ratio, "payload cost: %llu bytes, %.3f bytes per texel",
                  (unsigned long long)pb.view.raster_blocked_size,
                  double(pb.view.raster_blocked_size) / 600.0);
    EXPECT_TRUE(contains(rb, ratio)) << ratio << "\n" << rb;
    EXPECT_EQ(sb.packed_bytes, pb.size);
    EXPECT_LT(pb.size, p.size);
}

TEST(Inspect, UniformFile) {
    TempDir dir;
    RawImage img = random_raw(4, 4, 3, OIIO::TypeDesc::UINT8, 1);
    for (double& v : img.samples) v = 9;
    write_image(dir / "u.png", img);
    pack_file(dir / "u.png", dir / "u.areal");
    const std::string r = describe_file(dir / "u.areal");
    EXPECT_TRUE(contains(r, "uniform leaf")) << r;
    EXPECT_FALSE(contains(r, "RSAT")) << r;
}

TEST(Inspect, CorruptAndMissingFilesAreOneLineErrors) {
    TempDir dir;
    write_image(dir / "x.png", random_raw(5, 5, 3, OIIO::TypeDesc::UINT8, 2));
    pack_file(dir / "x.png", dir / "x.areal", exact64());
    auto bytes = slurp(dir / "x.areal");
    bytes[bytes.size() - 3] ^= 0x10;  // inside the RSAT table
    {
        std::ofstream f(dir / "bad.areal", std::ios::binary);
        f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    }
    for (const std::string& path : {dir / "bad.areal", dir / "missing.areal", dir / "x.png"}) {
        try {
            describe_file(path);
            ADD_FAILURE() << path;
        } catch (const PackError& e) {
            const std::string m = e.what();
            EXPECT_EQ(m.find('\n'), std::string::npos) << m;
            EXPECT_TRUE(contains(m, path)) << m;
            if (path == dir / "bad.areal") {
                EXPECT_TRUE(contains(m, "RSAT section")) << m;
            }
            if (path == dir / "x.png") {
                EXPECT_TRUE(contains(m, "bad magic")) << m;
            }
        }
    }
}

}  // namespace
}  // namespace areal::packer::test
