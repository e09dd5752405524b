// The header's minor version says what a file needs (SPEC.md 2.1's version table): the packer
// writes 1.2, whose RBLK sections use layout 1, and a reader tells a file that needs a newer
// reader (unsupported) from a corrupt one. Both sides of that rule are checked on a packed
// file whose RBLK layout is set to one no reader knows: under this reader's minor version it
// is corrupt, under a newer one it is unsupported. A 1.1 file with layout 1 (what the packer
// wrote before the version table) still opens.
#include "packer_test_util.hpp"

#include <areal/format/writer.hpp>

namespace areal::packer::test {
namespace {

namespace fmt = areal::format;

/// The byte offset of the RBLK record in `bytes` (a packed file with the blocked payload).
std::size_t rblk_record(const std::vector<std::uint8_t>& bytes) {
    fmt::FileHeader h;
    std::memcpy(&h, bytes.data(), sizeof h);
    for (std::uint32_t i = 0; i < h.section_count; ++i) {
        fmt::SectionEntry e;
        std::memcpy(&e, bytes.data() + sizeof h + i * sizeof e, sizeof e);
        if (e.tag == fmt::TAG_RBLK) return std::size_t(e.offset);
    }
    ADD_FAILURE() << "no RBLK section";
    return 0;
}

/// Opens `bytes` through the runtime (8-byte aligned copy) and returns the error.
Error open_error(const std::vector<std::uint8_t>& bytes) {
    std::vector<std::uint64_t> words((bytes.size() + 7) / 8);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    Error e;
    auto t = Texture::open_memory(words.data(), bytes.size(), &e);
    EXPECT_EQ(t != nullptr, e.status == Status::ok) << e.message;
    return e;
}

constexpr std::size_t LAYOUT_FIELD = 36;  // RasterBlockedRecord::layout (SPEC.md 3.6.1)
constexpr std::size_t VERSION_MINOR_FIELD = 10;

TEST(FormatVersion, BlockedFilesAreVersionOneTwoWithLayoutOne) {
    TempDir dir;
    write_image(dir / "n.png", random_raw(37, 23, 3, OIIO::TypeDesc::UINT8, 7));
    pack_file(dir / "n.png", dir / "n.areal");
    const std::vector<std::uint8_t> bytes = slurp(dir / "n.areal");
    fmt::FileHeader h;
    std::memcpy(&h, bytes.data(), sizeof h);
    EXPECT_EQ(h.version_major, 1);
    EXPECT_EQ(h.version_minor, 2);
    EXPECT_EQ(fmt::VERSION_MINOR, 2);
    std::uint32_t layout = 0;
    std::memcpy(&layout, bytes.data() + rblk_record(bytes) + LAYOUT_FIELD, sizeof layout);
    EXPECT_EQ(layout, fmt::RBLK_LAYOUT_PACKED);
    EXPECT_EQ(open_error(bytes).status, Status::ok);
}

TEST(FormatVersion, UnknownLayoutIsCorruptUnderThisVersionAndUnsupportedUnderANewerOne) {
    TempDir dir;
    write_image(dir / "n.png", random_raw(37, 23, 3, OIIO::TypeDesc::UINT8, 8));
    pack_file(dir / "n.png", dir / "n.areal");
    std::vector<std::uint8_t> bytes = slurp(dir / "n.areal");
    const std::uint32_t unknown = 2;
    std::memcpy(bytes.data() + rblk_record(bytes) + LAYOUT_FIELD, &unknown, sizeof unknown);
    fmt::refresh_checksums(bytes);
    const Error corrupt = open_error(bytes);
    EXPECT_EQ(corrupt.status, Status::format_error) << corrupt.message;
    EXPECT_NE(corrupt.message.find("layout 2"), std::string::npos) << corrupt.message;

    // The same bytes from a writer one minor version ahead: a feature this reader lacks.
    const std::uint16_t newer = fmt::VERSION_MINOR + 1;
    std::memcpy(bytes.data() + VERSION_MINOR_FIELD, &newer, sizeof newer);
    fmt::refresh_checksums(bytes);
    const Error unsupported = open_error(bytes);
    EXPECT_EQ(unsupported.status, Status::unsupported) << unsupported.message;
}

TEST(FormatVersion, OneOneFilesWithLayoutOneStillOpen) {
    // The packer wrote RBLK layout 1 under minor version 1 before the version table (stop
    // 15); those files read as before, bit for bit the same colours.
    TempDir dir;
    write_image(dir / "n.png", random_raw(40, 19, 4, OIIO::TypeDesc::UINT8, 9));
    pack_file(dir / "n.png", dir / "n.areal");
    const std::vector<std::uint8_t> now = slurp(dir / "n.areal");
    std::vector<std::uint8_t> old = now;
    const std::uint16_t one = 1;
    std::memcpy(old.data() + VERSION_MINOR_FIELD, &one, sizeof one);
    fmt::refresh_checksums(old);
    std::vector<std::uint64_t> a((now.size() + 7) / 8), b((old.size() + 7) / 8);
    std::memcpy(a.data(), now.data(), now.size());
    std::memcpy(b.data(), old.data(), old.size());
    Error ea, eb;
    auto ta = Texture::open_memory(a.data(), now.size(), &ea);
    auto tb = Texture::open_memory(b.data(), old.size(), &eb);
    ASSERT_TRUE(ta) << ea.message;
    ASSERT_TRUE(tb) << eb.message;
    AreaIntegral ia, ib;
    ASSERT_EQ(ta->integrate_rect(0.13, 0.27, 0.71, 0.94, {}, &ia), Status::ok);
    ASSERT_EQ(tb->integrate_rect(0.13, 0.27, 0.71, 0.94, {}, &ib), Status::ok);
    EXPECT_EQ(ia.integral.r, ib.integral.r);
    EXPECT_EQ(ia.integral.g, ib.integral.g);
    EXPECT_EQ(ia.integral.b, ib.integral.b);
    EXPECT_EQ(ia.integral.a, ib.integral.a);
    EXPECT_GT(ia.integral.a, 0.0);
}

}  // namespace
}  // namespace areal::packer::test
