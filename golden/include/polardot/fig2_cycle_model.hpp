// SPDX-License-Identifier: Apache-2.0
// Cycle model of polardot_fig2: the same registers, the same next-state
// logic, one call per rising clock edge.  Given the same inputs it predicts
// RG1..RG7, the handshake signals and the output on every clock.
#pragma once

#include <cstdint>

#include "polardot/golden.hpp"

namespace polardot {

// The registers of rtl/polardot_fig2.v that the testbench compares.
struct Fig2Registers {
    std::uint32_t rg1 = 0, rg2 = 0, rg3 = 0, rg4 = 0;  // aN, bN, aL, bL
    bool busy = false;                                 // RG1..RG4 still being read
    std::uint32_t phase = 0;                           // MX1 select: 0 SUM1, 1 SUM2, 2 SUM3
    bool rd_valid = false;                             // PROM1 output holds a read
    std::uint32_t rd_sel = 0;                          // ... of this sum
    std::int32_t rg5 = 0, rg6 = 0, rg7 = 0;            // G2, G1, C
    bool rg567_valid = false;
    bool out_valid = false;
    std::int32_t dot = 0;
};
bool operator==(const Fig2Registers& a, const Fig2Registers& b);

// What the block's input pins see during one clock.
struct BlockInputs {
    bool rst_n = true;
    bool in_valid = false;
    AngleVector vector{};
    bool out_ready = false;
};

class Fig2CycleModel {
public:
    static constexpr int kLatency = 6;          // taken in clock 0, out_valid in clock 6
    static constexpr int kClocksPerResult = 3;  // sustained, no stalls

    explicit Fig2CycleModel(const GoldenModel& golden) : golden_(golden) {}

    // Outputs during the current clock, a function of the registers and
    // rst_n alone (in_ready does not depend on out_ready; the argument is for
    // symmetry with StudyCycleModel).  in_ready is low while rst_n is low: a
    // vector offered during reset is not taken.
    bool in_ready(bool out_ready = false, bool rst_n = true) const {
        (void)out_ready;
        return rst_n && (!regs_.busy || regs_.phase == 2);
    }
    bool out_valid() const { return regs_.out_valid; }
    std::int32_t dot() const { return regs_.dot; }
    const Fig2Registers& registers() const { return regs_; }

    // Apply one rising edge (or, with rst_n low, the asynchronous reset).
    void step(const BlockInputs& in);

private:
    const GoldenModel& golden_;
    Fig2Registers regs_{};
    std::int32_t prom_cos_ = 0;  // PROM1 output register (not reset, as in RTL)
};

}  // namespace polardot
