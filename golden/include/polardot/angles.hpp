// SPDX-License-Identifier: Apache-2.0
// Angle codes from degrees and radians (docs/formats.md, "Angles").
#pragma once

#include <cstdint>
#include <optional>

#include "polardot/widths.hpp"

namespace polardot {

enum class AngleUnit { code, degrees, radians };

// code = round-half-away-from-zero(value / full_turn * 2^angle_w) mod 2^angle_w.
// Returns nullopt for NaN, infinity, or a value too large to scale exactly.
std::optional<std::uint32_t> angle_to_code(const Widths& widths, double value, AngleUnit unit);

}  // namespace polardot
