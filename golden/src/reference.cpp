// SPDX-License-Identifier: Apache-2.0
#include "polardot/reference.hpp"

#include <cmath>

namespace polardot {

namespace {
constexpr double kPi = 3.141592653589793238462643383279502884;
}

double code_to_radians(const Widths& widths, std::uint32_t code) {
    return 2.0 * kPi * static_cast<double>(code) / static_cast<double>(widths.angle_codes());
}

Vec3 polar_to_cartesian(double alpha, double beta) {
    return {std::cos(alpha) * std::sin(beta), std::sin(alpha), std::cos(alpha) * std::cos(beta)};
}

PolarPair to_radians(const Widths& widths, const AngleVector& v) {
    return {code_to_radians(widths, v.alpha_n), code_to_radians(widths, v.beta_n),
            code_to_radians(widths, v.alpha_l), code_to_radians(widths, v.beta_l)};
}

namespace formula {

double cartesian(const PolarPair& a) {
    const Vec3 n = polar_to_cartesian(a.alpha_n, a.beta_n);
    const Vec3 l = polar_to_cartesian(a.alpha_l, a.beta_l);
    return n.x * l.x + n.y * l.y + n.z * l.z;
}

double kim(const PolarPair& a) {
    // Kim et al. measure alpha from the pole; with elevation the cos and sin
    // factors swap roles.
    return std::sin(a.alpha_n) * std::sin(a.alpha_l) +
           std::cos(a.alpha_n) * std::cos(a.alpha_l) * std::cos(a.beta_l - a.beta_n);
}

double ikedo_printed(const PolarPair& a) {
    return std::cos(a.alpha_n) * (std::cos(a.alpha_l) * (std::cos(a.beta_l - a.beta_n) - 1.0) +
                                  std::cos(a.alpha_l - a.alpha_n));
}

double ikedo_corrected(const PolarPair& a) {
    return std::cos(a.alpha_l - a.alpha_n) +
           std::cos(a.alpha_n) * std::cos(a.alpha_l) * (std::cos(a.beta_l - a.beta_n) - 1.0);
}

double product_to_sum(const PolarPair& a) {
    const double g1 = std::cos(a.alpha_n - a.alpha_l);
    const double g2 = std::cos(a.alpha_n + a.alpha_l);
    return 0.5 * (g1 + g2) * std::cos(a.beta_n - a.beta_l) + 0.5 * (g1 - g2);
}

double paper(const PolarPair& a) {
    const double g1 = std::cos(a.alpha_n - a.alpha_l);
    const double g2 = std::cos(a.alpha_n + a.alpha_l);
    return 0.5 * ((g1 + g2) * (std::cos(a.beta_n - a.beta_l) + 1.0)) - g2;
}

}  // namespace formula

double exact_dot(const Widths& widths, const AngleVector& v) {
    return formula::cartesian(to_radians(widths, v));
}

double error_lsb(const Widths& widths, const AngleVector& v, std::int32_t dot_code) {
    const double value = std::ldexp(static_cast<double>(dot_code), -widths.cos_w);
    return std::ldexp(std::fabs(value - exact_dot(widths, v)), widths.cos_w);
}

ExactTable::ExactTable(const Widths& widths)
    : mask_(widths.angle_mask()), lsb_per_unit_(std::ldexp(1.0, widths.cos_w)) {
    cos_.resize(widths.angle_codes());
    for (std::uint32_t a = 0; a < widths.angle_codes(); ++a) {
        cos_[a] = std::cos(code_to_radians(widths, a));
    }
}

}  // namespace polardot
