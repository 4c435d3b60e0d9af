// SPDX-License-Identifier: Apache-2.0
// Cycle model of polardot_pipe (one result per clock): the same registers
// and stage enables as rtl/polardot_pipe.v, one call per rising edge.
#pragma once

#include <cstdint>

#include "polardot/fig2_cycle_model.hpp"  // BlockInputs
#include "polardot/golden.hpp"

namespace polardot {

struct PipeRegisters {
    std::uint32_t rg1 = 0, rg2 = 0, rg3 = 0, rg4 = 0;  // stage 1: aN, bN, aL, bL
    bool valid1 = false, valid2 = false, valid3 = false;
    std::int32_t rg5 = 0, rg6 = 0, rg7 = 0;  // stage 3: G2, G1, C
    bool out_valid = false;
    std::int32_t dot = 0;
};
bool operator==(const PipeRegisters& a, const PipeRegisters& b);

class PipeCycleModel {
public:
    static constexpr int kLatency = 4;          // taken in clock 0, out_valid in clock 4
    static constexpr int kClocksPerResult = 1;  // sustained, no stalls

    explicit PipeCycleModel(const GoldenModel& golden) : golden_(golden) {}

    // in_ready depends on out_ready through the stage enables; it is low
    // while rst_n is low (a vector offered during reset is not taken).
    bool in_ready(bool out_ready, bool rst_n = true) const;
    bool out_valid() const { return regs_.out_valid; }
    std::int32_t dot() const { return regs_.dot; }
    const PipeRegisters& registers() const { return regs_; }

    void step(const BlockInputs& in);

private:
    const GoldenModel& golden_;
    PipeRegisters regs_{};
    std::int32_t prom_g2_ = 0, prom_g1_ = 0, prom_c_ = 0;  // PROM1 copies' output registers
};

}  // namespace polardot
