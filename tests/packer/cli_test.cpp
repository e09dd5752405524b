// The areal-pack CLI as a child process: exit codes (0 ok, 1 failure, 2 usage) and one-line
// error messages on stderr.
#include "packer_test_util.hpp"

#include <sys/wait.h>

namespace areal::packer::test {
namespace {

struct CliRun {
    int code = -1;
    std::string out, err;
};

/// Runs areal-pack with `args` (already shell-quoted by the caller where needed).
CliRun run(const TempDir& dir, const std::string& args) {
    const std::string out = dir / "stdout.txt", err = dir / "stderr.txt";
    const std::string cmd =
        std::string("'") + AREAL_PACK_EXE + "' " + args + " >'" + out + "' 2>'" + err + "'";
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    const auto o = slurp(out), e = slurp(err);
    r.out.assign(o.begin(), o.end());
    r.err.assign(e.begin(), e.end());
    fs::remove(out);
    fs::remove(err);
    return r;
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

/// One line, ending in a newline, starting "areal-pack: error: ".
void expect_one_error_line(const CliRun& r) {
    EXPECT_EQ(r.err.rfind("areal-pack: error: ", 0), 0u) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.back(), '\n') << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

std::string q(const std::string& s) { return "'" + s + "'"; }

TEST(Cli, PackInfoRenderSucceed) {
    TempDir dir;
    write_image(dir / "in.png", random_raw(20, 10, 3, OIIO::TypeDesc::UINT8, 1));
    CliRun r = run(dir, "pack " + q(dir / "in.png") + " -o " + q(dir / "t.areal"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "20x10")) << r.out;
    EXPECT_TRUE(contains(r.out, "bytes packed vs 600 bytes source")) << r.out;
    EXPECT_TRUE(r.err.empty()) << r.err;
    r = run(dir, "info " + q(dir / "t.areal"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "RBLK")) << r.out;  // the default payload
    EXPECT_FALSE(contains(r.out, "RSAT")) << r.out;
    r = run(dir, "pack " + q(dir / "in.png") + " -o " + q(dir / "x.areal") + " --payload exact64");
    EXPECT_EQ(r.code, 0) << r.err;
    r = run(dir, "info " + q(dir / "x.areal"));
    EXPECT_TRUE(contains(r.out, "RSAT")) << r.out;
    EXPECT_FALSE(contains(r.out, "RBLK")) << r.out;
    r = run(dir, "pack " + q(dir / "in.png") + " -o " + q(dir / "b.areal") + " --payload blocked");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(slurp(dir / "b.areal"), slurp(dir / "t.areal"));
    r = run(dir, "render " + q(dir / "t.areal") + " -o " + q(dir / "r.png") + " --size 7x3");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "r.png"));
    r = run(dir, "pack " + q(dir / "in.png") + " -o " + q(dir / "l.areal") +
                     " --colorspace linear --threads 1");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "linear")) << r.out;
    r = run(dir, "pack " + q(dir / "in.png") + " -o " + q(dir / "n.areal") + " --sync");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(slurp(dir / "n.areal"), slurp(dir / "t.areal"));
}

TEST(Cli, HelpAndVersion) {
    TempDir dir;
    for (const char* args : {"--help", "pack --help", "info --help", "render --help"}) {
        const CliRun r = run(dir, args);
        EXPECT_EQ(r.code, 0) << args;
        EXPECT_TRUE(contains(r.out, "Usage")) << args << ": " << r.out;
    }
    const CliRun r = run(dir, "--version");
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(contains(r.out, "areal-pack ")) << r.out;
}

TEST(Cli, UsageErrorsExit2) {
    TempDir dir;
    // (render without --size is not a usage error: the size defaults to the source's.)
    for (const char* args : {"", "frobnicate", "pack", "pack x.png", "render x.areal",
                             "pack x.png -o y.areal --colorspace rec709"}) {
        const CliRun r = run(dir, args);
        EXPECT_EQ(r.code, 2) << "'" << args << "': " << r.err;
        expect_one_error_line(r);
    }
}

TEST(Cli, FailuresExit1WithOneLine) {
    TempDir dir;
    write_image(dir / "in.png", random_raw(8, 8, 3, OIIO::TypeDesc::UINT8, 1));
    {
        std::ofstream f(dir / "bad.png");
        f << "not an image";
    }
    CliRun r = run(dir, "pack " + q(dir / "missing.png") + " -o " + q(dir / "o.areal"));
    EXPECT_EQ(r.code, 1);
    expect_one_error_line(r);
    EXPECT_TRUE(contains(r.err, "missing.png")) << r.err;

    r = run(dir, "pack " + q(dir / "bad.png") + " -o " + q(dir / "o.areal"));
    EXPECT_EQ(r.code, 1);
    expect_one_error_line(r);
    EXPECT_TRUE(contains(r.err, "bad.png")) << r.err;

    // A truncated PNG: libpng prints its own diagnostic to stderr, which must not add a line.
    write_image(dir / "big.png", random_raw(100, 100, 3, OIIO::TypeDesc::UINT8, 2));
    {
        const auto bytes = slurp(dir / "big.png");
        std::ofstream f(dir / "cut.png", std::ios::binary);
        f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size() / 2));
    }
    r = run(dir, "pack " + q(dir / "cut.png") + " -o " + q(dir / "o.areal"));
    EXPECT_EQ(r.code, 1);
    expect_one_error_line(r);
    EXPECT_TRUE(contains(r.err, "cut.png")) << r.err;

    r = run(dir, "pack " + q(dir / "in.png") + " -o " + q(dir / "nodir/o.areal"));
    EXPECT_EQ(r.code, 1);
    expect_one_error_line(r);
    EXPECT_TRUE(contains(r.err, "nodir")) << r.err;

    r = run(dir, "info " + q(dir / "in.png"));
    EXPECT_EQ(r.code, 1);
    expect_one_error_line(r);
    EXPECT_TRUE(contains(r.err, "bad magic")) << r.err;
    EXPECT_FALSE(fs::exists(dir / "o.areal"));

    ASSERT_EQ(run(dir, "pack " + q(dir / "in.png") + " -o " + q(dir / "t.areal")).code, 0);
    for (const char* size : {"0x4", "abc", "70000x2", "4x"}) {
        r = run(dir,
                "render " + q(dir / "t.areal") + " -o " + q(dir / "r.png") + " --size " + q(size));
        EXPECT_EQ(r.code, 2) << size;
        expect_one_error_line(r);
        EXPECT_TRUE(contains(r.err, "bad --size")) << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "r.png"));
}

}  // namespace
}  // namespace areal::packer::test
