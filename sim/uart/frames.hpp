// SPDX-License-Identifier: Apache-2.0
// The UART frames between a host and a polardot board (docs/formats.md,
// "The UART frames (the boards)"), for any ANGLE_W and COS_W in 4..16:
// the check byte (CRC-7/MMC), the host's frames (vector, status query) and
// a streaming decoder of the board's replies; and the board's side (a
// streaming decoder of the host's frames, the reply encoders) for a board
// written in C++, such as the tests' fake board.
//
// Every byte of a frame but the first has its top bit clear, so both
// decoders find their place again at the next byte with the top bit set.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "polardot/golden.hpp"

namespace polardot::uart {

using Bytes = std::vector<std::uint8_t>;

constexpr int kMinWidth = 4;   // of ANGLE_W and COS_W, for the frames
constexpr int kMaxWidth = 16;  // 4 * 16 bits: a vector's word fits 64 bits
constexpr int kSequenceNumbers = 64;
constexpr int kQueryBytes = 2;
constexpr int kNoticeBytes = 3;
constexpr int kStatusBytes = 13;
constexpr std::uint16_t kCounterMax = 16383;  // the counters stop there

// The check byte: CRC-7, polynomial x^7 + x^3 + 1, initial value 0, no
// reflection, no final XOR, over every bit most significant first
// ("123456789" gives 0x75).
std::uint8_t crc7(const std::uint8_t* data, std::size_t size);
inline std::uint8_t crc7(const Bytes& bytes) {
    return crc7(bytes.data(), bytes.size());
}

// The notice codes: what happened to the frame a notice names.
enum class Notice : std::uint8_t {
    status = 0,       // a status reply: the five counters follow
    bad_check = 1,    // a vector frame dropped: its check byte was wrong
    short_frame = 2,  // a frame dropped: a header came before it was complete
    framing = 3,      // a frame dropped: a byte had a framing error
    overflow = 4,     // a vector frame dropped: the vector FIFO was full
};
constexpr int kNoticeCodes = 5;
// "bad check byte", "short frame", ...: the notice code in words.
const char* notice_name(int code);

// The five counters of a status reply, in the reply's order.
struct BoardCounters {
    std::uint16_t framing_errors = 0;
    std::uint16_t bad_checks = 0;
    std::uint16_t short_frames = 0;
    std::uint16_t stray_bytes = 0;
    std::uint16_t overflows = 0;
};
bool operator==(const BoardCounters& a, const BoardCounters& b);

// The frame sizes at one width set.
class FrameFormat {
public:
    // Throws std::invalid_argument unless both widths are in 4..16.
    explicit FrameFormat(const Widths& widths);
    const Widths& widths() const { return widths_; }
    int vector_data_bytes() const { return (4 * widths_.angle_w + 6) / 7; }
    int vector_bytes() const { return 2 + vector_data_bytes(); }
    int result_data_bytes() const { return (widths_.cos_w + 2 + 6) / 7; }
    int result_bytes() const { return 2 + result_data_bytes(); }

private:
    Widths widths_;
};

// ---------------------------------------------------------------- host side
// `10ssssss`, W = {beta_l, alpha_l, beta_n, alpha_n} 7 bits a byte (least
// significant first), the check byte.
Bytes encode_vector(const FrameFormat& format, int seq, const AngleVector& v);
// `11ssssss`, the check byte.
Bytes encode_query(int seq);

enum class ReplyKind {
    result,       // seq, dot
    notice,       // seq, code 1..4
    status,       // seq, counters (code 0)
    bad_check,    // a whole frame whose check byte is wrong
    short_frame,  // a header came before the frame was complete
    stray_byte,   // a byte with its top bit clear outside a frame
    bad_code,     // a notice with a code the contract does not define
    bad_value,    // a result whose bytes are not a sign-extended COS_W + 2-bit code
};
// True for the kinds that are not a well-formed reply.
bool is_corrupt(ReplyKind kind);
// "a bad check byte", "a short frame", ...: a corrupt kind in words.
const char* describe(ReplyKind kind);

struct Reply {
    ReplyKind kind = ReplyKind::stray_byte;
    int seq = -1;            // the header's sequence number (-1: a stray byte)
    int code = 0;            // notice, status, bad_code: the code byte
    std::int32_t dot = 0;    // result
    BoardCounters counters;  // status
    Bytes bytes;             // the frame's bytes (a short frame: those before the next header)
};

// The board's bytes in, replies out, one byte at a time.
class ReplyDecoder {
public:
    explicit ReplyDecoder(const FrameFormat& format) : format_(format) {}
    // A reply when this byte ends a frame or shows one corrupt; a byte
    // with its top bit set that cuts a frame short starts the next one.
    std::optional<Reply> feed(std::uint8_t byte);
    bool in_frame() const { return !frame_.empty(); }

private:
    std::size_t expected_size() const;  // 0 while a notice's code byte is unknown
    Reply decode() const;               // the complete frame_

    FrameFormat format_;
    Bytes frame_;
};

// --------------------------------------------------------------- board side
Bytes encode_result(const FrameFormat& format, int seq, std::int32_t dot);
// A notice with code 1..4 (3 bytes).
Bytes encode_notice(int seq, Notice code);
// The status reply: code 0 and the counters, 14 bits each, low 7 first.
Bytes encode_status(int seq, const BoardCounters& counters);

enum class RequestKind {
    vector,       // seq, vector
    query,        // seq
    bad_check,    // seq: answered by notice 1
    short_frame,  // seq: answered by notice 2
    stray_byte,   // counted and dropped
};

struct Request {
    RequestKind kind = RequestKind::stray_byte;
    int seq = -1;
    AngleVector vector;
    Bytes bytes;
};

// The host's bytes in, frames out, one byte at a time.
class RequestDecoder {
public:
    explicit RequestDecoder(const FrameFormat& format) : format_(format) {}
    std::optional<Request> feed(std::uint8_t byte);

private:
    std::size_t expected_size() const;
    Request decode() const;

    FrameFormat format_;
    Bytes frame_;
};

// "85 00 00 5f": bytes in hex, for messages.
std::string hex_bytes(const Bytes& bytes);

}  // namespace polardot::uart
