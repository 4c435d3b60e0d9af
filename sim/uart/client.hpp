// SPDX-License-Identifier: Apache-2.0
// The host's side of a polardot board on a serial port (docs/formats.md,
// "The UART frames (the boards)"): vectors sent in a window of at most N
// unanswered ones, every result checked against the golden model, every
// vector the board drops (a notice, codes 1-4) sent again, at most
// `retries` times, and the board's counters asked for at the start and the
// end.
//
// The run, step by step:
//   1. a status query, and everything before its reply dropped (what a
//      previous run left in the board, and a frame it left half sent);
//   2. the vectors, each with the next free sequence number (0..63, cycling),
//      while fewer than `window` are unanswered; a result is matched to its
//      vector by its sequence number, so results may come in any order;
//   3. a status query, for the counters of the summary.
// It stops at the first transport error (no byte for `timeout` seconds,
// the device gone, a corrupt reply, a vector dropped too often), keeping
// what came.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "harness/stream.hpp"
#include "polardot/golden.hpp"
#include "polardot/reference.hpp"
#include "uart/frames.hpp"
#include "uart/serial_port.hpp"
#include "vectors/stimulus.hpp"

namespace polardot::uart {

struct ClientOptions {
    unsigned window = 16;        // most vectors unanswered at once, 1..32
    unsigned retries = 3;        // most resends of one vector
    double timeout_seconds = 2;  // no byte for this long while waiting: a timeout
    unsigned pause_every = 0;    // --pause-reads: after every this many results (0: never) ...
    unsigned pause_ms = 0;       // ... read nothing for this long (a test aid)
};
constexpr unsigned kMaxWindow = kSequenceNumbers / 2;

struct ClientReport {
    // vectors: sent (each once however often resent); results: came;
    // mismatches; lost: sent but unanswered at the end; error; seconds
    // (from the first vector to the last result); failures (mismatches).
    sim::StreamReport stream;
    std::uint64_t resent = 0;                           // frames sent again after a notice
    std::array<std::uint64_t, kNoticeCodes> notices{};  // by code ([0]: unused)
    std::optional<BoardCounters> counters_at_start;
    std::optional<BoardCounters> counters;  // at the end
    std::string error;                      // the transport error, naming the device ("" when none)

    bool passed() const { return error.empty() && stream.passed(); }
};

// A checked result, for the CSV.
using ResultCallback = std::function<void(const AngleVector&, std::int32_t)>;

class Client {
public:
    Client(SerialPort& port, const GoldenModel& golden, const ClientOptions& options);

    // Sends every vector of `source`; calls on_result (when set) for each
    // result that came, in the order of the input, and returns the report.
    ClientReport run(const sim::VectorSource& source, const ResultCallback& on_result);

private:
    using Clock = std::chrono::steady_clock;
    struct Slot {  // a sequence number's vector while it is unanswered
        bool used = false;
        std::uint64_t index = 0;
        AngleVector vector;
        unsigned resends = 0;
    };
    enum class Phase { sync, vectors, final_query, done };

    void synchronize();
    void send_vectors(const sim::VectorSource& source);
    void final_query();
    void fill_window(const sim::VectorSource& source);
    void send_query();
    // One wait (until `until` at most), then a write and a read; throws
    // on a timeout while replies are outstanding.
    void pump(Clock::time_point until);
    void write_pending();
    void read_available(bool hangup);
    void handle(const Reply& reply);
    void handle_sync(const Reply& reply);
    void handle_result(const Reply& reply);
    void handle_notice(const Reply& reply);
    void handle_status(const Reply& reply);
    void resend(int seq, int code);
    void check_result(const Slot& slot, std::int32_t dot);
    void emit_in_order(bool flush_all);
    void maybe_pause();
    int next_free_seq();
    bool awaiting() const { return outstanding_ != 0 || query_seq_.has_value(); }
    std::string outstanding_text() const;
    [[noreturn]] void corrupt(const std::string& what, const Bytes& bytes) const;

    SerialPort& port_;
    const GoldenModel& golden_;
    ExactTable exact_;
    FrameFormat format_;
    ClientOptions options_;
    ReplyDecoder decoder_;
    ResultCallback on_result_;

    Phase phase_ = Phase::sync;
    bool source_done_ = false;
    std::array<Slot, kSequenceNumbers> slots_{};
    unsigned outstanding_ = 0;      // vectors unanswered
    std::optional<int> query_seq_;  // the status query unanswered
    unsigned query_resends_ = 0;
    int next_seq_ = 0;
    Bytes to_write_;
    std::uint64_t results_read_ = 0;  // for --pause-reads
    Clock::duration timeout_;
    Clock::time_point last_progress_;  // a byte read or written
    Clock::time_point last_read_;
    Clock::time_point started_, last_result_;
    std::map<std::uint64_t, std::pair<AngleVector, std::int32_t>> waiting_;  // for in-order output
    std::uint64_t next_to_emit_ = 0;
    ClientReport report_;
};

}  // namespace polardot::uart
