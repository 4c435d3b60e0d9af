// SPDX-License-Identifier: Apache-2.0
// The command line shared by polardot-sim (C++) and polardot-sim-sc
// (SystemC): options, their checks, and reading every vector up front.
// The vector options, the main's steps and the outputs are shared with
// polardot-uart (sim/uart/) too.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/summary.hpp"
#include "harness/stream.hpp"
#include "harness/trace_window.hpp"
#include "polardot/golden.hpp"
#include "polardot/output_file.hpp"
#include "vectors/stimulus.hpp"

namespace polardot::sim {

// What every tool that feeds angle vectors and checks their results takes:
// the vectors (a file, corners, random ones), the result CSV, the summary
// as JSON and PROM1's table.
struct VectorOptions {
    std::string input;
    std::string units = "code";
    bool units_given = false;  // --units on the command line (not the default)
    std::string prom_dir;      // --prom-dir (polardot/prom_locate.hpp)
    std::uint64_t random = 0;
    std::uint64_t seed = 1;
    bool corners = false;
    std::string output;
    std::string summary_json;  // --summary-json: the summary as JSON too
};

struct SimOptions : VectorOptions {
    std::string design = "seq";  // seq: Fig. 2, one PROM; pipe: one result per clock
    std::string vcd;
    std::string fst;
    std::uint64_t trace_from = 0;
    std::optional<std::uint64_t> trace_to;
    double stall_in = 0.0;
    double stall_out = 0.0;
    double burst = 1.0;

    bool tracing() const { return !vcd.empty() || !fst.empty(); }
    const std::string& trace_path() const { return fst.empty() ? vcd : fst; }
};

// --input, --units, --random, --seed (seed_help: what it seeds), --corners,
// --output and --summary-json; --prom-dir is each tool's last option
// (add_prom_dir_option(), polardot/tool_cli.hpp).
void add_vector_options(CLI::App& app, VectorOptions& o, const std::string& seed_help);
void add_sim_options(CLI::App& app, SimOptions& o);

class RunOutputs;

// The run of a vector tool once its input is read: (the listed vectors,
// what was read) -> exit status.
using VectorRun = std::function<int(std::vector<AngleVector>, const RunInput&)>;
// The main of every vector tool, its options already on app (o holds their
// VectorOptions part): parse, check() (a message, "" when fine), every
// listed vector read and PROM1's table found and checked, then run(); every
// error is "PROGRAM: why" with status 2.
int vector_tool_main(CLI::App& app, int argc, char** argv, const char* program,
                     const Widths& widths, const VectorOptions& o,
                     const std::function<std::string()>& check, const VectorRun& run);

// One run of the chosen design: (options, vectors, outputs, what was read)
// -> exit status.  The tool picks the model class for the design and trace.
using SimRun =
    std::function<int(const SimOptions&, std::vector<AngleVector>, RunOutputs&, const RunInput&)>;
// The main of polardot-sim and polardot-sim-sc: options, their checks, every
// vector read and PROM1's table found before anything runs, then run();
// every error is "PROGRAM: why" with status 2.
int sim_tool_main(CLI::App& app, int argc, char** argv, const char* program, const Widths& widths,
                  const SimRun& run);

// Checks across options after parsing; returns a message, empty when fine.
// check_vector_options: that there is something to feed ("nothing to
// <verb>: ...").
std::string check_vector_options(const VectorOptions& o, const std::string& verb);
std::string check_sim_options(const SimOptions& o);

// The listed vectors of the run (input file, then corners), read before any
// simulation; throws InputError on bad input or when the run has none.  A
// warning about the file (degrees read as codes?) goes to standard error as
// "<program>: warning: ...".  units_line, when given, receives what the
// summary says about the input's unit ("deg (--units deg)").
std::vector<AngleVector> gather_vectors(const VectorOptions& o, const Widths& widths,
                                        const std::string& program,
                                        std::string* units_line = nullptr);

// The listed vectors, then --random N vectors drawn as they are fed.
VectorSource vector_source(const VectorOptions& o, const Widths& widths,
                           std::vector<AngleVector> listed);

// The stall patterns, seed and failure context of a run, and its trace window.
StreamOptions stream_options(const SimOptions& o);
TraceWindow trace_window(const SimOptions& o);

// A result for the CSV: the vector and its result code.
using ResultSink = std::function<void(const AngleVector&, std::int32_t)>;

// The result CSV of a run, through the output layer (output_file.hpp): it
// appears under its name only when commit() succeeds.  The waveform goes
// through the same layer in the harness (open_trace / close_trace), and so
// does the --summary-json file.
class RunOutputs {
public:
    // Opens the CSV and checks that the waveform's and the summary's paths
    // can be written, so that a bad path fails before the run; throws
    // WriteError.
    explicit RunOutputs(const SimOptions& o);
    // The same for a tool without waveforms; design: the summary's "design".
    RunOutputs(const VectorOptions& o, std::string design);
    // Writes the header now; on_result() appends a line per result.
    void attach(StreamOptions& so, int cos_w);
    // Writes the header now and returns what appends a line per result; an
    // empty function without --output.
    ResultSink result_sink(int cos_w);
    void commit();  // throws WriteError
    // With --summary-json FILE: the summary as JSON (write_summary_json),
    // written and committed; throws WriteError.  Without: nothing.
    void write_summary(const std::string& program, const Widths& widths, const RunInput& input,
                       const StreamReport& report) const;
    // The same with a tool's own JSON document, written by write_json.
    void write_summary(const std::function<void(std::ostream&)>& write_json) const;

private:
    std::unique_ptr<OutputFile> csv_;
    std::string summary_path_;
    std::string design_;
};

}  // namespace polardot::sim
