// SPDX-License-Identifier: Apache-2.0
// The UART frames of docs/formats.md, "The UART frames (the boards)": the
// check byte, the encoders and the two streaming decoders.
#include "uart/frames.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace polardot::uart {

namespace {

constexpr std::uint8_t kHeaderBit = 0x80;  // a byte with it set starts a frame
constexpr std::uint8_t kNoticeBit = 0x40;  // in a header: notice or query, not result or vector
constexpr std::uint8_t kSeqMask = 0x3f;
constexpr std::uint8_t kDataMask = 0x7f;

std::uint8_t header(int seq, bool notice_or_query) {
    return static_cast<std::uint8_t>(kHeaderBit | (notice_or_query ? kNoticeBit : 0) |
                                     (static_cast<unsigned>(seq) & kSeqMask));
}

int seq_of(const Bytes& frame) {
    return frame.front() & kSeqMask;
}

bool is_notice_or_query(const Bytes& frame) {
    return (frame.front() & kNoticeBit) != 0;
}

// Appends the check byte over everything before it.
Bytes& seal(Bytes& frame) {
    frame.push_back(crc7(frame));
    return frame;
}

bool check_byte_ok(const Bytes& frame) {
    return crc7(frame.data(), frame.size() - 1) == frame.back();
}

// `value` 7 bits a byte, least significant first, into `count` bytes.
void put_7bit(Bytes& frame, std::uint64_t value, int count) {
    for (int i = 0; i < count; ++i) {
        frame.push_back(static_cast<std::uint8_t>((value >> (7 * i)) & kDataMask));
    }
}

// The 7-bit groups of frame[first .. first + count) as one number; groups
// beyond 64 bits are dropped (the bits above a vector's word).
std::uint64_t get_7bit(const Bytes& frame, std::size_t first, int count) {
    std::uint64_t value = 0;
    for (int i = 0; i < count && 7 * i < 64; ++i) {
        value |= std::uint64_t{frame[first + static_cast<std::size_t>(i)]} << (7 * i);
    }
    return value;
}

void check_seq(int seq) {
    if (seq < 0 || seq >= kSequenceNumbers) {
        throw std::invalid_argument("a sequence number is 0..63, not " + std::to_string(seq));
    }
}

}  // namespace

std::uint8_t crc7(const std::uint8_t* data, std::size_t size) {
    unsigned crc = 0;
    for (std::size_t i = 0; i < size; ++i) {
        for (int bit = 7; bit >= 0; --bit) {
            const unsigned in = (data[i] >> bit) & 1U;
            const unsigned top = (crc >> 6) & 1U;
            crc = (crc << 1) & 0x7fU;
            if (in ^ top) crc ^= 0x09U;
        }
    }
    return static_cast<std::uint8_t>(crc);
}

const char* notice_name(int code) {
    switch (code) {
        case 0:
            return "status reply";
        case 1:
            return "bad check byte";
        case 2:
            return "short frame";
        case 3:
            return "framing error";
        case 4:
            return "overflow";
        default:
            return "unknown code";
    }
}

bool operator==(const BoardCounters& a, const BoardCounters& b) {
    return a.framing_errors == b.framing_errors && a.bad_checks == b.bad_checks &&
           a.short_frames == b.short_frames && a.stray_bytes == b.stray_bytes &&
           a.overflows == b.overflows;
}

FrameFormat::FrameFormat(const Widths& widths) : widths_(widths) {
    for (const int w : {widths.angle_w, widths.cos_w}) {
        if (w < kMinWidth || w > kMaxWidth) {
            throw std::invalid_argument("the UART frames take ANGLE_W and COS_W in 4..16, not " +
                                        std::to_string(w));
        }
    }
}

// ---------------------------------------------------------------- host side
Bytes encode_vector(const FrameFormat& format, int seq, const AngleVector& v) {
    check_seq(seq);
    const int a = format.widths().angle_w;
    const std::uint64_t mask = format.widths().angle_mask();
    const std::uint64_t word = (v.alpha_n & mask) | (std::uint64_t{v.beta_n & mask} << a) |
                               (std::uint64_t{v.alpha_l & mask} << (2 * a)) |
                               (std::uint64_t{v.beta_l & mask} << (3 * a));
    Bytes frame{header(seq, false)};
    put_7bit(frame, word, format.vector_data_bytes());
    return seal(frame);
}

Bytes encode_query(int seq) {
    check_seq(seq);
    Bytes frame{header(seq, true)};
    return seal(frame);
}

bool is_corrupt(ReplyKind kind) {
    return kind != ReplyKind::result && kind != ReplyKind::notice && kind != ReplyKind::status;
}

const char* describe(ReplyKind kind) {
    switch (kind) {
        case ReplyKind::result:
            return "a result";
        case ReplyKind::notice:
            return "a notice";
        case ReplyKind::status:
            return "a status reply";
        case ReplyKind::bad_check:
            return "a bad check byte";
        case ReplyKind::short_frame:
            return "a short frame (a header before the frame was complete)";
        case ReplyKind::stray_byte:
            return "a stray byte (top bit clear, outside a frame)";
        case ReplyKind::bad_code:
            return "a notice with an unknown code";
        case ReplyKind::bad_value:
            return "a result that is not a sign-extended COS_W + 2-bit code";
    }
    return "?";
}

std::optional<Reply> ReplyDecoder::feed(std::uint8_t byte) {
    if (byte & kHeaderBit) {
        std::optional<Reply> cut;
        if (!frame_.empty()) {
            cut = Reply{};
            cut->kind = ReplyKind::short_frame;
            cut->seq = seq_of(frame_);
            cut->bytes = frame_;
        }
        frame_.assign(1, byte);
        return cut;
    }
    if (frame_.empty()) {
        Reply stray;
        stray.bytes = {byte};
        return stray;
    }
    frame_.push_back(byte);
    const std::size_t want = expected_size();
    if (want == 0 || frame_.size() < want) return std::nullopt;
    Reply reply = decode();
    frame_.clear();
    return reply;
}

std::size_t ReplyDecoder::expected_size() const {
    if (!is_notice_or_query(frame_)) return static_cast<std::size_t>(format_.result_bytes());
    if (frame_.size() < 2) return 0;
    return frame_[1] == static_cast<std::uint8_t>(Notice::status) ? kStatusBytes : kNoticeBytes;
}

Reply ReplyDecoder::decode() const {
    Reply r;
    r.seq = seq_of(frame_);
    r.bytes = frame_;
    if (!check_byte_ok(frame_)) {
        r.kind = ReplyKind::bad_check;
        return r;
    }
    if (!is_notice_or_query(frame_)) {
        const int bits = 7 * format_.result_data_bytes();
        const auto raw =
            static_cast<std::int64_t>(get_7bit(frame_, 1, format_.result_data_bytes()));
        const std::int64_t value = (raw >> (bits - 1)) & 1 ? raw - (std::int64_t{1} << bits) : raw;
        const std::int64_t half = std::int64_t{1} << (format_.widths().cos_w + 1);
        r.kind = value >= -half && value < half ? ReplyKind::result : ReplyKind::bad_value;
        r.dot = static_cast<std::int32_t>(value);
        return r;
    }
    r.code = frame_[1];
    if (r.code == static_cast<int>(Notice::status)) {
        r.kind = ReplyKind::status;
        std::uint16_t* fields[] = {&r.counters.framing_errors, &r.counters.bad_checks,
                                   &r.counters.short_frames, &r.counters.stray_bytes,
                                   &r.counters.overflows};
        for (std::size_t i = 0; i < 5; ++i) {
            *fields[i] = static_cast<std::uint16_t>(get_7bit(frame_, 2 + 2 * i, 2));
        }
        return r;
    }
    r.kind = r.code < kNoticeCodes ? ReplyKind::notice : ReplyKind::bad_code;
    return r;
}

// --------------------------------------------------------------- board side
Bytes encode_result(const FrameFormat& format, int seq, std::int32_t dot) {
    check_seq(seq);
    Bytes frame{header(seq, false)};
    put_7bit(frame, static_cast<std::uint64_t>(static_cast<std::int64_t>(dot)),
             format.result_data_bytes());
    return seal(frame);
}

Bytes encode_notice(int seq, Notice code) {
    check_seq(seq);
    Bytes frame{header(seq, true), static_cast<std::uint8_t>(code)};
    return seal(frame);
}

Bytes encode_status(int seq, const BoardCounters& c) {
    check_seq(seq);
    Bytes frame{header(seq, true), static_cast<std::uint8_t>(Notice::status)};
    for (const std::uint16_t n :
         {c.framing_errors, c.bad_checks, c.short_frames, c.stray_bytes, c.overflows}) {
        put_7bit(frame, n & kCounterMax, 2);
    }
    return seal(frame);
}

std::optional<Request> RequestDecoder::feed(std::uint8_t byte) {
    if (byte & kHeaderBit) {
        std::optional<Request> cut;
        if (!frame_.empty()) {
            cut = Request{};
            cut->kind = RequestKind::short_frame;
            cut->seq = seq_of(frame_);
            cut->bytes = frame_;
        }
        frame_.assign(1, byte);
        return cut;
    }
    if (frame_.empty()) {
        Request stray;
        stray.bytes = {byte};
        return stray;
    }
    frame_.push_back(byte);
    if (frame_.size() < expected_size()) return std::nullopt;
    Request request = decode();
    frame_.clear();
    return request;
}

std::size_t RequestDecoder::expected_size() const {
    return is_notice_or_query(frame_) ? kQueryBytes
                                      : static_cast<std::size_t>(format_.vector_bytes());
}

Request RequestDecoder::decode() const {
    Request r;
    r.seq = seq_of(frame_);
    r.bytes = frame_;
    if (!check_byte_ok(frame_)) {
        r.kind = RequestKind::bad_check;
        return r;
    }
    if (is_notice_or_query(frame_)) {
        r.kind = RequestKind::query;
        return r;
    }
    const int a = format_.widths().angle_w;
    const std::uint64_t mask = format_.widths().angle_mask();
    const std::uint64_t word = get_7bit(frame_, 1, format_.vector_data_bytes());
    r.kind = RequestKind::vector;
    r.vector = {static_cast<std::uint32_t>(word & mask),
                static_cast<std::uint32_t>((word >> a) & mask),
                static_cast<std::uint32_t>((word >> (2 * a)) & mask),
                static_cast<std::uint32_t>((word >> (3 * a)) & mask)};
    return r;
}

std::string hex_bytes(const Bytes& bytes) {
    std::string text;
    for (const std::uint8_t b : bytes) {
        char hex[4];
        std::snprintf(hex, sizeof hex, "%02x", b);
        if (!text.empty()) text += ' ';
        text += hex;
    }
    return text;
}

}  // namespace polardot::uart
