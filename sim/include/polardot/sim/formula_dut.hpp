// FormulaDut: the pins of a Verilated block of the cost study (polardot_kim,
// polardot_ikedo, polardot_pts, polardot_paper, polardot_cart), for
// run_stream() without a cycle model: the results are checked against the
// formula's bit-exact model on the scoreboard, the handshakes by the driver.
//
// The polar blocks take the four angle codes; the Cartesian block takes six
// components, which set_inputs() derives from the angle codes with the same
// FormulaModel::cartesian() the expected results use.
#pragma once

#include <cstdint>

#include "polardot/fig2_cycle_model.hpp"
#include "polardot/formulas.hpp"
#include "polardot/sim/fig2_dut.hpp"
#include "polardot/sim/harness.hpp"

namespace polardot::sim {

template <class VModel, bool Cartesian = false>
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
    // No cycle model for these blocks (run_stream is given none).
    Fig2Registers registers() const { return {}; }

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
