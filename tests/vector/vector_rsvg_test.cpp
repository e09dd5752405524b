// Against an independent rasteriser: every SVG in samples/ and tests/data/svg/ rendered by
// rsvg-convert (librsvg) at 512x512 and by the packed texture's exact pixel integrals at the
// same size, compared in 8-bit sRGB over white.
//
// What may differ, and why the bounds are what they are:
// - Anti-aliasing. librsvg blends coverage in sRGB-encoded values, we integrate linear light
//   (SPEC.md 1.2), and librsvg's coverage is a sampled approximation: pixels an edge crosses
//   legitimately differ by tens of levels. They are "edge pixels": pixels whose 3x3
//   neighbourhood in our render is not one colour. Only they may differ by more than 2 levels.
// - Everywhere else both are one colour from the same sRGB value: at most 1 level of rounding
//   apart, plus 1 for librsvg's 8-bit premultiplied intermediates on translucent fills.
// - The mean absolute difference over all pixels and channels stays <= 1 level.
// Gradients: both interpolate stops in sRGB-encoded values; the packer stores each piece of
// a gradient affine in linear light within GRADIENT_TOLERANCE (linear) or the radial
// tolerance of the true colour (packer/src/vector/gradient_cut.hpp), below a level.
// Art made mostly of edges (vector_fine_lines.svg: 0.6-pixel strokes, 60 % of its pixels are
// edge pixels) cannot meet the mean bound: there the two anti-aliasing methods differ on
// most pixels, by design. It keeps the bound off edge pixels; its mean is reported.
#include <areal/areal.hpp>
#include <areal/packer/vector_pack.hpp>

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace areal::vtest {
namespace {

namespace fs = std::filesystem;
constexpr int N = 512;

double srgb_encode(double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}
double srgb_decode(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
int to8(double c) { return int(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); }

/// Our render: the exact mean of each pixel's square (linear premultiplied), over white.
std::vector<int> render_areal(const Texture& t) {
    std::vector<int> out(std::size_t(N) * N * 3);
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) {
            AreaIntegral a;
            t.integrate_rect(double(i) / N, double(j) / N, double(i + 1) / N, double(j + 1) / N,
                             SampleOptions{}, &a);
            const double k = double(N) * N;
            const double c[3] = {a.integral.r * k, a.integral.g * k, a.integral.b * k};
            const double alpha = a.integral.a * k;
            for (int ch = 0; ch < 3; ++ch)
                out[(std::size_t(j) * N + i) * 3 + ch] = to8(srgb_encode(c[ch] + (1 - alpha)));
        }
    return out;
}

/// librsvg's render (straight-alpha sRGB RGBA8), composed over white in linear light.
bool render_rsvg(const std::string& svg, const std::string& png, std::vector<int>* out) {
    const std::string cmd = "rsvg-convert -w " + std::to_string(N) + " -h " + std::to_string(N) +
                            " -o '" + png + "' '" + svg + "' 2>/dev/null";
    if (std::system(cmd.c_str()) != 0) return false;
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(png, &config);
    if (!in) return false;
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width != N || spec.height != N) return false;
    const int nc = spec.nchannels;
    std::vector<float> px(std::size_t(N) * N * std::size_t(nc));
    if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, px.data())) return false;
    out->assign(std::size_t(N) * N * 3, 0);
    for (std::size_t p = 0; p < std::size_t(N) * N; ++p) {
        const double a = nc == 4 ? px[p * 4 + 3] : 1.0;
        for (int ch = 0; ch < 3; ++ch) {
            const double lin = srgb_decode(px[p * std::size_t(nc) + std::size_t(ch)]);
            (*out)[p * 3 + std::size_t(ch)] = to8(srgb_encode(lin * a + (1 - a)));
        }
    }
    return true;
}

/// With AREAL_RSVG_DUMP=DIR set, both renders are written there (NAME.areal.png, NAME.rsvg.png)
/// to look at a failure.
void dump(const std::string& name, const std::vector<int>& rgb, const char* which) {
    const char* dir = std::getenv("AREAL_RSVG_DUMP");
    if (!dir) return;
    std::vector<unsigned char> px(rgb.begin(), rgb.end());
    auto out = OIIO::ImageOutput::create("png");
    const std::string path = std::string(dir) + "/" + name + "." + which + ".png";
    if (out && out->open(path, OIIO::ImageSpec(N, N, 3, OIIO::TypeDesc::UINT8)))
        out->write_image(OIIO::TypeDesc::UINT8, px.data());
}

std::vector<std::string> svg_files() {
    std::vector<std::string> files;
    for (const char* dir : {AREAL_SOURCE_DIR "/samples", AREAL_SOURCE_DIR "/tests/data/svg"}) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(dir, ec))
            if (e.path().extension() == ".svg") files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(VectorRsvg, EverySvgMatchesLibrsvgOutsideEdgePixels) {
    if (std::system("rsvg-convert --version >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "rsvg-convert (librsvg2-bin) is not installed";
    const fs::path tmp = fs::temp_directory_path() / ("areal_rsvg_" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    int compared = 0;
    for (const std::string& svg : svg_files()) {
        const std::string name = fs::path(svg).filename().string();
        SCOPED_TRACE(name);
        packer::VectorPackOptions opt;
        // 2x the render's pixels: deeper levels would change nothing here (leaves are exact at
        // any level); the flattening tolerance is 2^-10 / 64 of the texture, 0.008 pixels.
        opt.max_level = 10;
        packer::VectorPackSummary sum;
        std::vector<std::uint8_t> bytes;
        try {
            bytes = packer::pack_vector_to_memory(svg, opt, &sum);
        } catch (const std::exception& e) {
            ADD_FAILURE() << "pack failed: " << e.what();
            continue;
        }
        std::vector<std::uint64_t> words((bytes.size() + 7) / 8);
        std::memcpy(words.data(), bytes.data(), bytes.size());
        Error err;
        auto tex = Texture::open_memory(words.data(), bytes.size(), &err);
        ASSERT_TRUE(tex) << err.message;
        std::vector<int> ours = render_areal(*tex), theirs;
        const std::string png = (tmp / (name + ".png")).string();
        ASSERT_TRUE(render_rsvg(svg, png, &theirs)) << "rsvg-convert failed on " << svg;
        dump(name, ours, "areal");
        dump(name, theirs, "rsvg");
        double sum_abs = 0;
        int worst_flat = 0, edge_pixels = 0;
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) {
                const std::size_t p = (std::size_t(j) * N + i) * 3;
                bool edge = false;
                for (int dj = -1; dj <= 1 && !edge; ++dj)
                    for (int di = -1; di <= 1 && !edge; ++di) {
                        const int ii = std::clamp(i + di, 0, N - 1),
                                  jj = std::clamp(j + dj, 0, N - 1);
                        const std::size_t q = (std::size_t(jj) * N + ii) * 3;
                        for (int ch = 0; ch < 3; ++ch)
                            if (ours[q + std::size_t(ch)] != ours[p + std::size_t(ch)]) edge = true;
                    }
                edge_pixels += edge;
                for (int ch = 0; ch < 3; ++ch) {
                    const int d = std::abs(ours[p + std::size_t(ch)] - theirs[p + std::size_t(ch)]);
                    sum_abs += d;
                    if (!edge) worst_flat = std::max(worst_flat, d);
                }
            }
        const double mean_abs = sum_abs / (3.0 * N * N);
        RecordProperty(name + "_mean_abs", std::to_string(mean_abs));
        RecordProperty(name + "_worst_flat", worst_flat);
        std::printf(
            "%-22s mean |d| %.3f levels, worst non-edge %d, edge pixels %.1f%%, %u nodes, "
            "%llu segments, %llu bytes\n",
            name.c_str(), mean_abs, worst_flat, 100.0 * edge_pixels / (N * N), sum.node_count,
            (unsigned long long)sum.segments, (unsigned long long)sum.packed_bytes);
        if (name != "vector_fine_lines.svg") {
            EXPECT_LE(mean_abs, 1.0);
        }
        EXPECT_LE(worst_flat, 2);
        ++compared;
    }
    fs::remove_all(tmp);
    EXPECT_GE(compared, 5);
}

}  // namespace
}  // namespace areal::vtest
