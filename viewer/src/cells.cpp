#include "cells.hpp"

#include <algorithm>
#include <cmath>

namespace areal::view {

Vec2 CellBuilder::texture_point(const SurfaceHit& hit) const {
    const Point2 p = m_scene.objects[std::size_t(hit.object)].uv_transform.apply(hit.f1);
    return {p.x, p.y};
}

QuadMeasure per_pixel(QuadMeasure m, double cell) {
    m.area /= cell * cell;
    m.width /= cell, m.minor /= cell, m.major /= cell;
    return m;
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

bool CellBuilder::pole_loop(double x0, double y0, double size, const std::array<SurfaceHit, 4>& c,
                            std::vector<SurfaceHit>* loop, RowWork& row) const {
    const double corner_x[4] = {x0, x0 + size, x0 + size, x0};
    const double corner_y[4] = {y0, y0, y0 + size, y0 + size};
    loop->clear();
    double turn = 0;
    for (std::size_t k = 0; k < 4; ++k) {
        loop->push_back(c[k]);
        const std::size_t next = (k + 1) % 4;
        for (int s = 1; s < POLE_SIDE_POINTS; ++s) {
            const double f = double(s) / POLE_SIDE_POINTS;
            const SurfaceHit h = m_tracer.trace(
                m_camera.ray_through(corner_x[k] + f * (corner_x[next] - corner_x[k]),
                                     corner_y[k] + f * (corner_y[next] - corner_y[k])));
            ++row.rays;
            if (h.object != c[0].object || h.surface != c[0].surface) return false;
            loop->push_back(h);
        }
    }
    for (std::size_t k = 0; k < loop->size(); ++k)
        turn += wrapped((*loop)[(k + 1) % loop->size()].angle - (*loop)[k].angle, 2 * PI);
    return std::lround(std::fabs(turn) / (2 * PI)) == 1;
}

std::vector<Vec2> CellBuilder::pole_band(const std::vector<SurfaceHit>& loop) const {
    std::vector<Point2> f1;
    f1.reserve(loop.size() + 3);
    f1.push_back(loop[0].f1);
    double v_sum = 0;
    for (std::size_t k = 1; k <= loop.size(); ++k) {
        const Point2 next = loop[k % loop.size()].f1;
        f1.push_back({f1.back().x + wrapped(next.x - f1.back().x, 1.0), next.y});
        v_sum += next.y;
    }
    // F1's v is 0 at the north pole and 1 at the south: the band reaches the nearer one.
    const double pole_v = v_sum / double(loop.size()) < 0.5 ? 0.0 : 1.0;
    f1.push_back({f1.back().x, pole_v});
    f1.push_back({f1.front().x, pole_v});
    const Affine2& f2 = m_scene.objects[std::size_t(loop[0].object)].uv_transform;
    std::vector<Vec2> out;
    out.reserve(f1.size());
    for (const Point2& q : f1) {
        const Point2 p = f2.apply(q);
        out.push_back({p.x, p.y});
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
        row.finest[std::size_t(tex)].add(per_pixel(measure(q), size));
        row.jobs.push_back(job);
        return;
    }
    if (winds) {
        ++row.axis_cells;
        // Round a sphere's pole the footprint is the band from the cell's boundary to the
        // pole's line: one polygon, integrated exactly, where quads of subdivided cells would
        // cut across the longitudes near the pole with straight sides.
        std::vector<SurfaceHit> loop;
        if (m_scene.objects[std::size_t(c[0].object)].mapping == Mapping::spherical &&
            pole_loop(x0, y0, size, c, &loop, row)) {
            row.polygons.push_back({pole_band(loop), weight, pixel, c[0].object});
            return;
        }
    }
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
