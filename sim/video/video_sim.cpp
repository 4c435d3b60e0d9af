// SPDX-License-Identifier: Apache-2.0
#include "video/video_sim.hpp"

#include <chrono>
#include <deque>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "Vvideo_board.h"
#include "Vvideo_hsync_late.h"
#include "harness/harness.hpp"

namespace polardot::sim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

template <class VModel>
VideoPins read_pins(const VModel& t) {
    VideoPins p;
    p.de = t.de_o != 0;
    p.hsync_n = t.hsync_no != 0;
    p.vsync_n = t.vsync_no != 0;
    p.r = static_cast<std::uint8_t>(t.r_o & 0xFU);
    p.g = static_cast<std::uint8_t>(t.g_o & 0xFU);
    p.b = static_cast<std::uint8_t>(t.b_o & 0xFU);
    p.frame_done = t.frame_done_o != 0;
    p.frame_n = t.frame_n_o;
    p.crc = t.crc_o;
    p.alpha_l = t.alpha_l_o;
    p.beta_l = t.beta_l_o;
    p.underflow = t.underflow_o != 0;
    return p;
}

// A plusarg "+name=path" must name a file that is there: the model would
// otherwise stop the process ($stop) on the missing table.
void check_plusargs(const std::vector<std::string>& plusargs) {
    for (const std::string& arg : plusargs) {
        const auto eq = arg.find('=');
        if (arg.empty() || arg[0] != '+' || eq == std::string::npos || eq == 1) {
            throw std::invalid_argument("--plusarg " + arg + ": give +name=value");
        }
        const std::string path = arg.substr(eq + 1);
        if (!std::filesystem::is_regular_file(path)) {
            throw std::runtime_error("--plusarg " + arg + ": no file " + path);
        }
    }
}

// The run's state: the checks made, the model's frames (their pixels
// dropped) waiting for their frame_done, the pulses waiting for their frame.
class Run {
public:
    Run(const VideoSimOptions& o, const VideoFrameSink& sink)
        : o_(o),
          sink_(sink),
          model_(o.tables_dir.empty() ? built_tables() : VideoFiles::in(o.tables_dir)) {}

    void take(BeamChecker& beam, VideoSimResult& r) {
        while (!beam.frames().empty()) {
            CapturedFrame got = std::move(beam.frames().front());
            beam.frames().pop_front();
            if (got.index < o_.frames) frame(got, r);
        }
        while (!beam.dones().empty()) {
            pending_.push_back(beam.dones().front());
            beam.dones().pop_front();
        }
        while (!pending_.empty() && pending_.front().index < r.frames.size()) {
            const FrameDone d = pending_.front();
            pending_.pop_front();
            compare_done(r.frames[d.index], d, models_[d.index]);
        }
    }

private:
    void frame(const CapturedFrame& got, VideoSimResult& r) {
        const Clock::time_point t0 = Clock::now();
        VideoFrame want = model_.frame(got.index);
        r.model_seconds += seconds_since(t0);
        FrameCheck check = compare_frame(got, want, o_.show);
        r.pixels += check.pixels;
        r.differing += check.differing;
        r.frames.push_back(std::move(check));
        if (sink_) sink_(got, want);
        want.pixels.clear();
        want.pixels.shrink_to_fit();
        models_.push_back(std::move(want));
    }

    const VideoSimOptions& o_;
    const VideoFrameSink& sink_;
    VideoModel model_;
    std::vector<VideoFrame> models_;
    std::deque<FrameDone> pending_;
};

}  // namespace

VideoFiles built_tables() {
    return {POLARDOT_VIDEO_LINE_FILE, POLARDOT_VIDEO_ASIN_FILE, POLARDOT_VIDEO_BUMP_FILE,
            POLARDOT_VIDEO_SPEC_FILE};
}

bool VideoSimResult::passed() const {
    if (timed_out || frames.size() != requested || beam.timing_errors || beam.done_errors ||
        beam.underflow_clock || gave_up)
        return false;
    for (const FrameCheck& f : frames)
        if (!f.passed()) return false;
    return true;
}

namespace {

// The frames through one Verilated build.
template <class VModel>
VideoSimResult run_build(const VideoSimOptions& o, const VideoFrameSink& on_frame) {
    Run run(o, on_frame);
    Harness<VModel> h(!o.vcd.empty(), "", o.plusargs);
    // The harness counts the reset's clocks too: the window is after it.
    const auto reset = static_cast<std::uint64_t>(o.reset_clocks);
    if (!o.vcd.empty()) h.open_trace(o.vcd, {o.trace_from + reset, o.trace_to + reset});
    VModel& t = h.top();
    t.rst_ni = 0;
    for (int i = 0; i < o.reset_clocks; ++i) h.tick();
    t.rst_ni = 1;

    VideoSimResult r;
    r.design = o.design;
    r.requested = o.frames;
    const VideoTiming timing;
    BeamChecker beam(timing, 0, o.show);
    // The blanking before frame 0, the frames, and the last one's pulse.
    const std::uint64_t limit = (o.frames + 2) * timing.frame_clocks();
    const Clock::time_point t0 = Clock::now();
    double outside = 0;  // seconds spent on the model and the sink
    while (r.clocks < limit) {
        h.tick();
        ++r.clocks;
        beam.clock(read_pins(t));
        if (!beam.frames().empty() || !beam.dones().empty()) {
            const Clock::time_point s = Clock::now();
            run.take(beam, r);
            outside += seconds_since(s);
        }
        if (beam.gave_up()) break;
        // Through the last frame's blanking: its pulse, and its values held.
        if (beam.frames_checked(o.frames)) break;
    }
    run.take(beam, r);
    r.sim_seconds = seconds_since(t0) - outside;
    if (!o.vcd.empty()) h.close_trace();
    r.timed_out = r.frames.size() < o.frames || !beam.frames_checked(o.frames);
    r.beam = beam.stats();
    r.messages = beam.messages();
    r.gave_up = beam.gave_up();
    return r;
}

}  // namespace

const std::vector<std::string>& video_designs() {
    static const std::vector<std::string> names{"board", "hsync-late"};
    return names;
}

VideoSimResult run_video_sim(const VideoSimOptions& o, const VideoFrameSink& on_frame) {
    if (o.frames < 1) throw std::invalid_argument("at least one frame");
    check_plusargs(o.plusargs);
    if (o.design == "board") return run_build<Vvideo_board>(o, on_frame);
    if (o.design == "hsync-late") return run_build<Vvideo_hsync_late>(o, on_frame);
    throw std::invalid_argument("unknown design '" + o.design + "' (board or hsync-late)");
}

}  // namespace polardot::sim
