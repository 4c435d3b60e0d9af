// SPDX-License-Identifier: Apache-2.0
// polardot-shade as a user runs it: the frames through the RTL equal the
// model's pixel for pixel, the PSNR against double-precision Blinn has a
// floor, --frames moves the light, and bad options, unwritable files and a
// missing display give the documented exit statuses.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "polardot/render/shade.hpp"
#include "tb_common.hpp"

using namespace polardot;
using namespace polardot::render;

namespace {

std::string scratch(const std::string& name) {
    const std::string dir = "/tmp/polardot-shade-test-" + std::to_string(::getpid());
    std::filesystem::create_directories(dir);
    return dir + "/" + name;
}

std::string shade_cmd(const std::string& args) {
    return std::string(POLARDOT_SHADE_EXE) + " " + args + " 2>" + scratch("stderr.txt");
}

}  // namespace

TEST_CASE("every scene's frame through the RTL equals the model, with its PSNR floor", "[shade]") {
    for (const Scene scene : {Scene::sphere, Scene::plane, Scene::torus}) {
        ShadeOptions o;
        o.scene = scene;
        o.size = 64;
        int frames = 0;
        const ShadeResult r = shade(o, [&](const ShadeFrame& f) {
            ++frames;
            CHECK(f.rtl.rgb == f.model.rgb);
        });
        INFO("scene " << static_cast<int>(scene) << ": " << r.first_difference << r.first_protocol_error);
        CHECK(r.passed());
        CHECK(frames == 1);
        CHECK(r.pixels == std::uint64_t{64} * 64U);
        // The dot products are within 2 LSB (2^-11) of the exact ones; a
        // Blinn term at n = 32 moves by at most 32 x 2^-11 x 255 / 2 levels
        // through ks = 1: about 2 levels, plus the table's step near N.H = 1.
        CHECK(r.worst_psnr > 45.0);
        CHECK(r.worst_level <= 8);
    }
}

TEST_CASE("frames with a moving light: frames differ, each checked; stalls change nothing", "[shade]") {
    ShadeOptions o;
    o.size = 32;
    o.frames = 3;
    o.stall_in = 0.3;
    o.stall_out = 0.3;
    std::vector<RgbImage> seen;
    const ShadeResult r = shade(o, [&](const ShadeFrame& f) { seen.push_back(f.rtl); });
    INFO(r.first_difference << r.first_protocol_error);
    CHECK(r.passed());
    REQUIRE(seen.size() == 3);
    CHECK(seen[0].rgb != seen[1].rgb);
    CHECK(seen[1].rgb != seen[2].rgb);
    CHECK(static_cast<double>(r.clocks) / static_cast<double>(r.pixels) > 1.2);  // the stalls
}

TEST_CASE("the tool writes the frames and the JSON and exits 0; bad input exits 2", "[shade]") {
    const std::string png = scratch("t.png"), json = scratch("t.json");
    REQUIRE(tb::run_shell(shade_cmd("--size 32 -o " + png + " --summary-json " + json)) == 0);
    CHECK(std::filesystem::file_size(png) > 100);
    const std::string j = tb::read_file(json);
    CHECK(j.find("\"differing_pixels\": 0") != std::string::npos);
    CHECK(j.find("\"passed\": true") != std::string::npos);
    REQUIRE(tb::run_shell(shade_cmd("--size 16 --frames 2 -o " + scratch("m.png"))) == 0);
    CHECK(std::filesystem::exists(scratch("m-0000.png")));
    CHECK(std::filesystem::exists(scratch("m-0001.png")));
    CHECK(tb::run_shell(shade_cmd("--size 7")) == 2);
    CHECK(tb::run_shell(shade_cmd("--unit nope")) == 2);
    CHECK(tb::run_shell(shade_cmd("--sise 32")) == 2);
    CHECK(tb::read_file(scratch("stderr.txt")).find("--size") != std::string::npos);
    CHECK(tb::run_shell(shade_cmd("--size 16 -o /nonexistent-dir/x.png")) == 2);
    CHECK(tb::read_file(scratch("stderr.txt")).find("/nonexistent-dir/x.png") != std::string::npos);
}

TEST_CASE("the window without a display fails with a message and exit 2", "[shade]") {
    const int rc = tb::run_shell("env -u DISPLAY -u WAYLAND_DISPLAY SDL_VIDEODRIVER=x11 " +
                                 shade_cmd("--size 16 --window -o " + scratch("w.png")));
    CHECK(rc == 2);
    CHECK(tb::read_file(scratch("stderr.txt")).find("--window") != std::string::npos);
}
