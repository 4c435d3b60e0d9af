// SPDX-License-Identifier: Apache-2.0
// The reset contract every block keeps (docs/datapath.md, "Reset"): while
// rst_ni is low, in_ready_o and out_valid_o are low on every clock, even with
// in_valid_i high; a vector offered then never comes out once reset ends,
// and neither does a result that was in flight when reset began.
#pragma once

#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "polardot/fig2_cycle_model.hpp"
#include "vectors/stimulus.hpp"

namespace polardot::tb {

// dut: a BlockDut-like block (set_inputs, eval, tick, in_ready, out_valid,
// dot), fresh from its constructor.  model: its bit-exact results (dot).
// traffic: fill the block first (vectors in, output stalled), so reset
// meets results in flight.  reset_clocks: how long rst_ni stays low.
// ready_model: called as ready_model(out_ready) during reset, the cycle
// model's in_ready with rst_n low (nullptr: none).
template <class Dut, class Model, class ReadyModel>
void check_reset_contract(Dut& dut, const Model& model, const Widths& w, bool traffic,
                          int reset_clocks, const ReadyModel& ready_model) {
    sim::RandomVectors rnd(w, 4242);
    BlockInputs in{};
    in.rst_n = true;
    std::uint64_t taken_before = 0;
    if (traffic) {
        in.out_ready = false;
        in.in_valid = true;
        in.vector = rnd.next();
        for (int clock = 0; clock < 16; ++clock) {
            dut.set_inputs(in);
            dut.eval();
            const bool taken = dut.in_ready();
            dut.tick();
            if (taken) {
                ++taken_before;
                in.vector = rnd.next();  // valid stays high: the next vector
            }
        }
        REQUIRE(taken_before > 0);
        dut.set_inputs(in);
        dut.eval();
        REQUIRE(dut.out_valid());  // a result waits: reset must discard it
    }

    // Reset with a vector offered all along and out_ready toggling.
    const AngleVector poison{w.quarter(), 0, 0, 0};  // 90 deg elevation
    const AngleVector real = rnd.next();
    REQUIRE(model.dot(poison) != model.dot(real));
    in.rst_n = false;
    in.in_valid = true;
    in.vector = poison;
    for (int clock = 0; clock < reset_clocks; ++clock) {
        in.out_ready = (clock % 2) == 0;
        dut.set_inputs(in);
        dut.eval();
        INFO("clock " << clock << " of reset, out_ready " << in.out_ready);
        REQUIRE_FALSE(dut.in_ready());
        REQUIRE_FALSE(dut.out_valid());
        if constexpr (!std::is_same_v<ReadyModel, std::nullptr_t>) {
            REQUIRE_FALSE(ready_model(in.out_ready));
        }
        dut.tick();
    }

    // Reset ends; the source forgets the vector it offered and sends one.
    in.rst_n = true;
    in.vector = real;
    in.out_ready = true;
    std::vector<std::int32_t> results;
    for (int clock = 0; clock < 64; ++clock) {
        dut.set_inputs(in);
        dut.eval();
        if (dut.out_valid()) results.push_back(dut.dot());
        const bool taken = in.in_valid && dut.in_ready();
        dut.tick();
        if (taken) in.in_valid = false;
    }
    REQUIRE_FALSE(in.in_valid);  // the real vector was taken
    REQUIRE(results == std::vector<std::int32_t>{model.dot(real)});
}

}  // namespace polardot::tb
