// SPDX-License-Identifier: Apache-2.0
// The Verilated blocks of the cost study (polardot_kim, polardot_ikedo,
// polardot_pts, polardot_paper, polardot_paper_fast, polardot_cart) for
// run_stream(): results checked against the formula's bit-exact model on
// the scoreboard, the shell's registers against StudyCycleModel.
//
// Probe reads the shell's registers (StudyRegisters) from the Verilated
// root structure, for the cycle model (StudyCycleModel) to compare every
// clock; NoProbe reads nothing.
#pragma once

#include <cstdint>

#include "polardot/fig2_cycle_model.hpp"
#include "polardot/formulas.hpp"
#include "harness/block_dut.hpp"
#include "harness/harness.hpp"
#include "polardot/study_cycle_model.hpp"

namespace polardot::sim {

// Bits [lo, lo + width) of a Verilated value: a QData, or a VlWide.
inline std::uint64_t verilated_bits(std::uint64_t v, int lo, int width) {
    return (v >> lo) & ((std::uint64_t{1} << width) - 1U);
}
template <std::size_t Words>
std::uint64_t verilated_bits(const VlWide<Words>& v, int lo, int width) {
    std::uint64_t r = 0;
    for (int b = 0; b < width; ++b) {
        const int i = lo + b;
        r |= static_cast<std::uint64_t>((v[static_cast<std::size_t>(i / 32)] >> (i % 32)) & 1U)
             << b;
    }
    return r;
}

struct NoProbe {
    using Registers = Fig2Registers;
    template <class Root>
    static Registers read(const Root&, const Widths&) {
        return {};
    }
};

// A Probe for a polar block whose shell sits under PATH in the root
// structure (polardot_kim__DOT__, or polardot_paper_fast__DOT__u_paper__DOT__
// for the wrapper).  Verilator names registers by their RTL paths, so the
// names are pasted here once per path; the fields of the other mode are
// never named (if constexpr).
#define POLARDOT_STUDY_PROBE(NAME, PATH)                                                        \
    template <int Lookups, bool OneProm, int Stages>                                            \
    struct NAME {                                                                               \
        using Registers = StudyRegisters;                                                       \
        template <class Root>                                                                   \
        static Registers read(const Root& r, const Widths& w) {                                 \
            StudyRegisters g;                                                                   \
            g.held = r.PATH##u_lookups__DOT__held_q;                                            \
            const int cw = w.cos_w + 1;                                                         \
            for (int k = 0; k < Lookups; ++k) {                                                 \
                g.cos[static_cast<std::size_t>(k)] =                                            \
                    sign_extend(verilated_bits(r.PATH##u_lookups__DOT__cos_q, k * cw, cw), cw); \
            }                                                                                   \
            if constexpr (OneProm) {                                                            \
                g.busy = r.PATH##u_lookups__DOT__g_one__DOT__busy_q != 0;                       \
                g.phase = r.PATH##u_lookups__DOT__g_one__DOT__phase_q;                          \
                g.rd_valid = r.PATH##u_lookups__DOT__g_one__DOT__rd_valid_q != 0;               \
                g.rd_idx = r.PATH##u_lookups__DOT__g_one__DOT__rd_idx_q;                        \
                g.set_valid = r.PATH##u_lookups__DOT__g_one__DOT__set_valid_q != 0;             \
            } else {                                                                            \
                const unsigned v = r.PATH##u_lookups__DOT__g_copies__DOT__valid_q;              \
                g.valid1 = (v & 1U) != 0;                                                       \
                g.valid2 = (v & 2U) != 0;                                                       \
                g.valid3 = (v & 4U) != 0;                                                       \
            }                                                                                   \
            if constexpr (Stages > 0) {                                                         \
                g.stage_valid = r.PATH##u_out__DOT__g_stages__DOT__valid_q;                     \
            }                                                                                   \
            g.out_valid = r.PATH##u_out__DOT__out_valid_q != 0;                                 \
            g.dot = sign_extend(r.PATH##u_out__DOT__dot_q, w.cos_w + 2);                        \
            return g;                                                                           \
        }                                                                                       \
    };

POLARDOT_STUDY_PROBE(KimProbe, polardot_kim__DOT__)
POLARDOT_STUDY_PROBE(IkedoProbe, polardot_ikedo__DOT__)
POLARDOT_STUDY_PROBE(PtsProbe, polardot_pts__DOT__)
POLARDOT_STUDY_PROBE(PaperProbe, polardot_paper__DOT__)
POLARDOT_STUDY_PROBE(PaperFastProbe, polardot_paper_fast__DOT__u_paper__DOT__)
#undef POLARDOT_STUDY_PROBE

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
