// SPDX-License-Identifier: Apache-2.0
#include "polardot/pipe_cycle_model.hpp"

namespace polardot {

bool operator==(const PipeRegisters& a, const PipeRegisters& b) {
    return a.rg1 == b.rg1 && a.rg2 == b.rg2 && a.rg3 == b.rg3 && a.rg4 == b.rg4 &&
           a.valid1 == b.valid1 && a.valid2 == b.valid2 && a.valid3 == b.valid3 && a.rg5 == b.rg5 &&
           a.rg6 == b.rg6 && a.rg7 == b.rg7 && a.out_valid == b.out_valid && a.dot == b.dot;
}

namespace {
struct Enables {
    bool en1, en2, en3, en4;
};
Enables enables(const PipeRegisters& q, bool out_ready) {
    Enables e{};
    e.en4 = !q.out_valid || out_ready;
    e.en3 = !q.valid3 || e.en4;
    e.en2 = !q.valid2 || e.en3;
    e.en1 = !q.valid1 || e.en2;
    return e;
}
}  // namespace

bool PipeCycleModel::in_ready(bool out_ready, bool rst_n) const {
    return rst_n && enables(regs_, out_ready).en1;
}

void PipeCycleModel::step(const BlockInputs& in) {
    if (!in.rst_n) {
        regs_ = PipeRegisters{};
        return;
    }
    const Widths& w = golden_.widths();
    const std::uint32_t m = w.angle_mask();
    const PipeRegisters q = regs_;
    const Enables e = enables(q, in.out_ready);

    if (e.en1 && in.in_valid) {
        regs_.rg1 = in.vector.alpha_n;
        regs_.rg2 = in.vector.beta_n;
        regs_.rg3 = in.vector.alpha_l;
        regs_.rg4 = in.vector.beta_l;
    }
    const std::int32_t g2 = prom_g2_, g1 = prom_g1_, c = prom_c_;  // before this edge
    if (e.en2) {
        prom_g2_ = golden_.table().cos((q.rg1 + q.rg3) & m);
        prom_g1_ = golden_.table().cos((q.rg1 - q.rg3) & m);
        prom_c_ = golden_.table().cos((q.rg2 - q.rg4) & m);
    }
    if (e.en3 && q.valid2) {
        regs_.rg5 = g2;
        regs_.rg6 = g1;
        regs_.rg7 = c;
    }
    if (e.en4 && q.valid3) regs_.dot = combine_dot(w.cos_w, q.rg6, q.rg5, q.rg7);
    if (e.en1) regs_.valid1 = in.in_valid;
    if (e.en2) regs_.valid2 = q.valid1;
    if (e.en3) regs_.valid3 = q.valid2;
    if (e.en4) regs_.out_valid = q.valid3;
}

}  // namespace polardot
