// Orbit/pan/zoom camera control for the window: the eye on a sphere around a target point,
// world +y up.
#pragma once

#include <areal/view/camera.hpp>

namespace areal::view {

class Orbit {
  public:
    explicit Orbit(const Camera& initial, Vec3 target);
    /// Drag by (dx, dy) window pixels: yaw and pitch (pitch kept within +-89 degrees).
    void rotate(double dx, double dy);
    /// Moves the target (and eye) in the view plane by (dx, dy) window pixels.
    void pan(double dx, double dy, int window_height);
    /// Scroll steps: each multiplies the distance by 0.9 (in) or 1/0.9 (out).
    void zoom(double steps);
    Camera camera(int width, int height) const;

  private:
    Vec3 m_target;
    double m_distance = 1, m_yaw = 0, m_pitch = 0, m_vfov = 45;
};

}  // namespace areal::view
