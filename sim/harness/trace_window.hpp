// SPDX-License-Identifier: Apache-2.0
// The clocks a waveform dump covers: [from_clock, to_clock).
#pragma once

#include <cstdint>
#include <limits>

namespace polardot::sim {

struct TraceWindow {
    std::uint64_t from_clock = 0;
    std::uint64_t to_clock = std::numeric_limits<std::uint64_t>::max();  // exclusive
};

}  // namespace polardot::sim
