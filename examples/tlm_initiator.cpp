// SPDX-License-Identifier: Apache-2.0
// The README's TLM-2.0 example, built and run by the tests: an initiator
// asks the loosely timed target for one dot product.
#include "systemc/tlm_dot.hpp"

#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>
#include <tlm>

#include <iostream>

struct Initiator : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<Initiator> socket{"socket"};
    SC_HAS_PROCESS(Initiator);
    // sc_module_name goes by value: SystemC's naming relies on the copy.
    explicit Initiator(sc_core::sc_module_name n)  // NOLINT(performance-unnecessary-value-param)
        : sc_module(n) {
        SC_THREAD(run);
    }

    void run() {
        // --- the README's lines ---
        polardot::sim::DotTransaction t{1024, 0, 512, 300, 0};  // aN, bN, aL, bL codes
        tlm::tlm_generic_payload p;
        p.set_command(tlm::TLM_READ_COMMAND);
        p.set_data_ptr(reinterpret_cast<unsigned char*>(&t));
        p.set_data_length(sizeof t);
        p.set_streaming_width(sizeof t);
        sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
        socket->b_transport(p, delay);  // delay += 6 clock periods
        if (p.is_response_ok()) std::cout << t.dot / 4096.0 << " after " << delay << '\n';
        wait(delay);
        // ---
        ok = p.is_response_ok() && delay == sc_core::sc_time(60, sc_core::SC_NS);
    }
    bool ok = false;
};

int sc_main(int, char**) {
    Initiator initiator("initiator");
    polardot::sim::GoldenDotTarget target("dot", {12, 12}, sc_core::sc_time(10, sc_core::SC_NS));
    initiator.socket.bind(target.socket);
    sc_core::sc_start();
    return initiator.ok ? 0 : 1;
}
