// polardot-sim and polardot-prom as a user runs them: exit status, messages,
// CSV output, and no output file left behind on an error.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "polardot/golden.hpp"
#include "polardot/sim/scoreboard.hpp"
#include "polardot/sim/stimulus.hpp"
#include "polardot/sim/vector_io.hpp"
#include "tb_common.hpp"

using namespace polardot;
using polardot::tb::read_file;

namespace {

struct Run {
    int status;
    std::string out;
    std::string err;
};

bool exists(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0;
}

class TempDir {
public:
    TempDir() {
        char tmpl[] = "/tmp/polardot-cli-XXXXXX";
        dir_ = ::mkdtemp(tmpl);
    }
    ~TempDir() { std::system(("rm -rf '" + dir_ + "'").c_str()); }
    std::string path(const std::string& name) const { return dir_ + "/" + name; }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path(name), std::ios::binary) << text;
        return path(name);
    }
    // Files in the directory other than the given ones (temporary leftovers).
    std::string listing() const {
        std::string cmd = "ls -A '" + dir_ + "'";
        std::string s;
        if (FILE* p = ::popen(cmd.c_str(), "r")) {
            char buf[256];
            while (std::fgets(buf, sizeof buf, p)) s += buf;
            ::pclose(p);
        }
        return s;
    }

private:
    std::string dir_;
};

Run run(const TempDir& t, const std::string& args, const std::string& stdin_text = "",
        const char* exe = POLARDOT_SIM_EXE) {
    const std::string in = t.write(".stdin", stdin_text);
    const std::string out = t.path(".stdout");
    const std::string err = t.path(".stderr");
    const std::string cmd =
        std::string("'") + exe + "' " + args + " <'" + in + "' >'" + out + "' 2>'" + err + "'";
    Run r{tb::run_shell(cmd), read_file(out), read_file(err)};
    std::remove(in.c_str());
    std::remove(out.c_str());
    std::remove(err.c_str());
    return r;
}

}  // namespace

TEST_CASE("polardot-sim: --help names every option") {
    TempDir t;
    const Run r = run(t, "--help");
    CHECK(r.status == 0);
    for (const char* opt :
         {"--input", "--units", "--random", "--seed", "--output", "--vcd", "--stall-in",
          "--stall-out", "--corners", "--trace-from", "--trace-to", "--fst", "--burst"}) {
        CAPTURE(opt);
        CHECK(r.out.find(opt) != std::string::npos);
    }
}

TEST_CASE("polardot-sim: CSV in, CSV out, bit-exact with SPEC section 2") {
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

TEST_CASE("polardot-sim: stdin, degrees, stalls and a summary with every figure") {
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

TEST_CASE("polardot-sim: --random, --corners and --vcd") {
    TempDir t;
    const std::string vcd = t.path("run.vcd");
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

TEST_CASE("polardot-sim: bad input names line and field, exits 2, runs nothing, writes nothing") {
    TempDir t;
    const std::string out = t.path("out.csv");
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
    CHECK(t.listing() == "in.csv\n");  // no temporary file left either
}

TEST_CASE("polardot-sim: unreadable inputs and outputs, bad options") {
    TempDir t;
    const std::string good = t.write("good.csv", "1,2,3,4\n");
    Run r = run(t, "'" + t.path("missing.csv") + "'");
    CHECK(r.status == 2);
    CHECK(r.err.find("missing.csv: cannot open for reading") != std::string::npos);
    r = run(t, "'" + t.path("") + "'");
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

TEST_CASE("polardot-prom: writes the committed table and checks it") {
    TempDir t;
    const std::string hex = t.path("cos.hex");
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

TEST_CASE("polardot-sim-sc: the SystemC bench gives the same CSV as the C++ bench") {
    TempDir t;
    const std::string cpp = t.path("cpp.csv");
    const std::string sc = t.path("sc.csv");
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

TEST_CASE("polardot-sim-sc: bad input is refused before elaboration") {
    TempDir t;
    const std::string input = t.write("in.csv", "1,2,3\n");
    const Run r = run(t, "'" + input + "'", "", POLARDOT_SIM_SC_EXE);
    CHECK(r.status == 2);
    CHECK(r.err.find("in.csv:1: expected 4 fields") != std::string::npos);
}

TEST_CASE("polardot-sim: --design seq and --design pipe write the same CSV") {
    TempDir t;
    const std::string input =
        t.write("in.csv", "# degrees\n90,0,45,0\n10,20,30,40\n-5,370,0.5,-0.5\n");
    const std::string a = t.path("seq.csv");
    const std::string b = t.path("pipe.csv");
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
