// The vector packer: a VectorScene (or an SVG file, through the SVG front end) in, a packed
// texture (formats/SPEC.md: TREE + NMEA + VGEO) out. Composition into regions of constant
// colour (CGAL), the tree of classification squares, vector leaves whose integrals are exact
// to the stored geometry. Every failure is a PackError with a one-line message.
#pragma once

#include <areal/packer/pack.hpp>
#include <areal/packer/vector_scene.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace areal::packer {

struct VectorPackOptions {
    /// The finest level a node may have (1..24); -1: from finest_footprint, else the default.
    int max_level = -1;
    /// The texture-plane width of the smallest pixel footprint the texture will be viewed
    /// with (unit-texture units); 0: not given. The finest level is then the first whose
    /// squares are no wider: ceil(log2(1 / finest_footprint)).
    double finest_footprint = 0;
    /// Most segments in a vector leaf above the finest level: a square with more splits.
    /// 32 (16 until stop 16): files 21-40% smaller (map 746 -> 574 KB, fine lines 3.70 ->
    /// 2.21 MB, an Adwaita icon 569 -> 447 KB) at the same query cost on the vector bench's
    /// camera footprints (medians within -6..+6%, means -11..+2%, the exact mode 9-14%
    /// faster); 64 is smaller still (-33..57%) but 24% slower in the plane's median
    /// (docs/BENCHMARKS.md section 3.3).
    std::uint32_t leaf_budget = 32;
    /// Worker threads (0: all cores). The output does not depend on it.
    int threads = 0;
    /// Unsupported SVG content is an error rather than a warning.
    bool strict = false;
    /// SVG: most flattened points in the document (0: svg::ParseOptions's default, 2^21,
    /// where that comment gives the cost per point).
    std::uint64_t max_points = 0;
    /// fsync before renaming the output into place (see PackOptions::sync).
    bool sync = false;
    /// Refuse to produce a larger file.
    std::uint64_t max_output_bytes = std::uint64_t(4) << 30;
    /// Key/value pairs for a META section (SPEC.md 3.4; empty: none).
    std::vector<std::pair<std::string, std::string>> metadata;
};

/// The default finest level when neither max_level nor finest_footprint is given.
inline constexpr int VECTOR_DEFAULT_MAX_LEVEL = 16;

/// The finest level the options ask for (the rule documented above).
int vector_max_level(const VectorPackOptions& options);

/// The curve-flattening tolerance the SVG front end gets for a finest level: 1/64 of a
/// finest square's side (so the area between a curve and its polyline, per finest square
/// it crosses, is below 1/64 of that square's area).
double vector_flatten_tolerance(int max_level);

struct VectorPackSummary {
    std::string source_name;
    std::uint32_t pixel_width = 0, pixel_height = 0;
    double extent[2] = {1, 1};
    int max_level = 0;
    double flatten_tolerance = 0;
    std::uint32_t tree_depth = 0, node_count = 0, leaf_count = 0;
    std::uint32_t vector_leaves = 0, uniform_leaves = 0, max_leaf_segments = 0;
    std::uint64_t segments = 0, weights = 0;
    std::uint64_t shapes = 0, input_segments = 0, arrangement_faces = 0, region_edges = 0;
    std::vector<SceneWarning> warnings;
    double parse_seconds = 0, compose_seconds = 0, tree_seconds = 0;
    double mean[4] = {0, 0, 0, 0};
    std::uint64_t packed_bytes = 0;
};

/// Packs a scene into the bytes of a packed texture. `source_name` goes into INFO.
std::vector<std::uint8_t> pack_vector_scene(const VectorScene& scene,
                                            const std::string& source_name,
                                            const VectorPackOptions& options = {},
                                            VectorPackSummary* summary = nullptr);

/// Parses the SVG file (flattening tolerance from the finest level), packs it and writes
/// `output` atomically. Warnings are in the summary (with strict, they are errors).
VectorPackSummary pack_vector_file(const std::string& svg_path, const std::string& output,
                                   const VectorPackOptions& options = {});

/// pack_vector_file into memory.
std::vector<std::uint8_t> pack_vector_to_memory(const std::string& svg_path,
                                                const VectorPackOptions& options = {},
                                                VectorPackSummary* summary = nullptr);

/// One line describing a vector pack, for `areal-pack pack`.
std::string format_vector_summary(const VectorPackSummary& summary, const std::string& output);

// ---- The bridge from pack_file / pack_to_memory (pack.hpp), which dispatch .svg here ----

/// True for a path ending in ".svg" (any case): what pack_file hands to the vector packer.
bool is_svg_input(const std::string& path);

/// The vector packer's options from the raster packer's (max_level, finest_footprint,
/// threads, sync, max_output_bytes, metadata).
VectorPackOptions vector_options(const PackOptions& options);

/// pack_file for an SVG: the summary in PackSummary's terms (source_format 6 = vector,
/// width x height the SVG's pixel size, 4 channels, sRGB, straight alpha). Warnings about
/// unsupported SVG content go to stderr, one line each ("FILE:LINE: warning: ...").
PackSummary pack_svg_file(const std::string& input, const std::string& output,
                          const PackOptions& options);

/// pack_to_memory for an SVG.
std::vector<std::uint8_t> pack_svg_to_memory(const std::string& input, const PackOptions& options,
                                             PackSummary* summary);

}  // namespace areal::packer
