// The raster packer: image -> linear premultiplied fixed point -> exact summed-area table
// (SPEC.md 3.3) -> one root leaf (SPEC.md 3.2) -> atomic write.
//
// Memory: the table itself is the working buffer. Pass 1 streams the image in strips of
// rows and stores each texel's linear premultiplied value, as a double, in the table slot
// F[j+1][i+1][c] that will later hold its prefix sum; pass 2 chooses the fraction bits from
// the largest magnitude seen, quantises every slot in place and turns the table into prefix
// sums. Peak memory is the table plus one strip of source pixels.
//
// Determinism: every parallel step writes disjoint slots and its results do not depend on
// how the work is split (integer sums are associative; per-row reductions are combined in row
// order), so any thread count gives the same bytes.
#include <areal/packer/colour.hpp>
#include <areal/packer/metadata.hpp>
#include <areal/packer/pack.hpp>
#include "one_line.hpp"

#include <areal/format/layout.hpp>
#include <areal/format/meta.hpp>
#include <areal/format/writer.hpp>

#include <OpenImageIO/imageio.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <vector>

#ifndef AREAL_PACKER_VERSION
#define AREAL_PACKER_VERSION "0.0.0"
#endif

namespace areal::packer {

namespace fs = std::filesystem;
namespace fmt = areal::format;

PackError::PackError(const std::string& message) : std::runtime_error(message) {}

const char* version_string() noexcept { return AREAL_PACKER_VERSION; }

std::uint32_t version_code() noexcept {
    unsigned major = 0, minor = 0, patch = 0;
    std::sscanf(AREAL_PACKER_VERSION, "%u.%u.%u", &major, &minor, &patch);
    return (major << 16) | (minor << 8) | patch;
}

ColorSpace parse_color_space(const std::string& text) {
    std::string t = text;
    for (char& ch : t) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    if (t == "auto") return ColorSpace::automatic;
    if (t == "srgb") return ColorSpace::srgb;
    if (t == "linear") return ColorSpace::linear;
    throw PackError("unknown colour space '" + text + "' (expected auto, srgb or linear)");
}

const char* source_format_name(std::uint32_t code) noexcept {
    switch (code) {
        case 1: return "u8";
        case 2: return "u16";
        case 3: return "half";
        case 4: return "f32";
        case 5: return "u32";
        case 6: return "vector";
        default: return "unknown";
    }
}
const char* source_transfer_name(std::uint32_t code) noexcept {
    return code == 1 ? "sRGB" : code == 2 ? "linear" : "unknown";
}
const char* source_alpha_name(std::uint32_t code) noexcept {
    switch (code) {
        case 0: return "no alpha";
        case 1: return "straight alpha (premultiplied by the packer)";
        case 2: return "premultiplied alpha";
        default: return "unknown alpha";
    }
}

namespace {

/// How the source's channels map onto the stored channels, and how to decode them.
struct SourceLayout {
    int width = 0, height = 0, x0 = 0, y0 = 0;
    int file_channels = 0;
    int colour_channels = 0;  ///< 1 (Y) or 3 (RGB)
    int colour_index[3] = {0, 0, 0};
    int alpha_index = -1;      ///< file channel of alpha, -1 if none
    int stored = 0;            ///< colour_channels + (alpha ? 1 : 0)
    OIIO::TypeDesc read_type;  ///< what we ask OIIO for: UINT8, UINT16, FLOAT or DOUBLE
    fmt::SourceFormat format = fmt::SourceFormat::u8;
    bool srgb = true;
    fmt::SourceAlpha alpha = fmt::SourceAlpha::none;
    bool tiled = false;
};

std::string lower(std::string s) {
    for (char& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return s;
}

SourceLayout layout_of(const OIIO::ImageSpec& spec, const PackOptions& options,
                       const std::string& input) {
    SourceLayout l;
    l.width = spec.width;
    l.height = spec.height;
    l.x0 = spec.x;
    l.y0 = spec.y;
    l.file_channels = spec.nchannels;
    l.tiled = spec.tile_width > 0;
    if (spec.deep) throw PackError("'" + input + "': deep images are not supported");
    if (spec.depth > 1) throw PackError("'" + input + "': volume images are not supported");
    if (spec.nchannels < 1) throw PackError("'" + input + "': the image has no channels");

    // Channels: alpha where OIIO says it is (2- and 4-channel images without an alpha tag
    // are taken as Y+A / RGB+A, their conventional meaning); colour is the first one or
    // three of the others. Extra channels beyond RGBA are ignored.
    l.alpha_index = spec.alpha_channel;
    if (l.alpha_index >= spec.nchannels) l.alpha_index = -1;
    if (l.alpha_index < 0 && (spec.nchannels == 2 || spec.nchannels == 4))
        l.alpha_index = spec.nchannels - 1;
    std::vector<int> colour;
    for (int c = 0; c < spec.nchannels; ++c)
        if (c != l.alpha_index) colour.push_back(c);
    l.colour_channels = colour.size() >= 3 ? 3 : 1;
    for (int k = 0; k < l.colour_channels; ++k) l.colour_index[k] = colour[std::size_t(k)];
    l.stored = l.colour_channels + (l.alpha_index >= 0 ? 1 : 0);

    // Sample type: integer types are read natively and normalised here in double (exact
    // v / (2^n - 1)); half is read as float (exact); everything else as double.
    bool is_float = false;
    switch (spec.format.basetype) {
        case OIIO::TypeDesc::UINT8:
            l.read_type = OIIO::TypeDesc::UINT8;
            l.format = fmt::SourceFormat::u8;
            break;
        case OIIO::TypeDesc::INT8:
            l.read_type = OIIO::TypeDesc::DOUBLE;
            l.format = fmt::SourceFormat::u8;
            break;
        case OIIO::TypeDesc::UINT16:
            l.read_type = OIIO::TypeDesc::UINT16;
            l.format = fmt::SourceFormat::u16;
            break;
        case OIIO::TypeDesc::INT16:
            l.read_type = OIIO::TypeDesc::DOUBLE;
            l.format = fmt::SourceFormat::u16;
            break;
        case OIIO::TypeDesc::UINT32:
        case OIIO::TypeDesc::INT32:
            l.read_type = OIIO::TypeDesc::DOUBLE;
            l.format = fmt::SourceFormat::u32;
            break;
        case OIIO::TypeDesc::HALF:
            l.read_type = OIIO::TypeDesc::FLOAT;
            l.format = fmt::SourceFormat::half;
            is_float = true;
            break;
        case OIIO::TypeDesc::FLOAT:
            l.read_type = OIIO::TypeDesc::FLOAT;
            l.format = fmt::SourceFormat::f32;
            is_float = true;
            break;
        case OIIO::TypeDesc::DOUBLE:
            l.read_type = OIIO::TypeDesc::DOUBLE;
            l.format = fmt::SourceFormat::f32;  // the format has no f64 code; closest
            is_float = true;
            break;
        default:
            throw PackError("'" + input + "': unsupported sample type " +
                            std::string(spec.format.c_str()));
    }

    // Transfer (SPEC.md 1.2): an explicit option wins; else OIIO's colour-space tag; else
    // integer samples are sRGB-encoded and float samples linear.
    switch (options.color_space) {
        case ColorSpace::srgb: l.srgb = true; break;
        case ColorSpace::linear: l.srgb = false; break;
        case ColorSpace::automatic: {
            const std::string cs = lower(spec.get_string_attribute("oiio:ColorSpace"));
            if (cs.find("linear") != std::string::npos || cs.rfind("lin_", 0) == 0 || cs == "raw")
                l.srgb = false;
            else if (cs.find("srgb") != std::string::npos) l.srgb = true;
            else l.srgb = !is_float;
            break;
        }
    }

    // Alpha: the file was opened with the oiio:UnassociatedAlpha hint, so formats that store
    // straight alpha (PNG, TIFF with unassociated extra samples, TGA) hand it over raw and
    // say so with the same attribute; everything else with alpha (OpenEXR, associated TIFF)
    // is already premultiplied.
    if (l.alpha_index < 0) l.alpha = fmt::SourceAlpha::none;
    else if (spec.get_int_attribute("oiio:UnassociatedAlpha", 0) == 1)
        l.alpha = fmt::SourceAlpha::straight;
    else l.alpha = fmt::SourceAlpha::premultiplied;
    return l;
}

/// Decodes raw samples of type T to normalised doubles (integers: v / max) and, for sRGB
/// integer sources, to linear light through a table built from the exact curve.
template <class T>
struct Decoder {
    std::vector<double> norm, lin;  // tables for 8/16-bit; empty for float/double
    bool srgb = true;
    explicit Decoder(bool is_srgb) : srgb(is_srgb) {
        if constexpr (std::is_integral_v<T>) {
            const std::size_t n = std::size_t(std::numeric_limits<T>::max()) + 1;
            const double max = double(std::numeric_limits<T>::max());
            norm.resize(n);
            lin.resize(n);
            for (std::size_t v = 0; v < n; ++v) {
                norm[v] = double(v) / max;
                lin[v] = srgb ? srgb_eotf(norm[v]) : norm[v];
            }
        }
    }
    double normalised(T v) const {
        if constexpr (std::is_integral_v<T>) return norm[v];
        else return double(v);
    }
    double linear(T v) const {
        if constexpr (std::is_integral_v<T>) return lin[v];
        else return srgb ? srgb_eotf(double(v)) : double(v);
    }
};

/// Per-row results of pass 1, combined in row order afterwards.
struct RowStats {
    double max_abs = 0;
    int first_bad = -1;  ///< column of the first non-finite sample, -1 if none
    int bad_channel = 0;
    bool uniform = true;  ///< every texel equals texel (0, 0)
};

void store_double(std::int64_t* slot, double v) { std::memcpy(slot, &v, sizeof v); }
double load_double(const std::int64_t* slot) {
    double v;
    std::memcpy(&v, slot, sizeof v);
    return v;
}

/// Pass 1 for one row: raw samples -> linear premultiplied doubles in table row j+1.
template <class T>
void convert_row(const SourceLayout& l, int width, const Decoder<T>& dec, const T* raw, int j,
                 std::int64_t* table, const double* reference, RowStats* stats) {
    // `width` is the row's texel count: l.width, or 1 for the reference texel (a copy of the
    // layout with width 1 trips GCC 12's -Wmaybe-uninitialized at -O3).
    const int C = l.stored;
    const std::size_t row = std::size_t(width + 1) * std::size_t(C);
    std::int64_t* out = table + std::size_t(j + 1) * row + std::size_t(C);
    const bool has_alpha = l.alpha_index >= 0;
    for (int i = 0; i < width; ++i) {
        const T* px = raw + std::size_t(i) * std::size_t(l.file_channels);
        double v[4];
        const double a = has_alpha ? dec.normalised(px[l.alpha_index]) : 1.0;
        for (int k = 0; k < l.colour_channels; ++k) {
            const T s = px[l.colour_index[k]];
            double c;
            if (l.alpha == fmt::SourceAlpha::premultiplied && l.srgb) {
                // Premultiplied sRGB-encoded samples (associated TIFF): the encoding applies
                // to the straight colour, so divide, decode, and multiply again. Colour above
                // alpha is not valid premultiplied data; the straight value is clamped to 1,
                // where the curve ends, rather than extrapolated.
                const double e = dec.normalised(s);
                c = a > 0 ? srgb_eotf(std::min(1.0, e / a)) * a : srgb_eotf(e);
            } else {
                c = dec.linear(s);  // eotf(c) (sRGB) or c (linear)
                // Straight alpha is premultiplied after linearising (SPEC.md 1.2).
                if (l.alpha == fmt::SourceAlpha::straight) c *= a;
            }
            v[k] = c;
        }
        if (has_alpha) v[l.colour_channels] = a;
        for (int c = 0; c < C; ++c) {
            if (!std::isfinite(v[c])) {
                if (stats->first_bad < 0) {
                    stats->first_bad = i;
                    stats->bad_channel = c;
                }
                v[c] = 0;
            }
            stats->max_abs = std::max(stats->max_abs, std::fabs(v[c]));
            if (reference && v[c] != reference[c]) stats->uniform = false;
            store_double(out + std::size_t(i) * std::size_t(C) + std::size_t(c), v[c]);
        }
    }
}

/// Largest s in [0, 40] with W*H*round(max_abs * 2^s) < 2^62, which bounds every |F|
/// (SPEC.md 3.3: |F| <= sum |q| <= W*H*max|q|). For values in [0,1) this is the spec's
/// 62 - ceil(log2(W*H)); an exact 1.0 in an image of 2^k texels costs one bit, since there
/// the bound would be met with equality. -1 if even s = 0 overflows.
int choose_fraction_bits(std::uint64_t texels, double max_abs) {
    const std::uint64_t limit = ((std::uint64_t(1) << 62) - 1) / texels;  // max allowed q
    for (int s = fmt::MAX_FRACTION_BITS; s >= 0; --s) {
        const double scaled = std::ldexp(max_abs, s);
        if (scaled >= std::ldexp(1.0, 62)) continue;
        const auto q = std::uint64_t(std::llround(scaled));
        if (q <= limit) return s;
    }
    return -1;
}

std::uint32_t ceil_log2(std::uint32_t v) {
    std::uint32_t d = 0;
    while ((std::uint64_t(1) << d) < v) ++d;
    return d;
}

struct Built {
    fmt::InfoRecord info{};
    std::string name, generator;
    fmt::Node root{};
    std::vector<std::int64_t> rsat;  // RasterSatRecord (8 words) + table; empty if uniform
    PackSummary summary;
};

template <class T>
void read_and_convert(OIIO::ImageInput& in, const SourceLayout& l, const std::string& input,
                      std::int64_t* table, std::vector<RowStats>& stats) {
    const Decoder<T> dec(l.srgb);
    const std::size_t row_samples = std::size_t(l.width) * std::size_t(l.file_channels);
    // Strips of about 16 MiB of source samples (at least one row).
    const int strip =
        l.tiled
            ? l.height
            : int(std::max<std::size_t>(1, (std::size_t(16) << 20) / (row_samples * sizeof(T))));
    std::vector<T> raw;
    double reference[4] = {0, 0, 0, 0};
    bool have_reference = false;
    for (int y = 0; y < l.height; y += strip) {
        const int rows = std::min(strip, l.height - y);
        raw.resize(std::size_t(rows) * row_samples);
        const OIIO::TypeDesc type = l.read_type;
        const bool ok = l.tiled ? in.read_image(0, 0, 0, l.file_channels, type, raw.data())
                                : in.read_scanlines(0, 0, l.y0 + y, l.y0 + y + rows, 0, 0,
                                                    l.file_channels, type, raw.data());
        if (!ok) {
            throw PackError("cannot read image '" + input + "' (rows " + std::to_string(y) + ".." +
                            std::to_string(y + rows - 1) + "): " + one_line(in.geterror()));
        }
        if (!have_reference) {
            // Texel (0, 0) decides uniformity; convert it alone first.
            RowStats s0;
            // A 1x1 table: row 1 starts at slot 2C, texel (0, 0) at slot 3C.
            const std::size_t C = std::size_t(l.stored);
            std::vector<std::int64_t> tmp(4 * C, 0);
            convert_row<T>(l, 1, dec, raw.data(), 0, tmp.data(), nullptr, &s0);
            for (std::size_t c = 0; c < C; ++c) reference[c] = load_double(tmp.data() + 3 * C + c);
            have_reference = true;
        }
        tbb::parallel_for(tbb::blocked_range<int>(0, rows), [&](const tbb::blocked_range<int>& r) {
            for (int k = r.begin(); k < r.end(); ++k)
                convert_row<T>(l, l.width, dec, raw.data() + std::size_t(k) * row_samples, y + k,
                               table, reference, &stats[std::size_t(y + k)]);
        });
    }
}

Built build(const std::string& input, const PackOptions& options) {
    std::error_code ec;
    if (!fs::exists(input, ec)) throw PackError("input '" + input + "' does not exist");
    if (fs::is_directory(input, ec)) throw PackError("input '" + input + "' is a directory");

    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // raw straight values (see layout_of)
    auto in = OIIO::ImageInput::open(input, &config);
    if (!in) throw PackError("cannot read image '" + input + "': " + one_line(OIIO::geterror()));
    const OIIO::ImageSpec spec = in->spec();
    const SourceLayout l = layout_of(spec, options, input);

    // Refuse absurd sizes before allocating anything.
    if (l.width < 1 || l.height < 1 || std::uint32_t(l.width) > fmt::MAX_RASTER_SIDE ||
        std::uint32_t(l.height) > fmt::MAX_RASTER_SIDE)
        throw PackError("'" + input + "': image is " + std::to_string(l.width) + "x" +
                        std::to_string(l.height) + "; the format allows 1..65536 per side");
    const std::uint64_t texels = std::uint64_t(l.width) * std::uint64_t(l.height);
    if (texels > options.max_texels)
        throw PackError("'" + input + "': image has " + std::to_string(texels) +
                        " texels, more than the limit of " + std::to_string(options.max_texels));
    const std::uint64_t rsat_bytes = fmt::raster_sat_section_size(
        std::uint64_t(l.width), std::uint64_t(l.height), std::uint64_t(l.stored));
    if (rsat_bytes > options.max_output_bytes)
        throw PackError("'" + input + "': the packed file would be " + std::to_string(rsat_bytes) +
                        " bytes, more than the limit of " +
                        std::to_string(options.max_output_bytes));

    const int C = l.stored;
    const std::size_t row = std::size_t(l.width + 1) * std::size_t(C);
    const std::size_t words = 8 + row * std::size_t(l.height + 1);  // record + table
    Built b;
    b.rsat.assign(words, 0);
    std::int64_t* table = b.rsat.data() + 8;
    std::vector<RowStats> stats(std::size_t(l.height));

    // Pass 1: decode into the table slots as doubles.
    switch (l.read_type.basetype) {
        case OIIO::TypeDesc::UINT8:
            read_and_convert<std::uint8_t>(*in, l, input, table, stats);
            break;
        case OIIO::TypeDesc::UINT16:
            read_and_convert<std::uint16_t>(*in, l, input, table, stats);
            break;
        case OIIO::TypeDesc::FLOAT: read_and_convert<float>(*in, l, input, table, stats); break;
        default: read_and_convert<double>(*in, l, input, table, stats); break;
    }
    in->close();

    double max_abs = 0;
    bool uniform = true;
    for (int j = 0; j < l.height; ++j) {
        const RowStats& s = stats[std::size_t(j)];
        if (s.first_bad >= 0)
            throw PackError("'" + input + "': texel (" + std::to_string(s.first_bad) + ", " +
                            std::to_string(j) + ") channel " + std::to_string(s.bad_channel) +
                            " is not finite");
        max_abs = std::max(max_abs, s.max_abs);
        uniform = uniform && s.uniform;
    }

    // Root mean as RGBA from the stored channels (SPEC.md 3.3: Y, YA, RGB, RGBA).
    auto to_rgba = [C](const double* v, double* rgba) {
        if (C == 1) rgba[0] = rgba[1] = rgba[2] = v[0], rgba[3] = 1;
        else if (C == 2) rgba[0] = rgba[1] = rgba[2] = v[0], rgba[3] = v[1];
        else if (C == 3) rgba[0] = v[0], rgba[1] = v[1], rgba[2] = v[2], rgba[3] = 1;
        else
            for (int c = 0; c < 4; ++c) rgba[c] = v[c];
    };
    double mean[4];
    PackSummary& sum = b.summary;
    if (uniform) {
        // SPEC.md 3.2: every texel the same colour -> one uniform leaf, no RSAT. Its mean is
        // the texel's colour, exactly as decoded (no quantisation).
        double v[4];
        for (int c = 0; c < C; ++c)
            v[c] = load_double(table + row + std::size_t(C) + std::size_t(c));
        to_rgba(v, mean);
        b.rsat.clear();
        b.rsat.shrink_to_fit();
        b.root.payload = 0;
        sum.fraction_bits = -1;
    } else {
        const int s = choose_fraction_bits(texels, max_abs);
        if (s < 0)
            throw PackError("'" + input + "': values up to " + std::to_string(max_abs) +
                            " are too large for the 64-bit summed-area table");
        const double scale = std::ldexp(1.0, s);
        // Pass 2a, parallel over rows: quantise (q = round(v * 2^s), SPEC.md 3.3) and turn
        // each row into its running sum along x.
        tbb::parallel_for(tbb::blocked_range<int>(1, l.height + 1),
                          [&](const tbb::blocked_range<int>& r) {
                              for (int j = r.begin(); j < r.end(); ++j) {
                                  std::int64_t* p = table + std::size_t(j) * row;
                                  std::int64_t run[4] = {0, 0, 0, 0};
                                  for (int i = 1; i <= l.width; ++i)
                                      for (int c = 0; c < C; ++c) {
                                          std::int64_t& slot =
                                              p[std::size_t(i) * std::size_t(C) + std::size_t(c)];
                                          run[c] += std::llround(load_double(&slot) * scale);
                                          slot = run[c];
                                      }
                              }
                          });
        // Pass 2b, parallel over column blocks: accumulate down y. F[j][x] += F[j-1][x].
        const std::size_t BLOCK = 512;
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, (row + BLOCK - 1) / BLOCK),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t blk = r.begin(); blk < r.end(); ++blk) {
                                  const std::size_t x0 = blk * BLOCK;
                                  const std::size_t x1 = std::min(row, x0 + BLOCK);
                                  for (int j = 2; j <= l.height; ++j) {
                                      std::int64_t* cur = table + std::size_t(j) * row;
                                      const std::int64_t* prev = cur - row;
                                      for (std::size_t x = x0; x < x1; ++x) cur[x] += prev[x];
                                  }
                              }
                          });
        double v[4];
        const std::int64_t* total =
            table + std::size_t(l.height) * row + std::size_t(l.width) * std::size_t(C);
        for (int c = 0; c < C; ++c) v[c] = double(total[c]) / scale / double(texels);
        to_rgba(v, mean);
        fmt::RasterSatRecord rec{};
        rec.width = std::uint32_t(l.width);
        rec.height = std::uint32_t(l.height);
        rec.channels = std::uint32_t(C);
        rec.fraction_bits = s;
        std::memcpy(b.rsat.data(), &rec, sizeof rec);
        b.root.payload = fmt::make_payload(fmt::PayloadKind::raster, 0);
        sum.fraction_bits = s;
    }
    for (int c = 0; c < 4; ++c) b.root.mean[c] = float(mean[c]);
    b.root.first_child = 0;

    b.name = fs::path(input).filename().string();
    if (b.name.size() > fmt::MAX_NAME_LENGTH) b.name.resize(fmt::MAX_NAME_LENGTH);
    b.generator = std::string("areal-pack ") + version_string();
    fmt::InfoRecord& ir = b.info;
    ir.kind = std::uint32_t(fmt::TextureKind::raster);
    ir.tree_depth = ceil_log2(std::uint32_t(std::max(l.width, l.height)));
    ir.node_count = 1;
    ir.leaf_count = 1;
    ir.source_width = std::uint32_t(l.width);
    ir.source_height = std::uint32_t(l.height);
    ir.source_channels = std::uint32_t(std::min(l.file_channels, 4));
    ir.source_format = std::uint32_t(l.format);
    ir.source_transfer =
        std::uint32_t(l.srgb ? fmt::SourceTransfer::srgb : fmt::SourceTransfer::linear);
    ir.source_alpha = std::uint32_t(l.alpha);
    ir.source_bytes = texels * std::uint64_t(l.file_channels) * spec.format.size();
    ir.source_extent[0] = double(l.width);
    ir.source_extent[1] = double(l.height);
    ir.packer_version = version_code();
    ir.name_length = std::uint32_t(b.name.size());
    ir.generator_length = std::uint32_t(b.generator.size());

    sum.source_name = b.name;
    sum.width = ir.source_width;
    sum.height = ir.source_height;
    sum.source_channels = ir.source_channels;
    sum.stored_channels = std::uint32_t(C);
    sum.source_format = ir.source_format;
    sum.source_transfer = ir.source_transfer;
    sum.source_alpha = ir.source_alpha;
    sum.tree_depth = ir.tree_depth;
    sum.node_count = 1;
    sum.leaf_count = 1;
    sum.uniform = uniform;
    for (int c = 0; c < 4; ++c) sum.mean[c] = mean[c];
    sum.source_bytes = ir.source_bytes;
    return b;
}

}  // namespace

PackSummary pack_file(const std::string& input, const std::string& output,
                      const PackOptions& options) {
    // Check the output location first, so a bad path fails before minutes of work.
    std::error_code ec;
    const fs::path out(output);
    if (output.empty()) throw PackError("no output path given");
    const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec))
        throw PackError("cannot write '" + output + "': directory '" + parent.string() +
                        "' does not exist");
    if (fs::is_directory(out, ec))
        throw PackError("cannot write '" + output + "': it is a directory");
    if (fs::exists(out, ec) && fs::equivalent(out, fs::path(input), ec))
        throw PackError("output '" + output + "' is the input file");

    Built b;
    if (options.threads > 0) {
        tbb::task_arena arena(options.threads);
        arena.execute([&] { b = build(input, options); });
    } else {
        b = build(input, options);
    }

    std::vector<std::uint8_t> info(sizeof(fmt::InfoRecord) + b.name.size() + b.generator.size());
    std::memcpy(info.data(), &b.info, sizeof b.info);
    std::memcpy(info.data() + sizeof b.info, b.name.data(), b.name.size());
    std::memcpy(info.data() + sizeof b.info + b.name.size(), b.generator.data(),
                b.generator.size());
    std::vector<std::uint8_t> tree(sizeof(fmt::TreeRecord) + sizeof(fmt::Node), 0);
    fmt::TreeRecord tr{};
    tr.node_count = 1;
    std::memcpy(tree.data(), &tr, sizeof tr);
    std::memcpy(tree.data() + sizeof tr, &b.root, sizeof b.root);

    std::vector<fmt::SectionSpan> sections{{fmt::TAG_INFO, info.data(), info.size()},
                                           {fmt::TAG_TREE, tree.data(), tree.size()}};
    if (!b.rsat.empty())
        sections.push_back({fmt::TAG_RSAT, b.rsat.data(), b.rsat.size() * sizeof(std::int64_t)});
    const std::vector<std::uint8_t> meta = encode_metadata(options);  // SPEC.md 3.4
    if (!meta.empty()) sections.push_back({fmt::TAG_META, meta.data(), meta.size()});
    b.summary.packed_bytes = fmt::assembled_size(sections);
    if (b.summary.packed_bytes > options.max_output_bytes)
        throw PackError("'" + input + "': the packed file would be " +
                        std::to_string(b.summary.packed_bytes) + " bytes, more than the limit of " +
                        std::to_string(options.max_output_bytes));
    std::string error;
    if (!fmt::write_file_atomic(output, sections, &error, options.sync))
        throw PackError("cannot write '" + output + "': " + error);
    return b.summary;
}

std::string format_summary(const PackSummary& s, const std::string& output) {
    std::ostringstream o;
    o << "packed " << s.source_name << " (" << s.width << "x" << s.height << ", "
      << s.source_channels << " channel" << (s.source_channels == 1 ? "" : "s") << " "
      << source_format_name(s.source_format) << " " << source_transfer_name(s.source_transfer)
      << ", " << source_alpha_name(s.source_alpha) << ") -> " << output << ": depth "
      << s.tree_depth << ", " << s.node_count << " node" << (s.node_count == 1 ? "" : "s")
      << (s.uniform ? " (uniform)" : "");
    if (!s.uniform) o << ", fraction bits " << s.fraction_bits;
    char ratio[32];
    std::snprintf(ratio, sizeof ratio, "%.2f",
                  s.source_bytes ? double(s.packed_bytes) / double(s.source_bytes) : 0.0);
    o << ", " << s.packed_bytes << " bytes packed vs " << s.source_bytes << " bytes source ("
      << ratio << "x)";
    return o.str();
}

}  // namespace areal::packer
