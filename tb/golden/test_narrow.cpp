// SPDX-License-Identifier: Apache-2.0
// The narrower products of (2) and (3) (docs/accuracy.md, "Narrower
// products"): kim_dot and ikedo_dot at every product_keep against the same
// arithmetic written again here over one common denominator, 2^-3C, with
// the roundings as floor divisions; the exact case equal to the blocks'
// arithmetic; and the accuracy that makes K = -1 for (2) and K = 0 for (3)
// the narrowest within budget A (the exact worst error + 0.5 LSB) at 8/8.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <stdexcept>

#include "polardot/accuracy.hpp"
#include "polardot/formulas.hpp"

using namespace polardot;

namespace {
__extension__ typedef __int128 Wide;  // GCC and Clang: 2^127 covers 2^-3C sums at C <= 14

// floor(n / d) for d > 0.
Wide floor_div(Wide n, Wide d) {
    const Wide q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
}

// round(x / 2^s) half up, s >= 0.
Wide round_half_up(Wide x, int s) {
    if (s == 0) return x;
    return floor_div(2 * x + (Wide{1} << s), Wide{1} << (s + 1));
}

// cos aN cos aL rounded to 2^-(C + K): in units of 2^-(C + K) (K < C), or
// the exact product (K >= C) in units of 2^-2C.
Wide product(int c_w, std::int64_t cn, std::int64_t cl, int keep) {
    return keep >= c_w ? Wide{cn} * cl : round_half_up(Wide{cn} * cl, c_w - keep);
}

// The product in units of 2^-3C times a cosine-scale factor in 2^-C units.
Wide product_times(int c_w, std::int64_t cn, std::int64_t cl, int keep, std::int64_t factor) {
    const int frac = keep >= c_w ? 2 * c_w : c_w + keep;
    return product(c_w, cn, cl, keep) * factor * (Wide{1} << (2 * c_w - frac));
}

// N.L of (2) from its reads, rounded half up from 2^-3C to 2^-C.
std::int64_t kim_expected(int c_w, std::int64_t cn, std::int64_t cl, std::int64_t sn,
                          std::int64_t sl, std::int64_t c, int keep) {
    const Wide sum = Wide{sn} * sl * (Wide{1} << c_w) + product_times(c_w, cn, cl, keep, c);
    return static_cast<std::int64_t>(round_half_up(sum, 2 * c_w));
}

// N.L of (3) corrected: G1 + cos aN cos aL (C - 1).
std::int64_t ikedo_expected(int c_w, std::int64_t g1, std::int64_t cn, std::int64_t cl,
                            std::int64_t c, int keep) {
    const Wide sum = Wide{g1} * (Wide{1} << (2 * c_w)) +
                     product_times(c_w, cn, cl, keep, c - (std::int64_t{1} << c_w));
    return static_cast<std::int64_t>(round_half_up(sum, 2 * c_w));
}

// A cosine read: -(2^C - 1) .. 2^C - 1, with the ends and zero often.
std::int32_t read(std::mt19937_64& rng, int c_w) {
    const std::int32_t top = (1 << c_w) - 1;
    switch (rng() % 8) {
        case 0:
            return top;
        case 1:
            return -top;
        case 2:
            return 0;
        default:
            return static_cast<std::int32_t>(static_cast<std::int64_t>(rng() % (2U * top + 1)) -
                                             top);
    }
}
}  // namespace

TEST_CASE("narrow: kim_dot and ikedo_dot at every product_keep equal the contract written again",
          "[golden]") {
    for (const int c_w : {8, 12, 14}) {
        std::mt19937_64 rng(static_cast<std::uint64_t>(c_w));
        for (int keep = 2 - c_w; keep <= c_w; ++keep) {
            for (int i = 0; i < 4000; ++i) {
                const std::int32_t cn = read(rng, c_w), cl = read(rng, c_w), sn = read(rng, c_w),
                                   sl = read(rng, c_w), c = read(rng, c_w), g1 = read(rng, c_w);
                INFO("C=" << c_w << " K=" << keep << " cn=" << cn << " cl=" << cl << " sn=" << sn
                          << " sl=" << sl << " c=" << c << " g1=" << g1);
                REQUIRE(kim_dot(c_w, cn, cl, sn, sl, c, keep) ==
                        kim_expected(c_w, cn, cl, sn, sl, c, keep));
                REQUIRE(ikedo_dot(c_w, g1, cn, cl, c, keep) ==
                        ikedo_expected(c_w, g1, cn, cl, c, keep));
            }
        }
    }
}

TEST_CASE("narrow: the exact product is the blocks' arithmetic, K = C included", "[golden]") {
    std::mt19937_64 rng(7);
    for (int i = 0; i < 20000; ++i) {
        const std::int32_t cn = read(rng, 12), cl = read(rng, 12), sn = read(rng, 12),
                           sl = read(rng, 12), c = read(rng, 12), g1 = read(rng, 12);
        REQUIRE(kim_dot(12, cn, cl, sn, sl, c) == kim_expected(12, cn, cl, sn, sl, c, 12));
        REQUIRE(kim_dot(12, cn, cl, sn, sl, c, 12) == kim_dot(12, cn, cl, sn, sl, c));
        REQUIRE(ikedo_dot(12, g1, cn, cl, c) == ikedo_expected(12, g1, cn, cl, c, 12));
        REQUIRE(ikedo_dot(12, g1, cn, cl, c, 12) == ikedo_dot(12, g1, cn, cl, c));
    }
}

TEST_CASE("narrow: product_keep only for (2) and (3), from 2 - COS_W to COS_W", "[golden]") {
    const Widths w{12, 12};
    CHECK_NOTHROW(FormulaModel(Formula::kim, w, -10));
    CHECK_NOTHROW(FormulaModel(Formula::ikedo, w, 12));
    CHECK_THROWS_AS(FormulaModel(Formula::kim, w, -11), std::invalid_argument);
    CHECK_THROWS_AS(FormulaModel(Formula::ikedo, w, 13), std::invalid_argument);
    CHECK_THROWS_AS(FormulaModel(Formula::paper, w, 0), std::invalid_argument);
    CHECK_THROWS_AS(FormulaModel(Formula::product_to_sum, w, 0), std::invalid_argument);
    CHECK_THROWS_AS(FormulaModel(Formula::cartesian, w, 0), std::invalid_argument);
}

TEST_CASE("narrow: at 8/8, K = -1 for (2) and K = 0 for (3) are the narrowest within budget A",
          "[golden]") {
    const Widths w{8, 8};
    struct Case {
        Formula formula;
        int narrowest;
    };
    for (const Case& k : {Case{Formula::kim, -1}, Case{Formula::ikedo, 0}}) {
        const double exact = sweep_formula_exhaustive(k.formula, w, 2).worst_lsb;
        const double at = sweep_formula_exhaustive(k.formula, w, 2, k.narrowest).worst_lsb;
        const double below = sweep_formula_exhaustive(k.formula, w, 2, k.narrowest - 1).worst_lsb;
        INFO(formula_name(k.formula) << ": exact " << exact << ", K=" << k.narrowest << " " << at
                                     << ", K=" << k.narrowest - 1 << " " << below << " LSB");
        CHECK(at <= exact + 0.5 + 1e-9);
        CHECK(below > exact + 0.5 + 1e-9);
    }
}
