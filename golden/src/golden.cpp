// SPDX-License-Identifier: Apache-2.0
#include "polardot/golden.hpp"

#include <stdexcept>
#include <string>

namespace polardot {

bool operator==(const AngleVector& a, const AngleVector& b) {
    return a.alpha_n == b.alpha_n && a.beta_n == b.beta_n && a.alpha_l == b.alpha_l &&
           a.beta_l == b.beta_l;
}

GoldenModel::GoldenModel(const Widths& widths) : table_(widths) {}

void GoldenModel::check_codes(const AngleVector& v) const {
    const std::uint32_t n = widths().angle_codes();
    const std::uint32_t codes[4] = {v.alpha_n, v.beta_n, v.alpha_l, v.beta_l};
    for (std::uint32_t code : codes) {
        if (code >= n) {
            throw std::out_of_range("angle code " + std::to_string(code) + " does not fit " +
                                    std::to_string(widths().angle_w) + " bits");
        }
    }
}

DotSteps GoldenModel::steps(const AngleVector& v) const {
    const Widths& w = widths();
    const std::uint32_t m = w.angle_mask();
    DotSteps s;
    s.sum1 = (v.alpha_n + v.alpha_l) & m;
    s.sum2 = (v.alpha_n - v.alpha_l) & m;
    s.sum3 = (v.beta_n - v.beta_l) & m;
    s.g2 = table_.cos(s.sum1);
    s.g1 = table_.cos(s.sum2);
    s.c = table_.cos(s.sum3);
    s.s = std::int64_t{s.g1} + s.g2;
    s.i = std::int64_t{s.c} + w.one();
    s.p = s.s * s.i;
    s.d = s.p - std::int64_t{s.g2} * (w.one() << 1);
    const std::int64_t dot = (s.d + w.one()) >> (w.cos_w + 1);
    // The result is a (cos_w + 2)-bit signed integer; real cosines keep it
    // within +-(1 + 2 LSB), so this never fires on table values.
    const std::int64_t limit = w.one() << 1;
    if (dot < -limit || dot >= limit) {
        throw std::logic_error("dot does not fit COS_W + 2 bits");
    }
    s.dot = static_cast<std::int32_t>(dot);
    return s;
}

}  // namespace polardot
