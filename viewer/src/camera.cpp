#include <areal/view/camera.hpp>

#include <cmath>
#include <stdexcept>

namespace areal::view {

Camera Camera::look_at(Vec3 position, Vec3 target, Vec3 up, double vfov_deg, int width,
                       int height) {
    return look_along(position, target - position, up, vfov_deg, width, height);
}

Camera Camera::look_along(Vec3 position, Vec3 forward, Vec3 up, double vfov_deg, int width,
                          int height) {
    if (!(width > 0 && height > 0)) throw std::invalid_argument("resolution must be positive");
    if (!(vfov_deg > 0 && vfov_deg < 180))
        throw std::invalid_argument("vertical field of view must be in (0, 180) degrees");
    const double f_len = length(forward);
    if (!(f_len > 0) || !std::isfinite(f_len))
        throw std::invalid_argument("view direction is zero (position equals look_at)");
    Camera cam;
    cam.m_position = position;
    cam.m_forward = forward * (1.0 / f_len);
    const Vec3 right = cross(cam.m_forward, up);
    const double r_len = length(right);
    if (!(r_len > 1e-12 * length(up))) throw std::invalid_argument("up is parallel to the view");
    // Right-handed world, camera looking down +forward with +up upwards: right = forward x up.
    cam.m_right = right * (1.0 / r_len);
    cam.m_up = cross(cam.m_right, cam.m_forward);
    cam.m_vfov_deg = vfov_deg;
    cam.m_tan_half = std::tan(vfov_deg * PI / 360.0);
    cam.m_width = width;
    cam.m_height = height;
    return cam;
}

Ray Camera::ray_through(double x, double y) const {
    const double aspect = double(m_width) / double(m_height);
    const double sx = (2.0 * x / m_width - 1.0) * m_tan_half * aspect;
    const double sy = (1.0 - 2.0 * y / m_height) * m_tan_half;
    return {m_position, normalize(m_forward + m_right * sx + m_up * sy)};
}

Camera Camera::resized(int width, int height) const {
    Camera c = *this;
    if (!(width > 0 && height > 0)) throw std::invalid_argument("resolution must be positive");
    c.m_width = width;
    c.m_height = height;
    return c;
}

}  // namespace areal::view
