// SPDX-License-Identifier: Apache-2.0
// The video board's checks without the RTL (sim/video/beam_check.hpp,
// frame_compare.hpp): a beam generated here from the contract's rules, on
// a small raster, passes; the same beam with one fault (a sync a clock
// late, a data enable a clock long, colour in the blanking, a missing,
// doubled or early frame_done, values that move, an underflow) fails with a
// message naming the clock and the position.  So a pass of
// polardot-video-sim means the checks looked.
#include <catch2/catch.hpp>

#include <functional>
#include <string>
#include <vector>

#include "polardot/video.hpp"
#include "video/beam_check.hpp"
#include "video/frame_compare.hpp"

using namespace polardot;
using namespace polardot::sim;

namespace {

// 8 x 4 shown; lines of 8 + 2 + 3 + 1 = 14 clocks (hsync at x = 10, 11, 12),
// frames of 4 + 1 + 2 + 1 = 8 lines (vsync on lines 5 and 6): 112 clocks.
VideoTiming small_timing() {
    VideoTiming t;
    t.h_active = 8;
    t.h_front = 2;
    t.h_sync = 3;
    t.h_back = 1;
    t.v_active = 4;
    t.v_front = 1;
    t.v_sync = 2;
    t.v_back = 1;
    return t;
}

constexpr std::uint64_t kFrame = 112;
constexpr std::uint64_t kLastPixel = 3 * 14 + 7;  // (7, 3)
constexpr std::uint64_t kPrelude = 44;            // from (12, 4): in the blanking

Rgb4 picture(std::uint64_t f, int x, int y) {
    return Rgb4{static_cast<std::uint8_t>((x + f) & 15U), static_cast<std::uint8_t>(y & 15),
                static_cast<std::uint8_t>((x ^ y) & 15)};
}

// The pins of clock k (k = 0 the first after reset) of a beam that starts
// kPrelude clocks before frame 0; frame_done two clocks after each frame's
// last pixel, with frame_n f, crc 0x1000 + f, light (341, f).
VideoPins beam_pins(std::uint64_t k) {
    const VideoTiming t = small_timing();
    VideoPins p;
    const bool before = k < kPrelude;
    const std::uint64_t offset = before ? kFrame - (kPrelude - k) : k - kPrelude;
    const std::uint64_t f = before ? 0 : offset / kFrame, in = offset % kFrame;
    const int x = static_cast<int>(in % 14), y = static_cast<int>(in / 14);
    p.de = !before && t.de(x, y);
    p.hsync_n = !t.hsync(x);
    p.vsync_n = !t.vsync(y);
    if (p.de) {
        const Rgb4 c = picture(f, x, y);
        p.r = c.r;
        p.g = c.g;
        p.b = c.b;
    }
    if (!before) {
        // The values of the last frame whose pulse has passed.
        const std::uint64_t pulse = kLastPixel + 2;
        const bool passed = offset >= pulse;
        const std::uint64_t shown = offset >= pulse ? (offset - pulse) / kFrame : 0;
        if (passed) {
            p.frame_n = static_cast<std::uint32_t>(shown);
            p.crc = 0x1000U + static_cast<std::uint32_t>(shown);
            p.alpha_l = 341;
            p.beta_l = static_cast<std::uint32_t>(shown);
        }
        p.frame_done = in == pulse;
    }
    return p;
}

using Fault = std::function<void(std::uint64_t, VideoPins&)>;

// `frames` whole frames after the prelude through a checker, one fault applied.
BeamChecker run_beam(std::uint64_t frames, const Fault& fault = {}) {
    BeamChecker beam(small_timing(), 0, 20);
    for (std::uint64_t k = 0; k < kPrelude + frames * kFrame; ++k) {
        VideoPins p = beam_pins(k);
        if (fault) fault(k, p);
        beam.clock(p);
    }
    return beam;
}

std::string all(const BeamChecker& b) {
    std::string s;
    for (const std::string& m : b.messages()) s += m + "\n";
    return s;
}

// The clock of (x, y) of frame f.
std::uint64_t at(std::uint64_t f, int x, int y) {
    return kPrelude + f * kFrame + static_cast<std::uint64_t>(y) * 14 +
           static_cast<std::uint64_t>(x);
}

}  // namespace

TEST_CASE("a beam by the contract passes: frames, pulses, every line counted", "[video]") {
    BeamChecker b = run_beam(3);
    INFO(all(b));
    CHECK(b.passed());
    CHECK(b.locked());
    CHECK(b.frames_checked(3));
    CHECK_FALSE(b.frames_checked(4));
    CHECK(b.stats().prelude == kPrelude);
    CHECK(b.stats().checked_clocks == kPrelude + 3 * kFrame);
    CHECK(b.stats().lines == 24);  // 3 frames of 8 lines
    CHECK(b.stats().frames == 3);
    CHECK(b.stats().timing_errors == 0);
    REQUIRE(b.frames().size() == 3);
    for (std::uint64_t f = 0; f < 3; ++f) {
        const CapturedFrame& c = b.frames()[f];
        CHECK(c.index == f);
        REQUIRE(c.pixels.size() == 32);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 8; ++x) CHECK(c.pixels[y * 8 + x] == picture(f, x, y));
    }
    REQUIRE(b.dones().size() == 3);
    for (std::uint64_t f = 0; f < 3; ++f) {
        CHECK(b.dones()[f].index == f);
        CHECK(b.dones()[f].clock == at(f, 7, 3) + 2);
        CHECK(b.dones()[f].crc == 0x1000U + f);
        CHECK(b.dones()[f].beta_l == f);
    }
}

TEST_CASE("hsync a clock late on one line: two errors at its edges", "[video]") {
    // Line 1 of frame 0: low at x = 11, 12, 13 instead of 10, 11, 12.
    BeamChecker b = run_beam(2, [](std::uint64_t k, VideoPins& p) {
        if (k == at(0, 10, 1)) p.hsync_n = true;
        if (k == at(0, 13, 1)) p.hsync_n = false;
    });
    CHECK_FALSE(b.passed());
    CHECK(b.stats().timing_errors == 2);
    const std::string m = all(b);
    CHECK_THAT(m, Catch::Contains("(frame 0, x 10, y 1): hsync_no 1 (want 0)"));
    CHECK_THAT(m, Catch::Contains("(frame 0, x 13, y 1): hsync_no 0 (want 1)"));
}

TEST_CASE("de a clock long, vsync inverted, colour in the blanking: each found", "[video]") {
    BeamChecker de = run_beam(1, [](std::uint64_t k, VideoPins& p) {
        if (k == at(0, 8, 2)) p.de = true;
    });
    CHECK(de.stats().timing_errors == 1);
    CHECK_THAT(all(de), Catch::Contains("(frame 0, x 8, y 2): de 1 (want 0)"));

    BeamChecker vs = run_beam(1, [](std::uint64_t, VideoPins& p) { p.vsync_n = !p.vsync_n; });
    CHECK(vs.stats().timing_errors == vs.stats().checked_clocks);
    CHECK_THAT(all(vs), Catch::Contains("vsync_no"));

    BeamChecker colour = run_beam(1, [](std::uint64_t k, VideoPins& p) {
        if (k == at(0, 9, 0)) p.g = 3;
    });
    CHECK(colour.stats().timing_errors == 1);
    CHECK_THAT(all(colour),
               Catch::Contains("(frame 0, x 9, y 0): r, g, b 0, 3, 0 while de is low"));
}

TEST_CASE("the clocks before frame 0 are checked at their positions", "[video]") {
    // Clock 0 is (12, 4) of the frame before, clock 12 is (10, 5): hsync is
    // low there, so high is an error.
    BeamChecker b = run_beam(1, [](std::uint64_t k, VideoPins& p) {
        if (k == 12) p.hsync_n = true;
    });
    CHECK(b.stats().timing_errors == 1);
    CHECK_THAT(all(b), Catch::Contains("clock 12 (frame -1, x 10, y 5): hsync_no 1 (want 0)"));
}

TEST_CASE("frame_done: missing, doubled, early, or its values moving, each an error", "[video]") {
    BeamChecker missing = run_beam(2, [](std::uint64_t k, VideoPins& p) {
        if (k == at(0, 7, 3) + 2) p.frame_done = false;
    });
    CHECK(missing.stats().done_errors == 1);
    CHECK_THAT(all(missing), Catch::Contains("no frame_done for frame 0"));

    BeamChecker twice = run_beam(2, [](std::uint64_t k, VideoPins& p) {
        if (k == at(0, 7, 3) + 3) p.frame_done = true;
    });
    CHECK(twice.stats().done_errors >= 1);
    CHECK_THAT(all(twice), Catch::Contains("before the last pixel of frame 1"));

    BeamChecker early = run_beam(1, [](std::uint64_t k, VideoPins& p) {
        if (k == at(0, 7, 3)) p.frame_done = true;
        if (k == at(0, 7, 3) + 2) p.frame_done = false;
    });
    CHECK_FALSE(early.passed());
    CHECK_THAT(all(early), Catch::Contains("frame_done before the last pixel of frame 0"));

    BeamChecker moved = run_beam(2, [](std::uint64_t k, VideoPins& p) {
        if (k == at(1, 2, 1)) p.crc ^= 1;
    });
    CHECK(moved.stats().done_errors == 2);  // it moved, and moved back
    CHECK_THAT(all(moved), Catch::Contains("changed between two frame_done pulses"));
}

TEST_CASE("underflow fails the run; a beam without de gives up", "[video]") {
    BeamChecker u = run_beam(1, [](std::uint64_t k, VideoPins& p) { p.underflow = k >= 100; });
    CHECK_FALSE(u.passed());
    REQUIRE(u.stats().underflow_clock);
    CHECK(*u.stats().underflow_clock == 100);
    CHECK_THAT(all(u), Catch::Contains("underflow_o rose"));

    BeamChecker dark(small_timing(), 50);
    for (int k = 0; k < 60; ++k) dark.clock(VideoPins{});
    CHECK(dark.gave_up());
    CHECK_FALSE(dark.passed());
    CHECK_THAT(all(dark), Catch::Contains("de never rose"));
}

TEST_CASE("compare_frame names the first differing pixels with x, y and both values", "[video]") {
    VideoFrame want;
    want.n = 65537;                             // frame_n wraps at 2^16
    want.pixels.assign(307200, Rgb4{1, 2, 3});  // 640 x 480
    Crc32 c;
    for (const Rgb4& p : want.pixels) c.update(p);
    want.crc = c.value();
    want.light = VideoLight{341, 3592, 170, 3844};
    CapturedFrame got{7, want.pixels};
    got.pixels[5] = Rgb4{9, 2, 3};
    got.pixels[640 * 2 + 1] = Rgb4{1, 2, 4};
    const FrameCheck fc = compare_frame(got, want, 10);
    CHECK(fc.pixels == 307200U);
    CHECK(fc.differing == 2);
    REQUIRE(fc.first.size() == 2);
    CHECK(fc.first[0] == "(5, 0): board 9 2 3, model 1 2 3");
    CHECK(fc.first[1] == "(1, 2): board 1 2 4, model 1 2 3");
    CHECK(fc.captured_crc != want.crc);
    CHECK(compare_frame(got, want, 1).first.size() == 1);
    CHECK_FALSE(fc.passed());  // no frame_done yet

    FrameCheck ok = compare_frame(CapturedFrame{1, want.pixels}, want, 10);
    compare_done(ok, FrameDone{1, 99, 1, want.crc, 341, 3592}, want);
    CHECK(ok.done_problems.empty());
    CHECK(ok.passed());
    FrameCheck bad = compare_frame(CapturedFrame{1, want.pixels}, want, 10);
    compare_done(bad, FrameDone{1, 99, 2, want.crc ^ 1U, 341, 3600}, want);
    CHECK(bad.done_problems.size() == 3);
    CHECK_FALSE(bad.passed());
}

TEST_CASE("PNG names from a pattern, and levels x 17", "[video]") {
    CHECK(frame_file("out/f%04d.png", 3) == "out/f0003.png");
    CHECK(frame_file("%d.png", 12) == "12.png");
    CHECK(frame_file("x%%_%3d", 7) == "x%_  7");
    for (const char* bad : {"none.png", "%d%d.png", "%s.png", "f%", "%021d"}) {
        CAPTURE(bad);
        CHECK_THROWS_AS(check_frame_pattern(bad), std::invalid_argument);
    }
    const render::RgbImage img = frame_image({Rgb4{15, 1, 0}, Rgb4{8, 0, 15}}, 2, 1);
    CHECK(img.rgb == std::vector<std::uint8_t>{255, 17, 0, 136, 0, 255});
}
