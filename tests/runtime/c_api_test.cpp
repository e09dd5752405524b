// The C API mirrors the C++ API: the same answers bit for bit, the same statuses, messages
// through areal_last_error(), NULL checks, and reference counting.
#include "test_util.hpp"

#include <areal/areal.h>

#include <unistd.h>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <fstream>

namespace areal::test {
namespace {

/// Opens a C handle on a packed texture held by the test.
struct CHandle {
    PackedTexture p;
    areal_texture* h = nullptr;
    explicit CHandle(const Image& img, int channels = 4) : p(make_texture(img, channels)) {
        EXPECT_EQ(areal_open_memory(p.data(), p.size, 1, &h), AREAL_OK) << areal_last_error();
    }
    ~CHandle() { areal_release(h); }
};

areal_sample_options c_options(const SampleOptions& o) {
    areal_sample_options c;
    areal_sample_options_default(&c);
    c.wrap_u = static_cast<areal_wrap>(int(o.wrap_u));
    c.wrap_v = static_cast<areal_wrap>(int(o.wrap_v));
    c.border = {o.border.r, o.border.g, o.border.b, o.border.a};
    return c;
}

/// What a C caller can store in an enum field (C enums are ints): a value C++ may not cast.
void set_raw_wrap(areal_wrap* field, int value) {
    static_assert(sizeof(areal_wrap) == sizeof(int), "C enums are int-sized here");
    std::memcpy(field, &value, sizeof value);
}

void expect_invalid_with_message(areal_status s, const char* what) {
    EXPECT_EQ(s, AREAL_INVALID_ARGUMENT) << what;
    EXPECT_GT(std::strlen(areal_last_error()), 0u) << what;
}

TEST(CApi, RectMirrorsCpp) {
    const Image img = random_image(21, 34, 4);
    CHandle c(img);
    ASSERT_NE(c.h, nullptr);
    std::mt19937_64 rng(12);
    for (int k = 0; k < 400; ++k) {
        const Rect r = random_rect(rng, 21, 34, 1e6, 10);
        SampleOptions o;
        o.wrap_u = static_cast<Wrap>(k % 4);
        o.wrap_v = static_cast<Wrap>((k / 4) % 4);
        o.border = {0.5, 0.25, 0.125, 0.75};
        const AreaIntegral cpp = lib_rect(*c.p.texture, r, o);
        const areal_sample_options co = c_options(o);
        areal_area_integral ci;
        areal_area_integral_init(&ci);
        ASSERT_EQ(areal_integrate_rect(c.h, r.u0, r.v0, r.u1, r.v1, &co, &ci), AREAL_OK)
            << areal_last_error();
        EXPECT_EQ(ci.integral.r, cpp.integral.r) << describe(r);
        EXPECT_EQ(ci.integral.g, cpp.integral.g) << describe(r);
        EXPECT_EQ(ci.integral.b, cpp.integral.b) << describe(r);
        EXPECT_EQ(ci.integral.a, cpp.integral.a) << describe(r);
        EXPECT_EQ(ci.area, cpp.area) << describe(r);
    }
    // NULL options are the defaults (periodic).
    areal_area_integral a, b;
    areal_area_integral_init(&a);
    areal_area_integral_init(&b);
    areal_sample_options d;
    areal_sample_options_default(&d);
    EXPECT_EQ(d.wrap_u, AREAL_WRAP_PERIODIC);
    EXPECT_EQ(d.wrap_v, AREAL_WRAP_PERIODIC);
    ASSERT_EQ(areal_integrate_rect(c.h, -0.3, 0.2, 2.7, 0.9, nullptr, &a), AREAL_OK);
    ASSERT_EQ(areal_integrate_rect(c.h, -0.3, 0.2, 2.7, 0.9, &d, &b), AREAL_OK);
    EXPECT_EQ(a.integral.r, b.integral.r);
    EXPECT_EQ(a.area, b.area);
}

TEST(CApi, InfoMirrorsCpp) {
    CHandle c(random_image(17, 5, 2), 2);
    ASSERT_NE(c.h, nullptr);
    areal_texture_info ci;
    areal_texture_info_init(&ci);
    ASSERT_EQ(areal_get_info(c.h, &ci), AREAL_OK);
    const TextureInfo& i = c.p.texture->info();
    EXPECT_EQ(ci.kind, int(i.kind));
    EXPECT_EQ(ci.tree_depth, i.tree_depth);
    EXPECT_EQ(ci.node_count, i.node_count);
    EXPECT_EQ(ci.leaf_count, i.leaf_count);
    EXPECT_EQ(ci.source_width, 17u);
    EXPECT_EQ(ci.source_height, 5u);
    EXPECT_EQ(ci.source_channels, 2u);
    EXPECT_EQ(ci.source_format, i.source_format);
    EXPECT_EQ(ci.source_transfer, i.source_transfer);
    EXPECT_EQ(ci.source_alpha, i.source_alpha);
    EXPECT_EQ(ci.source_bytes, i.source_bytes);
    EXPECT_EQ(ci.file_bytes, c.p.size);
    EXPECT_EQ(ci.packer_version, i.packer_version);
    EXPECT_STREQ(ci.source_name, "fixture");
    EXPECT_STREQ(ci.generator, "areal tests");
}

TEST(CApi, OpenFileMirrorsCpp) {
    const std::vector<std::uint8_t> bytes = pack_bytes(random_image(9, 9, 6));
    const std::string path =
        ::testing::TempDir() + "areal_c_api_" + std::to_string(::getpid()) + ".areal";
    {
        std::ofstream f(path, std::ios::binary);
        f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    }
    areal_texture* h = nullptr;
    ASSERT_EQ(areal_open_file(path.c_str(), 1, &h), AREAL_OK) << areal_last_error();
    Error e;
    auto t = Texture::open(path, &e);
    ASSERT_TRUE(t) << e.message;
    areal_area_integral ci;
    areal_area_integral_init(&ci);
    AreaIntegral cpp;
    ASSERT_EQ(areal_integrate_rect(h, 0.1, 0.2, 5.3, 0.4, nullptr, &ci), AREAL_OK);
    ASSERT_EQ(t->integrate_rect(0.1, 0.2, 5.3, 0.4, {}, &cpp), Status::ok);
    EXPECT_EQ(ci.integral.g, cpp.integral.g);
    areal_release(h);

    // A file that is not a packed texture: the same status and message as C++.
    {
        std::ofstream f(path, std::ios::binary | std::ios::trunc);
        f << "definitely not a packed texture, but longer than sixty-four bytes of header.....";
    }
    h = reinterpret_cast<areal_texture*>(&ci);  // must be overwritten with NULL
    EXPECT_EQ(areal_open_file(path.c_str(), 1, &h), AREAL_FORMAT_ERROR);
    EXPECT_EQ(h, nullptr);
    EXPECT_FALSE(Texture::open(path, &e));
    EXPECT_EQ(std::string(areal_last_error()), e.message);
    std::remove(path.c_str());

    EXPECT_EQ(areal_open_file(path.c_str(), 1, &h), AREAL_IO_ERROR);
    EXPECT_NE(std::string(areal_last_error()).find(path), std::string::npos) << areal_last_error();
}

TEST(CApi, NullArguments) {
    CHandle c(random_image(3, 3, 1));
    areal_texture* h = nullptr;
    areal_area_integral ai;
    areal_area_integral_init(&ai);
    areal_texture_info info;
    areal_texture_info_init(&info);
    areal_quad_result qr;
    areal_quad_result_init(&qr);
    const areal_vec2 quad[4] = {{0, 0}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
    expect_invalid_with_message(areal_open_file(nullptr, 1, &h), "open_file path");
    expect_invalid_with_message(areal_open_file("x", 1, nullptr), "open_file out");
    expect_invalid_with_message(areal_open_memory(nullptr, 100, 1, &h), "open_memory data");
    expect_invalid_with_message(areal_open_memory(c.p.data(), c.p.size, 1, nullptr),
                                "open_memory out");
    expect_invalid_with_message(areal_get_info(nullptr, &info), "get_info texture");
    expect_invalid_with_message(areal_get_info(c.h, nullptr), "get_info out");
    expect_invalid_with_message(areal_integrate_rect(nullptr, 0, 0, 1, 1, nullptr, &ai),
                                "integrate_rect texture");
    expect_invalid_with_message(areal_integrate_rect(c.h, 0, 0, 1, 1, nullptr, nullptr),
                                "integrate_rect out");
    expect_invalid_with_message(areal_integrate_quad(nullptr, quad, nullptr, &qr), "quad texture");
    expect_invalid_with_message(areal_integrate_quad(c.h, nullptr, nullptr, &qr), "quad corners");
    expect_invalid_with_message(areal_integrate_quad(c.h, quad, nullptr, nullptr), "quad out");
    expect_invalid_with_message(areal_integrate_quad_exact(nullptr, quad, nullptr, &qr),
                                "quad_exact texture");
    expect_invalid_with_message(areal_integrate_quad_exact(c.h, nullptr, nullptr, &qr),
                                "quad_exact corners");
    expect_invalid_with_message(areal_integrate_quad_exact(c.h, quad, nullptr, nullptr),
                                "quad_exact out");
    expect_invalid_with_message(areal_integrate_quads(nullptr, quad, 1, nullptr, &qr),
                                "quads texture");
    expect_invalid_with_message(areal_integrate_quads(c.h, nullptr, 1, nullptr, &qr),
                                "quads corners");
    expect_invalid_with_message(areal_integrate_quads(c.h, quad, 1, nullptr, nullptr),
                                "quads results");
    EXPECT_EQ(areal_integrate_quads(c.h, nullptr, 0, nullptr, nullptr), AREAL_OK);  // nothing to do
    areal_release(nullptr);                                                         // a no-op
    areal_retain(nullptr);                                                          // a no-op
    areal_sample_options_default(nullptr);
    areal_quad_options_default(nullptr);
}

TEST(CApi, BadQueriesMirrorCpp) {
    CHandle c(random_image(3, 3, 1));
    areal_area_integral ai;
    areal_area_integral_init(&ai);
    const double nan = std::nan("");
    EXPECT_EQ(areal_integrate_rect(c.h, 0, nan, 1, 1, nullptr, &ai), AREAL_INVALID_ARGUMENT);
    EXPECT_NE(std::string(areal_last_error()).find("v0 is NaN"), std::string::npos);
    EXPECT_EQ(areal_integrate_rect(c.h, 0, 0, HUGE_VAL, 1, nullptr, &ai), AREAL_INVALID_ARGUMENT);
    EXPECT_NE(std::string(areal_last_error()).find("u1 is infinite"), std::string::npos);
    EXPECT_EQ(areal_integrate_rect(c.h, 1, 0, 0, 1, nullptr, &ai), AREAL_INVALID_ARGUMENT);
    EXPECT_NE(std::string(areal_last_error()).find("inverted"), std::string::npos);
    areal_sample_options o;
    areal_sample_options_default(&o);
    set_raw_wrap(&o.wrap_v, 17);
    EXPECT_EQ(areal_integrate_rect(c.h, 0, 0, 1, 1, &o, &ai), AREAL_INVALID_ARGUMENT);
    EXPECT_NE(std::string(areal_last_error()).find("wrap"), std::string::npos);
    // A success does not clear the last failure's message (errno-like; documented as the
    // message of the last *failed* call).
    ASSERT_EQ(areal_integrate_rect(c.h, 0, 0, 1, 1, nullptr, &ai), AREAL_OK);
    EXPECT_NE(std::string(areal_last_error()).find("wrap"), std::string::npos);
}

TEST(CApi, RetainRelease) {
    const PackedTexture p = make_texture(random_image(4, 4, 1));
    areal_texture* h = nullptr;
    ASSERT_EQ(areal_open_memory(p.data(), p.size, 0, &h), AREAL_OK);
    areal_retain(h);
    areal_retain(h);
    areal_release(h);
    areal_release(h);
    areal_area_integral ai;  // one reference left: still usable (ASan would flag a free)
    areal_area_integral_init(&ai);
    EXPECT_EQ(areal_integrate_rect(h, 0, 0, 1, 1, nullptr, &ai), AREAL_OK);
    areal_release(h);
}

TEST(CApi, StatusNames) {
    EXPECT_STREQ(areal_status_name(AREAL_OK), "ok");
    EXPECT_STREQ(areal_status_name(AREAL_INVALID_ARGUMENT), "invalid_argument");
    EXPECT_STREQ(areal_status_name(AREAL_IO_ERROR), "io_error");
    EXPECT_STREQ(areal_status_name(AREAL_FORMAT_ERROR), "format_error");
    EXPECT_STREQ(areal_status_name(AREAL_UNSUPPORTED), "unsupported");
    EXPECT_STREQ(areal_status_name(AREAL_OUT_OF_MEMORY), "out_of_memory");
    EXPECT_STREQ(areal_status_name(AREAL_INTERNAL_ERROR), "internal_error");
}

TEST(CApi, QuadOptionDefaultsMatchCpp) {
    areal_quad_options c;
    areal_quad_options_default(&c);
    const QuadOptions d;
    EXPECT_EQ(c.delta, d.delta);
    EXPECT_EQ(c.max_level, d.max_level);
    EXPECT_EQ(c.max_fragments, d.max_fragments);
    EXPECT_EQ(int(c.sample.wrap_u), int(d.wrap_u));
    EXPECT_EQ(int(c.sample.wrap_v), int(d.wrap_v));
}

// The quad entry points forward to the C++ ones: the same status, and on success the same
// result bit for bit. (What the results should be is tests/quad's business.)
void expect_same(const areal_quad_result& c, const QuadResult& q) {
    EXPECT_EQ(c.color.r, q.color.r);
    EXPECT_EQ(c.color.a, q.color.a);
    EXPECT_EQ(c.integral.g, q.integral.g);
    EXPECT_EQ(c.area, q.area);
    EXPECT_EQ(c.cover_area, q.cover_area);
    EXPECT_EQ(c.stats.level, q.stats.level);
    EXPECT_EQ(c.stats.level_eq9, q.stats.level_eq9);
    EXPECT_EQ(int(c.stats.set), int(q.stats.set));
    EXPECT_EQ(c.stats.fragments, q.stats.fragments);
    EXPECT_EQ(c.stats.child_fragments, q.stats.child_fragments);
    EXPECT_EQ(c.stats.nodes_visited, q.stats.nodes_visited);
    EXPECT_EQ(c.stats.refinements, q.stats.refinements);
    EXPECT_EQ(c.stats.area_error, q.stats.area_error);
    EXPECT_EQ(c.stats.flags, q.stats.flags);
}

TEST(CApi, QuadsMirrorCpp) {
    CHandle c(random_image(16, 16, 3));
    ASSERT_NE(c.h, nullptr);
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    constexpr int N = 150;  // more than one of the C API's internal batches
    std::vector<areal_vec2> cc(4 * N);
    std::vector<Vec2> cq(4 * N);
    for (int k = 0; k < N; ++k) {
        const double x = u(rng), y = u(rng), s = std::exp(u(rng) * 2);
        const double pts[4][2] = {
            {x, y}, {x + s, y + 0.1 * s}, {x + 0.9 * s, y + s}, {x - 0.1 * s, y + 0.8 * s}};
        for (int i = 0; i < 4; ++i) {
            cc[std::size_t(4 * k + i)] = {pts[i][0], pts[i][1]};
            cq[std::size_t(4 * k + i)] = {pts[i][0], pts[i][1]};
        }
    }
    areal_quad_options co;
    areal_quad_options_default(&co);
    co.delta = 0.1;
    QuadOptions qo;
    qo.delta = 0.1;
    for (int k = 0; k < 20; ++k) {
        areal_quad_result cr;
        areal_quad_result_init(&cr);
        QuadResult qr;
        Error e;
        const Status qs = c.p.texture->integrate_quad(&cq[std::size_t(4 * k)], qo, &qr, &e);
        const areal_status cs = areal_integrate_quad(c.h, &cc[std::size_t(4 * k)], &co, &cr);
        ASSERT_EQ(int(cs), int(qs)) << areal_last_error() << " / " << e.message;
        if (qs == Status::ok) expect_same(cr, qr);
        const Status xs = c.p.texture->integrate_quad_exact(&cq[std::size_t(4 * k)], qo, &qr, &e);
        const areal_status xc =
            areal_integrate_quad_exact(c.h, &cc[std::size_t(4 * k)], &co.sample, &cr);
        ASSERT_EQ(int(xc), int(xs)) << areal_last_error() << " / " << e.message;
        if (xs == Status::ok) expect_same(cr, qr);
    }
    std::vector<areal_quad_result> cres(N);
    areal_quad_result_init(cres.data());  // the first sets the stride
    std::vector<QuadResult> qres(N);
    Error e;
    const Status qs = c.p.texture->integrate_quads(cq.data(), N, qo, qres.data(), &e);
    const areal_status cs = areal_integrate_quads(c.h, cc.data(), N, &co, cres.data());
    ASSERT_EQ(int(cs), int(qs)) << areal_last_error() << " / " << e.message;
    if (qs == Status::ok)
        for (int k = 0; k < N; ++k) expect_same(cres[std::size_t(k)], qres[std::size_t(k)]);

    // A bad quad late in the batch: its status, and the caller's index in the message.
    cc[4 * 130 + 2].x = std::nan("");
    EXPECT_EQ(areal_integrate_quads(c.h, cc.data(), N, &co, cres.data()), AREAL_INVALID_ARGUMENT);
    EXPECT_NE(std::string(areal_last_error()).find("quad 130"), std::string::npos)
        << areal_last_error();
    set_raw_wrap(&co.sample.wrap_u, 5);
    EXPECT_EQ(areal_integrate_quad(c.h, cc.data(), &co, cres.data()), AREAL_INVALID_ARGUMENT);
}

}  // namespace
}  // namespace areal::test

namespace areal::test {
namespace {

// A batch never stops at a bad quad: every other quad is integrated, and each result says
// how it went; the call returns the first failure's status (C++ and C alike).
TEST(CApi, BatchesReportAStatusPerQuad) {
    CHandle c(random_image(8, 8, 4));
    ASSERT_NE(c.h, nullptr);
    constexpr int N = 200;  // spans several of the C API's batches of 64
    std::vector<Vec2> q(4 * N);
    std::vector<areal_vec2> cq(4 * N);
    for (int k = 0; k < N; ++k) {
        const double x = 0.01 * k;
        const Vec2 pts[4] = {{x, 0.1}, {x + 0.3, 0.12}, {x + 0.28, 0.4}, {x - 0.02, 0.38}};
        for (int i = 0; i < 4; ++i) {
            q[std::size_t(4 * k + i)] = pts[i];
            cq[std::size_t(4 * k + i)] = {pts[i].x, pts[i].y};
        }
    }
    for (int bad : {3, 70, 199}) {
        q[std::size_t(4 * bad + 1)].x = std::nan("");
        cq[std::size_t(4 * bad + 1)].x = std::nan("");
    }
    std::vector<QuadResult> r(N);
    Error e;
    EXPECT_EQ(c.p.texture->integrate_quads(q.data(), N, QuadOptions{}, r.data(), &e),
              Status::invalid_argument);
    EXPECT_NE(e.message.find("3 of 200 quads failed; first, quad 3"), std::string::npos)
        << e.message;
    std::vector<areal_quad_result> cr(N);
    areal_quad_result_init(cr.data());
    EXPECT_EQ(areal_integrate_quads(c.h, cq.data(), N, nullptr, cr.data()), AREAL_INVALID_ARGUMENT);
    EXPECT_NE(std::string(areal_last_error()).find("3 of 200 quads failed; first, quad 3"),
              std::string::npos)
        << areal_last_error();
    for (int k = 0; k < N; ++k) {
        const bool bad = k == 3 || k == 70 || k == 199;
        EXPECT_EQ(r[std::size_t(k)].status, bad ? Status::invalid_argument : Status::ok) << k;
        EXPECT_EQ(cr[std::size_t(k)].status, bad ? AREAL_INVALID_ARGUMENT : AREAL_OK) << k;
        EXPECT_EQ(cr[std::size_t(k)].struct_size, sizeof(areal_quad_result));
        if (bad) {
            EXPECT_EQ(r[std::size_t(k)].area, 0.0);
            continue;
        }
        QuadResult one;
        ASSERT_EQ(c.p.texture->integrate_quad(&q[std::size_t(4 * k)], QuadOptions{}, &one),
                  Status::ok);
        EXPECT_EQ(r[std::size_t(k)].color.r, one.color.r) << k;
        EXPECT_EQ(cr[std::size_t(k)].color.r, one.color.r) << k;
    }
}

// Versioned structs: one the caller did not initialise (struct_size 0 or smaller than this
// version's) is refused with a message naming its init function; nothing is written.
TEST(CApi, UninitialisedStructsAreRefused) {
    CHandle c(random_image(4, 4, 5));
    ASSERT_NE(c.h, nullptr);
    areal_area_integral a{};  // struct_size 0
    EXPECT_EQ(areal_integrate_rect(c.h, 0, 0, 1, 1, nullptr, &a), AREAL_INVALID_ARGUMENT);
    EXPECT_NE(std::string(areal_last_error()).find("areal_area_integral_init"), std::string::npos);
    areal_sample_options o{};
    areal_area_integral_init(&a);
    EXPECT_EQ(areal_integrate_rect(c.h, 0, 0, 1, 1, &o, &a), AREAL_INVALID_ARGUMENT);
    EXPECT_NE(std::string(areal_last_error()).find("areal_sample_options_default"),
              std::string::npos);
    areal_quad_options qo;
    areal_quad_options_default(&qo);
    qo.struct_size = 8;
    areal_quad_result r;
    areal_quad_result_init(&r);
    const areal_vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    EXPECT_EQ(areal_integrate_quad(c.h, corners, &qo, &r), AREAL_INVALID_ARGUMENT);
    areal_texture_info info{};
    EXPECT_EQ(areal_get_info(c.h, &info), AREAL_INVALID_ARGUMENT);
    // A larger struct_size (a newer caller) is fine: the known fields are written.
    areal_area_integral_init(&a);
    a.struct_size = 4096;
    EXPECT_EQ(areal_integrate_rect(c.h, 0, 0, 1, 1, nullptr, &a), AREAL_OK);
    EXPECT_EQ(a.struct_size, 4096u);
    // The polygon entry point.
    const areal_vec2 tri[3] = {{0, 0}, {1, 0}, {0, 1}};
    areal_area_integral_init(&a);
    EXPECT_EQ(areal_integrate_polygon(c.h, tri, 3, nullptr, &a), AREAL_OK);
    EXPECT_NEAR(a.area, 0.5, 1e-15);
}

// A struct grown in a later version: areal_quad_options of 1.0 ended before fragment_shape.
// A caller compiled against 1.0 (struct_size without it) is read with the default, whatever
// the bytes after its struct hold; a 1.1 caller's value is honoured and checked.
TEST(CApi, OlderQuadOptionsReadTheNewFieldAsItsDefault) {
    CHandle c(random_image(64, 64, 9));
    ASSERT_NE(c.h, nullptr);
    const areal_vec2 corners[4] = {{0.1, 0.1}, {0.9, 0.5}, {0.88, 0.54}, {0.08, 0.14}};
    const Vec2 cpp[4] = {{0.1, 0.1}, {0.9, 0.5}, {0.88, 0.54}, {0.08, 0.14}};
    // Always a cover (cover_only), so the fragment shape shows.
    auto run_c = [&](areal_quad_options o, areal_quad_result* r) {
        o.cover_only = 1;
        areal_quad_result_init(r);
        return areal_integrate_quad(c.h, corners, &o, r);
    };
    auto run_cpp = [&](FragmentShape shape) {
        QuadOptions o;
        o.cover_only = true;
        o.fragment_shape = shape;
        QuadResult r;
        EXPECT_EQ(c.p.texture->integrate_quad(cpp, o, &r), Status::ok);
        return r;
    };
    const QuadResult automatic = run_cpp(FragmentShape::automatic);  // bounding
    const QuadResult balanced = run_cpp(FragmentShape::balanced);
    ASSERT_NE(balanced.stats.fragments, automatic.stats.fragments);  // the shape is visible

    areal_quad_options old;
    areal_quad_options_default(&old);
    old.struct_size = std::uint32_t(offsetof(areal_quad_options, fragment_shape));
    old.fragment_shape = 2;  // beyond the old struct: must not be read
    areal_quad_result r;
    ASSERT_EQ(run_c(old, &r), AREAL_OK) << areal_last_error();
    EXPECT_EQ(r.color.r, automatic.color.r);
    EXPECT_EQ(r.stats.fragments, automatic.stats.fragments);

    areal_quad_options now;
    areal_quad_options_default(&now);
    EXPECT_EQ(now.fragment_shape, 0);
    now.fragment_shape = 2;
    ASSERT_EQ(run_c(now, &r), AREAL_OK) << areal_last_error();
    EXPECT_EQ(r.color.r, balanced.color.r);
    EXPECT_EQ(r.stats.fragments, balanced.stats.fragments);
    now.fragment_shape = 7;
    EXPECT_EQ(run_c(now, &r), AREAL_INVALID_ARGUMENT);
    EXPECT_NE(std::string(areal_last_error()).find("fragment_shape 7"), std::string::npos);
    // Smaller than the first published struct: an uninitialised struct, refused.
    old.struct_size = std::uint32_t(offsetof(areal_quad_options, fragment_shape)) - 4;
    EXPECT_EQ(run_c(old, &r), AREAL_INVALID_ARGUMENT);
}

// exact_fallback (added after fragment_shape): a quad whose cover exceeds max_fragments falls
// back to the exact integral by default; declined, the finest cover within max_fragments is
// built and flagged capped. A struct ending before the field reads it as 1 (the default),
// whatever the bytes beyond hold.
TEST(CApi, ExactFallbackCanBeDeclined) {
    CHandle c(random_image(64, 64, 9));
    ASSERT_NE(c.h, nullptr);
    const areal_vec2 corners[4] = {{0.1, 0.1}, {3.9, 0.5}, {3.88, 0.52}, {0.08, 0.12}};
    auto run = [&](areal_quad_options o, areal_quad_result* r) {
        o.max_fragments = 8;
        areal_quad_result_init(r);
        return areal_integrate_quad(c.h, corners, &o, r);
    };
    areal_quad_options o;
    areal_quad_options_default(&o);
    EXPECT_EQ(o.exact_fallback, 1);
    areal_quad_result fallback, capped, old_result;
    ASSERT_EQ(run(o, &fallback), AREAL_OK) << areal_last_error();
    EXPECT_TRUE(fallback.stats.flags & AREAL_QUAD_FALLBACK_EXACT);
    EXPECT_EQ(fallback.stats.area_error, 0.0);
    o.exact_fallback = 0;
    ASSERT_EQ(run(o, &capped), AREAL_OK) << areal_last_error();
    EXPECT_FALSE(capped.stats.flags & AREAL_QUAD_FALLBACK_EXACT);
    EXPECT_TRUE(capped.stats.flags & AREAL_QUAD_LEVEL_CAPPED);
    EXPECT_LE(capped.stats.fragments, 8u);
    // The capped cover's colour is within its own reported bound of the exact one (value
    // range <= 1 for random_image, premultiplied in [0,1]).
    EXPECT_LE(std::fabs(capped.color.r - fallback.color.r), capped.stats.area_error + 1e-12);
    areal_quad_options old = o;  // exact_fallback 0, but beyond the old struct's size
    old.struct_size = std::uint32_t(offsetof(areal_quad_options, exact_fallback));
    ASSERT_EQ(run(old, &old_result), AREAL_OK) << areal_last_error();
    EXPECT_TRUE(old_result.stats.flags & AREAL_QUAD_FALLBACK_EXACT);
}

}  // namespace
}  // namespace areal::test
