// SPDX-License-Identifier: Apache-2.0
// The PROM1 quarter-wave cosine table and the quadrant fold (docs/formats.md).
#pragma once

#include <cstdint>
#include <vector>

#include "polardot/widths.hpp"

namespace polardot {

// The one generator function: word r of PROM1,
//   T[r] = min(round(2^cos_w * cos(2*pi*r / 2^angle_w)), 2^cos_w - 1).
// Both the golden model and the PROM generator (polardot-prom) use it.
std::uint32_t table_word(const Widths& widths, std::uint32_t r);

// The fold of an angle code onto the quarter-wave table, as the RTL does it.
struct CosFold {
    std::uint32_t address;  // PROM1 word read: r, or (Q - r) mod Q in odd quadrants
    bool zero;              // odd quadrant with r == 0: cos is exactly 0
    bool negative;          // second or third quadrant
};
CosFold fold_angle(const Widths& widths, std::uint32_t angle_code);

class CosTable {
public:
    explicit CosTable(const Widths& widths);

    const Widths& widths() const { return widths_; }
    const std::vector<std::uint32_t>& words() const { return words_; }

    // Signed cosine of an angle code, (cos_w + 1) bits, x 2^-cos_w.
    std::int32_t cos(std::uint32_t angle_code) const {
        const CosFold f = fold_angle(widths_, angle_code);
        const std::int32_t magnitude = f.zero ? 0 : static_cast<std::int32_t>(words_[f.address]);
        return f.negative ? -magnitude : magnitude;
    }

private:
    Widths widths_;
    std::vector<std::uint32_t> words_;
};

inline CosFold fold_angle(const Widths& widths, std::uint32_t angle_code) {
    const std::uint32_t code = angle_code & widths.angle_mask();
    const std::uint32_t quadrant = code >> (widths.angle_w - 2);
    const std::uint32_t q_mask = widths.quarter() - 1U;
    const std::uint32_t r = code & q_mask;
    const bool odd = (quadrant & 1U) != 0;
    CosFold f{};
    f.address = odd ? ((widths.quarter() - r) & q_mask) : r;
    f.zero = odd && r == 0;
    f.negative = quadrant == 1 || quadrant == 2;
    return f;
}

}  // namespace polardot
