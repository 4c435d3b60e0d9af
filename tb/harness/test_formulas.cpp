// SPDX-License-Identifier: Apache-2.0
// The cost study's blocks (docs/hardware.md): every formula's bit-exact
// model against real arithmetic, and every Verilated block against its
// model, result by result, under stalls and reset, with its latency and
// throughput.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <random>
#include <type_traits>

#include "polardot/accuracy.hpp"
#include "polardot/formulas.hpp"
#include "polardot/golden.hpp"
#include "polardot/reference.hpp"
#include "harness/study_dut.hpp"
#include "vectors/stimulus.hpp"
#include "harness/stream.hpp"
#include "harness/study_models.hpp"
#include "polardot/study_cycle_model.hpp"
#include "reset_contract.hpp"
#include "stream_checks.hpp"
#include "tb_common.hpp"

using namespace polardot;
using namespace polardot::sim;

namespace {

// ---------------------------------------------------------------- models

// The formula in long double from the same table reads: the integer
// arithmetic must be this value rounded once (half up).
long double real_formula(Formula f, const CosTable& t, const FormulaModel& m,
                         const AngleVector& v) {
    const Widths& w = t.widths();
    const std::uint32_t k = w.angle_mask();
    const long double one = std::ldexp(1.0L, w.cos_w);
    auto c = [&](std::uint32_t code) { return t.cos(code & k) / one; };
    switch (f) {
        case Formula::cartesian: {
            const CartesianVector n = m.cartesian(v.alpha_n, v.beta_n);
            const CartesianVector l = m.cartesian(v.alpha_l, v.beta_l);
            return (static_cast<long double>(n.x) * l.x + static_cast<long double>(n.y) * l.y +
                    static_cast<long double>(n.z) * l.z) /
                   (one * one);
        }
        case Formula::kim:
            return c(v.alpha_n - w.quarter()) * c(v.alpha_l - w.quarter()) +
                   c(v.alpha_n) * c(v.alpha_l) * c(v.beta_l - v.beta_n);
        case Formula::ikedo:
            return c(v.alpha_l - v.alpha_n) +
                   c(v.alpha_n) * c(v.alpha_l) * (c(v.beta_l - v.beta_n) - 1);
        case Formula::product_to_sum:
        case Formula::paper: {
            const long double g1 = c(v.alpha_n - v.alpha_l), g2 = c(v.alpha_n + v.alpha_l);
            return 0.5L * (g1 + g2) * c(v.beta_n - v.beta_l) + 0.5L * (g1 - g2);
        }
    }
    return 0;
}

}  // namespace

TEST_CASE("each formula's integer arithmetic is its real value rounded once, half up",
          "[study][formula]") {
    for (const Widths w : {Widths{12, 12}, Widths{8, 8}, Widths{10, 14}}) {
        const CosTable table(w);
        for (const Formula f : kFormulas) {
            const FormulaModel model(f, w);
            RandomVectors rnd(w, 77);
            for (int i = 0; i < 20000; ++i) {
                const AngleVector v = rnd.next();
                const long double scaled =
                    real_formula(f, table, model, v) * std::ldexp(1.0L, w.cos_w);
                const long double expect = std::floor(scaled + 0.5L);
                INFO(formula_name(f) << " at " << w.tag() << ", vector " << v.alpha_n << ","
                                     << v.beta_n << "," << v.alpha_l << "," << v.beta_l);
                REQUIRE(model.dot(v) == static_cast<std::int32_t>(expect));
            }
        }
    }
}

TEST_CASE("(5) and (7) give the same bits on every input at 8/8 and on random 12/12", "[study][formula]") {
    for (const Widths w : {Widths{8, 8}, Widths{12, 12}}) {
        const FormulaModel pts(Formula::product_to_sum, w);
        const GoldenModel golden(w);
        const FormulaModel paper(Formula::paper, w);
        if (w.angle_w == 8) {
            const std::uint32_t n = w.angle_codes();
            for (std::uint32_t an = 0; an < n; ++an) {
                for (std::uint32_t al = 0; al < n; ++al) {
                    for (std::uint32_t db = 0; db < n; ++db) {
                        const AngleVector v{an, db, al, 0};
                        REQUIRE(pts.dot(v) == golden.dot(v));
                    }
                }
            }
        } else {
            RandomVectors rnd(w, 5);
            for (int i = 0; i < 1000000; ++i) {
                const AngleVector v = rnd.next();
                REQUIRE(pts.dot(v) == golden.dot(v));
                REQUIRE(paper.dot(v) == golden.dot(v));
            }
        }
    }
}

TEST_CASE("the azimuths enter the polar formulas by their difference alone", "[study][formula]") {
    const Widths w{8, 8};
    for (const Formula f : {Formula::kim, Formula::ikedo, Formula::product_to_sum}) {
        const FormulaModel m(f, w);
        RandomVectors rnd(w, 3);
        for (int i = 0; i < 20000; ++i) {
            AngleVector v = rnd.next();
            const AngleVector shifted{v.alpha_n, 0, v.alpha_l,
                                      (v.beta_l - v.beta_n) & w.angle_mask()};
            REQUIRE(m.dot(v) == m.dot(shifted));
        }
    }
}

TEST_CASE("error bounds at 8/8, every input (the Cartesian form on 2*10^6 random)",
          "[study][formula][accuracy]") {
    const Widths w{8, 8};
    // Measured worst cases (docs/hardware.md); a bound a little above each.
    struct Bound {
        Formula formula;
        double worst;
    };
    for (const Bound b : {Bound{Formula::kim, 3.0}, Bound{Formula::ikedo, 4.04},
                          Bound{Formula::product_to_sum, 2.0}}) {
        const AccuracyResult r = sweep_formula_exhaustive(b.formula, w, 2);
        INFO(formula_name(b.formula) << ": worst " << r.worst_lsb << " rms " << r.rms_lsb());
        REQUIRE(r.vectors == (std::uint64_t{1} << 24));
        REQUIRE(r.worst_lsb <= b.worst + 1e-3);
        REQUIRE(r.worst_lsb >= b.worst - 0.05);  // the figure in the docs is this run's
    }
    const AccuracyResult cart = sweep_formula_random(Formula::cartesian, w, 2000000, 1);
    INFO("cart: worst " << cart.worst_lsb);
    REQUIRE(cart.worst_lsb <= 2.03);
}

TEST_CASE("the Cartesian components are eq. (4) of the angles, quantized like PROM1", "[study][formula]") {
    const Widths w{12, 12};
    const FormulaModel m(Formula::cartesian, w);
    CHECK(m.cartesian(0, 0).z == 4095);  // cos 0 saturates as PROM1's word does
    CHECK(m.cartesian(0, 0).x == 0);
    CHECK(m.cartesian(1024, 0).y == 4095);  // alpha = 90 deg: straight up
    CHECK(m.cartesian(2048, 0).z == -4095);
    CHECK(m.cartesian(0, 1024).x == 4095);
    CHECK(m.cartesian(512, 512).x == quantize_component(12, 0.5));
    CHECK(quantize_component(12, -0.70710678) == -2896);
}

// ---------------------------------------------------------------- RTL

namespace {

// A block of the study: its Verilated class, formula, mode, widths, the
// latency and rate its header documents, and the probe of its registers.
template <class VModel, Formula F, int OneProm, int AngleW, int CosW, int Latency, int Clocks,
          template <int, bool, int> class ProbeT = PolarProbe, int Stages = 0,
          bool Cartesian = false>
struct Block {
    using Model = VModel;
    static constexpr Formula formula = F;
    static constexpr bool kOneProm = OneProm != 0;
    static constexpr int kStages = Stages;
    static constexpr Widths widths{AngleW, CosW};
    static constexpr int kLatency = Latency;
    static constexpr int kClocksPerResult = Clocks;
    static constexpr bool kCartesian = Cartesian;
    static constexpr int kKeep = kExactProduct;  // product_keep of (2) and (3)
    using Probe =
        std::conditional_t<Cartesian, NoProbe, ProbeT<formula_lookups(F), OneProm != 0, Stages>>;
};
// A block of (2) or (3) with its product cos aN cos aL rounded to KEEP
// (rtl/blocks.json: the budget-A variants of docs/accuracy.md).
template <class B, int Keep>
struct Narrowed : B {
    static constexpr int kKeep = Keep;
};
// The fast block's STAGES, as rtl/polardot_paper_fast.v sets it.
constexpr int kFastStages = 2;
using KimPipe = Block<Vstudy_kim_pipe_a12_c12, Formula::kim, 0, 12, 12, 4, 1>;
using KimSeq = Block<Vstudy_kim_seq_a12_c12, Formula::kim, 1, 12, 12, 8, 5>;
using IkedoPipe = Block<Vstudy_ikedo_pipe_a12_c12, Formula::ikedo, 0, 12, 12, 4, 1>;
using IkedoSeq = Block<Vstudy_ikedo_seq_a12_c12, Formula::ikedo, 1, 12, 12, 7, 4>;
using PtsPipe = Block<Vstudy_pts_pipe_a12_c12, Formula::product_to_sum, 0, 12, 12, 4, 1>;
using PtsSeq = Block<Vstudy_pts_seq_a12_c12, Formula::product_to_sum, 1, 12, 12, 6, 3>;
using PaperPipe = Block<Vstudy_paper_pipe_a12_c12, Formula::paper, 0, 12, 12, 4, 1>;
using PaperSeq = Block<Vstudy_paper_seq_a12_c12, Formula::paper, 1, 12, 12, 6, 3>;
using PaperFast = Block<Vstudy_paper_fast_a12_c12, Formula::paper, 0, 12, 12, 4 + kFastStages, 1,
                        PaperFastProbe, kFastStages>;
using Cart = Block<Vstudy_cart_a12_c12, Formula::cartesian, 0, 12, 12, 2, 1, PolarProbe, 0, true>;
using KimPipeA = Narrowed<Block<Vstudy_kim_pipe_a_a12_c12, Formula::kim, 0, 12, 12, 4, 1>, -1>;
using KimSeqA = Narrowed<Block<Vstudy_kim_seq_a_a12_c12, Formula::kim, 1, 12, 12, 8, 5>, -1>;
using IkedoPipeA = Narrowed<Block<Vstudy_ikedo_pipe_a_a12_c12, Formula::ikedo, 0, 12, 12, 4, 1>, 0>;
using IkedoSeqA = Narrowed<Block<Vstudy_ikedo_seq_a_a12_c12, Formula::ikedo, 1, 12, 12, 7, 4>, 0>;
using KimPipe8 = Block<Vstudy_kim_pipe_a8_c8, Formula::kim, 0, 8, 8, 4, 1>;
using KimPipeA8 = Narrowed<Block<Vstudy_kim_pipe_a_a8_c8, Formula::kim, 0, 8, 8, 4, 1>, -1>;
using IkedoPipeA8 = Narrowed<Block<Vstudy_ikedo_pipe_a_a8_c8, Formula::ikedo, 0, 8, 8, 4, 1>, 0>;
using IkedoPipe8 = Block<Vstudy_ikedo_pipe_a8_c8, Formula::ikedo, 0, 8, 8, 4, 1>;
using PtsPipe8 = Block<Vstudy_pts_pipe_a8_c8, Formula::product_to_sum, 0, 8, 8, 4, 1>;
using PaperPipe8 = Block<Vstudy_paper_pipe_a8_c8, Formula::paper, 0, 8, 8, 4, 1>;
using PaperFast8 = Block<Vstudy_paper_fast_a8_c8, Formula::paper, 0, 8, 8, 4 + kFastStages, 1,
                         PaperFastProbe, kFastStages>;

// The polar blocks have the Fig. 2 pins; the Cartesian one its components.
template <class B>
using StudyDut = std::conditional_t<B::kCartesian, CartesianDut<typename B::Model>,
                                    BlockDut<typename B::Model, typename B::Probe>>;
template <class B>
StudyDut<B> make_study_dut(const FormulaModel& model) {
    if constexpr (B::kCartesian) {
        return CartesianDut<typename B::Model>(model);
    } else {
        return BlockDut<typename B::Model, typename B::Probe>(B::widths, false);
    }
}

// The block, its formula model and, for the polar blocks, the cycle model
// of the shell, compared with the registers on every clock.
template <class B>
struct StudyBench {
    FormulaModel model{B::formula, B::widths, B::kKeep};
    StudyDut<B> dut = make_study_dut<B>(model);
    std::unique_ptr<StudyCycleModel> cycle =
        B::kCartesian ? nullptr : std::make_unique<StudyCycleModel>(model, B::kOneProm, B::kStages);

    StreamReport run(VectorSource source, const StreamOptions& opt) {
        if constexpr (B::kCartesian) {
            return run_stream(dut, model, std::move(source),
                              opt);
        } else {
            return run_stream(dut, cycle.get(), model, std::move(source), opt);
        }
    }
};

}  // namespace

#define POLARDOT_STUDY_12 \
    KimPipe, KimSeq, IkedoPipe, IkedoSeq, PtsPipe, PtsSeq, PaperPipe, PaperSeq, PaperFast, Cart, \
        KimPipeA, KimSeqA, IkedoPipeA, IkedoSeqA

TEMPLATE_TEST_CASE("study block: corners and 2*10^5 random, bit-exact, sustained throughput",
                   "[study][rtl]", POLARDOT_STUDY_12) {
    StudyBench<TestType> b;
    const Widths w = TestType::widths;
    const auto corners = corner_vectors(w);
    tb::require_clean(b.run(from_list(corners), tb::seeded_options(1, "corners")));
    const std::uint64_t seed = tb::test_seed(12);
    const std::uint64_t n = 200000;
    const std::uint64_t c0 = b.dut.clocks();
    const auto r = b.run(random_source(w, n, seed), tb::seeded_options(seed, "random"));
    tb::require_clean(r);
    REQUIRE(r.results == n);
    const std::uint64_t clocks = b.dut.clocks() - c0;
    REQUIRE(clocks >= TestType::kClocksPerResult * n);
    REQUIRE(clocks <= TestType::kClocksPerResult * n + TestType::kLatency + 1);
}

TEMPLATE_TEST_CASE("study block: latency of one vector", "[study][rtl]", POLARDOT_STUDY_12) {
    if constexpr (!TestType::kCartesian) {
        StudyBench<TestType> b;
        REQUIRE(b.cycle->latency() == TestType::kLatency);
        REQUIRE(b.cycle->clocks_per_result() == TestType::kClocksPerResult);
    }
    StudyBench<TestType> b;
    auto& dut = b.dut;
    BlockInputs in{};
    in.rst_n = true;
    in.out_ready = true;
    in.in_valid = true;
    in.vector = {100, 200, 300, 400};
    dut.set_inputs(in);
    dut.eval();
    REQUIRE(dut.in_ready());
    dut.tick();  // clock 0: taken
    in.in_valid = false;
    int clock = 1;
    for (; clock < 40; ++clock) {
        dut.set_inputs(in);
        dut.eval();
        if (dut.out_valid()) break;
        dut.tick();
    }
    REQUIRE(clock == TestType::kLatency);
    REQUIRE(dut.dot() == b.model.dot(in.vector));
}

TEMPLATE_TEST_CASE("study block: bursty gaps and back-pressure, and a reset mid-stream",
                   "[study][rtl][stall]", POLARDOT_STUDY_12) {
    const Widths w = TestType::widths;
    const std::uint64_t seed = tb::test_seed(34);
    {
        StudyBench<TestType> b;
        auto opt = tb::seeded_options(seed, "stalls 30%/40% in bursts of 4");
        opt.stall_in = 0.3;
        opt.stall_out = 0.4;
        opt.mean_burst = 4.0;
        const auto r = b.run(random_source(w, 50000, seed), opt);
        tb::require_clean(r);
        REQUIRE(r.results == 50000);
        REQUIRE(r.out_stall_clocks > 0);
    }
    for (std::uint64_t at : {3, 17, 1001}) {
        StudyBench<TestType> b;
        auto opt = tb::seeded_options(seed + at, "reset at clock " + std::to_string(at));
        opt.stall_out = 0.3;
        opt.reset_at_clock = at;
        const auto r = b.run(random_source(w, 2000, seed + at), opt);
        tb::require_clean(r);
        REQUIRE(r.dropped_by_reset > 0);
    }
}

TEMPLATE_TEST_CASE(
    "study block: in reset, in_ready_o and out_valid_o low with in_valid_i high, "
    "nothing offered then comes out",
    "[study][rtl][reset]", POLARDOT_STUDY_12) {
    for (const bool traffic : {false, true}) {
        for (const int clocks : {1, 5}) {
            INFO((traffic ? "results in flight" : "idle") << ", reset " << clocks << " clocks");
            StudyBench<TestType> b;
            if constexpr (TestType::kCartesian) {
                tb::check_reset_contract(b.dut, b.model, TestType::widths, traffic, clocks,
                                         nullptr);
            } else {
                tb::check_reset_contract(
                    b.dut, b.model, TestType::widths, traffic, clocks,
                    [&](bool out_ready) { return b.cycle->in_ready(out_ready, false); });
            }
        }
    }
}

TEMPLATE_TEST_CASE("study block: every input at 8/8 (beta_l = 0), bit-exact",
                   "[study][rtl][exhaustive]", KimPipe8, IkedoPipe8, PtsPipe8, PaperPipe8,
                   PaperFast8, KimPipeA8, IkedoPipeA8) {
    StudyBench<TestType> b;
    auto opt = tb::seeded_options(0, "exhaustive 8/8");
    opt.measure_error = false;
    const auto r = b.run(exhaustive_source(TestType::widths, false, 0), opt);
    tb::require_clean(r);
    REQUIRE(r.results == (1U << 24));
}

TEST_CASE("the study's cycle model catches a register that differs", "[study][rtl]") {
    // The Kim block's registers against a cycle model of the Ikedo block:
    // the cosine registers differ on the first vector.
    FormulaModel kim(Formula::kim, Widths{12, 12});
    FormulaModel ikedo(Formula::ikedo, Widths{12, 12});
    BlockDut<Vstudy_kim_pipe_a12_c12, PolarProbe<5, false, 0>> dut(kim.widths(), false);
    StudyCycleModel wrong(ikedo, false, 0);
    const auto r = run_stream(dut, &wrong, kim, random_source(Widths{12, 12}, 100, 9),
                              tb::seeded_options(9, "wrong cycle model"));
    REQUIRE(r.mismatches == 0);
    REQUIRE(r.cycle_mismatches > 0);
}

TEST_CASE("the study's checker catches a block that computes another formula", "[study][rtl]") {
    // The Kim block checked against Ikedo's model must fail: the scoreboard
    // compares every result.
    FormulaModel ikedo(Formula::ikedo, Widths{12, 12});
    BlockDut<Vstudy_kim_pipe_a12_c12, NoProbe> dut(ikedo.widths(), false);
    const auto r =
        run_stream(dut, ikedo,
                   random_source(Widths{12, 12}, 2000, 9), tb::seeded_options(9, "wrong model"));
    REQUIRE(r.mismatches > 0);
    REQUIRE(r.mismatches < 2000);  // most agree: the formulas differ by a few LSB
}

TEST_CASE("the narrowed blocks of (2) and (3) are not their exact formulas", "[study][rtl]") {
    // KEEP reaches the RTL: kim_pipe_a and ikedo_pipe_a checked against the
    // exact-product models must disagree on some vectors (and agree with
    // their own models, the tests above).
    const Widths w{12, 12};
    FormulaModel kim_exact(Formula::kim, w);
    BlockDut<Vstudy_kim_pipe_a_a12_c12, NoProbe> kim(w, false);
    const auto rk = run_stream(kim, kim_exact, random_source(w, 20000, 11),
                               tb::seeded_options(11, "kim_pipe_a against exact (2)"));
    CHECK(rk.mismatches > 0);
    FormulaModel ikedo_exact(Formula::ikedo, w);
    BlockDut<Vstudy_ikedo_pipe_a_a12_c12, NoProbe> ikedo(w, false);
    const auto ri = run_stream(ikedo, ikedo_exact, random_source(w, 20000, 11),
                               tb::seeded_options(11, "ikedo_pipe_a against exact (3)"));
    CHECK(ri.mismatches > 0);
}
