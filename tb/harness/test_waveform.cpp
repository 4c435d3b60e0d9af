// SPDX-License-Identifier: Apache-2.0
// The waveforms read back: the signals carry the paper's names (the Fig. 2
// block's, and the pipe's at its own scope), the result register holds at
// the documented clock what polardot-sim printed, the trace window is
// honoured, FST (through fst2vcd) says the same, and the GTKWave view names
// only signals that exist.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "check/scoreboard.hpp"
#include "polardot/fig2_cycle_model.hpp"
#include "tb_common.hpp"
#include "vcd_reader.hpp"
#include "vectors/stimulus.hpp"

using namespace polardot;
using polardot::tb::VcdReader;

namespace {

using Dir = polardot::tb::TempDir;

// The dot_code column of polardot-sim's CSV.
std::vector<std::int64_t> dot_codes(const std::string& csv_path) {
    std::ifstream in(csv_path);
    std::string line;
    std::getline(in, line);  // header
    std::vector<std::int64_t> codes;
    while (std::getline(in, line)) {
        std::stringstream s(line);
        std::string field;
        for (int i = 0; i < 5; ++i) std::getline(s, field, ',');
        codes.push_back(std::stoll(field));
    }
    return codes;
}

// Writes N random vectors and runs a simulator on them with a trace.
std::vector<std::int64_t> simulate(const Dir& d, const char* exe, const std::string& trace_opts,
                                   int n = 30) {
    std::ofstream in(d / "in.csv");
    for (const auto& v : sim::random_vectors(Widths{12, 12}, n, 5)) {
        in << sim::format_vector(v) << '\n';
    }
    in.close();
    const std::string cmd = std::string("'") + exe + "' '" + (d / "in.csv") + "' -o '" +
                            (d / "out.csv") + "' " + trace_opts + " 2>'" + (d / "log") + "'";
    REQUIRE(polardot::tb::run_shell(cmd) == 0);
    return dot_codes(d / "out.csv");
}

const char* const kPaperNames[] = {"rg1_q",          "rg2_q",
                                   "rg3_q",          "rg4_q",
                                   "sum1",           "sum2",
                                   "sum3",           "mx1",
                                   "prom1_cos",      "rg5_q",
                                   "rg6_q",          "rg7_q",
                                   "u_combine.sum4", "u_combine.half_sum4",
                                   "u_combine.sum5", "u_combine.mul1",
                                   "u_combine.sum6", "dot_q",
                                   "u_prom1.addr",   "u_prom1.u_rom.data_o"};

void check_names(const VcdReader& vcd, const std::string& top) {
    for (const char* name : kPaperNames) {
        CAPTURE(name);
        CHECK(vcd.has(top + name));
    }
    CHECK(vcd.width(top + "rg5_q") == 13);
    CHECK(vcd.width(top + "u_combine.mul1") == 28);
    CHECK(vcd.width(top + "dot_q") == 14);
}

// C++ bench, no stalls: vector k is taken in clock 3k and its result sits in
// dot_q, with out_valid_o high, during clock 3k + 6.  Clock c is dumped at
// 10c + 1 (inputs settled), 10c + 5 (rising edge) and 10c + 10 ns.
void check_results_at_documented_clocks(const VcdReader& vcd,
                                        const std::vector<std::int64_t>& codes) {
    const std::string top = "TOP.polardot_fig2.";
    REQUIRE(codes.size() == 30);
    for (std::size_t k = 0; k < codes.size(); ++k) {
        const std::uint64_t clock = 3 * k + Fig2CycleModel::kLatency;
        const std::uint64_t t = 10 * clock + 1;
        CAPTURE(k, clock);
        REQUIRE(vcd.at(top + "out_valid_o", t) == 1);
        REQUIRE(vcd.signed_at(top + "dot_q", t) == codes[k]);
        REQUIRE(vcd.signed_at("TOP.dot_o", t) == codes[k]);
        if (clock > 0) REQUIRE(vcd.at(top + "out_valid_o", t - 10) == 0);
    }
}

// polardot_pipe's names at its own scope (rtl/polardot_pipe.v): the wires
// that view its shell's registers (rg1_q..rg7_q, dot_q), SUM1..SUM3 and the
// arithmetic, with their widths at 12/12; and the shell's own registers and
// PROM1 copies (u_shell: g_copies.g_prom1[0..2].u_prom1 read SUM1..SUM3).
struct NamedWidth {
    const char* name;
    int width;
};
const NamedWidth kPipeNames[] = {{"rg1_q", 12},
                                 {"rg2_q", 12},
                                 {"rg3_q", 12},
                                 {"rg4_q", 12},
                                 {"sum1", 12},
                                 {"sum2", 12},
                                 {"sum3", 12},
                                 {"rg5_q", 13},
                                 {"rg6_q", 13},
                                 {"rg7_q", 13},
                                 {"u_combine.sum4", 14},
                                 {"u_combine.half_sum4", 14},
                                 {"u_combine.sum5", 14},
                                 {"u_combine.mul1", 28},
                                 {"u_combine.sum6", 28},
                                 {"dot_q", 14},
                                 {"u_shell.held_q", 48},
                                 {"u_shell.cos_q", 39},
                                 {"u_shell.g_copies.valid_q", 3},
                                 {"u_shell.g_copies.g_prom1[0].u_prom1.angle_i", 12},
                                 {"u_shell.g_copies.g_prom1[1].u_prom1.angle_i", 12},
                                 {"u_shell.g_copies.g_prom1[2].u_prom1.angle_i", 12},
                                 {"u_shell.g_copies.g_prom1[0].u_prom1.cos_o", 13},
                                 {"u_shell.u_out.out_valid_q", 1},
                                 {"u_shell.u_out.dot_q", 14}};

void check_pipe_names(const VcdReader& vcd, const std::string& top) {
    for (const NamedWidth& n : kPipeNames) {
        CAPTURE(n.name);
        REQUIRE(vcd.has(top + n.name));
        CHECK(vcd.width(top + n.name) == n.width);
    }
}

// What the pipe's names view, at every dumped time: rg1_q..rg4_q are the
// fields of the shell's held_q, rg5_q..rg7_q those of its cos_q, dot_q its
// output register; SUM1..SUM3 are what the three PROM1 copies read.
void check_pipe_views(const VcdReader& vcd, const std::string& top) {
    const std::string copy = top + "u_shell.g_copies.g_prom1[";
    int checked = 0;
    for (std::uint64_t t : vcd.times()) {
        CAPTURE(t);
        const std::uint64_t held = vcd.at(top + "u_shell.held_q", t);
        const std::uint64_t cos = vcd.at(top + "u_shell.cos_q", t);
        for (int k = 0; k < 4; ++k) {
            const std::string rg = top + "rg" + std::to_string(k + 1) + "_q";
            REQUIRE(vcd.at(rg, t) == ((held >> (12 * (3 - k))) & 0xfffU));
        }
        for (int k = 0; k < 3; ++k) {
            const std::string rg = top + "rg" + std::to_string(k + 5) + "_q";
            REQUIRE(vcd.at(rg, t) == ((cos >> (13 * k)) & 0x1fffU));
            const std::string sum = top + "sum" + std::to_string(k + 1);
            REQUIRE(vcd.at(copy + std::to_string(k) + "].u_prom1.angle_i", t) == vcd.at(sum, t));
        }
        const std::uint64_t rg2 = vcd.at(top + "rg2_q", t), rg4 = vcd.at(top + "rg4_q", t);
        REQUIRE(vcd.at(top + "sum3", t) == ((rg2 - rg4) & 0xfffU));
        REQUIRE(vcd.at(top + "dot_q", t) == vcd.at(top + "u_shell.u_out.dot_q", t));
        ++checked;
    }
    CHECK(checked > 100);
}

// C++ bench, no stalls: the pipe takes vector k in clock k and its result
// sits in dot_q, with out_valid_o high, during clock k + 4 (rtl/polardot_pipe.v).
void check_pipe_results(const VcdReader& vcd, const std::vector<std::int64_t>& codes) {
    const std::string top = "TOP.polardot_pipe.";
    constexpr std::uint64_t kPipeLatency = 4;
    REQUIRE(codes.size() == 30);
    for (std::size_t k = 0; k < codes.size(); ++k) {
        const std::uint64_t clock = k + kPipeLatency;
        const std::uint64_t t = 10 * clock + 1;
        CAPTURE(k, clock);
        REQUIRE(vcd.at(top + "out_valid_o", t) == 1);
        REQUIRE(vcd.signed_at(top + "dot_q", t) == codes[k]);
        REQUIRE(vcd.signed_at("TOP.dot_o", t) == codes[k]);
    }
    REQUIRE(vcd.at(top + "out_valid_o", 10 * (kPipeLatency - 1) + 1) == 0);
}

}  // namespace

TEST_CASE("VCD of the pipe: its names and widths at its own scope, and what they view", "[wave]") {
    Dir d;
    const auto codes =
        simulate(d, POLARDOT_SIM_EXE, "--design pipe --vcd '" + (d / "run.vcd") + "'");
    const VcdReader vcd(d / "run.vcd");
    check_pipe_names(vcd, "TOP.polardot_pipe.");
    check_pipe_views(vcd, "TOP.polardot_pipe.");
    check_pipe_results(vcd, codes);
}

TEST_CASE("VCD: paper names, and dot_q at the documented clock equals polardot-sim's output",
          "[wave]") {
    Dir d;
    const auto codes = simulate(d, POLARDOT_SIM_EXE, "--vcd '" + (d / "run.vcd") + "'");
    const VcdReader vcd(d / "run.vcd");
    CHECK(vcd.timescale() == "1ns");
    check_names(vcd, "TOP.polardot_fig2.");
    check_results_at_documented_clocks(vcd, codes);
}

TEST_CASE("FST through fst2vcd says the same", "[wave]") {
    Dir d;
    const auto codes = simulate(d, POLARDOT_SIM_EXE, "--fst '" + (d / "run.fst") + "'");
    REQUIRE(polardot::tb::run_shell("fst2vcd -f '" + (d / "run.fst") + "' -o '" + (d / "run.vcd") +
                                    "' >/dev/null 2>&1") == 0);
    const VcdReader vcd(d / "run.vcd");
    check_names(vcd, "TOP.polardot_fig2.");
    check_results_at_documented_clocks(vcd, codes);
}

TEST_CASE("the trace window dumps only the clocks asked for", "[wave]") {
    Dir d;
    simulate(d, POLARDOT_SIM_EXE, "--vcd '" + (d / "run.vcd") + "' --trace-from 30 --trace-to 60");
    const VcdReader vcd(d / "run.vcd");
    REQUIRE_FALSE(vcd.times().empty());
    CHECK(vcd.times().front() == 301);  // clock 30, inputs settled
    CHECK(vcd.times().back() == 600);   // end of clock 59
}

TEST_CASE("SystemC VCD and FST: paper names, and the results in output order", "[wave]") {
    for (const char* format : {"vcd", "fst"}) {
        CAPTURE(format);
        Dir d;
        const std::string file = d / (std::string("run.") + format);
        const auto codes =
            simulate(d, POLARDOT_SIM_SC_EXE, std::string("--") + format + " '" + file + "'");
        std::string vcd_path = file;
        if (std::string(format) == "fst") {
            vcd_path = d / "run.vcd";
            REQUIRE(polardot::tb::run_shell(std::string("fst2vcd -f '")
                                                .append(file)
                                                .append("' -o '")
                                                .append(vcd_path)
                                                .append("' >/dev/null 2>&1")) == 0);
        }
        const VcdReader vcd(vcd_path);
        const std::string top = "bench.dut.polardot_fig2.";
        check_names(vcd, top);
        // Sampled after each rising edge: the dot_q of every clock with
        // out_valid_o high, in order, is the CSV's dot_code column.
        std::vector<std::int64_t> seen;
        for (std::uint64_t t : vcd.times()) {
            if (t % 10 != 0) continue;  // rising edges at multiples of 10 ns
            if (vcd.at(top + "out_valid_o", t) == 1)
                seen.push_back(vcd.signed_at(top + "dot_q", t));
        }
        CHECK(seen == codes);
    }
}

TEST_CASE("the GTKWave view names only signals the trace has", "[wave]") {
    Dir d;
    simulate(d, POLARDOT_SIM_EXE, "--vcd '" + (d / "run.vcd") + "'", 3);
    const VcdReader vcd(d / "run.vcd");
    std::ifstream save(POLARDOT_GTKW);
    REQUIRE(save);
    std::string line;
    int signals = 0;
    const std::regex range(R"(\[[0-9]+:[0-9]+\]$)");
    while (std::getline(save, line)) {
        if (line.rfind("TOP.", 0) != 0) continue;
        const std::string name = std::regex_replace(line, range, "");
        CAPTURE(line);
        CHECK(vcd.has(name));
        ++signals;
    }
    CHECK(signals >= 30);
}
