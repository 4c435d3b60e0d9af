// SPDX-License-Identifier: Apache-2.0
// The run summary polardot-sim prints on standard error, and the same as
// JSON (--summary-json FILE).  Its head, tail and JSON fields are shared
// with polardot-uart (sim/uart/), whose summary adds lines between them.
#pragma once

#include <ostream>
#include <string>

#include "harness/stream.hpp"
#include "polardot/json_writer.hpp"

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

// print_summary() in parts.  The head: the title, the input's unit and the
// PROM table.  The tail: the worst and rms error, results per second, the
// failures and the verdict line ("PASS: N results, M mismatches"), PASS
// when `passed`.
void print_summary_head(std::ostream& out, const std::string& program, const std::string& design,
                        const Widths& widths, const RunInput& input);
void print_summary_tail(std::ostream& out, const Widths& widths, const StreamReport& report,
                        bool passed);

// The summary's figures as one JSON object (docs/formats.md,
// "--summary-json"): tool, design ("seq", "pipe"), widths, the counts, the
// errors, seconds, results_per_second and passed.
void write_summary_json(std::ostream& out, const std::string& program, const std::string& design,
                        const Widths& widths, const RunInput& input, const StreamReport& report);

// The fields of that object, tool to passed (as given), into an object the
// caller has begun, so that a tool can add its own after them.
void write_summary_fields(JsonWriter& json, const std::string& program, const std::string& design,
                          const Widths& widths, const RunInput& input, const StreamReport& report,
                          bool passed);

}  // namespace polardot::sim
