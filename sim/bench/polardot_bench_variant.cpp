// SPDX-License-Identifier: Apache-2.0
// polardot-bench-variant-<name>: the pipelined block built with one set of
// Verilator and compiler options (CMakeLists.txt, polardot_bench_variant),
// timed by the same loops as polardot-bench, so that scripts/bench.py can
// put the options side by side.  The class is named by the build.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "polardot/output_file.hpp"
#include "polardot/prom_locate.hpp"
#include "bench/bench_cases.hpp"
#include "polardot/tool_cli.hpp"
#include POLARDOT_VARIANT_HEADER
#include POLARDOT_VARIANT_ROOT

namespace {
constexpr polardot::Widths kWidths{12, 12};
}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-bench-variant: the pipelined block (12/12) built as " POLARDOT_VARIANT_NAME
        "\n(the options are listed in bench-variants.txt in the build directory),\n"
        "timed bare, swept and checked.  One line per figure on standard output (and, with "
        "--json FILE,\na JSON document)."};
    std::uint64_t count = 1000000;
    int reps = 5;
    std::uint64_t seed = 1;
    std::string json_path;
    app.add_option("--vectors", count, "random vectors per run")->check(CLI::Range(1, 100000000));
    app.add_option("--reps", reps, "repetitions (the median is reported)")
        ->check(CLI::Range(1, 100));
    app.add_option("--seed", seed, "seed of the random vectors");
    app.add_option("--json", json_path,
                   "also write every figure to FILE as JSON (docs/formats.md), - for standard "
                   "output");
    std::string prom_dir;
    polardot::add_prom_dir_option(app, prom_dir);
    if (const int rc = polardot::parse_command_line(app, argc, argv, "polardot-bench-variant");
        rc >= 0) {
        return rc;
    }
    try {  // PROM1's table and the JSON's path, checked before anything runs
        polardot::set_prom_dir(prom_dir);
        (void)polardot::prom_table(kWidths);
        if (!json_path.empty()) polardot::check_writable_target(json_path);
    } catch (const std::exception& e) {
        std::cerr << "polardot-bench-variant: " << e.what() << '\n';
        return 2;
    }
    using namespace polardot;
    using namespace polardot::sim;
    using Model = POLARDOT_VARIANT_CLASS;
    const std::vector<AngleVector> vectors = random_vectors(kWidths, count, seed);
    const std::string tag = POLARDOT_VARIANT_NAME;
    const std::vector<BenchFigure> figures{
        bench_bare<Model, PipeDesign>("bare/pipe/" + tag, kWidths, vectors, reps),
        bench_sweep<Model, PipeDesign>("sweep/pipe/" + tag, kWidths, vectors, reps),
        bench_check<Model, PipeDesign>("check/pipe/" + tag, kWidths, vectors, reps)};
    bool ok = true;
    for (const BenchFigure& f : figures) {
        print_figure(std::cout, f);
        ok = ok && f.passed;
    }
    if (!json_path.empty()) {
        try {
            write_bench_json(
                json_path, {"polardot-bench-variant", tag, kWidths, count, 0, seed, reps}, figures);
        } catch (const std::exception& e) {
            std::cerr << "polardot-bench-variant: " << e.what() << '\n';
            return 2;
        }
    }
    return ok ? 0 : 1;
}
