// SPDX-License-Identifier: Apache-2.0
// The vector arithmetic the scenes and the shading share (render/src only).
#pragma once

#include <algorithm>
#include <cmath>

#include "polardot/reference.hpp"

namespace polardot::render {

constexpr double kPi = 3.14159265358979323846;

inline Vec3 operator+(Vec3 a, Vec3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(Vec3 a, Vec3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator*(double s, Vec3 a) {
    return {s * a.x, s * a.y, s * a.z};
}
inline double length(Vec3 a) {
    return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
}
inline Vec3 normalize(Vec3 a) {
    return (1.0 / length(a)) * a;
}

// Polar angles of a unit vector by eq. (4): y = sin a, x = cos a sin b, z = cos a cos b.
struct Polar {
    double alpha, beta;
};
inline Polar to_polar(Vec3 n) {
    return {std::asin(std::clamp(n.y, -1.0, 1.0)), std::atan2(n.x, n.z)};
}
inline Vec3 from_polar(double alpha, double beta) {
    return polar_to_cartesian(alpha, beta);
}
inline double radians(double degrees) {
    return degrees * kPi / 180.0;
}

}  // namespace polardot::render
