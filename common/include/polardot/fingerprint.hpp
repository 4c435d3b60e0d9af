// SPDX-License-Identifier: Apache-2.0
// Fingerprint: one 64-bit word that stands for a stream of results, so that
// two runs (the bench loops, the exhaustive sweep's units, the golden model)
// can be compared without keeping the results.
#pragma once

#include <cstdint>

namespace polardot {

// The fingerprint of a result stream: FNV-1a taken a 32-bit word at a
// time (one multiply a result, so that it costs the golden model's loop
// little).  Equal result streams give equal fingerprints.
class Fingerprint {
public:
    void add(std::int32_t word) {
        hash_ = (hash_ ^ static_cast<std::uint32_t>(word)) * 0x100000001B3ULL;
    }
    std::uint64_t value() const { return hash_; }

private:
    std::uint64_t hash_ = 0xCBF29CE484222325ULL;
};

}  // namespace polardot
