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

/// Opens `bytes` through the runtime (8-byte aligned copy) and returns the error.
Error open_error(const std::vector<std::uint8_t>& bytes) {
    std::vector<std::uint64_t> words((bytes.size() + 7) / 8);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    Error e;
    auto t = Texture::open_memory(words.data(), bytes.size(), &e);
    EXPECT_EQ(t != nullptr, e.status == Status::ok) << e.message;
    return e;
}

/// A packed noise image (blocked payload, the default), read back by Packed, and the offset
/// of its RBLK record in the file (from the reader's view of the same bytes).
struct BlockedFile {
    std::vector<std::uint8_t> bytes;
    std::size_t rblk = 0;

    BlockedFile(const TempDir& dir, int w, int h, int c, std::uint32_t seed) {
        write_image(dir / "n.png", random_raw(w, h, c, OIIO::TypeDesc::UINT8, seed));
        pack_file(dir / "n.png", dir / "n.areal");
        bytes = slurp(dir / "n.areal");
        const Packed p(dir / "n.areal");
        EXPECT_NE(p.view.raster_blocked, nullptr);
        rblk = std::size_t(reinterpret_cast<const std::uint8_t*>(p.view.raster_blocked) -
                           reinterpret_cast<const std::uint8_t*>(p.words.data()));
    }
};

constexpr std::size_t LAYOUT_FIELD = 36;  // RasterBlockedRecord::layout (SPEC.md 3.6.1)
constexpr std::size_t VERSION_MINOR_FIELD = 10;

TEST(FormatVersion, BlockedFilesAreVersionOneTwoWithLayoutOne) {
    TempDir dir;
    const BlockedFile f(dir, 37, 23, 3, 7);
    fmt::FileHeader h;
    std::memcpy(&h, f.bytes.data(), sizeof h);
    EXPECT_EQ(h.version_major, 1);
    EXPECT_EQ(h.version_minor, 2);
    EXPECT_EQ(fmt::VERSION_MINOR, 2);
    EXPECT_EQ(Packed(dir / "n.areal").blocked_record().layout, fmt::RBLK_LAYOUT_PACKED);
}

TEST(FormatVersion, UnknownLayoutIsCorruptUnderThisVersionAndUnsupportedUnderANewerOne) {
    TempDir dir;
    BlockedFile f(dir, 37, 23, 3, 8);
    const std::uint32_t unknown = 2;
    std::memcpy(f.bytes.data() + f.rblk + LAYOUT_FIELD, &unknown, sizeof unknown);
    fmt::refresh_checksums(f.bytes);
    const Error corrupt = open_error(f.bytes);
    EXPECT_EQ(corrupt.status, Status::format_error) << corrupt.message;
    EXPECT_NE(corrupt.message.find("layout 2"), std::string::npos) << corrupt.message;

    // The same bytes from a writer one minor version ahead: a feature this reader lacks.
    const std::uint16_t newer = fmt::VERSION_MINOR + 1;
    std::memcpy(f.bytes.data() + VERSION_MINOR_FIELD, &newer, sizeof newer);
    fmt::refresh_checksums(f.bytes);
    const Error unsupported = open_error(f.bytes);
    EXPECT_EQ(unsupported.status, Status::unsupported) << unsupported.message;
}

TEST(FormatVersion, OneOneFilesWithLayoutOneStillOpen) {
    // The packer wrote RBLK layout 1 under minor version 1 before the version table (stop
    // 15); those files read as before, bit for bit the same colours.
    TempDir dir;
    BlockedFile f(dir, 40, 19, 4, 9);
    const std::uint16_t one = 1;
    std::memcpy(f.bytes.data() + VERSION_MINOR_FIELD, &one, sizeof one);
    fmt::refresh_checksums(f.bytes);
    std::ofstream(dir / "old.areal", std::ios::binary)
        .write(reinterpret_cast<const char*>(f.bytes.data()), std::streamsize(f.bytes.size()));
    const Packed now(dir / "n.areal"), old(dir / "old.areal");  // both open, or throw
    AreaIntegral ia, ib;
    ASSERT_EQ(now.texture->integrate_rect(0.13, 0.27, 0.71, 0.94, {}, &ia), Status::ok);
    ASSERT_EQ(old.texture->integrate_rect(0.13, 0.27, 0.71, 0.94, {}, &ib), Status::ok);
    EXPECT_EQ(ia.integral.r, ib.integral.r);
    EXPECT_EQ(ia.integral.g, ib.integral.g);
    EXPECT_EQ(ia.integral.b, ib.integral.b);
    EXPECT_EQ(ia.integral.a, ib.integral.a);
    EXPECT_GT(ia.integral.a, 0.0);
}

}  // namespace
}  // namespace areal::packer::test
