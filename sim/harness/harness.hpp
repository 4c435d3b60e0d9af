// SPDX-License-Identifier: Apache-2.0
// Harness: one template for any Verilated model with clk_i.
//
// The VerilatedContext and the model live in unique_ptrs; tick() settles the
// inputs with the clock low, then raises and lowers it (ZipCPU's TESTB
// pattern).  Tracing is opt-in: the context is told about tracing only when
// the harness is built with tracing allowed, and a clock outside the trace
// window costs one branch.
#pragma once

#include <verilated.h>

#ifndef POLARDOT_TRACE
#define POLARDOT_TRACE 1
#endif
#include "harness/checked_trace.hpp"

#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/trace_window.hpp"

namespace polardot::sim {

#if POLARDOT_TRACE
using VcdTrace = CheckedVcdC;  // write errors reported (checked_trace.hpp)
using FstTrace = CheckedFstC;
#else
struct VcdTrace {};  // tracing compiled out: open_trace() throws
struct FstTrace {};
#endif
using DefaultTrace = VcdTrace;

// Trace is VcdTrace or FstTrace, matching how VModel was built (--trace or
// --trace-fst).
template <class VModel, class Trace = DefaultTrace>
class Harness {
public:
    // tracing_allowed: whether open_vcd() may be called later.
    // prom_file: PROM1's table, passed to the model as +polardot_prom=<path>
    // before its first eval (the initial block of rtl/polardot_rom.v reads
    // it); "" leaves the model with the PROM_FILE it was built with.
    // plusargs: more "+name=value" arguments for the model (the shader's
    // tables: +polardot_bump=, +polardot_spec=, rtl/polardot_ram.v).
    explicit Harness(bool tracing_allowed = false, const std::string& prom_file = {},
                     const std::vector<std::string>& plusargs = {})
        : context_(std::make_unique<VerilatedContext>()), tracing_allowed_(tracing_allowed) {
        std::vector<std::string> args;
        if (!prom_file.empty()) args.push_back("+polardot_prom=" + prom_file);
        args.insert(args.end(), plusargs.begin(), plusargs.end());
        // Even none: a model whose ROMs ask for a plusarg aborts unless the
        // context has been given its arguments.
        std::vector<const char*> argv;
        argv.reserve(args.size());
        for (const std::string& arg : args) argv.push_back(arg.c_str());
        context_->commandArgsAdd(static_cast<int>(argv.size()), argv.data());
        // $value$plusargs reads the thread's context: make it this one.
        Verilated::threadContextp(context_.get());
        context_->traceEverOn(tracing_allowed);
        context_->timeunit(-9);       // ns
        context_->timeprecision(-9);  // ns
        model_ = std::make_unique<VModel>(context_.get(), "TOP");
        model_->clk_i = 0;
        model_->eval();
    }

    Harness(const Harness&) = delete;
    Harness& operator=(const Harness&) = delete;

    // A trace not closed by close_trace() is abandoned: its temporary is
    // removed and nothing appears under its name.
    ~Harness() { model_->final(); }

    VModel& top() { return *model_; }
    const VModel& top() const { return *model_; }
    std::uint64_t clocks() const { return clocks_; }

    // Dump every signal to a VCD (or FST) file for the clocks in
    // [window.from, window.to), written through the output layer: the file
    // appears under path only when close_trace() succeeds.  A failed write
    // throws WriteError from tick() within kCheckEvery dumps.
    void open_trace(const std::string& path, TraceWindow window = {}) {
        if (!tracing_allowed_) throw std::logic_error("Harness built without tracing allowed");
#if POLARDOT_TRACE
        trace_ = std::make_unique<Trace>();
        model_->trace(trace_.get(), 99);
        trace_->open_checked(path);
        window_ = window;
#else
        (void)path;
        (void)window;
        throw std::runtime_error("built with POLARDOT_TRACE=OFF: no waveform tracing");
#endif
    }

    // Flush, close and move the trace into place; throws WriteError.
    void close_trace() {
#if POLARDOT_TRACE
        if (trace_) {
            const std::unique_ptr<Trace> trace = std::move(trace_);
            trace->commit();
        }
#endif
    }

    // Settle combinational logic after the inputs changed (clock unchanged).
    void eval() {
        model_->eval();
        settled_ = true;
    }

    // One clock period of 10 ns: the inputs set since the last tick settle
    // with clk low at +1 ns, rising edge at +5 ns, falling edge at +10 ns.
    // After tick() the outputs are those after the rising edge.
    void tick() {
        eval();
        tick_settled();
    }

    // tick() for a caller that has called eval() since it last set an
    // input (to read in_ready or out_valid before the edge): the same
    // clock and the same trace, one evaluation fewer.  Without that eval()
    // (two ticks in a row) it evaluates first, so that the model sees the
    // clock low before the rising edge.
    void tick_settled() {
        if (!settled_) model_->eval();
        settled_ = false;
        context_->timeInc(1);
        dump();
        context_->timeInc(4);
        model_->clk_i = 1;
        model_->eval();
        dump();
        context_->timeInc(5);
        model_->clk_i = 0;
        // No logic of these blocks moves on the falling edge, so without a
        // trace the edge is left for the next eval() to see together with
        // the next inputs: two evaluations a clock instead of three.
        if (tracing()) {
            model_->eval();
            dump();
        }
        ++clocks_;
    }

private:
    bool tracing() const {
#if POLARDOT_TRACE
        return trace_ != nullptr;
#else
        return false;
#endif
    }
    void dump() {
#if POLARDOT_TRACE
        if (trace_ && clocks_ >= window_.from_clock && clocks_ < window_.to_clock) {
            trace_->dump(context_->time());
            if (++dumps_unchecked_ == kCheckEvery) {
                dumps_unchecked_ = 0;
                trace_->check();
            }
        }
#endif
    }

    std::unique_ptr<VerilatedContext> context_;
    std::unique_ptr<VModel> model_;
#if POLARDOT_TRACE
    std::unique_ptr<Trace> trace_;
    TraceWindow window_{};
    static constexpr unsigned kCheckEvery = 1024;  // dumps between write checks
    unsigned dumps_unchecked_ = 0;
#endif
    bool tracing_allowed_;
    bool settled_ = false;  // eval() since the last edge
    std::uint64_t clocks_ = 0;
};

}  // namespace polardot::sim
