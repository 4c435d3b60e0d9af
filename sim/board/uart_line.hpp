// SPDX-License-Identifier: Apache-2.0
// The two directions of a UART line, clock by clock, for polardot-board-sim:
// what the FT2232H does on the board's pins (docs/formats.md, "The UART
// frames": 8 data bits, no parity, 1 stop bit, least significant bit first,
// idle high).
//
//   LineDriver:   bytes --> a level per clock (the board's RX pin)
//   LineSampler:  a level per clock (the board's TX pin) --> bytes, framing errors
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

namespace polardot::sim {

// Sends queued bytes, each as 10 bits of clocks_per_bit clocks; a byte is
// started only while allowed (the board's CTS), and once started it is
// sent whole.
class LineDriver {
public:
    explicit LineDriver(unsigned clocks_per_bit) : clocks_per_bit_(clocks_per_bit) {}

    void queue(std::uint8_t byte) { bytes_.push_back(byte); }
    std::size_t queued() const { return bytes_.size(); }
    bool idle() const { return bit_ < 0 && bytes_.empty(); }

    // The line's level for the next clock.
    bool level(bool may_start) {
        if (bit_ < 0) {
            if (bytes_.empty() || !may_start) return true;
            frame_ = static_cast<std::uint16_t>(0x200u | (bytes_.front() << 1));  // stop, data, start
            bytes_.pop_front();
            bit_ = 0;
            clock_ = 0;
        }
        const bool out = (frame_ >> bit_) & 1u;
        if (++clock_ == clocks_per_bit_) {
            clock_ = 0;
            if (++bit_ == 10) bit_ = -1;
        }
        return out;
    }

private:
    unsigned clocks_per_bit_;
    std::deque<std::uint8_t> bytes_;
    std::uint16_t frame_ = 0;
    int bit_ = -1;  // the bit on the line, 0 (start) .. 9 (stop); -1 idle
    unsigned clock_ = 0;
};

// Receives bytes from a line sampled once a clock, each bit in its middle.
class LineSampler {
public:
    explicit LineSampler(unsigned clocks_per_bit) : clocks_per_bit_(clocks_per_bit) {}

    struct Byte {
        std::uint8_t value;
        bool framing_error;  // the stop bit was low
    };

    bool idle() const { return bit_ < 0; }

    // One clock's level; a byte when its stop bit was sampled.
    std::optional<Byte> sample(bool level) {
        if (bit_ < 0) {
            if (level) return std::nullopt;
            bit_ = 0;  // a falling edge: the start bit
            clock_ = 0;
            due_ = clocks_per_bit_ / 2;  // the first sample: the start bit's middle
            shift_ = 0;
            return std::nullopt;
        }
        if (++clock_ != due_) return std::nullopt;
        clock_ = 0;
        due_ = clocks_per_bit_;  // each later bit's middle is a bit later
        if (bit_ == 0 && level) {  // no start bit after all
            bit_ = -1;
            return std::nullopt;
        }
        std::optional<Byte> out;
        if (bit_ >= 1 && bit_ <= 8) shift_ |= static_cast<std::uint8_t>(level << (bit_ - 1));
        if (bit_ == 9) {
            out = Byte{shift_, !level};
            bit_ = -1;
            return out;
        }
        ++bit_;
        return out;
    }

private:
    unsigned clocks_per_bit_;
    int bit_ = -1;  // the bit being received, 0 (start) .. 9 (stop); -1 idle
    unsigned clock_ = 0;  // clocks since the last sample (or the start edge)
    unsigned due_ = 0;    // clocks from then to the next sample
    std::uint8_t shift_ = 0;
};

}  // namespace polardot::sim
