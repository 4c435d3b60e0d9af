// SPDX-License-Identifier: Apache-2.0
// polardot-sim and polardot-prom as a user runs them: exit status, messages,
// CSV output, and no output file left behind on an error.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "json_reader.hpp"
#include "polardot/accuracy.hpp"
#include "polardot/formulas.hpp"
#include "polardot/golden.hpp"
#include "polardot/prom_hex.hpp"
#include "polardot/prom_locate.hpp"
#include "bench/bench_figure.hpp"
#include "cli/cli.hpp"
#include "harness/block_dut.hpp"
#include "harness/block_models.hpp"
#include "check/scoreboard.hpp"
#include "vectors/stimulus.hpp"
#include "vectors/vector_io.hpp"
#include "polardot/tool_cli.hpp"
#include "tb_common.hpp"

using namespace polardot;
using polardot::tb::read_file;

namespace {

using tb::TempDir;
using Run = tb::ToolRun;

bool exists(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0;
}

// The names in the directory (temporary leftovers show here).
std::string listing(const TempDir& t) {
    std::string s;
    if (FILE* p = ::popen(("ls -A '" + t.path + "'").c_str(), "r")) {
        char buf[256];
        while (std::fgets(buf, sizeof buf, p)) s += buf;
        ::pclose(p);
    }
    return s;
}

Run run(const TempDir& t, const std::string& args, const std::string& stdin_text = "",
        const char* exe = POLARDOT_SIM_EXE) {
    return tb::run_tool(std::string("'") + exe + "' " + args, t, stdin_text);
}

}  // namespace

TEST_CASE("polardot-sim: --help names every option", "[cli]") {
    TempDir t;
    const Run r = run(t, "--help");
    CHECK(r.status == 0);
    for (const char* opt : {"--input", "--units", "--random", "--seed", "--output", "--vcd",
                            "--stall-in", "--stall-out", "--corners", "--trace-from", "--trace-to",
                            "--fst", "--burst", "--summary-json"}) {
        CAPTURE(opt);
        CHECK(r.out.find(opt) != std::string::npos);
    }
}

TEST_CASE("polardot-sim: CSV in, CSV out, bit-exact with docs/formats.md", "[cli]") {
    TempDir t;
    // Random vectors written by this test; the expected codes come from the
    // golden model, computed here and not by the tool.
    const Widths w{12, 12};
    const GoldenModel g(w);
    const auto vectors = sim::random_vectors(w, 2000, 99);
    std::string csv = "# test vectors\n";
    for (const auto& v : vectors) csv += sim::format_vector(v) + "\n";
    const std::string input = t.write("in.csv", csv);
    const Run r = run(t, "--units code --input '" + input + "' --output -");
    INFO(r.err);
    REQUIRE(r.status == 0);
    std::istringstream lines(r.out);
    std::string line;
    REQUIRE(std::getline(lines, line));
    CHECK(line == "alpha_n,beta_n,alpha_l,beta_l,dot_code,dot");
    for (const auto& v : vectors) {
        REQUIRE(std::getline(lines, line));
        const std::int32_t dot = g.dot(v);
        REQUIRE(line == sim::format_vector(v) + "," + std::to_string(dot) + "," +
                            sim::format_fixed(dot, 12));
    }
    CHECK_FALSE(std::getline(lines, line));
    CHECK(r.err.find("clocks per result   3.00") != std::string::npos);
    CHECK(r.err.find("PASS") != std::string::npos);
}

TEST_CASE("polardot-sim: stdin, degrees, stalls and a summary with every figure", "[cli]") {
    TempDir t;
    const Run r = run(t, "- --units deg --stall-in 0.3 --stall-out 0.4 --seed 5 -o -",
                      "90,0,90,0\n0,0,0,90\n0,45,0,45\n");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.out ==
          "alpha_n,beta_n,alpha_l,beta_l,dot_code,dot\n"
          "1024,0,1024,0,4095,0.999755859375\n"
          "0,0,0,1024,0,0\n"
          "0,512,0,512,4094,0.99951171875\n");
    for (const char* field : {"vectors             3", "clocks ", "clocks per result", "mismatches",
                              "worst error", "results per second"}) {
        CAPTURE(field);
        CHECK(r.err.find(field) != std::string::npos);
    }
}

TEST_CASE("polardot-sim: --random, --corners and --vcd", "[cli]") {
    TempDir t;
    const std::string vcd = (t / "run.vcd");
    const Run r = run(t, "--corners --random 2000 --seed 3 --vcd '" + vcd + "' --trace-to 100");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.err.find("mismatches          0 (golden model), 0 (cycle model)") != std::string::npos);
    const std::string trace = read_file(vcd);
    CHECK(trace.find("rg5_q") != std::string::npos);
    CHECK(trace.find("u_prom1") != std::string::npos);
    CHECK(trace.find("mul1") != std::string::npos);
    CHECK(trace.find("#995") != std::string::npos);   // clock 99 is in the window
    CHECK(trace.find("#1005") == std::string::npos);  // clock 100 is not
}

TEST_CASE("polardot-sim: bad input names line and field, exits 2, runs nothing, writes nothing", "[cli]") {
    TempDir t;
    const std::string out = (t / "out.csv");
    struct Case {
        const char* input;
        const char* units;
        const char* message;
    };
    const Case cases[] = {
        {"1,2,3,4\n5,6,7\n", "code", "in.csv:2: expected 4 fields"},
        {"1,2,3,4,\n", "code",
         "in.csv:1: expected 4 fields (alpha_n,beta_n,alpha_l,beta_l), found 5"},
        {"1,2,x,4\n", "code", "in.csv:1: field 3 (alpha_l): 'x' is not a decimal integer code"},
        {"1,2,3,4096\n", "code",
         "in.csv:1: field 4 (beta_l): code '4096' is out of range [0, 4095]"},
        {"nan,0,0,0\n", "deg", "in.csv:1: field 1 (alpha_n): 'nan' is not a decimal number"},
        {"0,inf,0,0\n", "rad", "in.csv:1: field 2 (beta_n): 'inf' is not a decimal number"},
        {"", "code", "in.csv: no vectors to simulate"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.input);
        const std::string input = t.write("in.csv", c.input);
        const Run r = run(t, std::string("--units ")
                                 .append(c.units)
                                 .append(" '")
                                 .append(input)
                                 .append("' -o '")
                                 .append(out)
                                 .append("'"));
        CHECK(r.status == 2);
        CHECK(r.err.find(c.message) != std::string::npos);
        CHECK(r.err.find("PASS") == std::string::npos);  // no simulation ran
        CHECK_FALSE(exists(out));
    }
    CHECK(listing(t) == "in.csv\n");  // no temporary file left either
}

TEST_CASE("polardot-sim: unreadable inputs and outputs, bad options", "[cli]") {
    TempDir t;
    const std::string good = t.write("good.csv", "1,2,3,4\n");
    Run r = run(t, "'" + (t / "missing.csv") + "'");
    CHECK(r.status == 2);
    CHECK(r.err.find("missing.csv: cannot open for reading") != std::string::npos);
    r = run(t, "'" + (t / "") + "'");
    CHECK(r.status == 2);
    CHECK(r.err.find("cannot read") != std::string::npos);
    r = run(t, "'" + good + "' -o /nonexistent-dir/out.csv");
    CHECK(r.status == 2);
    CHECK(r.err.find("cannot write /nonexistent-dir/out.csv") != std::string::npos);
    r = run(t, "--random 10 --stall-out 1.5");
    CHECK(r.status == 2);
    r = run(t, "--random 10 --units furlongs");
    CHECK(r.status == 2);
    r = run(t, "--no-such-option");
    CHECK(r.status == 2);
    r = run(t, "");
    CHECK(r.status == 2);
    CHECK(r.err.find("nothing to simulate") != std::string::npos);
}

TEST_CASE("polardot-prom: writes the committed table and checks it", "[cli]") {
    TempDir t;
    const std::string hex = (t / "cos.hex");
    Run r = run(t, "--angle-w 12 --cos-w 12 -o '" + hex + "'", "", POLARDOT_PROM_EXE);
    REQUIRE(r.status == 0);
    CHECK(read_file(hex) ==
          read_file(std::string(POLARDOT_PROM_DIR) + "/polardot_cos_a12_c12.hex"));
    r = run(t,
            "--check '" + std::string(POLARDOT_PROM_DIR) +
                "/polardot_cos_a8_c8.hex' --angle-w 8 --cos-w 8",
            "", POLARDOT_PROM_EXE);
    CHECK(r.status == 0);
    r = run(t, "--check '" + hex + "' --angle-w 12 --cos-w 11", "", POLARDOT_PROM_EXE);
    CHECK(r.status == 1);
    CHECK(r.err.find("differs") != std::string::npos);
    r = run(t, "--angle-w 2 -o -", "", POLARDOT_PROM_EXE);
    CHECK(r.status == 2);
}

TEST_CASE("polardot-sim-sc: the SystemC bench gives the same CSV as the C++ bench", "[cli]") {
    TempDir t;
    const std::string cpp = (t / "cpp.csv");
    const std::string sc = (t / "sc.csv");
    const std::string args = "--corners --random 3000 --seed 21 --stall-in 0.3 --stall-out 0.3 -o ";
    Run r = run(t, args + "'" + cpp + "'");
    REQUIRE(r.status == 0);
    r = run(t, args + "'" + sc + "'", "", POLARDOT_SIM_SC_EXE);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.err.find("polardot-sim-sc: design seq (Fig. 2, one PROM), SystemC") !=
          std::string::npos);
    CHECK(r.err.find("0 (cycle model)") != std::string::npos);
    REQUIRE(read_file(cpp).size() > std::size_t{3000} * 10);
    CHECK(read_file(cpp) == read_file(sc));
}

TEST_CASE("polardot-sim-sc: bad input is refused before elaboration", "[cli]") {
    TempDir t;
    const std::string input = t.write("in.csv", "1,2,3\n");
    const Run r = run(t, "'" + input + "'", "", POLARDOT_SIM_SC_EXE);
    CHECK(r.status == 2);
    CHECK(r.err.find("in.csv:1: expected 4 fields") != std::string::npos);
}

TEST_CASE("polardot-sim: --design seq and --design pipe write the same CSV", "[cli]") {
    TempDir t;
    const std::string input =
        t.write("in.csv", "# degrees\n90,0,45,0\n10,20,30,40\n-5,370,0.5,-0.5\n");
    const std::string a = (t / "seq.csv");
    const std::string b = (t / "pipe.csv");
    const std::string args =
        " --units deg --corners --random 4000 --seed 8 --stall-out 0.25 '" + input + "' -o ";
    REQUIRE(run(t, "--design seq" + args + "'" + a + "'").status == 0);
    const Run r = run(t, "--design pipe" + args + "'" + b + "'");
    REQUIRE(r.status == 0);
    CHECK(r.err.find("design pipe (one result per clock") != std::string::npos);
    REQUIRE(read_file(a).size() > std::size_t{4000} * 10);
    CHECK(read_file(a) == read_file(b));
    CHECK(run(t, "--design fast --random 3").status == 2);
}

// ---------------------------------------------------------------- no silent wrong answer

namespace {

// Every tool, with an option it has and a misspelling of it.
struct ToolCase {
    const char* name;
    const char* exe;
    const char* args;   // what the user typed
    const char* typo;   // the option misspelt in it
    const char* right;  // the option meant
};
const ToolCase kTools[] = {
    {"polardot-sim", POLARDOT_SIM_EXE, "--unit deg --input my.csv", "--unit", "--units"},
    {"polardot-sim-sc", POLARDOT_SIM_SC_EXE, "--sede 3 --random 5", "--sede", "--seed"},
    {"polardot-prom", POLARDOT_PROM_EXE, "--angle-width 12 -o -", "--angle-width", "--angle-w"},
    {"polardot-accuracy", POLARDOT_ACCURACY_EXE, "--exhaustve", "--exhaustve", "--exhaustive"},
    {"polardot-render", POLARDOT_RENDER_EXE, "--sise 64", "--sise", "--size"},
    {"polardot-bench", POLARDOT_BENCH_EXE, "--vector 10", "--vector", "--vectors"},
    {"polardot-verify", POLARDOT_VERIFY_EXE, "--out x --shards 1/2", "--shards", "--shard"},
};

std::string cmake_project_version() {
    const std::string cmake = read_file(std::string(POLARDOT_SOURCE_DIR) + "/CMakeLists.txt");
    const std::string key = "project(polardot VERSION ";
    const auto at = cmake.find(key);
    if (at == std::string::npos) return "?";
    const auto from = at + key.size();
    return cmake.substr(from, cmake.find(' ', from) - from);
}

// A copy of an executable in a directory of its own, as after moving a
// build: no prom/ beside it.
std::string copy_exe(const TempDir& t, const char* exe, const std::string& name) {
    std::system(("mkdir -p '" + (t / "bin") + "'").c_str());
    std::string to = (t / "bin/" + name);
    std::system(("cp '" + std::string(exe) + "' '" + to + "'").c_str());
    return to;
}

std::string real_path(const std::string& p) {
    char* r = ::realpath(p.c_str(), nullptr);
    std::string s = r ? r : p;
    std::free(r);
    return s;
}

}  // namespace

TEST_CASE("every tool: --version prints the one project version", "[cli]") {
    TempDir t;
    REQUIRE(std::string(POLARDOT_PROJECT_VERSION) == cmake_project_version());
    for (const ToolCase& tool : kTools) {
        CAPTURE(tool.name);
        const Run r = run(t, "--version", "", tool.exe);
        CHECK(r.status == 0);
        CHECK(r.out == std::string(tool.name) + " " + POLARDOT_PROJECT_VERSION + "\n");
        CHECK(run(t, "--help", "", tool.exe).out.find("--version") != std::string::npos);
    }
    // The bench variants are built by `make bench` only; check one if present.
    const std::string variant = std::string(POLARDOT_BUILD_DIR) + "/polardot-bench-variant-project";
    if (exists(variant)) {
        CHECK(run(t, "--version", "", variant.c_str()).out ==
              std::string("polardot-bench-variant ") + POLARDOT_PROJECT_VERSION + "\n");
    }
}

TEST_CASE("every tool: an unknown option is named, with the nearest valid one", "[cli]") {
    TempDir t;
    for (const ToolCase& tool : kTools) {
        CAPTURE(tool.name);
        const Run r = run(t, tool.args, "", tool.exe);
        CHECK(r.status == 2);
        // (polardot-sim-sc: after the SystemC banner)
        CHECK(r.err.find(std::string(tool.name) + ": unknown option " + tool.typo +
                         "; did you mean " + tool.right + "?\n") != std::string::npos);
        CHECK(r.err.find("required") == std::string::npos);
    }
    Run r = run(t, "--random 5 --frobnicate");
    CHECK(r.status == 2);
    CHECK(r.err == "polardot-sim: unknown option --frobnicate (--help lists the options)\n");
    r = run(t, "--random 5 --stall 0.2");
    CHECK(r.err ==
          "polardot-sim: unknown option --stall; did you mean --stall-in or --stall-out?\n");
}

TEST_CASE("unknown_option_message: values, short options, = and -- are not options", "[cli]") {
    CLI::App app{"t"};
    sim::SimOptions o;
    sim::add_sim_options(app, o);
    auto msg = [&](std::vector<const char*> args) {
        args.insert(args.begin(), "polardot-sim");
        return unknown_option_message(app, static_cast<int>(args.size()), args.data());
    };
    CHECK(
        msg({"--units", "deg", "-", "--seed", "-1", "--stall-in=0.5", "-r", "10", "-r10"}).empty());
    CHECK(msg({"--random", "3", "--", "--unit"}).empty());  // after --: positional
    CHECK(msg({"--unit=deg"}) == "unknown option --unit; did you mean --units?");
    CHECK(msg({"--corner"}) == "unknown option --corner; did you mean --corners?");
    CHECK(msg({"--output-file", "x"}) == "unknown option --output-file; did you mean --output?");
    CHECK(msg({"--sede", "4"}) == "unknown option --sede; did you mean --seed?");
    CHECK(msg({"-q"}) == "unknown option -q");
    CHECK(msg({"-10.5e3", "-.5"}).empty());  // numbers are values
}

TEST_CASE("polardot-sim: the summary states the unit it read and the PROM table", "[cli]") {
    TempDir t;
    const std::string deg = t.write("deg.csv", "90,0,45,0\n");
    Run r = run(t, "--units deg '" + deg + "'");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.err.find("polardot-sim: design seq (Fig. 2, one PROM), ANGLE_W=12 COS_W=12\n") !=
          std::string::npos);
    CHECK(r.err.find("\n  input units         deg (--units deg)\n") != std::string::npos);
    const std::string table =
        real_path(std::string(POLARDOT_BUILD_DIR) + "/prom/polardot_cos_a12_c12.hex");
    CHECK(r.err.find("\n  PROM table          " + table + "\n") != std::string::npos);
    CHECK(r.err.find("PASS: 1 results, 0 mismatches") != std::string::npos);

    const std::string header =
        t.write("h.csv", "alpha_n_deg,beta_n_deg,alpha_l_deg,beta_l_deg\n90,0,45,0\n");
    r = run(t, "'" + header + "' -o -");
    REQUIRE(r.status == 0);
    CHECK(r.err.find("  input units         deg (the header of " + header + ")\n") !=
          std::string::npos);
    CHECK(r.out == "alpha_n,beta_n,alpha_l,beta_l,dot_code,dot\n1024,0,512,0,2896,0.70703125\n");

    r = run(t, "'" + deg + "'");
    CHECK(
        r.err.find("  input units         code (the default: no --units, no unit in a header)\n") !=
        std::string::npos);
    r = run(t, "--random 3", "", POLARDOT_SIM_SC_EXE);
    CHECK(r.err.find("  input units         code (generated vectors: --corners, --random)\n") !=
          std::string::npos);
    CHECK(r.err.find("  PROM table          " + table + "\n") != std::string::npos);
}

TEST_CASE("polardot-sim: a units header that disagrees with --units is an error", "[cli]") {
    TempDir t;
    const std::string in =
        t.write("in.csv", "alpha_n_deg,beta_n_deg,alpha_l_deg,beta_l_deg\n90,0,45,0\n");
    for (const char* exe : {POLARDOT_SIM_EXE, POLARDOT_SIM_SC_EXE}) {
        CAPTURE(exe);
        const Run r = run(t, "--units code '" + in + "'", "", exe);
        CHECK(r.status == 2);
        CHECK(r.err.find(in +
                         ":1: the header declares units deg (alpha_n_deg,...) but --units code "
                         "was given; drop --units or make them agree") != std::string::npos);
        CHECK(r.err.find("PASS") == std::string::npos);
        CHECK(run(t, "--units deg '" + in + "'", "", exe).status == 0);
    }
}

TEST_CASE("polardot-sim: degrees read as codes draw a warning, and a bad code names --units", "[cli]") {
    TempDir t;
    std::string rows;
    for (int i = 0; i < 12; ++i) rows += std::to_string(i * 30) + ",0,45,90\n";
    const std::string in = t.write("my.csv", rows);
    Run r = run(t, "'" + in + "'");
    CHECK(r.status == 0);  // valid codes: a warning, not an error
    CHECK(
        r.err.find("polardot-sim: warning: " + in +
                   ": all 12 vectors lie in 0..360; if these are degrees, run with --units deg") !=
        std::string::npos);
    r = run(t, "--units code '" + in + "'");
    CHECK(r.err.find("warning") == std::string::npos);
    r = run(t, "--units deg '" + in + "'");
    CHECK(r.err.find("warning") == std::string::npos);

    const std::string neg = t.write("neg.csv", "-40,0,0,0\n");
    r = run(t, "'" + neg + "'");
    CHECK(r.status == 2);
    CHECK(r.err == "polardot-sim: " + neg +
                       ":1: field 1 (alpha_n): '-40' is negative; codes are in [0, 4095] (read as "
                       "an angle code; for degrees or radians give --units deg or --units rad)\n");
}

TEST_CASE("polardot-sim: a moved executable finds no PROM table: a clear error, no simulation", "[cli]") {
    TempDir t;
    const std::string build_prom = std::string(POLARDOT_BUILD_DIR) + "/prom";
    ::unsetenv("POLARDOT_PROM_DIR");
    for (const auto& [name, exe] :
         {std::pair<std::string, const char*>{"polardot-sim", POLARDOT_SIM_EXE},
          {"polardot-sim-sc", POLARDOT_SIM_SC_EXE}}) {
        CAPTURE(name);
        const std::string moved = copy_exe(t, exe, name);
        const std::string bin = real_path((t / "bin"));
        Run r = run(t, "--random 10", "", moved.c_str());
        CHECK(r.status == 2);
        CHECK(r.err.find(name +
                         ": cannot find the PROM table polardot_cos_a12_c12.hex (for "
                         "ANGLE_W=12 COS_W=12); looked in " +
                         bin + "/prom/polardot_cos_a12_c12.hex, " + bin +
                         "/../share/polardot/prom/polardot_cos_a12_c12.hex ($POLARDOT_PROM_DIR "
                         "not set); give --prom-dir DIR or set POLARDOT_PROM_DIR; run 'make "
                         "prom'") != std::string::npos);
        CHECK(r.err.find("PASS") == std::string::npos);
        CHECK(r.err.find("FAIL") == std::string::npos);
        CHECK(r.err.find("readmem") == std::string::npos);

        r = run(t, "--random 10 --prom-dir '" + build_prom + "'", "", moved.c_str());
        CHECK(r.status == 0);
        CHECK(r.err.find("PASS: 10 results, 0 mismatches") != std::string::npos);
        ::setenv("POLARDOT_PROM_DIR", build_prom.c_str(), 1);
        r = run(t, "--random 10", "", moved.c_str());
        ::unsetenv("POLARDOT_PROM_DIR");
        CHECK(r.status == 0);
        CHECK(r.err.find("PASS: 10 results, 0 mismatches") != std::string::npos);
        r = run(t, "--random 10 --prom-dir '" + (t / "nowhere") + "'", "", moved.c_str());
        CHECK(r.status == 2);
        CHECK(r.err.find(name + ": --prom-dir " + (t / "nowhere") +
                         " has no PROM table polardot_cos_a12_c12.hex") != std::string::npos);
    }
}

TEST_CASE("polardot-sim: a truncated or wrong-width PROM table is refused before simulation", "[cli]") {
    TempDir t;
    const std::string moved = copy_exe(t, POLARDOT_SIM_EXE, "polardot-sim");
    std::system(("mkdir -p '" + (t / "bin/prom") + "' '" + (t / "other") + "'").c_str());
    const std::string good = prom_hex_text(Widths{12, 12});
    // Beside the executable: truncated.
    const std::string beside = t.write("bin/prom/polardot_cos_a12_c12.hex",
                                       good.substr(0, good.size() - std::size_t{4} * 100));
    Run r = run(t, "--random 10", "", moved.c_str());
    CHECK(r.status == 2);
    CHECK(r.err == "polardot-sim: PROM table " + beside +
                       ": has 924 words, a table for ANGLE_W=12 COS_W=12 has 1024 (truncated?); "
                       "run 'make prom' to regenerate rtl/prom/*.hex and rebuild (the build copies "
                       "them to build/prom/)\n");
    // Through --prom-dir: the 8/8 table under the 12/12 name.
    const std::string other =
        t.write("other/polardot_cos_a12_c12.hex", prom_hex_text(Widths{8, 8}));
    r = run(t, "--random 10 --prom-dir '" + (t / "other") + "'", "", moved.c_str());
    CHECK(r.status == 2);
    CHECK(r.err.find("polardot-sim: PROM table " + other +
                     ": line 2: word 'ff' has 2 hex digits, expected 3 for COS_W=12") !=
          std::string::npos);
    CHECK(r.err.find("PASS") == std::string::npos);
    // A good table beside the executable: found without any option.
    t.write("bin/prom/polardot_cos_a12_c12.hex", good);
    r = run(t, "--random 10", "", moved.c_str());
    CHECK(r.status == 0);
    CHECK(r.err.find("  PROM table          " + real_path(beside) + "\n") != std::string::npos);
}

TEST_CASE("render, verify, bench: --prom-dir is checked before anything runs", "[cli]") {
    TempDir t;
    const std::string nowhere = (t / "nowhere");
    for (const auto& [name, exe, args] :
         {std::tuple<std::string, const char*, std::string>{
              "polardot-render", POLARDOT_RENDER_EXE, "--size 8 -o '" + (t / "x.png") + "'"},
          {"polardot-verify", POLARDOT_VERIFY_EXE, "--out '" + (t / "v") + "'"},
          {"polardot-bench", POLARDOT_BENCH_EXE, "--vectors 10 --reps 1"}}) {
        CAPTURE(name);
        const Run r = run(t, args + " --prom-dir '" + nowhere + "'", "", exe);
        CHECK(r.status == 2);
        CHECK(r.err.find(name + ": --prom-dir " + nowhere +
                         " has no PROM table polardot_cos_a12_c12.hex") != std::string::npos);
        CHECK(run(t, "--help", "", exe).out.find("POLARDOT_PROM_DIR") != std::string::npos);
    }
    CHECK_FALSE(exists((t / "x.png")));
}

namespace {
// One vector through a bare Harness of the Fig. 2 block, loaded with the
// table at prom_file: its dot_o.
std::int32_t one_dot(const std::string& prom_file, const AngleVector& v) {
    sim::Harness<sim::Fig2Model_a12_c12> h(false, prom_file);
    auto& top = h.top();
    top.rst_ni = 0;
    top.in_valid_i = 0;
    top.out_ready_i = 1;
    h.tick();
    top.rst_ni = 1;
    top.in_valid_i = 1;
    top.alpha_n_i = v.alpha_n;
    top.beta_n_i = v.beta_n;
    top.alpha_l_i = v.alpha_l;
    top.beta_l_i = v.beta_l;
    for (int clock = 0; clock < 20; ++clock) {
        h.eval();
        const bool taken = top.in_ready_o != 0;
        h.tick_settled();
        if (taken) top.in_valid_i = 0;
        if (top.out_valid_o) return sim::sign_extend(top.dot_o, 14);
    }
    return 99999;
}
}  // namespace

TEST_CASE("Harness: the model loads the table given as +polardot_prom=, not the built-in path", "[cli]") {
    TempDir t;
    const Widths w{12, 12};
    const AngleVector v{100, 200, 300, 400};
    const std::int32_t expected = GoldenModel(w).dot(v);
    REQUIRE(expected != 0);
    // The located table (build/prom/, beside this test) gives the golden result...
    const std::string located = prom_table(w);
    CHECK(located == real_path(std::string(POLARDOT_BUILD_DIR) + "/prom/polardot_cos_a12_c12.hex"));
    CHECK(one_dot(located, v) == expected);
    // ...and a table of zeros, passed the same way, gives 0: the plusarg is what is read.
    std::string zeros = "// zeros\n";
    for (std::uint32_t r = 0; r < w.quarter(); ++r) zeros += "000\n";
    CHECK(one_dot(t.write("zeros.hex", zeros), v) == 0);
}

// ---------------------------------------------------------------- JSON for the scripts

namespace {

using tb::JsonReader;
using tb::JsonValue;

JsonValue read_json(const std::string& path) {
    const std::string text = read_file(path);
    INFO(path << ":\n" << text);
    REQUIRE_FALSE(text.empty());
    return JsonReader::parse(text);
}

double relative_gap(double a, double b) {
    return std::fabs(a - b) / std::max(std::fabs(b), 1e-300);
}

// The text lines of polardot-bench, as a person reads them.
struct TextFigure {
    std::string name;
    std::uint64_t results;
    double median, min, max;
    std::size_t reps;
    bool passed;
    std::string fingerprint;
};

std::vector<TextFigure> text_figures(const std::string& out) {
    static const std::regex line(
        R"(bench (\S+) +results +(\d+) +median +(\S+)/s +min +(\S+)/s +max +(\S+)/s +reps +(\d+) +(PASS|FAIL) +fingerprint +([0-9a-f]{16}))");
    std::vector<TextFigure> figs;
    for (auto it = std::sregex_iterator(out.begin(), out.end(), line); it != std::sregex_iterator();
         ++it) {
        const std::smatch& m = *it;
        figs.push_back({m[1], std::stoull(m[2]), std::stod(m[3]), std::stod(m[4]), std::stod(m[5]),
                        std::stoul(m[6]), m[7] == "PASS", m[8]});
    }
    return figs;
}

// A figure of a --json document against its text line and its own rates.
void check_figure(const JsonValue& f, const TextFigure& t, std::size_t reps) {
    CAPTURE(t.name);
    CHECK(f.at("name").text == t.name);
    CHECK(f.at("results").number == static_cast<double>(t.results));
    CHECK(f.at("fingerprint").text == t.fingerprint);
    CHECK(f.at("passed").is(JsonValue::Kind::boolean));
    CHECK(f.at("passed").boolean == t.passed);
    CHECK(f.at("reps").number == static_cast<double>(reps));
    // The text shows 5 significant digits of the same numbers.
    CHECK(relative_gap(f.at("median").number, t.median) < 1e-4);
    CHECK(relative_gap(f.at("min").number, t.min) < 1e-4);
    CHECK(relative_gap(f.at("max").number, t.max) < 1e-4);
    const auto& rates = f.at("rates").items;
    REQUIRE(rates.size() == reps);
    std::vector<double> r;
    r.reserve(rates.size());
    for (const JsonValue& v : rates) r.push_back(v.number);
    std::sort(r.begin(), r.end());
    CHECK(f.at("min").number == r.front());
    CHECK(f.at("max").number == r.back());
    CHECK(f.at("median").number ==
          (reps % 2 ? r[reps / 2] : 0.5 * (r[reps / 2 - 1] + r[reps / 2])));
}

}  // namespace

TEST_CASE("polardot-bench --json: the figures of the text lines, with the golden fingerprint", "[cli]") {
    TempDir t;
    const std::string json = (t / "bench.json");
    const Run r =
        run(t,
            "--vectors 300 --trace-vectors 40 --reps 3 --seed 4 --only golden --only bare "
            "--only check --only vcd --trace-dir '" +
                (t / "") + "' --json '" + json + "'",
            "", POLARDOT_BENCH_EXE);
    INFO(r.out << r.err);
    REQUIRE(r.status == 0);
    const std::vector<TextFigure> text = text_figures(r.out);
    REQUIRE(text.size() == 9);  // golden; bare and bare4, check, vcd: pipe and seq each
    const JsonValue doc = read_json(json);
    CHECK(doc.at("tool").text == "polardot-bench");
    CHECK(doc.at("version").text == POLARDOT_PROJECT_VERSION);
    CHECK(doc.at("vectors").number == 300);
    CHECK(doc.at("trace_vectors").number == 40);
    CHECK(doc.at("seed").number == 4);
    CHECK(doc.at("reps").number == 3);
    CHECK(doc.at("angle_w").number == 12);
    CHECK(doc.at("passed").boolean);
    const auto& figs = doc.at("figures").items;
    REQUIRE(figs.size() == text.size());
    for (std::size_t i = 0; i < figs.size(); ++i) check_figure(figs[i], text[i], 3);
    // The fingerprint is the golden model's result stream on the same
    // vectors, computed here: 16 hex digits of the very value.
    const Widths w{12, 12};
    const GoldenModel golden(w);
    Fingerprint fp;
    for (const AngleVector& v : sim::random_vectors(w, 300, 4)) fp.add(golden.dot(v));
    CHECK(figs[0].at("name").text == "golden");
    CHECK(figs[0].at("fingerprint").text == json_hex(fp.value()));
    CHECK(figs[1].at("fingerprint").text == json_hex(fp.value()));  // bare/pipe: the same stream
}

TEST_CASE("polardot-bench --json: an unwritable path fails before any figure is timed", "[cli]") {
    TempDir t;
    const Run r = run(t, "--vectors 10 --reps 1 --only golden --json /nonexistent-dir/b.json", "",
                      POLARDOT_BENCH_EXE);
    CHECK(r.status == 2);
    CHECK(r.err.find("cannot write /nonexistent-dir/b.json") != std::string::npos);
    CHECK(r.out.find("bench golden") == std::string::npos);
}

TEST_CASE("polardot-accuracy --json: every sweep, equal to the library's", "[cli]") {
    TempDir t;
    const std::string json = (t / "acc.json");
    const Run r = run(t,
                      "--formula all --angle-w 6 --cos-w 8 --exhaustive --random 2000 --seed 3 "
                      "--threads 2 --json '" +
                          json + "'",
                      "", POLARDOT_ACCURACY_EXE);
    INFO(r.out << r.err);
    REQUIRE(r.status == 0);
    const JsonValue doc = read_json(json);
    CHECK(doc.at("tool").text == "polardot-accuracy");
    CHECK(doc.at("angle_w").number == 6);
    CHECK(doc.at("cos_w").number == 8);
    const auto& sweeps = doc.at("sweeps").items;
    REQUIRE(sweeps.size() == 2 * kFormulas.size());
    const Widths w{6, 8};
    std::size_t i = 0;
    for (const Formula f : kFormulas) {
        const bool golden = f == Formula::paper;
        for (const char* mode : {"exhaustive", "random"}) {
            CAPTURE(formula_name(f), mode);
            const JsonValue& s = sweeps[i++];
            const bool exh = std::string(mode) == "exhaustive";
            const AccuracyResult want =
                exh ? (golden ? sweep_exhaustive(w, 2) : sweep_formula_exhaustive(f, w, 2))
                    : (golden ? sweep_random(w, 2000, 3) : sweep_formula_random(f, w, 2000, 3));
            CHECK(s.at("formula").text == formula_name(f));
            CHECK(s.at("mode").text == mode);
            CHECK(s.at("vectors").number == static_cast<double>(want.vectors));
            CHECK(s.at("worst").number == want.worst_lsb);
            CHECK(relative_gap(s.at("rms").number, want.rms_lsb()) < 1e-12);
            const JsonValue& at = s.at("at");
            CHECK(at.at("alpha_n").number == want.worst_at.alpha_n);
            CHECK(at.at("beta_n").number == want.worst_at.beta_n);
            CHECK(at.at("alpha_l").number == want.worst_at.alpha_l);
            CHECK(at.at("beta_l").number == want.worst_at.beta_l);
            CHECK(s.at("seconds").number >= 0.0);
        }
    }
    // The text lines are unchanged beside it: one per sweep.
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == static_cast<long>(sweeps.size()));
}

TEST_CASE("polardot-accuracy --list-formulas --json: the formulas' metadata from formulas.hpp", "[cli]") {
    TempDir t;
    const std::string json = (t / "formulas.json");
    const Run r = run(t, "--list-formulas --json '" + json + "'", "", POLARDOT_ACCURACY_EXE);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const JsonValue doc = read_json(json);
    const auto& list = doc.at("formulas").items;
    REQUIRE(list.size() == kFormulas.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
        const Formula f = kFormulas[i];
        const JsonValue& e = list[i];
        CAPTURE(formula_name(f));
        CHECK(e.at("name").text == formula_name(f));
        CHECK(e.at("equation").text == formula_equation(f));
        CHECK(e.at("text").text == formula_text(f));
        CHECK(e.at("lookups").number == formula_lookups(f));
        CHECK(e.at("multipliers").number == formula_multipliers(f));
        const FormulaOperations p = paper_operations(f);
        const JsonValue& ops = e.at("paper_operations");
        CHECK(ops.at("mult").number == p.multiplications);
        CHECK(ops.at("shift").number == p.shifts);
        CHECK(ops.at("incr").number == p.increments);
        CHECK(ops.at("add").number == p.additions);
        CHECK(ops.at("cos").number == p.cosines);
        // The models' arithmetic has the multipliers the paper counts, and
        // each formula reads as many cosines as it looks up.
        CHECK(p.multiplications == formula_multipliers(f));
        CHECK(p.cosines == formula_lookups(f));
        // The text listing names it too.
        CHECK(r.out.find(std::string(formula_text(f)) + "\n") != std::string::npos);
    }
    CHECK(run(t, "--list-formulas --json /nonexistent-dir/f.json", "", POLARDOT_ACCURACY_EXE)
              .status == 2);
}

TEST_CASE("polardot-sim, polardot-sim-sc --summary-json: the summary's figures", "[cli]") {
    TempDir t;
    for (const char* exe : {POLARDOT_SIM_EXE, POLARDOT_SIM_SC_EXE}) {
        CAPTURE(exe);
        const std::string json = (t / "summary.json");
        const Run r =
            run(t, "--design pipe --random 500 --seed 2 --summary-json '" + json + "'", "", exe);
        INFO(r.err);
        REQUIRE(r.status == 0);
        const JsonValue doc = read_json(json);
        const bool sc = std::string(exe) == POLARDOT_SIM_SC_EXE;
        CHECK(doc.at("tool").text == (sc ? "polardot-sim-sc" : "polardot-sim"));
        CHECK(doc.at("design").text == "pipe");
        CHECK(doc.at("vectors").number == 500);
        CHECK(doc.at("results").number == 500);
        CHECK(doc.at("mismatches").number == 0);
        CHECK(doc.at("cycle_mismatches").number == 0);
        CHECK(doc.at("passed").boolean);
        CHECK(doc.at("input_units").text == "code (generated vectors: --corners, --random)");
        const double rate = doc.at("results_per_second").number;
        CHECK(rate > 0);
        CHECK(relative_gap(rate, 500 / doc.at("seconds").number) < 1e-9);
        // The text summary shows the same run.
        char line[64];
        std::snprintf(line, sizeof line, "clocks per result   %.2f\n",
                      doc.at("clocks_per_result").number);
        CHECK(r.err.find(line) != std::string::npos);
        std::snprintf(line, sizeof line, "results per second  %.3g (", rate);
        CHECK(r.err.find(line) != std::string::npos);
        std::snprintf(line, sizeof line, "rms error           %.3f LSB\n",
                      doc.at("rms_lsb").number);
        CHECK(r.err.find(line) != std::string::npos);
    }
    const Run bad = run(t, "--random 5 --summary-json /nonexistent-dir/s.json");
    CHECK(bad.status == 2);
    CHECK(bad.err.find("cannot write /nonexistent-dir/s.json") != std::string::npos);
    CHECK(bad.err.find("PASS") == std::string::npos);
}

TEST_CASE("tb JsonReader: malformed documents are errors", "[cli]") {
    CHECK(JsonReader::parse(R"({"a": [1, -2.5e3, true, null, "x\"y"]})").at("a").items.size() == 5);
    for (const char* bad : {"", "{", R"({"a": 1,})", R"({"a" 1})", "[1 2]", "01", "1.", "nan",
                            R"({"a": 1, "a": 2})", "{} x", R"(["tab	inside"])"}) {
        CAPTURE(bad);
        CHECK_THROWS_AS(JsonReader::parse(bad), tb::JsonError);
    }
}
