// SPDX-License-Identifier: Apache-2.0
#include "video/beam_check.hpp"

#include <string>

namespace polardot::sim {

namespace {

std::string bit(bool b) {
    return b ? "1" : "0";
}

// "de 0 (want 1)" when they differ, else "".
std::string differs(const char* name, bool got, bool want) {
    if (got == want) return "";
    return std::string(name) + " " + bit(got) + " (want " + bit(want) + ")";
}

void append(std::string& list, const std::string& item) {
    if (item.empty()) return;
    if (!list.empty()) list += ", ";
    list += item;
}

bool same_values(const VideoPins& a, const VideoPins& b) {
    return a.frame_n == b.frame_n && a.crc == b.crc && a.alpha_l == b.alpha_l &&
           a.beta_l == b.beta_l;
}

}  // namespace

BeamChecker::BeamChecker(const VideoTiming& timing, std::uint64_t max_prelude,
                         std::size_t keep_messages)
    : timing_(timing),
      frame_clocks_(timing.frame_clocks()),
      last_pixel_(static_cast<std::uint64_t>(timing.v_active - 1) * timing.h_total() +
                  static_cast<std::uint64_t>(timing.h_active - 1)),
      max_prelude_(max_prelude ? max_prelude : timing.frame_clocks()),
      keep_(keep_messages) {}

BeamChecker::Position BeamChecker::position_of(std::uint64_t offset) const {
    const std::uint64_t in_frame = offset % frame_clocks_;
    const auto h = static_cast<std::uint64_t>(timing_.h_total());
    return {offset / frame_clocks_, static_cast<int>(in_frame % h), static_cast<int>(in_frame / h)};
}

void BeamChecker::note(std::uint64_t clock, const std::optional<Position>& at,
                       const std::string& what) {
    if (messages_.size() >= keep_) return;
    std::string where = "clock " + std::to_string(clock);
    if (at) {
        where += " (frame " + (locked_ && clock >= origin_ ? std::to_string(at->frame) : "-1") +
                 ", x " + std::to_string(at->x) + ", y " + std::to_string(at->y) + ")";
    }
    messages_.push_back(where + ": " + what);
}

void BeamChecker::note_done(std::uint64_t clock, const std::string& what) {
    ++stats_.done_errors;
    note(clock, std::nullopt, what);
}

void BeamChecker::clock(const VideoPins& pins) {
    const std::uint64_t c = stats_.clocks++;
    if (pins.underflow && !stats_.underflow_clock) {
        stats_.underflow_clock = c;
        note(c, locked_ ? std::optional<Position>(position_of(c - origin_)) : std::nullopt,
             "underflow_o rose: the beam needed a pixel that was not ready");
    }
    if (gave_up_) return;
    if (!locked_) {
        if (!pins.de) {
            if (pins.frame_done) note_done(c, "frame_done high before any frame was shown");
            prelude_.push_back(pins);
            if (prelude_.size() > max_prelude_) {
                gave_up_ = true;
                prelude_.clear();
                note(c, std::nullopt,
                     "de never rose in the " + std::to_string(max_prelude_) +
                         " clocks after reset: no frame started");
            }
            return;
        }
        lock(c);
    }
    const std::uint64_t offset = c - origin_;
    const Position at = position_of(offset);
    check_timing(c, at, pins, true);
    if (timing_.de(at.x, at.y)) capture(at, pins);
    check_done(c, offset, pins);
}

void BeamChecker::lock(std::uint64_t clock) {
    locked_ = true;
    origin_ = clock;
    stats_.prelude = prelude_.size();
    // The clocks before (0, 0) had the positions before it: the blanking
    // the board starts in, which the contract's counters run through too.
    const std::uint64_t n = prelude_.size();
    for (std::uint64_t k = 0; k < n; ++k) {
        const std::uint64_t back = (n - k) % frame_clocks_;
        Position at = position_of((frame_clocks_ - back) % frame_clocks_);
        check_timing(clock - n + k, at, prelude_[k], false);
    }
    prelude_.clear();
    prelude_.shrink_to_fit();
}

void BeamChecker::check_timing(std::uint64_t clock, const Position& at, const VideoPins& pins,
                               bool in_frame) {
    const bool de = timing_.de(at.x, at.y);
    std::string wrong;
    append(wrong, differs("de", pins.de, de));
    append(wrong, differs("hsync_no", pins.hsync_n, !timing_.hsync(at.x)));
    append(wrong, differs("vsync_no", pins.vsync_n, !timing_.vsync(at.y)));
    if (!pins.de && (pins.r | pins.g | pins.b) != 0) {
        append(wrong, "r, g, b " + std::to_string(pins.r) + ", " + std::to_string(pins.g) + ", " +
                          std::to_string(pins.b) + " while de is low (want 0)");
    }
    if (!wrong.empty()) {
        ++stats_.timing_errors;
        note(clock, at, wrong);
    }
    ++stats_.checked_clocks;
    if (in_frame && at.x == timing_.h_total() - 1) {
        ++stats_.lines;
        if (at.y == timing_.v_total() - 1) ++stats_.frames;
    }
}

void BeamChecker::capture(const Position& at, const VideoPins& pins) {
    const auto w = static_cast<std::size_t>(timing_.h_active);
    if (at.x == 0 && at.y == 0) {
        picture_.assign(w * static_cast<std::size_t>(timing_.v_active), Rgb4{});
        picture_frame_ = at.frame;
    }
    picture_[static_cast<std::size_t>(at.y) * w + static_cast<std::size_t>(at.x)] =
        Rgb4{pins.r, pins.g, pins.b};
    if (at.x == timing_.h_active - 1 && at.y == timing_.v_active - 1) {
        frames_.push_back(CapturedFrame{picture_frame_, std::move(picture_)});
        picture_.clear();
    }
}

bool BeamChecker::done_window_closed(std::uint64_t frame) const {
    if (next_done_ > frame) return true;
    if (!locked_) return false;
    return stats_.clocks - origin_ > (frame + 1) * frame_clocks_;
}

bool BeamChecker::frames_checked(std::uint64_t n) const {
    return locked_ && stats_.clocks - origin_ >= n * frame_clocks_;
}

void BeamChecker::check_done(std::uint64_t clock, std::uint64_t offset, const VideoPins& pins) {
    // Frame f's pulse belongs in (its last pixel, the next frame's first].
    while (offset > (next_done_ + 1) * frame_clocks_) {
        note_done(clock, "no frame_done for frame " + std::to_string(next_done_) +
                             " before frame " + std::to_string(next_done_ + 1) + " began");
        ++next_done_;
    }
    if (pins.frame_done) {
        if (offset <= next_done_ * frame_clocks_ + last_pixel_) {
            note_done(clock, "frame_done before the last pixel of frame " +
                                 std::to_string(next_done_) +
                                 (next_done_ ? " (a second pulse for the frame before?)" : ""));
            return;
        }
        dones_.push_back(
            FrameDone{next_done_, clock, pins.frame_n, pins.crc, pins.alpha_l, pins.beta_l});
        held_ = pins;
        have_held_ = true;
        ++next_done_;
        return;
    }
    if (have_held_ && !same_values(pins, held_)) {
        note_done(clock, "frame_n, crc, alpha_l or beta_l changed between two frame_done pulses");
        held_ = pins;  // one message per change
    }
}

}  // namespace polardot::sim
