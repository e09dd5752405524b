// Robustness of the quad and rectangle paths: a file that passes every structural check but
// whose summed-area table holds garbage (checksums skipped, as a trusting caller may), and
// concurrent quad queries on one texture.
#include "quad_test_util.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <limits>
#include <thread>

namespace areal::test {
namespace {

// Expected: garbage sums give garbage colours but every call returns a status (ok or a
// documented error) and never reads out of bounds or hits undefined behaviour: the table is
// read with wrapping unsigned arithmetic and clamped indices (raster_sat.cpp). Run under the
// asan preset this test is the check; here it checks the calls return.
TEST(Hostile, GarbageTableNeverCrashes) {
    std::vector<std::uint8_t> bytes = pack_bytes(random_image(13, 7, 5));
    // The table starts 64 bytes into RSAT, which assemble_file places last.
    const std::size_t table_words = std::size_t(14) * 8 * 4;
    const std::size_t table_at = bytes.size() - 8 * table_words;
    std::mt19937_64 rng(99);
    const std::int64_t extremes[] = {std::numeric_limits<std::int64_t>::min(),
                                     std::numeric_limits<std::int64_t>::max(), -1, 0};
    for (std::size_t k = 0; k < table_words; ++k) {
        const std::int64_t v = (k % 3 == 0) ? extremes[rng() % 4] : std::int64_t(rng());
        std::memcpy(bytes.data() + table_at + 8 * k, &v, 8);
    }
    std::vector<std::uint64_t> storage((bytes.size() + 7) / 8);
    std::memcpy(storage.data(), bytes.data(), bytes.size());
    OpenOptions trusting;
    trusting.verify_checksums = false;
    Error e;
    const auto t = Texture::open_memory(storage.data(), bytes.size(), &e, trusting);
    ASSERT_TRUE(t) << e.message;
    std::mt19937_64 qrng(7);
    for (int i = 0; i < 300; ++i) {
        const Quad q = random_quad(qrng, 3.0, 1e-4, 2.0);
        for (Wrap w : {Wrap::periodic, Wrap::clamp, Wrap::mirror, Wrap::border}) {
            QuadOptions o;
            o.wrap_u = o.wrap_v = w;
            o.delta = i % 2 ? 0.05 : 0.5;
            QuadResult r;
            const Status s1 = t->integrate_quad(q.data(), o, &r, &e);
            EXPECT_TRUE(s1 == Status::ok || s1 == Status::unsupported) << e.message;
            const Status s2 = t->integrate_quad_exact(q.data(), o, &r, &e);
            EXPECT_TRUE(s2 == Status::ok || s2 == Status::unsupported) << e.message;
            AreaIntegral a;
            EXPECT_EQ(t->integrate_rect(q[0].x, q[0].y, q[0].x + 0.3, q[0].y + 0.2, o, &a, &e),
                      Status::ok);
        }
    }
}

// Expected: integrate_quads from four threads at once on one texture gives bit-identical
// results to one thread (the texture is immutable; queries keep no state).
TEST(Concurrency, QuadsFromManyThreadsMatchSerial) {
    const PackedTexture t = make_texture(random_image(64, 48, 3));
    std::mt19937_64 rng(11);
    std::vector<Vec2> corners;
    for (int i = 0; i < 400; ++i) {
        const Quad q = random_quad(rng, 4.0, 1e-3, 0.5);
        corners.insert(corners.end(), q.begin(), q.end());
    }
    const std::size_t n = corners.size() / 4;
    QuadOptions o;
    o.delta = 0.05;
    std::vector<QuadResult> serial(n);
    ASSERT_EQ(t.texture->integrate_quads(corners.data(), n, o, serial.data()), Status::ok);
    std::vector<std::vector<QuadResult>> parallel(4, std::vector<QuadResult>(n));
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k)
        threads.emplace_back([&, k] {
            for (int rep = 0; rep < 3; ++rep)
                t.texture->integrate_quads(corners.data(), n, o, parallel[std::size_t(k)].data());
        });
    for (std::thread& th : threads) th.join();
    for (int k = 0; k < 4; ++k)
        for (std::size_t i = 0; i < n; ++i) {
            const QuadResult& a = serial[i];
            const QuadResult& b = parallel[std::size_t(k)][i];
            ASSERT_EQ(std::memcmp(&a.color, &b.color, sizeof a.color), 0) << i;
            ASSERT_EQ(a.stats.fragments, b.stats.fragments) << i;
        }
}

}  // namespace
}  // namespace areal::test

namespace areal::test {
namespace {

/// Checks one quad's cover: a status, a cover that holds the quad (S_fr >= S_PP up to
/// rounding), an area error that is what the areas say (eq. 5), and a colour inside the
/// texture's range (a mean of its values).
void expect_sound_cover(const Texture& t, const Quad& q, double delta) {
    QuadOptions o;
    o.delta = delta;
    o.cover_only = true;
    o.max_fragments = 1u << 12;  // the class is about geometry, not work: keep each quad cheap
    QuadResult r;
    Error e;
    const Status s = t.integrate_quad(q.data(), o, &r, &e);
    if (s != Status::ok) {
        EXPECT_TRUE(s == Status::invalid_argument || s == Status::unsupported)
            << status_name(s) << " " << e.message << " " << describe(q);
        return;
    }
    if (r.stats.flags & QUAD_DEGENERATE) return;
    if (r.stats.set == FragmentSet::none) return;  // exact fallback: nothing to check here
    EXPECT_GE(r.cover_area, r.area * (1 - 1e-9)) << describe(q);
    const double achieved = (r.cover_area - r.area) / r.area;
    EXPECT_NEAR(r.stats.area_error, achieved, 1e-6 * (1 + achieved)) << describe(q);
    for (int c = 0; c < 4; ++c) {
        EXPECT_GE(channel(r.color, c), -1e-9) << describe(q);
        EXPECT_LE(channel(r.color, c), 1 + 1e-9) << describe(q);
    }
}

// The class of issue 9's out-of-bounds read: a side whose extent along the strips is
// subnormal (or tiny against a huge extent across) had a slope that overflowed to inf, so an
// interval's top side was never found and line(-1, ...) read before the array. Corners with
// subnormal and huge coordinate differences, every combination of axes, under ASan (the
// asan preset) this test is the check; here the cover must also hold the quad.
TEST(Hostile, SubnormalAndHugeSlopesGiveASoundCover) {
    const PackedTexture p = make_texture(random_image(8, 8, 3));
    // The quad of the report.
    expect_sound_cover(
        *p.texture, Quad{Vec2{1e-310, 0}, Vec2{3.5, 1e-309}, Vec2{1e-309, 3.5}, Vec2{0, 8}}, 0.5);
    const double tiny[] = {0.0, 4.9e-324, 1e-310, 1e-300, 1e-200, 1e-30};
    const double big[] = {0.5, 3.5, 1e3, 1e9};
    std::mt19937_64 rng(17);
    for (int k = 0; k < 400; ++k) {
        Quad q;
        for (int c = 0; c < 4; ++c) {
            const bool small_x = rng() % 2 == 0, small_y = rng() % 2 == 0;
            q[std::size_t(c)] = {small_x ? tiny[rng() % 6] : big[rng() % 4],
                                 small_y ? tiny[rng() % 6] : big[rng() % 4]};
        }
        expect_sound_cover(*p.texture, q, rng() % 2 ? 0.5 : 0.05);
    }
}

}  // namespace
}  // namespace areal::test

namespace areal::test {
namespace {

// The work of one integrate_quad is bounded: a long thin bow-tie over a 512^2 texture,
// spanning 300 tiles, comes back in well under a second whichever path it takes (a cover
// that meets delta, the exact fallback within its 2^17 bound, or the finest cover within
// max_fragments flagged QUAD_LEVEL_CAPPED with its achieved error), and the flags say which.
TEST(Hostile, LongBowTieIsBoundedAndFlagged) {
    const PackedTexture p = make_texture(random_image(512, 512, 9));
    const Quad q = {Vec2{0.1, 0.1}, Vec2{300.1, 0.35}, Vec2{0.1, 0.35}, Vec2{300.1, 0.1}};
    QuadOptions o;
    o.delta = 0.01;
    QuadResult r;
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(p.texture->integrate_quad(q.data(), o, &r), Status::ok);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(r.stats.flags & QUAD_SELF_INTERSECTING);
    const bool capped = (r.stats.flags & QUAD_LEVEL_CAPPED) != 0;
    const bool fallback = (r.stats.flags & QUAD_FALLBACK_EXACT) != 0;
    EXPECT_TRUE(capped || fallback || r.stats.area_error <= o.delta) << r.stats.flags;
    if (capped) {
        EXPECT_GT(r.stats.area_error, 0.0);
    }
    EXPECT_LT(ms, 1000.0) << "one quad took " << ms << " ms";
    std::printf("[ info ] long bow-tie: %.1f ms, flags %u, area error %.3g, %llu fragments\n", ms,
                r.stats.flags, r.stats.area_error, (unsigned long long)r.stats.fragments);
}

// The exact-where-cheaper path is bounded like the cover's fallback. At a tiny delta eq. (9)
// asks for millions of fragments, so the switch's allowance (crossings <= 32 + fragments / 2)
// admits a quad over 4000 x 4000 tiles of a 16^2 texture, whose exact integral walks 4000
// tile rows at some 64 units each (~2.6e5): above the ~1 ms fallback bound (2^17), below the
// exact mode's (2^20), which the path used before this bound.
// Expected: integrate_quad does not take the exact path for it (no QUAD_EXACT_CHEAPER, no
// QUAD_FALLBACK_EXACT), builds at most max_fragments fragments, and its colour is within
// its reported area_error x range of the exact mode's (which still answers it).
TEST(Hostile, ExactWhereCheaperStaysWithinTheFallbackBound) {
    const Image img = random_image(16, 16, 21);
    const PackedTexture p = make_texture(img);
    const auto range = value_range(img);
    const Quad q = {Vec2{0.25, 0.5}, Vec2{4000.25, 30.5}, Vec2{3980.25, 4000.5},
                    Vec2{-19.75, 3970.5}};
    QuadOptions o;
    o.delta = 1e-6;
    QuadResult r, x;
    ASSERT_EQ(p.texture->integrate_quad(q.data(), o, &r), Status::ok);
    ASSERT_EQ(p.texture->integrate_quad_exact(q.data(), o, &x), Status::ok);
    EXPECT_FALSE(r.stats.flags & QUAD_EXACT_CHEAPER) << r.stats.flags;
    EXPECT_FALSE(r.stats.flags & QUAD_FALLBACK_EXACT) << r.stats.flags;
    EXPECT_LE(r.stats.fragments, o.max_fragments);
    for (int k = 0; k < 4; ++k)
        EXPECT_LE(std::fabs(channel(r.color, k) - channel(x.color, k)),
                  r.stats.area_error * range[std::size_t(k)] + 1e-12)
            << "channel " << k << ", area error " << r.stats.area_error;
}

}  // namespace
}  // namespace areal::test

namespace areal::test {
namespace {

// Quads whose bounding box nears a double's range (tests/fuzz/regressions/query: three of
// issue 9's faults, found by the fuzzers and while measuring FAULTS.md): a square of side
// 1e162..4e307 came back ok and "degenerate" (16 eps E^2 overflowed, so its infinite area was
// read as zero); a bow-tie whose box is 1.8e308 claimed an infinite or understated error; a
// quad whose box overflows got a NaN colour with status ok. Now every quad whose box exceeds
// 2^1000 in area is refused with invalid_argument, and below that bound results are finite
// and sound (the cover's claimed error is its areas').
TEST(Hostile, QuadsWhoseBoundingBoxNearsOverflowAreRefusedOrSound) {
    const PackedTexture p = make_texture(random_image(8, 8, 3));
    auto refused = [&](const Quad& q, double delta, const char* what) {
        QuadOptions o;
        o.delta = delta;
        QuadResult r;
        Error e;
        EXPECT_EQ(p.texture->integrate_quad(q.data(), o, &r, &e), Status::invalid_argument) << what;
        EXPECT_NE(e.message.find("overflows"), std::string::npos) << what << ": " << e.message;
        EXPECT_EQ(p.texture->integrate_quad_exact(q.data(), o, &r, &e), Status::invalid_argument)
            << what;
    };
    for (const double side : {1e151, 1e162, 1e200, 1e250, 4e307, 1e308}) {
        const Quad q = {Vec2{0, 0}, Vec2{side, 0}, Vec2{side, side}, Vec2{0, side}};
        refused(q, 0.05, "square");
    }
    refused(Quad{Vec2{-2.68e154, -6.68e153}, Vec2{-6.68e153, 1e-321}, Vec2{0, -6.68e153},
                 Vec2{6e-312, 1e-309}},
            0.25, "bow-tie with a 1.8e308 box");
    refused(Quad{Vec2{-4.63e158, -4.63e158}, Vec2{-4.63e158 * (1 + 1e-15), -4.63e158},
                 Vec2{-4.63e158, -4.63e158 * (1 + 2e-15)}, Vec2{9e-311, 0}},
            0.05, "sliver with an overflowing box");
    // Just inside the bound: a square of side 2^499 (box 2^998) is integrated, not degenerate,
    // finite; so is a long thin quad whose box is small although its extent is huge.
    for (const double side : {std::ldexp(1.0, 499), 1e100}) {
        const Quad q = {Vec2{0, 0}, Vec2{side, 0}, Vec2{side, side}, Vec2{0, side}};
        expect_sound_cover(*p.texture, q, 0.05);
        QuadResult r;
        QuadOptions o;
        ASSERT_EQ(p.texture->integrate_quad(q.data(), o, &r), Status::ok);
        EXPECT_FALSE(r.stats.flags & QUAD_DEGENERATE);
        EXPECT_TRUE(std::isfinite(r.color.r) && std::isfinite(r.color.a));
    }
    const Quad thin = {Vec2{0, 0}, Vec2{1e200, 1e-190}, Vec2{1e200, 2e-190}, Vec2{0, 1e-190}};
    QuadResult r;
    QuadOptions o;
    ASSERT_EQ(p.texture->integrate_quad(thin.data(), o, &r), Status::ok);
    EXPECT_TRUE(std::isfinite(r.color.r) && std::isfinite(r.color.a));
}

}  // namespace
}  // namespace areal::test
