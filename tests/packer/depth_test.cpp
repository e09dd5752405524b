// Raster depth limits (--max-level, --finest-footprint; packer/src/raster_depth.hpp): which
// level is kept, that regions of whole kept texels integrate as at full resolution, and the
// error added for footprints at least X wide, all against a brute-force reference on the
// full-resolution image: each texel's value from the colour pipeline's reference
// (packer_test_util.hpp) times the exact area of its square inside the region, clipped here
// polygon by texel (Sutherland-Hodgman), independently of the packer's box averaging.
//
// Tolerances: the stored values are within 2^-17 of the packer's doubles (RBLK fixed grid,
// SPEC.md 3.6) or 2^-(s+1) (RSAT), so a mean is within that of the exact one; 1e-12 more for
// the reference's and the runtime's double rounding (sums of a few thousand terms <= 1).
// The footprint error bound is raster_depth.hpp's, derived there.
#include "packer_test_util.hpp"

#include <areal/areal.hpp>

#include <array>

namespace areal::packer::test {
namespace {

using Poly = std::vector<Vec2>;

/// The part of polygon p with coordinate `axis` on the `keep_below` side of `at`.
Poly clip(const Poly& p, int axis, double at, bool keep_below) {
    Poly out;
    auto coord = [axis](const Vec2& q) { return axis == 0 ? q.x : q.y; };
    auto inside = [&](const Vec2& q) { return keep_below ? coord(q) <= at : coord(q) >= at; };
    for (std::size_t k = 0; k < p.size(); ++k) {
        const Vec2& a = p[k];
        const Vec2& b = p[(k + 1) % p.size()];
        if (inside(a)) out.push_back(a);
        if (inside(a) != inside(b)) {
            const double t = (at - coord(a)) / (coord(b) - coord(a));
            out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
        }
    }
    return out;
}

double area(const Poly& p) {
    double s = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const Vec2& a = p[k];
        const Vec2& b = p[(k + 1) % p.size()];
        s += a.x * b.y - b.x * a.y;
    }
    return std::fabs(s) / 2;
}

/// The full-resolution image's exact linear premultiplied values, [j][i][c].
struct Reference {
    int W = 0, H = 0, C = 0;
    std::vector<double> v;
    double range[4] = {0, 0, 0, 0};
    double at(int i, int j, int c) const {
        return v[(std::size_t(j) * std::size_t(W) + std::size_t(i)) * std::size_t(C) +
                 std::size_t(c)];
    }

    Reference(const RawImage& img, Alpha alpha) : W(img.width), H(img.height), C(img.channels) {
        v.resize(std::size_t(W) * std::size_t(H) * std::size_t(C));
        double lo[4] = {1e300, 1e300, 1e300, 1e300}, hi[4] = {-1e300, -1e300, -1e300, -1e300};
        for (int j = 0; j < H; ++j)
            for (int i = 0; i < W; ++i)
                for (int c = 0; c < C; ++c) {
                    const double x = expected_value(img, i, j, c, true, alpha);
                    v[(std::size_t(j) * std::size_t(W) + std::size_t(i)) * std::size_t(C) +
                      std::size_t(c)] = x;
                    lo[c] = std::min(lo[c], x);
                    hi[c] = std::max(hi[c], x);
                }
        for (int c = 0; c < C; ++c) range[c] = hi[c] - lo[c];
    }

    /// Mean over the polygon (unit-texture coordinates inside [0, 1]^2), per stored channel.
    std::array<double, 4> mean(const Poly& p) const {
        double u0 = 1, u1 = 0, v0 = 1, v1 = 0;
        for (const Vec2& q : p) {
            u0 = std::min(u0, q.x), u1 = std::max(u1, q.x);
            v0 = std::min(v0, q.y), v1 = std::max(v1, q.y);
        }
        std::array<double, 4> sum{};
        const int i0 = std::max(0, int(std::floor(u0 * W))),
                  i1 = std::min(W, int(std::ceil(u1 * W)));
        const int j0 = std::max(0, int(std::floor(v0 * H))),
                  j1 = std::min(H, int(std::ceil(v1 * H)));
        for (int j = j0; j < j1; ++j) {
            const Poly row = clip(clip(p, 1, double(j) / H, false), 1, double(j + 1) / H, true);
            if (row.size() < 3) continue;
            for (int i = i0; i < i1; ++i) {
                const double a =
                    area(clip(clip(row, 0, double(i) / W, false), 0, double(i + 1) / W, true));
                for (int c = 0; c < C; ++c) sum[std::size_t(c)] += a * at(i, j, c);
            }
        }
        const double s = area(p);
        for (int c = 0; c < C; ++c) sum[std::size_t(c)] /= s;
        return sum;
    }
};

/// Stored channel c of an RGBA result (Y is r, A is a).
double stored(const Rgba& g, int C, int c) {
    return c == 0 ? g.r : (C == 2 || c == 3) ? g.a : c == 1 ? g.g : g.b;
}

struct InMemory {
    std::vector<std::uint64_t> words;
    std::shared_ptr<const Texture> texture;
    PackSummary summary;
    std::size_t bytes = 0;
    InMemory(const std::string& path, const PackOptions& o) {
        const std::vector<std::uint8_t> b = pack_to_memory(path, o, &summary);
        bytes = b.size();
        words.resize((b.size() + 7) / 8);
        std::memcpy(words.data(), b.data(), b.size());
        Error err;
        texture = Texture::open_memory(words.data(), b.size(), &err);
        if (!texture) throw std::runtime_error("runtime refused the file: " + err.message);
    }
    std::array<double, 4> mean(const Poly& p, int C) const {
        QuadResult r;
        SampleOptions o;
        o.wrap_u = o.wrap_v = Wrap::clamp;
        if (texture->integrate_quad_exact(p.data(), o, &r) != Status::ok)
            throw std::runtime_error("integrate_quad_exact failed");
        std::array<double, 4> m{};
        for (int c = 0; c < C; ++c) m[std::size_t(c)] = stored(r.color, C, c);
        return m;
    }
};

PackOptions level(int max_level, double footprint, RasterPayloadChoice payload) {
    PackOptions o;
    o.max_level = max_level;
    o.finest_footprint = footprint;
    o.payload = payload;
    o.threads = 1;
    return o;
}

// Expected: max_level wins over finest_footprint; a footprint X keeps level ceil(log2(1/X)) + 1;
// the kept image is min(side, 2^L) per side (both sides of the square unit texture), never
// finer than the source; INFO describes the kept raster; bad values are refused by name.
// Each level dropped is a quarter of the table (RSAT: its size is exact; RBLK: within 20% on
// noise, whose cost per texel does not depend on the level).
TEST(Depth, KeptLevelAndSize) {
    TempDir dir;
    write_image(dir / "n.png", random_raw(256, 128, 3, OIIO::TypeDesc::UINT8, 7));
    struct Case {
        int max_level;
        double footprint;
        std::uint32_t w, h;
    };
    for (const Case& k : {Case{-1, 0, 256, 128}, Case{5, 0, 32, 32}, Case{-1, 1.0 / 32, 64, 64},
                          Case{-1, 0.03, 128, 128}, Case{7, 0, 128, 128}, Case{12, 0, 256, 128},
                          Case{3, 1.0 / 1024, 8, 8}, Case{-1, 1.0, 2, 2}, Case{0, 0, 1, 1},
                          Case{-1, 1.0 / 2048, 256, 128}}) {
        SCOPED_TRACE(std::to_string(k.max_level) + " " + std::to_string(k.footprint));
        const InMemory m(dir / "n.png",
                         level(k.max_level, k.footprint, RasterPayloadChoice::exact64));
        EXPECT_EQ(m.summary.width, 256u);
        EXPECT_EQ(m.summary.kept_width, k.w);
        EXPECT_EQ(m.summary.kept_height, k.h);
        EXPECT_EQ(m.texture->info().source_width, k.w);
        EXPECT_EQ(m.texture->info().source_height, k.h);
        EXPECT_EQ(m.texture->info().source_bytes, 256u * 128u * 3u);  // the source's own
        const std::uint64_t rsat = 64 + 8 * std::uint64_t(k.w + 1) * (k.h + 1) * 3;
        if (k.w > 1) {  // 1 x 1 is uniform: no table
            EXPECT_GE(m.bytes, rsat);
            EXPECT_LE(m.bytes, rsat + 1024);  // INFO, TREE, META, section table
        }
    }
    const InMemory l7(dir / "n.png", level(7, 0, RasterPayloadChoice::blocked));
    const InMemory l6(dir / "n.png", level(6, 0, RasterPayloadChoice::blocked));
    const double ratio = double(l7.bytes) / double(l6.bytes);
    EXPECT_GT(ratio, 3.2);
    EXPECT_LT(ratio, 4.8);
    for (const PackOptions& bad : {level(-1, 1.5, RasterPayloadChoice::blocked),
                                   level(-1, -0.1, RasterPayloadChoice::blocked),
                                   level(49, 0, RasterPayloadChoice::blocked)}) {
        try {
            pack_to_memory(dir / "n.png", bad);
            ADD_FAILURE() << "accepted";
        } catch (const PackError& e) {
            const std::string m = e.what();
            EXPECT_TRUE(m.find("--finest-footprint") != std::string::npos ||
                        m.find("--max-level") != std::string::npos)
                << m;
        }
    }
}

// Expected: a rectangle of whole kept texels has the full-resolution mean (box averaging is
// exact), to the stored grid: on sides that are not multiples of 2^L (100 x 60 -> 32 x 32:
// kept texels cover fractions of source texels) and with one side kept whole (37 x 23 at
// level 5 -> 32 x 23), both payloads, straight alpha. The full-depth file is the control.
TEST(Depth, WholeKeptTexelsIntegrateExactly) {
    TempDir dir;
    struct Case {
        int w, h, level;
    };
    for (const Case& k : {Case{100, 60, 5}, Case{37, 23, 5}, Case{64, 64, 3}}) {
        const RawImage img = random_raw(k.w, k.h, 4, OIIO::TypeDesc::UINT8, 11u + unsigned(k.w));
        const std::string path = dir / (std::to_string(k.w) + ".png");
        write_image(path, img);
        const Reference ref(img, Alpha::straight);
        for (RasterPayloadChoice payload :
             {RasterPayloadChoice::blocked, RasterPayloadChoice::exact64}) {
            const InMemory m(path, level(k.level, 0, payload));
            const int W = int(m.summary.kept_width), H = int(m.summary.kept_height);
            ASSERT_EQ(W, std::min(k.w, 1 << k.level));
            ASSERT_EQ(H, std::min(k.h, 1 << k.level));
            const double tol = (payload == RasterPayloadChoice::blocked ? std::ldexp(1.0, -17)
                                                                        : std::ldexp(1.0, -30)) +
                               1e-12;
            std::mt19937 rng(5);
            for (int n = 0; n < 60; ++n) {
                int a = int(rng() % unsigned(W)), b = int(rng() % unsigned(W));
                int c = int(rng() % unsigned(H)), d = int(rng() % unsigned(H));
                if (a > b) std::swap(a, b);
                if (c > d) std::swap(c, d);
                ++b, ++d;
                const double u0 = double(a) / W, u1 = double(b) / W;
                const double v0 = double(c) / H, v1 = double(d) / H;
                const Poly rect = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
                const std::array<double, 4> want = ref.mean(rect), got = m.mean(rect, 4);
                for (int ch = 0; ch < 4; ++ch)
                    ASSERT_NEAR(got[std::size_t(ch)], want[std::size_t(ch)], tol)
                        << k.w << "x" << k.h << " [" << a << "," << b << ")x[" << c << "," << d
                        << ") channel " << ch;
            }
        }
    }
}

// Expected: for footprints at least X wide (rectangles of sides X..4X at random angles; X =
// 1/16 on a 128 x 128 image, kept 32 x 32: each kept texel averages 4 x 4 source texels),
// the kept texture's mean differs from the full-resolution mean by at most raster_depth.hpp's
// bound, range tx ty (2 (Bx / tx + By / ty) + 4) / (4 S), plus the grid. Random codes are
// the worst content for it (every texel independent, full range). The full-depth pack is the
// control (within the grid of the reference). Prints the largest error and its share of the
// bound (docs/BENCHMARKS.md).
TEST(Depth, FootprintErrorWithinBound) {
    TempDir dir;
    const RawImage img = random_raw(128, 128, 3, OIIO::TypeDesc::UINT8, 21);
    write_image(dir / "r.png", img);
    const Reference ref(img, Alpha::none);
    const double X = 1.0 / 16;
    const InMemory kept(dir / "r.png", level(-1, X, RasterPayloadChoice::blocked));
    const InMemory full(dir / "r.png", level(-1, 0, RasterPayloadChoice::blocked));
    ASSERT_EQ(kept.summary.kept_width, 32u);
    const double tx = 1.0 / 32, ty = 1.0 / 32, grid = std::ldexp(1.0, -17) + 1e-12;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(0, 1);
    double worst = 0, worst_share = 0, at_x = 0;
    for (int n = 0; n < 150; ++n) {
        const double a = X * (1 + 3 * unit(rng)), b = X * (1 + 3 * unit(rng));
        const double th = 3.14159265358979 * unit(rng);
        const double cx = std::cos(th), sx = std::sin(th);
        // Half-extents of the rotated rectangle's bounding box, to keep it inside [0, 1]^2.
        const double hx = (std::fabs(a * cx) + std::fabs(b * sx)) / 2;
        const double hy = (std::fabs(a * sx) + std::fabs(b * cx)) / 2;
        const double u = hx + (1 - 2 * hx) * unit(rng), v = hy + (1 - 2 * hy) * unit(rng);
        Poly q;
        for (const auto& [su, sv] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
            const double du = su * a / 2, dv = sv * b / 2;
            q.push_back({u + du * cx - dv * sx, v + du * sx + dv * cx});
        }
        const std::array<double, 4> want = ref.mean(q), got = kept.mean(q, 3),
                                    control = full.mean(q, 3);
        const double S = a * b, Bx = 2 * hx, By = 2 * hy;
        const double shape = tx * ty * (2 * (Bx / tx + By / ty) + 4) / (4 * S);
        for (int c = 0; c < 3; ++c) {
            const double err = std::fabs(got[std::size_t(c)] - want[std::size_t(c)]);
            const double bound = ref.range[c] * shape;
            ASSERT_LE(err, bound + grid) << "quad " << n << " channel " << c;
            ASSERT_NEAR(control[std::size_t(c)], want[std::size_t(c)], grid) << "quad " << n;
            if (err > worst) worst = err;
            worst_share = std::max(worst_share, err / bound);
            if (std::min(a, b) < 1.25 * X) at_x = std::max(at_x, err);
        }
    }
    std::printf(
        "[depth] 150 footprints X..4X wide, random codes 128^2 kept 32^2: max error %.4f "
        "(%.4f for widths < 1.25X), at most %.2f of the bound\n",
        worst, at_x, worst_share);
    EXPECT_GT(worst, 0.0);  // the reduction did change something
}

}  // namespace
}  // namespace areal::packer::test
