// SPDX-License-Identifier: Apache-2.0
// The summary of polardot-uart: polardot-sim's head and tail (cli/summary.hpp)
// with the link, the resends, the notices and the board's counters between
// them, and the same as JSON (--summary-json: polardot-sim's fields, then
// the board's).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "cli/summary.hpp"
#include "polardot/widths.hpp"
#include "uart/client.hpp"

namespace polardot::uart {

// How the run talked to the board, for the summary to state.
struct LinkSetup {
    std::string device;
    unsigned long baud = 0;
    std::string flow;  // "none", "rtscts"
    ClientOptions client;
    std::uint64_t vectors_total = 0;  // listed and random: those not sent are the rest
};

void print_uart_summary(std::ostream& out, const Widths& widths, const sim::RunInput& input,
                        const LinkSetup& link, const ClientReport& report);

void write_uart_summary_json(std::ostream& out, const Widths& widths, const sim::RunInput& input,
                             const LinkSetup& link, const ClientReport& report);

}  // namespace polardot::uart
