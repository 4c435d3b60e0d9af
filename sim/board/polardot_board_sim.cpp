// SPDX-License-Identifier: Apache-2.0
// polardot-board-sim: a board top (board/icebreaker/ or board/hx8k/, the
// PLL bypassed) in Verilator, its UART pins bridged to a pseudo-terminal.
// A host tool opens the pty as it would the board's serial port
// (polardot-uart --device PATH; docs/board.md, "Without a board").
//
//   pty master --bytes--> LineDriver --rx_i--> board --tx_o--> LineSampler --bytes--> pty master
//                          (waits while cts_no)        (rts_ni: the host's RTS)
//
// The first line on standard output is the pty's path.  It runs until
// SIGINT or SIGTERM (or --idle-exit SECONDS without a byte either way),
// then prints its summary on standard error; exit status 0, or 1 when a
// byte from the board had a framing error.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "board/pty_link.hpp"
#include "board/uart_line.hpp"
#include "harness/harness.hpp"
#include "polardot/json_writer.hpp"
#include "polardot/output_file.hpp"
#include "polardot/prom_locate.hpp"
#include "polardot/tool_cli.hpp"
#include "Vboard_hx8k.h"
#include "Vboard_icebreaker.h"

namespace {

using polardot::sim::LineDriver;
using polardot::sim::LineSampler;
using polardot::sim::PtyLink;

constexpr unsigned kPowerUpClocks = 4096;
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

struct Options {
    std::string board;
    std::string link;
    double rts_pause = 0.0;  // HX8K: chance per byte time that the host's RTS goes high
    bool ignore_cts = false;
    std::uint64_t seed = 1;
    double idle_exit = 0.0;
    std::string vcd;
    std::string summary_json;
    std::string prom_dir;
};

struct Counts {
    std::uint64_t clocks = 0;
    std::uint64_t bytes_in = 0;   // host to board
    std::uint64_t bytes_out = 0;  // board to host
    std::uint64_t framing_errors = 0;  // bytes from the board with a low stop bit
    std::uint64_t rts_high_clocks = 0;
    std::uint64_t cts_high_clocks = 0;
    std::uint64_t pty_full_waits = 0;  // the pty took nothing: the host was not reading
};

// The host's RTS: high (the host cannot take more) while the pty is full,
// and, with --rts-pause P, for seeded random pauses of 1 to 256 byte times.
class HostRts {
public:
    HostRts(double chance, std::uint64_t seed) : chance_(chance), rng_(seed) {}
    // Called once a byte time; returns whether RTS is high for the next one.
    bool next(bool pty_full) {
        if (pause_left_ > 0) {
            --pause_left_;
        } else if (chance_ > 0 && std::uniform_real_distribution<double>(0, 1)(rng_) < chance_) {
            pause_left_ = std::uniform_int_distribution<unsigned>(1, 256)(rng_);
        }
        return pty_full || pause_left_ > 0;
    }

private:
    double chance_;
    std::mt19937_64 rng_;
    unsigned pause_left_ = 0;
};

template <class Model>
int run(const Options& o, unsigned clocks_per_bit, const std::string& prom) {
    using Clock = std::chrono::steady_clock;
    polardot::sim::Harness<Model, polardot::sim::VcdTrace> h(!o.vcd.empty(), prom);
    if (!o.vcd.empty()) h.open_trace(o.vcd);
    // Power-up: the board leaves its reset (rtl/polardot_por.v, 1024 clocks
    // after the PLL locks) before the host can open the port.
    auto& top = h.top();
    top.rx_i = 1;
    top.rts_ni = 0;
    for (unsigned i = 0; i < kPowerUpClocks; ++i) h.tick();
    PtyLink pty;
    if (!o.link.empty()) {
        unlink(o.link.c_str());
        if (symlink(pty.slave_path().c_str(), o.link.c_str()) != 0) {
            throw std::runtime_error("cannot link " + o.link + " to " + pty.slave_path());
        }
    }
    std::cout << pty.slave_path() << std::endl;

    LineDriver to_board(clocks_per_bit);
    LineSampler from_board(clocks_per_bit);
    HostRts rts(o.rts_pause, o.seed);
    Counts c;
    std::vector<std::uint8_t> in, out;
    bool rts_high = false;
    auto last_traffic = Clock::now();
    const unsigned byte_clocks = 10 * clocks_per_bit;

    while (!g_stop) {
        if (to_board.queued() < 64 && pty.read_some(in, 256) > 0) {
            for (std::uint8_t b : in) to_board.queue(b);
            c.bytes_in += in.size();
            in.clear();
            last_traffic = Clock::now();
        }
        for (unsigned i = 0; i < byte_clocks; ++i) {
            const bool cts_ok = o.ignore_cts || !top.cts_no;
            top.rx_i = to_board.level(cts_ok);
            top.rts_ni = rts_high;
            h.tick();
            c.rts_high_clocks += rts_high;
            c.cts_high_clocks += top.cts_no;
            if (const auto b = from_board.sample(top.tx_o)) {
                out.push_back(b->value);
                ++c.bytes_out;
                c.framing_errors += b->framing_error;
            }
        }
        const bool wrote = pty.write_some(out);
        if (!wrote) ++c.pty_full_waits;
        if (!out.empty() || wrote) last_traffic = Clock::now();
        rts_high = rts.next(!out.empty() && !wrote);
        // Nothing on either line and nothing queued: wait for the host.
        if (to_board.idle() && from_board.idle() && out.empty()) {
            pty.wait_readable(2);
            const double idle = std::chrono::duration<double>(Clock::now() - last_traffic).count();
            if (o.idle_exit > 0 && idle > o.idle_exit) break;
        }
    }
    c.clocks = h.clocks();
    h.close_trace();
    if (!o.link.empty()) unlink(o.link.c_str());

    std::cerr << "polardot-board-sim: board " << o.board << ", " << clocks_per_bit
              << " clocks per bit (the PLL bypassed)\n"
              << "  clocks              " << c.clocks << '\n'
              << "  bytes host->board   " << c.bytes_in << '\n'
              << "  bytes board->host   " << c.bytes_out << '\n'
              << "  framing errors      " << c.framing_errors << " (bytes from the board)\n"
              << "  RTS high clocks     " << c.rts_high_clocks << '\n'
              << "  CTS high clocks     " << c.cts_high_clocks << '\n'
              << "  pty full waits      " << c.pty_full_waits << '\n';
    if (!o.summary_json.empty()) {
        polardot::OutputFile file(o.summary_json);
        polardot::JsonWriter json(file.stream());
        json.begin_object();
        json.field("tool", std::string("polardot-board-sim"));
        json.field("version", std::string(polardot::project_version()));
        json.field("board", o.board);
        json.field("clocks_per_bit", static_cast<std::uint64_t>(clocks_per_bit));
        json.field("clocks", c.clocks);
        json.field("bytes_in", c.bytes_in);
        json.field("bytes_out", c.bytes_out);
        json.field("framing_errors", c.framing_errors);
        json.field("rts_high_clocks", c.rts_high_clocks);
        json.field("cts_high_clocks", c.cts_high_clocks);
        json.field("pty_full_waits", c.pty_full_waits);
        json.end_object();
        json.finish();
        file.commit();
    }
    return c.framing_errors == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-board-sim: a board top in Verilator (ANGLE_W=COS_W=12, the PLL bypassed),\n"
        "its UART bridged to a pseudo-terminal: polardot-uart --device <the path it prints>.\n"
        "Runs until SIGINT/SIGTERM or --idle-exit; the summary goes to standard error."};
    Options o;
    app.add_option("-b,--board", o.board, "the board top: icebreaker or hx8k")
        ->required()
        ->check(CLI::IsMember({"icebreaker", "hx8k"}));
    app.add_option("--link", o.link, "also make PATH a symbolic link to the pty (removed at exit)");
    app.add_option("--rts-pause", o.rts_pause,
                   "HX8K: chance per byte time that the host's RTS goes high for 1-256 byte "
                   "times (seeded), to exercise the board's transmit hold")
        ->check(CLI::Range(0.0, 1.0));
    app.add_flag("--ignore-cts", o.ignore_cts,
                 "HX8K: send to the board even while it raises CTS_N (shows what the board's "
                 "overflow notices are for)");
    app.add_option("-s,--seed", o.seed, "seed of the RTS pauses")->capture_default_str();
    app.add_option("--idle-exit", o.idle_exit,
                   "exit after SECONDS without a byte in either direction (0: never)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--vcd", o.vcd, "dump the board's waveforms to a VCD file (large: use briefly)");
    app.add_option("--summary-json", o.summary_json, "also write the summary to FILE as JSON");
    polardot::add_prom_dir_option(app, o.prom_dir);
    if (const int rc = polardot::parse_command_line(app, argc, argv, "polardot-board-sim"); rc >= 0) {
        return rc;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    try {
        polardot::set_prom_dir(o.prom_dir);
        const std::string prom = polardot::prom_table(polardot::Widths{12, 12});
        if (o.board == "icebreaker") {
            return run<Vboard_icebreaker>(o, POLARDOT_ICEBREAKER_CLKS_PER_BIT, prom);
        }
        return run<Vboard_hx8k>(o, POLARDOT_HX8K_CLKS_PER_BIT, prom);
    } catch (const std::exception& e) {
        std::cerr << "polardot-board-sim: " << e.what() << '\n';
        return 2;
    }
}
