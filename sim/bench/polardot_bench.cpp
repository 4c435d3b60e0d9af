// SPDX-License-Identifier: Apache-2.0
// polardot-bench: results per second of the golden model and of the
// Verilated blocks, bare and checked, traced and not, on one and more
// threads (docs/performance.md; scripts/bench.py runs it and writes the
// page).  Every figure is the median of --reps runs on the same vectors.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "polardot/output_file.hpp"
#include "polardot/prom_locate.hpp"
#include "bench/bench_cases.hpp"
#include "harness/block_models.hpp"
#include "vectors/vector_io.hpp"
#include "polardot/tool_cli.hpp"

namespace {

constexpr polardot::Widths kWidths{12, 12};

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-bench: results per second of the golden model and of the Verilated blocks\n"
        "(ANGLE_W=12, COS_W=12), bare and checked, with and without waveforms, on 1..N "
        "threads.\nOne line per figure on standard output (and, with --json FILE, a JSON "
        "document);\nexit 1 if a checked run mismatched."};
    std::uint64_t count = 1000000;
    std::uint64_t trace_count = 100000;
    int reps = 5;
    int max_threads = 2;
    std::uint64_t seed = 1;
    std::vector<std::string> only;
    std::string trace_dir = ".";
    std::string input;
    std::string json_path;
    app.add_option("--vectors", count, "random vectors per run")->check(CLI::Range(1, 100000000));
    app.add_option("--trace-vectors", trace_count, "vectors per run with a waveform")
        ->check(CLI::Range(1, 10000000));
    app.add_option("--reps", reps,
                   "rounds: each figure runs once per round (the median is reported)")
        ->check(CLI::Range(1, 100));
    app.add_option("--threads", max_threads, "largest thread count of the threads figures")
        ->check(CLI::Range(1, 256));
    app.add_option("--seed", seed, "seed of the random vectors");
    app.add_option("--only", only,
                   "figures to run, by group: golden bare sweep check vcd fst threads "
                   "(default: all)");
    app.add_option("--input", input,
                   "CSV of angle codes to use instead of --vectors random ones (as polardot-sim "
                   "reads)")
        ->check(CLI::ExistingFile);
    app.add_option("--trace-dir", trace_dir, "where the VCD and FST runs write (overwritten)")
        ->check(CLI::ExistingDirectory);
    app.add_option("--json", json_path,
                   "also write every figure to FILE as JSON (docs/formats.md), - for standard "
                   "output");
    std::string prom_dir;
    polardot::add_prom_dir_option(app, prom_dir);
    if (const int rc = polardot::parse_command_line(app, argc, argv, "polardot-bench"); rc >= 0) {
        return rc;
    }
    try {  // PROM1's table and the JSON's path, checked before anything runs
        polardot::set_prom_dir(prom_dir);
        (void)polardot::prom_table(kWidths);
        if (!json_path.empty()) polardot::check_writable_target(json_path);
    } catch (const std::exception& e) {
        std::cerr << "polardot-bench: " << e.what() << '\n';
        return 2;
    }
    auto wanted = [&](const std::string& group) {
        if (only.empty()) return true;
        for (const auto& o : only) {
            if (o == group) return true;
        }
        return false;
    };

    using namespace polardot;
    using namespace polardot::sim;
    std::vector<AngleVector> vectors;
    if (input.empty()) {
        vectors = random_vectors(kWidths, count, seed);
    } else {
        try {
            std::ifstream in(input);
            VectorFile file = read_vector_file(in, input, kWidths, std::nullopt);
            if (file.unit != AngleUnit::code) {
                std::cerr << "polardot-bench: " << input << ": the header declares units "
                          << unit_name(file.unit) << "; polardot-bench reads angle codes only\n";
                return 2;
            }
            vectors = std::move(file.vectors);
        } catch (const std::exception& e) {
            std::cerr << "polardot-bench: " << e.what() << '\n';
            return 2;
        }
        if (vectors.empty()) {
            std::cerr << "polardot-bench: " << input << " holds no vectors\n";
            return 2;
        }
        count = vectors.size();
    }
    const std::vector<AngleVector> traced(
        vectors.begin(),
        vectors.begin() + static_cast<std::ptrdiff_t>(std::min(trace_count, count)));
    // Rounds: every figure once per round, `reps` rounds, so that a burst of
    // load on the machine lands on all figures alike instead of on the few
    // that happened to be running (the ratios are what the page reports).
    std::vector<BenchFigure> figures;
    auto report = [&](const BenchFigure& f) { merge_repetition(figures, f); };
    const int rounds = reps;
    reps = 1;
    std::printf("bench vectors %llu trace-vectors %llu reps %d seed %llu\n",
                static_cast<unsigned long long>(count),
                static_cast<unsigned long long>(traced.size()), rounds,
                static_cast<unsigned long long>(seed));
    std::fflush(stdout);
    for (int round = 0; round < rounds; ++round) {
        if (wanted("golden")) report(bench_golden(kWidths, vectors, reps));
        if (wanted("bare")) {
            report(bench_bare<PipeModel_a12_c12, PipeDesign>("bare/pipe", kWidths, vectors, reps));
            report(bench_bare<Fig2Model_a12_c12, Fig2Design>("bare/seq", kWidths, vectors, reps));
            report(bench_bare<PipeModel_a12_c12, PipeDesign>("bare4/pipe", kWidths, vectors, reps,
                                                             true));
            report(bench_bare<Fig2Model_a12_c12, Fig2Design>("bare4/seq", kWidths, vectors, reps,
                                                             true));
        }
        if (wanted("sweep")) {
            report(
                bench_sweep<PipeModel_a12_c12, PipeDesign>("sweep/pipe", kWidths, vectors, reps));
            report(bench_sweep<Fig2Model_a12_c12, Fig2Design>("sweep/seq", kWidths, vectors, reps));
        }
        if (wanted("check")) {
            report(
                bench_check<PipeModel_a12_c12, PipeDesign>("check/pipe", kWidths, vectors, reps));
            report(bench_check<Fig2Model_a12_c12, Fig2Design>("check/seq", kWidths, vectors, reps));
        }
        if (wanted("vcd")) {
            report(bench_check<PipeModel_a12_c12, PipeDesign, VcdTrace>(
                "vcd/pipe", kWidths, traced, reps, trace_dir + "/bench-pipe.vcd"));
            report(bench_check<Fig2Model_a12_c12, Fig2Design, VcdTrace>(
                "vcd/seq", kWidths, traced, reps, trace_dir + "/bench-seq.vcd"));
        }
        if (wanted("fst")) {
            report(bench_check<PipeModel_a12_c12_fst, PipeDesign, FstTrace>(
                "fst/pipe", kWidths, traced, reps, trace_dir + "/bench-pipe.fst"));
            report(bench_check<Fig2Model_a12_c12_fst, Fig2Design, FstTrace>(
                "fst/seq", kWidths, traced, reps, trace_dir + "/bench-seq.fst"));
        }
        if (wanted("threads")) {
            for (int n = 1; n <= max_threads; n *= 2) {
                const std::string t = std::to_string(n);
                report(bench_threads<PipeModel_a12_c12, PipeDesign>(
                    "threads" + t + "/bare/pipe", kWidths, vectors, reps, n, false));
                report(bench_threads<PipeModel_a12_c12, PipeDesign>(
                    "threads" + t + "/sweep/pipe", kWidths, vectors, reps, n, true));
            }
        }
    }
    bool all_passed = true;
    for (const BenchFigure& f : figures) {
        print_figure(std::cout, f);
        all_passed = all_passed && f.passed;
    }
    if (!json_path.empty()) {
        const bool traces = wanted("vcd") || wanted("fst");
        const BenchRunInfo run{"polardot-bench",
                               "",
                               kWidths,
                               count,
                               traces ? static_cast<std::uint64_t>(traced.size()) : 0,
                               seed,
                               rounds};
        try {
            write_bench_json(json_path, run, figures);
        } catch (const std::exception& e) {
            std::cerr << "polardot-bench: " << e.what() << '\n';
            return 2;
        }
    }
    return all_passed ? 0 : 1;
}
