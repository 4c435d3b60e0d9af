// SPDX-License-Identifier: Apache-2.0
// The hostile-input catalogue of docs/reliability.md: every row is run here,
// its exit status and message checked, and the directory it ran in checked
// for leftovers (no output file, no temporary file).  The table below is the
// source; the test fails when docs/reliability.md does not show a row
// exactly as rendered (POLARDOT_PRINT_TABLE=1 prints the rows to paste).
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tb_common.hpp"

namespace {

enum class Tool { sim, sim_sc, prom };

struct Case {
    const char* what;  // the hostile input, in words
    Tool tool;
    std::map<std::string, std::string> files;  // written into the run directory first
    std::string args;                          // run in that directory
    std::string stdin_text;
    int status;           // expected exit status
    std::string message;  // expected in standard error, exactly
};

std::string ten_megabyte_line() {
    return std::string(std::size_t{10} * 1024 * 1024, '7') + ",0,0,0\n";
}

const std::string kGood = "1,2,3,4\n5,6,7,8\n";
// How every message about a bad code ends (sim/vectors/vector_io.cpp).
const std::string kCodeHint =
    " (read as an angle code; for degrees or radians give --units deg or --units rad)";

std::vector<Case> cases() {
    const std::string bad_table = "// not the table\nfff\n";
    return {
        {"empty file",
         Tool::sim,
         {{"in.csv", ""}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv: no vectors to simulate"},
        {"header line only",
         Tool::sim,
         {{"in.csv", "alpha_n,beta_n,alpha_l,beta_l\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv: no vectors to simulate"},
        {"comments and blank lines only",
         Tool::sim,
         {{"in.csv", "# nothing\n\n   \n# here\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv: no vectors to simulate"},
        {"three fields",
         Tool::sim,
         {{"in.csv", "1,2,3,4\n1,2,3\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:2: expected 4 fields (alpha_n,beta_n,alpha_l,beta_l), found 3"},
        {"trailing comma",
         Tool::sim,
         {{"in.csv", "1,2,3,4,\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: expected 4 fields (alpha_n,beta_n,alpha_l,beta_l), found 5"},
        {"empty field",
         Tool::sim,
         {{"in.csv", "1,,3,4\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 2 (beta_n): empty field"},
        {"text",
         Tool::sim,
         {{"in.csv", "1,2,abc,4\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 3 (alpha_l): 'abc' is not a decimal integer code" +
             kCodeHint},
        {"hex where decimal is expected",
         Tool::sim,
         {{"in.csv", "0x10,2,3,4\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 1 (alpha_n): '0x10' is not a decimal integer code" +
             kCodeHint},
        {"a real number as a code",
         Tool::sim,
         {{"in.csv", "1,2.5,3,4\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 2 (beta_n): '2.5' is not a decimal integer code" +
             kCodeHint},
        {"two numbers in one field",
         Tool::sim,
         {{"in.csv", "1 2,3,4,5\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 1 (alpha_n): '1 2' is not a decimal integer code" +
             kCodeHint},
        {"NaN in degrees",
         Tool::sim,
         {{"in.csv", "nan,0,0,0\n"}},
         "--units deg in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 1 (alpha_n): 'nan' is not a decimal number"},
        {"infinity in radians",
         Tool::sim,
         {{"in.csv", "0,-inf,0,0\n"}},
         "--units rad in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 2 (beta_n): '-inf' is not a decimal number"},
        {"1e400 degrees",
         Tool::sim,
         {{"in.csv", "0,0,1e400,0\n"}},
         "--units deg in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 3 (alpha_l): '1e400' is out of the range of a double"},
        {"1e300 degrees (finite, too large for a code)",
         Tool::sim,
         {{"in.csv", "0,0,0,1e300\n"}},
         "--units deg in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 4 (beta_l): '1e300' is too large to convert to an angle "
         "code"},
        {"negative code",
         Tool::sim,
         {{"in.csv", "1,2,3,-1\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 4 (beta_l): '-1' is negative; codes are in [0, 4095]" +
             kCodeHint},
        {"code too large",
         Tool::sim,
         {{"in.csv", "4096,2,3,4\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 1 (alpha_n): code '4096' is out of range [0, 4095]" +
             kCodeHint},
        {"a 30-digit code",
         Tool::sim,
         {{"in.csv", "123456789012345678901234567890,0,0,0\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 1 (alpha_n): code '123456789012345678901234567890' is out "
         "of range [0, 4095]" +
             kCodeHint},
        {"a 10 MB line",
         Tool::sim,
         {{"in.csv", ten_megabyte_line()}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 1 (alpha_n): code "
         "'7777777777777777777777777777777777777777...' "
         "(10485760 characters) is out of range [0, 4095]" +
             kCodeHint},
        {"a NUL byte in a field",
         Tool::sim,
         {{"in.csv", std::string("1,2\0,3,4\n", 9)}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: field 2 (beta_n): '2\\x00' is not a decimal integer code" +
             kCodeHint},
        {"CRLF line ends (accepted)",
         Tool::sim,
         {{"in.csv", "1,2,3,4\r\n5,6,7,8\r\n"}},
         "in.csv -o out.csv",
         "",
         0,
         "PASS: 2 results, 0 mismatches"},
        {"UTF-8 byte-order mark, CRLF and a header (accepted)",
         Tool::sim,
         {{"in.csv",
           "\xEF\xBB\xBF"
           "alpha_n,beta_n,alpha_l,beta_l\r\n1,2,3,4\r\n"}},
         "in.csv -o out.csv",
         "",
         0,
         "PASS: 1 results, 0 mismatches"},
        {"bad line on standard input",
         Tool::sim,
         {},
         "- -o out.csv",
         "1,2,3,4\n9,9\n",
         2,
         "polardot-sim: <stdin>:2: expected 4 fields (alpha_n,beta_n,alpha_l,beta_l), found 2"},
        {"missing file",
         Tool::sim,
         {},
         "missing.csv -o out.csv",
         "",
         2,
         "polardot-sim: missing.csv: cannot open for reading"},
        {"a directory as input",
         Tool::sim,
         {{"dir/keep", ""}},
         "dir -o out.csv",
         "",
         2,
         "polardot-sim: dir: cannot read (is it a directory?)"},
        {"output in a missing directory",
         Tool::sim,
         {{"in.csv", kGood}},
         "in.csv -o no/such/dir/out.csv",
         "",
         2,
         "polardot-sim: cannot write no/such/dir/out.csv: No such file or directory"},
        {"output is a directory",
         Tool::sim,
         {{"in.csv", kGood}, {"dir/keep", ""}},
         "in.csv -o dir",
         "",
         2,
         "polardot-sim: cannot write dir: it is a directory"},
        {"VCD in a missing directory",
         Tool::sim,
         {{"in.csv", kGood}},
         "in.csv --vcd no/such/dir/w.vcd",
         "",
         2,
         "polardot-sim: cannot write no/such/dir/w.vcd"},
        {"--vcd and --fst together",
         Tool::sim,
         {{"in.csv", kGood}},
         "in.csv --vcd a.vcd --fst b.fst",
         "",
         2,
         "--vcd excludes --fst"},
        {"--trace-from without a trace",
         Tool::sim,
         {{"in.csv", kGood}},
         "in.csv --trace-from 5",
         "",
         2,
         "polardot-sim: --trace-from and --trace-to need --vcd FILE or --fst FILE"},
        {"--trace-to before --trace-from",
         Tool::sim,
         {{"in.csv", kGood}},
         "in.csv --vcd w.vcd --trace-from 9 --trace-to 3",
         "",
         2,
         "polardot-sim: --trace-to must be after --trace-from"},
        {"mistyped option",
         Tool::sim,
         {{"in.csv", kGood}},
         "--unit deg --input in.csv",
         "",
         2,
         "polardot-sim: unknown option --unit; did you mean --units?"},
        {"unknown unit",
         Tool::sim,
         {{"in.csv", kGood}},
         "in.csv --units furlongs",
         "",
         2,
         "--units: furlongs not in {code,deg,rad}"},
        {"unknown design",
         Tool::sim,
         {{"in.csv", kGood}},
         "in.csv --design fast",
         "",
         2,
         "--design: fast not in {seq,pipe}"},
        {"stall probability 1.5",
         Tool::sim,
         {},
         "--random 10 --stall-in 1.5",
         "",
         2,
         "--stall-in: must be in [0, 1)"},
        {"negative vector count",
         Tool::sim,
         {},
         "--random -5",
         "",
         2,
         "--random: Value -5 not in range 1 to 1099511627776"},
        {"text as a seed",
         Tool::sim,
         {},
         "--random 5 --seed abc",
         "",
         2,
         "Could not convert: --seed = abc"},
        {"nothing to simulate",
         Tool::sim,
         {},
         "-o out.csv",
         "",
         2,
         "polardot-sim: nothing to simulate: give an input file (or -), --corners or --random N"},
        {"bad input to the SystemC bench",
         Tool::sim_sc,
         {{"in.csv", "1,2,3\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim-sc: in.csv:1: expected 4 fields (alpha_n,beta_n,alpha_l,beta_l), found 3"},
        {"PROM: ANGLE_W too small",
         Tool::prom,
         {},
         "--angle-w 2 -o out.hex",
         "",
         2,
         "--angle-w: Value 2 not in range 3 to 24"},
        {"PROM: COS_W too large",
         Tool::prom,
         {},
         "--cos-w 40 -o out.hex",
         "",
         2,
         "--cos-w: Value 40 not in range 2 to 28"},
        {"PROM: no output named",
         Tool::prom,
         {},
         "",
         "",
         2,
         "polardot-prom: give --output FILE (or -) or --check FILE"},
        {"PROM: --output and --check together",
         Tool::prom,
         {},
         "-o a.hex --check b.hex",
         "",
         2,
         "--output excludes --check"},
        {"PROM: output in a missing directory",
         Tool::prom,
         {},
         "-o no/such/dir/out.hex",
         "",
         2,
         "polardot-prom: cannot write no/such/dir/out.hex: No such file or directory"},
        {"PROM: output is a directory",
         Tool::prom,
         {{"dir/keep", ""}},
         "-o dir",
         "",
         2,
         "polardot-prom: cannot write dir: it is a directory"},
        {"PROM: --check a missing file",
         Tool::prom,
         {},
         "--check nothere.hex",
         "",
         2,
         "polardot-prom: cannot read nothere.hex"},
        {"PROM: --check a wrong table",
         Tool::prom,
         {{"t.hex", bad_table}},
         "--check t.hex",
         "",
         1,
         "polardot-prom: t.hex differs from a fresh table for ANGLE_W=12 COS_W=12; run 'make prom' "
         "to regenerate it"},
        {"units header disagreeing with --units",
         Tool::sim,
         {{"in.csv", "alpha_n_deg,beta_n_deg,alpha_l_deg,beta_l_deg\n90,0,45,0\n"}},
         "--units code in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: the header declares units deg (alpha_n_deg,...) but --units code "
         "was given; drop --units or make them agree"},
        {"units header mixing units",
         Tool::sim,
         {{"in.csv", "alpha_n_deg,beta_n_rad,alpha_l_deg,beta_l_deg\n0,0,0,0\n"}},
         "in.csv -o out.csv",
         "",
         2,
         "polardot-sim: in.csv:1: the header mixes units: alpha_n_deg and beta_n_rad"},
        {"degrees read as codes (accepted, with a warning)",
         Tool::sim,
         {{"in.csv",
           "0,0,45,90\n30,0,45,90\n60,0,45,90\n90,0,45,90\n120,0,45,90\n150,0,45,"
           "90\n180,0,45,90\n210,0,45,90\n"}},
         "in.csv -o out.csv",
         "",
         0,
         "polardot-sim: warning: in.csv: all 8 vectors lie in 0..360; if these are degrees, run "
         "with --units deg (or name the columns alpha_n_deg,beta_n_deg,alpha_l_deg,beta_l_deg)"},
        {"--prom-dir without the table",
         Tool::sim,
         {{"p/keep", ""}},
         "--random 5 --prom-dir p",
         "",
         2,
         "polardot-sim: --prom-dir p has no PROM table polardot_cos_a12_c12.hex (for ANGLE_W=12 "
         "COS_W=12); run 'make prom' to regenerate rtl/prom/*.hex and rebuild (the build copies "
         "them to build/prom/)"},
        {"a truncated PROM table",
         Tool::sim,
         {{"p/polardot_cos_a12_c12.hex", "// two words\nfff\nfff\n"}},
         "--random 5 --prom-dir p",
         "",
         2,
         "polardot-sim: PROM table p/polardot_cos_a12_c12.hex: has 2 words, a table for ANGLE_W=12 "
         "COS_W=12 has 1024 (truncated?); run 'make prom' to regenerate rtl/prom/*.hex and rebuild "
         "(the build copies them to build/prom/)"},
    };
}

const char* exe(Tool t) {
    switch (t) {
        case Tool::sim:
            return POLARDOT_SIM_EXE;
        case Tool::sim_sc:
            return POLARDOT_SIM_SC_EXE;
        case Tool::prom:
            return POLARDOT_PROM_EXE;
    }
    return "";
}
const char* tool_name(Tool t) {
    switch (t) {
        case Tool::sim:
            return "polardot-sim";
        case Tool::sim_sc:
            return "polardot-sim-sc";
        case Tool::prom:
            return "polardot-prom";
    }
    return "";
}

using polardot::tb::listing;

// The markdown row of a case, as docs/reliability.md shows it.
std::string row(std::size_t n, const Case& c) {
    std::string cmd = std::string(tool_name(c.tool)) + (c.args.empty() ? "" : " " + c.args);
    if (!c.stdin_text.empty()) cmd += " < stdin";
    std::string msg = c.message;
    for (std::size_t i = 0; (i = msg.find('|', i)) != std::string::npos; i += 2)
        msg.replace(i, 1, "\\|");
    return "| " + std::to_string(n) + " | " + c.what + " | `" + cmd + "` | " +
           std::to_string(c.status) + " | `" + msg + "` |";
}

}  // namespace

TEST_CASE("hostile inputs: exit status, exact message, nothing left behind", "[hostile]") {
    const auto all = cases();
    REQUIRE(all.size() >= 25);
    for (std::size_t n = 0; n < all.size(); ++n) {
        const Case& c = all[n];
        CAPTURE(n + 1, c.what, c.args);
        char tmpl[] = "/tmp/polardot-hostile-XXXXXX";
        const std::string dir = ::mkdtemp(tmpl);
        for (const auto& [name, content] : c.files) {
            const auto slash = name.rfind('/');
            if (slash != std::string::npos) {
                std::system(("mkdir -p '" + dir + "/" + name.substr(0, slash) + "'").c_str());
            }
            std::ofstream(dir + "/" + name, std::ios::binary) << content;
        }
        const std::string before = listing(dir);
        const std::string in = dir + "/../" + dir.substr(dir.rfind('/') + 1) + ".stdin";
        const std::string err = dir + "/../" + dir.substr(dir.rfind('/') + 1) + ".stderr";
        std::ofstream(in, std::ios::binary) << c.stdin_text;
        const std::string cmd = "cd '" + dir + "' && '" + exe(c.tool) + "' " + c.args + " <'" + in +
                                "' >/dev/null 2>'" + err + "'";
        const int status = polardot::tb::run_shell(cmd);
        const std::string stderr_text = polardot::tb::read_file(err);
        std::remove(in.c_str());
        std::remove(err.c_str());
        INFO("stderr: " << stderr_text.substr(0, 400));
        CHECK(status == c.status);
        CHECK(stderr_text.find(c.message) != std::string::npos);
        if (c.status != 0) {
            CHECK(stderr_text.find("PASS") == std::string::npos);  // no simulation ran
            CHECK(listing(dir) == before);                         // no output, no temporary file
        }
        std::system(("rm -rf '" + dir + "'").c_str());
    }
}

TEST_CASE("hostile inputs: docs/reliability.md shows every row as it is tested", "[hostile]") {
    const auto all = cases();
    std::vector<std::string> rows;
    for (std::size_t n = 0; n < all.size(); ++n) rows.push_back(row(n + 1, all[n]));
    const auto missing = polardot::tb::rows_missing_from(POLARDOT_RELIABILITY_DOC, rows);
    CAPTURE(missing);
    CHECK(missing.empty());
}
