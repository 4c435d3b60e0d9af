// SPDX-License-Identifier: Apache-2.0
// run_stream: drives a block (drive_pins with StreamPolicy) through
// valid/ready with optional input gaps, output back-pressure and a reset,
// checks every result on a scoreboard and, when a cycle model is given,
// compares every register on every clock.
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

#include "check/scoreboard.hpp"
#include "harness/drive.hpp"
#include "polardot/fig2_cycle_model.hpp"
#include "polardot/golden.hpp"
#include "vectors/stimulus.hpp"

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

// The policy of run_stream for drive_pins (sim/harness/drive.hpp): vectors
// from a source, input gaps and output stalls from seeded patterns, an
// optional reset pulse; every result on the scoreboard, the handshake rules
// and, with a cycle model, in_ready and every register on every clock.
template <class Dut, class CycleModel, class Reference>
class StreamPolicy {
public:
    StreamPolicy(Dut& dut, CycleModel* model, const Reference& golden, const VectorSource& source,
                 const StreamOptions& opt)
        : dut_(dut),
          model_(model),
          source_(source),
          opt_(opt),
          board_(golden, opt.context, opt.measure_error),
          in_gaps_(opt.stall_in, opt.mean_burst, opt.seed ^ 0x9e3779b97f4a7c15ULL),
          out_stalls_(opt.stall_out, opt.mean_burst, opt.seed ^ 0xc2b2ae3d27d4eb4fULL),
          clock0_(dut.clocks()) {}

    bool more() {
        if (!have_vector_ && !source_done_) {
            have_vector_ = source_(in_.vector);
            source_done_ = !have_vector_;
        }
        clock_ = dut_.clocks() - clock0_;
        resetting_ = opt_.reset_at_clock && *opt_.reset_at_clock == clock_;
        const bool reset_ahead = opt_.reset_at_clock && *opt_.reset_at_clock > clock_;
        const bool drained = source_done_ && !have_vector_ && board_.pending() == 0;
        return !stop_ && !(drained && !resetting_ && !reset_ahead);
    }

    BlockInputs inputs() {
        // Valid never waits for ready: once raised it stays up until taken.
        if (!in_.in_valid && have_vector_) {
            if (in_gaps_.stalled()) {
                ++rep_.in_gap_clocks;
            } else {
                in_.in_valid = true;
            }
        }
        in_.out_ready = !out_stalls_.stalled();
        if (!in_.out_ready) ++rep_.out_stall_clocks;
        in_.rst_n = !resetting_;
        return in_;
    }

    void sample(const BlockInputs& in, const PinSample& pins) {
        progress_ = false;
        if (model_ && !resetting_ && model_->in_ready(in.out_ready) != pins.in_ready) {
            ++rep_.cycle_mismatches;
            fail("in_ready " + std::to_string(pins.in_ready) + ", cycle model says " +
                 std::to_string(model_->in_ready(in.out_ready)));
        }
        if (resetting_) {
            // The block forgets what it held; a vector on the pins is re-sent.
            board_.drop_pending();
            handshake_.forget();
            in_.in_valid = false;
            progress_ = true;
            return;
        }
        const std::string broken = handshake_.check(pins.out_valid, in.out_ready, pins.dot);
        if (!broken.empty()) {
            ++rep_.protocol_errors;
            fail(broken);
        }
        if (in.in_valid && pins.in_ready) {
            board_.expect(in.vector);
            ++rep_.vectors;
            in_.in_valid = false;
            have_vector_ = false;
            progress_ = true;
        }
        if (pins.out_valid && in.out_ready) {
            const bool known = board_.pending() != 0;
            const AngleVector v = known ? board_.front_vector() : AngleVector{};
            board_.observe(pins.dot, clock_);
            ++rep_.results;
            if (known && opt_.on_result) opt_.on_result(v, pins.dot);
            progress_ = true;
        }
    }

    void edge(const BlockInputs& applied, const PinSample&) {
        if (model_) {
            model_->step(applied);
            if (!(dut_.registers() == model_->registers())) {
                ++rep_.cycle_mismatches;
                fail("registers differ from the cycle model\n    rtl:   " +
                     describe(dut_.registers()) + "\n    model: " + describe(model_->registers()));
            }
        }
        in_.rst_n = true;
        idle_ = progress_ ? 0 : idle_ + 1;
        if (idle_ > opt_.idle_limit) {
            fail("no progress for " + std::to_string(opt_.idle_limit) + " clocks with " +
                 std::to_string(board_.pending()) + " results outstanding");
            stop_ = true;
        }
    }

    StreamReport report(double seconds) const {
        StreamReport r = rep_;
        r.seconds = seconds;
        r.clocks = dut_.clocks() - clock0_;
        r.mismatches = board_.mismatches();
        r.spurious = board_.spurious();
        r.lost = board_.pending();
        r.dropped_by_reset = board_.dropped();
        r.error = board_.error();
        r.failures = board_.failures();
        return r;
    }

private:
    void fail(const std::string& what) {
        board_.note_failure("clock " + std::to_string(dut_.clocks() - clock0_) + ": " + what);
    }

    Dut& dut_;
    CycleModel* model_;
    const VectorSource& source_;
    const StreamOptions& opt_;
    Scoreboard board_;
    StallPattern in_gaps_, out_stalls_;
    HandshakeChecks handshake_;
    StreamReport rep_;
    BlockInputs in_{};
    bool have_vector_ = false;  // in_.vector is the next one to send
    bool source_done_ = false;
    bool resetting_ = false;
    bool progress_ = false;
    bool stop_ = false;
    std::uint64_t clock_ = 0;
    std::uint64_t idle_ = 0;
    const std::uint64_t clock0_;
};

// Reference: the GoldenModel, or a FormulaModel for the cost study's blocks.
template <class Dut, class CycleModel, class Reference>
StreamReport run_stream(Dut& dut, CycleModel* model, const Reference& golden,
                        const VectorSource& source, const StreamOptions& opt) {
    StreamPolicy<Dut, CycleModel, Reference> policy(dut, model, golden, source, opt);
    const auto t0 = std::chrono::steady_clock::now();
    drive_pins(dut, policy);
    return policy.report(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

// run_stream without a cycle model: results, handshakes and stalls only.
template <class Dut, class Reference>
StreamReport run_stream(Dut& dut, const Reference& golden, const VectorSource& source,
                        const StreamOptions& opt) {
    return run_stream(dut, static_cast<NoCycleModel*>(nullptr), golden, source, opt);
}

}  // namespace polardot::sim
