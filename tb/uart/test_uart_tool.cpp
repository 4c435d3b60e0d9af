// SPDX-License-Identifier: Apache-2.0
// polardot-uart as a user runs it, against the fake board (fake_board.hpp)
// on a pseudo-terminal: a clean run, each fault of the board (a dropped,
// garbled, misnumbered or wrong result, a dropped vector, silence, a
// disconnect, an overflowing FIFO), a slow board, --pause-reads, and bad
// devices and options.  Every run is the real executable; each checks its
// exit status, its message and that --output holds exactly the results that
// came, in input order.  The expected results come from tb/common/contract.hpp.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "contract.hpp"
#include "fake_board.hpp"
#include "json_reader.hpp"
#include "polardot/golden.hpp"
#include "tb_common.hpp"
#include "vectors/stimulus.hpp"
#include "vectors/vector_io.hpp"

using namespace polardot;

namespace {

using tb::BoardFault;
using tb::FakeBoard;
using tb::FakeBoardOptions;
using tb::TempDir;

constexpr Widths kWidths{12, 12};

// The input of a run, its CSV file and each vector's expected CSV line.
struct Input {
    std::vector<AngleVector> vectors;
    std::string path;
    std::vector<std::string> lines;  // the result line of each vector

    Input(const TempDir& t, std::size_t count, std::uint64_t seed)
        : vectors(sim::random_vectors(kWidths, count, seed)) {
        static const contract::Table table(kWidths.angle_w, kWidths.cos_w);
        std::string csv;
        for (const AngleVector& v : vectors) {
            csv += sim::format_vector(v) + "\n";
            const auto dot = static_cast<std::int32_t>(
                contract::dot(table, v.alpha_n, v.beta_n, v.alpha_l, v.beta_l).dot);
            lines.push_back(sim::format_vector(v) + "," + std::to_string(dot) + "," +
                            sim::format_fixed(dot, kWidths.cos_w));
        }
        path = t.write("in.csv", csv);
    }
    // The result lines of vectors [0, n) but those in `missing`.
    std::vector<std::string> expected(std::size_t n,
                                      const std::vector<std::size_t>& missing = {}) const {
        std::vector<std::string> out;
        for (std::size_t i = 0; i < n; ++i) {
            if (std::find(missing.begin(), missing.end(), i) == missing.end()) {
                out.push_back(lines[i]);
            }
        }
        return out;
    }
};

// The result lines of an output CSV, its header checked and dropped.
std::vector<std::string> result_lines(const std::string& path) {
    std::istringstream in(tb::read_file(path));
    std::string line;
    std::vector<std::string> out;
    if (!std::getline(in, line) || line != sim::kResultHeader) return {"(no header)"};
    while (std::getline(in, line)) out.push_back(line);
    return out;
}

struct Run {
    tb::ToolRun r;
    std::vector<std::string> output;  // result lines of out.csv
    double seconds = 0;
};

Run run_uart(const TempDir& t, const std::string& device, const std::string& args) {
    const std::string out = t / "out.csv";
    std::remove(out.c_str());
    const auto t0 = std::chrono::steady_clock::now();
    Run run;
    run.r = tb::run_tool(
        std::string("'") + POLARDOT_UART_EXE + "' -D '" + device + "' -o '" + out + "' " + args, t);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.output = result_lines(out);
    return run;
}

// The first line of standard error.
std::string first_line(const std::string& text) {
    return text.substr(0, text.find('\n'));
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// A run against a board with one fault at vector 10 of 50, which must fail
// with status 3 and keep the results that came: every result in order but
// those in `missing` (of the first `came` vectors).
void check_fault(BoardFault fault, const std::string& message, std::size_t came,
                 const std::vector<std::size_t>& missing = {}) {
    TempDir t;
    const Input in(t, 50, 5);
    FakeBoardOptions options;
    options.fault = fault;
    options.at = 10;
    FakeBoard board(options);
    REQUIRE(board.ok());
    const Run run = run_uart(t, board.device(), "--timeout 0.3 '" + in.path + "'");
    board.stop();
    INFO(run.r.err);
    CHECK(run.r.status == 3);
    CHECK(std::regex_search(first_line(run.r.err),
                            std::regex("^polardot-uart: " + board.device() + ": " + message)));
    const auto expected = in.expected(came, missing);
    CHECK(run.output == expected);
    CHECK(contains(run.r.err, "  results             " + std::to_string(expected.size()) + "\n"));
    CHECK(contains(run.r.err, "\nFAIL: " + std::to_string(expected.size()) + " results"));
}

}  // namespace

TEST_CASE("polardot-uart: a clean run passes, every result in input order", "[uart]") {
    TempDir t;
    const Input in(t, 300, 1);
    FakeBoard board(FakeBoardOptions{});
    REQUIRE(board.ok());
    const Run run =
        run_uart(t, board.device(), "'" + in.path + "' --summary-json '" + (t / "s.json") + "'");
    board.stop();
    INFO(run.r.err);
    CHECK(run.r.status == 0);
    CHECK(run.output == in.expected(300));
    CHECK(board.vectors_received() == 300);
    CHECK(board.queries_received() == 2);  // at the start and at the end
    CHECK(contains(run.r.err, "polardot-uart: design board over a UART, ANGLE_W=12 COS_W=12\n"));
    CHECK(contains(run.r.err, "  device              " + board.device() + "\n"));
    CHECK(contains(run.r.err, "  baud                3000000\n"));
    CHECK(contains(run.r.err, "  flow                none\n"));
    CHECK(contains(run.r.err,
                   "  window              16 vectors, at most 3 resends each, timeout 2 s\n"));
    CHECK(contains(
        run.r.err,
        "  resent              0 (notices: bad check 0, short 0, framing 0, overflow 0)\n"));
    CHECK(contains(run.r.err,
                   "  board counters      framing 0, bad check 0, short 0, stray 0, overflow 0\n"));
    CHECK(contains(run.r.err, "  mismatches          0 (golden model), 0 lost, 0 not sent\n"));
    CHECK(contains(run.r.err, "PASS: 300 results, 0 mismatches\n"));

    const tb::JsonValue j = tb::JsonReader::parse(tb::read_file(t / "s.json"));
    // polardot-sim's fields (docs/formats.md), then the board's.
    for (const char* key : {"tool",
                            "version",
                            "design",
                            "angle_w",
                            "cos_w",
                            "input_units",
                            "prom_table",
                            "vectors",
                            "results",
                            "clocks",
                            "clocks_per_result",
                            "input_gap_clocks",
                            "output_stall_clocks",
                            "mismatches",
                            "cycle_mismatches",
                            "protocol_errors",
                            "spurious",
                            "lost",
                            "worst_lsb",
                            "worst_at",
                            "rms_lsb",
                            "seconds",
                            "results_per_second",
                            "passed",
                            "device",
                            "baud",
                            "flow",
                            "window",
                            "retries",
                            "timeout_seconds",
                            "not_sent",
                            "resent",
                            "notices",
                            "board_counters",
                            "board_counters_at_start",
                            "error"}) {
        CAPTURE(key);
        CHECK(j.has(key));
    }
    CHECK(j.at("tool").text == "polardot-uart");
    CHECK(j.at("design").text == "board");
    CHECK(j.at("results").number == 300);
    CHECK(j.at("passed").boolean);
    CHECK(j.at("device").text == board.device());
    CHECK(j.at("baud").number == 3000000);
    CHECK(j.at("notices").at("bad_check").number == 0);
    CHECK(j.at("board_counters").at("stray_bytes").number == 0);
    CHECK(j.at("error").text.empty());
}

TEST_CASE("polardot-uart: a vector the board drops (notice 1) is sent again", "[uart]") {
    TempDir t;
    const Input in(t, 50, 2);
    FakeBoardOptions options;
    options.fault = BoardFault::notice_once;
    FakeBoard board(options);
    REQUIRE(board.ok());
    // A pty takes any rate and RTS/CTS without complaint.
    const Run run = run_uart(t, board.device(), "--flow rtscts --baud 115200 '" + in.path + "'");
    board.stop();
    INFO(run.r.err);
    CHECK(run.r.status == 0);
    CHECK(run.output == in.expected(50));
    CHECK(board.vectors_received() == 51);
    CHECK(contains(run.r.err, "  baud                115200\n  flow                rtscts\n"));
    CHECK(contains(
        run.r.err,
        "  resent              1 (notices: bad check 1, short 0, framing 0, overflow 0)\n"));
    CHECK(contains(run.r.err,
                   "  board counters      framing 0, bad check 1, short 0, stray 0, overflow 0\n"));
    CHECK(contains(run.r.err, "PASS: 50 results, 0 mismatches\n"));
}

TEST_CASE("polardot-uart: a reply that never comes is a timeout", "[uart]") {
    check_fault(BoardFault::drop_reply,
                "timeout: no byte from the device for 0.3 s, with 1 reply outstanding$", 50, {10});
}

TEST_CASE("polardot-uart: a board that goes silent is a timeout", "[uart]") {
    check_fault(BoardFault::silent,
                "timeout: no byte from the device for 0.3 s, with 16 replies outstanding$", 10);
}

TEST_CASE("polardot-uart: a bad check byte is a corrupt reply", "[uart]") {
    check_fault(BoardFault::corrupt_check,
                "corrupt reply \\(a bad check byte\\): [89a-f][0-9a-f]( [0-7][0-9a-f]){3}$", 10);
}

TEST_CASE("polardot-uart: a result for a sequence number not outstanding", "[uart]") {
    check_fault(BoardFault::wrong_seq,
                "corrupt reply \\(a result for sequence number [0-9]+, which is not "
                "outstanding\\): [89a-f][0-9a-f]( [0-7][0-9a-f]){3}$",
                10);
}

TEST_CASE("polardot-uart: a device that disconnects mid-run", "[uart]") {
    check_fault(BoardFault::disconnect,
                "the device disconnected \\([^)]*\\), with 16 replies outstanding$", 10);
}

TEST_CASE("polardot-uart: a wrong result is a mismatch, exit 1", "[uart]") {
    TempDir t;
    const Input in(t, 50, 3);
    FakeBoardOptions options;
    options.fault = BoardFault::wrong_value;
    FakeBoard board(options);
    REQUIRE(board.ok());
    const Run run = run_uart(t, board.device(), "'" + in.path + "'");
    board.stop();
    INFO(run.r.err);
    CHECK(run.r.status == 1);
    const AngleVector& v = in.vectors[10];
    const std::string& line = in.lines[10];
    const std::string golden = line.substr(sim::format_vector(v).size() + 1,
                                           line.rfind(',') - sim::format_vector(v).size() - 1);
    const std::string board_value = std::to_string(std::stoi(golden) + 1);
    CHECK(contains(run.r.err, "  FAIL vector #10 (" + sim::format_vector(v) + "): board " +
                                  board_value + ", golden " + golden + "\n"));
    CHECK(contains(run.r.err, "FAIL: 50 results, 1 mismatches\n"));
    REQUIRE(run.output.size() == 50);
    CHECK(run.output[10] == sim::format_vector(v) + "," + board_value + "," +
                                sim::format_fixed(std::stoi(board_value), 12));
}

TEST_CASE("polardot-uart: a slow board holds the window's vectors, never more", "[uart]") {
    TempDir t;
    const Input in(t, 100, 4);
    FakeBoardOptions options;
    options.per_result = std::chrono::microseconds(1000);
    FakeBoard board(options);
    REQUIRE(board.ok());
    const Run run = run_uart(t, board.device(), "--window 8 '" + in.path + "'");
    board.stop();
    INFO(run.r.err);
    CHECK(run.r.status == 0);
    CHECK(run.output == in.expected(100));
    CHECK(board.most_held() <= 8);
    CHECK(board.most_held() >= 4);
    CHECK(board.counters().overflows == 0);
}

TEST_CASE("polardot-uart: a window past the board's FIFO overflows it, and resends run out",
          "[uart]") {
    TempDir t;
    const Input in(t, 100, 6);
    FakeBoardOptions options;
    options.per_result = std::chrono::microseconds(20000);
    options.depth = 18;
    FakeBoard board(options);
    REQUIRE(board.ok());
    const Run run = run_uart(t, board.device(), "--window 32 '" + in.path + "'");
    board.stop();
    INFO(run.r.err);
    CHECK(run.r.status == 3);
    CHECK(std::regex_search(
        first_line(run.r.err),
        std::regex("^polardot-uart: " + board.device() +
                   ": the board dropped vector #[0-9]+ \\([0-9,]+\\) 4 times \\(the last: "
                   "notice 4, overflow\\); gave up after 3 resends$")));
    CHECK(board.most_held() == 18);
    CHECK(board.counters().overflows >= 4);
    // What came is kept: the first results, in order.
    CHECK(run.output == in.expected(run.output.size()));
}

TEST_CASE("polardot-uart: --pause-reads stops reading, and the run passes", "[uart]") {
    TempDir t;
    const Input in(t, 60, 7);
    FakeBoard board(FakeBoardOptions{});
    REQUIRE(board.ok());
    const Run run = run_uart(t, board.device(), "--pause-reads 20:150 '" + in.path + "'");
    board.stop();
    INFO(run.r.err);
    CHECK(run.r.status == 0);
    CHECK(run.output == in.expected(60));
    CHECK(run.seconds >= 0.45);  // three pauses of 150 ms
}

TEST_CASE("polardot-uart: an absent device, and one that is not a terminal", "[uart]") {
    TempDir t;
    Run run = run_uart(t, "/nonexistent", "--random 5 --summary-json '" + (t / "s.json") + "'");
    CHECK(run.r.status == 3);
    CHECK(first_line(run.r.err) ==
          "polardot-uart: cannot open /nonexistent: No such file or directory");
    CHECK(run.output.empty());  // the header, no result
    CHECK(contains(run.r.err, "  mismatches          0 (golden model), 0 lost, 5 not sent\n"));
    const tb::JsonValue j = tb::JsonReader::parse(tb::read_file(t / "s.json"));
    CHECK_FALSE(j.at("passed").boolean);
    CHECK(j.at("not_sent").number == 5);
    CHECK(j.at("board_counters").is(tb::JsonValue::Kind::null));
    CHECK(j.at("error").text == "cannot open /nonexistent: No such file or directory");

    run = run_uart(t, "/dev/null", "--random 5");
    CHECK(run.r.status == 3);
    CHECK(first_line(run.r.err) ==
          "polardot-uart: /dev/null: not a serial port (tcgetattr: Inappropriate ioctl for "
          "device)");
}

TEST_CASE("polardot-uart: bad options are refused with status 2", "[uart]") {
    TempDir t;
    const std::string exe = std::string("'") + POLARDOT_UART_EXE + "' ";
    tb::ToolRun r = tb::run_tool(exe + "-D /dev/null --random 5 --baud 1234", t);
    CHECK(r.status == 2);
    CHECK(contains(r.err, "--baud: 1234 is not a rate the serial driver offers; use one of 50, "));
    r = tb::run_tool(exe + "-D /dev/null --random 5 --window 0", t);
    CHECK(r.status == 2);
    CHECK(contains(r.err, "--window: Value 0 not in range 1 to 32"));
    r = tb::run_tool(exe + "-D /dev/null --random 5 --window 33", t);
    CHECK(r.status == 2);
    r = tb::run_tool(exe + "-D /dev/null --random 5 --flow xon", t);
    CHECK(r.status == 2);
    r = tb::run_tool(exe + "-D /dev/null --random 5 --pause-reads 0:10", t);
    CHECK(r.status == 2);
    r = tb::run_tool(exe + "--random 5", t);
    CHECK(r.status == 2);
    CHECK(contains(r.err, "--device is required"));
    r = tb::run_tool(exe + "-D /dev/null", t);
    CHECK(r.status == 2);
    CHECK(first_line(r.err) ==
          "polardot-uart: nothing to send: give an input file (or -), --corners or --random N");
    r = tb::run_tool(exe + "-D /dev/null --random 5 --prom-dir '" + t.path + "'", t);
    CHECK(r.status == 2);  // no PROM table there
    r = tb::run_tool(exe + "--version", t);
    CHECK(r.status == 0);
    CHECK(r.out == std::string("polardot-uart ") + POLARDOT_PROJECT_VERSION + "\n");
}
