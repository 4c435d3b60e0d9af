// SPDX-License-Identifier: Apache-2.0
#include "polardot/widths.hpp"

#include <stdexcept>

namespace polardot {

void Widths::validate() const {
    if (angle_w < kMinAngleW || angle_w > kMaxAngleW) {
        throw std::invalid_argument("ANGLE_W must be in [" + std::to_string(kMinAngleW) + ", " +
                                    std::to_string(kMaxAngleW) + "], got " +
                                    std::to_string(angle_w));
    }
    if (cos_w < kMinCosW || cos_w > kMaxCosW) {
        throw std::invalid_argument("COS_W must be in [" + std::to_string(kMinCosW) + ", " +
                                    std::to_string(kMaxCosW) + "], got " + std::to_string(cos_w));
    }
}

std::string Widths::tag() const {
    return "a" + std::to_string(angle_w) + "_c" + std::to_string(cos_w);
}

bool operator==(const Widths& a, const Widths& b) {
    return a.angle_w == b.angle_w && a.cos_w == b.cos_w;
}

}  // namespace polardot
