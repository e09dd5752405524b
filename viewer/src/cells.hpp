// From ray hits to the work the runtime does: a pixel (or a sub-pixel cell) whose four corner
// hits lie on one surface becomes one footprint quad on the texture plane (F1, seam
// unwrapping, F2); one whose corners disagree is split 2x2 with new corner rays, down to a
// fixed depth, each piece weighted by its screen area.
#pragma once

#include "render.hpp"

#include <areal/areal.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace areal::view {

/// One region handed to the runtime: a footprint quad (or four equal corners: a point
/// sample), for one pixel, weighted by the fraction of the pixel it stands for.
struct QuadJob {
    std::array<Vec2, 4> corners;
    double weight = 0;
    std::int32_t pixel = 0;  ///< x within the row
    std::int32_t object = 0;
};

/// A pixel cell around a spherical mapping's pole: its footprint is not a quad but the band
/// between its boundary's loop (unrolled over one period of u) and the pole's line v = 0 or
/// 1, a polygon the runtime integrates exactly (Texture::integrate_polygon).
struct PolygonJob {
    std::vector<Vec2> points;
    double weight = 0;
    std::int32_t pixel = 0;
    std::int32_t object = 0;
};

/// Points per side of a pole cell's boundary loop (POLE_SIDE_POINTS - 1 new rays a side):
/// the straight sides of the band polygon in (u, v) follow the cell's curved image to a
/// small fraction of its extent, where four corners alone would cut across a quarter turn.
constexpr int POLE_SIDE_POINTS = 8;

/// The jobs of one image row.
struct RowWork {
    std::vector<QuadJob> jobs;
    std::vector<PolygonJob> polygons;
    std::vector<double> background;  ///< per pixel: the fraction showing the background
    std::uint64_t rays = 0, mixed_pixels = 0, axis_cells = 0, point_cells = 0;
    std::uint64_t integrated = 0;         ///< jobs already integrated (and cleared) in stage 2
    bool done = false;                    ///< the row's pixels are final
    std::vector<FinestFootprint> finest;  ///< per texture
};

/// See CellBuilder::coherent: 8 allows surfaces seen up to ~83 degrees from face-on.
constexpr double SELF_OCCLUSION_RATIO = 8;
/// See CellBuilder::coherent: a UV step this many times what the triangles' UV density
/// predicts from the 3D step is a seam (allows UV maps stretched up to about 16:1).
constexpr double UV_SEAM_RATIO = 4;

/// A cell's footprint measure scaled to its pixel's (`cell`: its side in pixels), for the
/// finest footprint a view needs: a silhouette's sub-pixel cell stands for 1/4^d of its pixel,
/// whose colour is anyway only as good as the silhouette's last-level point samples, so the
/// texture needs to resolve the pixel's footprint, not the cell's (one 1/8-pixel cell along
/// an edge otherwise made every view ask for 8x the texels, i.e. 3 levels deeper).
QuadMeasure per_pixel(QuadMeasure measure, double cell);

class CellBuilder {
  public:
    CellBuilder(const SceneDescription& scene, const Tracer& tracer, const Camera& camera,
                int max_depth)
        : m_scene(scene), m_tracer(tracer), m_camera(camera), m_max_depth(max_depth) {}

    /// Pixel (i, j) from its corner hits in the order (i,j), (i+1,j), (i+1,j+1), (i,j+1).
    void pixel(int i, int j, const std::array<SurfaceHit, 4>& corners, RowWork& row) const;

    /// A point sample job for a hit (no-op on a miss: the caller adds background).
    bool point_job(const SurfaceHit& hit, int pixel, double weight, RowWork& row) const;

    /// Whether four hits form one quad: the same object and surface, (for angular mappings)
    /// not winding around the mapping's axis, and (meshes, the only primitives that can hide
    /// parts of themselves) no depth jump: adjacent corners at most SELF_OCCLUSION_RATIO times
    /// the cell's width at that depth apart, so a torus in front of its own far side is an
    /// edge, not one quad across both; and (mesh UVs) no UV jump between adjacent corners
    /// beyond UV_SEAM_RATIO times what the surface distance predicts, which catches the seam
    /// of a chart that wraps round to meet itself (a torus's u = 0 = 4). `cell` is the cell's
    /// side in pixels.
    bool coherent(const std::array<SurfaceHit, 4>& c, bool* winds_axis, double cell = 1) const;

    /// The footprint quad of four coherent hits: F1 points, u unwrapped to the first corner's
    /// period for angular mappings, then F2.
    std::array<Vec2, 4> footprint(const std::array<SurfaceHit, 4>& c) const;

    /// F2 of one hit's F1 point.
    Vec2 texture_point(const SurfaceHit& hit) const;

    /// The hits around the boundary of the cell (x0, y0, size) with corners c, in the
    /// corners' order, POLE_SIDE_POINTS a side (the rays counted in row.rays). False when a
    /// point leaves the corners' object and surface or the loop does not wind once round
    /// the mapping's axis (the cell is then subdivided as any mixed cell).
    bool pole_loop(double x0, double y0, double size, const std::array<SurfaceHit, 4>& c,
                   std::vector<SurfaceHit>* loop, RowWork& row) const;

    /// The pole band of a loop of hits on one spherical-mapped surface winding once round
    /// the pole (see PolygonJob): F1 points with u unrolled step by step the short way (so
    /// the last step ends one period from the first point), closed along the pole's line,
    /// then F2.
    std::vector<Vec2> pole_band(const std::vector<SurfaceHit>& loop) const;

  private:
    void cell(double x0, double y0, double size, int depth, const std::array<SurfaceHit, 4>& c,
              int pixel, RowWork& row) const;

    const SceneDescription& m_scene;
    const Tracer& m_tracer;
    const Camera& m_camera;
    int m_max_depth;
};

}  // namespace areal::view
