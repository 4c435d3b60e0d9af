// SPDX-License-Identifier: Apache-2.0
// polardot-video-sim: the video board's core (rtl/polardot_video_board.v)
// Verilated and run from reset for N frames of 640 x 480, racing the beam:
// every clock's de, hsync and vsync against the contract's timing, every
// active pixel against polardot::VideoModel's frame n, and each frame's
// frame_done values (frame_n, CRC-32, light) against the model's
// (docs/formats.md, "The video board: the shader racing the beam").
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "polardot/json_writer.hpp"
#include "polardot/output_file.hpp"
#include "polardot/render/image.hpp"
#include "polardot/render/window.hpp"
#include "polardot/tool_cli.hpp"
#include "video/video_sim.hpp"

namespace {

using namespace polardot;
using polardot::sim::FrameCheck;
using polardot::sim::VideoSimResult;

constexpr const char* kProgram = "polardot-video-sim";

std::string hex32(std::uint32_t v) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%08x", static_cast<unsigned>(v));
    return text;
}

double per_second(double count, double seconds) {
    return seconds > 0 ? count / seconds : 0.0;
}

unsigned long long ull(std::uint64_t v) {
    return static_cast<unsigned long long>(v);
}

void print_frame(const FrameCheck& f) {
    std::fprintf(stderr,
                 "  frame %-13llu %llu pixels, %llu differing; model CRC %s, light (%u, %u)\n",
                 ull(f.index), ull(f.pixels), ull(f.differing), hex32(f.model_crc).c_str(),
                 f.light.alpha_l, f.light.beta_l);
    for (const std::string& d : f.first) std::fprintf(stderr, "    differs: %s\n", d.c_str());
    if (f.done) {
        std::fprintf(stderr,
                     "    frame_done        clock %llu: frame_n %u, crc %s, light (%u, %u)%s\n",
                     ull(f.done->clock), f.done->frame_n, hex32(f.done->crc).c_str(),
                     f.done->alpha_l, f.done->beta_l, f.done_problems.empty() ? ": equal" : "");
    } else {
        std::fprintf(stderr, "    frame_done        never came\n");
    }
    for (const std::string& p : f.done_problems)
        std::fprintf(stderr, "    differs: %s\n", p.c_str());
}

void print_summary(const VideoSimResult& r) {
    const sim::BeamStats& b = r.beam;
    std::fprintf(stderr,
                 "%s: polardot_video_board (%s), 640x480 racing the beam, %llu frame%s from reset\n"
                 "  clocks              %llu after reset (frame 0 began after %llu)\n"
                 "  timing              %llu clocks, %llu lines, %llu frames checked: %llu errors\n"
                 "  frame_done          %llu errors\n"
                 "  underflow           %s\n",
                 kProgram, r.design.c_str(), ull(r.requested), r.requested == 1 ? "" : "s",
                 ull(r.clocks), ull(b.prelude), ull(b.checked_clocks), ull(b.lines), ull(b.frames),
                 ull(b.timing_errors), ull(b.done_errors),
                 b.underflow_clock ? ("rose in clock " + std::to_string(*b.underflow_clock)).c_str()
                                   : "never");
    // Every frame of a short run; of a long one the first four, the last and
    // every one that failed.
    std::size_t quiet = 0;
    for (std::size_t i = 0; i < r.frames.size(); ++i) {
        const FrameCheck& f = r.frames[i];
        if (r.frames.size() <= 16 || i < 4 || i + 1 == r.frames.size() || !f.passed()) {
            print_frame(f);
        } else if (++quiet == 1) {
            std::fprintf(stderr, "  ...                 (the frames between passed, not shown)\n");
        }
    }
    for (const std::string& m : r.messages) std::fprintf(stderr, "  error: %s\n", m.c_str());
    std::fprintf(stderr,
                 "  pixels              %llu checked against the model, %llu differing\n"
                 "  simulation          %.2f s: %.3g clocks/s, %.2f frames/s (model %.2f s)\n",
                 ull(r.pixels), ull(r.differing), r.sim_seconds,
                 per_second(static_cast<double>(r.clocks), r.sim_seconds),
                 per_second(static_cast<double>(r.clocks) / 420000.0, r.sim_seconds),
                 r.model_seconds);
}

void write_summary_json(const std::string& path, const VideoSimResult& r) {
    OutputFile out(path);
    JsonWriter j(out.stream());
    j.begin_object();
    j.field("tool", kProgram);
    j.field("version", project_version());
    j.field("design", r.design);
    j.field("frames", r.requested);
    j.field("frames_compared", static_cast<std::uint64_t>(r.frames.size()));
    j.field("clocks", r.clocks);
    j.field("prelude_clocks", r.beam.prelude);
    j.field("timing_clocks", r.beam.checked_clocks);
    j.field("timing_lines", r.beam.lines);
    j.field("timing_frames", r.beam.frames);
    j.field("timing_errors", r.beam.timing_errors);
    j.field("frame_done_errors", r.beam.done_errors);
    j.field("underflow", r.beam.underflow_clock.has_value());
    j.field("pixels", r.pixels);
    j.field("differing_pixels", r.differing);
    j.key("crcs");
    j.begin_array();
    for (const FrameCheck& f : r.frames) {
        j.begin_object();
        j.field("frame", f.index);
        j.field("model_crc", static_cast<std::uint64_t>(f.model_crc));
        j.field("board_crc", f.done ? static_cast<std::uint64_t>(f.done->crc) : 0U);
        j.field("frame_done", f.done.has_value());
        j.field("alpha_l", static_cast<std::uint64_t>(f.light.alpha_l));
        j.field("beta_l", static_cast<std::uint64_t>(f.light.beta_l));
        j.field("differing_pixels", f.differing);
        j.field("passed", f.passed());
        j.end_object();
    }
    j.end_array();
    j.field("seconds", r.sim_seconds);
    j.field("clocks_per_second", per_second(static_cast<double>(r.clocks), r.sim_seconds));
    j.field("frames_per_second",
            per_second(static_cast<double>(r.clocks) / 420000.0, r.sim_seconds));
    j.field("passed", r.passed());
    j.end_object();
    out.stream() << '\n';
    out.commit();
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-video-sim: the video board's core (rtl/polardot_video_board.v) Verilated, N\n"
        "frames of 640x480 from reset, the shader racing the beam. Every clock's de, hsync and\n"
        "vsync are checked against the contract's timing, every active pixel against the model\n"
        "(polardot::VideoModel), and each frame's frame_done values (frame_n, CRC-32, light)\n"
        "against the model's (docs/formats.md, \"The video board\"). Exit 0: everything matched;\n"
        "1: a pixel, a CRC, the timing or a frame_done differed, or the beam underflowed;\n"
        "2: bad options, a table that cannot be read or a file that cannot be written."};
    sim::VideoSimOptions o;
    std::string out_dir, png_pattern, summary_json;
    bool window = false;
    double hold = 0.0;
    app.add_option("--design", o.design,
                   "the Verilated build: board (rtl/'s core), or hsync-late (the same with hsync a "
                   "clock late: a fault the timing check must catch)")
        ->capture_default_str()
        ->check(CLI::IsMember(sim::video_designs()));
    app.add_option("--frames", o.frames, "frames from reset")
        ->capture_default_str()
        ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{100000}));
    app.add_option("-o,--output-dir", out_dir, "write each frame as DIR/frame-NNNN.png");
    app.add_option("--png", png_pattern,
                   "write each frame as PATTERN with its number for %d (e.g. out/v%04d.png)");
    app.add_option("--summary-json", summary_json, "the summary as JSON");
    app.add_option("--tables", o.tables_dir,
                   "the directory of the model's tables (default: the files the design was "
                   "built with, " +
                       sim::built_tables().line + " and the like)");
    app.add_option("--plusarg", o.plusargs,
                   "pass +name=FILE to the Verilated design (e.g. +polardot_bump=FILE: the design "
                   "loads another table, the model keeps its own; fault injection)");
    app.add_option("--show", o.show, "differing pixels and errors described")
        ->capture_default_str();
    app.add_option("--vcd", o.vcd, "waveform of the clocks --trace-from to --trace-to after reset");
    app.add_option("--trace-from", o.trace_from, "first clock traced")->capture_default_str();
    app.add_option("--trace-to", o.trace_to, "clock after the last traced")->capture_default_str();
    app.add_flag("--window", window, "show the frames live in an SDL2 window");
    app.add_option("--window-hold", hold, "keep the last frame on screen this many seconds")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 3600.0));
    if (const int rc = parse_command_line(app, argc, argv, kProgram); rc >= 0) return rc;
    try {
        if (!png_pattern.empty()) sim::check_frame_pattern(png_pattern);
        if (!out_dir.empty()) std::filesystem::create_directories(out_dir);
        auto png_path = [&](std::uint64_t n) {
            std::vector<std::string> paths;
            if (!out_dir.empty()) paths.push_back(sim::frame_file(out_dir + "/frame-%04d.png", n));
            if (!png_pattern.empty()) paths.push_back(sim::frame_file(png_pattern, n));
            return paths;
        };
        for (std::uint64_t n = 0; n < o.frames; ++n)
            for (const std::string& p : png_path(n)) check_writable_target(p);
        for (const std::string* p : {&summary_json, &o.vcd})
            if (!p->empty()) check_writable_target(*p);
        std::unique_ptr<render::FrameWindow> view;
        if (window) view = std::make_unique<render::FrameWindow>(kProgram, 640, 480);
        const VideoSimResult r =
            sim::run_video_sim(o, [&](const sim::CapturedFrame& got, const VideoFrame&) {
                const render::RgbImage img = sim::frame_image(got.pixels, 640, 480);
                for (const std::string& p : png_path(got.index)) render::write_png(p, img);
                if (view) view->show(img);
            });
        print_summary(r);
        if (view) {
            std::fprintf(stderr, "  window              %.1f frames per second\n", view->fps());
            view->hold(hold);
        }
        if (!summary_json.empty()) write_summary_json(summary_json, r);
        if (!r.passed()) {
            std::fprintf(stderr,
                         "FAIL: %llu of %llu frames checked, %llu differing pixels, %llu "
                         "timing errors, %llu frame_done errors%s\n",
                         ull(r.frames.size()), ull(r.requested), ull(r.differing),
                         ull(r.beam.timing_errors), ull(r.beam.done_errors),
                         r.beam.underflow_clock ? ", underflow" : "");
            return 1;
        }
        std::fprintf(stderr, "PASS: %llu frames, %llu pixels, 0 differing, every CRC equal\n",
                     ull(r.frames.size()), ull(r.pixels));
    } catch (const std::exception& e) {
        std::cerr << kProgram << ": " << e.what() << '\n';
        return 2;
    }
    return 0;
}
