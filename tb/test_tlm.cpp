// SPDX-License-Identifier: Apache-2.0
// TLM-2.0: an initiator drives the loosely timed (golden) and the
// cycle-accurate (Verilated) targets with the same transactions and checks
// the results, the annotated delays and the error responses.

// The Verilated C++ headers come before <systemc>: after it, they would
// take the model for a SystemC one.
#include "polardot/sim/fig2_models.hpp"

// SystemC and TLM-2.0.
#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include <iostream>
#include <string>

#include "polardot/sim/scoreboard.hpp"
#include "polardot/sim/stimulus.hpp"
#include "polardot/sim/tlm_dot.hpp"

using namespace polardot;
using namespace polardot::sim;

namespace {

const Widths kWidths{12, 12};
const sc_core::sc_time kPeriod(10, sc_core::SC_NS);

struct Initiator : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<Initiator> to_golden{"to_golden"};
    tlm_utils::simple_initiator_socket<Initiator> to_rtl{"to_rtl"};
    int passed = 0;
    int failed = 0;
    std::uint64_t transactions = 0;

    SC_HAS_PROCESS(Initiator);
    // sc_module_name goes by value: SystemC's naming relies on the copy.
    explicit Initiator(sc_core::sc_module_name n)  // NOLINT(performance-unnecessary-value-param)
        : sc_module(n) {
        SC_THREAD(run);
    }

    void check(bool ok, const std::string& what) {
        if (ok) {
            ++passed;
        } else {
            ++failed;
            std::cerr << "FAIL: " << what << '\n';
        }
    }

    // One transaction; returns the response status and sets dot and delay.
    tlm::tlm_response_status send(tlm_utils::simple_initiator_socket<Initiator>& socket,
                                  DotTransaction& t, sc_core::sc_time& delay,
                                  unsigned length = sizeof(DotTransaction),
                                  unsigned char* byte_enable = nullptr) {
        tlm::tlm_generic_payload p;
        p.set_command(tlm::TLM_READ_COMMAND);
        p.set_address(0);
        p.set_data_ptr(reinterpret_cast<unsigned char*>(&t));
        p.set_data_length(length);
        p.set_byte_enable_ptr(byte_enable);
        p.set_byte_enable_length(byte_enable ? 1 : 0);
        p.set_streaming_width(length);
        p.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
        delay = sc_core::SC_ZERO_TIME;
        socket->b_transport(p, delay);
        return p.get_response_status();
    }

    void run() {
        const GoldenModel golden(kWidths);
        std::vector<AngleVector> vectors = corner_vectors(kWidths);
        for (const auto& v : random_vectors(kWidths, 20000, 77)) vectors.push_back(v);
        int wrong_results = 0, wrong_delays = 0;
        for (const AngleVector& v : vectors) {
            DotTransaction a{v.alpha_n, v.beta_n, v.alpha_l, v.beta_l, 0};
            DotTransaction b = a;
            sc_core::sc_time da, db;
            const bool ok = send(to_golden, a, da) == tlm::TLM_OK_RESPONSE &&
                            send(to_rtl, b, db) == tlm::TLM_OK_RESPONSE;
            if (!ok || a.dot != golden.dot(v) || b.dot != a.dot) {
                if (wrong_results++ < 5) {
                    std::cerr << "vector " << format_vector(v) << ": golden target " << a.dot
                              << ", rtl target " << b.dot << ", model " << golden.dot(v) << '\n';
                }
            }
            if (da != kPeriod * Fig2CycleModel::kLatency || db != da) {
                if (wrong_delays++ < 5) {
                    std::cerr << "vector " << format_vector(v) << ": delays " << da << ", " << db
                              << '\n';
                }
            }
            ++transactions;
            wait(da);  // the initiator keeps its own time in step
        }
        check(wrong_results == 0, "results of both targets equal the golden model");
        check(wrong_delays == 0, "both targets annotate the 6-clock latency (60 ns)");
        check(sc_core::sc_time_stamp() == kPeriod * (static_cast<double>(Fig2CycleModel::kLatency) *
                                                     static_cast<double>(vectors.size())),
              "time advanced by the annotated delays");

        DotTransaction t{1, 2, 3, 4, 0};
        sc_core::sc_time d;
        check(send(to_golden, t, d, 8) == tlm::TLM_BURST_ERROR_RESPONSE &&
                  send(to_rtl, t, d, 8) == tlm::TLM_BURST_ERROR_RESPONSE,
              "wrong data length gives TLM_BURST_ERROR_RESPONSE");
        unsigned char be = 0xff;
        check(send(to_golden, t, d, sizeof t, &be) == tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE,
              "byte enables give TLM_BYTE_ENABLE_ERROR_RESPONSE");
        DotTransaction bad{4096, 0, 0, 0, 0};
        check(send(to_golden, bad, d) == tlm::TLM_GENERIC_ERROR_RESPONSE &&
                  send(to_rtl, bad, d) == tlm::TLM_GENERIC_ERROR_RESPONSE,
              "a code out of range gives TLM_GENERIC_ERROR_RESPONSE");
        sc_core::sc_stop();
    }
};

}  // namespace

int sc_main(int, char**) {
    Initiator initiator("initiator");
    GoldenDotTarget golden_target("golden_target", kWidths, kPeriod);
    RtlDotTarget<Fig2Model_a12_c12> rtl_target("rtl_target", kWidths, kPeriod);
    initiator.to_golden.bind(golden_target.socket);
    initiator.to_rtl.bind(rtl_target.socket);
    sc_core::sc_start();
    std::cout << "tlm: " << initiator.transactions << " transactions on each target\n";
    std::cout << initiator.passed << " passed, " << initiator.failed << " failed\n";
    return initiator.failed == 0 && initiator.passed == 6 ? 0 : 1;
}
