// polardot-sim: feeds angle vectors to the Verilated Fig. 2 block and checks
// every result bit for bit against the golden model (SPEC section 5).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "polardot/fig2_cycle_model.hpp"
#include "polardot/golden.hpp"
#include "polardot/output_file.hpp"
#include "polardot/sim/fig2_dut.hpp"
#include "polardot/sim/fig2_models.hpp"
#include "polardot/sim/stimulus.hpp"
#include "polardot/sim/stream.hpp"
#include "polardot/sim/summary.hpp"
#include "polardot/sim/vector_io.hpp"

namespace {

using Model = polardot::sim::Fig2Model_a12_c12;
constexpr polardot::Widths kWidths{12, 12};

struct Options {
    std::string input;
    std::string units = "code";
    std::uint64_t random = 0;
    std::uint64_t seed = 1;
    bool corners = false;
    std::string output;
    std::string vcd;
    std::uint64_t trace_from = 0;
    std::optional<std::uint64_t> trace_to;
    double stall_in = 0.0;
    double stall_out = 0.0;
    double burst = 1.0;
};

void add_options(CLI::App& app, Options& o) {
    app.add_option("-i,--input,input", o.input,
                   "CSV file of vectors, one per line alpha_n,beta_n,alpha_l,beta_l "
                   "('#' comments and blank lines ignored), or - for standard input");
    app.add_option("-u,--units", o.units, "unit of the input angles")
        ->check(CLI::IsMember({"code", "deg", "rad"}))
        ->capture_default_str();
    app.add_option("-r,--random", o.random, "also feed N random vectors");
    app.add_option("-s,--seed", o.seed, "seed of the random vectors and of the stall patterns")
        ->capture_default_str();
    app.add_flag("--corners", o.corners,
                 "also feed the corner cases (quadrant boundaries of every sum, code 0, "
                 "the largest code, N = L, opposite and orthogonal vectors)");
    app.add_option("-o,--output", o.output,
                   "write the results as CSV (alpha_n,beta_n,alpha_l,beta_l,dot_code,dot) "
                   "to FILE, or - for standard output");
    app.add_option("--vcd", o.vcd, "dump the waveforms of the run to a VCD file");
    app.add_option("--trace-from", o.trace_from, "first clock to dump (with --vcd)")
        ->capture_default_str();
    app.add_option("--trace-to", o.trace_to, "dump clocks before this one only (with --vcd)");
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
}

// Reads every vector before any simulation; throws InputError.
std::vector<polardot::AngleVector> gather_vectors(const Options& o) {
    std::vector<polardot::AngleVector> vectors;
    const auto unit = polardot::sim::parse_unit(o.units);
    if (!o.input.empty()) {
        if (o.input == "-") {
            vectors = polardot::sim::read_vectors(std::cin, "<stdin>", kWidths, unit);
        } else {
            std::ifstream in(o.input);
            if (!in) throw polardot::sim::InputError(o.input, 0, 0, "cannot open for reading");
            in.peek();  // a directory opens but fails on the first read
            if (in.bad())
                throw polardot::sim::InputError(o.input, 0, 0, "cannot read (is it a directory?)");
            vectors = polardot::sim::read_vectors(in, o.input, kWidths, unit);
        }
    }
    if (o.corners) {
        for (const auto& v : polardot::sim::corner_vectors(kWidths)) vectors.push_back(v);
    }
    if (o.random) {
        for (const auto& v : polardot::sim::random_vectors(kWidths, o.random, o.seed))
            vectors.push_back(v);
    }
    return vectors;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-sim: run angle vectors through the Verilated Fig. 2 block (ANGLE_W=12, "
        "COS_W=12)\nand check every result bit for bit against the golden model.\n"
        "The summary goes to standard error; the exit status is 0 only when every result "
        "matched,\n1 on a mismatch, 2 on bad input or options."};
    Options o;
    add_options(app, o);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }
    if (o.input.empty() && !o.corners && o.random == 0) {
        std::cerr << "polardot-sim: nothing to simulate: give an input file (or -), --corners "
                     "or --random N\n";
        return 2;
    }
    if (o.vcd.empty() && (o.trace_from != 0 || o.trace_to)) {
        std::cerr << "polardot-sim: --trace-from and --trace-to need --vcd FILE\n";
        return 2;
    }

    std::vector<polardot::AngleVector> vectors;
    std::unique_ptr<polardot::OutputFile> csv;
    try {
        vectors = gather_vectors(o);
        if (vectors.empty()) {
            std::cerr << "polardot-sim: " << (o.input == "-" ? "<stdin>" : o.input)
                      << ": no vectors to simulate\n";
            return 2;
        }
        if (!o.output.empty()) csv = std::make_unique<polardot::OutputFile>(o.output);
    } catch (const std::exception& e) {
        std::cerr << "polardot-sim: " << e.what() << '\n';
        return 2;
    }

    const polardot::GoldenModel golden(kWidths);
    polardot::Fig2CycleModel cycle_model(golden);
    polardot::sim::Fig2Dut<Model> dut(kWidths, !o.vcd.empty());
    std::string vcd_temp;
    try {
        if (!o.vcd.empty()) {
            vcd_temp = polardot::temporary_name_for(o.vcd);
            polardot::sim::TraceWindow window;
            window.from_clock = o.trace_from;
            if (o.trace_to) window.to_clock = *o.trace_to;
            dut.harness().open_vcd(vcd_temp, window);
        }
    } catch (const std::exception& e) {
        std::cerr << "polardot-sim: cannot write " << o.vcd << ": " << e.what() << '\n';
        return 2;
    }

    if (csv) csv->stream() << polardot::sim::kResultHeader << '\n';
    polardot::sim::StreamOptions so;
    so.stall_in = o.stall_in;
    so.stall_out = o.stall_out;
    so.mean_burst = o.burst;
    so.seed = o.seed;
    so.context = "seed " + std::to_string(o.seed);
    if (csv) {
        std::ostream& out = csv->stream();
        so.on_result = [&out](const polardot::AngleVector& v, std::int32_t dot) {
            polardot::sim::write_result_line(out, v, dot, kWidths.cos_w);
        };
    }
    const auto report =
        polardot::sim::run_stream(dut, &cycle_model, golden, polardot::sim::from_list(vectors), so);
    try {
        if (!o.vcd.empty()) {
            dut.harness().close_trace();
            polardot::rename_into_place(vcd_temp, o.vcd);
        }
        if (csv) csv->commit();
    } catch (const std::exception& e) {
        std::cerr << "polardot-sim: " << e.what() << '\n';
        return 2;
    }
    polardot::sim::print_summary(std::cerr, "seq (Fig. 2, one PROM)", kWidths, report);
    return report.passed() ? 0 : 1;
}
