// CSV input parsing and result formatting.
#include <catch2/catch.hpp>

#include <sstream>

#include "polardot/sim/vector_io.hpp"

using namespace polardot;
using namespace polardot::sim;

namespace {
const Widths kW{12, 12};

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

TEST_CASE("csv: vectors, comments, blank lines, spaces, CRLF, BOM and a header") {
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

TEST_CASE("csv: degrees and radians") {
    const auto d = parse("90,180,-90,45\n", AngleUnit::degrees);
    CHECK(d[0] == AngleVector{1024, 2048, 3072, 512});
    const auto r =
        parse("3.141592653589793,0,1.5707963267948966,-3.141592653589793\n", AngleUnit::radians);
    CHECK(r[0] == AngleVector{2048, 0, 1024, 2048});
    const auto e = parse("9e1,1.8E2,0.0,+45\n", AngleUnit::degrees);
    CHECK(e[0] == AngleVector{1024, 2048, 0, 512});
}

TEST_CASE("csv: each bad input names the line and the field") {
    CHECK(error_of("1,2,3,4\n1,2,3\n") ==
          "in.csv:2: expected 4 fields (alpha_n,beta_n,alpha_l,beta_l), found 3");
    CHECK(error_of("1,2,3,4,\n") ==
          "in.csv:1: expected 4 fields (alpha_n,beta_n,alpha_l,beta_l), found 5");
    CHECK(error_of("1,x,3,4\n") == "in.csv:1: field 2 (beta_n): 'x' is not a decimal integer code");
    CHECK(error_of("1,2,4096,4\n") ==
          "in.csv:1: field 3 (alpha_l): code '4096' is out of range [0, 4095]");
    CHECK(error_of("1,2,3,-1\n") ==
          "in.csv:1: field 4 (beta_l): '-1' is negative; codes are in [0, 4095]");
    CHECK(error_of("0x10,2,3,4\n") ==
          "in.csv:1: field 1 (alpha_n): '0x10' is not a decimal integer code");
    CHECK(error_of("1.5,2,3,4\n") ==
          "in.csv:1: field 1 (alpha_n): '1.5' is not a decimal integer code");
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
          "in.csv:1: field 1 (alpha_n): code '99999999999999999999999' is out of range [0, 4095]");
}

TEST_CASE("csv: a long field is shortened in the message") {
    const std::string junk(100000, 'z');
    const std::string msg = error_of("0,0,0," + junk + "\n");
    CHECK(msg.size() < 200);
    CHECK(msg.find("(100000 characters)") != std::string::npos);
}

TEST_CASE("result lines: exact decimal of dot_code / 2^COS_W") {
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
