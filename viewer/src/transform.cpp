#include "transform.hpp"

#include <areal/view/camera.hpp>

#include <cmath>
#include <stdexcept>

namespace areal::view {

namespace {

using M3 = double[3][3];

void multiply(const M3 a, const M3 b, M3 out) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double s = 0;
            for (int k = 0; k < 3; ++k) s += a[i][k] * b[k][j];
            out[i][j] = s;
        }
}

void copy(const M3 from, M3 to) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) to[i][j] = from[i][j];
}

/// Left-multiplies m by the rotation of `deg` degrees about axis `axis` (0 x, 1 y, 2 z).
void rotate(M3 m, int axis, double deg) {
    const double r = deg * PI / 180.0, c = std::cos(r), s = std::sin(r);
    M3 rot = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    rot[i][i] = c, rot[i][j] = -s, rot[j][i] = s, rot[j][j] = c;
    M3 out;
    multiply(rot, m, out);
    copy(out, m);
}

}  // namespace

Affine3 Affine3::compose(Vec3 scale, Vec3 rotate_deg, Vec3 translate) {
    Affine3 a;
    a.l[0][0] = scale.x, a.l[1][1] = scale.y, a.l[2][2] = scale.z;
    rotate(a.l, 0, rotate_deg.x);
    rotate(a.l, 1, rotate_deg.y);
    rotate(a.l, 2, rotate_deg.z);
    a.t = translate;
    return a;
}

Affine3 Affine3::inverse() const {
    const double det = l[0][0] * (l[1][1] * l[2][2] - l[1][2] * l[2][1]) -
                       l[0][1] * (l[1][0] * l[2][2] - l[1][2] * l[2][0]) +
                       l[0][2] * (l[1][0] * l[2][1] - l[1][1] * l[2][0]);
    if (!(std::fabs(det) > 1e-300) || !std::isfinite(det))
        throw std::invalid_argument("the transform is singular (a zero scale?)");
    Affine3 inv;
    const double k = 1.0 / det;
    inv.l[0][0] = (l[1][1] * l[2][2] - l[1][2] * l[2][1]) * k;
    inv.l[0][1] = (l[0][2] * l[2][1] - l[0][1] * l[2][2]) * k;
    inv.l[0][2] = (l[0][1] * l[1][2] - l[0][2] * l[1][1]) * k;
    inv.l[1][0] = (l[1][2] * l[2][0] - l[1][0] * l[2][2]) * k;
    inv.l[1][1] = (l[0][0] * l[2][2] - l[0][2] * l[2][0]) * k;
    inv.l[1][2] = (l[0][2] * l[1][0] - l[0][0] * l[1][2]) * k;
    inv.l[2][0] = (l[1][0] * l[2][1] - l[1][1] * l[2][0]) * k;
    inv.l[2][1] = (l[0][1] * l[2][0] - l[0][0] * l[2][1]) * k;
    inv.l[2][2] = (l[0][0] * l[1][1] - l[0][1] * l[1][0]) * k;
    inv.t = -inv.linear(t);
    return inv;
}

Affine2 Affine2::compose(double su, double sv, double rotate_deg, double offset_u,
                         double offset_v) {
    const double r = rotate_deg * PI / 180.0, c = std::cos(r), s = std::sin(r);
    Affine2 f;
    f.a = c * su, f.b = -s * sv, f.c = s * su, f.d = c * sv;
    f.ox = offset_u, f.oy = offset_v;
    return f;
}

double Affine2::area_scale() const { return std::fabs(a * d - b * c); }

}  // namespace areal::view
