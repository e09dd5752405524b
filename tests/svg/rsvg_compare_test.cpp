// The front end against an independent SVG implementation: every file in tests/data/svg is
// rendered by rsvg-convert (librsvg) and by a point-sampling rasteriser of our VectorScene
// (reference_raster.hpp, 4 x 4 samples per pixel), both at the document's own pixel size,
// and compared in 8-bit sRGB.
//
// librsvg (cairo) blends, interpolates gradients and anti-aliases in sRGB-encoded values;
// the scene contract is linear light (SPEC.md 1.2). So the reference rasteriser runs twice:
// in rsvg's blending space, where everything must match (mean absolute difference <= 1.5
// levels: the two anti-aliasing methods differ on edge pixels; and at most 2 levels on
// pixels away from edges, where all samples of the pixel and its 8 neighbours agree: same
// geometry, colours, stacking, gradient geometry), and in linear light, whose numbers are
// printed (they differ where partial opacity or gradients blend, by design).
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <areal/packer/svg.hpp>

#include "area_support.hpp"
#include "reference_raster.hpp"
#include "unique_temp_path.hpp"

namespace areal::packer::svg {
namespace {

struct Comparison {
    double mean = 0;
    int max_interior = 0;
    int interior_pixels = 0;
};

Comparison difference(const test::Raster& ours, const std::vector<unsigned char>& ref) {
    Comparison c;
    double total = 0;
    const std::size_t pixels = std::size_t(ours.width) * ours.height;
    for (std::size_t p = 0; p < pixels; ++p) {
        int diff = 0;
        for (int k = 0; k < 3; ++k) {
            const int d = std::abs(int(ours.rgba[p * 4 + k]) - int(ref[p * 4 + k]));
            diff = std::max(diff, d);
            total += d;
        }
        if (ours.interior[p]) {
            ++c.interior_pixels;
            c.max_interior = std::max(c.max_interior, diff);
        }
    }
    c.mean = total / (3.0 * double(pixels));
    return c;
}

Comparison compare(const std::string& name) {
    const std::string path = test::data_path(name);
    const VectorScene scene = parse_file(path);
    const int w = int(scene.pixel_width), h = int(scene.pixel_height);
    const std::filesystem::path tmp = ::test::unique_temp_path("areal_svg_rsvg", ".png");
    const std::string cmd = "rsvg-convert -w " + std::to_string(w) + " -h " + std::to_string(h) +
                            " '" + path + "' -o '" + tmp.string() + "' 2>/dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::vector<unsigned char> ref(std::size_t(w) * h * 4, 255);
    // Straight alpha as the PNG holds it (OpenImageIO would premultiply by default).
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(tmp.string(), &config);
    EXPECT_TRUE(in) << tmp;
    if (!in) return {};
    EXPECT_EQ(in->spec().width, w);
    EXPECT_EQ(in->spec().height, h);
    in->read_image(0, 0, 0, std::min(4, in->spec().nchannels), OIIO::TypeDesc::UINT8, ref.data(),
                   4);
    in->close();
    std::filesystem::remove(tmp);
    const test::Raster ours = test::render(scene, w, h, 4, test::Blending::srgb);
    const Comparison srgb = difference(ours, ref);
    if (const char* dump = std::getenv("AREAL_SVG_DUMP")) {
        // Debugging aid: both images side by side as PNGs in that folder.
        for (int k = 0; k < 2; ++k) {
            const std::string out =
                std::string(dump) + "/" + name + (k ? ".rsvg.png" : ".ours.png");
            auto o = OIIO::ImageOutput::create(out);
            OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
            spec.attribute("oiio:UnassociatedAlpha", 1);
            if (o && o->open(out, spec)) {
                o->write_image(OIIO::TypeDesc::UINT8, k ? ref.data() : ours.rgba.data());
                o->close();
            }
        }
    }
    const Comparison lin = difference(test::render(scene, w, h, 4, test::Blending::linear), ref);
    std::printf(
        "%-18s %4dx%-4d rsvg-space blending: mean %.3f, max interior %d (%d interior px); "
        "linear light: mean %.3f, max interior %d\n",
        name.c_str(), w, h, srgb.mean, srgb.max_interior, srgb.interior_pixels, lin.mean,
        lin.max_interior);
    return srgb;
}

bool have_rsvg() { return std::system("rsvg-convert --version >/dev/null 2>&1") == 0; }

class SvgAgainstRsvg : public ::testing::TestWithParam<const char*> {};

TEST_P(SvgAgainstRsvg, SameGeometryColoursAndStacking) {
    if (!have_rsvg()) GTEST_SKIP() << "rsvg-convert (librsvg2-bin) is not installed";
    const Comparison c = compare(GetParam());
    EXPECT_LE(c.mean, 1.5);
    EXPECT_LE(c.max_interior, 2);
    EXPECT_GT(c.interior_pixels, 0);
}

INSTANTIATE_TEST_SUITE_P(Files, SvgAgainstRsvg,
                         ::testing::Values("basic_shapes.svg", "strokes.svg", "paths.svg",
                                           "transforms.svg", "fill_rules.svg", "use_defs.svg",
                                           "style_cascade.svg", "viewbox_slice.svg",
                                           "gradients.svg", "opacity.svg"));

}  // namespace
}  // namespace areal::packer::svg
