// `areal-pack render`: every output pixel is the runtime's exact integral over its square of
// the unit texture divided by the square's area -- an exact box-filtered resize.
#include <areal/packer/colour.hpp>
#include <areal/packer/pack.hpp>
#include <areal/packer/render.hpp>
#include "memory_budget.hpp"
#include "one_line.hpp"
#include "stderr_filter.hpp"

#include <areal/format/writer.hpp>

#include <areal/areal.hpp>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <new>
#include <regex>
#include <vector>

#include <sys/stat.h>

namespace areal::packer {

namespace fs = std::filesystem;

namespace {

struct RowError {
    int x = -1;
    std::string message;
};

}  // namespace

void parse_size(const std::string& text, RenderOptions* options) {
    static const std::regex PATTERN("^([0-9]{1,6})[xX]([0-9]{1,6})$");
    std::smatch m;
    const std::string bad = "bad --size '" + text + "': expected WxH with 1 <= W, H <= 65536";
    if (!std::regex_match(text, m, PATTERN)) throw PackError(bad);
    const long w = std::stol(m[1].str()), h = std::stol(m[2].str());
    if (w < 1 || h < 1 || w > 65536 || h > 65536) throw PackError(bad);
    if (std::uint64_t(w) * std::uint64_t(h) > (std::uint64_t(1) << 28))
        throw PackError("bad --size '" + text + "': more than 2^28 pixels");
    options->width = int(w);
    options->height = int(h);
}

void render_file(const std::string& input, const std::string& output,
                 const RenderOptions& options) {
    const int W = options.width, H = options.height;
    if (W < 1 || H < 1 || W > 65536 || H > 65536 ||
        std::uint64_t(W) * std::uint64_t(H) > (std::uint64_t(1) << 28))
        throw PackError("bad output size " + std::to_string(W) + "x" + std::to_string(H));
    const fs::path out(output);
    std::string ext = out.extension().string();
    for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    const bool png = ext == ".png";
    if (!png && ext != ".exr")
        throw PackError("cannot write '" + output + "': the output must be .png or .exr");
    std::string target, werr;
    if (!areal::format::resolve_output_path(output, &target, &werr)) throw PackError(werr);
    // stat, not open: a FIFO would block the runtime's open.
    struct stat st {};
    if (::stat(input.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
        throw PackError("cannot open '" + input + "': not a regular file");

    // The means (4 doubles a pixel) and the encoded pixels, known from the size alone.
    const std::uint64_t pixels = std::uint64_t(W) * std::uint64_t(H);
    const std::uint64_t encoded = pixels * 4 * (png ? 1 : (options.exr_float ? 4 : 2));
    const std::uint64_t needed = pixels * 4 * sizeof(double) + encoded + 2 * encoded +
                                 std::uint64_t(H) * sizeof(RowError) + (16u << 20);
    check_memory("rendering " + std::to_string(W) + "x" + std::to_string(H) + " pixels", needed,
                 options.max_memory_bytes, "--max-memory");

    areal::Error err;
    const std::shared_ptr<const areal::Texture> tex = areal::Texture::open(input, &err);
    if (!tex) {
        // The runtime's message usually names the file already; say it once.
        const std::string m = one_line(err.message);
        throw PackError(m.find(input) != std::string::npos ? m
                                                           : "cannot open '" + input + "': " + m);
    }
    const areal::TextureInfo& info = tex->info();
    // Alpha iff the source had one (wherever it stood among the source's channels); grey iff
    // the source had no colour channels besides it.
    const bool has_alpha = info.kind != areal::TextureKind::raster || info.source_alpha != 0;
    const bool grey = info.kind == areal::TextureKind::raster &&
                      (info.source_channels == 1 || (info.source_channels == 2 && has_alpha));
    const int C = grey ? (has_alpha ? 2 : 1) : (has_alpha ? 4 : 3);

    // Means, linear premultiplied RGBA, row 0 = v in [0, 1/H) (the top of the source).
    std::vector<double> mean;
    try {
        mean.resize(std::size_t(pixels) * 4);
    } catch (const std::bad_alloc&) {
        throw_out_of_memory(
            "the means of " + std::to_string(W) + "x" + std::to_string(H) + " pixels",
            pixels * 4 * sizeof(double), "--max-memory");
    }
    std::vector<RowError> errors(static_cast<std::size_t>(H));
    auto render_rows = [&] {
        tbb::parallel_for(tbb::blocked_range<int>(0, H), [&](const tbb::blocked_range<int>& r) {
            for (int y = r.begin(); y < r.end(); ++y) {
                // Pixel edges from one expression, so neighbours share them exactly.
                const double v0 = double(y) / H, v1 = double(y + 1) / H;
                for (int x = 0; x < W; ++x) {
                    const double u0 = double(x) / W, u1 = double(x + 1) / W;
                    areal::AreaIntegral a;
                    areal::Error e;
                    if (tex->integrate_rect(u0, v0, u1, v1, areal::SampleOptions{}, &a, &e) !=
                        areal::Status::ok) {
                        errors[std::size_t(y)] = {x, one_line(e.message)};
                        return;
                    }
                    const double area = (u1 - u0) * (v1 - v0);
                    double* p = &mean[(std::size_t(y) * std::size_t(W) + std::size_t(x)) * 4];
                    p[0] = a.integral.r / area;
                    p[1] = a.integral.g / area;
                    p[2] = a.integral.b / area;
                    p[3] = a.integral.a / area;
                }
            }
        });
    };
    if (options.threads > 0) {
        tbb::task_arena arena(options.threads);
        arena.execute(render_rows);
    } else {
        render_rows();
    }
    for (int y = 0; y < H; ++y)
        if (errors[std::size_t(y)].x >= 0)
            throw PackError("'" + input + "': integrating pixel (" +
                            std::to_string(errors[std::size_t(y)].x) + ", " + std::to_string(y) +
                            ") failed: " + errors[std::size_t(y)].message);

    OIIO::ImageSpec spec(W, H, C,
                         png ? OIIO::TypeDesc::UINT8
                             : (options.exr_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF));
    static const char* NAMES[4][4] = {{"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
    spec.channelnames.clear();
    for (int c = 0; c < C; ++c) spec.channelnames.push_back(NAMES[C - 1][c]);
    spec.alpha_channel = has_alpha ? C - 1 : -1;
    std::vector<float> fpix;
    std::vector<std::uint8_t> bpix;
    if (png) {
        // PNG stores straight alpha and sRGB-encoded colour: un-premultiply in linear light,
        // clamp, encode. We hand OIIO straight values and say so, so it does not divide again.
        spec.attribute("oiio:ColorSpace", "sRGB");
        spec.attribute("oiio:UnassociatedAlpha", 1);
        try {
            bpix.resize(std::size_t(W) * std::size_t(H) * std::size_t(C));
        } catch (const std::bad_alloc&) {
            throw_out_of_memory("the 8-bit pixels", pixels * std::uint64_t(C), "--max-memory");
        }
        auto to8 = [](double v) {
            return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
        };
        for (std::size_t i = 0; i < std::size_t(W) * std::size_t(H); ++i) {
            const double* p = &mean[i * 4];
            const double a = has_alpha ? std::clamp(p[3], 0.0, 1.0) : 1.0;
            const int colours = has_alpha ? C - 1 : C;
            // A pixel whose alpha encodes to 0 is transparent black: dividing by a mean
            // alpha that is only rounding noise (1e-17) would turn noise into colour.
            const bool transparent = to8(a) == 0;
            for (int c = 0; c < colours; ++c) {
                const double straight = transparent ? 0.0 : p[c] / a;
                bpix[i * std::size_t(C) + std::size_t(c)] =
                    to8(srgb_oetf(std::clamp(straight, 0.0, 1.0)));
            }
            if (has_alpha) bpix[i * std::size_t(C) + std::size_t(C - 1)] = to8(a);
        }
    } else {
        spec.attribute("oiio:ColorSpace", "Linear");
        spec.attribute("compression", "zip");
        try {
            fpix.resize(std::size_t(W) * std::size_t(H) * std::size_t(C));
        } catch (const std::bad_alloc&) {
            throw_out_of_memory("the float pixels", pixels * std::uint64_t(C) * 4, "--max-memory");
        }
        for (std::size_t i = 0; i < std::size_t(W) * std::size_t(H); ++i) {
            const double* p = &mean[i * 4];
            float* q = &fpix[i * std::size_t(C)];
            if (C == 1) q[0] = float(p[0]);
            else if (C == 2) q[0] = float(p[0]), q[1] = float(p[3]);
            else
                for (int c = 0; c < C; ++c) q[c] = float(p[c]);
        }
    }

    // Encoded in memory, then written by the format writer: OpenImageIO's PNG writer does
    // not report a short write (a full disk gave a truncated PNG and "rendered"), and the
    // writer checks every byte, the final size, and renames atomically.
    std::vector<unsigned char> encoded_bytes;
    {
        const StderrFilter filter;
        auto fail = [&](const std::string& what) {
            throw PackError("cannot encode '" + output + "': " + one_line(what));
        };
        OIIO::Filesystem::IOVecOutput memory(encoded_bytes);
        try {
            auto o = OIIO::ImageOutput::create(png ? "png" : "exr", &memory);
            if (!o) fail(OIIO::geterror());
            if (!o->supports("ioproxy")) fail("this OpenImageIO cannot encode to memory");
            if (!o->open(output, spec)) fail(o->geterror());
            const bool ok = png ? o->write_image(OIIO::TypeDesc::UINT8, bpix.data())
                                : o->write_image(OIIO::TypeDesc::FLOAT, fpix.data());
            if (!ok) {
                const std::string e = o->geterror();
                o->close();
                fail(e);
            }
            if (!o->close()) fail(o->geterror());
        } catch (const std::bad_alloc&) {
            throw_out_of_memory("the encoded image", encoded, "--max-memory");
        }
    }
    fpix = {};
    bpix = {};
    if (!areal::format::write_bytes_atomic(output, encoded_bytes.data(), encoded_bytes.size(),
                                           &werr, false))
        throw PackError("cannot write '" + output + "': " + one_line(werr));
}

}  // namespace areal::packer
