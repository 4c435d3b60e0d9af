// SPDX-License-Identifier: Apache-2.0
// The Verilated blocks of the cost study (polardot_polar at each FORMULA,
// polardot_paper_fast, polardot_cart) for run_stream(): results checked
// against the formula's bit-exact model on the scoreboard, the shell's
// registers against StudyCycleModel.
//
// Probe reads the shell's registers (StudyRegisters) from the Verilated
// root structure, for the cycle model (StudyCycleModel) to compare every
// clock (NoProbe, in block_dut.hpp, reads nothing).
#pragma once

#include <cstdint>

#include "polardot/fig2_cycle_model.hpp"
#include "polardot/formulas.hpp"
#include "harness/block_dut.hpp"
#include "harness/harness.hpp"
#include "harness/shell_probe.hpp"
#include "polardot/study_cycle_model.hpp"

namespace polardot::sim {

// The shell probes of the polar study blocks (sim/harness/shell_probe.hpp):
// every formula is polardot_polar, its shell at polardot_polar.u_shell;
// polardot_paper_fast has it one level down, in u_polar.
POLARDOT_SHELL_PROBE(PolarProbe, polardot_polar__DOT__)
POLARDOT_SHELL_PROBE(PaperFastProbe, polardot_paper_fast__DOT__u_polar__DOT__)

// The polar study blocks have the Fig. 2 block's pins: they run as
// BlockDut<VModel, Probe>.  The Cartesian block takes six components, which
// set_inputs() derives from the angle codes with the same
// FormulaModel::cartesian() the expected results use.
template <class VModel>
class CartesianDut : public BlockDut<VModel, NoProbe> {
public:
    explicit CartesianDut(const FormulaModel& formula)
        : BlockDut<VModel, NoProbe>(formula.widths(), false), formula_(formula) {}

    void set_inputs(const BlockInputs& in) {
        auto& t = this->harness().top();
        t.rst_ni = in.rst_n;
        t.in_valid_i = in.in_valid;
        t.out_ready_i = in.out_ready;
        const CartesianVector n = formula_.cartesian(in.vector.alpha_n, in.vector.beta_n);
        const CartesianVector l = formula_.cartesian(in.vector.alpha_l, in.vector.beta_l);
        t.nx_i = pin(n.x);
        t.ny_i = pin(n.y);
        t.nz_i = pin(n.z);
        t.lx_i = pin(l.x);
        t.ly_i = pin(l.y);
        t.lz_i = pin(l.z);
    }

private:
    // A signed component on a (cos_w + 1)-bit input port.
    std::uint32_t pin(std::int32_t component) const {
        const int bits = formula_.widths().cos_w + 1;
        return static_cast<std::uint32_t>(component) & ((std::uint32_t{1} << bits) - 1U);
    }

    const FormulaModel& formula_;
};

}  // namespace polardot::sim
