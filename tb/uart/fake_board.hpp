// SPDX-License-Identifier: Apache-2.0
// A fake polardot board for the tests of polardot-uart: a thread on the
// master side of a pseudo-terminal that answers the host's frames as
// docs/formats.md ("The UART frames (the boards)") says, with the golden
// model for the results, a vector FIFO of `depth` (overflow: notice 4) and
// the five counters; and one fault, at the vector that arrives `at`-th
// (0-based, resends included), or a slow pace.  The tool under test opens
// device(), the slave side, which the board keeps open itself so that the
// master works before the tool opens it.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <string>
#include <thread>

#include "polardot/golden.hpp"
#include "uart/frames.hpp"

namespace polardot::tb {

enum class BoardFault {
    none,
    drop_reply,     // vector `at` is never answered
    corrupt_check,  // its result's check byte is wrong
    notice_once,    // it is dropped with notice 1 (bad check byte), as if garbled
    silent,         // from it on, nothing is answered (the board reads on)
    disconnect,     // when its result is due, the board closes the master
    wrong_seq,      // its result carries another sequence number (its own + 32)
    wrong_value,    // its result is the golden model's + 1
};

struct FakeBoardOptions {
    BoardFault fault = BoardFault::none;
    std::uint64_t at = 10;
    std::chrono::microseconds per_result{0};  // slow mode: one result per this long
    std::size_t depth = 18;                   // vectors held before notice 4
};

class FakeBoard {
public:
    explicit FakeBoard(const FakeBoardOptions& options);  // opens the pty, starts the thread
    ~FakeBoard();                                         // stop(), then closes
    FakeBoard(const FakeBoard&) = delete;
    FakeBoard& operator=(const FakeBoard&) = delete;

    const std::string& device() const { return device_; }
    bool ok() const { return !device_.empty(); }
    void stop();  // ends the thread; the figures below are read after it

    // What the board saw.
    std::uint64_t vectors_received() const { return vectors_received_; }
    std::uint64_t queries_received() const { return queries_received_; }
    std::uint64_t results_sent() const { return results_sent_; }
    std::size_t most_held() const { return most_held_; }  // the FIFO's high-water mark
    uart::BoardCounters counters() const { return counters_; }

private:
    struct Held {
        int seq;
        AngleVector vector;
        std::uint64_t arrival;
    };

    void loop();
    void take(const uart::Request& request);
    void take_vector(const uart::Request& request);
    void send_due_results();
    void send_result(const Held& h);
    void send(const uart::Bytes& frame) { out_.insert(out_.end(), frame.begin(), frame.end()); }
    void write_out();
    void hang_up();  // once the tool has read everything sent
    bool faulty(const Held& h, BoardFault f) const {
        return options_.fault == f && h.arrival == options_.at;
    }

    FakeBoardOptions options_;
    GoldenModel golden_;
    uart::FrameFormat format_;
    uart::RequestDecoder decoder_;
    int master_ = -1;
    int slave_ = -1;
    std::string device_;
    std::deque<Held> held_;
    uart::Bytes out_;
    bool silent_ = false;
    std::chrono::steady_clock::time_point next_result_;
    std::atomic<bool> stop_{false};
    std::uint64_t vectors_received_ = 0, queries_received_ = 0, results_sent_ = 0;
    std::size_t most_held_ = 0;
    uart::BoardCounters counters_;
    std::thread thread_;
};

}  // namespace polardot::tb
