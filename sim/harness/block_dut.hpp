// SPDX-License-Identifier: Apache-2.0
// BlockDut: the pins and registers of a Verilated polardot_fig2 or
// polardot_pipe, for run_stream().  VModel is the Verilated class (any
// ANGLE_W / COS_W build); Design says which block it is and how to read its
// registers from the model's root structure, where Verilator keeps them
// under their RTL names (polardot_fig2__DOT__rg5_q; polardot_pipe's are its
// shell's, read by the shell probe of sim/harness/shell_probe.hpp).
// Marking them public_flat_rd instead would add VerilatedScope objects,
// whose destructors deadlock in Verilator 5.006 when two models are alive.
#pragma once

#include <cstdint>

#include "polardot/fig2_cycle_model.hpp"
#include "polardot/prom_locate.hpp"
#include "harness/harness.hpp"
#include "harness/shell_probe.hpp"
#include "harness/verilated_bits.hpp"
#include "polardot/study_cycle_model.hpp"

namespace polardot::sim {

// The registers of polardot_fig2, read from a Verilated root structure
// (C++ or SystemC build alike).
template <class Root>
Fig2Registers read_fig2_registers(const Root& rt, const Widths& widths) {
    const auto* r = &rt;
    const int cos_bits = widths.cos_w + 1;
    Fig2Registers g;
    g.rg1 = r->polardot_fig2__DOT__rg1_q;
    g.rg2 = r->polardot_fig2__DOT__rg2_q;
    g.rg3 = r->polardot_fig2__DOT__rg3_q;
    g.rg4 = r->polardot_fig2__DOT__rg4_q;
    g.busy = r->polardot_fig2__DOT__busy_q != 0;
    g.phase = r->polardot_fig2__DOT__phase_q;
    g.rd_valid = r->polardot_fig2__DOT__rd_valid_q != 0;
    g.rd_sel = r->polardot_fig2__DOT__rd_sel_q;
    g.rg5 = sign_extend(r->polardot_fig2__DOT__rg5_q, cos_bits);
    g.rg6 = sign_extend(r->polardot_fig2__DOT__rg6_q, cos_bits);
    g.rg7 = sign_extend(r->polardot_fig2__DOT__rg7_q, cos_bits);
    g.rg567_valid = r->polardot_fig2__DOT__rg567_valid_q != 0;
    g.out_valid = r->polardot_fig2__DOT__out_valid_q != 0;
    g.dot = sign_extend(r->polardot_fig2__DOT__dot_q, widths.cos_w + 2);
    return g;
}

// polardot_pipe is its shell (rtl/polardot_shell.v) with three lookups,
// three PROM1 copies and no arithmetic stage: its registers are the shell's.
POLARDOT_SHELL_PROBE(PipeShellProbe, polardot_pipe__DOT__)

// The two blocks: their registers, cycle models, names, and the latency
// (taken in clock 0, on dot_o from this clock) and clocks per result their
// RTL headers document.
struct Fig2Design {
    using Registers = Fig2Registers;
    using CycleModel = Fig2CycleModel;
    static constexpr const char* kName = "seq";
    static constexpr const char* kTitle = "seq (Fig. 2, one PROM)";
    static constexpr int kLatency = Fig2CycleModel::kLatency;
    static constexpr int kClocksPerResult = Fig2CycleModel::kClocksPerResult;
    template <class Root>
    static Registers read(const Root& r, const Widths& w) {
        return read_fig2_registers(r, w);
    }
};
// The pipe's cycle model is the shell's, StudyCycleModel, made from the
// golden model as polardot_pipe has it (formula (7), three PROM1 copies, no
// arithmetic stage).
struct PipeDesign {
    using Probe = PipeShellProbe<3, false, 0>;
    using Registers = Probe::Registers;
    using CycleModel = StudyCycleModel;
    static constexpr const char* kName = "pipe";
    static constexpr const char* kTitle = "pipe (one result per clock, three PROM1 copies)";
    static constexpr int kLatency = 4;
    static constexpr int kClocksPerResult = 1;
    template <class Root>
    static Registers read(const Root& r, const Widths& w) {
        return Probe::read(r, w);
    }
};

// A Design that reads no register: the block is checked by its results
// alone (no cycle model).
struct NoProbe {
    using Registers = Fig2Registers;
    template <class Root>
    static Registers read(const Root&, const Widths&) {
        return {};
    }
};

template <class VModel, class Design, class Trace = DefaultTrace>
class BlockDut {
public:
    using Registers = typename Design::Registers;

    // PROM1's table comes from prom_table() (polardot/prom_locate.hpp): the
    // tool's --prom-dir, $POLARDOT_PROM_DIR or prom/ next to the executable,
    // checked against the golden model's table; throws PromError when none.
    BlockDut(const Widths& widths, bool tracing_allowed)
        : widths_(widths), harness_(tracing_allowed, prom_table(widths)) {
        auto& t = harness_.top();
        t.rst_ni = 0;
        t.in_valid_i = 0;
        t.out_ready_i = 0;
        harness_.eval();
        t.rst_ni = 1;
        harness_.eval();
    }

    Harness<VModel, Trace>& harness() { return harness_; }

    void set_inputs(const BlockInputs& in) {
        auto& t = harness_.top();
        t.rst_ni = in.rst_n;
        t.in_valid_i = in.in_valid;
        t.alpha_n_i = in.vector.alpha_n;
        t.beta_n_i = in.vector.beta_n;
        t.alpha_l_i = in.vector.alpha_l;
        t.beta_l_i = in.vector.beta_l;
        t.out_ready_i = in.out_ready;
    }
    void eval() { harness_.eval(); }
    void tick() { harness_.tick(); }
    void tick_settled() { harness_.tick_settled(); }  // eval() was called since set_inputs()
    std::uint64_t clocks() const { return harness_.clocks(); }

    bool in_ready() const { return harness_.top().in_ready_o != 0; }
    bool out_valid() const { return harness_.top().out_valid_o != 0; }
    std::int32_t dot() const { return sign_extend(harness_.top().dot_o, widths_.cos_w + 2); }

    Registers registers() const { return Design::read(*harness_.top().rootp, widths_); }

private:
    Widths widths_;
    Harness<VModel, Trace> harness_;
};

template <class VModel, class Trace = DefaultTrace>
using Fig2Dut = BlockDut<VModel, Fig2Design, Trace>;
template <class VModel, class Trace = DefaultTrace>
using PipeDut = BlockDut<VModel, PipeDesign, Trace>;

}  // namespace polardot::sim
