// SPDX-License-Identifier: Apache-2.0
// The window, resend and check loop of polardot-uart (client.hpp).
#include "uart/client.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>

#include "vectors/vector_io.hpp"

namespace polardot::uart {

namespace {

constexpr std::size_t kMaxFailures = 10;  // mismatches listed, as sim::Scoreboard does
constexpr std::size_t kReadChunk = 256;
// After the first status reply: the line must stay this quiet before the
// vectors go (a previous run's results can still come after that reply).
constexpr auto kQuietBeforeVectors = std::chrono::milliseconds(50);

// A transport error the client found itself, its message complete.
class ClientError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g s", s);
    return buf;
}

}  // namespace

Client::Client(SerialPort& port, const GoldenModel& golden, const ClientOptions& options)
    : port_(port),
      golden_(golden),
      exact_(golden.widths()),
      format_(golden.widths()),
      options_(options),
      decoder_(format_),
      timeout_(std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(options.timeout_seconds))) {
    if (options.window < 1 || options.window > kMaxWindow) {
        throw std::invalid_argument("the window is 1..32 vectors");
    }
}

ClientReport Client::run(const sim::VectorSource& source, const ResultCallback& on_result) {
    on_result_ = on_result;
    last_progress_ = last_read_ = Clock::now();
    try {
        synchronize();
        send_vectors(source);
        final_query();
    } catch (const ClientError& e) {
        report_.error = e.what();
    } catch (const SerialError& e) {
        report_.error = std::string(e.what()) + ", " + outstanding_text();
    }
    emit_in_order(true);
    report_.stream.lost = outstanding_;
    if (report_.stream.results != 0) {
        report_.stream.seconds = std::chrono::duration<double>(last_result_ - started_).count();
    }
    return report_;
}

// Step 1: a status query; what comes before its reply, and until the line
// is quiet after it, is dropped.
void Client::synchronize() {
    phase_ = Phase::sync;
    send_query();
    while (query_seq_) pump(last_progress_ + timeout_);
    const auto replied = Clock::now();
    const auto quiet = std::min<Clock::duration>(kQuietBeforeVectors, timeout_);
    while (Clock::now() - last_read_ < quiet) {
        if (Clock::now() - replied > timeout_) {
            throw ClientError(port_.path() +
                              ": the device does not go quiet after its status reply (still "
                              "sending after " +
                              seconds_text(options_.timeout_seconds) + ")");
        }
        pump(last_read_ + quiet);
    }
}

// Step 2: every vector through the window.
void Client::send_vectors(const sim::VectorSource& source) {
    phase_ = Phase::vectors;
    started_ = last_result_ = last_progress_ = Clock::now();
    for (;;) {
        fill_window(source);
        if (source_done_ && outstanding_ == 0) return;
        pump(last_progress_ + timeout_);
    }
}

// Step 3: the counters at the end.
void Client::final_query() {
    phase_ = Phase::final_query;
    send_query();
    while (phase_ != Phase::done) pump(last_progress_ + timeout_);
}

void Client::fill_window(const sim::VectorSource& source) {
    while (!source_done_ && outstanding_ < options_.window) {
        AngleVector v;
        if (!source(v)) {
            source_done_ = true;
            return;
        }
        const int seq = next_free_seq();
        Slot& slot = slots_[static_cast<std::size_t>(seq)];
        slot = Slot{true, report_.stream.vectors++, v, 0};
        ++outstanding_;
        const Bytes frame = encode_vector(format_, seq, v);
        to_write_.insert(to_write_.end(), frame.begin(), frame.end());
    }
}

void Client::send_query() {
    query_seq_ = next_free_seq();
    query_resends_ = 0;
    const Bytes frame = encode_query(*query_seq_);
    to_write_.insert(to_write_.end(), frame.begin(), frame.end());
}

int Client::next_free_seq() {
    for (int i = 0; i < kSequenceNumbers; ++i) {
        const int seq = (next_seq_ + i) % kSequenceNumbers;
        if (!slots_[static_cast<std::size_t>(seq)].used && query_seq_ != seq) {
            next_seq_ = (seq + 1) % kSequenceNumbers;
            return seq;
        }
    }
    throw std::logic_error("no free sequence number");  // the window keeps half free
}

void Client::pump(Clock::time_point until) {
    const auto now = Clock::now();
    if (awaiting() && now - last_progress_ >= timeout_) {
        const std::string what = to_write_.empty() ? "no byte from the device for "
                                                   : "the device took no byte and sent none for ";
        throw ClientError(port_.path() + ": timeout: " + what +
                          seconds_text(options_.timeout_seconds) +
                          (to_write_.empty() ? "" : " (is flow control holding it?)") + ", " +
                          outstanding_text());
    }
    const auto wait = std::chrono::ceil<std::chrono::milliseconds>(until - now).count();
    const PortEvents e = port_.wait(!to_write_.empty(), static_cast<int>(std::max<long>(0, wait)));
    if (e.writable && !to_write_.empty()) write_pending();
    if (e.readable || e.hangup) read_available(e.hangup);
}

void Client::write_pending() {
    const std::size_t n = port_.write_some(to_write_.data(), to_write_.size());
    if (n == 0) return;
    to_write_.erase(to_write_.begin(), to_write_.begin() + static_cast<std::ptrdiff_t>(n));
    last_progress_ = Clock::now();
}

void Client::read_available(bool hangup) {
    std::uint8_t chunk[kReadChunk];
    const std::size_t n = port_.read_some(chunk, sizeof chunk);
    if (n == 0) {
        if (hangup) throw SerialError(port_.path() + ": the device disconnected (hang-up)");
        return;
    }
    last_progress_ = last_read_ = Clock::now();
    for (std::size_t i = 0; i < n && phase_ != Phase::done; ++i) {
        if (const std::optional<Reply> reply = decoder_.feed(chunk[i])) handle(*reply);
    }
}

void Client::handle(const Reply& reply) {
    if (phase_ == Phase::sync) return handle_sync(reply);
    if (is_corrupt(reply.kind)) corrupt(describe(reply.kind), reply.bytes);
    switch (reply.kind) {
        case ReplyKind::result:
            return handle_result(reply);
        case ReplyKind::notice:
            return handle_notice(reply);
        default:
            return handle_status(reply);
    }
}

// Before the first status reply anything may come; only that reply, and a
// notice that the query was dropped, count.
void Client::handle_sync(const Reply& reply) {
    if (!query_seq_ || reply.seq != *query_seq_) return;
    if (reply.kind == ReplyKind::status) {
        report_.counters_at_start = reply.counters;
        query_seq_.reset();
    } else if (reply.kind == ReplyKind::notice) {
        resend(reply.seq, reply.code);
    }
}

void Client::handle_result(const Reply& reply) {
    Slot& slot = slots_[static_cast<std::size_t>(reply.seq)];
    if (!slot.used) {
        corrupt("a result for sequence number " + std::to_string(reply.seq) +
                    ", which is not outstanding",
                reply.bytes);
    }
    check_result(slot, reply.dot);
    slot.used = false;
    --outstanding_;
    ++report_.stream.results;
    last_result_ = Clock::now();
    waiting_[slot.index] = {slot.vector, reply.dot};
    emit_in_order(false);
    ++results_read_;
    maybe_pause();
}

void Client::handle_notice(const Reply& reply) {
    ++report_.notices[static_cast<std::size_t>(reply.code)];
    const bool is_vector = slots_[static_cast<std::size_t>(reply.seq)].used;
    if (!is_vector && query_seq_ != reply.seq) {
        corrupt("a notice (" + std::string(notice_name(reply.code)) + ") for sequence number " +
                    std::to_string(reply.seq) + ", which is not outstanding",
                reply.bytes);
    }
    resend(reply.seq, reply.code);
}

void Client::handle_status(const Reply& reply) {
    if (query_seq_ != reply.seq) {
        corrupt("a status reply for sequence number " + std::to_string(reply.seq) +
                    ", which was not asked for",
                reply.bytes);
    }
    report_.counters = reply.counters;
    query_seq_.reset();
    if (phase_ == Phase::final_query) phase_ = Phase::done;
}

// The frame with this sequence number was dropped (notice `code`): again,
// unless it has been sent again `retries` times already.
void Client::resend(int seq, int code) {
    Slot& slot = slots_[static_cast<std::size_t>(seq)];
    const bool is_vector = slot.used;
    unsigned& resends = is_vector ? slot.resends : query_resends_;
    if (resends >= options_.retries) {
        const std::string frame = is_vector ? "vector #" + std::to_string(slot.index) + " (" +
                                                  sim::format_vector(slot.vector) + ")"
                                            : std::string("the status query");
        throw ClientError(port_.path() + ": the board dropped " + frame + " " +
                          std::to_string(resends + 1) + " times (the last: notice " +
                          std::to_string(code) + ", " + notice_name(code) + "); gave up after " +
                          std::to_string(options_.retries) + " resends");
    }
    ++resends;
    ++report_.resent;
    const Bytes frame = is_vector ? encode_vector(format_, seq, slot.vector) : encode_query(seq);
    to_write_.insert(to_write_.end(), frame.begin(), frame.end());
}

void Client::check_result(const Slot& slot, std::int32_t dot) {
    sim::StreamReport& r = report_.stream;
    const std::int32_t expected = golden_.dot(slot.vector);
    r.error.add(exact_.error_lsb(slot.vector, dot), slot.vector);
    if (dot == expected) return;
    ++r.mismatches;
    if (r.failures.size() < kMaxFailures) {
        r.failures.push_back("vector #" + std::to_string(slot.index) + " (" +
                             sim::format_vector(slot.vector) + "): board " + std::to_string(dot) +
                             ", golden " + std::to_string(expected));
    }
}

// The results in the order of the input: each as soon as those before it
// have come; with flush_all, the rest, skipping those that never came.
void Client::emit_in_order(bool flush_all) {
    while (!waiting_.empty()) {
        const auto first = waiting_.begin();
        if (!flush_all && first->first != next_to_emit_) return;
        if (on_result_) on_result_(first->second.first, first->second.second);
        next_to_emit_ = first->first + 1;
        waiting_.erase(first);
    }
}

// --pause-reads EVERY:MS: after every EVERY results, nothing for MS ms.
void Client::maybe_pause() {
    if (options_.pause_every == 0 || results_read_ % options_.pause_every != 0) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(options_.pause_ms));
    last_progress_ = last_read_ = Clock::now();
}

std::string Client::outstanding_text() const {
    const unsigned n = outstanding_ + (query_seq_ ? 1U : 0U);
    std::string text =
        "with " + std::to_string(n) + (n == 1 ? " reply" : " replies") + " outstanding";
    if (query_seq_ && outstanding_ == 0) text += " (a status reply)";
    return text;
}

void Client::corrupt(const std::string& what, const Bytes& bytes) const {
    throw ClientError(port_.path() + ": corrupt reply (" + what + "): " + hex_bytes(bytes));
}

}  // namespace polardot::uart
