// SPDX-License-Identifier: Apache-2.0
// CSV input parsing and result formatting.
#include <catch2/catch.hpp>

#include <stdlib.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "polardot/prom_hex.hpp"
#include "polardot/prom_locate.hpp"
#include "vectors/vector_io.hpp"

using namespace polardot;
using namespace polardot::sim;

namespace {
const Widths kW{12, 12};
const std::string kHint =
    " (read as an angle code; for degrees or radians give --units deg or --units rad)";

std::vector<AngleVector> parse(const std::string& text, AngleUnit unit = AngleUnit::code) {
    std::istringstream in(text);
    return read_vectors(in, "in.csv", kW, unit);
}

std::string error_of(const std::string& text, AngleUnit unit = AngleUnit::code) {
    try {
        parse(text, unit);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST_CASE("csv: vectors, comments, blank lines, spaces, CRLF, BOM and a header", "[vectors]") {
    const auto v = parse(
        "\xEF\xBB\xBF# a comment\n"
        "alpha_n,beta_n,alpha_l,beta_l\n"
        "\n"
        "1,2,3,4\r\n"
        "  10 , 20,30 ,40   # trailing comment\n"
        "4095,0,0,4095\n");
    REQUIRE(v.size() == 3);
    CHECK(v[0] == AngleVector{1, 2, 3, 4});
    CHECK(v[1] == AngleVector{10, 20, 30, 40});
    CHECK(v[2] == AngleVector{4095, 0, 0, 4095});
}

TEST_CASE("csv: degrees and radians", "[vectors]") {
    const auto d = parse("90,180,-90,45\n", AngleUnit::degrees);
    CHECK(d[0] == AngleVector{1024, 2048, 3072, 512});
    const auto r =
        parse("3.141592653589793,0,1.5707963267948966,-3.141592653589793\n", AngleUnit::radians);
    CHECK(r[0] == AngleVector{2048, 0, 1024, 2048});
    const auto e = parse("9e1,1.8E2,0.0,+45\n", AngleUnit::degrees);
    CHECK(e[0] == AngleVector{1024, 2048, 0, 512});
}

TEST_CASE("csv: each bad input names the line and the field", "[vectors]") {
    CHECK(error_of("1,2,3,4\n1,2,3\n") ==
          "in.csv:2: expected 4 fields (alpha_n,beta_n,alpha_l,beta_l), found 3");
    CHECK(error_of("1,2,3,4,\n") ==
          "in.csv:1: expected 4 fields (alpha_n,beta_n,alpha_l,beta_l), found 5");
    CHECK(error_of("1,x,3,4\n") ==
          "in.csv:1: field 2 (beta_n): 'x' is not a decimal integer code" + kHint);
    CHECK(error_of("1,2,4096,4\n") ==
          "in.csv:1: field 3 (alpha_l): code '4096' is out of range [0, 4095]" + kHint);
    CHECK(error_of("1,2,3,-1\n") ==
          "in.csv:1: field 4 (beta_l): '-1' is negative; codes are in [0, 4095]" + kHint);
    CHECK(error_of("0x10,2,3,4\n") ==
          "in.csv:1: field 1 (alpha_n): '0x10' is not a decimal integer code" + kHint);
    CHECK(error_of("1.5,2,3,4\n") ==
          "in.csv:1: field 1 (alpha_n): '1.5' is not a decimal integer code" + kHint);
    CHECK(error_of("1,,3,4\n") == "in.csv:1: field 2 (beta_n): empty field");
    CHECK(error_of("nan,0,0,0\n", AngleUnit::degrees) ==
          "in.csv:1: field 1 (alpha_n): 'nan' is not a decimal number");
    CHECK(error_of("0,inf,0,0\n", AngleUnit::degrees) ==
          "in.csv:1: field 2 (beta_n): 'inf' is not a decimal number");
    CHECK(error_of("0,0,1e400,0\n", AngleUnit::radians) ==
          "in.csv:1: field 3 (alpha_l): '1e400' is out of the range of a double");
    CHECK(error_of("0,0,0,1e200\n", AngleUnit::degrees) ==
          "in.csv:1: field 4 (beta_l): '1e200' is too large to convert to an angle code");
    CHECK(error_of("0,0,0,1e5e\n", AngleUnit::degrees) ==
          "in.csv:1: field 4 (beta_l): '1e5e' is not a decimal number");
    CHECK(error_of("99999999999999999999999,0,0,0\n") ==
          "in.csv:1: field 1 (alpha_n): code '99999999999999999999999' is out of range [0, 4095]" +
              kHint);
}

TEST_CASE("csv: a long field is shortened in the message", "[vectors]") {
    const std::string junk(100000, 'z');
    const std::string msg = error_of("0,0,0," + junk + "\n");
    CHECK(msg.size() < 300);  // 40 characters of the field, the hint
    CHECK(msg.find("(100000 characters)") != std::string::npos);
}

TEST_CASE("result lines: exact decimal of dot_code / 2^COS_W", "[vectors]") {
    CHECK(format_fixed(4096, 12) == "1");
    CHECK(format_fixed(0, 12) == "0");
    CHECK(format_fixed(2048, 12) == "0.5");
    CHECK(format_fixed(-1, 12) == "-0.000244140625");
    CHECK(format_fixed(4094, 12) == "0.99951171875");
    CHECK(format_fixed(-4095, 12) == "-0.999755859375");
    std::ostringstream out;
    write_result_line(out, {1, 2, 3, 4}, -2048, 12);
    CHECK(out.str() == "1,2,3,4,-2048,-0.5\n");
    CHECK(std::string(kResultHeader) == "alpha_n,beta_n,alpha_l,beta_l,dot_code,dot");
}

namespace {
VectorFile file_of(const std::string& text, std::optional<AngleUnit> unit) {
    std::istringstream in(text);
    return read_vector_file(in, "in.csv", kW, unit);
}
std::string file_error(const std::string& text, std::optional<AngleUnit> unit) {
    try {
        file_of(text, unit);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST_CASE("csv: a header declares the unit, --units agreeing is fine and disagreeing an error", "[vectors]") {
    const std::string deg = "alpha_n_deg,beta_n_deg,alpha_l_deg,beta_l_deg\n90,180,-90,45\n";
    VectorFile f = file_of(deg, std::nullopt);
    CHECK(f.unit == AngleUnit::degrees);
    CHECK(f.unit_from == UnitFrom::header);
    REQUIRE(f.vectors.size() == 1);
    CHECK(f.vectors[0] == AngleVector{1024, 2048, 3072, 512});
    f = file_of(deg, AngleUnit::degrees);
    CHECK(f.unit_from == UnitFrom::option);
    CHECK(f.vectors[0] == AngleVector{1024, 2048, 3072, 512});
    f = file_of(
        "# radians\n alpha_n_rad , beta_n_rad,alpha_l_rad,beta_l_rad\r\n"
        "3.141592653589793,0,1.5707963267948966,0\n",
        std::nullopt);
    CHECK(f.unit == AngleUnit::radians);
    CHECK(f.vectors[0] == AngleVector{2048, 0, 1024, 0});
    f = file_of("alpha_n_code,beta_n_code,alpha_l_code,beta_l_code\n1,2,3,4\n", std::nullopt);
    CHECK(f.unit == AngleUnit::code);
    CHECK(f.unit_from == UnitFrom::header);
    // A plain header names no unit: --units, else codes.
    f = file_of("alpha_n,beta_n,alpha_l,beta_l\n90,0,45,0\n", std::nullopt);
    CHECK(f.unit == AngleUnit::code);
    CHECK(f.unit_from == UnitFrom::fallback);
    CHECK(file_of("alpha_n,beta_n,alpha_l,beta_l\n90,0,45,0\n", AngleUnit::degrees).vectors[0] ==
          AngleVector{1024, 0, 512, 0});

    CHECK(file_error(deg, AngleUnit::code) ==
          "in.csv:1: the header declares units deg (alpha_n_deg,...) but --units code was given; "
          "drop --units or make them agree");
    CHECK(file_error("# a comment first\nalpha_n_rad,beta_n_rad,alpha_l_rad,beta_l_rad\n0,0,0,0\n",
                     AngleUnit::degrees) ==
          "in.csv:2: the header declares units rad (alpha_n_rad,...) but --units deg was given; "
          "drop --units or make them agree");
    CHECK(file_error("alpha_n_deg,beta_n_rad,alpha_l_deg,beta_l_deg\n0,0,0,0\n", std::nullopt) ==
          "in.csv:1: the header mixes units: alpha_n_deg and beta_n_rad");
    // read_vectors() is an explicit unit: the same rule.
    CHECK(error_of(deg) ==
          "in.csv:1: the header declares units deg (alpha_n_deg,...) but --units code was given; "
          "drop --units or make them agree");
}

TEST_CASE("csv: codes that all lie in 0..360 draw a warning naming --units deg", "[vectors]") {
    std::string eight;
    for (int i = 0; i < 8; ++i) eight += "90,0,45," + std::to_string(i * 45) + "\n";
    VectorFile f = file_of(eight, std::nullopt);
    CHECK(f.warning ==
          "in.csv: all 8 vectors lie in 0..360; if these are degrees, run with --units deg (or "
          "name the columns alpha_n_deg,beta_n_deg,alpha_l_deg,beta_l_deg)");
    CHECK(f.vectors.size() == 8);  // a warning, not an error
    // Fewer rows, a code above 360, or a unit said explicitly: no warning.
    CHECK(file_of("90,0,45,0\n90,0,45,0\n", std::nullopt).warning.empty());
    CHECK(file_of(eight + "361,0,0,0\n", std::nullopt).warning.empty());
    CHECK(file_of(eight, AngleUnit::code).warning.empty());
    CHECK(file_of("alpha_n_code,beta_n_code,alpha_l_code,beta_l_code\n" + eight, std::nullopt)
              .warning.empty());
    CHECK(file_of(eight, AngleUnit::degrees).warning.empty());
}

TEST_CASE("csv: every message about a bad code names --units", "[vectors]") {
    for (const char* field : {"-40", "x", "4096", "+", "12.5", "0x1"}) {
        CAPTURE(field);
        const std::string msg = error_of(std::string(field) + ",0,0,0\n");
        CHECK(msg.find("--units deg") != std::string::npos);
    }
}

namespace {
std::string prom_error(const std::string& path, const Widths& w) {
    try {
        check_prom_file(path, w);
    } catch (const PromError& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST_CASE("prom: the table is checked word by word against the golden model", "[vectors]") {
    char tmpl[] = "/tmp/polardot-prom-XXXXXX";
    const std::string dir = ::mkdtemp(tmpl);
    const std::string path = dir + "/polardot_cos_a12_c12.hex";
    const std::string good = prom_hex_text(kW);
    auto write = [&](const std::string& text) { std::ofstream(path, std::ios::binary) << text; };
    write(good);
    CHECK(prom_error(path, kW) == "no error");
    CHECK(locate_prom(kW, dir) == path);
    CHECK(locate_prom(kW, dir + "/") == path);
    const std::string remedy =
        "; run 'make prom' to regenerate rtl/prom/*.hex and rebuild (the build copies them to "
        "build/prom/)";

    write(good.substr(0, good.size() - std::size_t{4} * 24));  // 24 words short
    CHECK(prom_error(path, kW) == "PROM table " + path +
                                      ": has 1000 words, a table for ANGLE_W=12 COS_W=12 has 1024 "
                                      "(truncated?)" +
                                      remedy);
    write(prom_hex_text(Widths{12, 14}));  // four digits a word
    CHECK(prom_error(path, kW) == "PROM table " + path +
                                      ": line 2: word '3fff' has 4 hex digits, expected 3 for "
                                      "COS_W=12 (a table for other widths?)" +
                                      remedy);
    write(good + "000\n");  // a word too many
    CHECK(prom_error(path, kW).find("more than the 1024 words") != std::string::npos);
    std::string changed = good;
    changed[changed.find('\n') + 1 + std::size_t{4} * 5 + 2] = '0';  // word 5: ff0
    write(changed);
    CHECK(prom_error(path, kW).find("line 7: word 5 is '") != std::string::npos);
    CHECK(prom_error(path, kW).find("the golden model's table has 'fff'") != std::string::npos);
    write(good + "xyz\n");
    CHECK(prom_error(path, kW).find("'xyz' is not a hex word") != std::string::npos);
    CHECK(prom_error(dir + "/none.hex", kW) ==
          "PROM table " + dir + "/none.hex: cannot open for reading (No such file or directory)" +
              remedy);
    CHECK(prom_error(dir, kW).find("cannot read (is it a directory?)") != std::string::npos);

    // --prom-dir must hold the file; the message names it.
    try {
        locate_prom(Widths{8, 8}, dir);
        FAIL("no error");
    } catch (const PromError& e) {
        CHECK(std::string(e.what()) == "--prom-dir " + dir +
                                           " has no PROM table polardot_cos_a8_c8.hex (for "
                                           "ANGLE_W=8 COS_W=8)" +
                                           remedy);
    }
    std::system(("rm -rf '" + dir + "'").c_str());
}

TEST_CASE("prom: found next to the executable, or through POLARDOT_PROM_DIR first", "[vectors]") {
    // This test runs from the build directory, which holds prom/ (copied by the build).
    const std::string exe_dir = executable_dir();
    REQUIRE_FALSE(exe_dir.empty());
    ::unsetenv("POLARDOT_PROM_DIR");
    CHECK(locate_prom(kW, "") == exe_dir + "/prom/polardot_cos_a12_c12.hex");
    char tmpl[] = "/tmp/polardot-prom-XXXXXX";
    const std::string dir = ::mkdtemp(tmpl);
    std::ofstream(dir + "/polardot_cos_a12_c12.hex") << prom_hex_text(kW);
    ::setenv("POLARDOT_PROM_DIR", dir.c_str(), 1);
    CHECK(locate_prom(kW, "") == dir + "/polardot_cos_a12_c12.hex");
    // Not there: the next place wins.
    CHECK(locate_prom(Widths{8, 8}, "") == exe_dir + "/prom/polardot_cos_a8_c8.hex");
    try {
        locate_prom(Widths{9, 9}, "");
        FAIL("no error");
    } catch (const PromError& e) {
        const std::string msg = e.what();
        CHECK(msg.find("cannot find the PROM table polardot_cos_a9_c9.hex (for ANGLE_W=9 COS_W=9); "
                       "looked in " +
                       dir + "/polardot_cos_a9_c9.hex ($POLARDOT_PROM_DIR), " + exe_dir +
                       "/prom/polardot_cos_a9_c9.hex, " + exe_dir +
                       "/../share/polardot/prom/polardot_cos_a9_c9.hex") != std::string::npos);
        CHECK(msg.find("make prom") != std::string::npos);
    }
    ::unsetenv("POLARDOT_PROM_DIR");
    std::system(("rm -rf '" + dir + "'").c_str());
}
