// The raster packer's entry points: image -> decoded table (raster_source.cpp) -> exact
// summed-area table (raster_table.cpp, SPEC.md 3.3) -> one root leaf (SPEC.md 3.2) -> the
// format's builder (formats/include/areal/format/builder.hpp) -> bytes in memory or an
// atomic write.
//
// Memory: the table itself is the working buffer (raster_table.hpp); pack_to_memory holds the
// assembled file beside it. Both are checked against the memory budget from the header alone,
// before anything large is allocated (memory_budget.hpp).
#include <areal/packer/metadata.hpp>
#include <areal/packer/pack.hpp>
#include <areal/packer/vector_pack.hpp>
#include "memory_budget.hpp"
#include "raster_blocked_build_pack.hpp"
#include "raster_depth.hpp"
#include "raster_source.hpp"
#include "raster_table.hpp"
#include "stderr_filter.hpp"

#include <areal/format/builder.hpp>
#include <areal/format/layout.hpp>
#include <areal/format/meta.hpp>
#include <areal/format/writer.hpp>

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

std::uint32_t ceil_log2(std::uint32_t v) {
    std::uint32_t d = 0;
    while ((std::uint64_t(1) << d) < v) ++d;
    return d;
}

/// A packed raster texture before serialisation: INFO, the root's mean and payload, the
/// RSAT section (empty when uniform), the META section, and the summary.
struct Built {
    fmt::BuildInfo info;
    fmt::BuildNode root;
    RasterTable table;               // words empty if uniform
    std::vector<std::uint8_t> rblk;  // the RBLK section when the blocked payload is chosen
    std::vector<std::uint8_t> meta;
    PackSummary summary;
};

/// Root mean as RGBA from the stored channels (SPEC.md 3.3: Y, YA, RGB, RGBA).
void to_rgba(int C, const double* v, double* rgba) {
    if (C == 1) rgba[0] = rgba[1] = rgba[2] = v[0], rgba[3] = 1;
    else if (C == 2) rgba[0] = rgba[1] = rgba[2] = v[0], rgba[3] = v[1];
    else if (C == 3) rgba[0] = v[0], rgba[1] = v[1], rgba[2] = v[2], rgba[3] = 1;
    else
        for (int c = 0; c < 4; ++c) rgba[c] = v[c];
}

/// The table passes: either every texel is the same colour (SPEC.md 3.2: one uniform leaf,
/// no RSAT, its mean the texel's colour exactly as decoded), or fraction bits, quantisation
/// and prefix sums. Fills the root node and the summary's table fields.
void finish(const std::string& input, const std::vector<RowStats>& stats, Built& b) {
    RasterTable& t = b.table;
    const int C = t.channels;
    double max_abs = 0;
    bool uniform = true;
    for (std::size_t j = 0; j < stats.size(); ++j) {
        const RowStats& s = stats[j];
        if (s.first_bad >= 0)
            throw PackError("'" + input + "': texel (" + std::to_string(s.first_bad) + ", " +
                            std::to_string(j) + ") channel " + std::to_string(s.bad_channel) +
                            " is not finite");
        max_abs = std::max(max_abs, s.max_abs);
        uniform = uniform && s.uniform;
    }
    double v[4] = {0, 0, 0, 0};
    if (uniform) {
        for (int c = 0; c < C; ++c)
            v[c] = t.quantised() ? t.first[c]
                                 : load_double(t.table() + t.row + std::size_t(C) + std::size_t(c));
        t.words.reset();
        t.q32.reset();
        t.word_count = 0;
        b.root.payload = 0;
        b.summary.fraction_bits = -1;
    } else {
        const std::uint64_t texels = std::uint64_t(t.width) * std::uint64_t(t.height);
        const int s = choose_fraction_bits(texels, max_abs);
        if (s < 0)
            throw PackError("'" + input + "': values up to " + format_number(max_abs) +
                            " are too large for the 64-bit summed-area table");
        finish_table(t, s, v);
        b.root.payload = fmt::make_payload(fmt::PayloadKind::raster, 0);
        b.summary.fraction_bits = s;
    }
    to_rgba(C, v, b.root.mean);
    b.summary.uniform = uniform;
}

/// INFO (SPEC.md 3.1) and the summary's description of the source.
void describe(const std::string& input, const SourceLayout& l, Built& b) {
    fmt::InfoRecord& ir = b.info.record;
    ir = fmt::InfoRecord{};
    ir.kind = std::uint32_t(fmt::TextureKind::raster);
    // The stored raster: the kept image when the depth is limited (raster_depth.hpp);
    // source_extent and source_bytes keep describing the source itself (SPEC.md 3.1).
    const int W = b.table.width, H = b.table.height;
    ir.tree_depth = ceil_log2(std::uint32_t(std::max(W, H)));
    ir.source_width = std::uint32_t(W);
    ir.source_height = std::uint32_t(H);
    ir.source_channels = std::uint32_t(std::min(l.file_channels, 4));
    ir.source_format = std::uint32_t(l.format);
    ir.source_transfer =
        std::uint32_t(l.srgb ? fmt::SourceTransfer::srgb : fmt::SourceTransfer::linear);
    ir.source_alpha = std::uint32_t(l.alpha);
    ir.source_bytes = l.source_bytes;
    ir.source_extent[0] = double(l.width);
    ir.source_extent[1] = double(l.height);
    ir.packer_version = version_code();
    b.info.source_name = fs::path(input).filename().string();
    if (b.info.source_name.size() > fmt::MAX_NAME_LENGTH)
        b.info.source_name.resize(fmt::MAX_NAME_LENGTH);
    b.info.generator = std::string("areal-pack ") + version_string();

    PackSummary& sum = b.summary;
    sum.source_name = b.info.source_name;
    sum.width = std::uint32_t(l.width);
    sum.height = std::uint32_t(l.height);
    sum.kept_width = ir.source_width;
    sum.kept_height = ir.source_height;
    sum.source_channels = ir.source_channels;
    sum.stored_channels = std::uint32_t(l.stored);
    sum.source_format = ir.source_format;
    sum.source_transfer = ir.source_transfer;
    sum.source_alpha = ir.source_alpha;
    sum.tree_depth = ir.tree_depth;
    sum.node_count = 1;
    sum.leaf_count = 1;
    sum.source_bytes = ir.source_bytes;
}

/// Decoding, table passes and metadata, in that order, on the options' thread count.
/// `assembled_copy`: the caller will hold the assembled file too (checked in the same budget).
Built build(const std::string& input, const PackOptions& options, bool assembled_copy) {
    Built b;
    auto work = [&] {
        // OpenImageIO's libraries may print their own copies of errors the message carries.
        const StderrFilter filter;
        Source src = open_source(input, options, assembled_copy);
        const SourceLayout& l = src.layout;
        b.table = l.quantised ? allocate_quantised(l.width, l.height, l.stored,
                                                   "the decoded texels of '" + input + "'")
                              : allocate_table(l.width, l.height, l.stored,
                                               "the summed-area table of '" + input + "'");
        std::vector<RowStats> stats;
        decode_into_table(src, input, b.table, stats);
        // Depth limit (raster_depth.hpp): the kept image replaces the decoded one. A
        // non-finite texel is reported by the table passes below, so it is not averaged.
        const bool finite = std::none_of(stats.begin(), stats.end(),
                                         [](const RowStats& s) { return s.first_bad >= 0; });
        if (l.reduced() && finite)
            reduce_decoded(b.table, l.kept_width, l.kept_height, stats,
                           "the kept image of '" + input + "' (--max-level)");
        describe(input, l, b);
        if (!pack_blocked(input, options, stats, b.table, l.format, &b.root, &b.rblk, &b.summary))
            finish(input, stats, b);
    };
    if (options.threads > 0) {
        tbb::task_arena arena(options.threads);
        arena.execute(work);
    } else {
        work();
    }
    for (int c = 0; c < 4; ++c) b.summary.mean[c] = b.root.mean[c];
    b.meta = encode_metadata(options);  // SPEC.md 3.4
    return b;
}

/// The builder for `b` (it keeps pointers to b's sections), size-checked against the limit.
fmt::TextureBuilder assemble(const std::string& input, const PackOptions& options, Built& b) {
    fmt::TextureBuilder builder(b.info, b.root);
    if (b.table.words)
        builder.add_section(fmt::TAG_RSAT, b.table.words.get(), std::size_t(b.table.bytes()));
    if (!b.rblk.empty()) builder.add_section(fmt::TAG_RBLK, b.rblk.data(), b.rblk.size());
    if (!b.meta.empty()) builder.add_section(fmt::TAG_META, b.meta.data(), b.meta.size());
    b.summary.packed_bytes = builder.file_size();
    b.summary.node_count = builder.node_count();
    b.summary.leaf_count = builder.leaf_count();
    b.summary.tree_depth = builder.tree_depth();
    if (b.summary.packed_bytes > options.max_output_bytes)
        throw PackError("'" + input + "': the packed file would be " +
                        format_bytes(b.summary.packed_bytes) + ", more than the limit of " +
                        format_bytes(options.max_output_bytes) + " (--max-output-gib)");
    return builder;
}

}  // namespace

PackSummary pack_file(const std::string& input, const std::string& output,
                      const PackOptions& options) {
    // Check the output location first, so a bad path fails before minutes of work.
    std::string target, error;
    if (!fmt::resolve_output_path(output, &target, &error)) throw PackError(error);
    std::error_code ec;
    if (fs::exists(target, ec) && fs::equivalent(target, fs::path(input), ec))
        throw PackError("output '" + output + "' is the input file");
    if (is_svg_input(input)) return pack_svg_file(input, output, options);  // vector_pack.hpp

    Built b = build(input, options, false);
    const fmt::TextureBuilder builder = assemble(input, options, b);
    if (!builder.write_atomic(output, &error, options.sync))
        throw PackError("cannot write '" + output + "': " + error);
    return b.summary;
}

std::vector<std::uint8_t> pack_to_memory(const std::string& input, const PackOptions& options,
                                         PackSummary* summary) {
    if (is_svg_input(input)) return pack_svg_to_memory(input, options, summary);
    Built b = build(input, options, true);  // the assembled file is a second copy of the table
    const fmt::TextureBuilder builder = assemble(input, options, b);
    std::vector<std::uint8_t> bytes;
    try {
        bytes = builder.bytes();
    } catch (const std::bad_alloc&) {
        throw_out_of_memory("the packed bytes of '" + input + "'", b.summary.packed_bytes,
                            "--max-memory");
    }
    if (summary) *summary = b.summary;
    return bytes;
}

std::string format_summary(const PackSummary& s, const std::string& output) {
    std::ostringstream o;
    o << "packed " << s.source_name << " (" << s.width << "x" << s.height << ", "
      << s.source_channels << " channel" << (s.source_channels == 1 ? "" : "s") << " "
      << source_format_name(s.source_format) << " " << source_transfer_name(s.source_transfer)
      << ", " << source_alpha_name(s.source_alpha) << ") -> " << output << ": depth "
      << s.tree_depth << ", " << s.node_count << " node" << (s.node_count == 1 ? "" : "s")
      << (s.uniform ? " (uniform)" : "");
    if (s.kept_width && (s.kept_width != s.width || s.kept_height != s.height))
        o << ", kept " << s.kept_width << "x" << s.kept_height << " (box average)";
    if (!s.uniform) o << ", fraction bits " << s.fraction_bits;
    char ratio[32];
    std::snprintf(ratio, sizeof ratio, "%.2f",
                  s.source_bytes ? double(s.packed_bytes) / double(s.source_bytes) : 0.0);
    o << ", " << s.packed_bytes << " bytes packed vs " << s.source_bytes << " bytes source ("
      << ratio << "x)";
    return o.str();
}

}  // namespace areal::packer
