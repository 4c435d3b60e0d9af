// SPDX-License-Identifier: Apache-2.0
// BeamChecker: the video board's pins, clock by clock, against the timing of
// docs/formats.md ("The timing: 640 x 480 at 60 Hz"), without a simulator:
// the caller hands it what the outputs show after each rising edge.
//
// The first clock with de high is (0, 0) of frame 0; from there every clock
// has a position (x, y) of frame f, and de, hsync and vsync (both active
// low on the pins) must be what that position says, on every line of every
// frame.  The clocks before it (the blanking the board starts in after
// reset) are checked once the origin is known, at the positions they had
// before it.  r, g and b are 0 wherever de is low; where it is high they
// are captured into frame f's picture.  frame_done must rise for one clock
// once per frame, after the frame's last active pixel and no later than the
// next frame's first; the four values beside it (frame_n, crc, alpha_l,
// beta_l) are kept and must hold until the next pulse.  underflow (sticky)
// must never rise.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "polardot/video.hpp"

namespace polardot::sim {

// What the core's outputs show in one clock (after its rising edge).
struct VideoPins {
    bool de = false, hsync_n = true, vsync_n = true;
    std::uint8_t r = 0, g = 0, b = 0;
    bool frame_done = false;
    std::uint32_t frame_n = 0, crc = 0, alpha_l = 0, beta_l = 0;
    bool underflow = false;
};

// A frame's picture, once its last active pixel has been shown.
struct CapturedFrame {
    std::uint64_t index = 0;
    std::vector<Rgb4> pixels;  // width x height, raster order
};

// frame_done's pulse for a frame, with the values beside it.
struct FrameDone {
    std::uint64_t index = 0;  // the frame whose last pixel preceded the pulse
    std::uint64_t clock = 0;
    std::uint32_t frame_n = 0, crc = 0, alpha_l = 0, beta_l = 0;
};

struct BeamStats {
    std::uint64_t clocks = 0;          // clocks seen
    std::uint64_t checked_clocks = 0;  // clocks whose timing was checked (the prelude once locked)
    std::uint64_t lines = 0;           // lines of frames 0, 1, ... whose every clock was checked
    std::uint64_t frames = 0;          // frames whose every clock was checked
    std::uint64_t prelude = 0;         // clocks before (0, 0) of frame 0
    std::uint64_t timing_errors = 0;  // clocks where de, hsync, vsync or a blank r, g, b were wrong
    std::uint64_t done_errors = 0;    // frame_done missing, extra, early, or its values moved
    std::optional<std::uint64_t> underflow_clock;  // the clock underflow rose in
};

class BeamChecker {
public:
    // max_prelude: clocks allowed before the first de (0: one frame's).
    explicit BeamChecker(const VideoTiming& timing = {}, std::uint64_t max_prelude = 0,
                         std::size_t keep_messages = 10);

    // One clock's outputs.
    void clock(const VideoPins& pins);

    // Frames whose pictures are complete and dones that arrived, in order,
    // taken by the caller.
    std::deque<CapturedFrame>& frames() { return frames_; }
    std::deque<FrameDone>& dones() { return dones_; }

    bool locked() const { return locked_; }
    // No first de within max_prelude clocks: nothing more will be checked.
    bool gave_up() const { return gave_up_; }
    // Frame f's pulse window has closed (its pulse came or is missing).
    bool done_window_closed(std::uint64_t frame) const;
    // Every clock of frames 0 .. n - 1 has been checked (n x h_total x
    // v_total clocks from frame 0's (0, 0)).
    bool frames_checked(std::uint64_t n) const;
    const BeamStats& stats() const { return stats_; }
    // The first errors, "clock C (frame F, x X, y Y): what" each.
    const std::vector<std::string>& messages() const { return messages_; }
    bool passed() const {
        return stats_.timing_errors == 0 && stats_.done_errors == 0 && !stats_.underflow_clock &&
               !gave_up_;
    }
    const VideoTiming& timing() const { return timing_; }

private:
    struct Position {
        std::uint64_t frame;
        int x, y;
    };
    Position position_of(std::uint64_t offset) const;  // clocks from (0, 0) of frame 0
    // in_frame: a clock of frame 0 or later (else of the prelude).
    void check_timing(std::uint64_t clock, const Position& at, const VideoPins& pins,
                      bool in_frame);
    void check_done(std::uint64_t clock, std::uint64_t offset, const VideoPins& pins);
    void capture(const Position& at, const VideoPins& pins);
    void lock(std::uint64_t clock);
    void note(std::uint64_t clock, const std::optional<Position>& at, const std::string& what);
    void note_done(std::uint64_t clock, const std::string& what);

    VideoTiming timing_;
    std::uint64_t frame_clocks_;
    std::uint64_t last_pixel_;  // offset of (h_active - 1, v_active - 1) in a frame
    std::uint64_t max_prelude_;
    std::size_t keep_;
    bool locked_ = false, gave_up_ = false;
    std::uint64_t origin_ = 0;        // the clock of frame 0's (0, 0)
    std::vector<VideoPins> prelude_;  // the clocks before it
    std::vector<Rgb4> picture_;       // the frame being shown
    std::uint64_t picture_frame_ = 0;
    std::uint64_t next_done_ = 0;  // the frame whose pulse comes next
    bool have_held_ = false;
    VideoPins held_;  // the values at the last pulse
    std::deque<CapturedFrame> frames_;
    std::deque<FrameDone> dones_;
    BeamStats stats_;
    std::vector<std::string> messages_;
};

}  // namespace polardot::sim
