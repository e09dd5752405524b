// Opening and decoding a raster source: OpenImageIO in, linear premultiplied doubles in the
// table's slots out (SPEC.md 1.2). Peak memory is the table plus one strip of source pixels
// (plus OpenImageIO's own buffer for formats it reads whole, PNG).
#include "raster_source.hpp"

#include "memory_budget.hpp"
#include "one_line.hpp"
#include "raster_blocked_build.hpp"
#include "raster_depth.hpp"

#include <areal/format/rblk_layout.hpp>
#include <areal/format/writer.hpp>
#include <areal/packer/colour.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <type_traits>

#include <sys/stat.h>

namespace areal::packer {

namespace fmt = areal::format;

namespace {

std::string lower(std::string s) {
    for (char& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return s;
}

/// stat, not open: opening a FIFO for reading blocks until a writer appears.
void check_regular_input(const std::string& input) {
    struct stat st {};
    if (::stat(input.c_str(), &st) != 0) {
        if (errno == ENOENT) throw PackError("input '" + input + "' does not exist");
        throw PackError("cannot read input '" + input + "': " + std::strerror(errno));
    }
    if (S_ISDIR(st.st_mode)) throw PackError("input '" + input + "' is a directory");
    if (!S_ISREG(st.st_mode))
        throw PackError("input '" + input + "' is " + fmt::file_type_name(st.st_mode) +
                        ", not a regular file");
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

/// One row: raw samples -> linear premultiplied doubles in table row j+1.
/// Where decoded texels go: doubles in the table's slots, or (q32 non-null, the blocked
/// payload's fixed grid) q = round(v 2^16) as int32, row after row without the table's zero
/// row and column.
struct Destination {
    std::int64_t* table = nullptr;
    std::int32_t* q32 = nullptr;
};

template <class T>
void convert_row(const SourceLayout& l, int width, const Decoder<T>& dec, const T* raw, int j,
                 Destination dst, const double* reference, RowStats* stats) {
    // `width` is the row's texel count: l.width, or 1 for the reference texel (a copy of the
    // layout with width 1 trips GCC 12's -Wmaybe-uninitialized at -O3).
    const int C = l.stored;
    const std::size_t row = std::size_t(width + 1) * std::size_t(C);
    std::int64_t* out = nullptr;
    std::int32_t* q = nullptr;
    if (dst.q32) {
        q = dst.q32 + std::size_t(j) * std::size_t(width) * std::size_t(C);
    } else {
        out = dst.table + std::size_t(j + 1) * row;
        for (int c = 0; c < C; ++c) out[c] = 0;  // column 0 of the table
        out += C;
    }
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
            const std::size_t at = std::size_t(i) * std::size_t(C) + std::size_t(c);
            // Integer sources decode into [-1, 1]: q fits int32 (SPEC.md 3.6's fixed grid, the
            // rounding the builder itself applies, so the section is the same either way).
            // v * 2^16 by a multiplication: exact as ldexp is (a power of two; |v| <= 1), and
            // not a libm call per sample (9% of a 4096^2 PNG's pack CPU).
            if (q) q[at] = std::int32_t(round_half_away(v[c] * 65536.0));
            else store_double(out + at, v[c]);
        }
    }
}

template <class T>
void read_and_convert(OIIO::ImageInput& in, const SourceLayout& l, const std::string& input,
                      Destination table, double* first, std::vector<RowStats>& stats) {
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
        const std::size_t strip_samples = std::size_t(rows) * row_samples;
        try {
            raw.resize(strip_samples);
        } catch (const std::bad_alloc&) {
            throw_out_of_memory("a strip of '" + input + "'", strip_samples * sizeof(T),
                                "--max-memory");
        }
        const OIIO::TypeDesc type = l.read_type;
        bool ok = false;
        try {
            ok = l.tiled ? in.read_image(0, 0, 0, l.file_channels, type, raw.data())
                         : in.read_scanlines(0, 0, l.y0 + y, l.y0 + y + rows, 0, 0, l.file_channels,
                                             type, raw.data());
        } catch (const std::bad_alloc&) {
            throw_out_of_memory("OpenImageIO's decoding buffer for '" + input + "'",
                                l.decoder_bytes ? l.decoder_bytes : l.source_bytes, "--max-memory");
        }
        if (!ok) {
            // Some readers (OpenImageIO's PNM) fail a short body without a message.
            std::string why = one_line(in.geterror());
            if (why.empty() || why == "unknown error")
                why = "the pixel data ends early or cannot be decoded (the header claims " +
                      std::to_string(l.width) + "x" + std::to_string(l.height) + ")";
            throw PackError("cannot read image '" + input + "' (rows " + std::to_string(y) + ".." +
                            std::to_string(y + rows - 1) + "): " + why);
        }
        if (!have_reference) {
            // Texel (0, 0) decides uniformity; convert it alone first.
            RowStats s0;
            // A 1x1 table: row 1 starts at slot 2C, texel (0, 0) at slot 3C.
            const std::size_t C = std::size_t(l.stored);
            std::vector<std::int64_t> tmp(4 * C, 0);
            convert_row<T>(l, 1, dec, raw.data(), 0, Destination{tmp.data(), nullptr}, nullptr,
                           &s0);
            for (std::size_t c = 0; c < C; ++c) reference[c] = load_double(tmp.data() + 3 * C + c);
            for (std::size_t c = 0; c < C; ++c) first[c] = reference[c];
            have_reference = true;
        }
        tbb::parallel_for(tbb::blocked_range<int>(0, rows), [&](const tbb::blocked_range<int>& r) {
            for (int k = r.begin(); k < r.end(); ++k)
                convert_row<T>(l, l.width, dec, raw.data() + std::size_t(k) * row_samples, y + k,
                               table, reference, &stats[std::size_t(y + k)]);
        });
    }
}

/// What a pack of layout `l` with `payload` costs, from the header alone.
struct PayloadCost {
    std::uint64_t decoded_bytes = 0;  ///< the decoded table (8 bytes per texel and channel)
    std::uint64_t kept_bytes = 0;     ///< the kept image's table, 0 when not reduced
    std::uint64_t payload_max = 0;    ///< the largest payload section the pack can write
    std::uint64_t output_floor = 0;   ///< the payload section's size, or a lower bound of it
    bool output_exact = false;        ///< output_floor is the exact size (RSAT)
    bool blocked = false;

    /// Peak memory. RSAT: the table is finished in place, so decoding (the table,
    /// `reading`: OpenImageIO's buffer and a strip), the kept table when reduced and, for
    /// pack_to_memory, the assembled copy, all added up as before. RBLK: the phases follow
    /// each other and the largest counts: decoding; reducing (both tables); building, where
    /// the rows are given back as the section consumes them (raster_blocked_build_pack.cpp),
    /// so the table and the section together stay below the larger of the two; and the
    /// assembled copy beside the section.
    std::uint64_t memory(std::uint64_t reading, bool assembled_copy) const {
        const std::uint64_t source = kept_bytes ? kept_bytes : decoded_bytes;
        if (!blocked)
            return decoded_bytes + kept_bytes + reading +
                   (assembled_copy ? payload_max + (1u << 20) : 0);
        std::uint64_t peak = decoded_bytes + reading;
        peak = std::max(peak, decoded_bytes + kept_bytes);
        peak = std::max(peak, std::max(source, payload_max));
        if (assembled_copy) peak = std::max(peak, 2 * payload_max + (1u << 20));
        return peak;
    }
};

PayloadCost payload_cost(const SourceLayout& l, RasterPayloadChoice payload) {
    PayloadCost c;
    c.decoded_bytes =
        l.quantised ? 4 * std::uint64_t(l.width) * std::uint64_t(l.height) * std::uint64_t(l.stored)
                    : raster_table_bytes(l.width, l.height, l.stored);
    if (l.reduced()) c.kept_bytes = raster_table_bytes(l.kept_width, l.kept_height, l.stored);
    const std::uint64_t rsat = raster_table_bytes(l.kept_width, l.kept_height, l.stored);
    c.blocked = payload == RasterPayloadChoice::blocked;
    if (!c.blocked) {
        c.payload_max = c.output_floor = rsat;
        c.output_exact = true;
        return c;
    }
    // RBLK (SPEC.md 3.6): record and directory are fixed; every block is at most the size
    // of one with the widest fields the format allows. Uniform and absent blocks cost less,
    // so only the fixed part is a floor.
    const std::uint64_t blocks =
        std::uint64_t((l.kept_width + 15) / 16) * std::uint64_t((l.kept_height + 15) / 16);
    const auto C = std::uint32_t(l.stored);
    c.output_floor = sizeof(fmt::RasterBlockedRecord) + 8 * blocks;
    c.payload_max = c.output_floor + blocks * fmt::rblk_block_bytes(C, fmt::RBLK_MAX_EDGE_BITS * C,
                                                                    fmt::RBLK_MAX_LOCAL_BITS * C);
    return c;
}

}  // namespace

Source open_source(const std::string& input, const PackOptions& options, bool assembled_copy) {
    check_regular_input(input);
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // raw straight values (see layout_of)
    Source src;
    src.image = OIIO::ImageInput::open(input, &config);
    if (!src.image)
        throw PackError("cannot read image '" + input + "': " + one_line(OIIO::geterror()));
    const OIIO::ImageSpec& spec = src.image->spec();
    SourceLayout& l = src.layout;
    l = layout_of(spec, options, input);

    // Refuse absurd sizes before allocating anything: all of this is known from the header.
    if (l.width < 1 || l.height < 1 || std::uint32_t(l.width) > fmt::MAX_RASTER_SIDE ||
        std::uint32_t(l.height) > fmt::MAX_RASTER_SIDE)
        throw PackError("'" + input + "': image is " + std::to_string(l.width) + "x" +
                        std::to_string(l.height) + "; the format allows 1..65536 per side");
    const std::uint64_t texels = std::uint64_t(l.width) * std::uint64_t(l.height);
    if (texels > options.max_texels)
        throw PackError("'" + input + "': image has " + std::to_string(texels) +
                        " texels, more than the limit of " + std::to_string(options.max_texels));
    l.kept_level = raster_kept_level(options, l.width, l.height);
    l.kept_width = raster_kept_side(l.width, l.kept_level);
    l.kept_height = raster_kept_side(l.height, l.kept_level);
    l.source_bytes = texels * std::uint64_t(l.file_channels) * spec.format.size();
    // OpenImageIO 2.4's PNG reader decodes the whole image into its own buffer on the first
    // read, whatever rows are asked for.
    if (lower(src.image->format_name()) == "png") l.decoder_bytes = l.source_bytes;
    l.quantised = options.payload == RasterPayloadChoice::blocked && !l.reduced() &&
                  l.format != fmt::SourceFormat::half && l.format != fmt::SourceFormat::f32;
    const PayloadCost cost = payload_cost(l, options.payload);
    if (cost.output_floor > options.max_output_bytes)
        throw PackError("'" + input + "': the packed file would be " +
                        (cost.output_exact ? "" : "at least ") + format_bytes(cost.output_floor) +
                        ", more than the limit of " + format_bytes(options.max_output_bytes) +
                        " (--max-output-gib)");
    const std::uint64_t row_bytes =
        std::uint64_t(l.width) * std::uint64_t(l.file_channels) * l.read_type.size();
    const std::uint64_t strip_bytes =
        l.tiled ? texels * std::uint64_t(l.file_channels) * l.read_type.size()
                : std::max<std::uint64_t>(row_bytes, std::uint64_t(16) << 20);
    const std::uint64_t needed = cost.memory(l.decoder_bytes + strip_bytes, assembled_copy) +
                                 std::uint64_t(l.height) * sizeof(RowStats) + (2u << 20);
    check_memory("packing '" + input + "' (" + std::to_string(l.width) + "x" +
                     std::to_string(l.height) + ", " + std::to_string(l.stored) +
                     " stored channels: a " + format_bytes(cost.decoded_bytes) + " decoded table" +
                     (options.payload == RasterPayloadChoice::exact64
                          ? ", the summed-area table in place"
                          : ", a blocked table of at most " + format_bytes(cost.payload_max)) +
                     ")",
                 needed, options.max_memory_bytes, "--max-memory");
    return src;
}

void decode_into_table(Source& source, const std::string& input, RasterTable& table,
                       std::vector<RowStats>& stats) {
    const SourceLayout& l = source.layout;
    stats.assign(std::size_t(l.height), RowStats{});
    OIIO::ImageInput& in = *source.image;
    const Destination t{table.quantised() ? nullptr : table.table(), table.q32.get()};
    double* first = table.first;
    switch (l.read_type.basetype) {
        case OIIO::TypeDesc::UINT8:
            read_and_convert<std::uint8_t>(in, l, input, t, first, stats);
            break;
        case OIIO::TypeDesc::UINT16:
            read_and_convert<std::uint16_t>(in, l, input, t, first, stats);
            break;
        case OIIO::TypeDesc::FLOAT: read_and_convert<float>(in, l, input, t, first, stats); break;
        default: read_and_convert<double>(in, l, input, t, first, stats); break;
    }
    in.close();
}

}  // namespace areal::packer
