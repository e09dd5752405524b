// Curves to polylines within a distance tolerance, and the scene's point budget.
//
// The bound. For a C2 curve B(t) and the chord L(t) interpolating it linearly between
// parameters t0 and t1 = t0 + h, the Peano-kernel form of the interpolation error gives
//     |B(t) - L(t)| <= (t - t0)(t1 - t) / 2 * max|B''| <= h^2 / 8 * max|B''|,
// in any norm (the kernel is non-negative), so with n uniform steps the Hausdorff distance
// between the curve and its polyline is at most max|B''| / (8 n^2). We pick
//     n = ceil(sqrt(max|B''| / (8 tol)))
// with, in the space the points are produced in (texture plane for fills, user space for
// strokes, see stroke.hpp):
//   quadratic: B'' = 2 (P0 - 2 P1 + P2), constant;
//   cubic:     B'' is linear in t, so max|B''| = 6 max(|P0 - 2P1 + P2|, |P1 - 2P2 + P3|);
//   arc c + U cos t + V sin t: |B''(t)| = |U cos t + V sin t| <= sigma_max([U V]).
// An affine map preserves all three forms, so we transform the control points (or the
// centre and axis vectors) first and bound the error where it is measured.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry.hpp"
#include "path.hpp"

namespace areal::packer::svg {

/// Counts flattened points against ParseOptions::max_points; take() throws SvgError when
/// the total would pass the limit, before anything is allocated for them.
class PointBudget {
  public:
    explicit PointBudget(std::uint64_t max_points) : m_max(max_points) {}
    /// `count` is a double so that absurd requests (1e200 segments) compare safely.
    void take(double count, std::uint32_t line);
    std::uint64_t used() const { return m_used; }
    std::uint64_t remaining() const { return m_max - m_used; }
    std::uint64_t limit() const { return m_max; }

  private:
    std::uint64_t m_max;
    std::uint64_t m_used = 0;
};

/// How many uniform steps flatten a curve with second-derivative bound `max_second` to
/// within `tol` (at least 1). Throws through `budget` when the count is unaffordable.
std::uint64_t flatten_steps(double max_second, double tol, PointBudget& budget, std::uint32_t line);

struct FlatPolyline {
    std::vector<Vec2> points;
    /// Per point: true where two source segments meet (or the ends), false inside a curve.
    /// The stroker applies stroke-linejoin at corners and a round join inside curves.
    std::vector<bool> corner;
    bool closed = false;
    /// For a single point (a zero-length dash): the path direction there, for square caps.
    Vec2 zero_length_direction{1, 0};
};

/// Flattens one subpath after mapping it through `m`, within `tol` in the mapped space.
/// Consecutive duplicate points are dropped. Throws SvgError for non-finite coordinates.
FlatPolyline flatten_subpath(const SubPath& s, const Affine& m, double tol, PointBudget& budget,
                             std::uint32_t line);

/// Appends the points of the arc centre + U cos t + V sin t, t in (t0, t0 + dt] (the first
/// point excluded), within `tol`: used for round joins and caps too.
void flatten_arc(Vec2 centre, Vec2 u, Vec2 v, double t0, double dt, double tol, PointBudget& budget,
                 std::uint32_t line, std::vector<Vec2>& out);

}  // namespace areal::packer::svg
