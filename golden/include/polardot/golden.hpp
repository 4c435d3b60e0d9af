// SPDX-License-Identifier: Apache-2.0
// The functional golden model of the bit-exact contract (docs/formats.md).
#pragma once

#include <cstdint>

#include "polardot/cos_table.hpp"
#include "polardot/widths.hpp"

namespace polardot {

// Four angle codes, each in [0, 2^angle_w).
struct AngleVector {
    std::uint32_t alpha_n = 0;  // elevation of N
    std::uint32_t beta_n = 0;   // azimuth of N
    std::uint32_t alpha_l = 0;  // elevation of L
    std::uint32_t beta_l = 0;   // azimuth of L
};
bool operator==(const AngleVector& a, const AngleVector& b);

// Every intermediate of one evaluation, named as in Fig. 2.
struct DotSteps {
    std::uint32_t sum1 = 0;  // aN + aL mod 2^angle_w
    std::uint32_t sum2 = 0;  // aN - aL mod 2^angle_w
    std::uint32_t sum3 = 0;  // bN - bL mod 2^angle_w
    std::int32_t g2 = 0;     // cos(sum1), x 2^-cos_w          (RG5)
    std::int32_t g1 = 0;     // cos(sum2), x 2^-cos_w          (RG6)
    std::int32_t c = 0;      // cos(sum3), x 2^-cos_w          (RG7)
    std::int64_t s = 0;      // G1 + G2,   x 2^-cos_w          (SUM4)
    std::int64_t i = 0;      // C + 1,     x 2^-cos_w          (SUM5)
    std::int64_t p = 0;      // S * I,     x 2^-(2 cos_w + 1) after the wired 1/2 (MUL1)
    std::int64_t d = 0;      // P - G2 * 2^(cos_w+1), x 2^-(2 cos_w + 1) (SUM6)
    std::int32_t dot = 0;    // floor(D / 2^(cos_w+1) + 1/2), x 2^-cos_w
};

// The combine arithmetic alone, from the three cosines.
std::int32_t combine_dot(int cos_w, std::int32_t g1, std::int32_t g2, std::int32_t c);

class GoldenModel {
public:
    explicit GoldenModel(const Widths& widths = Widths{});

    const Widths& widths() const { return table_.widths(); }
    const CosTable& table() const { return table_; }

    DotSteps steps(const AngleVector& v) const;
    std::int32_t dot(const AngleVector& v) const {
        const Widths& w = widths();
        const std::uint32_t m = w.angle_mask();
        return combine_dot(w.cos_w, table_.cos((v.alpha_n - v.alpha_l) & m),
                           table_.cos((v.alpha_n + v.alpha_l) & m),
                           table_.cos((v.beta_n - v.beta_l) & m));
    }

    // Throws std::out_of_range when a code does not fit angle_w bits.
    void check_codes(const AngleVector& v) const;

private:
    CosTable table_;
};

inline std::int32_t combine_dot(int cos_w, std::int32_t g1, std::int32_t g2, std::int32_t c) {
    const std::int64_t s = std::int64_t{g1} + g2;                                    // SUM4
    const std::int64_t i = std::int64_t{c} + (std::int64_t{1} << cos_w);             // SUM5
    const std::int64_t p = s * i;                                                    // MUL1
    const std::int64_t d = p - std::int64_t{g2} * (std::int64_t{1} << (cos_w + 1));  // SUM6
    // Arithmetic shift after adding half an LSB: floor, i.e. round half up.
    return static_cast<std::int32_t>((d + (std::int64_t{1} << cos_w)) >> (cos_w + 1));
}

}  // namespace polardot
