#include "orbit.hpp"

#include <algorithm>
#include <cmath>

namespace areal::view {

Orbit::Orbit(const Camera& c, Vec3 target) : m_target(target), m_vfov(c.vfov_deg()) {
    const Vec3 off = c.position() - target;
    m_distance = std::max(1e-9, length(off));
    m_yaw = std::atan2(off.x, off.z);
    m_pitch = std::asin(std::clamp(off.y / m_distance, -1.0, 1.0));
}

void Orbit::rotate(double dx, double dy) {
    m_yaw -= dx * 0.005;
    const double limit = 89.0 * PI / 180.0;
    m_pitch = std::clamp(m_pitch + dy * 0.005, -limit, limit);
}

void Orbit::pan(double dx, double dy, int window_height) {
    const Camera c = camera(1, 1);
    // One window pixel moves the target by the size of a pixel at the target's distance.
    const double k = 2 * m_distance * std::tan(m_vfov * PI / 360.0) / std::max(1, window_height);
    m_target = m_target - c.right() * (dx * k) + c.up() * (dy * k);
}

void Orbit::zoom(double steps) { m_distance *= std::pow(0.9, steps); }

Camera Orbit::camera(int width, int height) const {
    const Vec3 off{std::cos(m_pitch) * std::sin(m_yaw), std::sin(m_pitch),
                   std::cos(m_pitch) * std::cos(m_yaw)};
    return Camera::look_at(m_target + off * m_distance, m_target, {0, 1, 0}, m_vfov, width, height);
}

}  // namespace areal::view
