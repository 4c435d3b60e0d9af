// FormulaDut: the pins of a Verilated block of the cost study (polardot_kim,
// polardot_ikedo, polardot_pts, polardot_paper, polardot_cart), for
// run_stream() without a cycle model: the results are checked against the
// formula's bit-exact model on the scoreboard, the handshakes by the driver.
//
// The polar blocks take the four angle codes; the Cartesian block takes six
// components, which set_inputs() derives from the angle codes with the same
// FormulaModel::cartesian() the expected results use.
//
// Probe reads the shell's registers (StudyRegisters) from the Verilated
// root structure, for the cycle model (StudyCycleModel) to compare every
// clock; NoProbe reads nothing.
#pragma once

#include <cstdint>

#include "polardot/fig2_cycle_model.hpp"
#include "polardot/formulas.hpp"
#include "polardot/study_cycle_model.hpp"
#include "polardot/sim/fig2_dut.hpp"
#include "polardot/sim/harness.hpp"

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
        r |= static_cast<std::uint64_t>((v[static_cast<std::size_t>(i / 32)] >> (i % 32)) & 1U) << b;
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

template <class VModel, bool Cartesian = false, class Probe = NoProbe>
class FormulaDut {
public:
    explicit FormulaDut(const FormulaModel& formula) : formula_(formula), harness_(false) {
        auto& t = harness_.top();
        t.rst_ni = 0;
        t.in_valid_i = 0;
        t.out_ready_i = 0;
        harness_.eval();
        t.rst_ni = 1;
        harness_.eval();
    }

    void set_inputs(const BlockInputs& in) {
        auto& t = harness_.top();
        t.rst_ni = in.rst_n;
        t.in_valid_i = in.in_valid;
        t.out_ready_i = in.out_ready;
        const AngleVector& v = in.vector;
        if constexpr (Cartesian) {
            const CartesianVector n = formula_.cartesian(v.alpha_n, v.beta_n);
            const CartesianVector l = formula_.cartesian(v.alpha_l, v.beta_l);
            t.nx_i = pin(n.x);
            t.ny_i = pin(n.y);
            t.nz_i = pin(n.z);
            t.lx_i = pin(l.x);
            t.ly_i = pin(l.y);
            t.lz_i = pin(l.z);
        } else {
            t.alpha_n_i = v.alpha_n;
            t.beta_n_i = v.beta_n;
            t.alpha_l_i = v.alpha_l;
            t.beta_l_i = v.beta_l;
        }
    }
    void eval() { harness_.eval(); }
    void tick() { harness_.tick(); }
    std::uint64_t clocks() const { return harness_.clocks(); }

    bool in_ready() const { return harness_.top().in_ready_o != 0; }
    bool out_valid() const { return harness_.top().out_valid_o != 0; }
    std::int32_t dot() const {
        return sign_extend(harness_.top().dot_o, formula_.widths().cos_w + 2);
    }
    typename Probe::Registers registers() const {
        return Probe::read(*harness_.top().rootp, formula_.widths());
    }

private:
    // A signed component on a (cos_w + 1)-bit input port.
    std::uint32_t pin(std::int32_t component) const {
        const int bits = formula_.widths().cos_w + 1;
        return static_cast<std::uint32_t>(component) & ((std::uint32_t{1} << bits) - 1U);
    }

    const FormulaModel& formula_;
    Harness<VModel> harness_;
};

}  // namespace polardot::sim
