// libareal: exact area integrals of packed textures over pixel footprints.
//
// A packed texture (formats/SPEC.md) describes one unit texture on [0,1)^2 of the texture
// plane, u to the right and v downwards, tiled over the whole plane by the wrap mode. Every
// colour in and out of this API is linear-light, premultiplied RGBA.
//
// Thread safety: a Texture is immutable once opened. Any number of threads may query one
// Texture at once; no call keeps state between calls.
//
// Errors: every query returns a Status; on failure the optional Error receives a message
// that says what was wrong and where. No function of this header throws.
#pragma once

#include <areal/export.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace areal {

/// What went wrong, if anything. The numeric values match the C API's areal_status.
enum class Status : int {
    ok = 0,
    invalid_argument = 1,  ///< a null pointer, NaN/inf coordinate, inverted rectangle, bad option
    io_error = 2,          ///< the file could not be opened, sized or mapped
    format_error = 3,      ///< the bytes are not a valid packed texture (see the message)
    unsupported = 4,       ///< valid but uses a feature this runtime does not have
    out_of_memory = 5,
    internal_error = 6,
};

/// A stable, human-readable name for a status ("ok", "invalid_argument", ...).
AREAL_API const char* status_name(Status status) noexcept;

/// Status plus a message naming what and where ("TREE node 17: first_child 9 <= own index").
struct Error {
    Status status = Status::ok;
    std::string message;
};

/// A point of the texture plane. Units: unit-texture widths (the texture repeats with period 1).
struct Vec2 {
    double x = 0;  ///< u, to the right
    double y = 0;  ///< v, downwards
};

/// Linear-light premultiplied RGBA.
struct Rgba {
    double r = 0, g = 0, b = 0, a = 0;
};

/// How points outside [0,1)^2 map back into the unit texture, per axis.
enum class Wrap : int {
    periodic = 0,  ///< the article's tiling: the texture repeats with period 1
    clamp = 1,     ///< the edge texels (edge of the content) extend to infinity
    mirror = 2,    ///< reflected every other tile (period 2)
    border = 3,    ///< outside [0,1) the colour is SampleOptions::border
};

enum class TextureKind : int { raster = 1, vector = 2 };

/// Metadata of an opened texture (the INFO section, SPEC.md 3.1).
struct TextureInfo {
    TextureKind kind = TextureKind::raster;
    int tree_depth = 0;  ///< finest level with detail; raster: ceil(log2(max(W,H)))
    std::uint32_t node_count = 0;
    std::uint32_t leaf_count = 0;
    std::uint32_t source_width = 0;
    std::uint32_t source_height = 0;
    std::uint32_t source_channels = 0;
    std::uint32_t source_format = 0;    ///< SPEC.md 3.1 source_format code
    std::uint32_t source_transfer = 0;  ///< 1 = sRGB, 2 = linear
    std::uint32_t source_alpha = 0;     ///< 0 none, 1 straight, 2 premultiplied
    std::uint64_t source_bytes = 0;     ///< uncompressed size of the source
    std::uint64_t file_bytes = 0;       ///< size of the packed texture
    std::uint32_t packer_version = 0;
    std::string source_name;
    std::string generator;
};

/// How a texture is opened.
struct OpenOptions {
    /// Check every section's CRC-32 at open (one pass over the file). Structural checks
    /// (bounds, tree shape, sizes) always run; skip CRCs only for files you trust.
    bool verify_checksums = true;
};

/// Options shared by every query.
struct SampleOptions {
    Wrap wrap_u = Wrap::periodic;
    Wrap wrap_v = Wrap::periodic;
    Rgba border{};  ///< colour outside [0,1)^2 for Wrap::border (premultiplied linear)
};

/// The integral of the texture over a region.
struct AreaIntegral {
    Rgba integral{};  ///< the weighted colour (article eq. 3): integral of colour dA
    double area = 0;  ///< area of the region, texture-plane units^2
};

/// The article's two fragment sets (steps 7-8).
enum class FragmentSet : int {
    none = 0,     ///< no cover was built (exact mode, degenerate quad)
    columns = 1,  ///< Gx: strips one level-k column wide
    rows = 2,     ///< Gz: strips one level-k row high
};

/// Flags in QuadStats::flags.
enum QuadFlags : std::uint32_t {
    QUAD_DEGENERATE = 1u << 0,  ///< zero area: the colour is a point sample (see integrate_quad)
    QUAD_SELF_INTERSECTING = 1u << 1,  ///< bow-tie: integrated over both lobes
    /// k hit max_level, or the work bound (max_fragments, with the exact fallback also over
    /// its bound), before the area error met delta: stats.area_error says what was achieved.
    QUAD_LEVEL_CAPPED = 1u << 2,
    /// The cover would exceed max_fragments, or would not converge to delta (a concave quad
    /// whose strips cross it twice); the exact integral was used instead.
    QUAD_FALLBACK_EXACT = 1u << 3,
    /// The exact integral was cheaper than the cover delta asks for (a footprint crossing
    /// few texel lines), so it was used: zero error, which meets any delta. Never set with
    /// QuadOptions::cover_only.
    QUAD_EXACT_CHEAPER = 1u << 4,
};

/// What a quad query did.
struct QuadStats {
    /// Level k the cover was built at. May be negative: a level below 0 has squares of
    /// 2^-k tiles, so a quad over thousands of tiles still gets a few dozen fragments.
    /// Meaningless when set == FragmentSet::none (no cover was built).
    int level = -1;
    int level_eq9 = -1;  ///< k as eq. (9) gave it, before clamping and refinement
    FragmentSet set = FragmentSet::none;
    std::uint64_t fragments = 0;  ///< fragments in the chosen set
    std::uint64_t child_fragments =
        0;  ///< fragment pieces inside one unit tile (whole tiles counted once)
    std::uint64_t nodes_visited = 0;  ///< tree nodes the walk touched
    std::uint32_t refinements = 0;    ///< times k was increased because eq. (5) exceeded delta
    /// Achieved relative error bound: eq. (5) for bounding fragments, the area added outside
    /// the quad over its area for balanced ones (FragmentShape); either way each channel's
    /// error is at most area_error x the texture's value range. 0 for the exact integral.
    double area_error = 0;
    std::uint32_t flags = 0;  ///< QuadFlags
};

/// Which rectangles a cover is made of.
enum class FragmentShape : int {
    /// Bounding for cover_only (the article's method as published), balanced otherwise.
    automatic = 0,
    /// The article's (steps 6-7): each strip's bounding rectangle of the quad; the cover
    /// holds the quad and stats.area_error is eq. (5), (cover area - area) / area.
    bounding = 1,
    /// Ours: a strip without a corner of the quad gets the rectangle of the quad's
    /// cross-section at the strip's middle, of the strip's exact area, so what it adds
    /// outside the quad and what it leaves out of it cancel in area; corner strips keep the
    /// bounding rectangle. Per fragment the error bound is a quarter of the bounding
    /// rectangle's, so delta is met about two levels coarser, with about a quarter of the
    /// fragments. stats.area_error is the area the cover adds outside the quad over the
    /// quad's area, which bounds the colour error the same way (delta x value range).
    balanced = 2,
};

/// Options of a quad query.
struct QuadOptions : SampleOptions {
    /// Relative area error bound delta of eq. (5), > 0. The cover's achieved error is at most
    /// delta (unless QUAD_LEVEL_CAPPED), so each channel's error is at most delta times the
    /// texture's value range. 0 selects the exact integral.
    double delta = 0.05;
    /// Cap on the level k (-1: automatic, tree_depth + 24, further capped where level-k grid
    /// lines stop being representable at the quad's coordinates).
    int max_level = -1;
    /// Work bound: a cover with more fragments than this is not built; the exact integral is
    /// used instead and QUAD_FALLBACK_EXACT set, when its estimated work is within the
    /// fallback's bound (2^17 texel-line crossings and tiles, ~1 ms). When it is not (a huge,
    /// thin quad), the finest cover within max_fragments is built instead and
    /// QUAD_LEVEL_CAPPED set, its achieved error in stats.area_error. So one call costs at
    /// most about max_fragments fragments (~10 ns each inside a tile, up to ~100 ns across
    /// tile borders) or the fallback's bound: with the default, about 1 ms, whatever the
    /// quad (a frame's pixel must not stall it). Footprints of real views stay far below it:
    /// the quad bench's horizon footprints need at most ~6,000 fragments at delta 0.01.
    std::uint64_t max_fragments = std::uint64_t(1) << 15;
    /// Always integrate a cover, even where the exact integral costs less (small footprints
    /// on raster: a few texel-line crossings against the fragments delta asks for). With the
    /// automatic fragment_shape this is the article's method as published (bounding
    /// fragments). For studying the method; the default picks the cheaper of the two.
    bool cover_only = false;
    /// The cover's fragments (FragmentShape); automatic: bounding with cover_only, else
    /// balanced.
    FragmentShape fragment_shape = FragmentShape::automatic;
    /// A cover over max_fragments falls back to the exact integral when that is within its
    /// own bound (QUAD_FALLBACK_EXACT; up to ~1 ms). false declines it: the finest cover
    /// within max_fragments is built instead, flagged QUAD_LEVEL_CAPPED with its achieved
    /// error in stats.area_error, so max_fragments alone bounds the call (a viewer with a
    /// frame budget and a small max_fragments).
    bool exact_fallback = true;
};

/// The integral colour of a quad (article eq. 4).
struct QuadResult {
    Rgba color{};           ///< mean colour over the quad: integral / area
    Rgba integral{};        ///< weighted colour summed over the cover (exact mode: over the quad)
    double area = 0;        ///< area of the quad itself (S_PP), not of the cover
    double cover_area = 0;  ///< total fragment area S_fr (= area in exact mode)
    QuadStats stats{};
    /// This quad's status: ok from every successful call; integrate_quads sets it per quad
    /// (a failed quad's result is otherwise zero, and the batch goes on).
    Status status = Status::ok;
};

/// An opened packed texture. Create with open() or open_memory(); share freely.
class AREAL_API Texture {
  public:
    /// Memory-maps and validates a packed texture file. Returns null on failure (and fills
    /// *error if given).
    static std::shared_ptr<const Texture> open(const std::string& path, Error* error = nullptr,
                                               const OpenOptions& options = {});

    /// Validates and uses the caller's buffer in place (no copy). The buffer must stay alive
    /// and unchanged while the Texture lives and be 8-byte aligned.
    static std::shared_ptr<const Texture> open_memory(const void* data, std::size_t size,
                                                      Error* error = nullptr,
                                                      const OpenOptions& options = {});

    ~Texture();
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    const TextureInfo& info() const noexcept;

    /// Exact integral over the axis-aligned rectangle [u0,u1] x [v0,v1] of the texture plane,
    /// wrapped per options. Requires finite coordinates, u0 <= u1 and v0 <= v1 (an inverted
    /// rectangle is invalid_argument). Cost does not depend on how many tiles it covers.
    Status integrate_rect(double u0, double v0, double u1, double v1, const SampleOptions& options,
                          AreaIntegral* out, Error* error = nullptr) const noexcept;

    /// The integral colour of the quad a-b-c-d (corners in order around it, either
    /// orientation), by the article's method: a cover of axis-aligned fragments at the level
    /// k of eq. (9), refined until eq. (5) <= delta, each fragment split into child fragments
    /// at the tile borders and integrated exactly. delta == 0 selects integrate_quad_exact.
    /// Concave quads are fine; a self-intersecting (bow-tie) quad is integrated over both of
    /// its lobes. A zero-area quad gets the point sample at the corners' centroid as colour,
    /// area 0 and QUAD_DEGENERATE.
    Status integrate_quad(const Vec2 corners[4], const QuadOptions& options, QuadResult* out,
                          Error* error = nullptr) const noexcept;

    /// The exact integral over the quad itself (not a cover), to the texel for raster:
    /// the reference mode. Same conventions as integrate_quad. Its cost is the boundary's
    /// texel-line and tile crossings; beyond 2^20 of them (about 8 ms) it returns
    /// Status::unsupported, naming the work bound, rather than stall the caller.
    Status integrate_quad_exact(const Vec2 corners[4], const SampleOptions& options,
                                QuadResult* out, Error* error = nullptr) const noexcept;

    /// Exact integral over a simple polygon of the texture plane: `count` >= 3 vertices in
    /// order around it (either orientation, the closing edge implicit), finite coordinates,
    /// wrapped per options as for the quad. The result is for the enclosed region (area > 0
    /// whatever the orientation). A polygon whose sides cross is integrated with the signed
    /// winding of each part (a bow-tie's lobes cancel): pass simple polygons. Cost: its
    /// boundary's crossings of texel and tile lines, not its area; a polygon whose estimated
    /// work exceeds the exact mode's bound returns Status::unsupported.
    Status integrate_polygon(const Vec2* points, std::size_t count, const SampleOptions& options,
                             AreaIntegral* out, Error* error = nullptr) const noexcept;

    /// integrate_quad over count quads: corners[4*i .. 4*i+3] -> results[i]. Every quad is
    /// integrated whatever happens to the others (a frame never stops at one bad pixel):
    /// results[i].status says how each went, a failed one's result being zero apart from
    /// it. Returns ok when all succeeded; else the first failed quad's status, and *error
    /// names it and counts the failures. Null corners or results (with count > 0) is
    /// invalid_argument and nothing is written.
    Status integrate_quads(const Vec2* corners, std::size_t count, const QuadOptions& options,
                           QuadResult* results, Error* error = nullptr) const noexcept;

    struct Impl;  ///< internal

  private:
    explicit Texture(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

}  // namespace areal
