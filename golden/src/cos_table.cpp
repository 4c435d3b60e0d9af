// SPDX-License-Identifier: Apache-2.0
#include "polardot/cos_table.hpp"

#include <cmath>
#include <stdexcept>

namespace polardot {

std::uint32_t table_word(const Widths& widths, std::uint32_t r) {
    widths.validate();
    if (r >= widths.quarter()) {
        throw std::out_of_range("table_word: r = " + std::to_string(r) +
                                " is past the quarter wave");
    }
    // long double keeps every product of the default widths far from a tie.
    const long double pi = 3.141592653589793238462643383279502884L;
    const long double angle =
        2.0L * pi * static_cast<long double>(r) / static_cast<long double>(widths.angle_codes());
    const long double scaled = std::ldexp(std::cos(angle), widths.cos_w);
    const long long rounded = std::llround(scaled);  // half away from zero; never a tie here
    const long long max_word = (1LL << widths.cos_w) - 1;
    return static_cast<std::uint32_t>(rounded > max_word ? max_word : rounded);
}

CosTable::CosTable(const Widths& widths) : widths_(widths) {
    widths_.validate();
    words_.resize(widths_.quarter());
    for (std::uint32_t r = 0; r < widths_.quarter(); ++r) words_[r] = table_word(widths_, r);
}

}  // namespace polardot
