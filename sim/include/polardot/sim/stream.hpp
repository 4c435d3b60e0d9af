// SPDX-License-Identifier: Apache-2.0
// run_stream: drives a block through valid/ready with optional input gaps,
// output back-pressure and a reset, checks every result on a scoreboard and,
// when a cycle model is given, compares every register on every clock.
//
// Dut needs: set_inputs(BlockInputs), eval(), in_ready(), out_valid(), dot(),
// tick_settled(), clocks(), registers().  CycleModel needs: step(BlockInputs),
// in_ready(), registers() of the same type as Dut's.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <sstream>
#include <string>

#include "polardot/fig2_cycle_model.hpp"
#include "polardot/golden.hpp"
#include "polardot/sim/scoreboard.hpp"
#include "polardot/sim/stimulus.hpp"

namespace polardot::sim {

struct StreamOptions {
    double stall_in = 0.0;    // probability that the driver holds off a vector
    double stall_out = 0.0;   // probability that out_ready is low
    double mean_burst = 1.0;  // mean length of a stall run (1: independent clocks)
    std::uint64_t seed = 1;   // seeds the stall patterns
    std::optional<std::uint64_t> reset_at_clock;  // pulse rst_n low during this clock
    std::uint64_t idle_limit = 10000;             // clocks without progress before giving up
    bool measure_error = true;                    // error against double precision per result
    std::string context;                          // printed with each failure (seed, vector source)
    // Called for each checked result, in output order.
    std::function<void(const AngleVector&, std::int32_t)> on_result;
};

struct StreamReport {
    std::uint64_t vectors = 0;  // accepted by the block
    std::uint64_t results = 0;  // left the block
    std::uint64_t clocks = 0;
    std::uint64_t mismatches = 0;        // result differs from the golden model
    std::uint64_t spurious = 0;          // result with nothing expected
    std::uint64_t lost = 0;              // expected, never came
    std::uint64_t dropped_by_reset = 0;  // in flight when reset hit (not an error)
    std::uint64_t cycle_mismatches = 0;  // clocks where a register differed from the model
    std::uint64_t protocol_errors = 0;   // output changed or dropped while stalled
    std::uint64_t in_gap_clocks = 0;     // clocks the driver held a vector back
    std::uint64_t out_stall_clocks = 0;  // clocks out_ready was low
    ErrorStats error{};
    double seconds = 0.0;
    std::vector<std::string> failures;

    bool passed() const {
        return mismatches == 0 && spurious == 0 && lost == 0 && cycle_mismatches == 0 &&
               protocol_errors == 0;
    }
    double clocks_per_result() const {
        return results ? static_cast<double>(clocks) / static_cast<double>(results) : 0.0;
    }
};

std::string describe(const Fig2Registers& r);

// No cycle model: run_stream<Dut, NoCycleModel>(dut, nullptr, ...).
struct NoCycleModel {
    void step(const BlockInputs&) {}
    bool in_ready(bool) const { return true; }
    Fig2Registers registers() const { return {}; }
};

// Reference: the GoldenModel, or a FormulaModel for the cost study's blocks.
template <class Dut, class CycleModel, class Reference>
StreamReport run_stream(Dut& dut, CycleModel* model, const Reference& golden,
                        const VectorSource& source, const StreamOptions& opt) {
    Scoreboard board(golden, opt.context, opt.measure_error);
    StallPattern in_gaps(opt.stall_in, opt.mean_burst, opt.seed ^ 0x9e3779b97f4a7c15ULL);
    StallPattern out_stalls(opt.stall_out, opt.mean_burst, opt.seed ^ 0xc2b2ae3d27d4eb4fULL);
    StreamReport rep;

    BlockInputs in{};
    bool have_vector = false;  // in.vector is the next one to send
    bool source_done = false;
    bool last_out_held = false;  // last clock: out_valid high and out_ready low
    std::int32_t last_dot = 0;
    std::uint64_t idle = 0;
    const std::uint64_t clock0 = dut.clocks();

    auto fail = [&](const std::string& what) {
        board.note_failure("clock " + std::to_string(dut.clocks() - clock0) + ": " + what);
    };

    const auto t0 = std::chrono::steady_clock::now();
    for (;;) {
        if (!have_vector && !source_done) {
            if (source(in.vector)) {
                have_vector = true;
            } else {
                source_done = true;
            }
        }
        const std::uint64_t clock = dut.clocks() - clock0;
        const bool resetting = opt.reset_at_clock && *opt.reset_at_clock == clock;
        if (source_done && !have_vector && board.pending() == 0 && !resetting &&
            !(opt.reset_at_clock && *opt.reset_at_clock > clock)) {
            break;
        }

        // Valid never waits for ready: once raised it stays up until taken.
        if (!in.in_valid && have_vector) {
            if (in_gaps.stalled()) {
                ++rep.in_gap_clocks;
            } else {
                in.in_valid = true;
            }
        }
        in.out_ready = !out_stalls.stalled();
        if (!in.out_ready) ++rep.out_stall_clocks;
        in.rst_n = !resetting;
        dut.set_inputs(in);
        dut.eval();
        const BlockInputs applied = in;  // what the pins see up to this edge

        const bool in_ready = dut.in_ready();
        const bool out_valid = dut.out_valid();
        const std::int32_t dot = dut.dot();
        bool progress = false;

        if (model && !resetting && model->in_ready(in.out_ready) != in_ready) {
            ++rep.cycle_mismatches;
            fail("in_ready " + std::to_string(in_ready) + ", cycle model says " +
                 std::to_string(model->in_ready(in.out_ready)));
        }
        if (!resetting) {
            if (last_out_held && (!out_valid || dot != last_dot)) {
                ++rep.protocol_errors;
                fail("output changed while stalled (valid " + std::to_string(out_valid) + ", dot " +
                     std::to_string(last_dot) + " -> " + std::to_string(dot) + ")");
            }
            if (in.in_valid && in_ready) {
                board.expect(in.vector);
                ++rep.vectors;
                in.in_valid = false;
                have_vector = false;
                progress = true;
            }
            if (out_valid && in.out_ready) {
                const AngleVector v = board.pending() ? board.front_vector() : AngleVector{};
                const bool known = board.pending() != 0;
                board.observe(dot, clock);
                ++rep.results;
                if (known && opt.on_result) opt.on_result(v, dot);
                progress = true;
            }
            last_out_held = out_valid && !in.out_ready;
            last_dot = dot;
        } else {
            // The block forgets what it held; a vector on the pins is re-sent.
            board.drop_pending();
            last_out_held = false;
            in.in_valid = false;
            progress = true;
        }

        dut.tick_settled();  // the pins have not changed since dut.eval()
        if (model) {
            model->step(applied);
            if (!(dut.registers() == model->registers())) {
                ++rep.cycle_mismatches;
                fail("registers differ from the cycle model\n    rtl:   " +
                     describe(dut.registers()) + "\n    model: " + describe(model->registers()));
            }
        }
        in.rst_n = true;

        idle = progress ? 0 : idle + 1;
        if (idle > opt.idle_limit) {
            fail("no progress for " + std::to_string(opt.idle_limit) + " clocks with " +
                 std::to_string(board.pending()) + " results outstanding");
            break;
        }
    }
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rep.clocks = dut.clocks() - clock0;
    rep.mismatches = board.mismatches();
    rep.spurious = board.spurious();
    rep.lost = board.pending();
    rep.dropped_by_reset = board.dropped();
    rep.error = board.error();
    rep.failures = board.failures();
    return rep;
}

}  // namespace polardot::sim
