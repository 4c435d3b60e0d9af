// SPDX-License-Identifier: Apache-2.0
// Double-precision references: the exact dot product of quantized angles, and
// the formulas of the paper and its references, in real arithmetic.
#pragma once

#include <vector>

#include "polardot/golden.hpp"
#include "polardot/widths.hpp"

namespace polardot {

// Radians of an angle code: 2*pi*code / 2^angle_w.
double code_to_radians(const Widths& widths, std::uint32_t code);

// Unit vector of eq. (4): x = cos a sin b, y = sin a, z = cos a cos b.
struct Vec3 {
    double x, y, z;
};
Vec3 polar_to_cartesian(double alpha, double beta);

// Angles in radians.
struct PolarPair {
    double alpha_n, beta_n, alpha_l, beta_l;
};
PolarPair to_radians(const Widths& widths, const AngleVector& v);

namespace formula {
double cartesian(const PolarPair& a);        // (1) Nx Lx + Ny Ly + Nz Lz
double kim(const PolarPair& a);              // (2) in the elevation convention
double ikedo_printed(const PolarPair& a);    // (3) as printed: not an identity
double ikedo_corrected(const PolarPair& a);  // (3) corrected
double product_to_sum(const PolarPair& a);   // (5)
double paper(const PolarPair& a);            // (7)
}  // namespace formula

// The exact dot product of the quantized angles (in real units, not LSB).
double exact_dot(const Widths& widths, const AngleVector& v);

// |dot / 2^cos_w - exact| in LSB (units of 2^-cos_w).
double error_lsb(const Widths& widths, const AngleVector& v, std::int32_t dot_code);

// The exact dot product from a table of double-precision cosines of every
// code, by eq. (5) in real arithmetic: a few flops a vector, within 1e-15 of
// exact_dot().  For sweeps over billions of vectors.
class ExactTable {
public:
    explicit ExactTable(const Widths& widths);
    double dot(const AngleVector& v) const {
        const double g1 = cos_[(v.alpha_n - v.alpha_l) & mask_];
        const double g2 = cos_[(v.alpha_n + v.alpha_l) & mask_];
        const double c = cos_[(v.beta_n - v.beta_l) & mask_];
        return 0.5 * (g1 + g2) * c + 0.5 * (g1 - g2);
    }
    // Error of a result code in LSB.
    double error_lsb(const AngleVector& v, std::int32_t dot_code) const {
        const double e = static_cast<double>(dot_code) - lsb_per_unit_ * dot(v);
        return e < 0 ? -e : e;
    }

private:
    std::uint32_t mask_;
    double lsb_per_unit_;
    std::vector<double> cos_;
};

}  // namespace polardot
