// SPDX-License-Identifier: Apache-2.0
// The run summary polardot-sim prints on standard error, and the same as
// JSON (--summary-json FILE).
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

// The summary's figures as one JSON object (docs/formats.md,
// "--summary-json"): tool, design ("seq", "pipe"), widths, the counts, the
// errors, seconds, results_per_second and passed.
void write_summary_json(std::ostream& out, const std::string& program, const std::string& design,
                        const Widths& widths, const RunInput& input, const StreamReport& report);

}  // namespace polardot::sim
