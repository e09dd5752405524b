#include <areal/packer/colour.hpp>

#include <cmath>

namespace areal::packer {

double srgb_eotf(double e) noexcept {
    const double a = std::fabs(e);
    const double l = a <= 0.04045 ? a / 12.92 : std::pow((a + 0.055) / 1.055, 2.4);
    return e < 0 ? -l : l;
}

double srgb_oetf(double l) noexcept {
    const double a = std::fabs(l);
    const double e = a <= 0.0031308 ? a * 12.92 : 1.055 * std::pow(a, 1.0 / 2.4) - 0.055;
    return l < 0 ? -e : e;
}

}  // namespace areal::packer
