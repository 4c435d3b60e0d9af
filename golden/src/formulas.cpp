// SPDX-License-Identifier: Apache-2.0
#include "polardot/formulas.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "polardot/reference.hpp"

namespace polardot {

const char* formula_name(Formula f) {
    switch (f) {
        case Formula::cartesian:
            return "cart";
        case Formula::kim:
            return "kim";
        case Formula::ikedo:
            return "ikedo";
        case Formula::product_to_sum:
            return "pts";
        case Formula::paper:
            return "paper";
    }
    return "?";
}

const char* formula_equation(Formula f) {
    switch (f) {
        case Formula::cartesian:
            return "(1)";
        case Formula::kim:
            return "(2)";
        case Formula::ikedo:
            return "(3)";
        case Formula::product_to_sum:
            return "(5)";
        case Formula::paper:
            return "(7)";
    }
    return "?";
}

const char* formula_text(Formula f) {
    switch (f) {
        case Formula::cartesian:
            return "Nx Lx + Ny Ly + Nz Lz";
        case Formula::kim:
            return "cos aN cos aL cos(bL - bN) + sin aN sin aL";
        case Formula::ikedo:
            return "cos(aL - aN) + cos aN cos aL [cos(bL - bN) - 1] (corrected)";
        case Formula::product_to_sum:
            return "1/2 (G1 + G2) C + 1/2 (G1 - G2)";
        case Formula::paper:
            return "1/2 (G1 + G2) (C + 1) - G2";
    }
    return "?";
}

FormulaOperations paper_operations(Formula f) {
    // multiplications, shifts, increments, additions, cosines
    switch (f) {
        case Formula::cartesian:
            return {3, 0, 0, 2, 0};
        case Formula::kim:
            return {3, 0, 0, 2, 5};
        case Formula::ikedo:
            return {2, 0, 1, 3, 4};
        case Formula::product_to_sum:
            return {1, 2, 0, 6, 3};
        case Formula::paper:
            return {1, 1, 1, 5, 3};
    }
    return {};
}

std::optional<Formula> parse_formula(const std::string& name) {
    for (Formula f : kFormulas) {
        if (name == formula_name(f)) return f;
    }
    return std::nullopt;
}

std::int32_t quantize_component(int cos_w, double value) {
    const double limit = std::ldexp(1.0, cos_w) - 1.0;
    const double magnitude = std::min(std::round(std::ldexp(std::fabs(value), cos_w)), limit);
    return static_cast<std::int32_t>(value < 0 ? -magnitude : magnitude);
}

namespace {
// floor(d / 2^shift + 1/2): an arithmetic shift after adding half an LSB.
std::int32_t round_shift(std::int64_t d, int shift) {
    return static_cast<std::int32_t>((d + (std::int64_t{1} << (shift - 1))) >> shift);
}
}  // namespace

std::int32_t cartesian_dot(int cos_w, const CartesianVector& n, const CartesianVector& l) {
    const std::int64_t d =
        std::int64_t{n.x} * l.x + std::int64_t{n.y} * l.y + std::int64_t{n.z} * l.z;  // x 2^-2cos_w
    return round_shift(d, cos_w);
}

namespace {
// cos aN cos aL (x 2^-2cos_w) at x 2^-frac: rounded half up to
// frac = cos_w + keep, or exact (frac = 2 cos_w) for kExactProduct and keep = cos_w.
struct Product {
    std::int64_t value;
    int frac;
};
Product narrowed_product(int cos_w, std::int32_t cos_n, std::int32_t cos_l, int keep) {
    const std::int64_t exact = std::int64_t{cos_n} * cos_l;   // x 2^-2cos_w
    if (keep >= cos_w) return {exact, 2 * cos_w};             // kExactProduct too
    return {round_shift(exact, cos_w - keep), cos_w + keep};  // x 2^-(cos_w + keep)
}
}  // namespace

std::int32_t kim_dot(int cos_w, std::int32_t cos_n, std::int32_t cos_l, std::int32_t sin_n,
                     std::int32_t sin_l, std::int32_t c, int product_keep) {
    const std::int64_t mul_s = std::int64_t{sin_n} * sin_l;                     // x 2^-2cos_w
    const Product mul_c = narrowed_product(cos_w, cos_n, cos_l, product_keep);  // x 2^-frac
    const std::int64_t mul_cc = mul_c.value * c;  // x 2^-(mul_c.frac + cos_w)
    // the sum at the finer of the two scales: 2 cos_w (MUL_S) or MUL_CC's
    const int frac = std::max(2 * cos_w, mul_c.frac + cos_w);
    const std::int64_t sum = mul_s * (std::int64_t{1} << (frac - 2 * cos_w)) +
                             mul_cc * (std::int64_t{1} << (frac - mul_c.frac - cos_w));
    return round_shift(sum, frac - cos_w);
}

std::int32_t ikedo_dot(int cos_w, std::int32_t g1, std::int32_t cos_n, std::int32_t cos_l,
                       std::int32_t c, int product_keep) {
    const Product mul_c = narrowed_product(cos_w, cos_n, cos_l, product_keep);  // x 2^-frac
    const std::int64_t sum_c = std::int64_t{c} - (1LL << cos_w);                // x 2^-cos_w
    const std::int64_t mul_e = mul_c.value * sum_c;  // x 2^-(frac + cos_w)
    const int frac = mul_c.frac + cos_w;             // of the sum
    return round_shift(std::int64_t{g1} * (1LL << (frac - cos_w)) + mul_e, frac - cos_w);
}

std::int32_t product_to_sum_dot(int cos_w, std::int32_t g1, std::int32_t g2, std::int32_t c) {
    const std::int64_t sum_s = std::int64_t{g1} + g2;  // x 2^-cos_w
    const std::int64_t sum_f = std::int64_t{g1} - g2;  // x 2^-cos_w
    // 1/2 S C + 1/2 F at x 2^-(2 cos_w + 1): S C, and F moved up cos_w places.
    return round_shift(sum_s * c + sum_f * (1LL << cos_w), cos_w + 1);
}

FormulaModel::FormulaModel(Formula formula, const Widths& widths, int product_keep)
    : formula_(formula), product_keep_(product_keep), table_(widths) {
    if (product_keep != kExactProduct &&
        (!formula_has_product_keep(formula) || product_keep < 2 - widths.cos_w ||
         product_keep > widths.cos_w)) {
        throw std::invalid_argument(
            std::string("FormulaModel: product_keep ") + std::to_string(product_keep) +
            " for formula " + formula_name(formula) + " (" + std::to_string(2 - widths.cos_w) +
            ".." + std::to_string(widths.cos_w) + " for kim and ikedo only)");
    }
    if (formula == Formula::cartesian) {
        cos_.resize(widths.angle_codes());
        sin_.resize(widths.angle_codes());
        for (std::uint32_t a = 0; a < widths.angle_codes(); ++a) {
            cos_[a] = std::cos(code_to_radians(widths, a));
            sin_[a] = std::sin(code_to_radians(widths, a));
        }
        if (widths.angle_w <= 10) {
            const std::uint32_t n = widths.angle_codes();
            cart_.reserve(std::size_t{n} * n);
            for (std::uint32_t a = 0; a < n; ++a) {
                for (std::uint32_t b = 0; b < n; ++b) cart_.push_back(quantized(a, b));
            }
        }
    }
}

CartesianVector FormulaModel::quantized(std::uint32_t alpha, std::uint32_t beta) const {
    const int w = widths().cos_w;
    return {quantize_component(w, cos_[alpha] * sin_[beta]), quantize_component(w, sin_[alpha]),
            quantize_component(w, cos_[alpha] * cos_[beta])};
}

CartesianVector FormulaModel::cartesian(std::uint32_t alpha, std::uint32_t beta) const {
    if (cos_.empty()) throw std::logic_error("FormulaModel::cartesian on a polar formula");
    const std::uint32_t m = widths().angle_mask();
    alpha &= m;
    beta &= m;
    if (!cart_.empty()) return cart_[(std::size_t{alpha} << widths().angle_w) | beta];
    return quantized(alpha, beta);
}

FormulaModel::Lookups FormulaModel::lookup_angles(const AngleVector& v) const {
    const std::uint32_t m = widths().angle_mask();
    const std::uint32_t quarter = widths().quarter();
    switch (formula_) {
        case Formula::kim:  // cos aN, cos aL, sin aN, sin aL, cos(bL - bN)
            return {v.alpha_n, v.alpha_l, (v.alpha_n - quarter) & m, (v.alpha_l - quarter) & m,
                    (v.beta_l - v.beta_n) & m};
        case Formula::ikedo:  // cos(aL - aN), cos aN, cos aL, cos(bL - bN)
            return {(v.alpha_l - v.alpha_n) & m, v.alpha_n, v.alpha_l, (v.beta_l - v.beta_n) & m,
                    0};
        case Formula::product_to_sum:
        case Formula::paper:  // SUM1 (G2), SUM2 (G1), SUM3 (C)
            return {(v.alpha_n + v.alpha_l) & m, (v.alpha_n - v.alpha_l) & m,
                    (v.beta_n - v.beta_l) & m, 0, 0};
        case Formula::cartesian:
            break;
    }
    throw std::logic_error("FormulaModel::lookup_angles on the Cartesian formula");
}

std::int32_t FormulaModel::combine(const std::int32_t* c) const {
    const int w = widths().cos_w;
    switch (formula_) {
        case Formula::kim:
            return kim_dot(w, c[0], c[1], c[2], c[3], c[4], product_keep_);
        case Formula::ikedo:
            return ikedo_dot(w, c[0], c[1], c[2], c[3], product_keep_);
        case Formula::product_to_sum:
            return product_to_sum_dot(w, c[1], c[0], c[2]);
        case Formula::paper:
            return combine_dot(w, c[1], c[0], c[2]);
        case Formula::cartesian:
            break;
    }
    throw std::logic_error("FormulaModel::combine on the Cartesian formula");
}

std::int32_t FormulaModel::dot(const AngleVector& v) const {
    if (formula_ == Formula::cartesian) {
        return cartesian_dot(widths().cos_w, cartesian(v.alpha_n, v.beta_n),
                             cartesian(v.alpha_l, v.beta_l));
    }
    const Lookups angles = lookup_angles(v);
    std::int32_t cos[5] = {};
    const int lookups = formula_lookups(formula_);
    for (int k = 0; k < lookups; ++k) cos[k] = table_.cos(angles[k]);
    return combine(cos);
}

}  // namespace polardot
