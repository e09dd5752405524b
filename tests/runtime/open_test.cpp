// Opening textures (file and memory), their metadata, tree content other than a raster
// payload, and every kind of bad input with its documented status and message.
#include "test_util.hpp"

#include <areal/format/writer.hpp>

#include <areal/areal.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <future>
#include <tuple>

namespace areal::test {
namespace {

using format::Node;

/// A file in the test temp directory, removed at the end of the test.
class TempFile {
  public:
    explicit TempFile(const std::string& name)
        : m_path(::testing::TempDir() + "areal_runtime_" + std::to_string(::getpid()) + "_" +
                 name) {}
    ~TempFile() { std::remove(m_path.c_str()); }
    const std::string& path() const { return m_path; }
    void write(const void* data, std::size_t size) const {
        std::ofstream f(m_path, std::ios::binary | std::ios::trunc);
        f.write(static_cast<const char*>(data), std::streamsize(size));
        ASSERT_TRUE(f.good()) << m_path;
    }

  private:
    std::string m_path;
};

/// 8-byte aligned copy of bytes, for open_memory.
struct Aligned {
    std::vector<std::uint64_t> words;
    std::size_t size;
    explicit Aligned(const std::vector<std::uint8_t>& bytes)
        : words((bytes.size() + 7) / 8 + 1, 0), size(bytes.size()) {
        std::memcpy(words.data(), bytes.data(), bytes.size());
    }
    const void* data() const { return words.data(); }
};

struct Opened {
    std::shared_ptr<const Texture> texture;
    Error error;
};

Opened open_bytes(const std::vector<std::uint8_t>& bytes, bool verify = true) {
    const Aligned a(bytes);
    Opened o;
    OpenOptions opts;
    opts.verify_checksums = verify;
    o.texture = Texture::open_memory(a.data(), a.size, &o.error, opts);
    // The texture uses the buffer in place; keep these tests to the open result only.
    if (o.texture) o.texture.reset();
    return o;
}

/// A packed texture built from raw INFO fields and nodes (for trees other than the
/// fixture's single raster leaf). Internal means must be consistent with their children.
std::vector<std::uint8_t> tree_file(std::uint32_t kind, std::uint32_t depth,
                                    const std::vector<Node>& nodes) {
    using namespace format;
    std::vector<std::uint8_t> tree(sizeof(TreeRecord) + sizeof(Node) * nodes.size(), 0);
    TreeRecord tr{};
    tr.node_count = std::uint32_t(nodes.size());
    std::memcpy(tree.data(), &tr, sizeof tr);
    std::memcpy(tree.data() + sizeof tr, nodes.data(), sizeof(Node) * nodes.size());
    std::uint32_t leaves = 0;
    for (const Node& n : nodes) leaves += n.first_child == 0 ? 1 : 0;
    const std::string name = "tree", gen = "areal tests";
    std::vector<std::uint8_t> info(sizeof(InfoRecord) + name.size() + gen.size(), 0);
    InfoRecord ir{};
    ir.kind = kind;
    ir.tree_depth = depth;
    ir.node_count = std::uint32_t(nodes.size());
    ir.leaf_count = leaves;
    ir.source_width = ir.source_height = 1u << depth;
    ir.source_channels = 4;
    ir.source_format = kind == 2 ? 6 : 4;
    ir.source_transfer = 2;
    ir.source_alpha = 2;
    ir.source_bytes = 16;
    ir.source_extent[0] = ir.source_extent[1] = 1;
    ir.name_length = std::uint32_t(name.size());
    ir.generator_length = std::uint32_t(gen.size());
    std::memcpy(info.data(), &ir, sizeof ir);
    std::memcpy(info.data() + sizeof ir, name.data(), name.size());
    std::memcpy(info.data() + sizeof ir + name.size(), gen.data(), gen.size());
    return assemble_file(
        {{TAG_INFO, info.data(), info.size()}, {TAG_TREE, tree.data(), tree.size()}});
}

Node leaf(float r, float g, float b, float a) {
    Node n{};
    n.mean[0] = r, n.mean[1] = g, n.mean[2] = b, n.mean[3] = a;
    return n;
}

// ---- Metadata ----

TEST(Open, InfoMirrorsTheInfoSection) {
    const Image img = random_image(300, 7, 5);
    const PackedTexture p = make_texture(img, 3);
    const TextureInfo& i = p.texture->info();
    EXPECT_EQ(i.kind, TextureKind::raster);
    EXPECT_EQ(i.tree_depth, 9);  // ceil(log2(300))
    EXPECT_EQ(i.node_count, 1u);
    EXPECT_EQ(i.leaf_count, 1u);
    EXPECT_EQ(i.source_width, 300u);
    EXPECT_EQ(i.source_height, 7u);
    EXPECT_EQ(i.source_channels, 3u);
    EXPECT_EQ(i.source_format, 4u);
    EXPECT_EQ(i.source_transfer, 2u);
    EXPECT_EQ(i.source_alpha, 0u);
    EXPECT_EQ(i.source_bytes, 300u * 7 * 3 * 4);
    EXPECT_EQ(i.file_bytes, p.size);
    EXPECT_EQ(i.source_name, "fixture");
    EXPECT_EQ(i.generator, "areal tests");
}

TEST(Open, FileAndMemoryGiveTheSameAnswers) {
    const Image img = random_image(33, 21, 8);
    const std::vector<std::uint8_t> bytes = pack_bytes(img);
    TempFile f("same.areal");
    f.write(bytes.data(), bytes.size());
    Error e;
    auto from_file = Texture::open(f.path(), &e);
    ASSERT_TRUE(from_file) << e.message;
    EXPECT_EQ(e.status, Status::ok);
    EXPECT_TRUE(e.message.empty());
    EXPECT_EQ(from_file->info().file_bytes, bytes.size());
    const PackedTexture mem = make_texture(img);
    std::mt19937_64 rng(1);
    for (int k = 0; k < 50; ++k) {
        const Rect r = random_rect(rng, 33, 21, 10, 3);
        const AreaIntegral a = lib_rect(*from_file, r), b = lib_rect(*mem.texture, r);
        EXPECT_EQ(a.integral.r, b.integral.r);
        EXPECT_EQ(a.integral.a, b.integral.a);
    }
    // Checksums off: the same texture (structure is still checked).
    OpenOptions no_crc;
    no_crc.verify_checksums = false;
    EXPECT_TRUE(Texture::open(f.path(), &e, no_crc)) << e.message;
}

// ---- Content that is not a raster payload ----

// A raster texture of one colour is a uniform root leaf with no RSAT section (SPEC.md 3.2).
TEST(Content, UniformRootLeaf) {
    const auto bytes = tree_file(1, 0, {leaf(0.25f, 0.5f, 0.125f, 0.75f)});
    const Aligned a(bytes);
    Error e;
    auto t = Texture::open_memory(a.data(), a.size, &e);
    ASSERT_TRUE(t) << e.message;
    std::mt19937_64 rng(4);
    for (int k = 0; k < 100; ++k) {
        const Rect r = random_rect(rng, 1, 1, 1e6, 100);
        const AreaIntegral got = lib_rect(*t, r);
        // Means are dyadic (exact in float and double): only the area's rounding remains.
        EXPECT_NEAR(got.integral.r / got.area, 0.25, 1e-14) << describe(r);
        EXPECT_NEAR(got.integral.g / got.area, 0.5, 1e-14) << describe(r);
        EXPECT_NEAR(got.integral.b / got.area, 0.125, 1e-14) << describe(r);
        EXPECT_NEAR(got.integral.a / got.area, 0.75, 1e-14) << describe(r);
    }
}

// A quadtree of uniform leaves (what vector art without contours packs to): root -> four
// level-1 squares, the first split again into four level-2 squares. The walk must give what
// the equivalent 4x4 raster gives, for rectangles covering nodes wholly or partly.
TEST(Content, QuadtreeOfUniformLeavesMatchesEquivalentRaster) {
    // Level-2 leaves (children of node 1, the top-left quarter), then the other quarters.
    const float l2[4] = {0.0625f, 0.5f, 0.75f, 0.25f};
    const float q[3] = {0.875f, 0.125f, 0.375f};  // top-right, bottom-left, bottom-right
    std::vector<Node> nodes(9);
    float q0 = (l2[0] + l2[1] + l2[2] + l2[3]) / 4;  // exact: dyadic
    nodes[0] = leaf((q0 + q[0] + q[1] + q[2]) / 4, 0, 0, 1);
    nodes[0].first_child = 1;
    nodes[1] = leaf(q0, 0, 0, 1);
    nodes[1].first_child = 5;
    for (int c = 0; c < 3; ++c) nodes[std::size_t(2 + c)] = leaf(q[c], 0, 0, 1);
    for (int c = 0; c < 4; ++c) nodes[std::size_t(5 + c)] = leaf(l2[c], 0, 0, 1);
    const auto bytes = tree_file(2, 2, nodes);
    const Aligned a(bytes);
    Error e;
    auto t = Texture::open_memory(a.data(), a.size, &e);
    ASSERT_TRUE(t) << e.message;
    EXPECT_EQ(t->info().kind, TextureKind::vector);
    EXPECT_EQ(t->info().node_count, 9u);
    EXPECT_EQ(t->info().leaf_count, 7u);

    Image img(4, 4);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            double v;  // children in SPEC.md 1.3 order: c = cy * 2 + cx
            if (i < 2 && j < 2) v = l2[j * 2 + i];
            else if (j < 2) v = q[0];
            else if (i < 2) v = q[1];
            else v = q[2];
            img.at(i, j, 0) = v;
            img.at(i, j, 3) = 1;
        }
    std::mt19937_64 rng(8);
    for (int k = 0; k < 300; ++k) {
        const Rect r = random_rect(rng, 4, 4, 100, 3);
        const AreaIntegral got = lib_rect(*t, r);
        const RefResult ref = reference_rect(img, 4, r.u0, r.v0, r.u1, r.v1);
        EXPECT_LE(mean_error(got, ref), MEAN_TOLERANCE) << describe(r);
    }
    // Covering exactly the top-left quarter uses node 1 (mean q0) and the whole texture.
    EXPECT_NEAR(lib_rect(*t, {0, 0, 0.5, 0.5}).integral.r, q0 * 0.25, 1e-15);
    EXPECT_NEAR(lib_rect(*t, {0.25, 0, 0.5, 0.25}).integral.r, l2[1] / 16.0, 1e-15);
}

// ---- Bad files ----

void expect_open_fails(const std::vector<std::uint8_t>& bytes, Status expected,
                       const std::string& what) {
    const Opened o = open_bytes(bytes);
    EXPECT_FALSE(o.texture) << what;
    EXPECT_EQ(o.error.status, expected) << what << ": " << o.error.message;
    EXPECT_FALSE(o.error.message.empty()) << what;
    EXPECT_EQ(o.error.message.find('\n'), std::string::npos) << "one line: " << o.error.message;
}

TEST(OpenErrors, MissingFileIsIoError) {
    const std::string path =
        ::testing::TempDir() + "areal_no_such_file_" + std::to_string(::getpid());
    Error e;
    EXPECT_FALSE(Texture::open(path, &e));
    EXPECT_EQ(e.status, Status::io_error);
    EXPECT_NE(e.message.find(path), std::string::npos) << e.message;
    EXPECT_FALSE(Texture::open(path));  // no Error: still just null
}

TEST(OpenErrors, DirectoryIsIoError) {
    Error e;
    EXPECT_FALSE(Texture::open(::testing::TempDir(), &e));
    EXPECT_EQ(e.status, Status::io_error) << e.message;
    EXPECT_FALSE(e.message.empty());
}

TEST(OpenErrors, NotAPackedTextureIsFormatError) {
    const std::string text =
        "P3\n2 2\n255\n0 0 0 255 255 255 0 0 0 255 255 255\n"
        "this is a PPM image, not a packed texture, padded to be longer "
        "than a header\n";
    TempFile f("not_packed.ppm");
    f.write(text.data(), text.size());
    Error e;
    EXPECT_FALSE(Texture::open(f.path(), &e));
    EXPECT_EQ(e.status, Status::format_error);
    EXPECT_NE(e.message.find(f.path()), std::string::npos) << "names the file: " << e.message;
    EXPECT_NE(e.message.find("magic"), std::string::npos) << e.message;
}

TEST(OpenErrors, EmptyFileIsFormatError) {
    TempFile f("empty.areal");
    f.write("", 0);
    Error e;
    EXPECT_FALSE(Texture::open(f.path(), &e));
    EXPECT_EQ(e.status, Status::format_error);
    EXPECT_FALSE(e.message.empty());
}

// Truncated anywhere (inside the header, the table, a section, one byte short): the
// header's file_size catches it before anything else is read.
TEST(OpenErrors, TruncatedFileIsFormatError) {
    const std::vector<std::uint8_t> bytes = pack_bytes(random_image(6, 5, 3));
    for (std::size_t len : {std::size_t(1), std::size_t(40), std::size_t(64), std::size_t(100),
                            bytes.size() / 2, bytes.size() - 8, bytes.size() - 1}) {
        std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(len));
        expect_open_fails(cut, Status::format_error, "truncated to " + std::to_string(len));
        TempFile f("truncated.areal");
        f.write(cut.data(), cut.size());
        Error e;
        EXPECT_FALSE(Texture::open(f.path(), &e));
        EXPECT_EQ(e.status, Status::format_error) << e.message;
    }
}

TEST(OpenErrors, CorruptByteIsFormatErrorUnlessChecksumsAreOff) {
    std::vector<std::uint8_t> bytes = pack_bytes(random_image(6, 5, 3));
    bytes[bytes.size() - 3] ^= 0x40;  // inside the RSAT table: values, not structure
    expect_open_fails(bytes, Status::format_error, "flipped table byte");
    const Opened o = open_bytes(bytes, /*verify=*/false);
    EXPECT_EQ(o.error.status, Status::ok) << o.error.message;
}

TEST(OpenErrors, NewerMajorVersionIsUnsupported) {
    std::vector<std::uint8_t> bytes = pack_bytes(random_image(3, 3, 3));
    bytes[8] = 2;  // version_major
    bytes[9] = 0;
    format::refresh_checksums(bytes);
    expect_open_fails(bytes, Status::unsupported, "version 2.0");
    const Opened o = open_bytes(bytes);
    EXPECT_NE(o.error.message.find("version"), std::string::npos) << o.error.message;
}

TEST(OpenErrors, NewerMinorVersionIsAccepted) {
    std::vector<std::uint8_t> bytes = pack_bytes(random_image(3, 3, 3));
    bytes[10] = 7;  // version_minor
    format::refresh_checksums(bytes);
    const Opened o = open_bytes(bytes);
    EXPECT_EQ(o.error.status, Status::ok) << o.error.message;
}

// Format 1.1 reads vector payloads; one without its VGEO section is corrupt.
TEST(OpenErrors, VectorPayloadWithoutGeometryIsFormatError) {
    Node n = leaf(0.5f, 0.5f, 0.5f, 1);
    n.payload = format::make_payload(format::PayloadKind::vector, 0);
    expect_open_fails(tree_file(2, 0, {n}), Status::format_error, "no VGEO section");
}

TEST(OpenErrors, BadTreeIsFormatError) {
    std::vector<Node> nodes(5, leaf(0.5f, 0.5f, 0.5f, 1));
    nodes[0].first_child = 1;
    nodes[2].first_child = 1;  // points backwards: a cycle
    expect_open_fails(tree_file(2, 2, nodes), Status::format_error, "backward child");
}

TEST(OpenErrors, MemoryBufferChecks) {
    Error e;
    EXPECT_FALSE(Texture::open_memory(nullptr, 100, &e));
    EXPECT_EQ(e.status, Status::invalid_argument);
    EXPECT_FALSE(e.message.empty());

    const std::vector<std::uint8_t> bytes = pack_bytes(random_image(3, 3, 3));
    std::vector<std::uint64_t> words(bytes.size() / 8 + 2);
    auto* misaligned = reinterpret_cast<std::uint8_t*>(words.data()) + 4;
    std::memcpy(misaligned, bytes.data(), bytes.size());
    e = Error{};
    EXPECT_FALSE(Texture::open_memory(misaligned, bytes.size(), &e));
    EXPECT_EQ(e.status, Status::invalid_argument);
    EXPECT_NE(e.message.find("aligned"), std::string::npos) << e.message;

    e = Error{};
    EXPECT_FALSE(Texture::open_memory(words.data(), 0, &e));
    EXPECT_EQ(e.status, Status::format_error);
    EXPECT_FALSE(e.message.empty());
}

// ---- Bad queries ----

class BadQuery : public ::testing::Test {
  protected:
    void SetUp() override { m_p = make_texture(random_image(4, 4, 1)); }
    void expect_invalid(double u0, double v0, double u1, double v1, const SampleOptions& o,
                        const std::string& expect_in_message) {
        AreaIntegral out;
        out.area = -7;  // a failed call leaves *out alone
        Error e;
        EXPECT_EQ(m_p.texture->integrate_rect(u0, v0, u1, v1, o, &out, &e),
                  Status::invalid_argument);
        EXPECT_EQ(e.status, Status::invalid_argument);
        EXPECT_NE(e.message.find(expect_in_message), std::string::npos) << e.message;
        EXPECT_EQ(out.area, -7);
        // No Error given: the status alone.
        EXPECT_EQ(m_p.texture->integrate_rect(u0, v0, u1, v1, o, &out), Status::invalid_argument);
    }
    PackedTexture m_p;
};

TEST_F(BadQuery, NonFiniteCoordinates) {
    const double nan = std::nan(""), inf = HUGE_VAL;
    expect_invalid(nan, 0, 1, 1, {}, "u0 is NaN");
    expect_invalid(0, nan, 1, 1, {}, "v0 is NaN");
    expect_invalid(0, 0, nan, 1, {}, "u1 is NaN");
    expect_invalid(0, 0, 1, nan, {}, "v1 is NaN");
    expect_invalid(-inf, 0, 1, 1, {}, "u0 is infinite");
    expect_invalid(0, 0, inf, 1, {}, "u1 is infinite");
    expect_invalid(0, -inf, 1, inf, {}, "v0 is infinite");
}

TEST_F(BadQuery, InvertedRectangle) {
    expect_invalid(0.5, 0, 0.25, 1, {}, "inverted");
    expect_invalid(0, 0.5, 1, 0.4999, {}, "inverted");
}

TEST_F(BadQuery, ExtentOverflow) {
    expect_invalid(-1e308, 0, 1e308, 1, {}, "overflow");
    expect_invalid(-1e200, -1e200, 1e200, 1e200, {}, "overflow");
}

TEST_F(BadQuery, BadOptions) {
    SampleOptions o;
    o.wrap_u = static_cast<Wrap>(9);
    expect_invalid(0, 0, 1, 1, o, "wrap_u");
    o = {};
    o.wrap_v = static_cast<Wrap>(-1);
    expect_invalid(0, 0, 1, 1, o, "wrap_v");
    o = {};
    o.border.g = std::nan("");
    expect_invalid(0, 0, 1, 1, o, "border");
}

TEST_F(BadQuery, NullOut) {
    Error e;
    EXPECT_EQ(m_p.texture->integrate_rect(0, 0, 1, 1, {}, nullptr, &e), Status::invalid_argument);
    EXPECT_NE(e.message.find("out"), std::string::npos) << e.message;
}

TEST(StatusName, EveryStatusHasAName) {
    EXPECT_STREQ(status_name(Status::ok), "ok");
    EXPECT_STREQ(status_name(Status::invalid_argument), "invalid_argument");
    EXPECT_STREQ(status_name(Status::io_error), "io_error");
    EXPECT_STREQ(status_name(Status::format_error), "format_error");
    EXPECT_STREQ(status_name(Status::unsupported), "unsupported");
    EXPECT_STREQ(status_name(Status::out_of_memory), "out_of_memory");
    EXPECT_STREQ(status_name(Status::internal_error), "internal_error");
    EXPECT_STREQ(status_name(static_cast<Status>(99)), "unknown_status");
}

}  // namespace
}  // namespace areal::test

namespace areal::test {
namespace {

// A FIFO as input is refused at once (no writer ever comes): the file is opened without
// blocking, then found not to be a regular file. Were open() to block, the watchdog opens
// the FIFO's write end after 10 s so that the test fails instead of hanging.
TEST(OpenErrors, FifoIsRefusedWithoutBlocking) {
    const std::string path =
        ::testing::TempDir() + "areal_fifo_" + std::to_string(::getpid()) + ".areal";
    ::unlink(path.c_str());
    ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0) << std::strerror(errno);
    auto opened = std::async(std::launch::async, [&] {
        Error e;
        const bool ok = Texture::open(path, &e) != nullptr;
        areal_texture* t = nullptr;
        const areal_status cs = areal_open_file(path.c_str(), 1, &t);
        return std::make_tuple(ok, e, cs);
    });
    if (opened.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
        const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK);  // releases the reader
        ADD_FAILURE() << "Texture::open blocked on a FIFO";
        opened.wait();
        if (fd >= 0) ::close(fd);
    }
    const auto [ok, e, cs] = opened.get();
    EXPECT_FALSE(ok);
    EXPECT_EQ(e.status, Status::io_error);
    EXPECT_NE(e.message.find("not a regular file (a FIFO)"), std::string::npos) << e.message;
    EXPECT_EQ(cs, AREAL_IO_ERROR);
    ::unlink(path.c_str());
}

}  // namespace
}  // namespace areal::test
