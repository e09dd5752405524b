#include "image_io.hpp"

#include <OpenImageIO/imageio.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace areal::view {

namespace {

namespace fs = std::filesystem;

bool is_float_format(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".exr" || ext == ".hdr" || ext == ".tif" || ext == ".tiff";
}

double srgb_decode(double e) {
    return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

}  // namespace

double srgb_encode(double v) {
    v = std::clamp(v, 0.0, 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
}

std::vector<std::uint8_t> to_srgb8(const Frame& f) {
    std::vector<std::uint8_t> out(f.rgb.size());
    for (std::size_t i = 0; i < f.rgb.size(); ++i)
        out[i] = std::uint8_t(std::lround(srgb_encode(double(f.rgb[i])) * 255.0));
    return out;
}

void write_frame(const Frame& frame, const std::string& path) {
    const bool linear = is_float_format(path);
    const std::string tmp =
        path + ".tmp-" + std::to_string(::getpid()) + fs::path(path).extension().string();
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw std::runtime_error(path + ": no image format for this extension");
    OIIO::ImageSpec spec(frame.width, frame.height, 3,
                         linear ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", linear ? "Linear" : "sRGB");
    spec.attribute("Software", "areal-view");
    bool ok = out->open(tmp, spec);
    if (ok) {
        if (linear) {
            ok = out->write_image(OIIO::TypeDesc::FLOAT, frame.rgb.data());
        } else {
            const std::vector<std::uint8_t> px = to_srgb8(frame);
            ok = out->write_image(OIIO::TypeDesc::UINT8, px.data());
        }
        ok = out->close() && ok;
    }
    std::error_code ec;
    if (!ok) {
        const std::string msg = out->geterror();
        fs::remove(tmp, ec);
        throw std::runtime_error(path + ": cannot write: " + msg);
    }
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw std::runtime_error(path + ": cannot rename into place: " + ec.message());
    }
}

Frame read_frame(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw std::runtime_error(path + ": cannot open: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    Frame f;
    f.width = spec.width;
    f.height = spec.height;
    const int nc = spec.nchannels;
    std::vector<float> px(std::size_t(f.width) * std::size_t(f.height) * std::size_t(nc));
    if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, px.data()))
        throw std::runtime_error(path + ": cannot read: " + in->geterror());
    const bool srgb = spec.format.basetype == OIIO::TypeDesc::UINT8;
    f.rgb.resize(std::size_t(f.width) * std::size_t(f.height) * 3);
    for (std::size_t p = 0; p < std::size_t(f.width) * std::size_t(f.height); ++p)
        for (std::size_t k = 0; k < 3; ++k) {
            const float v = px[p * std::size_t(nc) + std::min<std::size_t>(k, std::size_t(nc - 1))];
            f.rgb[3 * p + k] = srgb ? float(srgb_decode(v)) : v;
        }
    return f;
}

std::uint64_t image_texel_channels(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        (void)OIIO::geterror();  // clear it: not an error for the caller
        return 0;
    }
    const OIIO::ImageSpec& spec = in->spec();
    return std::uint64_t(std::max(0, spec.width)) * std::uint64_t(std::max(0, spec.height)) *
           std::uint64_t(std::max(0, spec.nchannels));
}

}  // namespace areal::view
