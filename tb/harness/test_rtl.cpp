// SPDX-License-Identifier: Apache-2.0
// The Verilated Fig. 2 block against the golden model (every result) and the
// cycle model (every register, every clock), for three parameter sets.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <type_traits>

#include "polardot/fig2_cycle_model.hpp"
#include "polardot/golden.hpp"
#include "harness/block_dut.hpp"
#include "harness/block_models.hpp"
#include "vectors/stimulus.hpp"
#include "harness/stream.hpp"
#include "polardot/study_cycle_model.hpp"
#include "reset_contract.hpp"
#include "stream_checks.hpp"
#include "tb_common.hpp"

using namespace polardot;
using namespace polardot::sim;

namespace {

// A block (design) at a parameter set, as a type for TEMPLATE_TEST_CASE.
template <class VModel, class DesignT, int AngleW, int CosW>
struct Set {
    using Model = VModel;
    using Design = DesignT;
    using CycleModel = typename DesignT::CycleModel;
    static constexpr Widths widths{AngleW, CosW};
};
using Seq12 = Set<Fig2Model_a12_c12, Fig2Design, 12, 12>;
using Seq8 = Set<Fig2Model_a8_c8, Fig2Design, 8, 8>;
using Seq10x14 = Set<Fig2Model_a10_c14, Fig2Design, 10, 14>;
using Pipe12 = Set<PipeModel_a12_c12, PipeDesign, 12, 12>;
using Pipe8 = Set<PipeModel_a8_c8, PipeDesign, 8, 8>;
using Pipe10x14 = Set<PipeModel_a10_c14, PipeDesign, 10, 14>;

// One block, its golden model and cycle model, fresh from reset.
template <class S>
struct Bench {
    GoldenModel golden{S::widths};
    typename S::CycleModel model{golden};
    BlockDut<typename S::Model, typename S::Design> dut{S::widths, false};

    StreamReport run(VectorSource source, StreamOptions opt) {
        return run_stream(dut, &model, golden, std::move(source), opt);
    }
};

}  // namespace

TEMPLATE_TEST_CASE("corner cases, bit-exact, registers every clock", "[rtl][corners]", Seq12, Seq8,
                   Seq10x14, Pipe12, Pipe8, Pipe10x14) {
    Bench<TestType> b;
    const auto corners = corner_vectors(TestType::widths);
    const auto r = b.run(from_list(corners), tb::seeded_options(1, "corners"));
    tb::require_clean(r);
    REQUIRE(r.vectors == corners.size());
    CHECK(r.error.worst_lsb <= 2.0 + std::ldexp(1.0, -TestType::widths.cos_w));
}

TEMPLATE_TEST_CASE("corner cases under input gaps and bursty back-pressure", "[rtl][corners][stall]",
                   Seq12, Seq8, Seq10x14, Pipe12, Pipe8, Pipe10x14) {
    Bench<TestType> b;
    const auto corners = corner_vectors(TestType::widths);
    auto opt = tb::seeded_options(tb::test_seed(2), "corners, stalls");
    opt.stall_in = 0.3;
    opt.stall_out = 0.5;
    opt.mean_burst = 4.0;
    const auto r = b.run(from_list(corners), opt);
    tb::require_clean(r);
    REQUIRE(r.vectors == corners.size());
}

// 12/12 is the paper's; 10/14 is the second parameter set, so the
// parameters are real.
// 12/12 is the paper's; 10/14 is the second parameter set, so the
// parameters are real.
TEMPLATE_TEST_CASE("10^6 random vectors: bit-exact, sustained throughput, within 2 LSB", "[rtl][random]",
                   Seq12, Seq10x14, Pipe12, Pipe10x14) {
    using D = typename TestType::Design;
    Bench<TestType> b;
    const Widths w = TestType::widths;
    const std::uint64_t seed = tb::test_seed(1000 * w.angle_w + w.cos_w);
    const std::uint64_t n = 1000000;
    const auto r = b.run(random_source(w, n, seed), tb::seeded_options(seed, "random " + w.tag()));
    tb::require_clean(r);
    REQUIRE(r.results == n);
    // Sustained: 3 clocks a result (seq) or 1 (pipe), plus the latency of the last one.
    REQUIRE(r.clocks <= D::kClocksPerResult * n + D::kLatency);
    REQUIRE(r.clocks >= D::kClocksPerResult * n);
    INFO("worst " << r.error.worst_lsb << " LSB at " << format_vector(r.error.worst_vector)
                  << ", rms " << r.error.rms_lsb());
    REQUIRE(r.error.worst_lsb <= 2.0 + 1e-9);
    REQUIRE(r.error.rms_lsb() < 0.5);
}

TEMPLATE_TEST_CASE("exhaustive at 8/8 over alpha_n, alpha_l, beta_n with beta_l = 0",
                   "[rtl][exhaustive]", Seq8, Pipe8) {
    Bench<TestType> b;
    StreamOptions opt = tb::seeded_options(0, "exhaustive 8/8, beta_l = 0");
    const auto r = b.run(exhaustive_source(TestType::widths, false, 0), opt);
    tb::require_clean(r);
    REQUIRE(r.results == (1U << 24));
    INFO("worst " << r.error.worst_lsb << " LSB at " << format_vector(r.error.worst_vector));
    REQUIRE(r.error.worst_lsb <= 2.0 + 1e-9);
}

TEMPLATE_TEST_CASE("exhaustive at 8/8 over alpha_n, alpha_l, beta_n with random beta_l",
                   "[rtl][exhaustive]", Seq8, Pipe8) {
    Bench<TestType> b;
    const std::uint64_t seed = tb::test_seed(88);
    StreamOptions opt = tb::seeded_options(seed, "exhaustive 8/8, random beta_l");
    opt.measure_error = false;
    const auto r = b.run(exhaustive_source(TestType::widths, true, seed), opt);
    tb::require_clean(r);
    REQUIRE(r.results == (1U << 24));
}

TEMPLATE_TEST_CASE(
    "random vectors under input gaps and back-pressure: each vector one result, in order",
    "[rtl][stall]", Seq12, Seq8, Seq10x14, Pipe12, Pipe8, Pipe10x14) {
    const std::uint64_t seed = tb::test_seed(30);
    const double burst = GENERATE(1.0, 8.0);
    Bench<TestType> b;
    auto opt = tb::seeded_options(seed, "stalls, burst " + std::to_string(burst));
    opt.stall_in = 0.35;
    opt.stall_out = 0.4;
    opt.mean_burst = burst;
    const std::uint64_t n = 100000;
    const auto r = b.run(random_source(TestType::widths, n, seed), opt);
    tb::require_clean(r);
    REQUIRE(r.results == n);
    // Ready really was low on at least 30% of clocks.
    REQUIRE(static_cast<double>(r.out_stall_clocks) >= 0.3 * static_cast<double>(r.clocks));
    REQUIRE(r.in_gap_clocks > 0);
}

TEMPLATE_TEST_CASE("a reset in the middle of a stream leaves no stale result", "[rtl][reset]", Seq12,
                   Pipe12) {
    const std::uint64_t seed = tb::test_seed(7);
    for (std::uint64_t at : {2ULL, 3ULL, 4ULL, 5ULL, 6ULL, 7ULL, 100ULL, 101ULL, 102ULL, 1000ULL}) {
        for (double stall : {0.0, 0.5}) {
            Bench<TestType> b;
            auto opt = tb::seeded_options(
                seed, "reset at clock " + std::to_string(at) + ", stall " + std::to_string(stall));
            opt.reset_at_clock = at;
            opt.stall_out = stall;
            opt.stall_in = stall / 2;
            const auto r = b.run(random_source(TestType::widths, 2000, seed), opt);
            CAPTURE(at, stall, r.dropped_by_reset);
            tb::require_clean(r);
            REQUIRE(r.dropped_by_reset > 0);  // something was in flight and is gone
            REQUIRE(r.vectors - r.dropped_by_reset == r.results);
        }
    }
}

TEMPLATE_TEST_CASE(
    "in reset: in_ready_o and out_valid_o low with in_valid_i high, nothing offered "
    "then comes out",
    "[rtl][reset]", Seq12, Seq8, Seq10x14, Pipe12, Pipe8, Pipe10x14) {
    for (const bool traffic : {false, true}) {
        for (const int clocks : {1, 5}) {
            INFO((traffic ? "results in flight" : "idle") << ", reset " << clocks << " clocks");
            Bench<TestType> b;
            tb::check_reset_contract(
                b.dut, b.golden, TestType::widths, traffic, clocks,
                [&](bool out_ready) { return b.model.in_ready(out_ready, false); });
        }
    }
}

TEMPLATE_TEST_CASE("the documented latency and throughput: seq 6 and 3 clocks, pipe 4 and 1",
                   "[rtl][timing]", Seq12, Pipe12) {
    using D = typename TestType::Design;
    Bench<TestType> b;
    auto& dut = b.dut;
    BlockInputs in;
    in.rst_n = true;
    in.in_valid = true;
    in.out_ready = true;
    in.vector = {100, 200, 300, 400};
    dut.set_inputs(in);
    dut.eval();
    REQUIRE(dut.in_ready());
    dut.tick();  // taken in clock 0
    in.in_valid = false;
    dut.set_inputs(in);
    int clocks = 0;
    for (; clocks < 20; ++clocks) {
        dut.eval();
        if (dut.out_valid()) break;
        dut.tick();
    }
    // The loop starts in clock 1.
    CHECK(clocks + 1 == D::kLatency);
    if constexpr (std::is_same_v<typename TestType::CycleModel, StudyCycleModel>) {
        CHECK(b.model.latency() == D::kLatency);  // the shell's model says the same
        CHECK(b.model.clocks_per_result() == D::kClocksPerResult);
    }
    CHECK(dut.dot() == b.golden.dot(in.vector));

    // Back to back: in_ready high once every kClocksPerResult clocks.
    Bench<TestType> c;
    in.in_valid = true;
    std::vector<int> accept_clocks;
    for (int k = 0; k < 30; ++k) {
        c.dut.set_inputs(in);
        c.dut.eval();
        if (c.dut.in_ready()) accept_clocks.push_back(k);
        c.dut.tick();
    }
    REQUIRE(accept_clocks.size() >= 30 / D::kClocksPerResult - 1);
    for (std::size_t i = 1; i < accept_clocks.size(); ++i) {
        REQUIRE(accept_clocks[i] - accept_clocks[i - 1] == D::kClocksPerResult);
    }
}

TEST_CASE("seq and pipe give the same results on the same stream", "[rtl][designs]") {
    Bench<Seq12> s;
    Bench<Pipe12> p;
    std::vector<std::int32_t> seq_out, pipe_out;
    auto so = tb::seeded_options(3, "seq");
    so.stall_out = 0.3;
    so.on_result = [&](const AngleVector&, std::int32_t d) { seq_out.push_back(d); };
    auto po = tb::seeded_options(4, "pipe");
    po.stall_in = 0.2;
    po.on_result = [&](const AngleVector&, std::int32_t d) { pipe_out.push_back(d); };
    auto vectors = corner_vectors(Seq12::widths);
    for (const auto& v : random_vectors(Seq12::widths, 50000, 9)) vectors.push_back(v);
    tb::require_clean(s.run(from_list(vectors), so));
    tb::require_clean(p.run(from_list(vectors), po));
    REQUIRE(seq_out.size() == vectors.size());
    REQUIRE(seq_out == pipe_out);
}

// The checkers themselves: a block that corrupts, duplicates or drops
// results must fail the run.
namespace {
template <class Inner>
struct FaultyDut : Inner {
    using Inner::Inner;
    enum class Fault { none, flip_bit, drop_valid, change_while_stalled } fault = Fault::none;
    std::uint64_t results_seen = 0;
    bool out_valid() const {
        if (fault == Fault::drop_valid && Inner::clocks() >= 40 && Inner::clocks() < 43)
            return false;
        return Inner::out_valid();
    }
    std::int32_t dot() const {
        const std::int32_t d = Inner::dot();
        if (fault == Fault::flip_bit && Inner::clocks() >= 50 && Inner::clocks() < 60) return d ^ 4;
        if (fault == Fault::change_while_stalled)
            return d + static_cast<std::int32_t>(Inner::clocks() & 1);
        return d;
    }
};
}  // namespace

TEST_CASE("the scoreboard and protocol checks catch a faulty block", "[rtl][checker]") {
    using Dut = FaultyDut<Fig2Dut<Seq12::Model>>;
    const GoldenModel golden(Seq12::widths);
    {
        Dut dut(Seq12::widths, false);
        dut.fault = Dut::Fault::flip_bit;
        const auto r = run_stream(dut, golden,
                                  random_source(Seq12::widths, 100, 1), StreamOptions{});
        CHECK(r.mismatches > 0);
        CHECK_FALSE(r.passed());
    }
    {
        Dut dut(Seq12::widths, false);
        dut.fault = Dut::Fault::change_while_stalled;
        StreamOptions o;
        o.stall_out = 0.5;
        const auto r = run_stream(dut, golden,
                                  random_source(Seq12::widths, 100, 1), o);
        CHECK(r.protocol_errors > 0);
        CHECK_FALSE(r.passed());
    }
    {
        Dut dut(Seq12::widths, false);
        dut.fault = Dut::Fault::drop_valid;
        const auto r = run_stream(dut, golden,
                                  random_source(Seq12::widths, 100, 1), StreamOptions{});
        CHECK(r.lost + r.mismatches > 0);
        CHECK_FALSE(r.passed());
    }
    {
        // The cycle model notices a register that is not where it should be.
        GoldenModel other(Widths{12, 12});
        Fig2CycleModel model(other);
        Fig2Dut<Seq12::Model> dut(Seq12::widths, false);
        model.step(BlockInputs{true, true, {1, 2, 3, 4}, true});  // one clock ahead
        const auto r =
            run_stream(dut, &model, golden, random_source(Seq12::widths, 10, 1), StreamOptions{});
        CHECK(r.cycle_mismatches > 0);
    }
}
