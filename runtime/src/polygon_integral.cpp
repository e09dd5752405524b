// Texture::integrate_polygon: the exact integral over any simple polygon of the plane, by
// the exact mode's tiling (plane_polygon.hpp). Polygons longer than the tiling's buffers
// take are split into a fan of triangles from the first vertex, whose signed integrals add
// up to the polygon's.
#include "plane_polygon.hpp"
#include "rgba_math.hpp"
#include "texture_impl.hpp"
#include "wrap_axis.hpp"

#include <areal/areal.hpp>

#include <algorithm>
#include <cmath>
#include <new>
#include <string>
#include <vector>

namespace areal {

namespace {

/// Vertices handed to the tiling in one piece: clipping at tile and node borders can add
/// about two vertices per side, so a polygon of this many stays inside POLYGON_CAPACITY.
constexpr std::size_t DIRECT_VERTICES = 12;

Status fail(Error* error, Status status, const std::string& message) {
    if (error != nullptr) {
        error->status = status;
        error->message = "integrate_polygon: " + message;
    }
    return status;
}

bool valid_wrap(Wrap w) { return int(w) >= int(Wrap::periodic) && int(w) <= int(Wrap::border); }

/// The triangle (a, b, c) of the fan, integrated with its orientation's sign.
Rgba signed_triangle(const detail::Content& content, const Vec2& a, const Vec2& b, const Vec2& c,
                     const SampleOptions& options, detail::WalkCounters* counters) {
    const Vec2 t[3] = {a, b, c};
    const double orient = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (orient == 0.0) return {};
    const Rgba sum =
        detail::integrate_plane_polygon(content, t, 3, options, detail::WalkOptions{}, counters);
    return orient < 0 ? detail::scaled(sum, -1.0) : sum;
}

}  // namespace

Status Texture::integrate_polygon(const Vec2* points, std::size_t count,
                                  const SampleOptions& options, AreaIntegral* out,
                                  Error* error) const noexcept {
    try {
        if (points == nullptr) return fail(error, Status::invalid_argument, "points is null");
        if (out == nullptr) return fail(error, Status::invalid_argument, "out is null");
        if (count < 3)
            return fail(error, Status::invalid_argument,
                        "a polygon needs at least 3 vertices (got " + std::to_string(count) + ")");
        if (!valid_wrap(options.wrap_u) || !valid_wrap(options.wrap_v))
            return fail(error, Status::invalid_argument, "wrap mode is not a Wrap value (0..3)");
        if (!std::isfinite(options.border.r) || !std::isfinite(options.border.g) ||
            !std::isfinite(options.border.b) || !std::isfinite(options.border.a))
            return fail(error, Status::invalid_argument, "border colour is not finite");
        double mx = HUGE_VAL, my = HUGE_VAL;
        for (std::size_t i = 0; i < count; ++i) {
            if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y))
                return fail(error, Status::invalid_argument,
                            "vertex " + std::to_string(i) + " is not finite");
            mx = std::min(mx, points[i].x);
            my = std::min(my, points[i].y);
        }
        // Reduce by a whole period (exact integer shift) as the quad does, and measure.
        const double sx = detail::period_shift(mx, options.wrap_u);
        const double sy = detail::period_shift(my, options.wrap_v);
        std::vector<Vec2> p(count);
        double area2 = 0;
        for (std::size_t i = 0; i < count; ++i) p[i] = {points[i].x - sx, points[i].y - sy};
        for (std::size_t i = 1; i + 1 < count; ++i)
            area2 += (p[i].x - p[0].x) * (p[i + 1].y - p[0].y) -
                     (p[i + 1].x - p[0].x) * (p[i].y - p[0].y);
        if (!std::isfinite(area2))
            return fail(error, Status::invalid_argument, "the polygon's extent overflows a double");
        const detail::Content& content = m_impl->content;
        double work = 0;
        if (count <= DIRECT_VERTICES) {
            work = detail::exact_work_estimate(content, p.data(), int(count));
        } else {
            for (std::size_t i = 1; i + 1 < count; ++i) {
                const Vec2 t[3] = {p[0], p[i], p[i + 1]};
                work += detail::exact_work_estimate(content, t, 3);
            }
        }
        if (!(work <= detail::EXACT_WORK_LIMIT))
            return fail(error, Status::unsupported,
                        "the polygon's estimated work exceeds the exact mode's bound (" +
                            std::to_string(std::uint64_t(detail::EXACT_WORK_LIMIT)) + ")");
        detail::WalkCounters counters;
        Rgba sum;
        if (count <= DIRECT_VERTICES) {
            sum = detail::integrate_plane_polygon(content, p.data(), int(count), options,
                                                  detail::WalkOptions{}, &counters);
        } else {
            for (std::size_t i = 1; i + 1 < count; ++i)
                detail::add(&sum,
                            signed_triangle(content, p[0], p[i], p[i + 1], options, &counters));
            if (area2 < 0) sum = detail::scaled(sum, -1.0);
        }
        if (counters.overflow)
            return fail(error, Status::internal_error,
                        "a clipped piece outgrew the polygon buffer (a bug: please report)");
        out->integral = sum;
        out->area = std::fabs(0.5 * area2);
        return Status::ok;
    } catch (const std::bad_alloc&) {
        return fail(error, Status::out_of_memory, "out of memory");
    } catch (...) {
        return fail(error, Status::internal_error, "internal error");
    }
}

}  // namespace areal
