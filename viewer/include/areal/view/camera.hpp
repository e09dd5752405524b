// The pinhole camera and the article's corner-ray grid (Fig. 1): an m x n image is traced
// through its (m+1)(n+1) pixel corners, each corner shared by the four pixels around it.
//
// Screen coordinates: x in [0, width] to the right, y in [0, height] downwards, so pixel
// (i, j) is the square [i, i+1] x [j, j+1] and its corners are the integer points. Header
// and library (areal_view_camera) have no dependency beyond the standard library, so the
// benchmarks share them with the viewer.
#pragma once

#include <areal/view/vec3.hpp>

#include <cstddef>
#include <string>

namespace areal::view {

constexpr double PI = 3.14159265358979323846;

class Camera {
  public:
    Camera() = default;
    /// A camera at `position` looking at `look_at`, `up` giving the upward screen direction
    /// (it need not be perpendicular to the view direction, only not parallel to it),
    /// `vfov_deg` the full vertical field of view in degrees (0 < vfov < 180), for an image of
    /// width x height pixels. Throws std::invalid_argument naming the bad parameter.
    static Camera look_at(Vec3 position, Vec3 look_at, Vec3 up, double vfov_deg, int width,
                          int height);
    /// The same from a view direction instead of a target point.
    static Camera look_along(Vec3 position, Vec3 forward, Vec3 up, double vfov_deg, int width,
                             int height);

    /// The ray through screen point (x, y) (pixel units, see above); direction unit length.
    Ray ray_through(double x, double y) const;
    /// The ray through pixel corner (i, j), i in [0, width], j in [0, height].
    Ray corner_ray(int i, int j) const { return ray_through(double(i), double(j)); }
    /// The ray through the centre of pixel (i, j).
    Ray centre_ray(int i, int j) const { return ray_through(i + 0.5, j + 0.5); }

    /// The same camera for another image size (same field of view, aspect follows).
    Camera resized(int width, int height) const;

    int width() const { return m_width; }
    int height() const { return m_height; }
    Vec3 position() const { return m_position; }
    Vec3 forward() const { return m_forward; }
    Vec3 right() const { return m_right; }
    Vec3 up() const { return m_up; }
    double vfov_deg() const { return m_vfov_deg; }

  private:
    Vec3 m_position{}, m_forward{0, 0, 1}, m_right{1, 0, 0}, m_up{0, 1, 0};
    double m_vfov_deg = 60, m_tan_half = 0.5773502691896257;
    int m_width = 1, m_height = 1;
};

/// Row-major (width+1) x (height+1) indexing of the corner grid.
struct CornerIndex {
    int width = 0, height = 0;
    std::size_t operator()(int i, int j) const {
        return std::size_t(j) * std::size_t(width + 1) + std::size_t(i);
    }
    std::size_t count() const { return std::size_t(width + 1) * std::size_t(height + 1); }
};

}  // namespace areal::view
