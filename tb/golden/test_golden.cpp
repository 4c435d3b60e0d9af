// SPDX-License-Identifier: Apache-2.0
// Unit tests of the golden pieces: table, fold, combine, rounding, the
// reference formulas (with the Ikedo erratum) and the accuracy bound.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

#include "polardot/accuracy.hpp"
#include "polardot/angles.hpp"
#include "polardot/cos_table.hpp"
#include "polardot/fig2_cycle_model.hpp"
#include "polardot/golden.hpp"
#include "polardot/reference.hpp"
#include "vectors/stimulus.hpp"
#include "contract.hpp"
#include "tb_common.hpp"

using namespace polardot;

namespace {
constexpr double kPi = 3.141592653589793238462643383279502884;
const Widths kSets[] = {{12, 12}, {8, 8}, {10, 14}, {10, 12}, {6, 9}};
}  // namespace

TEST_CASE("table words are round(2^COS_W cos) with cos 0 saturated", "[golden]") {
    for (const Widths& w : kSets) {
        CAPTURE(w.angle_w, w.cos_w);
        const CosTable t(w);
        REQUIRE(t.words().size() == w.quarter());
        REQUIRE(t.words()[0] == (1U << w.cos_w) - 1U);  // saturated
        for (std::uint32_t r = 1; r < w.quarter(); ++r) {
            const double exact = std::ldexp(std::cos(2.0 * kPi * r / w.angle_codes()), w.cos_w);
            CAPTURE(r, exact, t.words()[r]);
            const bool saturated = exact >= static_cast<double>(w.one()) - 0.5;
            REQUIRE(t.words()[r] == (saturated ? w.one() - 1 : std::llround(exact)));
            REQUIRE(std::fabs(exact - t.words()[r]) <= (saturated ? 1.0 : 0.5));
            // No word sits on a rounding tie, so any correct model agrees.
            REQUIRE(std::fabs(std::fabs(exact - std::floor(exact)) - 0.5) > 1e-6);
        }
        // Monotone decreasing over the quarter wave.
        for (std::uint32_t r = 1; r < w.quarter(); ++r) REQUIRE(t.words()[r] <= t.words()[r - 1]);
    }
}

TEST_CASE("table: known words at 12/12", "[golden]") {
    const CosTable t(Widths{12, 12});
    CHECK(t.words().size() == 1024);
    CHECK(t.words()[0] == 4095);    // cos 0 = 4096 saturates
    CHECK(t.words()[512] == 2896);  // cos 45 deg = 2896.309
    CHECK(t.words()[1023] == 6);    // cos(90 deg - 1 step) = 6.283
    CHECK(t.words()[341] == 3548);  // cos 29.97 deg = 3548.287
    CHECK(t.words()[683] == 2046);  // cos 60.03 deg = 2046.186
}

TEST_CASE("fold: cos of every code against std::cos, within the table error", "[golden]") {
    for (const Widths& w : kSets) {
        CAPTURE(w.angle_w, w.cos_w);
        const CosTable t(w);
        for (std::uint32_t a = 0; a < w.angle_codes(); ++a) {
            const double exact = std::ldexp(std::cos(2.0 * kPi * a / w.angle_codes()), w.cos_w);
            CAPTURE(a);
            // Near 0 and half a turn the word saturates: up to 1 LSB short.
            const bool saturated = std::fabs(exact) >= static_cast<double>(w.one()) - 0.5;
            REQUIRE(std::fabs(t.cos(a) - exact) <= (saturated ? 1.0 : 0.5));
        }
    }
}

TEST_CASE("fold: symmetries cos(-a) = cos(a), cos(a + half) = -cos(a), quarter turns are 0", "[golden]") {
    for (const Widths& w : kSets) {
        CAPTURE(w.angle_w, w.cos_w);
        const CosTable t(w);
        const std::uint32_t m = w.angle_mask();
        const std::uint32_t half = w.angle_codes() / 2;
        for (std::uint32_t a = 0; a < w.angle_codes(); ++a) {
            CAPTURE(a);
            REQUIRE(t.cos((0U - a) & m) == t.cos(a));
            REQUIRE(t.cos((a + half) & m) == -t.cos(a));
            // cos(quarter - a) is the sine table read backwards: same words.
            const std::uint32_t q = w.quarter();
            if (a % q != 0) {
                REQUIRE(std::abs(t.cos((q - a) & m)) == std::abs(t.cos((q + a) & m)));
            }
        }
        REQUIRE(t.cos(w.quarter()) == 0);
        REQUIRE(t.cos(3 * w.quarter()) == 0);
        REQUIRE(t.cos(0) == static_cast<std::int32_t>(w.one() - 1));
        REQUIRE(t.cos(half) == -static_cast<std::int32_t>(w.one() - 1));
    }
}

TEST_CASE("fold: address, zero and sign per quadrant", "[golden]") {
    const Widths w{12, 12};
    CHECK(fold_angle(w, 0).address == 0);
    CHECK_FALSE(fold_angle(w, 0).negative);
    CHECK(fold_angle(w, 1024).zero);  // 90 deg
    CHECK(fold_angle(w, 1025).address == 1023);
    CHECK(fold_angle(w, 1025).negative);
    CHECK(fold_angle(w, 2048).address == 0);  // 180 deg
    CHECK(fold_angle(w, 2048).negative);
    CHECK(fold_angle(w, 3072).zero);  // 270 deg
    CHECK_FALSE(fold_angle(w, 4095).negative);
    CHECK(fold_angle(w, 4095).address == 1);
}

TEST_CASE("combine: known values and round half up", "[golden]") {
    // N = L = (0, 0): G1 = G2 = C = 4095 -> 4094 (the 2 LSB worst case).
    CHECK(combine_dot(12, 4095, 4095, 4095) == 4094);
    // All cosines zero: N.L = 1/2 * 0 * 1 - 0 = 0.
    CHECK(combine_dot(12, 0, 0, 0) == 0);
    // G1 = 1, G2 = 0, C = 0: D = 1 * 4096 = 4096 = exactly half an LSB -> rounds up to 1.
    CHECK(combine_dot(12, 1, 0, 0) == 1);
    // G1 = -1, G2 = 0, C = 0: D = -4096, -1/2 LSB rounds up to 0.
    CHECK(combine_dot(12, -1, 0, 0) == 0);
    // G1 = 0, G2 = 1, C = 0: D = 4096 - 8192 = -4096, -1/2 LSB rounds up to 0.
    CHECK(combine_dot(12, 0, 1, 0) == 0);
    // G2 = 2: D = 8192 - 16384 = -8192, floor(-1 + 1/2) = -1; G2 = 3: D = -12288,
    // floor(-1.5 + 1/2) = -1.
    CHECK(combine_dot(12, 0, 2, 0) == -1);
    CHECK(combine_dot(12, 0, 3, 0) == -1);
    // Opposite vectors at the equator: G1 = G2 = 4095, C = -4095: S = 8190, I = 1,
    // D = 8190 - 4095 * 8192 = -33538050, floor(-4094.0002 + 1/2) = -4094.
    CHECK(combine_dot(12, 4095, 4095, -4095) == -4094);
}

TEST_CASE("golden: steps and dot() equal the contract written again (tb/common/contract.hpp)",
          "[golden]") {
    for (const Widths& w : kSets) {
        CAPTURE(w.angle_w, w.cos_w);
        const GoldenModel g(w);
        const contract::Table table(w.angle_w, w.cos_w);
        const std::uint64_t seed = tb::test_seed(11);
        sim::RandomVectors gen(w, seed);
        for (int i = 0; i < 20000; ++i) {
            const AngleVector v = gen.next();
            const DotSteps s = g.steps(v);
            const contract::Dot want = contract::dot(table, v.alpha_n, v.beta_n, v.alpha_l, v.beta_l);
            CAPTURE(seed, v.alpha_n, v.beta_n, v.alpha_l, v.beta_l);
            REQUIRE(s.g2 == want.g2);
            REQUIRE(s.g1 == want.g1);
            REQUIRE(s.c == want.c);
            REQUIRE(s.s == want.s);
            REQUIRE(s.i == want.i);
            REQUIRE(s.p == want.p);
            REQUIRE(s.d == want.d);
            REQUIRE(s.dot == want.dot);
            REQUIRE(g.dot(v) == want.dot);
        }
    }
}

TEST_CASE(
    "reference formulas: (2) Kim, corrected (3), (5) and (7) equal (1); printed (3) does not", "[golden]") {
    const std::uint64_t seed = tb::test_seed(5);
    sim::RandomVectors gen(Widths{12, 12}, seed);
    for (int i = 0; i < 100000; ++i) {
        const PolarPair a = to_radians(Widths{12, 12}, gen.next());
        const double ref = formula::cartesian(a);
        REQUIRE(formula::kim(a) == Approx(ref).margin(1e-12));
        REQUIRE(formula::ikedo_corrected(a) == Approx(ref).margin(1e-12));
        REQUIRE(formula::product_to_sum(a) == Approx(ref).margin(1e-12));
        REQUIRE(formula::paper(a) == Approx(ref).margin(1e-12));
    }
}

TEST_CASE("Ikedo erratum: (3) as printed gives 0.707 for N = L at 45 degrees elevation", "[golden]") {
    const double deg = kPi / 180.0;
    const PolarPair same{45 * deg, 30 * deg, 45 * deg, 30 * deg};
    CHECK(formula::cartesian(same) == Approx(1.0).margin(1e-15));
    CHECK(formula::ikedo_corrected(same) == Approx(1.0).margin(1e-15));
    CHECK(formula::ikedo_printed(same) == Approx(std::sqrt(0.5)).margin(1e-15));
    // The printed form is wrong almost everywhere, not just there.
    // N at 60 degrees elevation, L at the horizon, same azimuth: 0.25, not 0.5.
    const PolarPair other{60 * deg, 0.0, 0.0, 0.0};
    CHECK(formula::cartesian(other) == Approx(0.5).margin(1e-15));
    CHECK(formula::ikedo_printed(other) == Approx(0.25).margin(1e-15));
}

TEST_CASE("angle conversion: degrees and radians round half away from zero, then wrap", "[golden]") {
    const Widths w{12, 12};
    CHECK(*angle_to_code(w, 0.0, AngleUnit::degrees) == 0);
    CHECK(*angle_to_code(w, 90.0, AngleUnit::degrees) == 1024);
    CHECK(*angle_to_code(w, 360.0, AngleUnit::degrees) == 0);
    CHECK(*angle_to_code(w, -90.0, AngleUnit::degrees) == 3072);
    CHECK(*angle_to_code(w, 720.0 + 45.0, AngleUnit::degrees) == 512);
    // Half a code: 360/4096/2 degrees rounds away from zero, both signs.
    const double half_code_deg = 360.0 / 4096.0 / 2.0;
    CHECK(*angle_to_code(w, half_code_deg, AngleUnit::degrees) == 1);
    CHECK(*angle_to_code(w, -half_code_deg, AngleUnit::degrees) == 4095);
    CHECK(*angle_to_code(w, kPi, AngleUnit::radians) == 2048);
    CHECK(*angle_to_code(w, -kPi / 2, AngleUnit::radians) == 3072);
    CHECK(*angle_to_code(w, 4097.0, AngleUnit::code) == 1);
    CHECK_FALSE(angle_to_code(w, std::nan(""), AngleUnit::degrees));
    CHECK_FALSE(angle_to_code(w, INFINITY, AngleUnit::radians));
    CHECK_FALSE(angle_to_code(w, 1e300, AngleUnit::degrees));
}

// The accuracy bound of docs/accuracy.md: |error| <= 2 + 2^-COS_W LSB in
// theory; the worst case met is exactly 2 LSB (N = L on the equator).
// The result depends only on (alpha_n, alpha_l, beta_n - beta_l), so
// beta_l = 0 covers every distinct input.
namespace {
struct BoundResult {
    double worst = 0.0;
    AngleVector at{};
    double rms = 0.0;
};
BoundResult sweep_error(const Widths& w) {
    const GoldenModel g(w);
    BoundResult r;
    double sum_sq = 0.0;
    std::uint64_t n = 0;
    const std::uint32_t codes = w.angle_codes();
    for (std::uint32_t an = 0; an < codes; ++an) {
        for (std::uint32_t al = 0; al < codes; ++al) {
            for (std::uint32_t bn = 0; bn < codes; ++bn) {
                const AngleVector v{an, bn, al, 0};
                const double e = error_lsb(w, v, g.dot(v));
                sum_sq += e * e;
                ++n;
                if (e > r.worst) {
                    r.worst = e;
                    r.at = v;
                }
            }
        }
    }
    r.rms = std::sqrt(sum_sq / static_cast<double>(n));
    return r;
}
}  // namespace

TEST_CASE("accuracy: exhaustive at 8/8 within 2 LSB, and the bound is attained", "[golden]") {
    const Widths w{8, 8};
    const BoundResult r = sweep_error(w);
    INFO("worst " << r.worst << " LSB at " << r.at.alpha_n << "," << r.at.beta_n << ","
                  << r.at.alpha_l << "," << r.at.beta_l << ", rms " << r.rms);
    CHECK(r.worst <= 2.0 + 1e-9);
    CHECK(r.worst >= 2.0 - 1e-9);  // N = L on the equator: 2 LSB exactly
    CHECK(r.rms < 0.5);
}

TEST_CASE("accuracy: the library sweep agrees with the independent one at 8/8 and 6/9", "[golden]") {
    for (const Widths& w : {Widths{8, 8}, Widths{6, 9}}) {
        CAPTURE(w.angle_w, w.cos_w);
        const BoundResult mine = sweep_error(w);
        const AccuracyResult lib = sweep_exhaustive(w, 2);
        CHECK(lib.vectors == (std::uint64_t{1} << (3 * w.angle_w)));
        CHECK(lib.worst_lsb == Approx(mine.worst).margin(1e-9));
        CHECK(lib.rms_lsb() == Approx(mine.rms).margin(1e-9));
        CHECK(mine.worst <= 2.0 + 1e-9);
    }
}

TEST_CASE("accuracy: the fast exact reference equals the Cartesian one", "[golden]") {
    for (const Widths& w : kSets) {
        const ExactTable t(w);
        sim::RandomVectors gen(w, 3);
        for (int i = 0; i < 100000; ++i) {
            const AngleVector v = gen.next();
            REQUIRE(t.dot(v) == Approx(exact_dot(w, v)).margin(1e-14));
        }
    }
}

TEST_CASE("accuracy: saturated codes are exactly the reads with more than 1/2 LSB error", "[golden]") {
    for (const Widths& w : kSets) {
        CAPTURE(w.angle_w, w.cos_w);
        const CosTable t(w);
        const auto sat = saturated_codes(w);
        std::vector<bool> is_sat(w.angle_codes(), false);
        for (auto a : sat) is_sat[a] = true;
        for (std::uint32_t a = 0; a < w.angle_codes(); ++a) {
            const double exact = std::ldexp(std::cos(2.0 * kPi * a / w.angle_codes()), w.cos_w);
            CAPTURE(a);
            REQUIRE((std::fabs(t.cos(a) - exact) > 0.5) == is_sat[a]);
        }
        REQUIRE(sat.size() >= 2);  // at least 0 and half a turn
    }
}

TEST_CASE("accuracy: exhaustive at 10/12 within 2 LSB", "[golden]") {
    const AccuracyResult r = sweep_exhaustive(Widths{10, 12}, 2);
    INFO("worst " << r.worst_lsb << " LSB, rms " << r.rms_lsb());
    CHECK(r.vectors == (std::uint64_t{1} << 30));
    CHECK(r.worst_lsb <= 2.0 + 1e-9);
    CHECK(r.rms_lsb() < 0.45);
}

// docs/accuracy.md: where neither G1 nor G2 reads a saturated word, the
// analysis bounds the error below 2 LSB; this sweep covers every other input
// at 12/12, so together they prove the 2 LSB bound at the default widths.
TEST_CASE("accuracy: every input with a saturated G1 or G2 at 12/12 within 2 LSB", "[golden]") {
    const AccuracyResult r = sweep_saturated(Widths{12, 12}, 2);
    INFO("worst " << r.worst_lsb << " LSB at " << r.worst_at.alpha_n << "," << r.worst_at.beta_n
                  << "," << r.worst_at.alpha_l << "," << r.worst_at.beta_l);
    CHECK(r.vectors > 1000000000ULL);
    CHECK(r.worst_lsb <= 2.0 + 1e-9);
}

TEST_CASE("accuracy: 10^6 random vectors at 12/12 within 2 LSB, rms near 0.41", "[golden]") {
    const std::uint64_t seed = tb::test_seed(2026);
    const AccuracyResult r = sweep_random(Widths{12, 12}, 1000000, seed);
    INFO("seed " << seed << ", worst " << r.worst_lsb << ", rms " << r.rms_lsb());
    CHECK(r.worst_lsb <= 2.0 + 1e-9);
    CHECK(r.rms_lsb() > 0.38);
    CHECK(r.rms_lsb() < 0.45);
}

TEST_CASE("accuracy: N = L on the equator costs exactly 2 LSB at any width", "[golden]") {
    for (const Widths& w : kSets) {
        const GoldenModel g(w);
        CAPTURE(w.angle_w, w.cos_w);
        const AngleVector v{0, 7, 0, 7};
        REQUIRE(g.dot(v) == w.one() - 2);
        REQUIRE(error_lsb(w, v, g.dot(v)) == Approx(2.0));
    }
}
