// The raster packer: an image file in, a packed texture (formats/SPEC.md) out.
//
// The whole pipeline lives here so tests call it directly; `areal-pack` only parses
// arguments and reports. Every failure is a PackError whose message is one line saying what
// was wrong and where (the path, the texel, what OpenImageIO said).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace areal::packer {

/// The packer's version, as written into INFO (generator "areal-pack <version>").
const char* version_string() noexcept;
/// The same as INFO's packer_version: major << 16 | minor << 8 | patch.
std::uint32_t version_code() noexcept;

/// A packing, inspection or rendering failure; what() is one line.
class PackError : public std::runtime_error {
  public:
    explicit PackError(const std::string& message);
};

/// How integer and float sources are interpreted (SPEC.md 1.2).
enum class ColorSpace {
    automatic,  ///< OIIO's oiio:ColorSpace attribute; else integer = sRGB, float = linear
    srgb,       ///< sRGB-encoded colour channels (alpha is never encoded)
    linear,     ///< already linear light
};

/// Parses "auto", "srgb" or "linear" (case-insensitive); throws PackError otherwise.
ColorSpace parse_color_space(const std::string& text);

/// The raster payload a pack writes (SPEC.md 3.3, 3.6).
enum class RasterPayloadChoice {
    blocked,  ///< RBLK: texels on a 2^-16 grid (per-block grid for half/float), ~3
              ///< bytes/texel/channel
    exact64,  ///< RSAT: the exact 64-bit table, 8 bytes/texel/channel, 2^-40-ish grid
};

struct PackOptions {
    /// Raster payload (--payload blocked|exact64). Both integrate any rectangle exactly (to
    /// their stored values) in O(1); blocked is about a third of exact64's bytes or less.
    RasterPayloadChoice payload = RasterPayloadChoice::blocked;
    /// The finest tree level kept (-1: automatic; --max-level) and the narrowest footprint
    /// the scene will sample, in unit-texture units (0: not given; --finest-footprint), for
    /// SVG and raster inputs alike. max_level wins; a footprint X gives the first level whose
    /// squares are no wider, ceil(log2(1 / X)), and for a raster one level finer than that
    /// (its texels are averages: at most half the footprint's width). A raster keeps
    /// min(W, 2^L) x min(H, 2^L) texels, each the exact box average of the source over its
    /// square of the unit texture (whole texel blocks when 2^L divides the side): a region of
    /// whole kept texels integrates as at full resolution; the error elsewhere is bounded in
    /// raster_depth.hpp (docs/BENCHMARKS.md has it measured). Never finer than the image.
    int max_level = -1;
    double finest_footprint = 0;
    /// SVG inputs: content the vector packer cannot represent (text, filters, masks, ...) is
    /// an error instead of a warning naming the element and its line.
    bool strict = false;
    /// SVG inputs: most flattened points in the document (--max-svg-points; 0: the parser's
    /// default 2^21, ~1.2 KB of memory and ~10 us of CPU per point when packed).
    std::uint64_t svg_max_points = 0;
    ColorSpace color_space = ColorSpace::automatic;
    /// Refuse images with more texels than this before allocating anything (2^28: 16384^2).
    std::uint64_t max_texels = std::uint64_t(1) << 28;
    /// Refuse to produce a packed file larger than this many bytes (default 4 GiB). The
    /// summed-area table is held in memory while packing, so this also bounds memory.
    std::uint64_t max_output_bytes = std::uint64_t(4) << 30;
    /// Memory budget for the whole pack, in bytes (0: the memory available when the pack
    /// starts, from /proc/meminfo and the cgroup limit). What a pack needs is computed from the
    /// image header (the table, OpenImageIO's buffer for PNG, a strip of rows; pack_to_memory
    /// also the assembled file) and compared with it before anything large is allocated.
    std::uint64_t max_memory_bytes = 0;
    /// Worker threads (0: all cores). The output does not depend on it.
    int threads = 0;
    /// fsync the file before renaming it into place, so the new output survives a power loss
    /// or OS crash. Without it the replacement is still atomic for a killed or failed run;
    /// a 400 MB table then costs no wait for the disk. Off by default, as for maketx and
    /// compilers: a pipeline's outputs are rebuilt, not recovered.
    bool sync = false;
    /// Key/value pairs for the file's META section (SPEC.md 3.4; empty: none). areal-pack
    /// stores what --update compares (packer/include/areal/packer/metadata.hpp).
    std::vector<std::pair<std::string, std::string>> metadata;
};

/// What pack_file did.
struct PackSummary {
    std::string source_name;              ///< the input's base name, as stored in INFO
    std::uint32_t width = 0, height = 0;  ///< the source's pixels
    /// The stored raster (INFO's source_width x source_height): width x height unless
    /// max_level / finest_footprint kept a coarser level.
    std::uint32_t kept_width = 0, kept_height = 0;
    std::uint32_t source_channels = 0;  ///< channels in the source file (as INFO records)
    std::uint32_t stored_channels = 0;  ///< channels of the table (1 Y, 2 YA, 3 RGB, 4 RGBA)
    std::uint32_t source_format = 0;    ///< SPEC.md 3.1 source_format code
    std::uint32_t source_transfer = 0;  ///< 1 sRGB, 2 linear
    std::uint32_t source_alpha = 0;     ///< 0 none, 1 straight, 2 premultiplied
    std::uint32_t tree_depth = 0;
    std::uint32_t node_count = 0;
    std::uint32_t leaf_count = 0;
    bool uniform = false;             ///< all texels equal: a single uniform leaf, no RSAT
    std::int32_t fraction_bits = -1;  ///< -1 when uniform
    double mean[4] = {0, 0, 0, 0};    ///< root mean, linear premultiplied RGBA
    std::uint64_t source_bytes = 0;   ///< W*H*channels*bytes per channel
    std::uint64_t packed_bytes = 0;   ///< size of the written file
};

/// Reads `input` through OpenImageIO (PNG, JPEG, TIFF, OpenEXR, ...), converts it to linear
/// premultiplied colour, builds the summed-area table and writes `output` atomically (a
/// temporary file beside it, renamed into place). On failure nothing is written or changed
/// and PackError is thrown. The output bytes depend only on the input and the options.
/// The output rules (areal::format::resolve_output_path, docs/FAULTS.md): an existing regular
/// file is replaced, a symbolic link's target is replaced (the link stays), and a directory,
/// FIFO, device or socket is refused. An input that is not a regular file is refused without
/// being opened.
PackSummary pack_file(const std::string& input, const std::string& output,
                      const PackOptions& options = {});

/// Packs `input` (any image OpenImageIO reads; an .svg once the vector packer lands) into
/// memory: the bytes pack_file would write. Throws PackError as pack_file does.
std::vector<std::uint8_t> pack_to_memory(const std::string& input, const PackOptions& options = {},
                                         PackSummary* summary = nullptr);

/// Names of the codes in PackSummary / INFO, for reports.
const char* source_format_name(std::uint32_t code) noexcept;    ///< "u8", "half", ...
const char* source_transfer_name(std::uint32_t code) noexcept;  ///< "sRGB", "linear"
const char* source_alpha_name(std::uint32_t code) noexcept;     ///< "no alpha", ...

/// One line describing a pack, for `areal-pack pack`.
std::string format_summary(const PackSummary& summary, const std::string& output);

}  // namespace areal::packer
