// SPDX-License-Identifier: Apache-2.0
// Reading Verilated values: a port or register as a signed integer
// (sign_extend) and a field of a packed vector (verilated_bits), for the
// adapters, the probes and the loops that read a block's pins.
#pragma once

#include <cstddef>
#include <cstdint>

#include "verilated.h"

namespace polardot::sim {

// Sign-extend the low `bits` bits of a Verilated value.
inline std::int32_t sign_extend(std::uint64_t value, int bits) {
    const std::uint64_t m = std::uint64_t{1} << (bits - 1);
    const std::uint64_t v = value & ((std::uint64_t{1} << bits) - 1);
    return static_cast<std::int32_t>(static_cast<std::int64_t>(v ^ m) -
                                     static_cast<std::int64_t>(m));
}

// Bits [lo, lo + width) of a Verilated value: a QData, or a VlWide.
inline std::uint64_t verilated_bits(std::uint64_t v, int lo, int width) {
    return (v >> lo) & ((std::uint64_t{1} << width) - 1U);
}
template <std::size_t Words>
std::uint64_t verilated_bits(const VlWide<Words>& v, int lo, int width) {
    std::uint64_t r = 0;
    for (int b = 0; b < width; ++b) {
        const int i = lo + b;
        r |= static_cast<std::uint64_t>((v[static_cast<std::size_t>(i / 32)] >> (i % 32)) & 1U)
             << b;
    }
    return r;
}

}  // namespace polardot::sim
