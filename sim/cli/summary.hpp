// SPDX-License-Identifier: Apache-2.0
// The run summary polardot-sim prints on standard error.
#pragma once

#include <ostream>
#include <string>

#include "harness/stream.hpp"

namespace polardot::sim {

// What the run read, for the summary to state.
struct RunInput {
    std::string units;       // "deg (--units deg)", from gather_vectors()
    std::string prom_table;  // the PROM1 table the model loaded
};

// The title names the design and ANGLE_W / COS_W; the first lines the
// input's unit and the PROM table.
void print_summary(std::ostream& out, const std::string& program, const std::string& design,
                   const Widths& widths, const RunInput& input, const StreamReport& report);

}  // namespace polardot::sim
