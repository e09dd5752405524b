// Reader: valid files, truncation, corruption, header and section-table errors (SPEC.md 5.1-5.4).
#include "format_test_util.hpp"

#include <areal/format/crc32.hpp>
#include <areal/format/writer.hpp>

#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <limits>

namespace areal::format::test {
namespace {

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

Bytes sample_file(int w = 5, int h = 3, int channels = 4) {
    return raster_file(std::uint32_t(w), std::uint32_t(h), std::uint32_t(channels), 1234);
}

TEST(Reader, AcceptsFixtureFilesAndFillsTheView) {
    for (int channels = 1; channels <= 4; ++channels)
        for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 9}, std::pair{9, 1}, std::pair{17, 5}}) {
            const Bytes f =
                raster_file(std::uint32_t(w), std::uint32_t(h), std::uint32_t(channels), 99);
            AlignedCopy copy(f);
            TextureView v;
            std::string error;
            ASSERT_TRUE(read_texture(copy.data(), copy.size, {}, &v, &error)) << error;
            const auto* base = static_cast<const std::uint8_t*>(copy.data());
            EXPECT_EQ(static_cast<const void*>(v.header), copy.data());
            ASSERT_NE(v.info, nullptr);
            EXPECT_EQ(v.info->kind, 1u);
            EXPECT_EQ(v.source_name, "fixture");
            EXPECT_EQ(v.generator, "areal tests");
            EXPECT_EQ(v.node_count, 1u);
            EXPECT_EQ(v.leaf_count, 1u);
            EXPECT_EQ(v.max_node_level, 0u);
            ASSERT_NE(v.raster, nullptr);
            EXPECT_EQ(v.raster->width, std::uint32_t(w));
            EXPECT_EQ(v.raster->height, std::uint32_t(h));
            EXPECT_EQ(v.raster->channels, std::uint32_t(channels));
            const SectionEntry rs = entry(f, *find_section(f, TAG_RSAT));
            EXPECT_EQ(reinterpret_cast<const std::uint8_t*>(v.raster) - base,
                      std::ptrdiff_t(rs.offset));
            EXPECT_EQ(reinterpret_cast<const std::uint8_t*>(v.raster_table) - base,
                      std::ptrdiff_t(rs.offset + 64));
            EXPECT_EQ(v.raster_table[0], 0);
            const SectionEntry tr = entry(f, *find_section(f, TAG_TREE));
            EXPECT_EQ(reinterpret_cast<const std::uint8_t*>(v.nodes) - base,
                      std::ptrdiff_t(tr.offset + 16));
        }
}

TEST(Reader, RejectsNullAndMisaligned) {
    const Bytes f = sample_file();
    AlignedCopy copy(f);
    TextureView v;
    std::string error;
    EXPECT_FALSE(read_texture(nullptr, 100, {}, &v, &error));
    EXPECT_FALSE(read_texture(copy.data(), copy.size, {}, nullptr, &error));
    // Same bytes one byte off an 8-byte boundary.
    std::vector<std::uint64_t> words(f.size() / 8 + 2);
    auto* p = reinterpret_cast<std::uint8_t*>(words.data()) + 1;
    std::memcpy(p, f.data(), f.size());
    EXPECT_FALSE(read_texture(p, f.size(), {}, &v, &error));
    EXPECT_TRUE(contains(error, "aligned")) << error;
    EXPECT_TRUE(read_texture(copy.data(), copy.size, {}, &v, nullptr));  // null error is fine
    EXPECT_FALSE(read_texture(copy.data(), copy.size - 1, {}, &v, nullptr));
}

TEST(Reader, TruncationInsideTheHeaderAndTable) {
    const Bytes f = sample_file();
    const std::size_t table_end = 64 + 32 * section_count(f);
    for (std::size_t cut : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(8),
                            std::size_t(16), std::size_t(44), std::size_t(63), std::size_t(64),
                            std::size_t(65), std::size_t(96), table_end - 1, table_end}) {
        const Bytes t(f.begin(), f.begin() + std::ptrdiff_t(cut));
        const std::string e = read_error(t);
        if (cut < 64)
            EXPECT_TRUE(contains(e, "shorter than the 64-byte header")) << cut << ": " << e;
        else EXPECT_TRUE(contains(e, "truncated")) << cut << ": " << e;
    }
}

TEST(Reader, TruncationAtEverySectionBoundary) {
    const Bytes f = sample_file();
    for (std::size_t i = 0; i < section_count(f); ++i) {
        const SectionEntry e = entry(f, i);
        for (std::uint64_t cut : {e.offset, e.offset + 1, e.offset + e.size / 2,
                                  e.offset + e.size - 1, e.offset + e.size}) {
            if (cut >= f.size()) continue;
            const Bytes t(f.begin(), f.begin() + std::ptrdiff_t(cut));
            const std::string err = read_error(t);
            EXPECT_TRUE(contains(err, "truncated"))
                << tag_text(e.tag) << " cut " << cut << ": " << err;
            EXPECT_TRUE(contains(err, "offset 16")) << err;
            // A truncated file whose header was rewritten to the new size (and re-sealed) is
            // still caught, by the section bounds check, naming the section.
            Bytes t2 = t;
            FileHeader h = header_of(t2);
            h.file_size = t2.size();
            set_header(t2, h);
            refresh_checksums(t2);
            const std::string err2 = read_error(t2);
            EXPECT_TRUE(contains(err2, "past the end")) << err2;
        }
    }
}

TEST(Reader, TrailingBytesRejected) {
    Bytes f = sample_file();
    f.push_back(0);
    EXPECT_TRUE(contains(read_error(f), "trailing bytes"));
}

TEST(Reader, FlippedByteInEverySectionIsCaughtByItsCrc) {
    const Bytes f = sample_file(6, 4, 3);
    for (std::size_t i = 0; i < section_count(f); ++i) {
        const SectionEntry e = entry(f, i);
        for (std::uint64_t at :
             {e.offset, e.offset + e.size / 3, e.offset + e.size / 2, e.offset + e.size - 1}) {
            for (std::uint8_t mask : {std::uint8_t(0x01), std::uint8_t(0x80), std::uint8_t(0xFF)}) {
                Bytes g = f;
                g[at] ^= mask;
                const std::string err = read_error(g);
                EXPECT_TRUE(contains(err, tag_text(e.tag) + " section")) << err;
                EXPECT_TRUE(contains(err, "CRC-32")) << err;
                EXPECT_TRUE(contains(err, "offset " + std::to_string(e.offset))) << err;
                // Without CRC checks the flip may or may not be structurally visible, but the
                // reader must not crash either way.
                std::string ignored;
                ReadOptions no_crc;
                no_crc.verify_checksums = false;
                (void)read_bytes(g, &ignored, nullptr, no_crc);
            }
        }
    }
}

TEST(Reader, FlippedByteInHeaderOrTableIsCaught) {
    const Bytes f = sample_file();
    const std::size_t table_end = 64 + 32 * section_count(f);
    for (std::size_t at = 0; at < table_end; ++at) {
        Bytes g = f;
        g[at] ^= 0x04;
        (void)read_error(g);  // every single-bit flip here is rejected, whichever check fires
    }
}

TEST(Reader, FlippedPaddingByteIsCaught) {
    const Bytes f = sample_file();
    const std::size_t table_end = 64 + 32 * section_count(f);
    const std::uint64_t first = entry(f, 0).offset;
    ASSERT_GT(first, table_end);
    Bytes g = f;
    g[table_end] = 1;
    EXPECT_TRUE(contains(read_error(g), "padding byte at offset " + std::to_string(table_end)));
    const SectionEntry e0 = entry(f, 0);
    if (e0.offset + e0.size < entry(f, 1).offset) {
        Bytes g2 = f;
        g2[e0.offset + e0.size] = 0x80;
        EXPECT_TRUE(contains(read_error(g2), "padding"));
    }
}

TEST(Reader, WrongMagic) {
    const Bytes f = sample_file();
    for (std::size_t i = 0; i < 8; ++i) {
        Bytes g = f;
        g[i] ^= 0x20;  // e.g. 'A' -> 'a', '\r' -> '-': the mangling the magic exists to catch
        EXPECT_TRUE(contains(read_error(g), "bad magic")) << i;
        EXPECT_FALSE(is_unsupported_version(g.data(), g.size()));
    }
    const std::string text =
        "this is a text file, not a texture.....................................";
    EXPECT_TRUE(contains(read_error(Bytes(text.begin(), text.end())), "bad magic"));
}

TEST(Reader, UnsupportedMajorVersionAcceptedMinor) {
    const Bytes f = sample_file();
    EXPECT_FALSE(is_unsupported_version(f.data(), f.size()));
    EXPECT_FALSE(is_unsupported_version(f.data(), 10));
    for (std::uint16_t major : {std::uint16_t(0), std::uint16_t(2), std::uint16_t(0xFFFF)}) {
        Bytes g = f;
        store<std::uint16_t>(g, 8, major);
        refresh_checksums(g);
        EXPECT_TRUE(contains(read_error(g), "unsupported format version " + std::to_string(major) +
                                                "." + std::to_string(VERSION_MINOR)));
        EXPECT_TRUE(is_unsupported_version(g.data(), g.size()));
    }
    Bytes g = f;
    store<std::uint16_t>(g, 10, 7);  // a newer minor version is read
    refresh_checksums(g);
    std::string error;
    EXPECT_TRUE(read_bytes(g, &error)) << error;
}

TEST(Reader, HeaderFieldErrors) {
    const Bytes f = sample_file();
    struct Case {
        std::size_t at;
        std::uint32_t value;
        const char* expect;
    };
    for (const Case& c :
         {Case{12, 128, "header_size 128 at offset 12"}, Case{24, 1, "unknown flags"},
          Case{28, 0, "section_count 0"}, Case{28, 17, "section_count 17"},
          Case{40, 48, "section_entry_size 48"}, Case{32, 128, "section_table_offset 128"},
          Case{44, 0x12345678, "header_crc32"}}) {
        Bytes g = f;
        store<std::uint32_t>(g, c.at, c.value);
        if (c.at != 44) refresh_checksums(g);
        EXPECT_TRUE(contains(read_error(g), c.expect)) << c.expect << " / " << read_error(g);
    }
    // A section count whose table runs past the end of the file.
    Bytes g = f;
    store<std::uint32_t>(g, 28, 16);
    Bytes small(g.begin(), g.begin() + 200);
    store<std::uint64_t>(small, 16, small.size());
    EXPECT_TRUE(contains(read_error(small), "section table"));
}

TEST(Reader, SectionOffsetsOutsideTheFile) {
    const Bytes f = sample_file();
    const std::uint64_t huge = std::numeric_limits<std::uint64_t>::max() & ~std::uint64_t(63);
    for (std::size_t i = 0; i < section_count(f); ++i) {
        struct Mut {
            std::uint64_t offset, size;
        };
        const SectionEntry e0 = entry(f, i);
        for (Mut m : {Mut{64 * ((f.size() + 63) / 64), e0.size}, Mut{huge, e0.size},
                      Mut{e0.offset, huge}, Mut{huge, huge}, Mut{64 * ((f.size() + 63) / 64), 1},
                      Mut{e0.offset, f.size() - e0.offset + 1}}) {
            Bytes g = f;
            SectionEntry e = e0;
            e.offset = m.offset;
            e.size = m.size;
            set_entry(g, i, e);
            refresh_checksums(g);
            const std::string err = read_error(g);
            EXPECT_TRUE(contains(err, "past the end")) << err;
            EXPECT_TRUE(contains(err, "'" + tag_text(e0.tag) + "'")) << err;
        }
    }
}

TEST(Reader, SectionTableErrors) {
    const Bytes f = sample_file();
    const std::size_t info = *find_section(f, TAG_INFO), tree = *find_section(f, TAG_TREE);
    {  // unaligned
        Bytes g = f;
        SectionEntry e = entry(g, tree);
        e.offset += 8;
        e.size -= 8;
        set_entry(g, tree, e);
        refresh_checksums(g);
        EXPECT_TRUE(contains(read_error(g), "not a multiple of 64"));
    }
    {  // inside the table
        Bytes g = f;
        SectionEntry e = entry(g, info);
        e.offset = 64;
        set_entry(g, info, e);
        refresh_checksums(g);
        EXPECT_TRUE(contains(read_error(g), "inside the header or section table"));
    }
    {  // overlapping: TREE moved onto INFO's bytes
        Bytes g = f;
        SectionEntry e = entry(g, tree);
        e.offset = entry(g, info).offset;
        set_entry(g, tree, e);
        refresh_checksums(g);
        const std::string err = read_error(g);
        EXPECT_TRUE(contains(err, "overlaps")) << err;
    }
    {  // partially overlapping by one 64-byte block
        Bytes g = f;
        SectionEntry a = entry(g, info);
        SectionEntry b = entry(g, tree);
        a.size = b.offset - a.offset + 1;  // INFO now runs one byte into TREE
        set_entry(g, info, a);
        refresh_checksums(g);
        EXPECT_TRUE(contains(read_error(g), "overlaps"));
    }
    {  // duplicate tag
        Bytes g = f;
        SectionEntry e = entry(g, tree);
        e.tag = TAG_INFO;
        set_entry(g, tree, e);
        refresh_checksums(g);
        EXPECT_TRUE(contains(read_error(g), "tag repeats section"));
    }
    {  // section flags
        Bytes g = f;
        SectionEntry e = entry(g, tree);
        e.flags = 2;
        set_entry(g, tree, e);
        refresh_checksums(g);
        EXPECT_TRUE(contains(read_error(g), "unknown flags"));
    }
    {  // missing INFO (renamed to an unknown tag, which is skipped)
        Bytes g = f;
        SectionEntry e = entry(g, info);
        e.tag = make_tag('X', 'I', 'N', 'F');
        set_entry(g, info, e);
        refresh_checksums(g);
        EXPECT_TRUE(contains(read_error(g), "missing required INFO"));
    }
    {  // missing TREE; a non-printable tag is printed in hex
        Bytes g = f;
        SectionEntry e = entry(g, tree);
        e.tag = 0x01020304;
        set_entry(g, tree, e);
        refresh_checksums(g);
        EXPECT_TRUE(contains(read_error(g), "missing required TREE"));
        e.flags = 1;
        set_entry(g, tree, e);
        refresh_checksums(g);
        EXPECT_TRUE(contains(read_error(g), "0x01020304"));
    }
}

TEST(Reader, UnknownSectionsAreSkippedButChecked) {
    TreeFile t;
    // A tag no reader version knows (META, NMEA and VGEO are 1.1's and are validated).
    t.extra.push_back({make_tag('X', 'T', 'R', 'A'), Bytes(100, 0x5A)});
    Bytes f = t.build();
    std::string error;
    EXPECT_TRUE(read_bytes(f, &error)) << error;
    const SectionEntry e = entry(f, 2);
    f[e.offset + 50] ^= 1;
    EXPECT_TRUE(contains(read_error(f), "XTRA section"));
    ReadOptions no_crc;
    no_crc.verify_checksums = false;
    EXPECT_TRUE(read_bytes(f, &error, nullptr, no_crc)) << error;
}

TEST(Reader, SkippingCrcsStillChecksStructure) {
    Bytes f = sample_file();
    const SectionEntry e = entry(f, *find_section(f, TAG_RSAT));
    store<std::uint32_t>(f, e.offset + 8, 5);  // channels 5; CRC now stale
    ReadOptions no_crc;
    no_crc.verify_checksums = false;
    EXPECT_TRUE(contains(read_error(f, no_crc), "channels 5"));
    EXPECT_TRUE(contains(read_error(f), "CRC-32"));
}

}  // namespace
}  // namespace areal::format::test

namespace areal::format::test {
namespace {

/// The offset of section `tag` in a file built by the writer (independent of the reader:
/// reads the section table straight from the bytes, SPEC.md 2.1-2.2).
std::uint64_t section_offset(const Bytes& b, std::uint32_t tag) {
    FileHeader h;
    std::memcpy(&h, b.data(), sizeof h);
    for (std::uint32_t i = 0; i < h.section_count; ++i) {
        SectionEntry e;
        std::memcpy(&e, b.data() + 64 + 32 * i, sizeof e);
        if (e.tag == tag) return e.offset;
    }
    return 0;
}

// Expected: a non-zero reserved byte anywhere SPEC.md reserves one is a format error naming
// its offset, even with every CRC recomputed (no CRC protects their meaning).
TEST(Reader, ReservedBytesMustBeZero) {
    const Bytes good = raster_file(4, 3, 4, 5);
    std::string error;
    ASSERT_TRUE(read_bytes(good, &error)) << error;
    struct Case {
        std::uint64_t offset;
        const char* what;
    };
    const Case cases[] = {
        {48, "header: reserved byte at offset 48"},
        {63, "header: reserved byte at offset 63"},
        {64 + 28, "reserved field at offset 92"},
        {section_offset(good, TAG_INFO) + offsetof(InfoRecord, reserved) + 3, "INFO section"},
        {section_offset(good, TAG_TREE) + 8, "TREE section"},
        {section_offset(good, TAG_RSAT) + offsetof(RasterSatRecord, reserved) + 47, "RSAT section"},
    };
    for (const Case& c : cases) {
        Bytes b = good;
        b[c.offset] = 1;
        refresh_checksums(b);
        EXPECT_FALSE(read_bytes(b, &error)) << c.what;
        EXPECT_NE(error.find(c.what), std::string::npos) << error;
        EXPECT_NE(error.find("not zero"), std::string::npos) << error;
    }
}

}  // namespace
}  // namespace areal::format::test
