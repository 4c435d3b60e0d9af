// SPDX-License-Identifier: Apache-2.0
// TLM-2.0: an initiator drives the loosely timed (golden) and the
// cycle-accurate (Verilated) targets with the same transactions; the Catch2
// cases check the results, the annotated delays and the error responses.
// SystemC elaborates and runs once per process, so one simulation (run
// before the first case, from sc_main) records what each case asserts.

// The Verilated C++ headers come before <systemc>: after it, they would
// take the model for a SystemC one.
#include "harness/block_models.hpp"

// Catch2 without its main: SystemC's main calls sc_main below.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

// SystemC and TLM-2.0.
#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include <iostream>
#include <string>

#include "check/scoreboard.hpp"
#include "systemc/tlm_dot.hpp"
#include "vectors/stimulus.hpp"

using namespace polardot;
using namespace polardot::sim;

namespace {

const Widths kWidths{12, 12};
const sc_core::sc_time kPeriod(10, sc_core::SC_NS);

struct Initiator : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<Initiator> to_golden{"to_golden"};
    tlm_utils::simple_initiator_socket<Initiator> to_rtl{"to_rtl"};
    // What the run saw, for the test cases to assert.
    std::uint64_t transactions = 0;
    int wrong_results = 0;  // either target differs from the golden model
    int wrong_delays = 0;   // an annotated delay is not the 6-clock latency
    bool time_matches_delays = false;
    bool length_error_both = false;        // wrong data length on both targets
    bool byte_enable_error = false;        // byte enables on the golden target
    bool out_of_range_error_both = false;  // an angle code out of range, both targets

    SC_HAS_PROCESS(Initiator);
    // sc_module_name goes by value: SystemC's naming relies on the copy.
    explicit Initiator(sc_core::sc_module_name n)  // NOLINT(performance-unnecessary-value-param)
        : sc_module(n) {
        SC_THREAD(run);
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
        time_matches_delays =
            sc_core::sc_time_stamp() == kPeriod * (static_cast<double>(Fig2CycleModel::kLatency) *
                                                   static_cast<double>(vectors.size()));

        DotTransaction t{1, 2, 3, 4, 0};
        sc_core::sc_time d;
        length_error_both = send(to_golden, t, d, 8) == tlm::TLM_BURST_ERROR_RESPONSE &&
                            send(to_rtl, t, d, 8) == tlm::TLM_BURST_ERROR_RESPONSE;
        unsigned char be = 0xff;
        byte_enable_error =
            send(to_golden, t, d, sizeof t, &be) == tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
        DotTransaction bad{4096, 0, 0, 0, 0};
        out_of_range_error_both = send(to_golden, bad, d) == tlm::TLM_GENERIC_ERROR_RESPONSE &&
                                  send(to_rtl, bad, d) == tlm::TLM_GENERIC_ERROR_RESPONSE;
        sc_core::sc_stop();
    }
};

// The one simulation: both targets bound to the initiator, run to sc_stop
// at the first case that asks.  The modules live to the end of the process
// (SystemC's kernel, itself static, must not outlive them).
const Initiator& simulation() {
    static Initiator* const initiator = [] {
        auto* i = new Initiator("initiator");
        auto* golden = new GoldenDotTarget("golden_target", kWidths, kPeriod);
        auto* rtl = new RtlDotTarget<Fig2Model_a12_c12>("rtl_target", kWidths, kPeriod);
        i->to_golden.bind(golden->socket);
        i->to_rtl.bind(rtl->socket);
        sc_core::sc_start();
        return i;
    }();
    return *initiator;
}

}  // namespace

TEST_CASE("both targets give the golden model's result for every transaction", "[tlm]") {
    const Initiator& run = simulation();
    CHECK(run.transactions > 20000);
    CHECK(run.wrong_results == 0);
}

TEST_CASE("both targets annotate the 6-clock latency (60 ns), and time advances by it", "[tlm]") {
    const Initiator& run = simulation();
    CHECK(run.wrong_delays == 0);
    CHECK(run.time_matches_delays);
}

TEST_CASE("a wrong data length gives TLM_BURST_ERROR_RESPONSE on both targets", "[tlm]") {
    CHECK(simulation().length_error_both);
}

TEST_CASE("byte enables give TLM_BYTE_ENABLE_ERROR_RESPONSE", "[tlm]") {
    CHECK(simulation().byte_enable_error);
}

TEST_CASE("an angle code out of range gives TLM_GENERIC_ERROR_RESPONSE on both targets", "[tlm]") {
    CHECK(simulation().out_of_range_error_both);
}

int sc_main(int argc, char** argv) {
    return Catch::Session().run(argc, argv);
}
