// SPDX-License-Identifier: Apache-2.0
// polardot-verify and polardot-bench: the exhaustive sweep's space, shards,
// logs, restarts and merge; and that every bench loop gives the golden
// model's result stream.  The full 12-bit sweep is `make verify-exhaustive`;
// here the tool runs the 8/8 space (2^24 inputs) whole, split and resumed.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "tb_common.hpp"
#include "verify/exhaustive.hpp"

namespace {

using namespace polardot;
using namespace polardot::sim;
namespace fs = std::filesystem;

constexpr Widths kW8{8, 8};

using Run = tb::ToolRun;  // out: standard output and error together

Run run_program(const std::string& exe, const std::string& args) {
    const tb::TempDir scratch;
    return tb::run_tool(exe + " " + args, scratch, "", true);
}
Run verify(const std::string& args) {
    return run_program(POLARDOT_VERIFY_EXE, "--widths 8:8 --threads 2 " + args);
}

// A fresh directory for one test's logs.
std::string fresh_dir(const std::string& name) {
    const fs::path d =
        fs::temp_directory_path() / ("polardot-verify-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d.string();
}

std::string field(const std::string& text, const std::string& label) {
    const std::regex re(label + R"( +(\S+))");
    std::smatch m;
    return std::regex_search(text, m, re) ? m[1].str() : std::string();
}

std::size_t count_lines(const std::string& path) {
    std::ifstream in(path);
    std::size_t n = 0;
    for (std::string l; std::getline(in, l);) ++n;
    return n;
}

// The fingerprint of the whole 8/8 space, from one unsplit run.
const std::string& full_run_fingerprint() {
    static const std::string fp = [] {
        const std::string dir = fresh_dir("whole");
        const Run r = verify("--out " + dir);
        INFO(r.out);
        REQUIRE(r.status == 0);
        return field(r.out, "fingerprint");
    }();
    return fp;
}

}  // namespace

TEST_CASE("shard specs parse K/N and reject the rest", "[verify]") {
    CHECK(parse_shard("3/8").index == 3);
    CHECK(parse_shard("3/8").count == 8);
    CHECK(parse_shard("1/1").text() == "1/1");
    for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/3", "1/3x", " 1/3", ""}) {
        INFO(bad);
        CHECK_THROWS_AS(parse_shard(bad), std::invalid_argument);
    }
}

TEST_CASE("shards cover every unit exactly once", "[verify]") {
    for (unsigned n = 1; n <= 9; ++n) {
        std::uint32_t expect_first = 0;
        for (unsigned k = 1; k <= n; ++k) {
            const UnitRange r = shard_units({k, n}, 256);
            INFO("shard " << k << "/" << n);
            CHECK(r.first == expect_first);
            CHECK(r.last - r.first >= 256 / n);
            CHECK(r.last - r.first <= 256 / n + 1);
            expect_first = r.last;
        }
        CHECK(expect_first == 256);
    }
    CHECK_THROWS(shard_units({1, 300}, 256));
}

TEST_CASE("a unit is every (alpha_l, SUM3), with every beta_l code per alpha_l", "[verify]") {
    const std::uint32_t unit = 77;
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    std::map<std::uint32_t, std::set<std::uint32_t>> beta_l_by_alpha_l;
    for (std::uint64_t i = 0; i < vectors_per_unit(kW8); ++i) {
        const AngleVector v = exhaustive_vector(kW8, unit, i);
        REQUIRE(v.alpha_n == unit);
        REQUIRE(v.beta_n < 256);
        REQUIRE(v.beta_l < 256);
        seen.insert({v.alpha_l, (v.beta_n - v.beta_l) & 255U});
        beta_l_by_alpha_l[v.alpha_l].insert(v.beta_l);
    }
    CHECK(seen.size() == vectors_per_unit(kW8));  // every (alpha_l, d) once
    for (const auto& [alpha_l, betas] : beta_l_by_alpha_l) {
        INFO("alpha_l " << alpha_l);
        CHECK(betas.size() == 256);
    }
}

TEST_CASE("unit records round-trip, and a line cut short is not a record", "[verify]") {
    UnitRecord r;
    r.unit = 4095;
    r.vectors = 16777216;
    r.mismatches = 2;
    r.worst_lsb = 1.9955999999999998;
    r.worst_vector = {1, 2, 3, 4};
    r.fingerprint = 0xfedcba9876543210ULL;
    r.seconds = 1.25;
    r.first_mismatch = "1,2,3,4 got 5 want 6";
    const std::string line = format_record(r);
    UnitRecord back;
    REQUIRE(parse_record(line, back));
    CHECK(back.unit == r.unit);
    CHECK(back.vectors == r.vectors);
    CHECK(back.mismatches == r.mismatches);
    CHECK(back.worst_lsb == r.worst_lsb);
    CHECK(back.worst_vector == r.worst_vector);
    CHECK(back.fingerprint == r.fingerprint);
    CHECK(back.first_mismatch == r.first_mismatch);
    for (std::size_t cut : {line.size() - 1, line.size() / 2, std::size_t{5}}) {
        INFO(line.substr(0, cut));
        CHECK_FALSE(parse_record(line.substr(0, cut), back));
    }
}

TEST_CASE("the whole 8/8 space passes, with the SUM3 test and the 2 LSB bound", "[verify]") {
    const std::string dir = fresh_dir("pass");
    const Run r = verify("--out " + dir);
    INFO(r.out);
    REQUIRE(r.status == 0);
    CHECK(r.out.find("65536 (beta_n, beta_l) pairs, 0 SUM3 mismatches, 0 result mismatches") !=
          std::string::npos);
    CHECK(r.out.find("vectors            16777216 of 16777216") != std::string::npos);
    CHECK(r.out.find("worst error        2.0000 LSB") != std::string::npos);
    CHECK(r.out.find("PASS: every input checked, 0 mismatches") != std::string::npos);
    CHECK(count_lines(dir + "/shard-1-of-1.log") == 1 + 256);
    CHECK(tb::read_file(dir + "/summary.json").find("\"passed\": true") != std::string::npos);
    CHECK(field(r.out, "fingerprint") == full_run_fingerprint());
}

TEST_CASE("three shards run apart merge into the unsplit run's summary", "[verify]") {
    const std::string dir = fresh_dir("shards");
    for (int k = 3; k >= 1; --k) {
        const Run r = verify("--out " + dir + " --shard " + std::to_string(k) + "/3");
        INFO(r.out);
        REQUIRE(r.status == 0);
        if (k > 1) CHECK(r.out.find("INCOMPLETE") != std::string::npos);
    }
    const Run m = verify("--out " + dir + " --merge");
    INFO(m.out);
    CHECK(m.status == 0);
    CHECK(m.out.find("shards             3 of 3 complete") != std::string::npos);
    CHECK(field(m.out, "fingerprint") == full_run_fingerprint());
}

TEST_CASE("an interrupted shard resumes where its log ends, and only it is re-run", "[verify]") {
    const std::string dir = fresh_dir("resume");
    const Run first = verify("--out " + dir + " --shard 2/2 --max-units 10");
    INFO(first.out);
    REQUIRE(first.status == 3);
    const std::string log = dir + "/shard-2-of-2.log";
    REQUIRE(count_lines(log) == 1 + 10);
    {
        std::ofstream cut(log, std::ios::app);
        cut << "unit=200 vectors=65536 mism";  // a kill in the middle of a write
    }
    const Run listed = verify("--out " + dir + " --list-unfinished 2");
    CHECK(listed.status == 0);
    CHECK(listed.out == "1,2\n");

    const Run second = verify("--out " + dir + " --shard 2/2");
    INFO(second.out);
    REQUIRE(second.status == 0);
    CHECK(second.out.find("10 of 128 units on record, 118 to run") != std::string::npos);
    CHECK(count_lines(log) == 1 + 128);
    CHECK(verify("--out " + dir + " --list-unfinished 2").out == "1\n");

    // A complete shard does nothing when run again.
    const Run again = verify("--out " + dir + " --shard 2/2");
    CHECK(again.status == 0);
    CHECK(again.out.find("128 of 128 units on record, 0 to run") != std::string::npos);

    const Run m1 = verify("--out " + dir + " --merge");
    CHECK(m1.status == 3);
    CHECK(m1.out.find("unfinished: 1") != std::string::npos);
    REQUIRE(verify("--out " + dir + " --shard 1/2").status == 0);
    const Run m2 = verify("--out " + dir + " --merge");
    INFO(m2.out);
    CHECK(m2.status == 0);
    CHECK(field(m2.out, "fingerprint") == full_run_fingerprint());
}

TEST_CASE("a fault forced into the block is caught and names its unit and vector", "[verify]") {
    // --inject-fault flips a bit of the block's output register while it
    // holds one result; the expectation stays the golden model's.
    for (const char* design : {"pipe", "fig2"}) {
        INFO(design);
        const std::string dir = fresh_dir(std::string("fault-") + design);
        const std::string args = std::string("--design ") + design + " --out " + dir;
        const Run r = verify(args + " --no-sum3 --inject-fault 17");
        INFO(r.out);
        CHECK(r.status == 1);
        CHECK(r.out.find("MISMATCH in unit 17 (alpha_n = 17): 17,") != std::string::npos);
        CHECK(r.out.find("mismatches         1") != std::string::npos);
        CHECK(verify(args + " --merge").status == 1);
    }
}

TEST_CASE("the Fig. 2 block: the whole 8/8 space, SUM3 test and all, gives the pipe's results",
          "[verify]") {
    const std::string dir = fresh_dir("fig2");
    const Run r = verify("--design fig2 --out " + dir);
    INFO(r.out);
    CHECK(r.status == 0);
    CHECK(r.out.find("the Fig. 2 block (polardot_fig2)") != std::string::npos);
    CHECK(r.out.find("65536 (beta_n, beta_l) pairs, 0 SUM3 mismatches, 0 result mismatches") !=
          std::string::npos);
    CHECK(r.out.find("first 1/16 of each unit (4096 vectors)") != std::string::npos);
    CHECK(r.out.find("PASS: every input checked") != std::string::npos);
    CHECK(field(r.out, "fingerprint") == full_run_fingerprint());
    // The logs name the design: a pipe run refuses them.
    const Run other = verify("--design pipe --out " + dir);
    CHECK(other.status == 2);
    CHECK(other.out.find("is from another run") != std::string::npos);
}

TEST_CASE("results under back-pressure on every vector are the same results", "[verify]") {
    const std::string dir = fresh_dir("pressure");
    const Run r = verify("--out " + dir + " --pressure-share 1");
    INFO(r.out);
    CHECK(r.status == 0);
    CHECK(r.out.find("first 1/1 of each unit (65536 vectors)") != std::string::npos);
    CHECK(field(r.out, "fingerprint") == full_run_fingerprint());
}

TEST_CASE("a clean sweep without the SUM3 test on record is not a proof", "[verify]") {
    const std::string dir = fresh_dir("nosum3");
    const Run r = verify("--out " + dir + " --no-sum3");
    INFO(r.out);
    CHECK(r.status == 0);  // the shard itself is complete and clean
    CHECK(r.out.find("SUM3 test          not run yet") != std::string::npos);
    const Run m = verify("--out " + dir + " --merge");
    CHECK(m.status == 3);
    CHECK(m.out.find("INCOMPLETE") != std::string::npos);
}

TEST_CASE("logs of another split or other widths are refused", "[verify]") {
    const std::string dir = fresh_dir("mixed");
    REQUIRE(verify("--out " + dir + " --shard 1/4 --max-units 1 --no-sum3").status == 3);
    const Run mixed = verify("--out " + dir + " --shard 1/3 --max-units 1 --no-sum3");
    CHECK(mixed.status == 2);
    CHECK(mixed.out.find("split into 4 shards, not 3") != std::string::npos);
    CHECK_FALSE(fs::exists(dir + "/shard-1-of-3.log"));  // refused before any work
    {
        std::ofstream stray(dir + "/shard-2-of-3.log");  // as if written by hand
    }
    const Run merged = verify("--out " + dir + " --merge");
    CHECK(merged.status == 2);
    CHECK(merged.out.find("two splits") != std::string::npos);

    const std::string other = fresh_dir("widths");
    {
        std::ofstream f(other + "/shard-1-of-1.log");
        f << shard_header(Space{"pipe", "", Widths{12, 12}, 16}, {1, 1}) << "\n";
    }
    const Run w = verify("--out " + other);
    CHECK(w.status == 2);
    CHECK(w.out.find("is from another run") != std::string::npos);
}

TEST_CASE("logs of other RTL are refused: the header names the block's source files' hash",
          "[verify]") {
    const std::string dir = fresh_dir("rtl");
    REQUIRE(verify("--out " + dir + " --max-units 1 --no-sum3").status == 3);
    const std::string log = dir + "/shard-1-of-1.log";
    std::string header;
    std::string record;
    {
        std::ifstream in(log);
        std::getline(in, header);
        std::getline(in, record);
    }
    std::smatch m;
    REQUIRE(std::regex_search(header, m, std::regex(" rtl=([0-9a-f]{16}) ")));
    const std::string id = m[1];
    // The same run on RTL whose hash differs in one digit.
    std::string forged = header;
    forged.replace(m.position(1), 1, id[0] == '0' ? "1" : "0");
    {
        std::ofstream out(log, std::ios::trunc);
        out << forged << "\n" << record << "\n";
    }
    const Run r = verify("--out " + dir + " --max-units 1 --no-sum3");
    INFO(r.out);
    CHECK(r.status == 2);
    CHECK(r.out.find("is from another run") != std::string::npos);
    CHECK(r.out.find("rtl=" + id) != std::string::npos);  // the message names both
    // The summary names the RTL too.
    const Run fig2 = verify("--design fig2 --out " + fresh_dir("rtl-fig2") + " --max-units 1");
    CHECK(fig2.out.find("RTL                ") != std::string::npos);
    const std::string fig2_id = field(fig2.out, "RTL");
    CHECK(std::regex_match(fig2_id, std::regex("[0-9a-f]{16}")));
    CHECK(fig2_id != id);  // another block, other files
}

TEST_CASE("bad options get a message and exit status 2", "[verify]") {
    const std::string dir = fresh_dir("options");
    for (const char* bad :
         {"--shard 0/3", "--shard 4/3", "--shard x", "--widths 9:9", "--threads 0"}) {
        const Run r = verify("--out " + dir + " " + bad);
        INFO(bad << "\n" << r.out);
        CHECK(r.status == 2);
        CHECK_FALSE(r.out.empty());
    }
}

TEST_CASE("12/12: the SUM3 test on all 2^24 pairs and two units pass", "[verify]") {
    const std::string dir = fresh_dir("a12");
    for (const char* design : {"pipe", "fig2"}) {
        INFO(design);
        const Run r = run_program(POLARDOT_VERIFY_EXE, std::string("--design ") + design +
                                                           " --threads 2 --max-units 2 --out " +
                                                           dir + "-" + design);
        INFO(r.out);
        CHECK(r.status == 3);  // stopped early, as asked
        CHECK(r.out.find(
                  "16777216 (beta_n, beta_l) pairs, 0 SUM3 mismatches, 0 result mismatches") !=
              std::string::npos);
        CHECK(r.out.find("units              2 of 4096") != std::string::npos);
        CHECK(r.out.find("mismatches         0") != std::string::npos);
    }
}

TEST_CASE("every bench loop gives the golden model's result stream", "[verify]") {
    const std::string dir = fresh_dir("bench");
    const Run r = run_program(POLARDOT_BENCH_EXE,
                              "--vectors 20000 --trace-vectors 20000 --reps 2 --trace-dir " + dir);
    INFO(r.out);
    REQUIRE(r.status == 0);
    const std::regex line(R"(bench (\S+) +results +(\d+) .* (PASS|FAIL) +fingerprint ([0-9a-f]+))");
    std::set<std::string> names;
    std::set<std::string> prints;
    std::string golden;
    for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), line);
         it != std::sregex_iterator(); ++it) {
        const std::string name = (*it)[1].str();
        names.insert(name);
        CHECK((*it)[3].str() == "PASS");
        if (name == "golden") golden = (*it)[4].str();
        // A thread figure's print is one thread's stream, and it passes only
        // if every thread's stream equals it.
        prints.insert((*it)[4].str());
    }
    for (const char* want :
         {"golden", "bare/pipe", "bare/seq", "bare4/pipe", "sweep/pipe", "check/pipe", "check/seq",
          "vcd/pipe", "fst/seq", "threads1/bare/pipe", "threads2/sweep/pipe"}) {
        INFO(want);
        CHECK(names.count(want) == 1);
    }
    CHECK(prints.size() == 1);
    CHECK(*prints.begin() == golden);
    CHECK(fs::file_size(dir + "/bench-pipe.vcd") > 0);
    CHECK(fs::file_size(dir + "/bench-seq.fst") > 0);
}
