// SPDX-License-Identifier: Apache-2.0
#include "polardot/fig2_cycle_model.hpp"

namespace polardot {

bool operator==(const Fig2Registers& a, const Fig2Registers& b) {
    return a.rg1 == b.rg1 && a.rg2 == b.rg2 && a.rg3 == b.rg3 && a.rg4 == b.rg4 &&
           a.busy == b.busy && a.phase == b.phase && a.rd_valid == b.rd_valid &&
           a.rd_sel == b.rd_sel && a.rg5 == b.rg5 && a.rg6 == b.rg6 && a.rg7 == b.rg7 &&
           a.rg567_valid == b.rg567_valid && a.out_valid == b.out_valid && a.dot == b.dot;
}

void Fig2CycleModel::step(const BlockInputs& in) {
    if (!in.rst_n) {
        regs_ = Fig2Registers{};
        return;
    }
    const Widths& w = golden_.widths();
    const std::uint32_t m = w.angle_mask();
    const Fig2Registers q = regs_;  // current values; regs_ becomes the next ones

    // Combinational values of this clock.
    const std::uint32_t sum1 = (q.rg1 + q.rg3) & m;
    const std::uint32_t sum2 = (q.rg1 - q.rg3) & m;
    const std::uint32_t sum3 = (q.rg2 - q.rg4) & m;
    const std::uint32_t mx1 = q.phase == 0 ? sum1 : q.phase == 1 ? sum2 : sum3;
    const bool out_free = !q.out_valid || in.out_ready;
    const bool freeze = q.rd_valid && q.rd_sel == 0 && q.rg567_valid && !out_free;
    const bool read_en = !freeze;
    const bool in_ready = !q.busy || q.phase == 2;
    const bool in_fire = in.in_valid && in_ready;
    const bool capture = read_en && q.rd_valid;
    const std::int32_t sum6_dot = combine_dot(w.cos_w, q.rg6, q.rg5, q.rg7);
    const std::int32_t prom_now = prom_cos_;  // PROM1 output: the read of an earlier edge

    // Read stage.
    if (read_en) {
        prom_cos_ = golden_.table().cos(mx1);
        regs_.rd_valid = q.busy;
        regs_.rd_sel = q.phase;
        if (in_fire) {
            regs_.rg1 = in.vector.alpha_n;
            regs_.rg2 = in.vector.beta_n;
            regs_.rg3 = in.vector.alpha_l;
            regs_.rg4 = in.vector.beta_l;
            regs_.busy = true;
            regs_.phase = 0;
        } else if (q.busy) {
            if (q.phase == 2) {
                regs_.busy = false;
                regs_.phase = 0;
            } else {
                regs_.phase = q.phase + 1;
            }
        }
    }

    // RG5..RG7, from the PROM1 output of this clock.
    if (capture && q.rd_sel == 0) regs_.rg5 = prom_now;
    if (capture && q.rd_sel == 1) regs_.rg6 = prom_now;
    if (capture && q.rd_sel == 2) regs_.rg7 = prom_now;
    if (capture && q.rd_sel == 2) {
        regs_.rg567_valid = true;
    } else if (out_free) {
        regs_.rg567_valid = false;
    }

    // Output register.
    if (out_free) {
        regs_.out_valid = q.rg567_valid;
        if (q.rg567_valid) regs_.dot = sum6_dot;
    }
}

}  // namespace polardot
