// Triangle meshes for the viewer: read through Draco (.drc, and .obj / .ply through Draco's
// own readers), checked, and split into UV charts so that a pixel whose corners fall on two
// sides of a UV seam is treated as an edge, never integrated across the seam.
#pragma once

#include <areal/view/footprint.hpp>
#include <areal/view/vec3.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace areal::view {

struct TriangleMesh {
    std::vector<Vec3> positions;  ///< object space, per point
    std::vector<Point2> uvs;      ///< per point; empty when the mesh has none
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< point indices
    std::vector<std::uint32_t> chart;                     ///< per triangle: its UV chart
    std::size_t chart_count = 0;
};

/// Reads a mesh; throws SceneError("PATH: what") on a missing, corrupt or unusable file
/// (no triangles, an index out of range, a non-finite coordinate).
TriangleMesh load_mesh(const std::string& path);

/// Charts: triangles joined across every edge whose two points they share (a UV seam
/// duplicates the points along it, as Draco and OBJ readers do, so it separates charts).
void compute_charts(TriangleMesh& mesh);

}  // namespace areal::view
