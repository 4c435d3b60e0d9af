// SPDX-License-Identifier: Apache-2.0
// polardot-video-sim's run: the core polardot_video_board Verilated
// (rtl/polardot_video_board.v, docs/formats.md "The video board"), N frames
// from reset, its pins checked every clock by BeamChecker, each frame's
// pixels and its frame_done values against VideoModel's frame n.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "polardot/video.hpp"
#include "video/beam_check.hpp"
#include "video/frame_compare.hpp"

namespace polardot::sim {

struct VideoSimOptions {
    std::uint64_t frames = 2;
    // The Verilated build (video_designs()): "board", the core as rtl/ has
    // it; "hsync-late", the same core with H_FRONT 17 and H_BACK 47
    // (hsync one clock late, every pixel the same): a design fault the
    // timing check must catch.
    std::string design = "board";
    // The model's tables: "" the files the design was built with
    // (built_tables()), else the four of VideoFiles::in(tables_dir); the
    // design loads the files it was built with unless a plusarg says
    // otherwise.
    std::string tables_dir;
    // Passed to the Verilated model: "+polardot_bump=FILE" and the like
    // load another table into the design (fault injection: the model keeps
    // the contract's).
    std::vector<std::string> plusargs;
    std::size_t show = 10;  // differing pixels and errors described
    std::string vcd;        // "": no waveform; else clocks [trace_from, trace_to) after reset
    std::uint64_t trace_from = 35900, trace_to = 37000;
    int reset_clocks = 8;
};

struct VideoSimResult {
    std::vector<FrameCheck> frames;  // one per frame run, in order
    BeamStats beam;
    std::vector<std::string> messages;  // the checker's first errors
    std::uint64_t clocks = 0;           // after reset
    std::uint64_t pixels = 0, differing = 0;
    double sim_seconds = 0;       // the Verilated model's clocks alone
    double model_seconds = 0;     // VideoModel's frames
    std::string design;           // the build run
    std::uint64_t requested = 0;  // frames asked for
    bool timed_out = false;       // the run ended before every frame was checked
    bool gave_up = false;         // no frame started (de never rose)
    bool passed() const;
};

// Called once per frame, in order, after it was compared (the board's
// picture and the model's frame).
using VideoFrameSink = std::function<void(const CapturedFrame&, const VideoFrame&)>;

// Throws std::runtime_error for tables that cannot be read.
VideoSimResult run_video_sim(const VideoSimOptions& options, const VideoFrameSink& on_frame = {});

// The names of the builds, "board" first.
const std::vector<std::string>& video_designs();

// The tables the Verilated model was built with (its LINE_FILE, ASIN_FILE,
// BUMP_FILE and SPEC_FILE: rtl/blocks.json's, absolute); the model's
// unless VideoSimOptions::tables_dir is given.
VideoFiles built_tables();

}  // namespace polardot::sim
