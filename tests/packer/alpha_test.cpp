// Colour and alpha handling (SPEC.md 1.2) on hand-picked texels whose right answers differ
// from every plausible mistake: premultiplying before linearising, letting OIIO premultiply
// sRGB-encoded values on read, gamma-decoding alpha, decoding linear sources.
#include "packer_test_util.hpp"

#include <areal/packer/pack.hpp>

namespace areal::packer::test {
namespace {

/// One 2x1 image: texel 0 as given, texel 1 black transparent/opaque (so it is not uniform).
RawImage two_texels(OIIO::TypeDesc type, std::vector<double> texel0) {
    RawImage img;
    img.width = 2;
    img.height = 1;
    img.channels = int(texel0.size());
    img.type = type;
    img.samples = texel0;
    img.samples.resize(texel0.size() * 2, 0.0);
    return img;
}

/// The packed value of channel c of texel 0; exact to 2^-41 (s = 40 for two texels). These
/// tests pack with the exact 64-bit table (exact64()): its 2^-41 grid, not RBLK's 2^-17,
/// is what lets TOL tell a colour-pipeline slip of 1e-9 from quantisation.
double packed_texel0(const std::string& path, int c) {
    const Packed p(path);
    EXPECT_EQ(p.fraction_bits(), 40);
    return p.block_sum(0, 0, 1, 1, c);
}

constexpr double TOL = 1e-12;  // 2^-41 quantisation plus double rounding, with margin

TEST(Alpha, StraightPngIsLinearisedThenPremultiplied) {
    TempDir dir;
    write_image(dir / "a.png", two_texels(OIIO::TypeDesc::UINT8, {200, 60, 255, 100}));
    const PackSummary s = pack_file(dir / "a.png", dir / "a.areal", exact64());
    EXPECT_EQ(s.source_alpha, 1u);
    const double a = 100.0 / 255.0;
    EXPECT_NEAR(packed_texel0(dir / "a.areal", 0), reference_eotf(200.0 / 255.0) * a, TOL);
    EXPECT_NEAR(packed_texel0(dir / "a.areal", 1), reference_eotf(60.0 / 255.0) * a, TOL);
    EXPECT_NEAR(packed_texel0(dir / "a.areal", 2), a, TOL);  // eotf(1) * a
    EXPECT_NEAR(packed_texel0(dir / "a.areal", 3), a, TOL);  // alpha is not decoded
    // The wrong orders give clearly different numbers (so the checks above can fail):
    // premultiply-then-decode would be eotf(200/255 * a) = 0.0746...; ours is 0.2265...
    EXPECT_GT(std::fabs(reference_eotf(200.0 / 255.0 * a) - reference_eotf(200.0 / 255.0) * a),
              0.1);
    // The default payload (RBLK) holds the same values on its 2^-16 grid: within 2^-17, read
    // through the runtime (Packed::block_sum).
    pack_file(dir / "a.png", dir / "b.areal");
    const Packed b(dir / "b.areal");
    ASSERT_NE(b.view.raster_blocked, nullptr);
    const double grid = std::ldexp(1.0, -17) + 1e-15;
    EXPECT_NEAR(b.block_sum(0, 0, 1, 1, 0), reference_eotf(200.0 / 255.0) * a, grid);
    EXPECT_NEAR(b.block_sum(0, 0, 1, 1, 1), reference_eotf(60.0 / 255.0) * a, grid);
    EXPECT_NEAR(b.block_sum(0, 0, 1, 1, 2), a, grid);
    EXPECT_NEAR(b.block_sum(0, 0, 1, 1, 3), a, grid);
}

TEST(Alpha, Straight16BitGreyAlpha) {
    TempDir dir;
    write_image(dir / "g.png", two_texels(OIIO::TypeDesc::UINT16, {40000, 20000}));
    pack_file(dir / "g.png", dir / "g.areal", exact64());
    const double a = 20000.0 / 65535.0;
    EXPECT_NEAR(packed_texel0(dir / "g.areal", 0), reference_eotf(40000.0 / 65535.0) * a, TOL);
    EXPECT_NEAR(packed_texel0(dir / "g.areal", 1), a, TOL);
}

TEST(Alpha, StraightTiff) {
    TempDir dir;
    write_image(dir / "t.tif", two_texels(OIIO::TypeDesc::UINT8, {200, 60, 255, 100}), true);
    const PackSummary s = pack_file(dir / "t.tif", dir / "t.areal", exact64());
    EXPECT_EQ(s.source_alpha, 1u);
    EXPECT_NEAR(packed_texel0(dir / "t.areal", 0), reference_eotf(200.0 / 255.0) * (100.0 / 255.0),
                TOL);
}

TEST(Alpha, AssociatedSrgbTiffIsDecodedStraight) {
    // An associated-alpha 8-bit TIFF holds sRGB-encoded premultiplied samples: the encoding
    // applies to the straight colour (c / a), so the linear premultiplied value is
    // eotf(c / a) * a.
    TempDir dir;
    write_image(dir / "p.tif", two_texels(OIIO::TypeDesc::UINT8, {78, 20, 100, 100}), false);
    const PackSummary s = pack_file(dir / "p.tif", dir / "p.areal", exact64());
    EXPECT_EQ(s.source_alpha, 2u);
    EXPECT_EQ(s.source_transfer, 1u);
    const double a = 100.0 / 255.0;
    EXPECT_NEAR(packed_texel0(dir / "p.areal", 0), reference_eotf((78.0 / 255.0) / a) * a, TOL);
    EXPECT_NEAR(packed_texel0(dir / "p.areal", 3), a, TOL);
}

TEST(Alpha, ExrIsPremultipliedLinearAsIs) {
    TempDir dir;
    write_image(dir / "e.exr", two_texels(OIIO::TypeDesc::FLOAT, {0.3, 0.125, 0.7, 0.5}), false);
    const PackSummary s = pack_file(dir / "e.exr", dir / "e.areal", exact64());
    EXPECT_EQ(s.source_alpha, 2u);
    EXPECT_EQ(s.source_transfer, 2u);
    EXPECT_NEAR(packed_texel0(dir / "e.areal", 0), double(0.3f), TOL);
    EXPECT_NEAR(packed_texel0(dir / "e.areal", 1), 0.125, TOL);
    EXPECT_NEAR(packed_texel0(dir / "e.areal", 2), double(0.7f), TOL);
    EXPECT_NEAR(packed_texel0(dir / "e.areal", 3), 0.5, TOL);
}

TEST(ColourSpace, OptionOverridesDetection) {
    TempDir dir;
    write_image(dir / "a.png", two_texels(OIIO::TypeDesc::UINT8, {200, 60, 255, 100}));
    PackOptions linear;
    linear.color_space = ColorSpace::linear;
    const PackSummary s = pack_file(dir / "a.png", dir / "lin.areal", exact64(linear));
    EXPECT_EQ(s.source_transfer, 2u);
    const double a = 100.0 / 255.0;
    EXPECT_NEAR(packed_texel0(dir / "lin.areal", 0), 200.0 / 255.0 * a, TOL);

    write_image(dir / "e.exr", two_texels(OIIO::TypeDesc::FLOAT, {0.5, 0.25, 1.0}), false);
    PackOptions srgb;
    srgb.color_space = ColorSpace::srgb;
    EXPECT_EQ(pack_file(dir / "e.exr", dir / "s.areal", exact64(srgb)).source_transfer, 1u);
    EXPECT_NEAR(packed_texel0(dir / "s.areal", 0), reference_eotf(0.5), TOL);
    EXPECT_NEAR(packed_texel0(dir / "s.areal", 1), reference_eotf(0.25), TOL);
}

TEST(ColourSpace, AutoFollowsTheFilesTag) {
    // A 16-bit PNG tagged linear (gAMA 1.0) is not decoded; a float TIFF tagged sRGB is.
    // (OIIO's TIFF writer records sRGB but not Linear, and its EXR reader always says
    // Linear, so these are the combinations a file can actually carry.)
    TempDir dir;
    write_image(dir / "l.png", two_texels(OIIO::TypeDesc::UINT16, {30000, 0, 65535}), true,
                "Linear");
    EXPECT_EQ(pack_file(dir / "l.png", dir / "l.areal", exact64()).source_transfer, 2u);
    EXPECT_NEAR(packed_texel0(dir / "l.areal", 0), 30000.0 / 65535.0, TOL);
    write_image(dir / "s.tif", two_texels(OIIO::TypeDesc::FLOAT, {0.5, 0, 1}), false, "sRGB");
    EXPECT_EQ(pack_file(dir / "s.tif", dir / "s.areal", exact64()).source_transfer, 1u);
    EXPECT_NEAR(packed_texel0(dir / "s.areal", 0), reference_eotf(0.5), TOL);
}

TEST(ColourSpace, ParseNames) {
    EXPECT_EQ(parse_color_space("auto"), ColorSpace::automatic);
    EXPECT_EQ(parse_color_space("sRGB"), ColorSpace::srgb);
    EXPECT_EQ(parse_color_space("LINEAR"), ColorSpace::linear);
    EXPECT_THROW(parse_color_space("rec709"), PackError);
}

}  // namespace
}  // namespace areal::packer::test
