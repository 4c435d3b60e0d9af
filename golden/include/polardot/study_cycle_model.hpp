// SPDX-License-Identifier: Apache-2.0
// Cycle model of the blocks built on the shared shell, rtl/polardot_shell.v
// (either mode, with its output side rtl/polardot_outstage.v and STAGES
// arithmetic stages): the cost study's polar blocks (polardot_polar at each
// FORMULA, polardot_paper_fast) and the pipelined block polardot_pipe.  The
// shell's registers, the spares of its two skid buffers
// (rtl/polardot_skid.v) among them, one call per rising edge.  The formula enters through
// FormulaModel::lookup_angles() and FormulaModel::combine().
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "polardot/fig2_cycle_model.hpp"  // BlockInputs
#include "polardot/formulas.hpp"
#include "polardot/golden.hpp"

namespace polardot {

struct StudyRegisters {
    // The input skid buffer (u_shell.u_skid): a word taken while held_q
    // could not take it.
    bool in_spare_valid = false;
    std::uint64_t in_spare = 0;
    std::uint64_t held = 0;  // {aN, bN, aL, bL} (RG1..RG4), ANGLE_W bits each, aN on top
    // ONE_PROM = 0: valid bits of held_q, the PROM reads and cos_q.
    bool valid1 = false, valid2 = false, valid3 = false;
    // ONE_PROM = 1: the read sequencer.
    bool busy = false;
    std::uint32_t phase = 0;
    bool rd_valid = false;
    std::uint32_t rd_idx = 0;
    bool set_valid = false;
    std::array<std::int32_t, 5> cos{};  // cos_q, in the order of the lookups (pipe: RG5..RG7)
    std::uint32_t stage_valid = 0;      // bit j-1: arithmetic stage j
    bool out_valid = false;
    std::int32_t dot = 0;
    // The output skid buffer (u_shell.u_out.u_skid): a result dot_q handed
    // on while the port stalled; the port shows it first.
    bool out_spare_valid = false;
    std::int32_t out_spare = 0;
};
bool operator==(const StudyRegisters& a, const StudyRegisters& b);
std::string describe(const StudyRegisters& r);

class StudyCycleModel {
public:
    // formula: the block's formula model (it must outlive the cycle model).
    StudyCycleModel(const FormulaModel& formula, bool one_prom, int stages);
    // polardot_pipe: formula (7), three PROM1 copies, no arithmetic stage, at
    // the golden model's widths (its own formula model, made here).
    explicit StudyCycleModel(const GoldenModel& golden);

    // in_ready_o: the input skid's spare is empty; low while rst_n is low (a
    // vector offered during reset is not taken).  out_ready does not reach
    // it (the skid buffers cut that path); the parameter keeps the
    // interface of Fig2CycleModel::in_ready.
    bool in_ready(bool out_ready, bool rst_n = true) const;
    const StudyRegisters& registers() const { return regs_; }
    void step(const BlockInputs& in);

    // Latency (vector taken in clock 0, on dot_o from this clock) and
    // clocks per result without stalls.
    int latency() const;
    int clocks_per_result() const { return one_prom_ ? lookups_ : 1; }

private:
    bool take() const;     // the arithmetic takes cos_q this edge
    bool in_take() const;  // held_q (or the read sequencer) takes a word this edge
    FormulaModel::Lookups addresses(std::uint64_t held) const;  // angle codes of the lookups

    std::shared_ptr<const FormulaModel> own_formula_;  // the pipe's, when made here
    const FormulaModel& formula_;
    bool one_prom_;
    int stages_;
    int lookups_;
    StudyRegisters regs_{};
    std::array<std::int32_t, 5> prom_{};       // PROM1 output registers (no reset, as in the RTL)
    std::array<std::int32_t, 4> stage_dot_{};  // result carried by each arithmetic stage
};

}  // namespace polardot
