// SPDX-License-Identifier: Apache-2.0
// Widths: the two parameters of the bit-exact contract (docs/formats.md).
#pragma once

#include <cstdint>
#include <string>

namespace polardot {

// ANGLE_W: bits of an angle code (code k means 2*pi*k / 2^angle_w).
// COS_W:   bits of a PROM word (a cosine c means c / 2^cos_w).
struct Widths {
    int angle_w = 12;
    int cos_w = 12;

    // Range the golden model supports (int64 holds every intermediate).
    static constexpr int kMinAngleW = 3;
    static constexpr int kMaxAngleW = 24;
    static constexpr int kMinCosW = 2;
    static constexpr int kMaxCosW = 28;

    // Throws std::invalid_argument when outside the supported range.
    void validate() const;

    std::uint32_t angle_codes() const { return std::uint32_t{1} << angle_w; }
    std::uint32_t angle_mask() const { return angle_codes() - 1U; }
    std::uint32_t quarter() const { return std::uint32_t{1} << (angle_w - 2); }  // PROM depth
    std::int64_t one() const { return std::int64_t{1} << cos_w; }  // 1.0 in x 2^-cos_w
    // "a12_c12": the tag used in file names of per-width artefacts.
    std::string tag() const;
};

bool operator==(const Widths& a, const Widths& b);
inline bool operator!=(const Widths& a, const Widths& b) {
    return !(a == b);
}

}  // namespace polardot
