// SPDX-License-Identifier: Apache-2.0
#include "cli/cli.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <utility>

#include "polardot/prom_locate.hpp"
#include "polardot/tool_cli.hpp"
#include "vectors/stimulus.hpp"
#include "vectors/vector_io.hpp"

namespace polardot::sim {

void add_vector_options(CLI::App& app, VectorOptions& o, const std::string& seed_help) {
    app.add_option("-i,--input,input", o.input,
                   "CSV file of vectors, one per line alpha_n,beta_n,alpha_l,beta_l "
                   "('#' comments and blank lines ignored), or - for standard input");
    app.add_option("-u,--units", o.units,
                   "unit of the input file's angles; without it, the unit its header names "
                   "(alpha_n_deg,beta_n_deg,alpha_l_deg,beta_l_deg, or _rad, _code), else code")
        ->check(CLI::IsMember({"code", "deg", "rad"}))
        ->each([&o](const std::string&) { o.units_given = true; })
        ->capture_default_str();
    app.add_option("-r,--random", o.random,
                   "also feed N random vectors (drawn as they are fed: any N, no memory cost)")
        ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
    app.add_option("-s,--seed", o.seed, seed_help)->capture_default_str();
    app.add_flag("--corners", o.corners,
                 "also feed the corner cases (quadrant boundaries of every sum, code 0, "
                 "the largest code, N = L, opposite and orthogonal vectors)");
    app.add_option("-o,--output", o.output,
                   "write the results as CSV (alpha_n,beta_n,alpha_l,beta_l,dot_code,dot) "
                   "to FILE, or - for standard output");
    app.add_option("--summary-json", o.summary_json,
                   "also write the summary to FILE as JSON (docs/formats.md), - for standard "
                   "output");
}

void add_sim_options(CLI::App& app, SimOptions& o) {
    app.add_option("-d,--design", o.design,
                   "the block: seq (the paper's Fig. 2, one PROM, 3 clocks a result) or pipe "
                   "(three PROM1 copies, one result a clock)")
        ->check(CLI::IsMember({"seq", "pipe"}))
        ->capture_default_str();
    add_vector_options(app, o, "seed of the random vectors and of the stall patterns");
    auto* vcd = app.add_option("--vcd", o.vcd, "dump the waveforms of the run to a VCD file");
    auto* fst = app.add_option("--fst", o.fst, "dump the waveforms of the run to an FST file");
    vcd->excludes(fst);
    app.add_option("--trace-from", o.trace_from, "first clock to dump (with --vcd or --fst)")
        ->capture_default_str();
    app.add_option("--trace-to", o.trace_to,
                   "dump the clocks before this one only (with --vcd or --fst)");
    const auto probability = CLI::Validator(
        [](std::string& s) -> std::string {
            try {
                std::size_t used = 0;
                const double p = std::stod(s, &used);
                if (used != s.size() || !(p >= 0.0 && p < 1.0)) return "must be in [0, 1)";
            } catch (const std::exception&) {
                return "must be a number in [0, 1)";
            }
            return {};
        },
        "P in [0,1)");
    app.add_option("--stall-in", o.stall_in,
                   "probability that the driver holds input valid low on a clock")
        ->check(probability)
        ->capture_default_str();
    app.add_option("--stall-out", o.stall_out, "probability that output ready is low on a clock")
        ->check(probability)
        ->capture_default_str();
    app.add_option("--burst", o.burst, "mean length of a stall run, in clocks (1: independent)")
        ->check(CLI::Range(1.0, 1e6))
        ->capture_default_str();
    add_prom_dir_option(app, o.prom_dir);
}

std::string check_vector_options(const VectorOptions& o, const std::string& verb) {
    if (o.input.empty() && !o.corners && o.random == 0) {
        return "nothing to " + verb + ": give an input file (or -), --corners or --random N";
    }
    return {};
}

std::string check_sim_options(const SimOptions& o) {
    if (std::string why = check_vector_options(o, "simulate"); !why.empty()) return why;
    if (!o.tracing() && (o.trace_from != 0 || o.trace_to)) {
        return "--trace-from and --trace-to need --vcd FILE or --fst FILE";
    }
    if (o.trace_to && *o.trace_to <= o.trace_from) {
        return "--trace-to must be after --trace-from";
    }
    return {};
}

std::vector<AngleVector> gather_vectors(const VectorOptions& o, const Widths& widths,
                                        const std::string& program, std::string* units_line) {
    std::vector<AngleVector> vectors;
    const std::optional<AngleUnit> unit =
        o.units_given ? std::optional<AngleUnit>(parse_unit(o.units)) : std::nullopt;
    std::string units = "code (generated vectors: --corners, --random)";
    if (!o.input.empty()) {
        const std::string source = o.input == "-" ? "<stdin>" : o.input;
        VectorFile file;
        if (o.input == "-") {
            file = read_vector_file(std::cin, source, widths, unit);
        } else {
            std::ifstream in(o.input);
            if (!in) throw InputError(o.input, 0, 0, "cannot open for reading");
            in.peek();  // a directory opens but fails on the first read
            if (in.bad()) throw InputError(o.input, 0, 0, "cannot read (is it a directory?)");
            file = read_vector_file(in, source, widths, unit);
        }
        vectors = std::move(file.vectors);
        if (!file.warning.empty()) std::cerr << program << ": warning: " << file.warning << '\n';
        units = unit_name(file.unit);
        switch (file.unit_from) {
            case UnitFrom::option:
                units += std::string(" (--units ") + unit_name(file.unit) + ")";
                break;
            case UnitFrom::header:
                units += " (the header of " + source + ")";
                break;
            case UnitFrom::fallback:
                units += " (the default: no --units, no unit in a header)";
                break;
        }
    }
    if (units_line) *units_line = units;
    if (o.corners) {
        for (const auto& v : corner_vectors(widths)) vectors.push_back(v);
    }
    if (vectors.empty() && o.random == 0) {
        throw InputError(o.input == "-" ? "<stdin>" : o.input, 0, 0, "no vectors to simulate");
    }
    return vectors;
}

VectorSource vector_source(const VectorOptions& o, const Widths& widths,
                           std::vector<AngleVector> listed) {
    VectorSource first = from_list(std::move(listed));
    if (o.random == 0) return first;
    VectorSource second = random_source(widths, o.random, o.seed);
    auto in_second = std::make_shared<bool>(false);
    return [first, second, in_second](AngleVector& v) mutable {
        if (!*in_second) {
            if (first(v)) return true;
            *in_second = true;
        }
        return second(v);
    };
}

StreamOptions stream_options(const SimOptions& o) {
    StreamOptions so;
    so.stall_in = o.stall_in;
    so.stall_out = o.stall_out;
    so.mean_burst = o.burst;
    so.seed = o.seed;
    so.context = "seed " + std::to_string(o.seed);
    return so;
}

TraceWindow trace_window(const SimOptions& o) {
    TraceWindow w;
    w.from_clock = o.trace_from;
    if (o.trace_to) w.to_clock = *o.trace_to;
    return w;
}

RunOutputs::RunOutputs(const SimOptions& o) : summary_path_(o.summary_json), design_(o.design) {
    if (!o.output.empty()) csv_ = std::make_unique<OutputFile>(o.output);
    if (o.tracing()) check_writable_target(o.trace_path());
    if (!summary_path_.empty()) check_writable_target(summary_path_);
}

RunOutputs::RunOutputs(const VectorOptions& o, std::string design)
    : summary_path_(o.summary_json), design_(std::move(design)) {
    if (!o.output.empty()) csv_ = std::make_unique<OutputFile>(o.output);
    if (!summary_path_.empty()) check_writable_target(summary_path_);
}

void RunOutputs::attach(StreamOptions& so, int cos_w) {
    if (!csv_) return;
    so.on_result = result_sink(cos_w);
}

ResultSink RunOutputs::result_sink(int cos_w) {
    if (!csv_) return {};
    std::ostream& out = csv_->stream();
    out << kResultHeader << '\n';
    return [&out, cos_w](const AngleVector& v, std::int32_t dot) {
        write_result_line(out, v, dot, cos_w);
    };
}

void RunOutputs::commit() {
    if (csv_) csv_->commit();
}

void RunOutputs::write_summary(const std::string& program, const Widths& widths,
                               const RunInput& input, const StreamReport& report) const {
    if (summary_path_.empty()) return;
    OutputFile file(summary_path_);
    write_summary_json(file.stream(), program, design_, widths, input, report);
    file.commit();
}

void RunOutputs::write_summary(const std::function<void(std::ostream&)>& write_json) const {
    if (summary_path_.empty()) return;
    OutputFile file(summary_path_);
    write_json(file.stream());
    file.commit();
}

int vector_tool_main(CLI::App& app, int argc, char** argv, const char* program,
                     const Widths& widths, const VectorOptions& o,
                     const std::function<std::string()>& check, const VectorRun& run) {
    if (const int rc = parse_command_line(app, argc, argv, program); rc >= 0) return rc;
    if (const std::string why = check(); !why.empty()) {
        std::cerr << program << ": " << why << '\n';
        return 2;
    }
    try {
        RunInput input;
        auto vectors = gather_vectors(o, widths, program, &input.units);
        // PROM1's table, found and checked before anything runs.
        set_prom_dir(o.prom_dir);
        input.prom_table = prom_table(widths);
        return run(std::move(vectors), input);
    } catch (const std::exception& e) {
        std::cerr << program << ": " << e.what() << '\n';
        return 2;
    }
}

int sim_tool_main(CLI::App& app, int argc, char** argv, const char* program, const Widths& widths,
                  const SimRun& run) {
    SimOptions o;
    add_sim_options(app, o);
    return vector_tool_main(
        app, argc, argv, program, widths, o, [&o] { return check_sim_options(o); },
        [&o, &run](std::vector<AngleVector> vectors, const RunInput& input) {
            RunOutputs files(o);
            return run(o, std::move(vectors), files, input);
        });
}

}  // namespace polardot::sim
