// SPDX-License-Identifier: Apache-2.0
// The UART frames (sim/uart/frames.hpp) against docs/formats.md, "The UART
// frames (the boards)": its examples, the sizes, round trips of both sides
// at several width sets, and what the decoders make of bytes that are not
// a frame (stray bytes, a frame cut short, a bad check byte).
#include <catch2/catch.hpp>

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "uart/frames.hpp"

using namespace polardot;
using uart::Bytes;

namespace {

// CRC-7 written again: the remainder of the message, followed by 7 zero
// bits, divided by x^7 + x^3 + 1 (0x89 with its top term), bit by bit.
std::uint8_t reference_crc7(const Bytes& message) {
    std::vector<int> bits;
    for (const std::uint8_t b : message) {
        for (int i = 7; i >= 0; --i) bits.push_back((b >> i) & 1);
    }
    bits.insert(bits.end(), 7, 0);
    const int poly[8] = {1, 0, 0, 0, 1, 0, 0, 1};  // x^7 + x^3 + 1, top term first
    for (std::size_t i = 0; i + 7 < bits.size(); ++i) {
        if (bits[i] == 0) continue;
        for (int j = 0; j < 8; ++j) bits[i + static_cast<std::size_t>(j)] ^= poly[j];
    }
    int crc = 0;
    for (std::size_t i = bits.size() - 7; i < bits.size(); ++i) crc = (crc << 1) | bits[i];
    return static_cast<std::uint8_t>(crc);
}

template <class Decoder>
auto feed_all(Decoder& d, const Bytes& bytes) {
    std::vector<std::decay_t<decltype(*d.feed(0))>> out;
    for (const std::uint8_t b : bytes) {
        if (auto r = d.feed(b)) out.push_back(*r);
    }
    return out;
}

const std::vector<Widths> kWidthSets = {{4, 4},   {4, 16},  {5, 6},   {7, 12}, {8, 8},
                                        {12, 12}, {13, 13}, {12, 16}, {16, 4}, {16, 16}};

}  // namespace

TEST_CASE("frames: CRC-7 of \"123456789\" is 0x75 and agrees with long division", "[uart]") {
    const Bytes check{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    CHECK(uart::crc7(check) == 0x75);
    CHECK(reference_crc7(check) == 0x75);
    std::mt19937 rng(7);
    for (int n = 0; n < 200; ++n) {
        Bytes message(static_cast<std::size_t>(n % 14));
        for (auto& b : message) b = static_cast<std::uint8_t>(rng());
        CAPTURE(uart::hex_bytes(message));
        CHECK(uart::crc7(message) == reference_crc7(message));
    }
}

TEST_CASE("frames: the example vector frame of docs/formats.md", "[uart]") {
    const uart::FrameFormat f(Widths{12, 12});
    const Bytes frame = uart::encode_vector(f, 5, AngleVector{0, 1024, 512, 2048});
    CHECK(uart::hex_bytes(frame) == "85 00 00 00 02 20 00 20 7f");
    uart::RequestDecoder d(f);
    const auto got = feed_all(d, frame);
    REQUIRE(got.size() == 1);
    CHECK(got[0].kind == uart::RequestKind::vector);
    CHECK(got[0].seq == 5);
    CHECK(got[0].vector == AngleVector{0, 1024, 512, 2048});
}

TEST_CASE("frames: the example result frame of docs/formats.md", "[uart]") {
    const uart::FrameFormat f(Widths{12, 12});
    const Bytes frame = uart::encode_result(f, 5, 0);
    CHECK(uart::hex_bytes(frame) == "85 00 00 5f");
    uart::ReplyDecoder d(f);
    const auto got = feed_all(d, frame);
    REQUIRE(got.size() == 1);
    CHECK(got[0].kind == uart::ReplyKind::result);
    CHECK(got[0].seq == 5);
    CHECK(got[0].dot == 0);
}

TEST_CASE("frames: sizes follow the widths", "[uart]") {
    CHECK(uart::FrameFormat(Widths{12, 12}).vector_bytes() == 9);
    CHECK(uart::FrameFormat(Widths{12, 12}).result_bytes() == 4);
    CHECK(uart::FrameFormat(Widths{4, 4}).vector_bytes() == 2 + 3);     // 16 bits
    CHECK(uart::FrameFormat(Widths{4, 4}).result_bytes() == 2 + 1);     // 6 bits
    CHECK(uart::FrameFormat(Widths{16, 16}).vector_bytes() == 2 + 10);  // 64 bits
    CHECK(uart::FrameFormat(Widths{16, 16}).result_bytes() == 2 + 3);   // 18 bits
    CHECK(uart::FrameFormat(Widths{7, 5}).vector_bytes() == 2 + 4);     // 28 bits
    CHECK(uart::FrameFormat(Widths{7, 5}).result_bytes() == 2 + 1);     // 7 bits
    CHECK_THROWS_AS(uart::FrameFormat(Widths{3, 12}), std::invalid_argument);
    CHECK_THROWS_AS(uart::FrameFormat(Widths{12, 17}), std::invalid_argument);
}

TEST_CASE("frames: every frame round-trips at widths 4..16", "[uart]") {
    std::mt19937_64 rng(11);
    for (const Widths& w : kWidthSets) {
        CAPTURE(w.angle_w, w.cos_w);
        const uart::FrameFormat f(w);
        const std::int32_t half = std::int32_t{1} << (w.cos_w + 1);  // the result's range
        const std::uint32_t top = w.angle_mask();
        std::vector<AngleVector> vectors = {{0, 0, 0, 0}, {top, top, top, top}, {top, 0, top, 0}};
        std::vector<std::int32_t> dots = {0, 1, -1, half - 1, -half};
        for (int i = 0; i < 50; ++i) {
            const std::uint64_t r = rng();
            vectors.push_back({static_cast<std::uint32_t>(r) & top,
                               static_cast<std::uint32_t>(r >> 16) & top,
                               static_cast<std::uint32_t>(r >> 32) & top,
                               static_cast<std::uint32_t>(r >> 48) & top});
            dots.push_back(static_cast<std::int32_t>(rng() % std::uint64_t(2 * half)) - half);
        }
        uart::RequestDecoder board(f);
        uart::ReplyDecoder host(f);
        for (std::size_t i = 0; i < vectors.size(); ++i) {
            const int seq = static_cast<int>(i % 64);
            const Bytes vf = uart::encode_vector(f, seq, vectors[i]);
            REQUIRE(static_cast<int>(vf.size()) == f.vector_bytes());
            for (std::size_t k = 1; k < vf.size(); ++k) REQUIRE((vf[k] & 0x80) == 0);
            const auto req = feed_all(board, vf);
            REQUIRE(req.size() == 1);
            CHECK(req[0].kind == uart::RequestKind::vector);
            CHECK(req[0].seq == seq);
            CHECK(req[0].vector == vectors[i]);
        }
        for (std::size_t i = 0; i < dots.size(); ++i) {
            const int seq = static_cast<int>((i * 7) % 64);
            const Bytes rf = uart::encode_result(f, seq, dots[i]);
            REQUIRE(static_cast<int>(rf.size()) == f.result_bytes());
            const auto rep = feed_all(host, rf);
            REQUIRE(rep.size() == 1);
            CHECK(rep[0].kind == uart::ReplyKind::result);
            CHECK(rep[0].seq == seq);
            CHECK(rep[0].dot == dots[i]);
        }
    }
}

TEST_CASE("frames: queries, notices and status replies round-trip", "[uart]") {
    const uart::FrameFormat f(Widths{12, 12});
    uart::RequestDecoder board(f);
    const auto q = feed_all(board, uart::encode_query(63));
    REQUIRE(q.size() == 1);
    CHECK(q[0].kind == uart::RequestKind::query);
    CHECK(q[0].seq == 63);
    CHECK(uart::encode_query(63).size() == 2);

    uart::ReplyDecoder host(f);
    for (const auto code : {uart::Notice::bad_check, uart::Notice::short_frame,
                            uart::Notice::framing, uart::Notice::overflow}) {
        const Bytes nf = uart::encode_notice(17, code);
        CHECK(nf.size() == 3);
        const auto n = feed_all(host, nf);
        REQUIRE(n.size() == 1);
        CHECK(n[0].kind == uart::ReplyKind::notice);
        CHECK(n[0].seq == 17);
        CHECK(n[0].code == static_cast<int>(code));
    }
    const uart::BoardCounters c{1, 127, 128, 16383, 9000};
    const Bytes sf = uart::encode_status(40, c);
    CHECK(sf.size() == 13);
    CHECK(sf[1] == 0);
    CHECK(uart::hex_bytes(uart::Bytes(sf.begin() + 2, sf.begin() + 8)) ==
          "01 00 7f 00 00 01");  // 1, 127, 128: low 7 bits first
    const auto s = feed_all(host, sf);
    REQUIRE(s.size() == 1);
    CHECK(s[0].kind == uart::ReplyKind::status);
    CHECK(s[0].seq == 40);
    CHECK(s[0].counters == c);
}

TEST_CASE("frames: the reply decoder resynchronizes on a byte with the top bit set", "[uart]") {
    const uart::FrameFormat f(Widths{12, 12});
    uart::ReplyDecoder d(f);
    const Bytes good = uart::encode_result(f, 9, -4096);
    Bytes stream{0x12, 0x7f};                               // two stray bytes
    stream.insert(stream.end(), {0x85, 0x00});              // a result cut short
    stream.insert(stream.end(), good.begin(), good.end());  // a whole result
    Bytes bad = uart::encode_result(f, 3, 77);
    bad.back() ^= 0x01;  // a bad check byte
    stream.insert(stream.end(), bad.begin(), bad.end());
    stream.insert(stream.end(), {0xc4, 0x09, 0x00});  // unknown notice code 9
    Bytes notice = uart::encode_notice(4, uart::Notice::overflow);
    stream.insert(stream.end(), notice.begin(), notice.end());
    const auto got = feed_all(d, stream);
    REQUIRE(got.size() == 7);
    CHECK(got[0].kind == uart::ReplyKind::stray_byte);
    CHECK(got[1].kind == uart::ReplyKind::stray_byte);
    CHECK(got[2].kind == uart::ReplyKind::short_frame);
    CHECK(got[2].seq == 5);
    CHECK(uart::hex_bytes(got[2].bytes) == "85 00");
    CHECK(got[3].kind == uart::ReplyKind::result);
    CHECK(got[3].dot == -4096);
    CHECK(got[4].kind == uart::ReplyKind::bad_check);
    CHECK(got[4].seq == 3);
    CHECK(got[5].kind == uart::ReplyKind::bad_check);  // c4 09 00: 00 is not its check byte
    CHECK(got[6].kind == uart::ReplyKind::notice);
    CHECK(got[6].code == 4);
    CHECK_FALSE(d.in_frame());

    Bytes unknown{0xc4, 0x09};
    unknown.push_back(uart::crc7(unknown));
    const auto u = feed_all(d, unknown);
    REQUIRE(u.size() == 1);
    CHECK(u[0].kind == uart::ReplyKind::bad_code);
    CHECK(uart::is_corrupt(u[0].kind));
}

TEST_CASE("frames: a result that is not sign-extended is refused", "[uart]") {
    const uart::FrameFormat f(Widths{12, 13});  // 15 bits in 3 bytes: 6 bits of sign extension
    CHECK(f.result_bytes() == 5);
    Bytes frame{0x80, 0x00, 0x00, 0x10};  // bit 18: outside the 15 bits, not their sign
    frame.push_back(uart::crc7(frame));
    uart::ReplyDecoder d(f);
    const auto got = feed_all(d, frame);
    REQUIRE(got.size() == 1);
    CHECK(got[0].kind == uart::ReplyKind::bad_value);
    const auto ok = feed_all(d, uart::encode_result(f, 0, -16384));
    REQUIRE(ok.size() == 1);
    CHECK(ok[0].kind == uart::ReplyKind::result);
    CHECK(ok[0].dot == -16384);
}

TEST_CASE("frames: the request decoder drops short, garbled and stray bytes", "[uart]") {
    const uart::FrameFormat f(Widths{12, 12});
    uart::RequestDecoder d(f);
    Bytes v = uart::encode_vector(f, 21, AngleVector{1, 2, 3, 4});
    Bytes stream{0x33};                                     // stray
    stream.insert(stream.end(), v.begin(), v.begin() + 4);  // cut short by the next header
    Bytes garbled = v;
    garbled[3] ^= 0x01;
    stream.insert(stream.end(), garbled.begin(), garbled.end());
    stream.insert(stream.end(), v.begin(), v.end());
    const auto got = feed_all(d, stream);
    REQUIRE(got.size() == 4);
    CHECK(got[0].kind == uart::RequestKind::stray_byte);
    CHECK(got[1].kind == uart::RequestKind::short_frame);
    CHECK(got[1].seq == 21);
    CHECK(got[2].kind == uart::RequestKind::bad_check);
    CHECK(got[2].seq == 21);
    CHECK(got[3].kind == uart::RequestKind::vector);
    CHECK(got[3].vector == AngleVector{1, 2, 3, 4});
}
