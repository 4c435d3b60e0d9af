// SPDX-License-Identifier: Apache-2.0
// TLM-2.0 models of the dot-product block, for virtual platforms.
//
// A target with a simple_target_socket.  b_transport() takes a generic
// payload whose data is one DotTransaction (four angle codes in, the result
// code out), any command, no byte enables, and annotates the delay with the
// block's latency in clock periods.
//
//   GoldenDotTarget   loosely timed: the golden model, a constant latency
//   RtlDotTarget<V>   cycle-accurate: runs the Verilated block for the
//                     transaction and annotates the clocks it measured
//
// Responses: TLM_OK_RESPONSE; TLM_BURST_ERROR_RESPONSE for a data length
// other than sizeof(DotTransaction); TLM_BYTE_ENABLE_ERROR_RESPONSE with byte
// enables; TLM_GENERIC_ERROR_RESPONSE for an angle code out of range.
#pragma once

// The Verilated C++ headers come before <systemc>: after it, they would
// take the model for a SystemC one.
#include "harness/block_dut.hpp"
#include "harness/drive.hpp"

// SystemC and TLM-2.0.
#include <tlm_utils/simple_target_socket.h>
#include <systemc>
#include <tlm>

#include <cstdint>
#include <cstring>
#include <memory>

#include "polardot/fig2_cycle_model.hpp"
#include "polardot/golden.hpp"

namespace polardot::sim {

struct DotTransaction {
    std::uint32_t alpha_n = 0, beta_n = 0, alpha_l = 0, beta_l = 0;  // in: angle codes
    std::int32_t dot = 0;                                            // out: N.L x 2^-COS_W
};

class DotTargetBase : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<DotTargetBase> socket;

    // sc_module_name goes by value: SystemC's naming relies on the copy.
    DotTargetBase(sc_core::sc_module_name name,  // NOLINT(performance-unnecessary-value-param)
                  const Widths& widths, const sc_core::sc_time& period)
        : sc_module(name), socket("socket"), golden_(widths), period_(period) {
        socket.register_b_transport(this, &DotTargetBase::b_transport);
    }

    const GoldenModel& golden() const { return golden_; }
    sc_core::sc_time period() const { return period_; }
    std::uint64_t transactions() const { return transactions_; }

protected:
    // The result of one vector, and the clocks from its input handshake to
    // its result (the latency).
    virtual std::int32_t compute(const AngleVector& v, std::uint64_t& clocks) = 0;

private:
    void b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
        if (p.get_byte_enable_ptr() != nullptr) {
            p.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
            return;
        }
        if (p.get_data_length() != sizeof(DotTransaction) || p.get_data_ptr() == nullptr) {
            p.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
            return;
        }
        DotTransaction t;
        std::memcpy(&t, p.get_data_ptr(), sizeof t);
        const AngleVector v{t.alpha_n, t.beta_n, t.alpha_l, t.beta_l};
        try {
            golden_.check_codes(v);
        } catch (const std::out_of_range&) {
            p.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
            return;
        }
        std::uint64_t clocks = 0;
        t.dot = compute(v, clocks);
        std::memcpy(p.get_data_ptr(), &t, sizeof t);
        delay += period_ * static_cast<double>(clocks);
        ++transactions_;
        p.set_response_status(tlm::TLM_OK_RESPONSE);
    }

    GoldenModel golden_;
    sc_core::sc_time period_;
    std::uint64_t transactions_ = 0;
};

// Loosely timed: the golden model, latency Fig2CycleModel::kLatency.
class GoldenDotTarget : public DotTargetBase {
public:
    using DotTargetBase::DotTargetBase;

protected:
    std::int32_t compute(const AngleVector& v, std::uint64_t& clocks) override {
        clocks = Fig2CycleModel::kLatency;
        return golden().dot(v);
    }
};

// drive_pins policy of one transaction: offer the vector until it is taken,
// then wait for its result (output always ready) or give up after kTimeout
// clocks.  latency: clocks from the edge that took it to the one that takes
// the result.
template <class Dut>
struct OneTransaction {
    static constexpr std::uint64_t kTimeout = 1000;
    OneTransaction(const Dut& d, const AngleVector& v) : dut(d) {
        in.in_valid = true;
        in.vector = v;
        in.out_ready = true;
    }
    bool more() const { return !done && clock < kTimeout; }
    BlockInputs inputs() const { return in; }
    void sample(const BlockInputs& applied, const PinSample& pins) {
        if (applied.in_valid && pins.in_ready) {
            taken = dut.clocks();
            in.in_valid = false;
        } else if (!applied.in_valid && pins.out_valid) {
            latency = dut.clocks() - taken;
            dot = pins.dot;
            done = true;  // the result is taken on this edge
        }
    }
    void edge(const BlockInputs&, const PinSample&) { ++clock; }

    const Dut& dut;
    BlockInputs in;
    std::uint64_t clock = 0;
    std::uint64_t taken = 0;
    std::uint64_t latency = 0;
    std::int32_t dot = 0;
    bool done = false;
};

// Cycle-accurate: a Verilated C++ build of polardot_fig2 of its own, run
// clock by clock for each transaction (SystemC time does not advance; the
// clocks become the annotated delay).
template <class VModel>
class RtlDotTarget : public DotTargetBase {
public:
    RtlDotTarget(sc_core::sc_module_name name,  // NOLINT(performance-unnecessary-value-param)
                 const Widths& widths, const sc_core::sc_time& period)
        : DotTargetBase(name, widths, period), dut_(widths, false) {}

protected:
    std::int32_t compute(const AngleVector& v, std::uint64_t& clocks) override {
        OneTransaction t(dut_, v);
        drive_pins(dut_, t);
        if (!t.done) SC_REPORT_ERROR("polardot/RtlDotTarget", "the block gave no result");
        clocks = t.latency;
        return t.dot;
    }

private:
    Fig2Dut<VModel> dut_;
};

}  // namespace polardot::sim
