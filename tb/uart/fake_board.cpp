// SPDX-License-Identifier: Apache-2.0
// The fake board of the polardot-uart tests (fake_board.hpp).
#include "fake_board.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>

namespace polardot::tb {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kHangUpPatience = std::chrono::seconds(2);

}  // namespace

FakeBoard::FakeBoard(const FakeBoardOptions& options)
    : options_(options), golden_(Widths{12, 12}), format_(golden_.widths()), decoder_(format_) {
    termios raw{};
    ::cfmakeraw(&raw);
    if (::openpty(&master_, &slave_, nullptr, &raw, nullptr) != 0) return;
    char name[256];
    if (::ttyname_r(slave_, name, sizeof name) != 0) return;
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    // The tool runs in a child: a copy of the master there would keep the
    // pty up after hang_up().
    ::fcntl(master_, F_SETFD, FD_CLOEXEC);
    ::fcntl(slave_, F_SETFD, FD_CLOEXEC);
    device_ = name;
    thread_ = std::thread([this] { loop(); });
}

FakeBoard::~FakeBoard() {
    stop();
    if (master_ >= 0) ::close(master_);
    if (slave_ >= 0) ::close(slave_);
}

void FakeBoard::stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
}

void FakeBoard::loop() {
    while (!stop_) {
        if (master_ < 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            continue;
        }
        pollfd p{master_, static_cast<short>(POLLIN | (out_.empty() ? 0 : POLLOUT)), 0};
        ::poll(&p, 1, 1);
        if (p.revents & POLLIN) {
            std::uint8_t chunk[256];
            const ssize_t n = ::read(master_, chunk, sizeof chunk);
            for (ssize_t i = 0; i < n; ++i) {
                if (const auto request = decoder_.feed(chunk[i])) take(*request);
            }
        }
        send_due_results();
        if (master_ >= 0 && !out_.empty()) write_out();
    }
}

void FakeBoard::take(const uart::Request& request) {
    if (silent_) return;
    switch (request.kind) {
        case uart::RequestKind::vector:
            return take_vector(request);
        case uart::RequestKind::query:
            ++queries_received_;
            return send(uart::encode_status(request.seq, counters_));
        case uart::RequestKind::bad_check:
            ++counters_.bad_checks;
            return send(uart::encode_notice(request.seq, uart::Notice::bad_check));
        case uart::RequestKind::short_frame:
            ++counters_.short_frames;
            return send(uart::encode_notice(request.seq, uart::Notice::short_frame));
        case uart::RequestKind::stray_byte:
            ++counters_.stray_bytes;
            return;
    }
}

void FakeBoard::take_vector(const uart::Request& request) {
    const Held h{request.seq, request.vector, vectors_received_++};
    if (faulty(h, BoardFault::notice_once)) {
        ++counters_.bad_checks;  // as if the frame had come garbled
        return send(uart::encode_notice(h.seq, uart::Notice::bad_check));
    }
    if (held_.size() >= options_.depth) {
        ++counters_.overflows;
        return send(uart::encode_notice(h.seq, uart::Notice::overflow));
    }
    if (held_.empty()) next_result_ = Clock::now() + options_.per_result;
    held_.push_back(h);
    most_held_ = std::max(most_held_, held_.size());
}

void FakeBoard::send_due_results() {
    while (!held_.empty() && !silent_ && master_ >= 0) {
        if (options_.per_result.count() != 0) {
            const auto now = Clock::now();
            if (now < next_result_) return;
            next_result_ = now + options_.per_result;
        }
        const Held h = held_.front();
        held_.pop_front();
        if (faulty(h, BoardFault::silent)) {
            silent_ = true;
            held_.clear();
            return;
        }
        if (faulty(h, BoardFault::drop_reply)) continue;
        if (faulty(h, BoardFault::disconnect)) return hang_up();
        send_result(h);
    }
}

void FakeBoard::send_result(const Held& h) {
    const int seq =
        faulty(h, BoardFault::wrong_seq) ? (h.seq + 32) % uart::kSequenceNumbers : h.seq;
    const std::int32_t dot = golden_.dot(h.vector) + (faulty(h, BoardFault::wrong_value) ? 1 : 0);
    uart::Bytes frame = uart::encode_result(format_, seq, dot);
    if (faulty(h, BoardFault::corrupt_check)) frame.back() ^= 0x01;
    send(frame);
    ++results_sent_;
}

void FakeBoard::write_out() {
    const ssize_t n = ::write(master_, out_.data(), out_.size());
    if (n > 0) out_.erase(out_.begin(), out_.begin() + n);
}

// Everything sent reaches the tool first: the bytes are written, and the
// slave's input queue is empty (the tool has read them); then the master
// closes, which the tool sees as a hang-up.
void FakeBoard::hang_up() {
    const auto give_up = Clock::now() + kHangUpPatience;
    while (!out_.empty() && Clock::now() < give_up) {
        write_out();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    // Twice empty, 20 ms apart: bytes can still be on their way into the queue.
    for (int empty_looks = 0; empty_looks < 2 && Clock::now() < give_up;) {
        int unread = 0;
        if (::ioctl(slave_, FIONREAD, &unread) != 0) break;
        empty_looks = unread == 0 ? empty_looks + 1 : 0;
        std::this_thread::sleep_for(std::chrono::milliseconds(unread == 0 ? 20 : 1));
    }
    ::close(master_);
    master_ = -1;
}

}  // namespace polardot::tb
