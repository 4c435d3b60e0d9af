// SPDX-License-Identifier: Apache-2.0
// polardot-sim-sc: the SystemC bench of the Fig. 2 block.  The same options,
// vectors, stall patterns, scoreboard and summary as polardot-sim; the block
// is Verilator's --sc build, clocked by an sc_clock.
#include <verilated.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <systemc>

#include "cli/cli.hpp"
#include "cli/summary.hpp"
#include "polardot/fig2_cycle_model.hpp"
#include "polardot/golden.hpp"
#include "polardot/prom_locate.hpp"
#include "polardot/tool_cli.hpp"
#include "systemc/sc_bench.hpp"
#include "systemc/sc_models.hpp"

namespace {

constexpr polardot::Widths kWidths{12, 12};

template <class Design, class Model, class Trace>
int run(const polardot::sim::SimOptions& o, std::vector<polardot::AngleVector> vectors,
        polardot::sim::RunOutputs& files, const polardot::sim::RunInput& input) {
    using namespace polardot;
    Verilated::traceEverOn(o.tracing());
    const GoldenModel golden(kWidths);
    sim::StreamOptions so = sim::stream_options(o);
    files.attach(so, kWidths.cos_w);
    typename Design::CycleModel cycle_model(golden);
    sim::ScBench<Model, Design, Trace> bench(
        "bench", golden, sim::vector_source(o, kWidths, std::move(vectors)), so, &cycle_model);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // complete elaboration
    if (o.tracing()) {
        bench.trace_to(o.trace_path(), sim::trace_window(o));
    }
    const auto t0 = std::chrono::steady_clock::now();
    sc_core::sc_start();
    if (!bench.write_error().empty()) {
        std::cerr << "polardot-sim-sc: " << bench.write_error() << '\n';
        return 2;
    }
    auto report = bench.report();
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bench.close_trace();
    bench.dut.final();
    files.commit();
    sim::print_summary(std::cerr, "polardot-sim-sc", std::string(Design::kTitle) + ", SystemC",
                       kWidths, input, report);
    files.write_summary("polardot-sim-sc", kWidths, input, report);
    return report.passed() && bench.done() ? 0 : 1;
}

}  // namespace

int sc_main(int argc, char** argv) {
    // The RTL is Verilated with a 1 ns time precision; SystemC must agree.
    sc_core::sc_set_time_resolution(1, sc_core::SC_NS);
    // Standard output may carry the result CSV: no kernel chatter there (the
    // SystemC banner goes to standard error; SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
    // in the environment silences it).
    sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    CLI::App app{
        "polardot-sim-sc: the SystemC bench of the blocks (ANGLE_W=12, COS_W=12).\n"
        "Same options as polardot-sim; the block is Verilator's SystemC build under an "
        "sc_clock,\nwith a driver and a monitor thread and the same scoreboard."};
    using namespace polardot::sim;
    return sim_tool_main(app, argc, argv, "polardot-sim-sc", kWidths,
                         [](const SimOptions& o, std::vector<polardot::AngleVector> vectors,
                            RunOutputs& files, const RunInput& input) {
                             const bool fst = !o.fst.empty();
                             if (o.design == "pipe") {
                                 return fst ? run<PipeDesign, PipeScModel_a12_c12_fst, FstTrace>(
                                                  o, std::move(vectors), files, input)
                                            : run<PipeDesign, PipeScModel_a12_c12, VcdTrace>(
                                                  o, std::move(vectors), files, input);
                             }
                             return fst ? run<Fig2Design, Fig2ScModel_a12_c12_fst, FstTrace>(
                                              o, std::move(vectors), files, input)
                                        : run<Fig2Design, Fig2ScModel_a12_c12, VcdTrace>(
                                              o, std::move(vectors), files, input);
                         });
}
