// Failures leave nothing behind: no output, no temporary file, an existing output untouched,
// the input never modified (SPEC.md 4).
#include "packer_test_util.hpp"

#include <areal/packer/pack.hpp>

namespace areal::packer::test {
namespace {

std::string pack_error(const std::string& in, const std::string& out) {
    try {
        pack_file(in, out);
    } catch (const PackError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
        return m;
    }
    ADD_FAILURE() << "pack of " << in << " succeeded";
    return {};
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

TEST(Atomic, MalformedInputsLeaveNoOutput) {
    TempDir dir;
    {
        std::ofstream f(dir / "garbage.png", std::ios::binary);
        f << "this is not a PNG at all, just text with a .png name";
    }
    write_image(dir / "good.png", random_raw(50, 40, 3, OIIO::TypeDesc::UINT8, 3));
    const auto good = slurp(dir / "good.png");
    {
        std::ofstream f(dir / "truncated.png", std::ios::binary);
        f.write(reinterpret_cast<const char*>(good.data()), std::streamsize(good.size() / 2));
    }
    { std::ofstream f(dir / "empty.exr", std::ios::binary); }
    std::string e = pack_error(dir / "garbage.png", dir / "out.areal");
    EXPECT_TRUE(contains(e, "cannot read image")) << e;
    EXPECT_TRUE(contains(e, "garbage.png")) << e;
    e = pack_error(dir / "truncated.png", dir / "out.areal");
    EXPECT_TRUE(contains(e, "truncated.png")) << e;
    e = pack_error(dir / "empty.exr", dir / "out.areal");
    EXPECT_TRUE(contains(e, "empty.exr")) << e;
    e = pack_error(dir / "missing.png", dir / "out.areal");
    EXPECT_TRUE(contains(e, "does not exist")) << e;
    e = pack_error(dir.path.string(), dir / "out.areal");
    EXPECT_TRUE(contains(e, "is a directory")) << e;
    EXPECT_EQ(dir.entries(),
              (std::vector<std::string>{"empty.exr", "garbage.png", "good.png", "truncated.png"}));
}

TEST(Atomic, ExistingOutputUntouchedOnFailure) {
    TempDir dir;
    {
        std::ofstream f(dir / "bad.png", std::ios::binary);
        f << "\x89PNG\r\n\x1a\n but then nothing valid";
    }
    {
        std::ofstream f(dir / "out.areal", std::ios::binary);
        f << "precious previous output";
    }
    const auto before = slurp(dir / "out.areal");
    pack_error(dir / "bad.png", dir / "out.areal");
    EXPECT_EQ(slurp(dir / "out.areal"), before);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"bad.png", "out.areal"}));
}

TEST(Atomic, UnwritableOutputs) {
    TempDir dir;
    write_image(dir / "in.png", random_raw(8, 8, 3, OIIO::TypeDesc::UINT8, 4));
    const auto input = slurp(dir / "in.png");
    std::string e = pack_error(dir / "in.png", dir / "no/such/dir/out.areal");
    EXPECT_TRUE(contains(e, "does not exist")) << e;
    fs::create_directory(dir.path / "adir");
    e = pack_error(dir / "in.png", dir / "adir");
    EXPECT_TRUE(contains(e, "is a directory")) << e;
    e = pack_error(dir / "in.png", dir / "in.png");  // would replace the input
    EXPECT_TRUE(contains(e, "is the input file")) << e;
    EXPECT_EQ(slurp(dir / "in.png"), input);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"adir", "in.png"}));
    EXPECT_TRUE(fs::is_empty(dir.path / "adir"));
}

TEST(Atomic, SuccessReplacesAndLeavesNoTemporary) {
    TempDir dir;
    write_image(dir / "in.png", random_raw(8, 8, 3, OIIO::TypeDesc::UINT8, 4));
    {
        std::ofstream f(dir / "out.areal", std::ios::binary);
        f << "old";
    }
    pack_file(dir / "in.png", dir / "out.areal");
    const Packed p(dir / "out.areal");  // a valid packed texture now
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"in.png", "out.areal"}));
}

}  // namespace
}  // namespace areal::packer::test
