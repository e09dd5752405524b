// Raster depth limits (`--max-level`, `--finest-footprint`): a raster keeps no resolution
// finer than the scene resolves. The kept image at level L has min(W, 2^L) x min(H, 2^L)
// texels; each kept texel is the exact box average of the source over its own square of the
// unit texture (whole source texels when 2^L divides the side, the covered fractions of the
// edge texels otherwise), so any region made of whole kept texels integrates exactly as in
// the full-resolution image, and each level dropped costs a quarter of the bytes.
//
// The error this adds for other regions (docs/BENCHMARKS.md, formats/SPEC.md 3.1): a convex
// footprint R of area S whose bounding box is Bx x By, on kept texels of tx x ty, differs
// from the full-resolution mean by at most
//     range * tx * ty * (2 (Bx / tx + By / ty) + 4) / (4 S)
// per channel (range: the channel's largest minus smallest source value). Only kept texels
// the boundary cuts contribute, each at most osc/2 times half its area, and a convex
// boundary cuts at most 2 (Bx / tx + 1) + 2 (By / ty + 1) of them. For a square footprint of
// side s that is range (t / s + t^2 / s^2).
#pragma once

#include "raster_source.hpp"
#include "raster_table.hpp"

#include <areal/packer/pack.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace areal::packer {

/// The image's own depth, ceil(log2(max(W, H))): the level whose squares are no wider than
/// a texel (SPEC.md 3.1 tree_depth).
std::uint32_t raster_full_level(int width, int height);

/// Levels a raster keeps beyond the first whose squares are no wider than the finest
/// footprint: its kept texels are at most half the footprint's width.
inline constexpr int RASTER_FOOTPRINT_MARGIN = 1;

/// The finest level a raster keeps: options.max_level when given (>= 0), else one level
/// finer than the first whose squares are no wider than options.finest_footprint X
/// (unit-texture units: ceil(log2(1 / X)) + RASTER_FOOTPRINT_MARGIN; the SVG rule has no
/// margin), else the full level; never deeper than the full level.
/// Throws PackError naming the option when a value is out of range (max_level 0..48,
/// finest_footprint in (0, 1]).
std::uint32_t raster_kept_level(const PackOptions& options, int width, int height);

/// The kept side for a source side n at level L: min(n, 2^L).
int raster_kept_side(int n, std::uint32_t level);

/// Replaces the decoded doubles in `table` (slots F[j+1][i+1][c], raster_source.hpp) by the
/// kept image of `width` x `height` texels (raster_kept_side of each side), each texel the
/// exact box average of the source over its square; recomputes `stats` for the kept image.
/// The image must have no non-finite texel (the caller reports those first). Deterministic
/// for any thread count (each kept row is summed in a fixed order). Throws PackError when
/// the kept table cannot be allocated.
void reduce_decoded(RasterTable& table, int width, int height, std::vector<RowStats>& stats,
                    const std::string& what);

}  // namespace areal::packer
