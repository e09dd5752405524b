#include "mesh.hpp"

#include "scene.hpp"

#include <draco/io/mesh_io.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

namespace areal::view {

namespace {

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

}  // namespace

void compute_charts(TriangleMesh& mesh) {
    const std::size_t n = mesh.triangles.size();
    std::vector<std::uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> first_on_edge;
    for (std::uint32_t t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = mesh.triangles[t][std::size_t(k)];
            std::uint32_t b = mesh.triangles[t][std::size_t((k + 1) % 3)];
            if (a > b) std::swap(a, b);
            const auto [it, inserted] = first_on_edge.emplace(std::make_pair(a, b), t);
            if (!inserted) parent[find_root(parent, t)] = find_root(parent, it->second);
        }
    // Number the charts in order of their first triangle: deterministic.
    std::vector<std::uint32_t> id(n, UINT32_MAX);
    mesh.chart.assign(n, 0);
    std::uint32_t next = 0;
    for (std::uint32_t t = 0; t < n; ++t) {
        const std::uint32_t r = find_root(parent, t);
        if (id[r] == UINT32_MAX) id[r] = next++;
        mesh.chart[t] = id[r];
    }
    mesh.chart_count = next;
}

TriangleMesh load_mesh(const std::string& path) {
    auto result = draco::ReadMeshFromFile(path);
    if (!result.ok())
        throw SceneError(path + ": cannot read the mesh: " + result.status().error_msg_string());
    const std::unique_ptr<draco::Mesh> mesh = std::move(result).value();
    if (!mesh || mesh->num_faces() == 0) throw SceneError(path + ": the mesh has no triangles");
    const draco::PointAttribute* pos = mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION);
    if (!pos || pos->num_components() != 3)
        throw SceneError(path + ": the mesh has no 3-component POSITION attribute");
    const draco::PointAttribute* tex = mesh->GetNamedAttribute(draco::GeometryAttribute::TEX_COORD);
    if (tex && tex->num_components() < 2) tex = nullptr;

    TriangleMesh out;
    const std::uint32_t points = mesh->num_points();
    out.positions.resize(points);
    if (tex) out.uvs.resize(points);
    for (std::uint32_t i = 0; i < points; ++i) {
        const draco::PointIndex pi(i);
        float p[3] = {0, 0, 0};
        if (!pos->ConvertValue<float>(pos->mapped_index(pi), 3, p))
            throw SceneError(path + ": point " + std::to_string(i) + ": unreadable position");
        if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
            throw SceneError(path + ": point " + std::to_string(i) + ": non-finite position");
        out.positions[i] = {p[0], p[1], p[2]};
        if (tex) {
            float t[2] = {0, 0};
            if (!tex->ConvertValue<float>(tex->mapped_index(pi), 2, t) ||
                !(std::isfinite(t[0]) && std::isfinite(t[1])))
                throw SceneError(path + ": point " + std::to_string(i) +
                                 ": bad texture coordinate");
            // OBJ and glTF put v = 0 at the bottom of the image; the texture plane has v down.
            out.uvs[i] = {t[0], 1.0 - double(t[1])};
        }
    }
    out.triangles.reserve(mesh->num_faces());
    for (std::uint32_t f = 0; f < mesh->num_faces(); ++f) {
        const draco::Mesh::Face& face = mesh->face(draco::FaceIndex(f));
        std::array<std::uint32_t, 3> tri{};
        for (int k = 0; k < 3; ++k) {
            tri[std::size_t(k)] = face[std::size_t(k)].value();
            if (tri[std::size_t(k)] >= points)
                throw SceneError(path + ": triangle " + std::to_string(f) +
                                 ": point index out of range");
        }
        out.triangles.push_back(tri);
    }
    compute_charts(out);
    return out;
}

}  // namespace areal::view
