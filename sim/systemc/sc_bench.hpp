// SPDX-License-Identifier: Apache-2.0
// ScBench: the SystemC testbench of a Verilated (--sc) polardot_fig2 or
// polardot_pipe (Design: Fig2Design or PipeDesign).
//
// An sc_clock drives the block; a driver thread presents vectors with
// valid/ready (input gaps from a StallPattern), a monitor thread takes
// results (back-pressure from another StallPattern) and checks each one on
// the same Scoreboard as the C++ bench, with the same protocol checks.  All
// pin values are read at the rising edge, before the block's update is
// visible (SystemC's delta cycles), which is what the flops see.
#pragma once

#include <systemc>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "check/scoreboard.hpp"
#include "harness/block_dut.hpp"
#include "harness/drive.hpp"
#include "harness/harness.hpp"
#include "harness/stream.hpp"
#include "polardot/fig2_cycle_model.hpp"
#include "polardot/golden.hpp"
#include "vectors/stimulus.hpp"

namespace polardot::sim {

template <class VModel, class Design = Fig2Design, class Trace = DefaultTrace>
class ScBench : public sc_core::sc_module {
public:
    using CycleModel = typename Design::CycleModel;
    SC_HAS_PROCESS(ScBench);

    // cycle_model: when given, compared with the block's registers after
    // every rising edge (it must start in its reset state).
    ScBench(sc_core::sc_module_name name, const GoldenModel& golden, VectorSource source,
            const StreamOptions& opt, CycleModel* cycle_model = nullptr)
        : sc_module(name),
          clk("clk", sc_core::sc_time(10, sc_core::SC_NS)),
          dut("dut"),
          golden_(golden),
          model_(cycle_model),
          source_(std::move(source)),
          opt_(opt),
          board_(golden, opt.context, opt.measure_error),
          in_gaps_(opt.stall_in, opt.mean_burst, opt.seed ^ 0x9e3779b97f4a7c15ULL),
          out_stalls_(opt.stall_out, opt.mean_burst, opt.seed ^ 0xc2b2ae3d27d4eb4fULL) {
        // PROM1's table, located and checked (polardot/prom_locate.hpp), for
        // the initial block of rtl/polardot_rom.v to read at the first eval:
        // a SystemC model lives in the thread's context.
        const std::string prom = prom_plusarg(prom_table(golden.widths()));
        const char* args[] = {prom.c_str()};
        Verilated::threadContextp()->commandArgsAdd(1, args);
        dut.clk_i(clk);
        dut.rst_ni(rst_n);
        dut.in_valid_i(in_valid);
        dut.in_ready_o(in_ready);
        dut.alpha_n_i(alpha_n);
        dut.beta_n_i(beta_n);
        dut.alpha_l_i(alpha_l);
        dut.beta_l_i(beta_l);
        dut.out_valid_o(out_valid);
        dut.out_ready_i(out_ready);
        dut.dot_o(dot);
        SC_THREAD(driver);
        SC_THREAD(monitor);
#if POLARDOT_TRACE
        SC_THREAD(dumper);
#endif
    }

    // Dump the waveform for the clocks in the window, sampled after each edge
    // has settled.  Call after sc_start(SC_ZERO_TIME) (Verilator needs the
    // elaboration complete) with Verilated::traceEverOn(true) set before the
    // bench was built.
    void trace_to(const std::string& path, TraceWindow window) {
#if POLARDOT_TRACE
        trace_ = std::make_unique<Trace>();
        dut.trace(trace_.get(), 99);
        trace_->open_checked(path);  // the output layer (checked_trace.hpp)
        window_ = window;
#else
        (void)path;
        (void)window;
        throw std::runtime_error("built with POLARDOT_TRACE=OFF: no waveform tracing");
#endif
    }
    // Flush, close and move the trace into place; throws WriteError, also
    // for a write that failed during the run (which stopped the simulation).
    void close_trace() {
#if POLARDOT_TRACE
        if (!trace_) return;
        const std::unique_ptr<Trace> trace = std::move(trace_);
        check_writes();
        trace->commit();
#endif
    }

    // Throws the write that failed during the run, if one did.
    void check_writes() const {
        if (!write_error_.empty()) throw WriteError(write_error_);
    }
    // The write that failed during the run ("" if none), for a caller that
    // reports it without throwing: an exception thrown after sc_start() has
    // switched stacks is one AddressSanitizer cannot follow (it reports a
    // false stack-buffer-overflow; google/sanitizers#189).
    const std::string& write_error() const {
        return write_error_;
    }

    StreamReport report() const {
        StreamReport r = report_;
        r.mismatches = board_.mismatches();
        r.spurious = board_.spurious();
        r.lost = board_.pending();
        r.error = board_.error();
        r.failures = board_.failures();
        return r;
    }
    bool done() const {
        return done_;
    }

    sc_core::sc_clock clk;
    VModel dut;

private:
    void driver() {
        rst_n.write(false);
        in_valid.write(false);
        wait(clk.posedge_event());
        wait(clk.posedge_event());
        rst_n.write(true);
        AngleVector v{};
        bool have = false;
        for (;;) {
            wait(clk.posedge_event());
            bool valid = in_valid.read();  // what the block saw at this edge
            if (valid && in_ready.read()) {
                board_.expect(v);
                ++report_.vectors;
                have = false;
                valid = false;
                progress_ = true;
            }
            if (!have && !source_done_) {
                have = source_(v);
                source_done_ = !have;
            }
            if (valid) continue;  // valid never waits for ready: hold it and the data
            if (have && !in_gaps_.stalled()) {
                alpha_n.write(v.alpha_n);
                beta_n.write(v.beta_n);
                alpha_l.write(v.alpha_l);
                beta_l.write(v.beta_l);
                in_valid.write(true);
            } else {
                if (have) ++report_.in_gap_clocks;
                in_valid.write(false);
            }
        }
    }

    void monitor() {
        HandshakeChecks handshake;  // the rules run_stream checks too (sim/harness/drive.hpp)
        std::uint64_t idle = 0;
        out_ready.write(false);
        const int bits = golden_.widths().cos_w + 2;
        for (;;) {
            wait(clk.posedge_event());
            ++report_.clocks;
            const bool valid = out_valid.read();
            const bool ready = out_ready.read();
            BlockInputs seen;  // the pins as the flops saw them at this edge
            seen.rst_n = rst_n.read();
            seen.in_valid = in_valid.read();
            seen.vector = {alpha_n.read(), beta_n.read(), alpha_l.read(), beta_l.read()};
            seen.out_ready = ready;
            if (model_ && seen.rst_n && model_->in_ready(ready) != in_ready.read()) {
                ++report_.cycle_mismatches;
                board_.note_failure("clock " + std::to_string(report_.clocks) +
                                    ": in_ready differs from the cycle model");
            }
            const std::int32_t value = sign_extend(dot.read(), bits);
            const std::string broken = handshake.check(valid, ready, value);
            if (!broken.empty()) {
                ++report_.protocol_errors;
                board_.note_failure("clock " + std::to_string(report_.clocks) + ": " + broken);
            }
            if (valid && ready) {
                const bool known = board_.pending() != 0;
                const AngleVector v = known ? board_.front_vector() : AngleVector{};
                board_.observe(value, report_.clocks);
                ++report_.results;
                if (known && opt_.on_result) {
                    try {
                        opt_.on_result(v, value);
                    } catch (const WriteError& e) {
                        stop_on(e);
                    }
                }
                progress_ = true;
            }
            const bool stall = out_stalls_.stalled();
            if (stall) ++report_.out_stall_clocks;
            out_ready.write(!stall);
            if (model_) {
                // Two deltas: the block's edge, then any reaction to new inputs.
                wait(sc_core::SC_ZERO_TIME);
                wait(sc_core::SC_ZERO_TIME);
                model_->step(seen);
                const auto rtl = Design::read(*dut.rootp, golden_.widths());
                if (!(rtl == model_->registers())) {
                    ++report_.cycle_mismatches;
                    board_.note_failure(
                        "clock " + std::to_string(report_.clocks) +
                        ": registers differ from the cycle model\n    rtl:   " + describe(rtl) +
                        "\n    model: " + describe(model_->registers()));
                }
            }

            idle = progress_ ? 0 : idle + 1;
            progress_ = false;
            if (source_done_ && board_.pending() == 0) {
                finish();
                return;
            }
            if (idle > opt_.idle_limit) {
                board_.note_failure("no progress for " + std::to_string(opt_.idle_limit) +
                                    " clocks with " + std::to_string(board_.pending()) +
                                    " results outstanding");
                finish();
                return;
            }
        }
    }

    void finish() {
        done_ = true;
        sc_core::sc_stop();
    }

#if POLARDOT_TRACE
    void dumper() {
        const auto ns = [] {
            return static_cast<std::uint64_t>(
                std::llround(sc_core::sc_time_stamp().to_seconds() * 1e9));
        };
        std::uint64_t clock = 0;
        for (;;) {
            wait(clk.posedge_event());
            // Two deltas: the block's update, then its reaction to the new inputs.
            wait(sc_core::SC_ZERO_TIME);
            wait(sc_core::SC_ZERO_TIME);
            const bool in_window =
                trace_ && clock >= window_.from_clock && clock < window_.to_clock;
            if (in_window) trace_->dump(ns());
            wait(clk.negedge_event());
            wait(sc_core::SC_ZERO_TIME);
            if (in_window) {
                trace_->dump(ns());
                check_trace(clock);
            }
            ++clock;
        }
    }
    // Every 512 clocks: a failed write stops the simulation.
    void check_trace(std::uint64_t clock) {
        if (clock % 512 != 511) return;
        try {
            trace_->check();
        } catch (const WriteError& e) {
            stop_on(e);
        }
    }
    std::unique_ptr<Trace> trace_;
    TraceWindow window_{};
#endif
    // A failed write (result CSV or waveform) in a thread stops the
    // simulation; check_writes() throws it after sc_start() returns (thrown
    // in the thread, it would leave the kernel as an sc_report instead).
    void stop_on(const WriteError& e) {
        if (write_error_.empty()) write_error_ = e.what();
        sc_core::sc_stop();
    }
    std::string write_error_;

    sc_core::sc_signal<bool> rst_n{"rst_n"}, in_valid{"in_valid"}, in_ready{"in_ready"},
        out_valid{"out_valid"}, out_ready{"out_ready"};
    sc_core::sc_signal<std::uint32_t> alpha_n{"alpha_n"}, beta_n{"beta_n"}, alpha_l{"alpha_l"},
        beta_l{"beta_l"}, dot{"dot"};

    const GoldenModel& golden_;
    CycleModel* model_;
    VectorSource source_;
    StreamOptions opt_;
    Scoreboard board_;
    StallPattern in_gaps_, out_stalls_;
    StreamReport report_{};
    bool source_done_ = false;
    bool progress_ = false;
    bool done_ = false;
};

}  // namespace polardot::sim
