// SPDX-License-Identifier: Apache-2.0
// The two units the block proofs lean on (docs/verification.md, "Formal
// proofs"), simulated on every input they can get:
//   MUL1, rtl/polardot_mul.v, which the proofs replace by a free product
//   (formal/polardot_mul_free.v): every operand pair, against a * b in
//   exact integers, in each configuration the blocks use;
//   the cosine unit, rtl/polardot_cos.v with each committed PROM table
//   (the proofs keep its fold but free its table): every angle, against
//   the cosine of docs/formats.md from std::cos (tb/common/contract.hpp).
// Neither expectation comes from the project's golden model.
#include <catch2/catch.hpp>

#include <cstdint>
#include <sstream>
#include <string>

#include "Vpolardot_cos_a10_c14.h"
#include "Vpolardot_cos_a12_c12.h"
#include "Vpolardot_cos_a8_c8.h"
#include "Vpolardot_mul_w10_c1_r0.h"
#include "Vpolardot_mul_w10_c4_r1.h"
#include "Vpolardot_mul_w14_c1_r0.h"
#include "Vpolardot_mul_w14_c4_r1.h"
#include "Vpolardot_mul_w16_c1_r0.h"
#include "Vpolardot_mul_w16_c4_r1.h"
#include "contract.hpp"
#include "harness/harness.hpp"
#include "harness/verilated_bits.hpp"

namespace {

using polardot::sim::Harness;
// A run that found nothing wrong returns "" (Catch prints what it got).
auto AllRight() {
    return Catch::Matchers::Equals(std::string());
}
using polardot::sim::sign_extend;

// "" when every (a, b) of two W-bit signed operands gives a * b, else how
// many did not and the first; with registered slices (REG = 1) the product
// of the pair taken at an edge shows after it.
template <class Model>
std::string multiply_every_pair(int w, bool registered) {
    Harness<Model> h;
    auto& t = h.top();
    const std::int64_t lo = -(std::int64_t{1} << (w - 1));
    const std::int64_t hi = std::int64_t{1} << (w - 1);
    const std::uint32_t mask = (std::uint32_t{1} << w) - 1U;
    std::uint64_t bad = 0;
    std::string first_bad;
    t.en_i = 1;
    for (std::int64_t a = lo; a < hi; ++a) {
        t.a_i = static_cast<std::uint32_t>(a) & mask;
        for (std::int64_t b = lo; b < hi; ++b) {
            t.b_i = static_cast<std::uint32_t>(b) & mask;
            if (registered) {
                h.tick();
            } else {
                h.eval();
            }
            const std::int64_t got = sign_extend(t.p_o, 2 * w);
            if (got != a * b && bad++ == 0) {
                std::ostringstream m;
                m << a << " * " << b << " gave " << got << ", want " << a * b;
                first_bad = m.str();
            }
        }
    }
    return bad ? std::to_string(bad) + " wrong, the first " + first_bad : std::string();
}

// A registered MUL1 holds its product while en_i is low.
template <class Model>
bool holds_while_disabled(int w) {
    Harness<Model> h;
    auto& t = h.top();
    const std::uint32_t mask = (std::uint32_t{1} << w) - 1U;
    t.en_i = 1;
    t.a_i = 5U & mask;
    t.b_i = static_cast<std::uint32_t>(-7) & mask;
    h.tick();
    t.en_i = 0;
    t.a_i = 3U;
    t.b_i = 9U;
    h.tick();
    h.tick();
    return sign_extend(t.p_o, 2 * w) == -35;
}

// Every angle through the cosine unit (a read registers on the edge): ""
// when each gives the contract's cosine, else how many did not and the first.
template <class Model>
std::string cos_every_angle(int angle_w, int cos_w) {
    Harness<Model> h(false, std::string(POLARDOT_PROM_DIR) + "/polardot_cos_a" +
                                std::to_string(angle_w) + "_c" + std::to_string(cos_w) + ".hex");
    auto& t = h.top();
    const polardot::contract::Table contract(angle_w, cos_w);
    std::uint64_t bad = 0;
    std::string first_bad;
    t.en_i = 1;
    for (std::uint32_t a = 0; a < (std::uint32_t{1} << angle_w); ++a) {
        t.angle_i = a;
        h.tick();
        const std::int64_t got = sign_extend(t.cos_o, cos_w + 1);
        const std::int64_t want = contract.cosine(a);
        if (got != want && bad++ == 0) {
            first_bad = "cos(" + std::to_string(a) + ") gave " + std::to_string(got) + ", want " +
                        std::to_string(want);
        }
    }
    return bad ? std::to_string(bad) + " wrong, the first " + first_bad : std::string();
}

}  // namespace

TEST_CASE("MUL1 multiplies every pair of 10-bit operands (8/8): one slice, and four registered",
          "[units]") {
    CHECK_THAT(multiply_every_pair<Vpolardot_mul_w10_c1_r0>(10, false), AllRight());
    CHECK_THAT(multiply_every_pair<Vpolardot_mul_w10_c4_r1>(10, true), AllRight());
    CHECK(holds_while_disabled<Vpolardot_mul_w10_c4_r1>(10));
}

TEST_CASE("MUL1 multiplies every pair of 14-bit operands (12/12): one slice", "[units]") {
    CHECK_THAT(multiply_every_pair<Vpolardot_mul_w14_c1_r0>(14, false), AllRight());
}

TEST_CASE("MUL1 multiplies every pair of 14-bit operands (12/12): four registered slices",
          "[units]") {
    CHECK_THAT(multiply_every_pair<Vpolardot_mul_w14_c4_r1>(14, true), AllRight());
    CHECK(holds_while_disabled<Vpolardot_mul_w14_c4_r1>(14));
}

TEST_CASE("MUL1 multiplies every pair of 16-bit operands (10/14): one slice", "[.long][units]") {
    CHECK_THAT(multiply_every_pair<Vpolardot_mul_w16_c1_r0>(16, false), AllRight());
}

TEST_CASE("MUL1 multiplies every pair of 16-bit operands (10/14): four registered slices",
          "[.long][units]") {
    CHECK_THAT(multiply_every_pair<Vpolardot_mul_w16_c4_r1>(16, true), AllRight());
    CHECK(holds_while_disabled<Vpolardot_mul_w16_c4_r1>(16));
}

TEST_CASE("the cosine unit with each committed table gives the contract's cosine of every angle",
          "[units]") {
    CHECK_THAT(cos_every_angle<Vpolardot_cos_a12_c12>(12, 12), AllRight());
    CHECK_THAT(cos_every_angle<Vpolardot_cos_a8_c8>(8, 8), AllRight());
    CHECK_THAT(cos_every_angle<Vpolardot_cos_a10_c14>(10, 14), AllRight());
}
