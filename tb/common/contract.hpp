// SPDX-License-Identifier: Apache-2.0
// The contract of docs/formats.md written a second time, apart from golden/:
// the table from std::cos, the fold by quadrant, and the dot product in
// plain integer arithmetic with the rounding as a floor division.  The
// tests, the unit lemmas and the vector fuzzer take their expected values
// from here, never from the code they test.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace polardot::contract {

// T[r] = min(round(2^C cos(2 pi r / 2^A)), 2^C - 1).
inline std::int64_t table_word(int angle_w, int cos_w, std::uint32_t r) {
    const double pi = std::acos(-1.0);
    const double x = std::ldexp(std::cos(2.0 * pi * r / std::ldexp(1.0, angle_w)), cos_w);
    return std::min<std::int64_t>(std::llround(x), (std::int64_t{1} << cos_w) - 1);
}

// The quarter-wave table, computed once per width set by its user.
class Table {
public:
    Table(int angle_w, int cos_w) : angle_w_(angle_w), cos_w_(cos_w) {
        const std::uint32_t quarter = std::uint32_t{1} << (angle_w - 2);
        for (std::uint32_t r = 0; r < quarter; ++r) words_.push_back(table_word(angle_w, cos_w, r));
    }
    int angle_w() const { return angle_w_; }
    int cos_w() const { return cos_w_; }
    std::int64_t word(std::uint32_t r) const { return words_.at(r); }

    // The cosine of angle code a: quadrant q = the top two bits, r = the
    // rest, Q = 2^(A-2); T[r] when q is 0 or 2, T[Q - r] when q is 1 or 3
    // (0 when r = 0); negative when q is 1 or 2.
    std::int64_t cosine(std::uint32_t a) const {
        const std::uint32_t quarter = std::uint32_t{1} << (angle_w_ - 2);
        a &= (std::uint32_t{1} << angle_w_) - 1U;
        const std::uint32_t q = a >> (angle_w_ - 2);
        const std::uint32_t r = a & (quarter - 1U);
        std::int64_t mag = 0;
        if (q == 0 || q == 2) {
            mag = word(r);
        } else if (r != 0) {
            mag = word(quarter - r);
        }
        return (q == 1 || q == 2) ? -mag : mag;
    }

private:
    int angle_w_;
    int cos_w_;
    std::vector<std::int64_t> words_;
};

// Every quantity of the contract for one vector of codes.
struct Dot {
    std::int64_t g2, g1, c;  // cos(aN + aL), cos(aN - aL), cos(bN - bL), x 2^-C
    std::int64_t s, i, p, d;  // S = G1 + G2, I = C + 2^C, P = S I, D = P - G2 2^(C+1)
    std::int64_t dot;        // floor(D / 2^(C+1) + 1/2), x 2^-C
};

// floor(n / d) for d > 0, in integers.
inline std::int64_t floor_div(std::int64_t n, std::int64_t d) {
    const std::int64_t q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
}

inline Dot dot(const Table& t, std::uint32_t alpha_n, std::uint32_t beta_n, std::uint32_t alpha_l,
               std::uint32_t beta_l) {
    const std::int64_t one = std::int64_t{1} << t.cos_w();
    Dot r{};
    r.g2 = t.cosine(alpha_n + alpha_l);
    r.g1 = t.cosine(alpha_n - alpha_l);
    r.c = t.cosine(beta_n - beta_l);
    r.s = r.g1 + r.g2;
    r.i = r.c + one;
    r.p = r.s * r.i;
    r.d = r.p - r.g2 * 2 * one;
    // floor(D / 2^(C+1) + 1/2) = floor((2 D + 2^(C+1)) / 2^(C+2))
    r.dot = floor_div(2 * r.d + 2 * one, 4 * one);
    return r;
}

}  // namespace polardot::contract
