// SPDX-License-Identifier: Apache-2.0
// Bit-exact models of every formula of the cost study (docs/hardware.md):
// (1) Cartesian, (2) Kim et al., (3) Ikedo corrected, (5) product to sum and
// (7) the paper's, each with the PROM1 table of docs/formats.md, exact
// integer arithmetic and one final rounding (round half up), as the RTL
// blocks polardot_cart, polardot_polar (FORMULA 2, 3, 5, 7) and
// polardot_fig2 / polardot_pipe compute them.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "polardot/cos_table.hpp"
#include "polardot/golden.hpp"
#include "polardot/widths.hpp"

namespace polardot {

enum class Formula { cartesian, kim, ikedo, product_to_sum, paper };

inline constexpr std::array<Formula, 5> kFormulas{Formula::cartesian, Formula::kim, Formula::ikedo,
                                                  Formula::product_to_sum, Formula::paper};

// Short names ("cart", "kim", "ikedo", "pts", "paper") and the paper's numbers.
const char* formula_name(Formula f);
const char* formula_equation(Formula f);  // "(1)", "(2)", ...
// The formula as the cost study prints it ("1/2 (G1 + G2) (C + 1) - G2"; (3)
// in its corrected form), in the names of docs/formats.md.
const char* formula_text(Formula f);

// The operations of one result as the paper counts them: it states the
// count of (7) (one multiplication, one wired shift, one increment, five
// additions, three cosines) and the multiplications and trigonometric
// functions of (2) and (3); the other entries are counted from the formulas
// as printed (for (3) its corrected form).  docs/hardware.md puts them
// beside what Yosys finds in each formula's RTL.
struct FormulaOperations {
    int multiplications = 0;
    int shifts = 0;
    int increments = 0;
    int additions = 0;
    int cosines = 0;
};
FormulaOperations paper_operations(Formula f);
std::optional<Formula> parse_formula(const std::string& name);
// Cosine reads per result (0 for Cartesian) and multipliers in the arithmetic.
constexpr int formula_lookups(Formula f) {
    switch (f) {
        case Formula::cartesian:
            return 0;
        case Formula::kim:
            return 5;
        case Formula::ikedo:
            return 4;
        case Formula::product_to_sum:
        case Formula::paper:
            return 3;
    }
    return 0;
}
constexpr int formula_multipliers(Formula f) {
    switch (f) {
        case Formula::cartesian:
        case Formula::kim:
            return 3;
        case Formula::ikedo:
            return 2;
        case Formula::product_to_sum:
        case Formula::paper:
            return 1;
    }
    return 0;
}

// A unit vector as three signed components, (cos_w + 1) bits, x 2^-cos_w:
// each is round(2^cos_w v) with the magnitude saturated at 2^cos_w - 1,
// as PROM1's words are.
struct CartesianVector {
    std::int32_t x = 0, y = 0, z = 0;
};
std::int32_t quantize_component(int cos_w, double value);

// The arithmetic of each formula from its table reads (x 2^-cos_w each).
std::int32_t cartesian_dot(int cos_w, const CartesianVector& n, const CartesianVector& l);
// product_keep: the cheaper variants of (2) and (3) (docs/accuracy.md,
// "Narrower products"): the product cos aN cos aL (x 2^-2cos_w) rounded half
// up to x 2^-(cos_w + product_keep) before it is multiplied again, so that
// the second multiplier is (cos_w + product_keep + 2) x (cos_w + 2) bits
// instead of (2 cos_w + 2) x (cos_w + 2).  kExactProduct (or cos_w) keeps
// it exact, the blocks' arithmetic today.  product_keep may be negative
// (down to 2 - cos_w, a 4-bit product): the product then keeps fewer fraction bits than the
// cosines have.
inline constexpr int kExactProduct = std::numeric_limits<int>::max();
std::int32_t kim_dot(int cos_w, std::int32_t cos_n, std::int32_t cos_l, std::int32_t sin_n,
                     std::int32_t sin_l, std::int32_t c, int product_keep = kExactProduct);
std::int32_t ikedo_dot(int cos_w, std::int32_t g1, std::int32_t cos_n, std::int32_t cos_l,
                       std::int32_t c, int product_keep = kExactProduct);
// Whether a formula has the product that product_keep narrows: (2) and (3).
constexpr bool formula_has_product_keep(Formula f) {
    return f == Formula::kim || f == Formula::ikedo;
}
std::int32_t product_to_sum_dot(int cos_w, std::int32_t g1, std::int32_t g2, std::int32_t c);

class FormulaModel {
public:
    // product_keep: kExactProduct, or 2 - cos_w .. cos_w for (2) and (3) (above);
    // std::invalid_argument otherwise.
    FormulaModel(Formula formula, const Widths& widths, int product_keep = kExactProduct);

    Formula formula() const { return formula_; }
    int product_keep() const { return product_keep_; }
    const Widths& widths() const { return table_.widths(); }

    // The result of the formula's block for four angle codes.  For the
    // Cartesian block the angles are first turned into components
    // (cartesian()), which is what its testbench feeds it.
    std::int32_t dot(const AngleVector& v) const;

    // eq. (4) from angle codes, quantized: (cos a sin b, sin a, cos a cos b).
    CartesianVector cartesian(std::uint32_t alpha, std::uint32_t beta) const;

    // The polar blocks' two halves, in the order of their addr_i and cos_q
    // (rtl/polardot_polar.v): the angle codes looked up (the first
    // formula_lookups() entries), and the arithmetic on the cosines read.
    using Lookups = std::array<std::uint32_t, 5>;
    Lookups lookup_angles(const AngleVector& v) const;
    std::int32_t combine(const std::int32_t* cos) const;
    const CosTable& table() const { return table_; }

private:
    CartesianVector quantized(std::uint32_t alpha, std::uint32_t beta) const;

    Formula formula_;
    int product_keep_;
    CosTable table_;
    std::vector<double> cos_, sin_;  // of every angle code, for the Cartesian components
    std::vector<CartesianVector>
        cart_;  // every (alpha, beta) when ANGLE_W <= 10: index alpha << angle_w | beta
};

}  // namespace polardot
