#include "cells.hpp"

#include <algorithm>
#include <cmath>

namespace areal::view {

Vec2 CellBuilder::texture_point(const SurfaceHit& hit) const {
    const Point2 p = m_scene.objects[std::size_t(hit.object)].uv_transform.apply(hit.f1);
    return {p.x, p.y};
}

bool CellBuilder::coherent(const std::array<SurfaceHit, 4>& c, bool* winds_axis,
                           double cell) const {
    *winds_axis = false;
    for (const SurfaceHit& h : c)
        if (h.object < 0 || h.object != c[0].object || h.surface != c[0].surface) return false;
    if (m_scene.objects[std::size_t(c[0].object)].kind == PrimitiveKind::mesh) {
        double t_min = c[0].t, t_max = c[0].t;
        for (const SurfaceHit& h : c) t_min = std::min(t_min, h.t), t_max = std::max(t_max, h.t);
        // The cell's width at depth t_min (pinhole: 2 tan(fov/2) / height per pixel); a depth
        // difference far beyond it is a jump, not a slope.
        const double width =
            t_min * cell * 2 * std::tan(m_camera.vfov_deg() * PI / 360) / m_camera.height();
        if (t_max - t_min > SELF_OCCLUSION_RATIO * width) return false;
        if (m_scene.objects[std::size_t(c[0].object)].mapping == Mapping::uv)
            for (std::size_t k = 0; k < 4; ++k) {
                const SurfaceHit& a = c[k];
                const SurfaceHit& b = c[(k + 1) % 4];
                const double uv_step = std::hypot(a.f1.x - b.f1.x, a.f1.y - b.f1.y);
                const double predicted =
                    std::max(a.uv_density, b.uv_density) * length(a.point - b.point);
                if (uv_step > UV_SEAM_RATIO * predicted + 1e-12) return false;
            }
    }
    if (is_angular(m_scene.objects[std::size_t(c[0].object)].mapping) &&
        axis_winding({c[0].angle, c[1].angle, c[2].angle, c[3].angle}) != 0) {
        // The cell encloses a pole (or the cylinder's axis): its footprint is not a
        // quadrilateral in (u, v) but a band reaching the pole's line; split it instead.
        *winds_axis = true;
        return false;
    }
    return true;
}

std::array<Vec2, 4> CellBuilder::footprint(const std::array<SurfaceHit, 4>& c) const {
    Quad2 q{c[0].f1, c[1].f1, c[2].f1, c[3].f1};
    // Angular u has period 1 in F1; taking every corner nearest the first keeps the quad
    // compact, so a pixel across the seam is integrated the short way.
    if (is_angular(m_scene.objects[std::size_t(c[0].object)].mapping)) unwrap_u(q, 1.0);
    const Affine2& f2 = m_scene.objects[std::size_t(c[0].object)].uv_transform;
    std::array<Vec2, 4> out;
    for (std::size_t k = 0; k < 4; ++k) {
        const Point2 p = f2.apply(q[k]);
        out[k] = {p.x, p.y};
    }
    return out;
}

bool CellBuilder::point_job(const SurfaceHit& hit, int pixel, double weight, RowWork& row) const {
    if (hit.object < 0) return false;
    const Vec2 p = texture_point(hit);
    row.jobs.push_back({{p, p, p, p}, weight, pixel, hit.object});
    return true;
}

void CellBuilder::pixel(int i, int j, const std::array<SurfaceHit, 4>& c, RowWork& row) const {
    bool all_miss = true;
    for (const SurfaceHit& h : c) all_miss = all_miss && h.object < 0;
    if (all_miss) {
        // Nothing at any corner: background (an object smaller than a pixel, between its
        // corners, is missed; documented).
        row.background[std::size_t(i)] += 1;
        return;
    }
    bool winds = false;
    if (!coherent(c, &winds)) ++row.mixed_pixels;
    cell(double(i), double(j), 1.0, 0, c, i, row);
}

void CellBuilder::cell(double x0, double y0, double size, int depth,
                       const std::array<SurfaceHit, 4>& c, int pixel, RowWork& row) const {
    const double weight = size * size;
    bool winds = false;
    if (coherent(c, &winds, size)) {
        QuadJob job{footprint(c), weight, pixel, c[0].object};
        const int tex = m_scene.objects[std::size_t(c[0].object)].texture;
        Quad2 q;
        for (std::size_t k = 0; k < 4; ++k) q[k] = {job.corners[k].x, job.corners[k].y};
        row.finest[std::size_t(tex)].add(measure(q));
        row.jobs.push_back(job);
        return;
    }
    if (winds) ++row.axis_cells;
    bool all_miss = true;
    for (const SurfaceHit& h : c) all_miss = all_miss && h.object < 0;
    if (all_miss && depth > 0) {
        row.background[std::size_t(pixel)] += weight;
        return;
    }
    const double h = size / 2;
    if (depth >= m_max_depth) {
        // Still mixed at the finest level: the centre's point sample stands for the cell.
        ++row.point_cells;
        ++row.rays;
        const SurfaceHit centre = m_tracer.trace(m_camera.ray_through(x0 + h, y0 + h));
        if (!point_job(centre, pixel, weight, row)) row.background[std::size_t(pixel)] += weight;
        return;
    }
    // Five new corner rays: the edge midpoints and the centre.
    const SurfaceHit top = m_tracer.trace(m_camera.ray_through(x0 + h, y0));
    const SurfaceHit right = m_tracer.trace(m_camera.ray_through(x0 + size, y0 + h));
    const SurfaceHit bottom = m_tracer.trace(m_camera.ray_through(x0 + h, y0 + size));
    const SurfaceHit left = m_tracer.trace(m_camera.ray_through(x0, y0 + h));
    const SurfaceHit mid = m_tracer.trace(m_camera.ray_through(x0 + h, y0 + h));
    row.rays += 5;
    cell(x0, y0, h, depth + 1, {c[0], top, mid, left}, pixel, row);
    cell(x0 + h, y0, h, depth + 1, {top, c[1], right, mid}, pixel, row);
    cell(x0 + h, y0 + h, h, depth + 1, {mid, right, c[2], bottom}, pixel, row);
    cell(x0, y0 + h, h, depth + 1, {left, mid, bottom, c[3]}, pixel, row);
}

}  // namespace areal::view
