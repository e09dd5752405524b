// Faults and hostile input for the tools (docs/FAULTS.md): no false success, nothing clobbered,
// no hangs, no memory bombs. Cases that could hang or exhaust memory on a regression run in a
// forked child under an alarm and resource limits, so a failure is a failed test, not a stuck
// or killed suite. Children pack with one thread (a fork keeps only the calling thread).
#include "packer_test_util.hpp"

#include "stderr_filter.hpp"

#include <areal/format/temporary_files.hpp>
#include <areal/packer/inspect.hpp>
#include <areal/packer/pack.hpp>
#include <areal/packer/render.hpp>

#include <chrono>
#include <csignal>
#include <fstream>
#include <functional>

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>

namespace areal::packer::test {
namespace {

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

struct ChildResult {
    bool exited = false;
    int code = -1;         ///< exit code: 0 the call returned, 1 it threw
    int signal = 0;        ///< the signal that ended it, if any
    double seconds = 0;    ///< wall time
    long max_rss_kib = 0;  ///< peak resident memory
    std::string message;   ///< the exception's what(), or "ok"
};

struct Limits {
    rlim_t address_space = 0;  ///< RLIMIT_AS: this many bytes above the child's current size
    rlim_t file_size = 0;      ///< RLIMIT_FSIZE bytes (0: none); SIGXFSZ is ignored
    unsigned alarm_seconds = 30;
};

ChildResult in_child(const std::function<void()>& f, const Limits& limits = {}) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe");
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        ::alarm(limits.alarm_seconds);
        if (limits.file_size) {
            std::signal(SIGXFSZ, SIG_IGN);
            const rlimit r{limits.file_size, limits.file_size};
            ::setrlimit(RLIMIT_FSIZE, &r);
        }
        if (limits.address_space) {
            std::ifstream statm("/proc/self/statm");
            unsigned long pages = 0;
            statm >> pages;
            const rlim_t now = rlim_t(pages) * rlim_t(::sysconf(_SC_PAGESIZE));
            const rlimit r{now + limits.address_space, now + limits.address_space};
            ::setrlimit(RLIMIT_AS, &r);
        }
        std::string message = "ok";
        int code = 0;
        try {
            f();
        } catch (const std::exception& e) {
            message = e.what();
            code = 1;
        }
        const ssize_t ignored = ::write(fds[1], message.data(), message.size());
        (void)ignored;
        ::_exit(code);
    }
    ::close(fds[1]);
    ChildResult r;
    char buf[4096];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
        r.message.append(buf, std::size_t(n));
    ::close(fds[0]);
    int status = 0;
    rusage usage{};
    ::wait4(pid, &status, 0, &usage);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.max_rss_kib = usage.ru_maxrss;
    r.exited = WIFEXITED(status);
    if (r.exited) r.code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    return r;
}

PackOptions one_thread() {
    PackOptions o;
    o.threads = 1;
    return o;
}

RenderOptions render_size(int w, int h) {
    RenderOptions o;
    o.width = w;
    o.height = h;
    o.threads = 1;
    return o;
}

void write_text(const std::string& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary);
    f << text;
}

std::string read_text(const std::string& path) {
    const auto b = slurp(path);
    return std::string(b.begin(), b.end());
}

/// A random RGB texture of n x n texels (incompressible as PNG: about 3 n^2 bytes).
std::string packed_noise(const TempDir& dir, int n) {
    write_image(dir / "noise.png", random_raw(n, n, 3, OIIO::TypeDesc::UINT8, 7));
    pack_file(dir / "noise.png", dir / "noise.areal");
    fs::remove(dir / "noise.png");
    return dir / "noise.areal";
}

// Expected: OpenImageIO's PNG writer ignores a failed write, so before the fix a render that
// ran out of room printed "rendered" over a truncated PNG. Now the image is encoded in memory
// and written by the format writer, which checks every write: the render fails, names the
// cause, and the old output is untouched with no temporary file left. RLIMIT_FSIZE makes the
// write fail as a full disk does (EFBIG instead of ENOSPC) without needing root.
TEST(Faults, RenderRefusesAShortWrite) {
    TempDir dir;
    const std::string tex = packed_noise(dir, 300);  // PNG of noise: about 270 KB
    write_text(dir / "out.png", "precious previous output");
    Limits limits;
    limits.file_size = 100 << 10;
    const ChildResult r =
        in_child([&] { render_file(tex, dir / "out.png", render_size(300, 300)); }, limits);
    EXPECT_EQ(r.code, 1) << r.message;
    EXPECT_TRUE(contains(r.message, "cannot write")) << r.message;
    EXPECT_TRUE(contains(r.message, "File too large")) << r.message;
    EXPECT_EQ(read_text(dir / "out.png"), "precious previous output");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"noise.areal", "out.png"}));
    // Control: the same render without the limit succeeds and replaces the file.
    render_file(tex, dir / "out.png", render_size(300, 300));
    EXPECT_GT(fs::file_size(dir / "out.png"), std::uintmax_t(100) << 10);
}

// The issue's own reproduction: a 1 MiB tmpfs holding an older out.png (needs root to mount;
// skipped otherwise). Expected: ENOSPC reported for render and for pack, the old file intact.
TEST(Faults, RenderAndPackOnAFullFileSystem) {
    TempDir dir;
    const std::string tex = packed_noise(dir, 700);  // PNG of noise: about 1.4 MB
    const std::string small = dir / "small";
    fs::create_directory(small);
    if (::mount("tmpfs", small.c_str(), "tmpfs", 0, "size=1m") != 0)
        GTEST_SKIP() << "cannot mount a tmpfs (not root?): " << std::strerror(errno);
    struct Unmount {
        std::string path;
        ~Unmount() { ::umount(path.c_str()); }
    } unmount{small};
    const std::string out = small + "/out.png";
    write_text(out, std::string(200 << 10, 'x'));
    try {
        render_file(tex, out, render_size(700, 700));
        ADD_FAILURE() << "render on a full file system succeeded";
    } catch (const PackError& e) {
        EXPECT_TRUE(contains(e.what(), "No space left on device")) << e.what();
    }
    EXPECT_EQ(fs::file_size(out), std::uintmax_t(200) << 10);
    write_image(dir / "in.png", random_raw(600, 600, 3, OIIO::TypeDesc::UINT8, 8));
    try {
        pack_file(dir / "in.png", small + "/out.areal");  // 3 MB or more, whatever the payload
        ADD_FAILURE() << "pack on a full file system succeeded";
    } catch (const PackError& e) {
        EXPECT_TRUE(contains(e.what(), "No space left on device")) << e.what();
    }
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(small)) left.push_back(e.path().filename());
    EXPECT_EQ(left, std::vector<std::string>{"out.png"});
}

/// What pack or render does with an output path.
using Writer = std::function<void(const std::string& output)>;

void check_output_rules(const TempDir& dir, const std::string& ext, const Writer& write) {
    auto error_of = [&](const std::string& out) -> std::string {
        try {
            write(out);
        } catch (const PackError& e) {
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
            return e.what();
        }
        return "succeeded";
    };
    // A FIFO: refused without being opened (opening it for writing would block).
    const std::string fifo = dir / ("f" + ext);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    std::string e = error_of(fifo);
    EXPECT_TRUE(contains(e, "is a FIFO, not a regular file")) << e;
    struct stat st {};
    ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    // A directory.
    fs::create_directory(dir / ("d" + ext));
    e = error_of(dir / ("d" + ext));
    EXPECT_TRUE(contains(e, "is a directory")) << e;
    EXPECT_TRUE(fs::is_directory(dir / ("d" + ext)));
    // A character device: a private copy of /dev/null (root only). Before the fix it became
    // a regular file; `-o /dev/null` as root would have replaced the system's.
    const std::string dev = dir / ("null" + ext);
    if (::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
        e = error_of(dev);
        EXPECT_TRUE(contains(e, "is a character device")) << e;
        ASSERT_EQ(::lstat(dev.c_str(), &st), 0);
        EXPECT_TRUE(S_ISCHR(st.st_mode));
        fs::remove(dev);
    }
    // A symbolic link to a file: the target is replaced, the link stays a link.
    write_text(dir / ("target" + ext), "old");
    fs::create_symlink("target" + ext, dir / ("link" + ext));
    EXPECT_EQ(error_of(dir / ("link" + ext)), "succeeded");
    EXPECT_TRUE(fs::is_symlink(dir / ("link" + ext)));
    EXPECT_EQ(fs::read_symlink(dir / ("link" + ext)), fs::path("target" + ext));
    EXPECT_GT(fs::file_size(dir / ("target" + ext)), 3u);
    // A dangling link creates its target.
    fs::create_symlink("made" + ext, dir / ("dangling" + ext));
    EXPECT_EQ(error_of(dir / ("dangling" + ext)), "succeeded");
    EXPECT_TRUE(fs::is_symlink(dir / ("dangling" + ext)));
    EXPECT_TRUE(fs::is_regular_file(dir / ("made" + ext)));
    // A link to a FIFO is refused like the FIFO.
    fs::create_symlink("f" + ext, dir / ("tofifo" + ext));
    e = error_of(dir / ("tofifo" + ext));
    EXPECT_TRUE(contains(e, "its link target")) << e;
    EXPECT_TRUE(contains(e, "is a FIFO")) << e;
    // A loop of links.
    fs::create_symlink("loop2" + ext, dir / ("loop1" + ext));
    fs::create_symlink("loop1" + ext, dir / ("loop2" + ext));
    e = error_of(dir / ("loop1" + ext));
    EXPECT_TRUE(contains(e, "too many levels of symbolic links")) << e;
    // A replaced file keeps its permission bits.
    write_text(dir / ("mode" + ext), "old");
    fs::permissions(dir / ("mode" + ext), fs::perms(0640));
    EXPECT_EQ(error_of(dir / ("mode" + ext)), "succeeded");
    EXPECT_EQ(fs::status(dir / ("mode" + ext)).permissions() & fs::perms::all, fs::perms(0640));
    // Nothing else was created: no temporary files.
    for (const std::string& name : dir.entries()) EXPECT_FALSE(contains(name, ".tmp-")) << name;
}

// Expected, for pack and render alike (docs/FAULTS.md "output paths"): a FIFO, directory or
// device is refused and left as it is; a symbolic link's target is replaced atomically and the
// link kept; a link to a non-regular file or a loop is refused; permissions carry over.
TEST(Faults, PackOutputRules) {
    TempDir dir;
    write_image(dir / "in.png", random_raw(8, 8, 3, OIIO::TypeDesc::UINT8, 4));
    check_output_rules(dir, ".areal",
                       [&](const std::string& out) { pack_file(dir / "in.png", out); });
    const Packed p(dir / "target.areal");  // the link's target is a valid texture now
}

TEST(Faults, RenderOutputRules) {
    TempDir dir;
    write_image(dir / "in.png", random_raw(8, 8, 3, OIIO::TypeDesc::UINT8, 4));
    pack_file(dir / "in.png", dir / "t.areal");
    check_output_rules(dir, ".png", [&](const std::string& out) {
        render_file(dir / "t.areal", out, render_size(8, 8));
    });
}

// Expected: a run killed by SIGKILL leaves its temporary file (nothing can catch SIGKILL);
// the next write of the same output removes it, because its name says which host and
// process wrote it and that process is gone. Controls that must survive: a file of a live
// process (pid 1), of another host, of another output, and a name not of our form.
TEST(Faults, StaleTemporaryFilesOfKilledRunsAreRemoved) {
    TempDir dir;
    write_image(dir / "in.png", random_raw(8, 8, 3, OIIO::TypeDesc::UINT8, 4));
    const std::string out = dir / "out.areal";
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    if (pid == 0) {
        const std::string tmp = areal::format::temporary_path(out, 0);
        write_text(tmp, "half a file");
        ::raise(SIGKILL);
        ::_exit(0);
    }
    ::close(fds[0]);
    ::close(fds[1]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    const std::vector<std::string> after_kill = dir.entries();
    ASSERT_EQ(after_kill.size(), 2u);  // in.png and the killed child's temporary
    const std::string stale = after_kill[1] == "in.png" ? after_kill[0] : after_kill[1];
    EXPECT_TRUE(contains(stale, "out.areal.tmp-")) << stale;
    EXPECT_TRUE(contains(stale, "-" + std::to_string(pid) + "-0")) << stale;

    // Controls, named as another host / a live process / another output would name them.
    const std::string ours = areal::format::temporary_path(out, 5);  // this process: alive
    const std::string tail = ours.substr(out.size() + 5);            // "<host>-<pid>-5"
    const std::string host = tail.substr(0, tail.find('-'));
    const std::string dead = std::to_string(pid);
    const std::vector<std::string> controls = {
        "out.areal.tmp-" + host + "-1-0",              // pid 1 exists
        "out.areal.tmp-otherhost-" + dead + "-0",      // another machine's
        "out.areal.tmp-" + host + "-" + dead + "-x",   // not our form
        "other.areal.tmp-" + host + "-" + dead + "-0"  // another output's
    };
    for (const std::string& c : controls) write_text(dir / c, "keep");
    pack_file(dir / "in.png", out);
    std::vector<std::string> expected = controls;
    expected.push_back("in.png");
    expected.push_back("out.areal");
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(dir.entries(), expected);
    EXPECT_EQ(areal::format::remove_stale_temporary_files(out), 0);
}

// Expected: a FIFO as input is refused at once by pack, info and render (before the fix each
// blocked forever in open()). Run in a child under an alarm so a regression fails, not hangs.
TEST(Faults, FifoInputsAreRefusedWithoutBlocking) {
    TempDir dir;
    const std::string fifo = dir / "in.png";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    Limits limits;
    limits.alarm_seconds = 10;
    ChildResult r = in_child([&] { pack_file(fifo, dir / "o.areal", one_thread()); }, limits);
    EXPECT_EQ(r.code, 1) << r.message << " signal " << r.signal;
    EXPECT_TRUE(contains(r.message, "is a FIFO, not a regular file")) << r.message;
    r = in_child([&] { describe_file(fifo); }, limits);
    EXPECT_EQ(r.code, 1) << r.message << " signal " << r.signal;
    EXPECT_TRUE(contains(r.message, "not a regular file")) << r.message;
    r = in_child([&] { render_file(fifo, dir / "o.png", render_size(4, 4)); }, limits);
    EXPECT_EQ(r.code, 1) << r.message << " signal " << r.signal;
    EXPECT_TRUE(contains(r.message, "not a regular file")) << r.message;
    r = in_child([&] { pack_to_memory(fifo, one_thread()); }, limits);
    EXPECT_EQ(r.code, 1) << r.message << " signal " << r.signal;
    // The tool too: its batch layer sizes and hashes inputs before packing them. timeout(1)
    // exits 124 if the command hangs; areal-pack's own failure is exit status 1.
    for (const std::string& args :
         {"pack '" + fifo + "' -o '" + (dir / "o.areal") + "'", "info '" + fifo + "'",
          "render '" + fifo + "' -o '" + (dir / "o.png") + "' --size 4x4"}) {
        const std::string cmd =
            "timeout 20 '" + std::string(AREAL_PACK_EXE) + "' " + args + " >/dev/null 2>&1";
        const int status = std::system(cmd.c_str());
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << args << ": " << status;
    }
}

/// A PNG of `size` bytes or so whose header claims w x h RGB (or RGBA) texels and whose body
/// is a few compressed zero rows: what an attacker sends.
std::string png_bomb(const std::string& path, std::uint32_t w, std::uint32_t h, bool rgba = false) {
    write_image(path, random_raw(1, 1, 3, OIIO::TypeDesc::UINT8, 1));
    std::vector<std::uint8_t> b = slurp(path);
    // IHDR is the first chunk: 8-byte signature, length, "IHDR", width, height (big-endian).
    auto put32 = [&](std::size_t at, std::uint32_t v) {
        for (int k = 0; k < 4; ++k) b[at + std::size_t(k)] = std::uint8_t(v >> (24 - 8 * k));
    };
    put32(16, w);
    put32(20, h);
    if (rgba) b[25] = 6;  // IHDR colour type: 2 RGB, 6 RGBA
    // Re-seal IHDR's CRC (over type + data) so the reader gets past the header.
    std::uint32_t crc = 0xFFFFFFFFu;
    for (std::size_t i = 12; i < 29; ++i) {
        crc ^= b[i];
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    put32(29, ~crc);
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
    return path;
}

// Expected: a tiny PNG claiming 13000 x 13000 fails in about the time it takes to read its
// body, without touching the 1.9 GiB its decoded texels would need (before the fix: the table was
// zero-filled first, 4.1 GB peak and 34 s). Under a budget smaller than the table it is refused
// from the header alone, saying how much it needs and which option sets the budget.
TEST(Faults, HeaderBombFailsFastWithoutTheMemory) {
    TempDir dir;
    const std::string bomb = png_bomb(dir / "bomb.png", 13000, 13000);
    EXPECT_LT(fs::file_size(bomb), 200u);
    Limits limits;
    limits.alarm_seconds = 20;
    ChildResult r = in_child([&] { pack_file(bomb, dir / "o.areal", one_thread()); }, limits);
    EXPECT_EQ(r.code, 1) << r.message << " signal " << r.signal;
    EXPECT_LT(r.seconds, 10.0) << r.message;
    // OpenImageIO's own whole-image PNG buffer (507 MB) is allocated but only the rows the
    // body holds are written; the table is not touched.
    EXPECT_LT(r.max_rss_kib, 1 << 20) << r.message;
    EXPECT_EQ(r.message.find('\n'), std::string::npos);

    PackOptions budget = one_thread();
    budget.max_memory_bytes = std::uint64_t(256) << 20;
    r = in_child([&] { pack_file(bomb, dir / "o.areal", budget); }, limits);
    EXPECT_EQ(r.code, 1) << r.message;
    EXPECT_LT(r.seconds, 10.0);
    EXPECT_LT(r.max_rss_kib, 400 << 10) << r.message;
    EXPECT_TRUE(contains(r.message, "13000x13000")) << r.message;
    // The blocked default decodes an 8-bit source onto its 2^-16 grid as int32: 13000^2 x 3
    // x 4 bytes (the 64-bit table's doubles would be 3.78 GiB).
    EXPECT_TRUE(contains(r.message, "a 1.89 GiB (2028000000 bytes) decoded table")) << r.message;
    EXPECT_TRUE(contains(r.message, "more than the budget of 256 MiB")) << r.message;
    EXPECT_TRUE(contains(r.message, "--max-memory")) << r.message;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"bomb.png"});
}

// Expected: the same for the other formats OpenImageIO reads (TGA, BMP, Radiance HDR, PNM):
// a header of a few dozen bytes claiming 13000 x 13000 fails in about the time its body
// takes to read, under 1 GiB of memory, with one line that names the file, and nothing left
// behind. (OpenImageIO's PNM reader fails a short body with no message: the packer says
// what the header claimed instead of "unknown error".)
TEST(Faults, HeaderBombsOfEveryRasterFormatFailFast) {
    TempDir dir;
    auto le16 = [](std::string* s, unsigned v) {
        s->push_back(char(v & 255)), s->push_back(char(v >> 8));
    };
    auto le32 = [&](std::string* s, std::uint32_t v) { le16(s, v & 0xffff), le16(s, v >> 16); };
    std::string tga(12, '\0');
    tga[2] = 2;  // uncompressed true colour
    le16(&tga, 13000), le16(&tga, 13000), tga.push_back(24), tga.push_back(0);
    std::string bmp = "BM";
    le32(&bmp, 54), le32(&bmp, 0), le32(&bmp, 54), le32(&bmp, 40), le32(&bmp, 13000),
        le32(&bmp, 13000), le16(&bmp, 1), le16(&bmp, 24);
    for (int k = 0; k < 6; ++k) le32(&bmp, k == 2 || k == 3 ? 2835 : 0);
    const std::vector<std::pair<std::string, std::string>> bombs = {
        {"bomb.tga", tga},
        {"bomb.bmp", bmp},
        {"bomb.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 13000 +X 13000\n"},
        {"bomb.ppm", "P6\n13000 13000\n255\n"}};
    Limits limits;
    limits.alarm_seconds = 20;
    for (const auto& [name, bytes] : bombs) {
        const std::string path = dir / name;
        std::ofstream(path, std::ios::binary) << bytes;
        const ChildResult r =
            in_child([&] { pack_file(path, dir / "o.areal", one_thread()); }, limits);
        EXPECT_EQ(r.code, 1) << name << ": " << r.message << " signal " << r.signal;
        EXPECT_LT(r.seconds, 10.0) << name;
        EXPECT_LT(r.max_rss_kib, 1 << 20) << name << ": " << r.message;
        EXPECT_EQ(r.message.find('\n'), std::string::npos) << name;
        EXPECT_TRUE(contains(r.message, name)) << r.message;
        EXPECT_FALSE(contains(r.message, "unknown error")) << r.message;
        fs::remove(path);
    }
    EXPECT_TRUE(dir.entries().empty());
}

// Expected: the output limit and the memory budget are those of the payload the pack writes
// (issue 11). A 16384^2 RGBA image's 64-bit table is 8.00 GiB, over the 4 GiB default output
// limit; its blocked table's size is not known from the header (at most 5.09 bytes per texel
// and channel, SPEC.md 3.6), so only its record and directory (8 MiB) are checked before
// decoding, and the pack goes on to the memory check (here a 256 MiB budget refuses it, from
// the header alone). Before the fix the blocked default was refused as a 8.00 GiB file.
TEST(Faults, OutputAndMemoryChecksUseTheChosenPayload) {
    TempDir dir;
    const std::string bomb = png_bomb(dir / "bomb.png", 16384, 16384, true);
    PackOptions o = one_thread();
    o.max_memory_bytes = std::uint64_t(256) << 20;
    try {
        pack_file(bomb, dir / "o.areal", o);
        ADD_FAILURE() << "accepted";
    } catch (const PackError& e) {
        EXPECT_TRUE(contains(e.what(), "--max-memory")) << e.what();
        EXPECT_FALSE(contains(e.what(), "--max-output-gib")) << e.what();
        EXPECT_TRUE(contains(e.what(), "a blocked table of at most 5.09 GiB")) << e.what();
    }
    try {
        pack_file(bomb, dir / "o.areal", exact64(o));
        ADD_FAILURE() << "accepted";
    } catch (const PackError& e) {
        EXPECT_TRUE(contains(e.what(), "would be 8.00 GiB")) << e.what();
        EXPECT_TRUE(contains(e.what(), "--max-output-gib")) << e.what();
    }
    o.max_output_bytes = std::uint64_t(1) << 20;  // below the directory alone
    try {
        pack_file(bomb, dir / "o.areal", o);
        ADD_FAILURE() << "accepted";
    } catch (const PackError& e) {
        EXPECT_TRUE(contains(e.what(), "would be at least 8.00 MiB")) << e.what();
    }
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"bomb.png"});

    // A real image: 512^2 RGBA, a smooth gradient. Its 64-bit table (8.03 MiB) is over a
    // 4 MiB limit and refused before decoding; the blocked table fits and is written. Under
    // a 200 KiB limit the blocked builder stops as the section passes it, naming the limit,
    // and writes nothing.
    RawImage img = random_raw(512, 512, 4, OIIO::TypeDesc::UINT8, 4);
    for (int j = 0; j < 512; ++j)
        for (int i = 0; i < 512; ++i)
            for (int c = 0; c < 4; ++c) img.at(i, j, c) = double((i / 2 + j / 3 + 40 * c) % 256);
    write_image(dir / "g.png", img);
    PackOptions lim = one_thread();
    lim.max_output_bytes = std::uint64_t(4) << 20;
    const PackSummary s = pack_file(dir / "g.png", dir / "g.areal", lim);
    EXPECT_LE(s.packed_bytes, lim.max_output_bytes);
    EXPECT_THROW(pack_file(dir / "g.png", dir / "g64.areal", exact64(lim)), PackError);
    lim.max_output_bytes = std::uint64_t(200) << 10;
    try {
        pack_file(dir / "g.png", dir / "g2.areal", lim);
        ADD_FAILURE() << "accepted";
    } catch (const PackError& e) {
        EXPECT_TRUE(contains(e.what(), "more than the limit of 200 KiB")) << e.what();
        EXPECT_TRUE(contains(e.what(), "(--max-output-gib)")) << e.what();
    }
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"bomb.png", "g.areal", "g.png"}));

    // pack_to_memory of a 1024^2 RGBA PNG: the 64-bit path holds its 32 MiB table twice (the
    // table and the assembled copy: ~87 MiB with OpenImageIO's buffer and a strip), the
    // blocked one the decoded table with the reading buffers (~54 MiB), then the section
    // and its copy: a 72 MiB budget admits blocked, not exact64.
    RawImage big = random_raw(1024, 1024, 4, OIIO::TypeDesc::UINT8, 5);
    for (int j = 0; j < 1024; ++j)
        for (int i = 0; i < 1024; ++i)
            for (int c = 0; c < 4; ++c) big.at(i, j, c) = double((i / 4 + j / 5 + 60 * c) % 256);
    write_image(dir / "b.png", big);
    PackOptions mem = one_thread();
    mem.max_memory_bytes = std::uint64_t(72) << 20;
    EXPECT_NO_THROW(pack_to_memory(dir / "b.png", mem));
    try {
        pack_to_memory(dir / "b.png", exact64(mem));
        ADD_FAILURE() << "accepted";
    } catch (const PackError& e) {
        EXPECT_TRUE(contains(e.what(), "--max-memory")) << e.what();
    }
}

// Expected: an integer source packed to the blocked payload is decoded straight onto its
// 2^-16 grid as int32 (4 bytes per texel and channel, not the 8 of a double table): on a
// 2048^2 RGB PNG (a 96 MiB double table) its peak memory is at least 32 MiB below the
// exact64 pack's, which holds the double table (before the change the two were within a few
// MiB). The bytes are the double path's (checked on the samples and the 4096^2 noise with
// cmp, docs/BENCHMARKS.md), and the values against the colour reference (PackFormats).
TEST(Faults, BlockedIntegerSourcesDecodeToHalfTheMemory) {
    TempDir dir;
    RawImage img = random_raw(2048, 2048, 3, OIIO::TypeDesc::UINT8, 3);
    for (int j = 0; j < 2048; ++j)
        for (int i = 0; i < 2048; ++i)
            for (int c = 0; c < 3; ++c) img.at(i, j, c) = double((i / 8 + j / 9 + 50 * c) % 256);
    write_image(dir / "g.png", img);
    const ChildResult blocked =
        in_child([&] { pack_file(dir / "g.png", dir / "b.areal", one_thread()); });
    const ChildResult exact =
        in_child([&] { pack_file(dir / "g.png", dir / "e.areal", exact64(one_thread())); });
    ASSERT_EQ(blocked.code, 0) << blocked.message;
    ASSERT_EQ(exact.code, 0) << exact.message;
    std::printf("peak RSS: blocked %ld KiB, exact64 %ld KiB\n", blocked.max_rss_kib,
                exact.max_rss_kib);
    EXPECT_LT(blocked.max_rss_kib + (32 << 10), exact.max_rss_kib);
}

// Expected: when the budget allows a pack but the system refuses the memory (here an address
// space limit), the message says what was being allocated, how much, and which option; not
// "std::bad_alloc".
TEST(Faults, OutOfMemorySaysWhatAndHowMuch) {
    TempDir dir;
    // Gradients, not noise: they compress, so writing the test images is quick.
    auto gradient = [](int n) {
        RawImage img = random_raw(n, n, 3, OIIO::TypeDesc::UINT8, 9);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                for (int c = 0; c < 3; ++c) img.at(i, j, c) = double((i + 2 * j + c) % 256);
        return img;
    };
    write_image(dir / "in.png", gradient(1000));
    PackOptions o = one_thread();
    o.max_memory_bytes = std::uint64_t(1) << 40;  // the budget says yes
    Limits limits;
    limits.address_space = rlim_t(300) << 20;  // a 24 MB table, OIIO's 3 MB buffer: fits
    ChildResult r = in_child([&] { pack_file(dir / "in.png", dir / "o.areal", o); }, limits);
    EXPECT_EQ(r.code, 0) << r.message;             // control: it fits
    write_image(dir / "big.png", gradient(2600));  // a 162 MB table: does not fit
    limits.address_space = rlim_t(120) << 20;
    r = in_child([&] { pack_file(dir / "big.png", dir / "o.areal", o); }, limits);
    EXPECT_EQ(r.code, 1) << r.message;
    EXPECT_TRUE(contains(r.message, "out of memory allocating")) << r.message;
    EXPECT_TRUE(contains(r.message, "MiB")) << r.message;
    EXPECT_TRUE(contains(r.message, "--max-memory")) << r.message;
    EXPECT_FALSE(contains(r.message, "std::bad_alloc")) << r.message;
    // render --size 16384x16384 needs 8 GiB of means: checked against the budget first.
    RenderOptions ro = render_size(16384, 16384);
    ro.max_memory_bytes = std::uint64_t(1) << 30;
    try {
        render_file(dir / "o.areal", dir / "r.png", ro);
        ADD_FAILURE() << "accepted";
    } catch (const PackError& e) {
        EXPECT_TRUE(contains(e.what(), "rendering 16384x16384 pixels needs")) << e.what();
        EXPECT_TRUE(contains(e.what(), "more than the budget of 1.00 GiB")) << e.what();
    }
}

// Expected: pack_to_memory returns exactly the bytes pack_file writes, with the same summary,
// and the same errors.
TEST(Faults, PackToMemoryMatchesPackFile) {
    TempDir dir;
    write_image(dir / "in.png", random_raw(37, 21, 4, OIIO::TypeDesc::UINT8, 5));
    const PackSummary from_file = pack_file(dir / "in.png", dir / "o.areal");
    PackSummary from_memory;
    const std::vector<std::uint8_t> bytes = pack_to_memory(dir / "in.png", {}, &from_memory);
    EXPECT_EQ(bytes, slurp(dir / "o.areal"));
    EXPECT_EQ(from_memory.packed_bytes, bytes.size());
    EXPECT_EQ(from_memory.packed_bytes, from_file.packed_bytes);
    EXPECT_EQ(from_memory.fraction_bits, from_file.fraction_bits);
    EXPECT_THROW(pack_to_memory(dir / "missing.png"), PackError);
}

// Expected: inside a StderrFilter, libpng's own error lines (duplicates of the message the
// packer throws) are dropped and every other line reaches stderr, in order, afterwards.
TEST(Faults, StderrFilterDropsOnlyLibpngErrorLines) {
    TempDir dir;
    const std::string captured = dir / "stderr.txt";
    std::fflush(stderr);
    const int saved = ::dup(2);
    const int file = ::open(captured.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_GE(file, 0);
    ::dup2(file, 2);
    ::close(file);
    {
        const StderrFilter filter;
        std::fputs("libpng error: Not enough image data\n", stderr);
        std::fputs("a sanitizer or TBB message\n", stderr);
        const StderrFilter nested;
        std::fputs("libpng warning: iCCP: known incorrect sRGB profile\n", stderr);
    }
    std::fflush(stderr);
    ::dup2(saved, 2);
    ::close(saved);
    EXPECT_EQ(read_text(captured),
              "a sanitizer or TBB message\nlibpng warning: iCCP: known incorrect sRGB profile\n");
}

}  // namespace
}  // namespace areal::packer::test
