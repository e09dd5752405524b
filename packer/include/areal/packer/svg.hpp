// The SVG front end: SVG bytes -> VectorScene (vector_scene.hpp), the flattened filled
// outlines of the document in painter's order. The supported subset is in README.md
// ("Inputs"); every limit on untrusted input is a ParseOptions field below, with its cost.
#pragma once

#include <areal/packer/vector_scene.hpp>

#include <cstdint>
#include <string>

namespace areal::packer::svg {

struct ParseOptions {
    /// Largest distance between a curve (Bezier, arc, round join or cap) and the polyline
    /// that replaces it, in unit-texture units (the viewport is [0,1]^2). Must be > 0.
    double flatten_tolerance = 1e-4;
    /// Unsupported content (text, filters, masks, ...) is an error instead of a warning.
    bool strict = false;
    /// Most flattened points in the whole scene; more is an error (bounds memory and time).
    /// 2^21: packing costs ~1.2 KB of peak memory and ~10 us of CPU per point (measured on
    /// a 10^6-point ring: 1.21 GB, 10 s; the exact arrangement dominates, the parser's own
    /// ~130 B per point is small beside it), so a file at the limit packs in ~2.6 GB and
    /// ~25 s. A 10^6-point polyline fits; 2^26 (the old default) allowed ~80 GB. Raised
    /// for trusted input with `areal-pack pack --max-svg-points N`
    /// (VectorPackOptions::max_points, PackOptions::svg_max_points).
    std::uint64_t max_points = std::uint64_t(1) << 21;
    /// Most nested <use> references (a deeper chain is an error).
    std::uint32_t max_use_depth = 32;
    /// Most <use> instances expanded in the whole document (billion-laughs guard).
    std::uint64_t max_use_instances = std::uint64_t(1) << 20;
};

/// Reads and parses the SVG file at `path`. Throws PackError (pack.hpp) with
/// "FILE:LINE: what" on malformed XML, an exceeded limit, or (strict) unsupported content.
VectorScene parse_file(const std::string& path, const ParseOptions& options = {});

/// Parses SVG text; `name` stands for the file in messages.
VectorScene parse_string(const std::string& text, const std::string& name,
                         const ParseOptions& options = {});

}  // namespace areal::packer::svg
