// Batch packing, META, --update, depfiles and progress text, through the library.
//
// Images are tiny (at most 16x16) so the whole file runs in well under a second.
#include <areal/format/meta.hpp>
#include <areal/format/reader.hpp>
#include <areal/format/writer.hpp>
#include <areal/packer/batch.hpp>
#include <areal/packer/inspect.hpp>
#include <areal/packer/metadata.hpp>
#include <areal/packer/progress.hpp>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
namespace afmt = areal::format;
using namespace areal::packer;

namespace {

class BatchTest : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::temp_directory_path() /
                ("areal_batch_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    /// A w x h RGB8 PNG whose texels depend on `seed`, so different seeds differ.
    std::string image(const std::string& name, int w, int h, int seed) {
        const std::string path = (m_dir / name).string();
        std::vector<unsigned char> px(std::size_t(w * h * 3));
        for (std::size_t i = 0; i < px.size(); ++i)
            px[i] = (unsigned char)((i * 37 + seed * 11) % 251);
        auto out = OIIO::ImageOutput::create(path);
        EXPECT_TRUE(out);
        OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
        EXPECT_TRUE(out->open(path, spec));
        EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
        out->close();
        return path;
    }
    std::string text_file(const std::string& name, const std::string& text) {
        const std::string path = (m_dir / name).string();
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    static std::vector<char> bytes(const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
    std::string dir(const std::string& sub = "") const { return (m_dir / sub).string(); }

    fs::path m_dir;
};

std::string lookup(const Metadata& m, const std::string& key) {
    for (const auto& [k, v] : m)
        if (k == key) return v;
    return "";
}

}  // namespace

// FIPS 180-2 appendix B.1: SHA-256("abc"). An independent reference for the hash.
TEST(Metadata, Sha256KnownVector) {
    EXPECT_EQ(sha256_text("abc"),
              "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256_text(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Meta, EncodeIsCanonicalAndValid) {
    const auto a = afmt::encode_meta({{"b.key", "2"}, {"a", "1 é"}});
    const auto b = afmt::encode_meta({{"a", "1 é"}, {"b.key", "2"}});
    EXPECT_EQ(a, b);  // order of the caller's pairs does not matter
    std::string error;
    ASSERT_TRUE(afmt::check_meta_section(a.data(), 0, a.size(), &error)) << error;
    ASSERT_EQ(afmt::meta_entry_count(a.data()), 2u);
    EXPECT_EQ(afmt::meta_entry(a.data(), 0).key, "a");
    EXPECT_EQ(afmt::meta_entry(a.data(), 0).value, "1 é");
    EXPECT_EQ(afmt::meta_entry(a.data(), 1).key, "b.key");
    EXPECT_EQ(16u + (8 + 1 + 4) + (8 + 5 + 1), a.size());  // SPEC.md 3.4 layout, by hand
    EXPECT_TRUE(afmt::encode_meta({}).empty());
    EXPECT_THROW(afmt::encode_meta({{"Upper", "x"}}), std::invalid_argument);
    EXPECT_THROW(afmt::encode_meta({{"a", "x"}, {"a", "y"}}), std::invalid_argument);
    EXPECT_THROW(afmt::encode_meta({{"a", "line\nbreak"}}), std::invalid_argument);
}

// Each rule of SPEC.md 3.4 rejects a section that breaks it, with a message saying which.
TEST(Meta, ValidatorRejectsEachViolation) {
    const auto good = afmt::encode_meta({{"a", "xy"}, {"b", "z"}});
    struct Case {
        const char* what;
        std::size_t at;
        std::uint8_t value;
        const char* message;
    };
    const Case cases[] = {
        {"reserved word", 4, 1, "reserved"},
        {"entry count", 0, 65, "entry_count"},
        {"key length 0", 16, 0, "key_length 0"},
        {"value past end", 20, 200, "past the section"},
        {"key byte", 24, 'A', "key byte 0x41"},
        {"second key not after first", 24 + 3 + 8, 'a', "not after"},
        {"value control byte", 25, 0x01, "not printable UTF-8"},
        {"value bad UTF-8", 25, 0xC0, "not printable UTF-8"},
    };
    for (const Case& c : cases) {
        auto bad = good;
        bad[c.at] = c.value;
        std::string error;
        EXPECT_FALSE(afmt::check_meta_section(bad.data(), 128, bad.size(), &error)) << c.what;
        EXPECT_NE(error.find(c.message), std::string::npos) << c.what << ": " << error;
        EXPECT_NE(error.find("META section (offset 128)"), std::string::npos) << error;
    }
    auto longer = good;
    longer.push_back(0);
    std::string error;
    EXPECT_FALSE(afmt::check_meta_section(longer.data(), 0, longer.size(), &error));
    EXPECT_NE(error.find("entries end at"), std::string::npos) << error;
    // Overlong encoding of '/', a surrogate, and a truncated sequence.
    for (const char* v : {"\xC0\xAF", "\xED\xA0\x80", "\xE2\x82"}) {
        const std::string value(v);
        auto s = afmt::encode_meta({{"a", "xx"}});
        s.resize(s.size() - 2);
        s[20] = std::uint8_t(value.size());
        s.insert(s.end(), value.begin(), value.end());
        EXPECT_FALSE(afmt::check_meta_section(s.data(), 0, s.size(), &error)) << error;
    }
}

// read_texture() validates META through the hook: a packed file with a bad META is rejected.
TEST_F(BatchTest, ReaderValidatesMetaSection) {
    PackOptions options;
    options.metadata = {{"areal.test", "ok"}};
    const std::string out = dir("m.areal");
    pack_file(image("m.png", 4, 4, 1), out, options);
    EXPECT_EQ(lookup(read_metadata(out), "areal.test"), "ok");
    EXPECT_NE(describe_file(out).find("  areal.test = ok\n"), std::string::npos);

    std::vector<char> raw = bytes(out);
    std::vector<std::uint64_t> words((raw.size() + 7) / 8);
    std::memcpy(words.data(), raw.data(), raw.size());
    const std::uint8_t* meta = nullptr;
    std::uint64_t meta_size = 0;
    ASSERT_TRUE(afmt::find_section(words.data(), raw.size(), afmt::TAG_META, &meta, &meta_size));
    const std::size_t at = std::size_t(meta - reinterpret_cast<const std::uint8_t*>(words.data()));
    std::vector<std::uint8_t> file(raw.begin(), raw.end());
    file[at + 24] = 'A';  // first key byte: not allowed
    afmt::refresh_checksums(file);
    std::memcpy(words.data(), file.data(), file.size());
    afmt::TextureView view;
    std::string error;
    EXPECT_FALSE(afmt::read_texture(words.data(), file.size(), {}, &view, &error));
    EXPECT_NE(error.find("META section"), std::string::npos) << error;
}

TEST_F(BatchTest, BadFileInTheMiddleFailsAloneAndOthersPack) {
    std::vector<std::string> inputs = {image("a.png", 8, 8, 1), image("b.png", 5, 3, 2),
                                       text_file("bad.png", "this is not a PNG"),
                                       image("d.png", 16, 2, 3), image("e.png", 1, 1, 4)};
    const auto entries = entries_for_inputs(inputs, dir("out") + "/", {});
    BatchOptions options;
    options.create_directories = true;
    const BatchResult r = run_batch(entries, options);
    EXPECT_EQ(r.packed, 4u);
    EXPECT_EQ(r.failed, 1u);
    EXPECT_EQ(r.entries[2].status, EntryStatus::failed);
    EXPECT_NE(r.entries[2].message.find("bad.png"), std::string::npos) << r.entries[2].message;
    EXPECT_EQ(r.entries[2].message.find('\n'), std::string::npos);
    EXPECT_FALSE(fs::exists(dir("out/bad.areal")));
    for (const char* name : {"a", "b", "d", "e"}) {
        EXPECT_TRUE(fs::exists(dir("out/") + name + ".areal")) << name;
        EXPECT_NO_THROW(describe_file(dir("out/") + name + ".areal"));
    }
    EXPECT_EQ(batch_summary(r), "5 files: 4 packed, 0 up to date, 1 failed");
}

// Names and bytes do not depend on entry order, jobs or threads.
TEST_F(BatchTest, OutputsIndependentOfOrderAndThreads) {
    std::vector<std::string> inputs;
    for (int i = 0; i < 6; ++i)
        inputs.push_back(image("t" + std::to_string(i) + ".png", 3 + 2 * i, 16 - i, i));
    const auto run = [&](std::vector<std::string> in, int threads, int jobs,
                         const std::string& out) {
        BatchOptions o;
        o.threads = threads;
        o.jobs = jobs;
        o.create_directories = true;
        const BatchResult r = run_batch(entries_for_inputs(in, dir(out) + "/", {}), o);
        EXPECT_EQ(r.packed, in.size());
    };
    run(inputs, 1, 1, "serial");
    std::vector<std::string> reversed(inputs.rbegin(), inputs.rend());
    run(reversed, 2, 4, "parallel");
    for (int i = 0; i < 6; ++i) {
        const std::string name = "/t" + std::to_string(i) + ".areal";
        EXPECT_EQ(bytes(dir("serial") + name), bytes(dir("parallel") + name)) << name;
        EXPECT_FALSE(bytes(dir("serial") + name).empty());
    }
}

TEST_F(BatchTest, CollidingOutputsAllFailWhateverTheOrder) {
    fs::create_directories(dir("x"));
    fs::create_directories(dir("y"));
    const std::string a = image("x/same.png", 2, 2, 1), b = image("y/same.png", 2, 2, 2);
    for (const auto& order : {std::vector<std::string>{a, b}, std::vector<std::string>{b, a}}) {
        const BatchResult r = run_batch(entries_for_inputs(order, dir("out") + "/", {}), {});
        EXPECT_EQ(r.failed, 2u);
        EXPECT_NE(r.entries[0].message.find("several inputs"), std::string::npos);
        EXPECT_EQ(r.entries[0].message, r.entries[1].message);
    }
    EXPECT_FALSE(fs::exists(dir("out/same.areal")));
}

TEST_F(BatchTest, UpdateSkipsUpToDateAndRebuildsChanged) {
    const std::string a = image("a.png", 4, 4, 1), b = image("b.png", 4, 4, 2);
    BatchOptions o;
    o.update = true;
    o.create_directories = true;
    const auto entries = entries_for_inputs({a, b}, dir("out") + "/", {});
    EXPECT_EQ(run_batch(entries, o).packed, 2u);
    const auto first = bytes(dir("out/a.areal"));
    const BatchResult again = run_batch(entries, o);
    EXPECT_EQ(again.up_to_date, 2u);
    EXPECT_EQ(again.packed, 0u);

    // New content in a (and a later mtime): only a repacks.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    image("a.png", 4, 4, 7);
    BatchResult r = run_batch(entries, o);
    EXPECT_EQ(r.entries[0].status, EntryStatus::packed);
    EXPECT_EQ(r.entries[1].status, EntryStatus::up_to_date);
    EXPECT_NE(bytes(dir("out/a.areal")), first);

    // Different options: both repack.
    PackOptions linear;
    linear.color_space = ColorSpace::linear;
    r = run_batch(entries_for_inputs({a, b}, dir("out") + "/", linear), o);
    EXPECT_EQ(r.packed, 2u);

    // An input newer than its output repacks even with the same content (make's rule), and
    // a damaged output is repacked rather than trusted.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    fs::last_write_time(b, fs::file_time_type::clock::now());
    { std::ofstream(dir("out/a.areal"), std::ios::binary | std::ios::app) << "x"; }
    r = run_batch(entries_for_inputs({a, b}, dir("out") + "/", linear), o);
    EXPECT_EQ(r.packed, 2u);
    // Without --update everything packs.
    o.update = false;
    EXPECT_EQ(run_batch(entries_for_inputs({a, b}, dir("out") + "/", linear), o).packed, 2u);
}

// The build key is deterministic: no paths and no times. The same bytes elsewhere give the
// same key and the same file.
TEST_F(BatchTest, BuildKeyIgnoresPathsAndTimes) {
    fs::create_directories(dir("p/q"));
    const std::string a = image("k.png", 3, 3, 5);
    fs::copy_file(a, dir("p/q/k.png"));
    const BatchResult r =
        run_batch({{a, dir("one.areal"), {}}, {dir("p/q/k.png"), dir("p/two.areal"), {}}}, {});
    ASSERT_EQ(r.packed, 2u);
    const Metadata m = read_metadata(dir("one.areal"));
    EXPECT_EQ(lookup(m, META_BUILD_KEY), lookup(read_metadata(dir("p/two.areal")), META_BUILD_KEY));
    EXPECT_EQ(bytes(dir("one.areal")), bytes(dir("p/two.areal")));
    EXPECT_EQ(lookup(m, META_INPUT_SHA256), sha256_file(a));
    EXPECT_EQ(lookup(m, META_OPTIONS),
              "colorspace=auto;payload=blocked;max-level=-1;finest-footprint=0");
    EXPECT_EQ(lookup(m, META_BUILD_KEY), build_key({sha256_file(a)}, {}));
    EXPECT_TRUE(std::regex_match(lookup(m, META_BUILD_KEY), std::regex("[0-9a-f]{64}")));
}

TEST_F(BatchTest, DepfileTextEscapesAndSkipsFailures) {
    const std::string good = image("my tex#1.png", 2, 2, 1);
    const std::string bad = text_file("bad.png", "no");
    const std::vector<BatchEntry> entries = {{good, dir("o/my tex#1.areal"), {}},
                                             {bad, dir("o/bad.areal"), {}}};
    BatchOptions o;
    o.create_directories = true;
    const BatchResult r = run_batch(entries, o);
    const auto esc = [](std::string s) {
        std::string t;
        for (char c : s) {
            if (c == ' ' || c == '#') t += '\\';
            t += c;
        }
        return t;
    };
    EXPECT_EQ(depfile_text(entries, r), esc(dir("o/my tex#1.areal")) + ": " + esc(good) + "\n");
}

TEST_F(BatchTest, ManifestEntries) {
    fs::create_directories(dir("assets"));
    image("assets/a.png", 2, 2, 1);
    const std::string manifest = text_file("m.json",
                                           R"({"defaults": {"colorspace": "linear"},
            "textures": [{"input": "assets/a.png", "output": "out/a.areal"},
                         {"input": "assets/b.png", "colorspace": "srgb",
                          "payload": "exact64"}]})");
    auto entries = entries_from_manifest(manifest, "", {});
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].input, dir("assets/a.png"));
    EXPECT_EQ(entries[0].output, dir("out/a.areal"));
    EXPECT_EQ(entries[0].options.color_space, ColorSpace::linear);
    EXPECT_EQ(entries[1].output, dir("b.areal"));
    EXPECT_EQ(entries[1].options.color_space, ColorSpace::srgb);
    EXPECT_EQ(entries[1].options.payload, RasterPayloadChoice::exact64);
    EXPECT_EQ(entries[0].options.payload, RasterPayloadChoice::blocked);  // the default
    entries = entries_from_manifest(manifest, dir("elsewhere"), {});
    EXPECT_EQ(entries[1].output, dir("elsewhere/b.areal"));

    const auto error_of = [&](const std::string& text) {
        try {
            entries_from_manifest(text_file("bad.json", text), "", {});
        } catch (const PackError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(error_of(R"([{"input": "a.png", "colourspace": "srgb"}])")
                  .find("textures[0]: unknown key 'colourspace'"),
              std::string::npos);
    EXPECT_NE(error_of(R"([{"output": "a.areal"}])").find("'input'"), std::string::npos);
    EXPECT_NE(error_of(R"({"textures": [}")").find("bad.json"), std::string::npos);
    EXPECT_NE(error_of(R"([{"input": "a.png", "colorspace": "cmyk"}])").find("cmyk"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"texture": []})").find("unknown key 'texture'"), std::string::npos);
    EXPECT_NE(error_of(R"([{"input": "a.png", "payload": "zip"}])").find("'payload'"),
              std::string::npos);
}

TEST(Progress, TextAndBar) {
    EXPECT_EQ(progress_text(0, 200, 0, 10 << 20, 0.0),
              "0/200 files, 0 B of 10.0 MiB, 0 B/s, ETA ?");
    // 2.5 MiB in 2 s: 1.25 MiB/s, 7.5 MiB left: 6 s.
    EXPECT_EQ(progress_text(50, 200, 5 << 19, 10 << 20, 2.0),
              "50/200 files, 2.5 MiB of 10.0 MiB, 1.2 MiB/s, ETA 0:06");
    EXPECT_EQ(progress_text(1, 1, 1, 1, 4000.0).substr(0, 5), "1/1 f");
    EXPECT_EQ(progress_bar(0.5, 12), "[#####.....]");
    EXPECT_EQ(progress_bar(2.0, 4), "[##]");
    EXPECT_EQ(progress_bar(-1.0, 4), "[..]");
    EXPECT_THROW(parse_progress_mode("sometimes"), PackError);
}

namespace {

/// Runs a reporter over three results into a pipe, with a fake clock; returns what it wrote.
std::string report(ProgressMode mode, const std::vector<double>& times, bool quiet,
                   std::string* out_text) {
    int fds[2];
    EXPECT_EQ(::pipe(fds), 0);
    std::size_t tick = 0;
    char* out_buf = nullptr;
    std::size_t out_size = 0;
    std::FILE* out = open_memstream(&out_buf, &out_size);
    {
        BatchReporter r(mode, fds[1], quiet ? nullptr : out,
                        [&] { return times[std::min(tick++, times.size() - 1)]; });
        r.started(3, 3 << 20);
        BatchEntry e{"a.png", "a.areal", {}};
        EntryResult ok;
        ok.status = EntryStatus::up_to_date;
        ok.input_bytes = 1 << 20;
        EntryResult bad;
        bad.message = "bad.png: not an image\nsecond line";
        bad.input_bytes = 1 << 20;
        r.finished(e, ok);
        r.finished({"bad.png", "bad.areal", {}}, bad);
        r.finished(e, ok);
        r.close();
    }
    std::fclose(out);
    *out_text = std::string(out_buf, out_size);
    std::free(out_buf);
    ::close(fds[1]);
    std::string text;
    char buf[4096];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, std::size_t(n));
    ::close(fds[0]);
    return text;
}

}  // namespace

TEST(Progress, ModesOnAPipe) {
    std::string out;
    // always: plain lines, the first at once, then at most one a second, and the last.
    const std::string always = report(ProgressMode::always, {0.0, 0.5, 1.5, 2.0}, false, &out);
    EXPECT_EQ(always,
              "progress: 0/3 files, 0 B of 3.0 MiB, 0 B/s, ETA ?\n"
              "areal-pack: error: bad.png: not an image second line\n"
              "progress: 2/3 files, 2.0 MiB of 3.0 MiB, 1.3 MiB/s, ETA 0:01\n"
              "progress: 3/3 files, 3.0 MiB of 3.0 MiB, 1.5 MiB/s, ETA 0:00\n");
    EXPECT_EQ(out, "up to date: a.areal\nup to date: a.areal\n");
    // auto on a pipe (not a terminal) and never: errors only.
    for (ProgressMode m : {ProgressMode::automatic, ProgressMode::never})
        EXPECT_EQ(report(m, {5.0}, true, &out),
                  "areal-pack: error: bad.png: not an image second line\n");
    EXPECT_EQ(out, "");  // quiet
}
