// SPDX-License-Identifier: Apache-2.0
// Checks shared by the RTL tests that drive a block with run_stream().
#pragma once

#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "harness/stream.hpp"

namespace polardot::tb {

// Stream options with the seed, and a context that every failure prints
// with the command that replays it.
inline sim::StreamOptions seeded_options(std::uint64_t seed, const std::string& what) {
    sim::StreamOptions o;
    o.seed = seed;
    o.context = what + ", seed " + std::to_string(seed) +
                " (replay: POLARDOT_SEED=" + std::to_string(seed) + ")";
    return o;
}

// Every result matched, every register matched its cycle model (when one
// ran), the handshakes held, one result per vector not lost to a reset.
inline void require_clean(const sim::StreamReport& r) {
    std::string failures;
    for (const auto& f : r.failures) failures += f + "\n";
    INFO(failures);
    REQUIRE(r.mismatches == 0);
    REQUIRE(r.cycle_mismatches == 0);
    REQUIRE(r.protocol_errors == 0);
    REQUIRE(r.spurious == 0);
    REQUIRE(r.lost == 0);
    REQUIRE(r.results == r.vectors - r.dropped_by_reset);
}

}  // namespace polardot::tb
