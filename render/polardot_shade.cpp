// SPDX-License-Identifier: Apache-2.0
// polardot-shade: a bump-mapped scene's G-buffer (polar normals and bump
// texel coordinates) streamed through the Verilated shader,
// rtl/polardot_shader.v; every pixel checked against the shader's golden
// model, the frames written as PNG and measured against double-precision
// Blinn (docs/shader.md).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>

#include "polardot/json_writer.hpp"
#include "polardot/output_file.hpp"
#include "polardot/render/image.hpp"
#include "polardot/render/shade.hpp"
#include "polardot/render/window.hpp"
#include "polardot/tool_cli.hpp"

namespace {

using namespace polardot::render;

// "out/torus.png", frame 3 of 10 -> "out/torus-0003.png"; one frame: the name itself.
std::string frame_path(const std::string& path, int frame, int frames) {
    if (frames == 1) return path;
    const std::filesystem::path p(path);
    char index[16];
    std::snprintf(index, sizeof index, "-%04d", frame);
    return (p.parent_path() / (p.stem().string() + index + p.extension().string())).string();
}

void write_summary_json(const std::string& path, const ShadeOptions& o, const ShadeResult& r) {
    polardot::OutputFile out(path);
    polardot::JsonWriter j(out.stream());
    j.begin_object();
    j.key("tool");
    j.string("polardot-shade");
    j.key("version");
    j.string(polardot::project_version());
    j.key("unit");
    j.string(polardot::shader_unit_name(o.unit));
    j.key("size");
    j.integer(static_cast<std::uint64_t>(o.size));
    j.key("frames");
    j.integer(static_cast<std::uint64_t>(r.frames));
    j.key("pixels");
    j.integer(r.pixels);
    j.key("differing_pixels");
    j.integer(r.differing_pixels);
    j.key("protocol_errors");
    j.integer(r.protocol_errors);
    j.key("clocks");
    j.integer(r.clocks);
    j.key("clocks_per_pixel");
    j.number(r.pixels ? static_cast<double>(r.clocks) / static_cast<double>(r.pixels) : 0.0);
    j.key("psnr_db");
    j.number(r.worst_psnr);
    j.key("worst_level");
    j.integer(static_cast<std::uint64_t>(r.worst_level));
    j.key("seconds");
    j.number(r.sim_seconds);
    j.key("pixels_per_second");
    j.number(r.sim_seconds > 0 ? static_cast<double>(r.pixels) / r.sim_seconds : 0.0);
    j.key("passed");
    j.boolean(r.passed());
    j.end_object();
    out.stream() << '\n';
    out.commit();
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-shade: a bump-mapped scene shaded by the Verilated shader (rtl/polardot_shader.v),\n"
        "one pixel a clock. Its G-buffer (the normals' polar angle codes, the bump texel coordinates)\n"
        "streams in; every pixel out is checked against the shader's golden model, and the frames\n"
        "are measured against double-precision Blinn (PSNR, worst pixel). Exit 0: every pixel\n"
        "matched; 1: a pixel differed; 2: bad options or a file that cannot be written."};
    ShadeOptions o;
    std::string scene_name = "torus", unit_name = "paper7";
    std::string output = "shade.png", reference, summary_json;
    bool window = false;
    double hold = 0.0;
    app.add_option("--scene", scene_name, "sphere, plane or torus")
        ->capture_default_str()
        ->check(CLI::IsMember({"sphere", "plane", "torus"}));
    app.add_option("--unit", unit_name,
                   "the dot-product unit: paper7 (eq. (7)), ikedo (the patent form), cartesian (1)")
        ->capture_default_str()
        ->check(CLI::IsMember({"paper7", "ikedo", "cartesian"}));
    app.add_option("--size", o.size, "frame width and height in pixels")
        ->capture_default_str()
        ->check(CLI::Range(8, 4096));
    app.add_option("--frames", o.frames, "frames, the light's azimuth turning by --orbit over them")
        ->capture_default_str()
        ->check(CLI::Range(1, 10000));
    app.add_option("--orbit", o.light_orbit, "degrees the light turns over all frames")
        ->capture_default_str();
    app.add_option("--light-alpha", o.light_alpha, "light elevation, degrees")
        ->capture_default_str();
    app.add_option("--light-beta", o.light_beta, "light azimuth of frame 0, degrees")
        ->capture_default_str();
    app.add_option("--shininess", o.exponent, "Blinn's exponent n (the specular table's)")
        ->capture_default_str()
        ->check(CLI::Range(1.0, 10000.0));
    app.add_option("--bump", o.bump_strength, "bump strength: angle codes per unit of slope")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 64.0));
    app.add_option("--stall-in", o.stall_in, "probability that the source offers no pixel")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 0.99));
    app.add_option("--stall-out", o.stall_out, "probability that the sink is not ready")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 0.99));
    app.add_option("--seed", o.seed, "seed of the stalls")->capture_default_str();
    app.add_option("-o,--output", output,
                   "the frame's PNG; with --frames N, NAME-0000.png ... beside it")
        ->capture_default_str();
    app.add_option("--reference", reference, "also write frame 0's double-precision Blinn PNG");
    app.add_option("--vcd", o.vcd, "waveform of the first --trace-to clocks");
    app.add_option("--trace-to", o.trace_to, "clocks traced")->capture_default_str();
    app.add_option("--summary-json", summary_json, "the summary as JSON (docs/formats.md)");
    app.add_flag("--window", window, "show the frames live in an SDL2 window");
    app.add_option("--window-hold", hold, "keep the last frame on screen this many seconds")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 3600.0));
    if (const int rc = polardot::parse_command_line(app, argc, argv, "polardot-shade"); rc >= 0) {
        return rc;
    }
    const std::map<std::string, Scene> scenes{
        {"sphere", Scene::sphere}, {"plane", Scene::plane}, {"torus", Scene::torus}};
    o.scene = scenes.at(scene_name);
    try {
        o.unit = polardot::shader_unit_from_name(unit_name);
        for (int f = 0; f < o.frames; ++f) polardot::check_writable_target(frame_path(output, f, o.frames));
        for (const std::string* p : {&reference, &summary_json, &o.vcd})
            if (!p->empty()) polardot::check_writable_target(*p);
        std::unique_ptr<FrameWindow> view;
        if (window) view = std::make_unique<FrameWindow>("polardot-shade", o.size, o.size);
        const ShadeResult r = shade(o, [&](const ShadeFrame& f) {
            write_png(frame_path(output, f.index, o.frames), f.rtl);
            if (f.index == 0 && !reference.empty()) write_png(reference, f.reference);
            if (view) view->show(f.rtl);
        });
        const double pixels = static_cast<double>(r.pixels);
        const double rate = r.sim_seconds > 0 ? pixels / r.sim_seconds : 0.0;
        std::fprintf(stderr,
                     "polardot-shade: %s, %dx%d, %d frame%s, unit %s\n"
                     "  pixels              %llu through the RTL, each checked against the model\n"
                     "  differing pixels    %llu\n"
                     "  clocks per pixel    %.3f\n"
                     "  PSNR vs double      %.2f dB (worst frame)\n"
                     "  worst pixel error   %d of 255\n"
                     "  pixels per second   %.3g (%.2f s)\n",
                     scene_name.c_str(), o.size, o.size, r.frames, r.frames == 1 ? "" : "s",
                     unit_name.c_str(), static_cast<unsigned long long>(r.pixels),
                     static_cast<unsigned long long>(r.differing_pixels),
                     r.pixels ? static_cast<double>(r.clocks) / pixels : 0.0, r.worst_psnr,
                     r.worst_level, rate, r.sim_seconds);
        if (view) {
            std::fprintf(stderr, "  window              %.1f frames per second\n", view->fps());
            view->hold(hold);
        }
        if (!summary_json.empty()) write_summary_json(summary_json, o, r);
        if (r.protocol_errors) {
            std::fprintf(stderr, "FAIL: %llu protocol errors: %s\n",
                         static_cast<unsigned long long>(r.protocol_errors),
                         r.first_protocol_error.c_str());
            return 1;
        }
        if (r.differing_pixels) {
            std::fprintf(stderr, "FAIL: %llu pixels differ from the model; first: %s\n",
                         static_cast<unsigned long long>(r.differing_pixels),
                         r.first_difference.c_str());
            return 1;
        }
        std::fprintf(stderr, "PASS: %llu pixels, 0 differing\n",
                     static_cast<unsigned long long>(r.pixels));
    } catch (const std::exception& e) {
        std::cerr << "polardot-shade: " << e.what() << '\n';
        return 2;
    }
    return 0;
}
