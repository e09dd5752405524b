// A hostile VGEO section is rejected cleanly: each field rule of SPEC.md 3.5 broken by hand
// (CRCs refreshed, so the structural check itself must catch it), and random mutations of
// the section that must never crash the reader or, when a mutated file is accepted, the
// queries.
#include <areal/format/layout.hpp>
#include <areal/format/reader.hpp>
#include <areal/format/vgeo.hpp>
#include <areal/format/writer.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>

#include "vector_test_util.hpp"

namespace areal::vtest {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Located {
    std::size_t offset = 0, size = 0;
};

Located find_section(const Bytes& b, std::uint32_t tag) {
    format::FileHeader h;
    std::memcpy(&h, b.data(), sizeof h);
    for (std::uint32_t i = 0; i < h.section_count; ++i) {
        format::SectionEntry e;
        std::memcpy(&e, b.data() + 64 + 32 * i, sizeof e);
        if (e.tag == tag) return {std::size_t(e.offset), std::size_t(e.size)};
    }
    return {};
}

/// The reader's verdict on b (after refreshing CRCs), and its message.
bool accepts(Bytes b, std::string* error) {
    format::refresh_checksums(b);
    std::vector<std::uint64_t> words((b.size() + 7) / 8, 0);
    std::memcpy(words.data(), b.data(), b.size());
    format::TextureView view;
    return format::read_texture(words.data(), b.size(), {}, &view, error);
}

Bytes sample_file() {
    VectorScene sc;
    add_shape(sc, {{{0.1, 0.1}, {0.9, 0.3}, {0.4, 0.9}}}, premul(1, 0.5, 0, 1));
    add_shape(sc, {rect_ring(0.3, 0.3, 0.6, 0.6)}, premul(0, 0, 1, 0.5));
    packer::VectorPackOptions opt;
    opt.leaf_budget = 4;
    return pack(sc, opt)->bytes;
}

template <class T>
void poke(Bytes& b, std::size_t at, T value) {
    std::memcpy(b.data() + at, &value, sizeof value);
}

/// One broken field: how to break it, and what the reader's message must name.
struct Case {
    const char* name;
    std::function<void(Bytes&)> mutate;
    const char* expect;  // substring of the message
};

/// Each case applied to a copy of `good` must be refused with a one-line message naming VGEO
/// and what is wrong.
void expect_each_refused(const Bytes& good, const std::vector<Case>& cases) {
    for (const Case& c : cases) {
        Bytes b = good;
        c.mutate(b);
        std::string e;
        EXPECT_FALSE(accepts(b, &e)) << c.name;
        EXPECT_NE(e.find(c.expect), std::string::npos) << c.name << ": " << e;
        EXPECT_NE(e.find("VGEO"), std::string::npos) << c.name << ": " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << c.name;
    }
}

TEST(VgeoCorruption, EachFieldRuleIsChecked) {
    const Bytes good = sample_file();
    std::string error;
    ASSERT_TRUE(accepts(good, &error)) << error;
    const Located v = find_section(good, format::TAG_VGEO);
    ASSERT_GT(v.size, 0u);
    format::VgeoRecord rec;
    std::memcpy(&rec, good.data() + v.offset, sizeof rec);
    ASSERT_GT(rec.segment_count, 2u);
    ASSERT_GT(rec.leaf_count, 1u);
    const std::size_t weights = v.offset + 64;
    const std::size_t leaves = weights + 32 * std::size_t(rec.weight_count);
    const std::size_t segs = leaves + 8 * std::size_t(rec.leaf_count);

    const std::vector<Case> cases = {
        {"reserved byte", [&](Bytes& b) { b[v.offset + 40] = 1; }, "reserved"},
        {"coordinate format", [&](Bytes& b) { poke<std::uint32_t>(b, v.offset + 12, 2); },
         "coordinate_format"},
        {"leaf count vs size", [&](Bytes& b) { poke(b, v.offset, rec.leaf_count + 1); }, "size"},
        {"segment count vs size", [&](Bytes& b) { poke(b, v.offset + 8, 0xFFFFFFFFu); }, "size"},
        {"NaN weight",
         [&](Bytes& b) { poke(b, weights + 8, std::numeric_limits<double>::quiet_NaN()); },
         "weight"},
        {"huge weight", [&](Bytes& b) { poke(b, weights, 1e30); }, "weight"},
        {"leaf past the segments", [&](Bytes& b) { poke(b, leaves + 4, rec.segment_count + 1); },
         "exceed"},
        {"leaf range overflow",
         [&](Bytes& b) {
             poke<std::uint32_t>(b, leaves, 2);
             poke<std::uint32_t>(b, leaves + 4, 0xFFFFFFFFu);
         },
         "exceed"},
        {"coordinate past the side", [&](Bytes& b) { poke(b, segs + 8, 1.5); }, "coordinate"},
        {"negative coordinate", [&](Bytes& b) { poke(b, segs + 24, -1e-300); }, "coordinate"},
        {"NaN coordinate",
         [&](Bytes& b) { poke(b, segs, std::numeric_limits<double>::quiet_NaN()); }, "coordinate"},
        {"x0 not left of x1",
         [&](Bytes& b) {
             double x1;
             std::memcpy(&x1, b.data() + segs + 16, 8);
             poke(b, segs, x1);
         },
         "not left"},
        {"weight index", [&](Bytes& b) { poke(b, segs + 32, rec.weight_count); }, "weight"},
        {"segment reserved word", [&](Bytes& b) { poke<std::uint32_t>(b, segs + 36, 7); },
         "reserved"},
    };
    expect_each_refused(good, cases);
}

/// A file with affine (gradient) weights: each rule SPEC.md 3.5 adds for them, broken.
TEST(VgeoCorruption, AffineWeightRulesAreChecked) {
    VectorScene sc;
    add_shape(sc, {rect_ring(0.1, 0.1, 0.9, 0.9)}, premul(1, 0.5, 0, 1));
    const std::uint32_t s = add_shape(sc, {rect_ring(0.2, 0.2, 0.7, 0.6)}, {});
    sc.shapes[s].paint.kind = packer::ScenePaint::Kind::gradient;
    sc.shapes[s].paint.gradient = 0;
    packer::SceneGradient g;
    g.x1 = 0.2, g.x2 = 0.7;
    g.stops = {{0, premul(0, 0, 1, 1)}, {1, premul(1, 1, 0, 0.5)}};
    sc.gradients.push_back(g);
    const Bytes good = pack(sc)->bytes;
    std::string error;
    ASSERT_TRUE(accepts(good, &error)) << error;
    const Located v = find_section(good, format::TAG_VGEO);
    format::VgeoRecord rec;
    std::memcpy(&rec, good.data() + v.offset, sizeof rec);
    ASSERT_GT(rec.affine_weight_count, 0u);
    const std::size_t affine = v.offset + 64 + 32 * std::size_t(rec.weight_count);
    const std::size_t segs =
        affine + 96 * std::size_t(rec.affine_weight_count) + 8 * std::size_t(rec.leaf_count);
    const std::uint32_t all = rec.weight_count + rec.affine_weight_count;
    const std::vector<Case> cases = {
        {"affine count vs size",
         [&](Bytes& b) { poke(b, v.offset + 16, rec.affine_weight_count + 1); }, "size"},
        {"NaN affine coefficient",
         [&](Bytes& b) { poke(b, affine + 8 * 5, std::numeric_limits<double>::quiet_NaN()); },
         "affine weight"},
        {"huge affine slope", [&](Bytes& b) { poke(b, affine + 8 * 9, -1e6); }, "affine weight"},
        {"weight index past the affine weights", [&](Bytes& b) { poke(b, segs + 32, all); },
         "affine_weight_count"},
        {"reserved byte after the affine count", [&](Bytes& b) { b[v.offset + 20] = 1; },
         "reserved"},
    };
    expect_each_refused(good, cases);
    // Random mutations of the gradient file never crash the reader or the queries.
    std::mt19937 rng(777);
    for (int trial = 0; trial < 1500; ++trial) {
        Bytes b = good;
        for (int k = 0; k < 1 + int(rng() % 4); ++k)
            b[v.offset + rng() % v.size] = std::uint8_t(rng());
        format::refresh_checksums(b);
        std::vector<std::uint64_t> words((b.size() + 7) / 8, 0);
        std::memcpy(words.data(), b.data(), b.size());
        Error err;
        auto tex = Texture::open_memory(words.data(), b.size(), &err);
        if (!tex) continue;
        AreaIntegral out;
        EXPECT_EQ(tex->integrate_rect(0.1, 0.2, 0.7, 0.9, SampleOptions{}, &out), Status::ok);
        Vec2 q[4] = {{0.1, 0.1}, {0.8, 0.2}, {0.7, 0.9}, {0.2, 0.6}};
        QuadResult r;
        EXPECT_EQ(tex->integrate_quad_exact(q, SampleOptions{}, &r), Status::ok);
    }
}

TEST(VgeoCorruption, TreeAndSectionMustAgree) {
    const Bytes good = sample_file();
    const Located t = find_section(good, format::TAG_TREE);
    const Located v = find_section(good, format::TAG_VGEO);
    format::VgeoRecord rec;
    std::memcpy(&rec, good.data() + v.offset, sizeof rec);
    // Find a node carrying a vector payload.
    std::size_t node_at = 0;
    for (std::size_t at = t.offset + 16; at + 24 <= t.offset + t.size; at += 24) {
        std::uint32_t payload;
        std::memcpy(&payload, good.data() + at + 20, 4);
        if (format::payload_kind(payload) == format::PayloadKind::vector) {
            node_at = at;
            break;
        }
    }
    ASSERT_NE(node_at, 0u);
    std::string e;
    {
        Bytes b = good;  // payload index past the leaves
        poke(b, node_at + 20, format::make_payload(format::PayloadKind::vector, rec.leaf_count));
        EXPECT_FALSE(accepts(b, &e));
        EXPECT_NE(e.find("leaf_count"), std::string::npos) << e;
    }
    {
        Bytes b = good;  // a vector payload in a raster-kind file
        const Located info = find_section(good, format::TAG_INFO);
        poke<std::uint32_t>(b, info.offset, 1);
        EXPECT_FALSE(accepts(b, &e));
        EXPECT_NE(e.find("kind"), std::string::npos) << e;
    }
    {
        Bytes b = good;  // the VGEO tag renamed: vector payloads without VGEO
        const format::FileHeader* h = reinterpret_cast<const format::FileHeader*>(b.data());
        for (std::uint32_t i = 0; i < h->section_count; ++i) {
            std::uint32_t tag;
            std::memcpy(&tag, b.data() + 64 + 32 * i, 4);
            if (tag == format::TAG_VGEO) poke(b, 64 + 32 * i, format::make_tag('X', 'G', 'E', 'O'));
        }
        EXPECT_FALSE(accepts(b, &e));
        EXPECT_NE(e.find("no VGEO"), std::string::npos) << e;
    }
}

TEST(VgeoCorruption, RandomMutationsNeverCrash) {
    const Bytes good = sample_file();
    const Located v = find_section(good, format::TAG_VGEO);
    std::mt19937 rng(12345);
    int accepted = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        Bytes b = good;
        const int flips = 1 + int(rng() % 4);
        for (int k = 0; k < flips; ++k) {
            const std::size_t at = v.offset + rng() % v.size;
            b[at] = std::uint8_t(rng());
        }
        format::refresh_checksums(b);
        std::vector<std::uint64_t> words((b.size() + 7) / 8, 0);
        std::memcpy(words.data(), b.data(), b.size());
        Error err;
        auto tex = Texture::open_memory(words.data(), b.size(), &err);
        if (!tex) {
            EXPECT_FALSE(err.message.empty());
            continue;
        }
        ++accepted;  // geometry that passes the checks: queries must stay defined
        AreaIntegral out;
        EXPECT_EQ(tex->integrate_rect(0.1, 0.2, 0.7, 0.9, SampleOptions{}, &out), Status::ok);
        Vec2 q[4] = {{0.1, 0.1}, {0.8, 0.2}, {0.7, 0.9}, {0.2, 0.6}};
        QuadResult r;
        EXPECT_EQ(tex->integrate_quad_exact(q, SampleOptions{}, &r), Status::ok);
    }
    RecordProperty("accepted", accepted);
}

}  // namespace
}  // namespace areal::vtest
