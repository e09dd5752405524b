// `areal-pack render`: each output pixel is the exact mean of the unit texture over the
// pixel's square, checked against an independent exact box filter of the source texels.
#include "packer_test_util.hpp"

#include <areal/packer/colour.hpp>
#include <areal/packer/pack.hpp>
#include <areal/packer/render.hpp>

namespace areal::packer::test {
namespace {

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

/// Reads an image as floats (no alpha conversion).
RawImage read_float(const std::string& path) { return read_back(path, OIIO::TypeDesc::FLOAT); }

/// Exact box filter of the linear premultiplied texels onto an OW x OH grid, in closed form:
/// pixel (x, y) covers texel-space [x W/OW, (x+1) W/OW) x [y H/OH, (y+1) H/OH), and each
/// texel contributes its value times its overlap (a product of two interval overlaps).
std::vector<double> box_filter(const RawImage& img, int OW, int OH, bool srgb, Alpha alpha) {
    const int W = img.width, H = img.height, C = img.channels;
    std::vector<double> out(std::size_t(OW) * std::size_t(OH) * std::size_t(C), 0.0);
    auto overlap = [](double a0, double a1, double b0, double b1) {
        return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
    };
    for (int y = 0; y < OH; ++y)
        for (int x = 0; x < OW; ++x) {
            const double u0 = double(x) * W / OW, u1 = double(x + 1) * W / OW;
            const double v0 = double(y) * H / OH, v1 = double(y + 1) * H / OH;
            const double area = (u1 - u0) * (v1 - v0);
            for (int j = 0; j < H; ++j)
                for (int i = 0; i < W; ++i) {
                    const double w = overlap(u0, u1, i, i + 1) * overlap(v0, v1, j, j + 1);
                    if (w == 0) continue;
                    for (int c = 0; c < C; ++c)
                        out[(std::size_t(y) * std::size_t(OW) + std::size_t(x)) * std::size_t(C) +
                            std::size_t(c)] += w / area * expected_value(img, i, j, c, srgb, alpha);
                }
        }
    return out;
}

RenderOptions size(int w, int h) {
    RenderOptions o;
    o.width = w;
    o.height = h;
    return o;
}

TEST(Render, ExrDownscaleIsAnExactBoxFilter) {
    TempDir dir;
    const RawImage img = random_raw(13, 7, 4, OIIO::TypeDesc::UINT8, 31);
    write_image(dir / "s.png", img);
    const std::vector<double> ref = box_filter(img, 5, 3, true, Alpha::straight);
    for (const bool blocked : {false, true}) {
        SCOPED_TRACE(blocked ? "payload blocked" : "payload exact64");
        if (blocked) pack_file(dir / "s.png", dir / "s.areal");
        else pack_file(dir / "s.png", dir / "s.areal", exact64());
        RenderOptions o = size(5, 3);
        o.exr_float = true;
        render_file(dir / "s.areal", dir / "r.exr", o);
        const RawImage r = read_float(dir / "r.exr");
        ASSERT_EQ(r.width, 5);
        ASSERT_EQ(r.height, 3);
        ASSERT_EQ(r.channels, 4);
        // Tolerance: float output (2^-24 relative, values <= 1 -> 6e-8) plus the runtime's
        // exact rectangle integral, which issue 2 bounds by 1e-6 absolute; 1.1e-6 in all.
        // RBLK's texels are within 2^-17 of the decoded values (SPEC.md 3.6), so a pixel's
        // mean over them is too.
        const double tol = 1.1e-6 + (blocked ? std::ldexp(1.0, -17) : 0.0);
        for (std::size_t k = 0; k < ref.size(); ++k) EXPECT_NEAR(r.samples[k], ref[k], tol) << k;
    }
}

TEST(Render, ExrUpscaleNonPowerOfTwoHalf) {
    TempDir dir;
    const RawImage img = random_raw(3, 2, 3, OIIO::TypeDesc::FLOAT, 32);
    write_image(dir / "s.exr", img, false);
    pack_file(dir / "s.exr", dir / "s.areal");
    render_file(dir / "s.areal", dir / "r.exr", size(7, 5));
    const RawImage r = read_float(dir / "r.exr");
    ASSERT_EQ(r.channels, 3);
    const std::vector<double> ref = box_filter(img, 7, 5, false, Alpha::none);
    // Half output: 11-bit significand, relative error <= 2^-11 = 4.9e-4 for values <= 1.
    // The float source's RBLK grid adds at most M 2^-22 = 2.4e-7 (M <= 1, SPEC.md 3.6).
    for (std::size_t k = 0; k < ref.size(); ++k)
        EXPECT_NEAR(r.samples[k], ref[k], 4.9e-4 * ref[k] + 1e-6 + std::ldexp(1.0, -22)) << k;
}

TEST(Render, PngAtSourceSizeRoundTripsTheSource) {
    // Same size: every pixel is exactly one texel. Un-premultiplying and re-encoding gives the
    // source's straight 8-bit codes back exactly where alpha > 0 (the table's 2^-41 error,
    // divided by alpha >= 1/255, is far below half a code), and the image is the right way
    // up (row 0 = top). The exact 64-bit table: RBLK's 2^-17, divided by an alpha of 1/255,
    // is 0.002, enough to move a code near a rounding boundary.
    TempDir dir;
    RawImage img = random_raw(11, 6, 4, OIIO::TypeDesc::UINT8, 33);
    for (int i = 0; i < 11; ++i) img.at(i, 0, 3) = 255;  // an opaque top row
    img.at(0, 5, 3) = 0;
    write_image(dir / "s.png", img);
    pack_file(dir / "s.png", dir / "s.areal", exact64());
    render_file(dir / "s.areal", dir / "r.png", size(11, 6));
    const RawImage r = read_back(dir / "r.png", OIIO::TypeDesc::UINT8);
    ASSERT_EQ(r.channels, 4);
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 11; ++i) {
            EXPECT_EQ(r.at(i, j, 3), img.at(i, j, 3)) << i << "," << j;
            for (int c = 0; c < 3; ++c) {
                const double expect = img.at(i, j, 3) > 0 ? img.at(i, j, c) : 0.0;
                EXPECT_EQ(r.at(i, j, c), expect) << i << "," << j << "," << c;
            }
        }
}

TEST(Render, PngDownscaleAveragesInLinearLight) {
    // A 2x1 black/white pair rendered to 1x1: linear mean 0.5, encoded as sRGB 188 (not
    // 128, which averaging the codes would give).
    TempDir dir;
    RawImage img;
    img.width = 2, img.height = 1, img.channels = 1, img.type = OIIO::TypeDesc::UINT8;
    img.samples = {0, 255};
    write_image(dir / "bw.png", img);
    pack_file(dir / "bw.png", dir / "bw.areal");
    render_file(dir / "bw.areal", dir / "r.png", size(1, 1));
    const RawImage r = read_back(dir / "r.png", OIIO::TypeDesc::UINT8);
    ASSERT_EQ(r.channels, 1);
    EXPECT_EQ(r.samples[0], std::round(srgb_oetf(0.5) * 255.0));
    EXPECT_EQ(r.samples[0], 188.0);
}

TEST(Render, UniformTextureRendersItsColour) {
    TempDir dir;
    RawImage img = random_raw(6, 6, 3, OIIO::TypeDesc::UINT8, 1);
    for (int k = 0; k < 36; ++k)
        img.samples[std::size_t(3 * k)] = 10, img.samples[std::size_t(3 * k + 1)] = 128,
                                    img.samples[std::size_t(3 * k + 2)] = 250;
    write_image(dir / "u.png", img);
    pack_file(dir / "u.png", dir / "u.areal");
    render_file(dir / "u.areal", dir / "r.png", size(4, 9));
    const RawImage r = read_back(dir / "r.png", OIIO::TypeDesc::UINT8);
    for (int j = 0; j < 9; ++j)
        for (int i = 0; i < 4; ++i) {
            EXPECT_EQ(r.at(i, j, 0), 10.0);
            EXPECT_EQ(r.at(i, j, 1), 128.0);
            EXPECT_EQ(r.at(i, j, 2), 250.0);
        }
}

TEST(Render, DeterministicAtAnyThreadCount) {
    TempDir dir;
    write_image(dir / "s.png", random_raw(40, 30, 4, OIIO::TypeDesc::UINT8, 5));
    pack_file(dir / "s.png", dir / "s.areal");
    RenderOptions one = size(17, 23), two = size(17, 23);
    one.threads = 1;
    two.threads = 2;
    render_file(dir / "s.areal", dir / "a.exr", one);
    render_file(dir / "s.areal", dir / "b.exr", two);
    EXPECT_EQ(slurp(dir / "a.exr"), slurp(dir / "b.exr"));
    render_file(dir / "s.areal", dir / "a.png", one);
    render_file(dir / "s.areal", dir / "b.png", two);
    EXPECT_EQ(slurp(dir / "a.png"), slurp(dir / "b.png"));
    EXPECT_EQ(dir.entries(),
              (std::vector<std::string>{"a.exr", "a.png", "b.exr", "b.png", "s.areal", "s.png"}));
}

TEST(Render, SizeParsing) {
    RenderOptions o;
    parse_size("512x256", &o);
    EXPECT_EQ(o.width, 512);
    EXPECT_EQ(o.height, 256);
    parse_size("1X65536", &o);
    EXPECT_EQ(o.height, 65536);
    for (const char* bad : {"", "0x5", "5x0", "abc", "5x", "x5", "-3x4", "65537x1", "3x4x5",
                            "100000x100000", "16385x16385", " 5x5"}) {
        try {
            parse_size(bad, &o);
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const PackError& e) {
            EXPECT_TRUE(contains(e.what(), "bad --size")) << e.what();
        }
    }
}

TEST(Render, Errors) {
    TempDir dir;
    write_image(dir / "s.png", random_raw(4, 4, 3, OIIO::TypeDesc::UINT8, 5));
    pack_file(dir / "s.png", dir / "s.areal");
    auto err = [&](const std::string& in, const std::string& out) {
        try {
            render_file(in, out, size(4, 4));
        } catch (const PackError& e) {
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
            return std::string(e.what());
        }
        ADD_FAILURE() << in << " -> " << out;
        return std::string();
    };
    EXPECT_TRUE(contains(err(dir / "s.areal", dir / "r.jpg"), ".png or .exr"));
    EXPECT_TRUE(contains(err(dir / "s.areal", dir / "nodir/r.png"), "does not exist"));
    EXPECT_TRUE(contains(err(dir / "missing.areal", dir / "r.png"), "missing.areal"));
    EXPECT_TRUE(contains(err(dir / "s.png", dir / "r.png"), "s.png"));  // not a packed texture
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"s.areal", "s.png"}));
}

}  // namespace
}  // namespace areal::packer::test
