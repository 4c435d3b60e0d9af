// SPDX-License-Identifier: Apache-2.0
// polardot-sim: feeds angle vectors to the Verilated Fig. 2 block and checks
// every result bit for bit against the golden model (README, "Running your own vectors").
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "cli/summary.hpp"
#include "harness/block_dut.hpp"
#include "harness/block_models.hpp"
#include "harness/stream.hpp"
#include "polardot/fig2_cycle_model.hpp"
#include "polardot/golden.hpp"
#include "polardot/prom_locate.hpp"
#include "polardot/tool_cli.hpp"

namespace {

constexpr polardot::Widths kWidths{12, 12};

// One run of a design on a model built for the trace format asked for.
template <class Design, class Model, class Trace>
int run(const polardot::sim::SimOptions& o, std::vector<polardot::AngleVector> vectors,
        polardot::sim::RunOutputs& files, const polardot::sim::RunInput& input) {
    using namespace polardot;
    const GoldenModel golden(kWidths);
    typename Design::CycleModel cycle_model(golden);
    sim::BlockDut<Model, Design, Trace> dut(kWidths, o.tracing());
    if (o.tracing()) {
        dut.harness().open_trace(o.trace_path(), sim::trace_window(o));
    }
    sim::StreamOptions so = sim::stream_options(o);
    files.attach(so, kWidths.cos_w);
    const auto report = sim::run_stream(dut, &cycle_model, golden,
                                        sim::vector_source(o, kWidths, std::move(vectors)), so);
    dut.harness().close_trace();
    files.commit();
    sim::print_summary(std::cerr, "polardot-sim", Design::kTitle, kWidths, input, report);
    files.write_summary("polardot-sim", kWidths, input, report);
    return report.passed() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-sim: run angle vectors through a Verilated block (ANGLE_W=12, COS_W=12):\n"
        "the paper's Fig. 2 (--design seq) or the pipelined one (--design pipe),\nand check every "
        "result bit for bit against the golden model, and every "
        "register\nagainst the cycle model on every clock.\n"
        "The summary goes to standard error; the exit status is 0 only when every result "
        "matched,\n1 on a mismatch, 2 on bad input or options or a missing or wrong PROM table."};
    using namespace polardot::sim;
    return sim_tool_main(app, argc, argv, "polardot-sim", kWidths,
                         [](const SimOptions& o, std::vector<polardot::AngleVector> vectors,
                            RunOutputs& files, const RunInput& input) {
                             const bool fst = !o.fst.empty();
                             if (o.design == "pipe") {
                                 return fst ? run<PipeDesign, PipeModel_a12_c12_fst, FstTrace>(
                                                  o, std::move(vectors), files, input)
                                            : run<PipeDesign, PipeModel_a12_c12, VcdTrace>(
                                                  o, std::move(vectors), files, input);
                             }
                             return fst ? run<Fig2Design, Fig2Model_a12_c12_fst, FstTrace>(
                                              o, std::move(vectors), files, input)
                                        : run<Fig2Design, Fig2Model_a12_c12, VcdTrace>(
                                              o, std::move(vectors), files, input);
                         });
}
