// SPDX-License-Identifier: Apache-2.0
// drive_pins: the one loop that drives a block's pins, clock by clock.
//
// The checked stream of polardot-sim and the tests (run_stream: stalls,
// reset, scoreboard, cycle model) and the cycle-accurate TLM target (one
// transaction) are this loop with a policy.  The SystemC bench drives the
// same pins from sc_clock threads instead, and shares the protocol checks
// below (HandshakeChecks).  Two loops stay written out, in
// sim/bench/bench_loops.hpp, because they are what the bench measures: the
// bare loop and the exhaustive sweep ran 14% and 21% slower as policies of
// drive_pins (Fig. 2 block, polardot-bench --only bare sweep, 2026-12-15:
// 3.43e6 against 3.97e6 and 3.02e6 against 3.84e6 results/s), the policy's
// state living in memory across each eval() where the hand loop keeps it
// in registers.
//
// A clock: the policy chooses the pins, the block settles (eval), the
// policy reads what the block shows before the edge, the rising edge, and
// the policy sees the clock after it:
//
//   while (policy.more()) {
//       in = policy.inputs();          set_inputs(in); eval();
//       policy.sample(in, pins);       pins = {in_ready, out_valid, dot}
//       tick_settled();                the edge: pins unchanged since eval()
//       policy.edge(in, pins);
//   }
//
// Dut needs set_inputs(BlockInputs), eval(), in_ready(), out_valid(),
// dot() and tick_settled() (BlockDut, sim/harness/block_dut.hpp).
#pragma once

#include <cstdint>
#include <string>

#include "polardot/fig2_cycle_model.hpp"

namespace polardot::sim {

// What the block shows on its outputs once its inputs have settled.
struct PinSample {
    bool in_ready = false;
    bool out_valid = false;
    std::int32_t dot = 0;  // sign-extended dot_o
};

template <class Dut, class Policy>
void drive_pins(Dut& dut, Policy& policy) {
    while (policy.more()) {
        const BlockInputs in = policy.inputs();
        dut.set_inputs(in);
        dut.eval();
        const PinSample pins{dut.in_ready(), dut.out_valid(), dut.dot()};
        policy.sample(in, pins);
        dut.tick_settled();
        policy.edge(in, pins);
    }
}

// The handshake rules a driver checks on every clock outside reset: a
// stalled output holds its value (valid stays high, dot stays put) until
// it is taken.  check() returns "" or what was broken.
class HandshakeChecks {
public:
    std::string check(bool out_valid, bool out_ready, std::int32_t dot) {
        std::string broken;
        if (held_ && (!out_valid || dot != held_dot_)) {
            broken = "output changed while stalled (valid " + std::to_string(out_valid) + ", dot " +
                     std::to_string(held_dot_) + " -> " + std::to_string(dot) + ")";
        }
        held_ = out_valid && !out_ready;
        held_dot_ = dot;
        return broken;
    }
    // A reset: the block holds nothing any more.
    void forget() { held_ = false; }

private:
    bool held_ = false;  // last clock: out_valid high and out_ready low
    std::int32_t held_dot_ = 0;
};

}  // namespace polardot::sim
