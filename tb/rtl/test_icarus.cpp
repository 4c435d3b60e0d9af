// SPDX-License-Identifier: Apache-2.0
// Icarus Verilog as a second simulator: the Verilog testbench
// tb/rtl/icarus/tb_polardot.v drives each design (same RTL files, untouched)
// with gaps and back-pressure; every result must equal the golden model,
// no output may be X or Z after reset, and during reset the blocks take
// nothing and offer nothing.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "check/scoreboard.hpp"
#include "polardot/formulas.hpp"
#include "polardot/golden.hpp"
#include "polardot/manifest.hpp"
#include "tb_common.hpp"
#include "vectors/stimulus.hpp"

using namespace polardot;

namespace {

struct IcarusRun {
    std::string log;
    std::vector<std::int32_t> results;
};

// Compile the testbench for one design and run it on the vectors.
// extra: more vvp plusargs (e.g. "+reset_clocks=5 +poison=...").
IcarusRun run_icarus(int design, const std::vector<AngleVector>& vectors, std::uint64_t seed,
                     int stall_in, int stall_out, const std::string& extra = "") {
    char tmpl[] = "/tmp/polardot-icarus-XXXXXX";
    const std::string dir = ::mkdtemp(tmpl);
    const std::string rtl = POLARDOT_RTL_DIR;
    {
        std::ofstream hex(dir + "/vectors.hex");
        char word[32];
        for (const auto& v : vectors) {
            const unsigned long long w = (static_cast<unsigned long long>(v.alpha_n) << 36) |
                                         (static_cast<unsigned long long>(v.beta_n) << 24) |
                                         (static_cast<unsigned long long>(v.alpha_l) << 12) |
                                         v.beta_l;
            std::snprintf(word, sizeof word, "%012llx\n", w);
            hex << word;
        }
    }
    const std::string compile = std::string(POLARDOT_IVERILOG) + " -g2005 -s tb_polardot -o '" +
                                dir + "/tb.vvp' -Ptb_polardot.DESIGN=" + std::to_string(design) +
                                " '-Ptb_polardot.PROM_FILE=\"" + rtl +
                                "/prom/polardot_cos_a12_c12.hex\"' " + manifest::kAllFiles + " " +
                                POLARDOT_ICARUS_TB + " > '" + dir + "/compile.log' 2>&1";
    IcarusRun r;
    if (tb::run_shell(compile) != 0) {
        r.log = "iverilog failed:\n" + tb::read_file(dir + "/compile.log");
        tb::run_shell("rm -rf '" + dir + "'");
        return r;
    }
    const std::string simulate =
        std::string(POLARDOT_VVP) + " -n '" + dir + "/tb.vvp' +vectors=" + dir +
        "/vectors.hex +results=" + dir + "/results.txt +n=" + std::to_string(vectors.size()) +
        " +seed=" + std::to_string(seed) + " +stall_in=" + std::to_string(stall_in) +
        " +stall_out=" + std::to_string(stall_out) + " " + extra + " > '" + dir + "/run.log' 2>&1";
    tb::run_shell(simulate);
    r.log = tb::read_file(dir + "/run.log");
    std::ifstream res(dir + "/results.txt");
    std::string line;
    while (std::getline(res, line)) r.results.push_back(std::stoi(line));
    tb::run_shell("rm -rf '" + dir + "'");
    return r;
}

}  // namespace

namespace {
// design: DESIGN of tb_polardot.v; expected: the block's bit-exact model;
// clocks_per_result: the block's best sustained rate.
template <class Model>
void check_design(int design, const Model& golden, std::uint64_t random_vectors,
                  double clocks_per_result) {
    const Widths w{12, 12};
    const std::uint64_t seed = tb::test_seed(2024);
    auto vectors = sim::corner_vectors(w);
    for (const auto& v : sim::random_vectors(w, random_vectors, seed)) vectors.push_back(v);
    {
        CAPTURE(design, seed);
        const IcarusRun r = run_icarus(design, vectors, seed, 20, 35);
        INFO(r.log);
        const std::regex summary(
            R"(tb_polardot: design \d+, (\d+) vectors, (\d+) results, (\d+) clocks, (\d+) x/z, (\d+) hold errors, (\d+) of (\d+) reset clocks ready or valid)");
        std::smatch m;
        REQUIRE(std::regex_search(r.log, m, summary));
        CHECK(std::stoul(m[1]) == vectors.size());
        CHECK(std::stoul(m[2]) == vectors.size());
        CHECK(std::stoul(m[4]) == 0);  // no X or Z on any output after reset
        CHECK(std::stoul(m[5]) == 0);  // a stalled output held still
        CHECK(std::stoul(m[6]) == 0);  // in_ready and out_valid low in reset
        CHECK(std::stoul(m[7]) == 2);  // the reset lasted the default two edges
        REQUIRE(r.results.size() == vectors.size());
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < vectors.size(); ++i) {
            if (r.results[i] != golden.dot(vectors[i]) && mismatches++ < 5) {
                UNSCOPED_INFO("vector #" << i << " " << sim::format_vector(vectors[i])
                                         << ": icarus " << r.results[i] << ", golden "
                                         << golden.dot(vectors[i]));
            }
        }
        CHECK(mismatches == 0);
        const double clocks = std::stod(m[3]);
        // seq: one clock per lookup at best, pipe: 1; stalls only add.
        CHECK(clocks >= clocks_per_result * static_cast<double>(vectors.size()));
    }
}
}  // namespace

TEST_CASE("Icarus: seq (Fig. 2) agrees with the golden model under stalls, no X or Z", "[icarus]") {
    check_design(0, GoldenModel(Widths{12, 12}), 100000, 3.0);
}

TEST_CASE("Icarus: pipe agrees with the golden model under stalls, no X or Z", "[icarus]") {
    check_design(1, GoldenModel(Widths{12, 12}), 100000, 1.0);
}

TEST_CASE("Icarus: the cost study's polar blocks agree with their models under stalls",
          "[icarus]") {
    const Widths w{12, 12};
    struct Study {
        int design;
        Formula formula;
        double clocks_per_result;
    };
    for (const Study s :
         {Study{2, Formula::kim, 1}, Study{3, Formula::kim, 5}, Study{4, Formula::ikedo, 1},
          Study{5, Formula::ikedo, 4}, Study{6, Formula::product_to_sum, 1},
          Study{7, Formula::product_to_sum, 3}, Study{8, Formula::paper, 1},
          Study{9, Formula::paper, 3}, Study{10, Formula::paper, 1}}) {
        SECTION("design " + std::to_string(s.design) + " (" + formula_name(s.formula) + ")") {
            check_design(s.design, FormulaModel(s.formula, w), 20000, s.clocks_per_result);
        }
    }
}

TEST_CASE(
    "Icarus: every block takes nothing and offers nothing in reset, and a vector offered then "
    "never comes out",
    "[icarus]") {
    // rst_n low for 5 edges with in_valid high on a vector whose result differs
    // from every real one's first result; the source drops it when reset ends.
    const Widths w{12, 12};
    const std::uint64_t seed = tb::test_seed(77);
    const std::vector<AngleVector> vectors = sim::random_vectors(w, 200, seed);
    struct Block {
        int design;
        Formula formula;
    };
    for (const Block b :
         {Block{0, Formula::paper}, Block{1, Formula::paper}, Block{2, Formula::kim},
          Block{3, Formula::kim}, Block{4, Formula::ikedo}, Block{5, Formula::ikedo},
          Block{6, Formula::product_to_sum}, Block{7, Formula::product_to_sum},
          Block{8, Formula::paper}, Block{9, Formula::paper}, Block{10, Formula::paper}}) {
        SECTION("design " + std::to_string(b.design)) {
            const FormulaModel model(b.formula, w);
            const AngleVector poison{1024, 0, 0, 0};  // 90 deg elevation: N.L = 0
            REQUIRE(model.dot(poison) != model.dot(vectors.front()));
            char hex[32];
            std::snprintf(hex, sizeof hex, "%03x%03x%03x%03x", poison.alpha_n, poison.beta_n,
                          poison.alpha_l, poison.beta_l);
            const IcarusRun r = run_icarus(b.design, vectors, seed, 10, 20,
                                           std::string("+reset_clocks=5 +poison=") + hex);
            INFO(r.log);
            const std::regex summary(
                R"(tb_polardot: design \d+, (\d+) vectors, (\d+) results, \d+ clocks, (\d+) x/z, \d+ hold errors, (\d+) of (\d+) reset clocks ready or valid)");
            std::smatch m;
            REQUIRE(std::regex_search(r.log, m, summary));
            CHECK(std::stoul(m[4]) == 0);  // in_ready and out_valid 0 on every reset clock
            CHECK(std::stoul(m[5]) == 5);
            CHECK(std::stoul(m[3]) == 0);
            // Exactly the real vectors' results, in order: the poison never appears.
            REQUIRE(r.results.size() == vectors.size());
            std::size_t mismatches = 0;
            for (std::size_t i = 0; i < vectors.size(); ++i) {
                if (r.results[i] != model.dot(vectors[i])) ++mismatches;
            }
            CHECK(mismatches == 0);
        }
    }
}
