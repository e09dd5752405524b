// The packer end to end: images of every supported format, depth and channel count written
// with OpenImageIO, packed, read back through the format reader and checked against a
// brute-force double-precision reference of the linear premultiplied texels.
#include "packer_test_util.hpp"

#include <areal/packer/pack.hpp>

namespace areal::packer::test {
namespace {

namespace fmt = areal::format;

/// Largest |value| over the image's reference texels (for the per-block grid's bound).
double max_abs_value(const RawImage& img, bool srgb, Alpha alpha) {
    double m = 0;
    for (int j = 0; j < img.height; ++j)
        for (int i = 0; i < img.width; ++i)
            for (int c = 0; c < img.channels; ++c)
                m = std::max(m, std::fabs(expected_value(img, i, j, c, srgb, alpha)));
    return m;
}

/// Checks every texel and a set of random blocks of the packed table (either payload)
/// against the reference. Tolerance: each stored texel is within Packed::per_texel_bound of
/// the exact value (SPEC.md 3.3 for RSAT, 3.6 for RBLK), so a block of n texels is within n
/// times that.
void check_table(const Packed& p, const RawImage& img, bool srgb, Alpha alpha, std::uint32_t seed) {
    ASSERT_TRUE(p.has_table());
    const int W = img.width, H = img.height, C = p.channels();
    if (p.view.raster) {
        ASSERT_EQ(int(p.view.raster->width), W);
        ASSERT_EQ(int(p.view.raster->height), H);
    } else {
        ASSERT_EQ(int(p.blocked_record().width), W);
        ASSERT_EQ(int(p.blocked_record().height), H);
    }
    const double per_texel = p.per_texel_bound(max_abs_value(img, srgb, alpha));
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i)
            for (int c = 0; c < C; ++c)
                ASSERT_NEAR(p.block_sum(i, j, i + 1, j + 1, c),
                            expected_value(img, i, j, c, srgb, alpha), per_texel)
                    << "texel (" << i << ", " << j << ") channel " << c;
    std::mt19937 rng(seed);
    for (int k = 0; k < 40; ++k) {
        int x0 = int(rng() % unsigned(W + 1)), x1 = int(rng() % unsigned(W + 1));
        int y0 = int(rng() % unsigned(H + 1)), y1 = int(rng() % unsigned(H + 1));
        if (x0 > x1) std::swap(x0, x1);
        if (y0 > y1) std::swap(y0, y1);
        if (k == 0) x0 = 0, y0 = 0, x1 = W, y1 = H;  // the whole image
        for (int c = 0; c < C; ++c) {
            double expect = 0;
            for (int j = y0; j < y1; ++j)
                for (int i = x0; i < x1; ++i) expect += expected_value(img, i, j, c, srgb, alpha);
            const double n = double(x1 - x0) * double(y1 - y0);
            EXPECT_NEAR(p.block_sum(x0, y0, x1, y1, c), expect, n * per_texel)
                << "block [" << x0 << "," << x1 << ")x[" << y0 << "," << y1 << ") channel " << c;
        }
    }
    if (!p.view.raster) return;
    // Table row 0 and column 0 are zero (SPEC.md 3.3).
    const std::size_t row = std::size_t(W + 1) * std::size_t(C);
    for (std::size_t x = 0; x < row; ++x) ASSERT_EQ(p.view.raster_table[x], 0);
    for (int y = 0; y <= H; ++y)
        for (int c = 0; c < C; ++c)
            ASSERT_EQ(p.view.raster_table[std::size_t(y) * row + std::size_t(c)], 0);
}

/// Root mean = the exact mean of the reference texels, as RGBA. Tolerance: the payload's
/// per-texel bound, plus float rounding of the stored mean (2^-24 relative).
void check_root_mean(const Packed& p, const RawImage& img, bool srgb, Alpha alpha) {
    const int C = img.channels;
    const int stored = p.has_table() ? p.channels() : C;
    double m[4] = {0, 0, 0, 0};
    for (int j = 0; j < img.height; ++j)
        for (int i = 0; i < img.width; ++i)
            for (int c = 0; c < stored; ++c) m[c] += expected_value(img, i, j, c, srgb, alpha);
    for (double& v : m) v /= double(img.width) * img.height;
    double rgba[4];
    if (stored == 1) rgba[0] = rgba[1] = rgba[2] = m[0], rgba[3] = 1;
    else if (stored == 2) rgba[0] = rgba[1] = rgba[2] = m[0], rgba[3] = m[1];
    else if (stored == 3) rgba[0] = m[0], rgba[1] = m[1], rgba[2] = m[2], rgba[3] = 1;
    else
        for (int c = 0; c < 4; ++c) rgba[c] = m[c];
    const double q = p.has_table() ? p.per_texel_bound(max_abs_value(img, srgb, alpha)) : 0.0;
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(double(p.view.nodes[0].mean[c]), rgba[c], q + 1e-7 * std::fabs(rgba[c]) + 1e-30)
            << c;
}

struct FormatCase {
    const char* ext;
    OIIO::TypeDesc::BASETYPE type;
    int channels;
    bool straight;  ///< how the test writes alpha (PNG is always straight)
    fmt::SourceFormat format;
    bool srgb;  ///< what auto detection must conclude
    Alpha alpha;
    bool lossy;
};

/// Keeps GoogleTest from printing each case as "40-byte object <...>".
void PrintTo(const FormatCase& c, std::ostream* os) {
    *os << c.ext << "/" << c.channels << "ch/" << (c.straight ? "straight" : "premultiplied");
}

std::string case_name(const testing::TestParamInfo<FormatCase>& info) {
    const FormatCase& c = info.param;
    return std::string(c.ext) + "_" + OIIO::TypeDesc(c.type).c_str() + "_" +
           std::to_string(c.channels) + (c.straight ? "" : "_assoc");
}

class PackFormats : public testing::TestWithParam<FormatCase> {};

TEST_P(PackFormats, ValuesInfoAndMean) {
    const FormatCase& fc = GetParam();
    TempDir dir;
    const std::string src = dir / (std::string("src.") + fc.ext);
    const std::string out = dir / "out.areal";
    const OIIO::TypeDesc type(fc.type);
    RawImage img = random_raw(13, 7, fc.channels, type, 17u + unsigned(fc.channels));
    write_image(src, img, fc.straight);
    if (fc.lossy) img = read_back(src, type);  // JPEG: the decoded samples are the truth
    else {
        const RawImage back =
            read_back(src, type == OIIO::TypeDesc::UINT8 ? type : OIIO::TypeDesc::FLOAT);
        for (std::size_t k = 0; k < img.samples.size(); ++k) {
            const double scale = type == OIIO::TypeDesc::UINT16 ? 65535.0 : 1.0;
            // Read back through float: a 24-bit significand holds a 16-bit code / 65535 to
            // within 0.004 of a code.
            ASSERT_NEAR(back.samples[k] * scale, img.samples[k], 0.01)
                << "test image did not round-trip";
        }
    }

    // Both payloads: the default (RBLK, SPEC.md 3.6) and the exact 64-bit table (RSAT, 3.3).
    for (const bool blocked : {true, false}) {
        SCOPED_TRACE(blocked ? "payload blocked" : "payload exact64");
        const PackSummary s = blocked ? pack_file(src, out) : pack_file(src, out, exact64());
        const Packed p(out);
        const fmt::InfoRecord& info = *p.view.info;
        EXPECT_EQ(info.kind, 1u);
        EXPECT_EQ(info.source_width, 13u);
        EXPECT_EQ(info.source_height, 7u);
        EXPECT_EQ(info.source_channels, std::uint32_t(fc.channels));
        EXPECT_EQ(info.source_format, std::uint32_t(fc.format));
        EXPECT_EQ(info.source_transfer, fc.srgb ? 1u : 2u);
        const std::uint32_t alpha_code = fc.alpha == Alpha::none       ? 0u
                                         : fc.alpha == Alpha::straight ? 1u
                                                                       : 2u;
        EXPECT_EQ(info.source_alpha, alpha_code);
        EXPECT_EQ(info.source_bytes, 13u * 7u * std::uint64_t(fc.channels) * type.size());
        EXPECT_EQ(info.tree_depth, 4u);  // ceil(log2(13))
        EXPECT_EQ(info.node_count, 1u);
        EXPECT_EQ(p.view.source_name, std::string("src.") + fc.ext);
        EXPECT_EQ(p.view.generator, std::string("areal-pack ") + version_string());
        EXPECT_EQ(info.packer_version, version_code());
        EXPECT_EQ(p.view.node_count, 1u);
        EXPECT_EQ(p.view.nodes[0].first_child, 0u);
        EXPECT_EQ(p.channels(), fc.channels);
        if (blocked) {
            // 13 x 7 texels: one block, so the root is the one payload leaf.
            EXPECT_EQ(p.view.nodes[0].payload,
                      fmt::make_payload(fmt::PayloadKind::raster_blocked, 0));
            EXPECT_EQ(p.view.raster, nullptr);
            const bool fixed =
                fc.format != fmt::SourceFormat::half && fc.format != fmt::SourceFormat::f32;
            EXPECT_EQ(p.blocked_record().grid,
                      std::uint32_t(fixed ? fmt::RblkGrid::fixed16 : fmt::RblkGrid::block_shift));
            // Fixed grid: S = 16. Per-block grid: the largest S <= 40 with W H max|v| 2^S <
            // 2^55 (SPEC.md 3.6); 91 texels of |v| <= 1 allow S = 40.
            EXPECT_EQ(p.fraction_bits(), fixed ? 16 : 40);
        } else {
            EXPECT_EQ(p.view.nodes[0].payload, fmt::make_payload(fmt::PayloadKind::raster, 0));
            EXPECT_EQ(p.view.raster_blocked, nullptr);
            EXPECT_EQ(p.fraction_bits(), 40);  // 62 - ceil(log2(91)) = 55, capped at 40
        }
        EXPECT_EQ(s.packed_bytes, p.size);
        EXPECT_EQ(s.source_bytes, info.source_bytes);
        check_table(p, img, fc.srgb, fc.alpha, 99);
        check_root_mean(p, img, fc.srgb, fc.alpha);
    }
}

using SF = fmt::SourceFormat;
constexpr auto U8 = OIIO::TypeDesc::UINT8;
constexpr auto U16 = OIIO::TypeDesc::UINT16;
constexpr auto HALF = OIIO::TypeDesc::HALF;
constexpr auto F32 = OIIO::TypeDesc::FLOAT;

INSTANTIATE_TEST_SUITE_P(
    AllFormats, PackFormats,
    testing::Values(FormatCase{"png", U8, 1, true, SF::u8, true, Alpha::none, false},
                    FormatCase{"png", U8, 2, true, SF::u8, true, Alpha::straight, false},
                    FormatCase{"png", U8, 3, true, SF::u8, true, Alpha::none, false},
                    FormatCase{"png", U8, 4, true, SF::u8, true, Alpha::straight, false},
                    FormatCase{"png", U16, 1, true, SF::u16, true, Alpha::none, false},
                    FormatCase{"png", U16, 2, true, SF::u16, true, Alpha::straight, false},
                    FormatCase{"png", U16, 3, true, SF::u16, true, Alpha::none, false},
                    FormatCase{"png", U16, 4, true, SF::u16, true, Alpha::straight, false},
                    FormatCase{"tif", U8, 1, true, SF::u8, true, Alpha::none, false},
                    FormatCase{"tif", U8, 3, true, SF::u8, true, Alpha::none, false},
                    FormatCase{"tif", U8, 4, true, SF::u8, true, Alpha::straight, false},
                    FormatCase{"tif", U8, 4, false, SF::u8, true, Alpha::premultiplied, false},
                    FormatCase{"tif", U16, 2, true, SF::u16, true, Alpha::straight, false},
                    FormatCase{"tif", U16, 3, true, SF::u16, true, Alpha::none, false},
                    FormatCase{"tif", U16, 4, true, SF::u16, true, Alpha::straight, false},
                    FormatCase{"tif", F32, 3, true, SF::f32, false, Alpha::none, false},
                    FormatCase{"tif", F32, 4, false, SF::f32, false, Alpha::premultiplied, false},
                    FormatCase{"exr", HALF, 1, false, SF::half, false, Alpha::none, false},
                    FormatCase{"exr", HALF, 2, false, SF::half, false, Alpha::premultiplied, false},
                    FormatCase{"exr", HALF, 3, false, SF::half, false, Alpha::none, false},
                    FormatCase{"exr", HALF, 4, false, SF::half, false, Alpha::premultiplied, false},
                    FormatCase{"exr", F32, 1, false, SF::f32, false, Alpha::none, false},
                    FormatCase{"exr", F32, 3, false, SF::f32, false, Alpha::none, false},
                    FormatCase{"exr", F32, 4, false, SF::f32, false, Alpha::premultiplied, false},
                    FormatCase{"jpg", U8, 1, true, SF::u8, true, Alpha::none, true},
                    FormatCase{"jpg", U8, 3, true, SF::u8, true, Alpha::none, true}),
    case_name);

/// Packs a random RGBA PNG of the given size and checks it like the format cases.
void check_size(int w, int h) {
    TempDir dir;
    const RawImage img = random_raw(w, h, 4, OIIO::TypeDesc::UINT8, std::uint32_t(w * 131 + h));
    write_image(dir / "s.png", img);
    pack_file(dir / "s.png", dir / "s.areal");
    const Packed p(dir / "s.areal");
    if (w * h == 1) {
        // One texel is trivially uniform: a uniform root leaf, no table (SPEC.md 3.2).
        EXPECT_EQ(p.view.raster, nullptr);
        EXPECT_EQ(p.view.nodes[0].payload, 0u);
    } else {
        check_table(p, img, true, Alpha::straight, 5);
    }
    check_root_mean(p, img, true, Alpha::straight);
    std::uint32_t depth = 0;
    while ((1 << depth) < std::max(w, h)) ++depth;
    EXPECT_EQ(p.view.info->tree_depth, depth);
}

TEST(PackSizes, OneByOne) { check_size(1, 1); }
TEST(PackSizes, OneByN) { check_size(1, 37); }
TEST(PackSizes, NByOne) { check_size(37, 1); }
TEST(PackSizes, NonPowerOfTwo) { check_size(300, 200); }
TEST(PackSizes, PowerOfTwo) { check_size(64, 32); }

TEST(PackSizes, TiledFiles) {
    // Tiled TIFF and OpenEXR take the whole-image read path; sizes not multiples of the tile.
    TempDir dir;
    const RawImage exr = random_raw(53, 37, 4, OIIO::TypeDesc::HALF, 41);
    write_image(dir / "t.exr", exr, false, "", 16);
    pack_file(dir / "t.exr", dir / "e.areal");
    check_table(Packed(dir / "e.areal"), exr, false, Alpha::premultiplied, 1);
    const RawImage tif = random_raw(53, 37, 3, OIIO::TypeDesc::UINT16, 42);
    write_image(dir / "t.tif", tif, true, "", 16);
    pack_file(dir / "t.tif", dir / "t.areal");
    check_table(Packed(dir / "t.areal"), tif, true, Alpha::none, 2);
}

TEST(PackUniform, IdenticalTexelsCollapseToOneLeaf) {
    TempDir dir;
    RawImage img = random_raw(64, 48, 4, OIIO::TypeDesc::UINT8, 1);
    for (int j = 0; j < 48; ++j)
        for (int i = 0; i < 64; ++i) {
            img.at(i, j, 0) = 200, img.at(i, j, 1) = 10, img.at(i, j, 2) = 128,
                         img.at(i, j, 3) = 100;
        }
    write_image(dir / "u.png", img);
    const PackSummary s = pack_file(dir / "u.png", dir / "u.areal");
    EXPECT_TRUE(s.uniform);
    const Packed p(dir / "u.areal");
    EXPECT_EQ(p.view.raster, nullptr);
    EXPECT_FALSE(p.has_section(fmt::TAG_RSAT));
    EXPECT_EQ(p.view.nodes[0].payload, 0u);
    EXPECT_EQ(p.view.leaf_count, 1u);
    // The leaf's mean is the texel's colour itself (float rounding only: 2^-24 relative).
    const double a = 100.0 / 255.0;
    const double expect[4] = {reference_eotf(200.0 / 255.0) * a, reference_eotf(10.0 / 255.0) * a,
                              reference_eotf(128.0 / 255.0) * a, a};
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(double(p.view.nodes[0].mean[c]), expect[c], 6e-8 * expect[c]);
    EXPECT_LT(p.size, 512u);  // header, table, INFO, TREE: no per-texel data at all
}

TEST(PackUniform, TransparentTexelsOfAnyColourAreOneColour) {
    // Premultiplied, alpha 0 means colour 0 whatever the straight colour was.
    TempDir dir;
    RawImage img = random_raw(9, 9, 4, OIIO::TypeDesc::UINT8, 2);
    for (int j = 0; j < 9; ++j)
        for (int i = 0; i < 9; ++i) img.at(i, j, 3) = 0;
    write_image(dir / "t.png", img);
    EXPECT_TRUE(pack_file(dir / "t.png", dir / "t.areal").uniform);
    const Packed p(dir / "t.areal");
    for (int c = 0; c < 4; ++c) EXPECT_EQ(p.view.nodes[0].mean[c], 0.0f);
}

TEST(PackUniform, OneDifferentTexelKeepsTheTable) {
    TempDir dir;
    RawImage img = random_raw(16, 16, 3, OIIO::TypeDesc::UINT16, 3);
    for (double& v : img.samples) v = 30000;
    img.at(15, 15, 2) = 30001;
    write_image(dir / "n.png", img);
    EXPECT_FALSE(pack_file(dir / "n.png", dir / "n.areal").uniform);
    const Packed p(dir / "n.areal");
    ASSERT_TRUE(p.has_table());
    check_table(p, img, true, Alpha::none, 4);
}

TEST(PackFixedPoint, FractionBitsFollowTheSpecRule) {
    // SPEC.md 3.3: s as large as keeps |F| < 2^62, at most 40. With 16x16 = 2^8 texels and
    // max |value| = 2^20 exactly, |F| can reach 2^8 * 2^20 * 2^s, so s = 33 (2^61) and s = 34
    // would reach 2^62 exactly, which is not below it. Just under 2^20, s = 34 fits.
    TempDir dir;
    for (auto [peak, expect_s] : {std::pair{1048576.0, 33}, std::pair{-1048576.0, 33},
                                  std::pair{1048575.0, 34}, std::pair{0.75, 40}}) {
        RawImage img = random_raw(16, 16, 1, OIIO::TypeDesc::FLOAT, 7, -3.0, 3.0);
        img.at(5, 9, 0) = peak;
        write_image(dir / "hdr.exr", img, false);
        pack_file(dir / "hdr.exr", dir / "hdr.areal", exact64());  // the RSAT rule
        const Packed p(dir / "hdr.areal");
        EXPECT_EQ(p.fraction_bits(), expect_s) << peak;
        // Independently: the chosen s satisfies the bound and s + 1 would not (or s = 40).
        const double max_abs = std::max(3.0, std::fabs(peak));
        const double bound = 256.0 * std::round(std::ldexp(max_abs, p.fraction_bits()));
        EXPECT_LT(bound, std::ldexp(1.0, 62));
        if (p.fraction_bits() < 40) {
            EXPECT_GE(256.0 * std::round(std::ldexp(max_abs, p.fraction_bits() + 1)),
                      std::ldexp(1.0, 62));
        }
        check_table(p, img, false, Alpha::none, 8);
    }
}

TEST(PackFixedPoint, LargeImageBelowTheCap) {
    // 2048 x 2049 texels: ceil(log2(W H)) = 23, so s = 62 - 23 = 39 for values in [0, 1]
    // (the first size where the 40-bit cap does not decide). A smooth grey ramp keeps the
    // PNG small and the test fast.
    TempDir dir;
    RawImage img;
    img.width = 2048;
    img.height = 2049;
    img.channels = 1;
    img.type = OIIO::TypeDesc::UINT8;
    img.samples.resize(std::size_t(2048) * 2049);
    for (int j = 0; j < 2049; ++j)
        for (int i = 0; i < 2048; ++i) img.at(i, j, 0) = double((i / 8 + j / 8) % 256);
    write_image(dir / "big.png", img);
    const PackSummary s = pack_file(dir / "big.png", dir / "big.areal", exact64());
    EXPECT_EQ(s.fraction_bits, 39);
    const Packed p(dir / "big.areal");
    EXPECT_EQ(p.fraction_bits(), 39);
    EXPECT_EQ(p.view.info->tree_depth, 12u);
    const double per_texel = std::ldexp(1.0, -40) + 1e-15;
    std::mt19937 rng(11);
    for (int k = 0; k < 20; ++k) {
        int x0 = int(rng() % 2049u), x1 = int(rng() % 2049u), y0 = int(rng() % 2050u),
            y1 = int(rng() % 2050u);
        if (x0 > x1) std::swap(x0, x1);
        if (y0 > y1) std::swap(y0, y1);
        if (k == 0) x0 = 0, y0 = 0, x1 = 2048, y1 = 2049;
        // Four million terms: compensated (Neumaier) summation keeps the reference's own
        // rounding near 1e-16 relative; a plain sum would drift by more than the tolerance.
        double expect = 0, comp = 0;
        for (int j = y0; j < y1; ++j)
            for (int i = x0; i < x1; ++i) {
                const double v = reference_eotf(img.at(i, j, 0) / 255.0), t = expect + v;
                comp += std::fabs(expect) >= std::fabs(v) ? (expect - t) + v : (v - t) + expect;
                expect = t;
            }
        expect += comp;
        EXPECT_NEAR(p.block_sum(x0, y0, x1, y1, 0), expect,
                    double(x1 - x0) * (y1 - y0) * per_texel);
    }
}

TEST(PackFixedPoint, NegativeAndHdrValues) {
    TempDir dir;
    const RawImage img = random_raw(21, 11, 4, OIIO::TypeDesc::HALF, 9, -4.0, 300.0);
    write_image(dir / "n.exr", img, false);
    pack_file(dir / "n.exr", dir / "n.areal", exact64());
    const Packed p(dir / "n.areal");
    // max |v| < 300 < 2^9, 231 texels < 2^8: 62 - 8 - 9 = 45, capped at 40.
    EXPECT_EQ(p.fraction_bits(), 40);
    check_table(p, img, false, Alpha::premultiplied, 10);
    // The blocked payload's per-block grid: 231 texels * 300 * 2^S < 2^55 gives S = 38.
    pack_file(dir / "n.exr", dir / "b.areal");
    const Packed b(dir / "b.areal");
    ASSERT_NE(b.view.raster_blocked, nullptr);
    EXPECT_EQ(b.fraction_bits(), 38);
    check_table(b, img, false, Alpha::premultiplied, 10);
}

TEST(PackErrors, ValuesTooLargeOrNotFinite) {
    TempDir dir;
    RawImage img = random_raw(4, 3, 3, OIIO::TypeDesc::FLOAT, 1);
    img.at(2, 1, 1) = 3e38;  // 12 * 3e38 * 2^0 is far above 2^62
    write_image(dir / "big.exr", img, false);
    try {
        pack_file(dir / "big.exr", dir / "big.areal");
        ADD_FAILURE() << "accepted";
    } catch (const PackError& e) {
        EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
        // Numbers for people: %g, not a 39-digit %f expansion.
        EXPECT_NE(std::string(e.what()).find("values up to 3e+38 are"), std::string::npos)
            << e.what();
        EXPECT_EQ(std::string(e.what()).find("000000"), std::string::npos) << e.what();
    }
    img.at(2, 1, 1) = std::numeric_limits<double>::infinity();
    img.at(3, 2, 0) = std::numeric_limits<double>::quiet_NaN();
    write_image(dir / "nan.exr", img, false);
    try {
        pack_file(dir / "nan.exr", dir / "nan.areal");
        ADD_FAILURE() << "accepted";
    } catch (const PackError& e) {
        // The first bad texel in row order is reported, with its position and channel.
        EXPECT_NE(std::string(e.what()).find("texel (2, 1) channel 1 is not finite"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"big.exr", "nan.exr"}));
}

TEST(PackErrors, SizeLimitsRefusedBeforeWork) {
    TempDir dir;
    write_image(dir / "s.png", random_raw(20, 20, 3, OIIO::TypeDesc::UINT8, 1));
    PackOptions o;
    o.max_texels = 399;
    try {
        pack_file(dir / "s.png", dir / "s.areal", o);
        ADD_FAILURE();
    } catch (const PackError& e) {
        EXPECT_NE(std::string(e.what()).find("400 texels, more than the limit of 399"),
                  std::string::npos)
            << e.what();
    }
    o = exact64();
    o.max_output_bytes = 10000;  // the table alone is 64 + 8 * 21 * 21 * 3 = 10648 bytes
    try {
        pack_file(dir / "s.png", dir / "s.areal", o);
        ADD_FAILURE();
    } catch (const PackError& e) {
        EXPECT_NE(std::string(e.what()).find("would be 10.4 KiB (10648 bytes), more than the limit "
                                             "of 9.77 KiB (10000 bytes)"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"s.png"});
}

class PackDeterminism : public testing::TestWithParam<RasterPayloadChoice> {};

TEST_P(PackDeterminism, SameBytesTwiceAndAtAnyThreadCount) {
    TempDir dir;
    write_image(dir / "d.png", random_raw(300, 200, 4, OIIO::TypeDesc::UINT8, 21));
    PackOptions one, two, all;
    one.payload = two.payload = all.payload = GetParam();
    one.threads = 1;
    two.threads = 2;
    pack_file(dir / "d.png", dir / "a.areal", one);
    pack_file(dir / "d.png", dir / "b.areal", two);
    pack_file(dir / "d.png", dir / "c.areal", all);
    all.sync = false;  // skipping the fsync changes nothing in the bytes
    pack_file(dir / "d.png", dir / "d.areal", all);
    const auto a = slurp(dir / "a.areal");
    EXPECT_EQ(a, slurp(dir / "b.areal"));
    EXPECT_EQ(a, slurp(dir / "c.areal"));
    EXPECT_EQ(a, slurp(dir / "d.areal"));
    // The input's directory does not leak into the file: same bytes from another directory.
    fs::create_directory(dir.path / "sub");
    fs::copy_file(dir / "d.png", dir / "sub/d.png");
    pack_file(dir / "sub/d.png", dir / "e.areal", all);
    EXPECT_EQ(a, slurp(dir / "e.areal"));
}

INSTANTIATE_TEST_SUITE_P(Payloads, PackDeterminism,
                         testing::Values(RasterPayloadChoice::blocked,
                                         RasterPayloadChoice::exact64),
                         [](const testing::TestParamInfo<RasterPayloadChoice>& i) {
                             return i.param == RasterPayloadChoice::blocked ? "blocked" : "exact64";
                         });

}  // namespace
}  // namespace areal::packer::test
