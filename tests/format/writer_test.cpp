// Format writer: layout, determinism, atomic writes.
#include "format_test_util.hpp"

#include <areal/format/crc32.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <sys/stat.h>
#include <unistd.h>

namespace areal::format::test {
namespace {

namespace fs = std::filesystem;

Bytes slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

struct TempDir {
    fs::path path;
    TempDir() {
        std::string tmpl = (fs::temp_directory_path() / "areal-format-XXXXXX").string();
        path = ::mkdtemp(tmpl.data());
    }
    ~TempDir() {
        std::error_code ec;
        fs::permissions(path, fs::perms::owner_all, ec);
        fs::remove_all(path, ec);
    }
    std::vector<std::string> entries() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(path))
            out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

TEST(Writer, LayoutFollowsSpec) {
    const Bytes a(100, 0xAB), b(1, 0xCD), c(64, 0xEF);
    const Bytes f = assemble_file({{TAG_INFO, a.data(), a.size()},
                                   {TAG_TREE, b.data(), b.size()},
                                   {make_tag('M', 'E', 'T', 'A'), c.data(), c.size()}});
    const FileHeader h = header_of(f);
    EXPECT_EQ(std::memcmp(h.magic, MAGIC, 8), 0);
    EXPECT_EQ(h.version_major, 1);
    EXPECT_EQ(h.version_minor, VERSION_MINOR);
    EXPECT_EQ(h.header_size, 64u);
    EXPECT_EQ(h.section_count, 3u);
    EXPECT_EQ(h.section_table_offset, 64u);
    EXPECT_EQ(h.section_entry_size, 32u);
    EXPECT_EQ(h.flags, 0u);
    // Table ends at 64 + 96 = 160 -> first section at 192; 192 + 100 = 292 -> 320; 321 -> 384.
    EXPECT_EQ(entry(f, 0).offset, 192u);
    EXPECT_EQ(entry(f, 1).offset, 320u);
    EXPECT_EQ(entry(f, 2).offset, 384u);
    EXPECT_EQ(h.file_size, 448u);
    EXPECT_EQ(f.size(), 448u);
    EXPECT_EQ(assembled_size({{TAG_INFO, a.data(), a.size()},
                              {TAG_TREE, b.data(), b.size()},
                              {TAG_VGEO, c.data(), c.size()}}),
              448u);
    for (std::size_t i = 0; i < 3; ++i) {
        const SectionEntry e = entry(f, i);
        EXPECT_EQ(e.crc32, crc32(f.data() + e.offset, e.size));
        EXPECT_EQ(e.flags, 0u);
        EXPECT_EQ(e.reserved, 0u);
    }
    // Padding is zero.
    for (std::size_t p = 160; p < 192; ++p) EXPECT_EQ(f[p], 0) << p;
    for (std::size_t p = 292; p < 320; ++p) EXPECT_EQ(f[p], 0) << p;
    for (std::size_t p = 321; p < 384; ++p) EXPECT_EQ(f[p], 0) << p;
    // Header CRC: over the header with the field zeroed, then the table (computed here by
    // hand from the bytes, not through header_crc32()).
    Bytes hdr(f.begin(), f.begin() + 160);
    std::memset(hdr.data() + 44, 0, 4);
    EXPECT_EQ(h.header_crc32, crc32(hdr.data(), hdr.size()));
}

TEST(Writer, RejectsBadSectionLists) {
    EXPECT_THROW(assemble_file({}), std::invalid_argument);
    std::vector<SectionSpan> many(17, SectionSpan{TAG_INFO, "x", 1});
    EXPECT_THROW(assemble_file(many), std::invalid_argument);
    EXPECT_THROW(assemble_file({{TAG_INFO, nullptr, 5}}), std::invalid_argument);
    std::string error;
    EXPECT_FALSE(write_file_atomic("/nonexistent-dir/x.areal", {}, &error));
    EXPECT_FALSE(error.empty());
}

TEST(Writer, Deterministic) {
    const Bytes a = raster_file(13, 7, 4, 42);
    const Bytes b = raster_file(13, 7, 4, 42);
    EXPECT_EQ(a, b);
    std::string error;
    EXPECT_TRUE(read_bytes(a, &error)) << error;
}

TEST(Writer, AtomicWriteMatchesAssembleAndReplaces) {
    TempDir dir;
    const fs::path out = dir.path / "t.areal";
    {
        std::ofstream f(out);
        f << "old contents";
    }
    const Bytes a(1000, 0x11), b(77, 0x22);
    const std::vector<SectionSpan> spans{{TAG_INFO, a.data(), a.size()},
                                         {TAG_TREE, b.data(), b.size()}};
    std::string error;
    ASSERT_TRUE(write_file_atomic(out.string(), spans, &error)) << error;
    EXPECT_EQ(slurp(out), assemble_file(spans));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"t.areal"});  // no temporary left
    // Without the fsync: the same bytes, the same atomic replacement.
    ASSERT_TRUE(write_file_atomic(out.string(), spans, &error, false)) << error;
    EXPECT_EQ(slurp(out), assemble_file(spans));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"t.areal"});
}

TEST(Writer, FailedRenameLeavesNothing) {
    // The output path is an existing directory: the temporary file is created and written,
    // the rename fails (even for root), and the temporary must be gone afterwards.
    TempDir dir;
    const fs::path out = dir.path / "t.areal";
    fs::create_directory(out);
    fs::create_directory(out / "keep");
    const Bytes a(10, 1);
    std::string error;
    EXPECT_FALSE(write_file_atomic(out.string(), {{TAG_INFO, a.data(), a.size()}}, &error));
    // Refused up front (a directory is not a regular file the writer replaces), or, by a
    // writer that tries, at the rename: either way nothing is left and the directory stays.
    EXPECT_TRUE(error.find("cannot rename") != std::string::npos ||
                error.find("not a regular file") != std::string::npos)
        << error;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"t.areal"});
    EXPECT_TRUE(fs::is_directory(out / "keep"));
}

TEST(Writer, FailedCreateLeavesNothing) {
    if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
    TempDir dir;
    const fs::path sub = dir.path / "ro";
    fs::create_directory(sub);
    const fs::path out = sub / "t.areal";
    {
        std::ofstream f(out);
        f << "old contents";
    }
    fs::permissions(sub, fs::perms::owner_read | fs::perms::owner_exec);
    const Bytes a(10, 1);
    std::string error;
    EXPECT_FALSE(write_file_atomic(out.string(), {{TAG_INFO, a.data(), a.size()}}, &error));
    EXPECT_NE(error.find("cannot create temporary file"), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos);
    fs::permissions(sub, fs::perms::owner_all);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(sub)) names.push_back(e.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"t.areal"});
    EXPECT_EQ(slurp(out), Bytes({'o', 'l', 'd', ' ', 'c', 'o', 'n', 't', 'e', 'n', 't', 's'}));
}

TEST(Writer, FailsWhenParentIsNotADirectory) {
    // /dev/full is a character device, so no temporary file can be created "inside" it.
    const Bytes a(10, 1);
    std::string error;
    EXPECT_FALSE(write_file_atomic("/dev/full/x", {{TAG_INFO, a.data(), a.size()}}, &error));
    EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace areal::format::test
