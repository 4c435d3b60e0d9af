// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the option handling of polardot-sim and polardot-sim-sc
// (sim/cli/cli.cpp) and the unknown-option scan (common/src/tool_cli.cpp).
// The input is split at newlines into argv.
// Properties: no crash, no undefined behaviour, no exception other than
// CLI11's parse errors; accepted options satisfy their documented ranges.
#include <CLI/CLI.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "polardot/tool_cli.hpp"

namespace {
[[noreturn]] void fail() {
    __builtin_trap();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args{"polardot-sim"};
    std::string cur;
    for (std::size_t i = 0; i < size && args.size() < 64; ++i) {
        const char c = static_cast<char>(data[i]);
        if (c == '\n') {
            args.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) args.push_back(cur);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());

    CLI::App app{"fuzz"};
    polardot::sim::SimOptions o;
    polardot::sim::add_sim_options(app, o);
    // The unknown-option scan that every tool runs before parsing.
    std::vector<const char*> cargv(argv.begin(), argv.end());
    const std::string unknown =
        polardot::unknown_option_message(app, static_cast<int>(cargv.size()), cargv.data());
    if (!unknown.empty() && unknown.rfind("unknown option -", 0) != 0) fail();
    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::Error&) {
        return 0;  // --help lands here too, as CallForHelp
    }
    if (!(o.stall_in >= 0.0 && o.stall_in < 1.0) || !(o.stall_out >= 0.0 && o.stall_out < 1.0))
        fail();
    if (!(o.burst >= 1.0)) fail();
    if (o.design != "seq" && o.design != "pipe") fail();
    if (o.units != "code" && o.units != "deg" && o.units != "rad") fail();
    if (!o.vcd.empty() && !o.fst.empty()) fail();
    const std::string why = polardot::sim::check_sim_options(o);
    if (why.empty()) {
        const auto so = polardot::sim::stream_options(o);
        const auto window = polardot::sim::trace_window(o);
        if (o.trace_to && window.to_clock <= window.from_clock) fail();
        (void)so;
    }
    return 0;
}
