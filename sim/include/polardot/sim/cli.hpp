// The command line shared by polardot-sim (C++) and polardot-sim-sc
// (SystemC): options, their checks, and reading every vector up front.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "polardot/golden.hpp"
#include "polardot/output_file.hpp"
#include "polardot/sim/stimulus.hpp"
#include "polardot/sim/stream.hpp"
#include "polardot/sim/trace_window.hpp"

namespace polardot::sim {

struct SimOptions {
    std::string design = "seq";  // seq: Fig. 2, one PROM; pipe: one result per clock
    std::string input;
    std::string units = "code";
    std::uint64_t random = 0;
    std::uint64_t seed = 1;
    bool corners = false;
    std::string output;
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

void add_sim_options(CLI::App& app, SimOptions& o);

// Checks across options after parsing; returns a message, empty when fine.
std::string check_sim_options(const SimOptions& o);

// The listed vectors of the run (input file, then corners), read before any
// simulation; throws InputError on bad input or when the run has none.
std::vector<AngleVector> gather_vectors(const SimOptions& o, const Widths& widths);

// The listed vectors, then --random N vectors drawn as they are fed.
VectorSource vector_source(const SimOptions& o, const Widths& widths,
                           std::vector<AngleVector> listed);

// The stall patterns, seed and failure context of a run, and its trace window.
StreamOptions stream_options(const SimOptions& o);
TraceWindow trace_window(const SimOptions& o);

// The files a run writes: the result CSV and the waveform, each under a
// temporary name until commit() renames it into place.
class RunOutputs {
public:
    explicit RunOutputs(const SimOptions& o);  // throws std::runtime_error
    ~RunOutputs();                             // removes what was not committed
    RunOutputs(const RunOutputs&) = delete;
    RunOutputs& operator=(const RunOutputs&) = delete;
    // Writes the header now; on_result() appends a line per result.
    void attach(StreamOptions& so, int cos_w);
    // Where the tracer should write ("" without --vcd / --fst).
    const std::string& trace_temp() const { return trace_temp_; }
    void commit();  // after the tracer closed; throws std::runtime_error

private:
    std::string trace_path_;
    std::string trace_temp_;
    std::unique_ptr<OutputFile> csv_;
    bool committed_ = false;
};

}  // namespace polardot::sim
