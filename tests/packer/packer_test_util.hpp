// Helpers for the packer tests: temporary directories, test images written through
// OpenImageIO, packed files read back through the format reader, and an independent
// reference for the colour pipeline (SPEC.md 1.2), written here from the standard's formula
// rather than taken from the packer.
#pragma once

#include <areal/areal.hpp>
#include <areal/format/layout.hpp>
#include <areal/format/rblk_layout.hpp>
#include <areal/format/reader.hpp>
#include <areal/packer/pack.hpp>

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

namespace areal::packer::test {

namespace fs = std::filesystem;

struct TempDir {
    fs::path path;
    TempDir() {
        std::string tmpl = (fs::temp_directory_path() / "areal-packer-XXXXXX").string();
        const char* p = ::mkdtemp(tmpl.data());
        if (!p) throw std::runtime_error("mkdtemp failed");
        path = p;
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::string operator/(const std::string& name) const { return (path / name).string(); }
    std::vector<std::string> entries() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(path))
            out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

inline std::vector<std::uint8_t> slurp(const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(f),
                                     std::istreambuf_iterator<char>());
}

/// A source image as the test wrote it: raw samples as doubles in the file's own scale
/// (integers as integer codes, floats as values), interleaved, row 0 at the top.
struct RawImage {
    int width = 0, height = 0, channels = 0;
    OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
    std::vector<double> samples;
    double& at(int i, int j, int c) {
        return samples[(std::size_t(j) * std::size_t(width) + std::size_t(i)) *
                           std::size_t(channels) +
                       std::size_t(c)];
    }
    double at(int i, int j, int c) const {
        return samples[(std::size_t(j) * std::size_t(width) + std::size_t(i)) *
                           std::size_t(channels) +
                       std::size_t(c)];
    }
    /// Normalised value: integer codes / (2^n - 1).
    double norm(int i, int j, int c) const {
        const double v = at(i, j, c);
        if (type == OIIO::TypeDesc::UINT8) return v / 255.0;
        if (type == OIIO::TypeDesc::UINT16) return v / 65535.0;
        return v;
    }
};

/// Random codes / values: integers over their whole range, floats in [lo, hi] (rounded to
/// half precision when the file is half, so the file holds exactly these values).
inline RawImage random_raw(int w, int h, int c, OIIO::TypeDesc type, std::uint32_t seed,
                           double lo = 0.0, double hi = 1.0) {
    RawImage img;
    img.width = w;
    img.height = h;
    img.channels = c;
    img.type = type;
    img.samples.resize(std::size_t(w) * std::size_t(h) * std::size_t(c));
    std::mt19937 rng(seed);
    for (double& s : img.samples) {
        if (type == OIIO::TypeDesc::UINT8) s = double(rng() % 256);
        else if (type == OIIO::TypeDesc::UINT16) s = double(rng() % 65536);
        else {
            const double u = double(rng()) / 4294967295.0;
            s = lo + (hi - lo) * u;
            if (type == OIIO::TypeDesc::HALF) s = double(float(Imath::half(float(s))));
            else s = double(float(s));
        }
    }
    return img;
}

/// Writes `img` with OIIO. `straight`: mark the alpha as unassociated (PNG always is; for
/// TIFF this writes unassociated extra samples); without it OIIO's writers treat the data as
/// associated. Throws on failure (test setup).
inline void write_image(const std::string& path, const RawImage& img, bool straight = true,
                        const std::string& colorspace = "", int tile = 0) {
    OIIO::ImageSpec spec(img.width, img.height, img.channels, img.type);
    if (tile > 0) spec.tile_width = spec.tile_height = tile;
    if (img.channels == 2 || img.channels == 4) spec.alpha_channel = img.channels - 1;
    if (img.channels == 2) spec.channelnames = {"Y", "A"};
    if (img.channels == 1) spec.channelnames = {"Y"};
    if (straight) spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!colorspace.empty()) spec.attribute("oiio:ColorSpace", colorspace);
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw std::runtime_error("cannot create " + path + ": " + OIIO::geterror());
    if (!out->open(path, spec))
        throw std::runtime_error("cannot open " + path + ": " + out->geterror());
    bool ok;
    if (img.type == OIIO::TypeDesc::UINT8) {
        std::vector<std::uint8_t> d(img.samples.size());
        for (std::size_t k = 0; k < d.size(); ++k) d[k] = std::uint8_t(img.samples[k]);
        ok = out->write_image(OIIO::TypeDesc::UINT8, d.data());
    } else if (img.type == OIIO::TypeDesc::UINT16) {
        std::vector<std::uint16_t> d(img.samples.size());
        for (std::size_t k = 0; k < d.size(); ++k) d[k] = std::uint16_t(img.samples[k]);
        ok = out->write_image(OIIO::TypeDesc::UINT16, d.data());
    } else {
        std::vector<float> d(img.samples.size());
        for (std::size_t k = 0; k < d.size(); ++k) d[k] = float(img.samples[k]);
        ok = out->write_image(OIIO::TypeDesc::FLOAT, d.data());
    }
    if (!ok || !out->close())
        throw std::runtime_error("cannot write " + path + ": " + out->geterror());
}

/// Reads an image back as it is stored (straight alpha kept), for lossy formats (JPEG)
/// whose decoded samples are the reference.
inline RawImage read_back(const std::string& path, OIIO::TypeDesc type) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) throw std::runtime_error("cannot read back " + path);
    RawImage img;
    img.width = in->spec().width;
    img.height = in->spec().height;
    img.channels = in->spec().nchannels;
    img.type = type;
    std::vector<float> f(std::size_t(img.width) * std::size_t(img.height) *
                         std::size_t(img.channels));
    if (type == OIIO::TypeDesc::UINT8) {
        std::vector<std::uint8_t> d(f.size());
        in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::UINT8, d.data());
        img.samples.assign(d.begin(), d.end());
    } else {
        in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, f.data());
        img.samples.assign(f.begin(), f.end());
    }
    return img;
}

/// IEC 61966-2-1 sRGB decoding, written out independently of the packer's srgb_eotf.
inline double reference_eotf(double v) {
    if (v < 0) return -reference_eotf(-v);
    // Piecewise: linear toe of slope 1/12.92 up to 0.04045, then ((v + a) / (1 + a))^2.4.
    const double a = 0.055;
    return v > 0.04045 ? std::exp(2.4 * std::log((v + a) / (1.0 + a))) : v * (1.0 / 12.92);
}

enum class Alpha { none, straight, premultiplied };

/// The linear premultiplied value the format should store for stored channel `c` of texel
/// (i, j), given how the source is to be interpreted (SPEC.md 1.2).
inline double expected_value(const RawImage& img, int i, int j, int c, bool srgb, Alpha alpha) {
    const int C = img.channels;
    const bool has_alpha = alpha != Alpha::none;
    const int colours = has_alpha ? C - 1 : C;
    const double a = has_alpha ? img.norm(i, j, C - 1) : 1.0;
    if (has_alpha && c == colours) return a;  // alpha is never encoded
    const double e = img.norm(i, j, c);
    if (alpha == Alpha::premultiplied) {
        if (!srgb) return e;
        // Encoded premultiplied: decode the straight colour (clamped to the curve's end, 1,
        // when the file's colour exceeds its alpha) and premultiply again.
        return a > 0 ? reference_eotf(std::min(1.0, e / a)) * a : reference_eotf(e);
    }
    const double lin = srgb ? reference_eotf(e) : e;
    return alpha == Alpha::straight ? lin * a : lin;
}

/// Options asking for the exact 64-bit table (RSAT, SPEC.md 3.3): for tests about that table
/// itself (its fraction bits, its size) or that need its 2^-41 precision to tell a colour
/// mistake from quantisation.
inline PackOptions exact64(PackOptions o = {}) {
    o.payload = RasterPayloadChoice::exact64;
    return o;
}

/// A packed file read back through the validating reader (and, for the blocked payload,
/// through the runtime's public API: the test does not decode RBLK itself).
struct Packed {
    std::vector<std::uint64_t> words;
    std::size_t size = 0;
    areal::format::TextureView view;
    std::shared_ptr<const areal::Texture> texture;  ///< the same bytes through the runtime

    explicit Packed(const std::string& path) {
        const std::vector<std::uint8_t> b = slurp(path);
        size = b.size();
        words.resize((size + 7) / 8);
        if (size) std::memcpy(words.data(), b.data(), size);
        std::string error;
        if (!areal::format::read_texture(words.data(), size, {}, &view, &error))
            throw std::runtime_error("packed file invalid: " + error);
        areal::Error err;
        texture = areal::Texture::open_memory(words.data(), size, &err);
        if (!texture) throw std::runtime_error("runtime refused the file: " + err.message);
    }
    /// The RBLK record, or a zeroed one when the file has none.
    areal::format::RasterBlockedRecord blocked_record() const {
        areal::format::RasterBlockedRecord r{};
        if (view.raster_blocked) std::memcpy(&r, view.raster_blocked, sizeof r);
        return r;
    }
    /// True when the file has a raster table of either payload.
    bool has_table() const { return view.raster != nullptr || view.raster_blocked != nullptr; }
    int channels() const {
        return view.raster ? int(view.raster->channels) : int(blocked_record().channels);
    }
    /// Largest deviation of a stored texel from the exact decoded value, for a source whose
    /// largest magnitude is max_abs: RSAT 2^-(s+1) (SPEC.md 3.3, q = round(v 2^s)); RBLK's
    /// fixed grid 2^-17 (q = round(v 2^16)); RBLK's per-block grid max(2^-(S+1), M 2^-14)
    /// for half and M 2^-22 for float sources (SPEC.md 3.6, M <= max_abs bounds every block's
    /// largest magnitude). Plus 1e-15 for the double rounding of the reference and of the
    /// runtime's scaling.
    double per_texel_bound(double max_abs) const {
        if (view.raster) return std::ldexp(1.0, -(view.raster->fraction_bits + 1)) + 1e-15;
        const areal::format::RasterBlockedRecord r = blocked_record();
        if (r.grid == std::uint32_t(areal::format::RblkGrid::fixed16))
            return std::ldexp(1.0, -17) + 1e-15;
        const bool half =
            view.info->source_format == std::uint32_t(areal::format::SourceFormat::half);
        return std::max(std::ldexp(1.0, -(r.fraction_bits + 1)),
                        max_abs * std::ldexp(1.0, half ? -14 : -22)) +
               1e-15;
    }
    bool has_section(std::uint32_t tag) const {
        for (std::uint32_t i = 0; i < view.header->section_count; ++i) {
            areal::format::SectionEntry e;
            std::memcpy(&e, reinterpret_cast<const std::uint8_t*>(words.data()) + 64 + 32 * i,
                        sizeof e);
            if (e.tag == tag) return true;
        }
        return false;
    }
    int fraction_bits() const {
        return view.raster ? view.raster->fraction_bits : blocked_record().fraction_bits;
    }
    /// Sum over texels [x0, x1) x [y0, y1) of channel c, in value units: RSAT by exact integer
    /// table arithmetic, then one scaling; otherwise the runtime's integral of the rectangle
    /// (stored channel c of its RGBA expansion) times the texel count per unit area.
    double block_sum(int x0, int y0, int x1, int y1, int c) const {
        if (!view.raster) {
            const double W = double(view.info->source_width), H = double(view.info->source_height);
            areal::AreaIntegral a;
            areal::SampleOptions o;
            o.wrap_u = o.wrap_v = areal::Wrap::clamp;
            if (texture->integrate_rect(x0 / W, y0 / H, x1 / W, y1 / H, o, &a) != areal::Status::ok)
                throw std::runtime_error("integrate_rect failed");
            const int C = channels();
            const areal::Rgba& g = a.integral;
            // Stored channels Y, YA, RGB, RGBA: Y is r, A is a.
            const double v = c == 0 ? g.r : (C == 2 || c == 3) ? g.a : c == 1 ? g.g : g.b;
            return v * W * H;
        }
        const std::int64_t* F = view.raster_table;
        const std::size_t C = view.raster->channels, row = (view.raster->width + 1) * C;
        auto f = [&](int x, int y) {
            return F[std::size_t(y) * row + std::size_t(x) * C + std::size_t(c)];
        };
        const std::int64_t s = f(x1, y1) - f(x0, y1) - f(x1, y0) + f(x0, y0);
        return std::ldexp(double(s), -view.raster->fraction_bits);
    }
};

}  // namespace areal::packer::test
