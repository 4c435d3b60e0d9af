// SPDX-License-Identifier: Apache-2.0
#include "polardot/angles.hpp"

#include <cmath>

namespace polardot {

std::optional<std::uint32_t> angle_to_code(const Widths& widths, double value, AngleUnit unit) {
    if (!std::isfinite(value)) return std::nullopt;
    const double codes = static_cast<double>(widths.angle_codes());
    double scaled = value;
    switch (unit) {
        case AngleUnit::code:
            scaled = value;
            break;
        case AngleUnit::degrees:
            scaled = value / 360.0 * codes;
            break;
        case AngleUnit::radians:
            scaled = value / (2.0 * 3.141592653589793238462643383279502884) * codes;
            break;
    }
    // Beyond 2^53 a double no longer tells neighbouring codes apart.
    if (!(std::fabs(scaled) < 9007199254740992.0)) return std::nullopt;
    const double rounded = std::round(scaled);  // half away from zero
    const long long whole = static_cast<long long>(rounded);
    const long long n = static_cast<long long>(widths.angle_codes());
    long long wrapped = whole % n;
    if (wrapped < 0) wrapped += n;
    return static_cast<std::uint32_t>(wrapped);
}

}  // namespace polardot
