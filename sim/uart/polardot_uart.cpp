// SPDX-License-Identifier: Apache-2.0
// polardot-uart: streams angle vectors to a polardot board (rtl/polardot_board.v,
// or its Verilated model on a pseudo-terminal) over a serial port, in the
// frames of docs/formats.md ("The UART frames (the boards)"), and checks
// every result bit for bit against the golden model.  The input, the CSV
// out and the summary are polardot-sim's (sim/cli/).
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "cli/cli.hpp"
#include "polardot/golden.hpp"
#include "polardot/tool_cli.hpp"
#include "uart/client.hpp"
#include "uart/serial_port.hpp"
#include "uart/uart_summary.hpp"

namespace {

using namespace polardot;

constexpr Widths kWidths{12, 12};
constexpr const char* kProgram = "polardot-uart";
constexpr int kTransportFailed = 3;  // the device: absent, gone, silent, corrupt

struct UartOptions : sim::VectorOptions {
    std::string device;
    unsigned long baud = 3000000;
    std::string flow = "none";
    unsigned window = 16;
    unsigned retries = 3;
    double timeout = 2.0;
    std::string pause_reads;  // EVERY:MS
};

// "EVERY:MS" of --pause-reads; false when it is not two numbers in range.
bool parse_pause(const std::string& text, unsigned& every, unsigned& ms) {
    const auto colon = text.find(':');
    if (colon == std::string::npos) return false;
    try {
        std::size_t used_every = 0, used_ms = 0;
        const std::string every_text = text.substr(0, colon), ms_text = text.substr(colon + 1);
        const unsigned long e = std::stoul(every_text, &used_every);
        const unsigned long m = std::stoul(ms_text, &used_ms);
        if (used_every != every_text.size() || used_ms != ms_text.size()) return false;
        if (e < 1 || e > 1000000 || m > 60000 || every_text[0] == '-' || ms_text[0] == '-') {
            return false;
        }
        every = static_cast<unsigned>(e);
        ms = static_cast<unsigned>(m);
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

void add_link_options(CLI::App& app, UartOptions& o) {
    app.add_option("-D,--device", o.device, "the serial port of the board (/dev/ttyUSB1, a pty)")
        ->required();
    app.add_option("--baud", o.baud, "bits per second, one of Linux's termios rates")
        ->check(CLI::Validator(
            [](std::string& s) -> std::string {
                try {
                    std::size_t used = 0;
                    const unsigned long rate = std::stoul(s, &used);
                    if (used == s.size() && s[0] != '-' && uart::baud_constant(rate)) return {};
                } catch (const std::exception&) {
                }
                return s + " is not a rate the serial driver offers; use one of " +
                       uart::baud_rates();
            },
            "RATE"))
        ->capture_default_str();
    app.add_option("--flow", o.flow, "flow control: none, or rtscts (RTS/CTS, CRTSCTS)")
        ->check(CLI::IsMember({"none", "rtscts"}))
        ->capture_default_str();
    app.add_option("--window", o.window,
                   "most vectors unanswered at once (sequence numbers 0..63 cycle)")
        ->check(CLI::Range(1U, uart::kMaxWindow))
        ->capture_default_str();
    app.add_option("--retries", o.retries,
                   "most resends of a vector the board dropped (a notice), then fail")
        ->check(CLI::Range(0U, 100U))
        ->capture_default_str();
    app.add_option("--timeout", o.timeout,
                   "seconds without a byte from the device, while replies are outstanding, "
                   "before giving up")
        ->check(CLI::Range(0.01, 3600.0))
        ->capture_default_str();
    app.add_option("--pause-reads", o.pause_reads,
                   "a test aid: after every EVERY results read, read nothing (and send "
                   "nothing) for MS milliseconds, so that the board's flow control and the "
                   "window are exercised")
        ->check(CLI::Validator(
            [](std::string& s) -> std::string {
                unsigned every = 0, ms = 0;
                return parse_pause(s, every, ms)
                           ? std::string()
                           : "must be EVERY:MS, EVERY 1..1000000 results, MS 0..60000";
            },
            "EVERY:MS"));
}

void add_uart_options(CLI::App& app, UartOptions& o) {
    add_link_options(app, o);
    sim::add_vector_options(app, o, "seed of the random vectors");
    add_prom_dir_option(app, o.prom_dir);
}

uart::LinkSetup link_setup(const UartOptions& o, std::uint64_t vectors_total) {
    uart::LinkSetup link;
    link.device = o.device;
    link.baud = o.baud;
    link.flow = o.flow;
    link.client.window = o.window;
    link.client.retries = o.retries;
    link.client.timeout_seconds = o.timeout;
    if (!o.pause_reads.empty()) {
        parse_pause(o.pause_reads, link.client.pause_every, link.client.pause_ms);
    }
    link.vectors_total = vectors_total;
    return link;
}

// 1 on a mismatch (as polardot-sim), else 3 on a transport error, else 0.
int exit_status(const uart::ClientReport& r) {
    if (r.stream.mismatches != 0) return 1;
    if (!r.error.empty()) return kTransportFailed;
    return r.passed() ? 0 : 1;
}

int run_board(const UartOptions& o, std::vector<AngleVector> vectors, const sim::RunInput& input) {
    const GoldenModel golden(kWidths);
    const uart::LinkSetup link = link_setup(o, vectors.size() + o.random);
    sim::RunOutputs files(o, "board");
    const sim::ResultSink csv = files.result_sink(kWidths.cos_w);
    uart::ClientReport report;
    try {
        uart::SerialPort port(o.device, o.baud,
                              o.flow == "rtscts" ? uart::Flow::rtscts : uart::Flow::none);
        uart::Client client(port, golden, link.client);
        report = client.run(sim::vector_source(o, kWidths, std::move(vectors)), csv);
    } catch (const uart::SerialError& e) {
        report.error = e.what();
    }
    if (!report.error.empty()) std::cerr << kProgram << ": " << report.error << '\n';
    files.commit();
    uart::print_uart_summary(std::cerr, kWidths, input, link, report);
    files.write_summary([&](std::ostream& out) {
        uart::write_uart_summary_json(out, kWidths, input, link, report);
    });
    return exit_status(report);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-uart: stream angle vectors to a polardot board (ANGLE_W=12, COS_W=12) over a\n"
        "serial port, in the frames of docs/formats.md, and check every result bit for bit\n"
        "against the golden model.  Input, CSV output and summary as polardot-sim's.\n"
        "The summary goes to standard error; the exit status is 0 only when every result came\n"
        "and matched, 1 on a mismatch, 2 on bad input or options or a missing or wrong PROM\n"
        "table, 3 when the device fails (cannot be opened, disconnects, times out, sends a\n"
        "corrupt reply, or drops a vector more than --retries times); the results that came\n"
        "are written and counted all the same."};
    UartOptions o;
    add_uart_options(app, o);
    return sim::vector_tool_main(
        app, argc, argv, kProgram, kWidths, o,
        [&o] { return sim::check_vector_options(o, "send"); },
        [&o](std::vector<AngleVector> vectors, const sim::RunInput& input) {
            return run_board(o, std::move(vectors), input);
        });
}
