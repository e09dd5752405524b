// The frame: the article's corner rays (Fig. 1), one footprint quad per pixel from its four
// corner hits, integrated by the runtime in one batch per row and object (eqs. 3-4), with
// adaptive subdivision where a pixel's corners do not share one surface (docs/VIEWER.md
// "Rendering").
#pragma once

#include "scene.hpp"
#include "textures.hpp"
#include "tracer.hpp"

#include <areal/view/footprint.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace areal::view {

enum class Mode {
    point,        ///< one point sample at each pixel centre (aliases)
    supersample,  ///< N x N point samples per pixel, box-filtered
    areal,        ///< the article's cover at delta (or the runtime's default choice)
    exact,        ///< the exact integral over every footprint quad (delta = 0)
};

const char* mode_name(Mode mode);
/// "point", "ss" / "supersample", "areal", "exact"; false if unknown.
bool parse_mode(const std::string& text, Mode* mode);

struct RenderOptions {
    Mode mode = Mode::areal;
    int supersample = 4;      ///< N for Mode::supersample
    double delta = 0.05;      ///< Mode::areal
    bool cover_only = false;  ///< Mode::areal: always the article's cover (QuadOptions)
    /// Silhouette subdivision depth: a pixel whose corners disagree is split 2x2 up to this
    /// many times (so into cells of 1/2^depth pixel); a cell still mixed at the last level
    /// takes the point sample at its centre.
    int silhouette_depth = 3;
    /// Work bound per footprint, in the article's (bounding) cover fragments (areal mode).
    /// Footprints that reach to the horizon of an infinite plane have unbounded anisotropy,
    /// and the cover eq. (9) asks for grows with it (about anisotropy / delta fragments); such
    /// a footprint is integrated at the delta that this many fragments reach (the runtime's
    /// achieved error is then at most that delta), counted in FrameStats::relaxed; one for
    /// which even delta 1 is out of reach gets the runtime's finest cover within a few dozen
    /// fragments (FrameStats::capped). The exact mode cuts a long footprint into exact
    /// pieces instead (exact_pieces.hpp). 1024: the relaxed footprints take the runtime's
    /// balanced fragments, which meet a delta at a coarser level than the article's, so the
    /// horizon frame is faster and more accurate than with 512 bounding fragments
    /// (docs/VIEWER.md, the horizon frame, stop 16).
    double fragment_budget = 1024;
    /// Textures packed on the fly during this frame are packed for its finest footprint times
    /// this (the window's coarse preview: its size over the full view's, so the texture suits
    /// the full view).
    double pack_footprint_scale = 1;
};

/// Where the time went and what happened. Times in seconds: `*_wall` for the stages that run
/// alone, `*_cpu` summed over threads for the two that run interleaved per row.
struct FrameStats {
    double rays_wall = 0;       ///< the corner-ray grid
    double quads_wall = 0;      ///< quads, seams, silhouette subdivision (its rays too)
    double integrate_wall = 0;  ///< the runtime
    double total_wall = 0;
    /// CPU seconds of the process over the frame, all threads: on a shared machine the wall
    /// time depends on the load, this much less (total_cpu / cores is the unloaded wall time
    /// when the frame keeps every core busy).
    double total_cpu = 0;
    std::uint64_t rays = 0;
    std::uint64_t quads = 0;              ///< quads (and point samples) handed to the runtime
    std::uint64_t refused = 0;            ///< quads the runtime refused (drawn magenta)
    std::uint64_t mixed_pixels = 0;       ///< pixels subdivided (silhouettes, seams, poles)
    std::uint64_t axis_cells = 0;         ///< cells whose corners wind around a mapping axis
    std::uint64_t point_cells = 0;        ///< last-level cells point sampled
    std::uint64_t pole_polygons = 0;      ///< last-level cells around a pole: band polygons
    std::uint64_t relaxed = 0;            ///< footprints over the work bound (see fragment_budget)
    double relaxed_delta_max = 0;         ///< the largest delta they were integrated at
    std::uint64_t capped = 0;             ///< footprints given a capped cover (fragment_budget)
    std::uint64_t exact_pieces = 0;       ///< exact mode: footprints integrated in pieces
    std::vector<FinestFootprint> finest;  ///< per texture (areal and exact modes)
};

struct Frame {
    int width = 0, height = 0;
    std::vector<float> rgb;  ///< linear RGB, row-major, top row first
    FrameStats stats;
    float* at(int x, int y) {
        return &rgb[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x))];
    }
    const float* at(int x, int y) const {
        return &rgb[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x))];
    }
};

/// Fragments a capped footprint may cost (RenderOptions::fragment_budget). Such footprints are
/// the slivers next to an infinite plane's horizon (an eighth of a pixel wide, thousands of
/// tiles long): the bounding cover at delta 1 still needs thousands of strips across
/// thousands of tiles (~0.5 ms each, 80% of the horizon frame's time), while their mean over
/// that many tiles is within 1e-4 of their exact integral (measured against exact_in_pieces
/// on plane_checker; horizon_test.cpp); the runtime's cover of 32 fragments at a negative
/// level gets the same 1e-4 in ~6 us.
constexpr std::uint64_t CAPPED_FRAGMENTS = 32;

/// Progress: rows done of rows total; return false to cancel the frame.
using Progress = std::function<bool(int done, int total)>;

/// The colour of a quad the runtime refused.
constexpr float REFUSED_RGB[3] = {1.0f, 0.0f, 1.0f};

class Renderer {
  public:
    Renderer(const SceneDescription& scene, const Tracer& tracer, TextureSet& textures)
        : m_scene(scene), m_tracer(tracer), m_textures(textures) {}

    /// Renders one frame of `camera`. Returns false if `progress` cancelled it.
    bool render(const Camera& camera, const RenderOptions& options, Frame* frame,
                const Progress& progress = {}) const;

  private:
    const SceneDescription& m_scene;
    const Tracer& m_tracer;
    TextureSet& m_textures;
};

}  // namespace areal::view
