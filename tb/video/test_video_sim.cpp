// SPDX-License-Identifier: Apache-2.0
// polardot-video-sim as a user runs it, on the Verilated core
// polardot_video_board: two frames from reset equal VideoModel's pixel for
// pixel with equal CRCs and the timing checked on every line; faults put
// into the design (another table loaded into one of its RAMs, a build with
// hsync a clock late) fail with exit 1 and the checks that caught them;
// bad options and files exit 2.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "json_reader.hpp"
#include "polardot/video.hpp"
#include "tb_common.hpp"

using namespace polardot;

namespace {

std::string sim_cmd(const std::string& args) {
    return std::string(POLARDOT_VIDEO_SIM_EXE) + " " + args;
}

tb::JsonValue summary(const std::string& path) {
    return tb::JsonReader::parse(tb::read_file(path));
}

std::uint64_t count(const tb::JsonValue& j, const char* key) {
    return static_cast<std::uint64_t>(j.at(key).number);
}

const VideoModel& model() {
    static const VideoModel m(VideoFiles::in(POLARDOT_PROM_DIR));
    return m;
}

}  // namespace

TEST_CASE("two frames from reset: every pixel the model's, CRCs equal, timing on every line",
          "[video]") {
    tb::TempDir t;
    const tb::ToolRun r = tb::run_tool(sim_cmd("--frames 2 -o " + t.path + "/dir --png " + t.path +
                                               "/v%02d.png --summary-json " + (t / "s.json")),
                                       t);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("PASS: 2 frames, 614400 pixels, 0 differing"));
    const tb::JsonValue j = summary(t / "s.json");
    CHECK(j.at("tool").text == "polardot-video-sim");
    CHECK(j.at("design").text == "board");
    CHECK(j.at("passed").boolean);
    CHECK(count(j, "frames") == 2);
    CHECK(count(j, "frames_compared") == 2);
    CHECK(count(j, "pixels") == 614400U);  // 2 x 640 x 480
    CHECK(count(j, "differing_pixels") == 0);
    CHECK(count(j, "timing_errors") == 0);
    CHECK(count(j, "frame_done_errors") == 0);
    CHECK_FALSE(j.at("underflow").boolean);
    // Both frames' every clock, their blanking included: 2 x 525 lines.
    CHECK(count(j, "timing_lines") == 1050);
    CHECK(count(j, "timing_frames") == 2);
    CHECK(count(j, "timing_clocks") == count(j, "prelude_clocks") + 840000U);  // 2 x 800 x 525
    // The core starts in the vertical blanking, 45 lines before frame 0.
    CHECK(count(j, "prelude_clocks") >= 36000U);  // 45 lines of 800 clocks
    CHECK(count(j, "prelude_clocks") < 36800U);
    const tb::JsonValue& crcs = j.at("crcs");
    REQUIRE(crcs.items.size() == 2);
    for (std::uint64_t n = 0; n < 2; ++n) {
        const tb::JsonValue& c = crcs.items[n];
        const VideoFrame f = model().frame(n);
        CAPTURE(n);
        CHECK(count(c, "frame") == n);
        CHECK(count(c, "model_crc") == f.crc);
        CHECK(count(c, "board_crc") == f.crc);
        CHECK(c.at("frame_done").boolean);
        CHECK(count(c, "beta_l") == 3584U + 8U * n);
        CHECK(c.at("passed").boolean);
    }
    for (const char* png : {"dir/frame-0000.png", "dir/frame-0001.png", "v00.png", "v01.png"}) {
        CAPTURE(png);
        CHECK(std::filesystem::file_size(t / png) > 1000);
    }
    CHECK(count(j, "frames_per_second") > 0);
}

TEST_CASE("fault: another bump table in the design's RAM fails with pixels and the CRC",
          "[video]") {
    tb::TempDir t;
    // The same tile at half the strength: the model keeps the committed one.
    REQUIRE(tb::run_shell(std::string(POLARDOT_SHADER_TABLES_EXE) + " --bump " + (t / "b.hex") +
                          " --bump-log2 4 --strength 8") == 0);
    const tb::ToolRun r =
        tb::run_tool(sim_cmd("--frames 1 --show 3 --plusarg +polardot_bump=" + (t / "b.hex") +
                             " --summary-json " + (t / "s.json")),
                     t);
    INFO(r.err);
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("differs: ("));
    CHECK_THAT(r.err, Catch::Contains("differs: crc_o"));
    CHECK_THAT(r.err, Catch::Contains("FAIL"));
    const tb::JsonValue j = summary(t / "s.json");
    CHECK_FALSE(j.at("passed").boolean);
    CHECK(count(j, "differing_pixels") > 1000);
    CHECK(count(j, "timing_errors") == 0);
    const tb::JsonValue& c = j.at("crcs").items.at(0);
    CHECK(count(c, "board_crc") != count(c, "model_crc"));
}

TEST_CASE("fault: one word of the design's arcsine table, found where the beam uses it",
          "[video]") {
    tb::TempDir t;
    // ASIN[100] one code higher: only pixels whose i is 100 may change.
    std::vector<std::uint32_t> words =
        read_hex_words(std::string(POLARDOT_PROM_DIR) + "/" + video::kAsinFile, 512, 16);
    words[100] += 1;
    {
        std::ofstream out(t / "asin.hex");
        char line[16];
        for (std::uint32_t w : words) {
            std::snprintf(line, sizeof line, "%04x\n", w);
            out << line;
        }
    }
    const tb::ToolRun r = tb::run_tool(
        sim_cmd("--frames 1 --show 1 --plusarg +polardot_video_asin=" + (t / "asin.hex")), t);
    INFO(r.err);
    CHECK(r.status == 1);
    const std::string tag = "differs: (";
    const auto at = r.err.find(tag);
    REQUIRE(at != std::string::npos);
    int x = -1, y = -1;
    REQUIRE(std::sscanf(r.err.c_str() + at + tag.size(), "%d, %d", &x, &y) == 2);
    CAPTURE(x, y);
    const ScenePixel p = scene_steps(video_tables(), x, y);
    CHECK(p.fg);
    CHECK(p.i == 100);
}

TEST_CASE("fault: hsync a clock late (H_FRONT 17, H_BACK 47) fails on every line's timing",
          "[video]") {
    tb::TempDir t;
    const tb::ToolRun r =
        tb::run_tool(sim_cmd("--design hsync-late --frames 1 --summary-json " + (t / "s.json")), t);
    INFO(r.err);
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("x 656, y 480): hsync_no 1 (want 0)"));
    const tb::JsonValue j = summary(t / "s.json");
    CHECK(count(j, "differing_pixels") == 0);  // the pixels are right, the sync is not
    // Two wrong clocks a line (the pulse's first and the one after its last),
    // on every line checked: 525 of frame 0 and the 45 before it.
    CHECK(count(j, "timing_errors") == 1140U);  // 2 x (525 + 45)
}

TEST_CASE("bad options, tables and files exit 2 naming what is wrong", "[video]") {
    tb::TempDir t;
    auto status = [&](const std::string& args, const char* said) {
        const tb::ToolRun r = tb::run_tool(sim_cmd(args), t);
        INFO(args << "\n" << r.err);
        CHECK_THAT(r.err, Catch::Contains(said));
        return r.status;
    };
    CHECK(status("--frames 0", "--frames") == 2);
    CHECK(status("--frame 2", "--frames") == 2);
    CHECK(status("--design nope", "--design") == 2);
    CHECK(status("--png " + (t / "none.png"), "%d") == 2);
    CHECK(status("--png " + (t / "%d%d.png"), "%d") == 2);
    CHECK(status("--frames 1 --summary-json /nonexistent-dir/s.json", "/nonexistent-dir/s.json") ==
          2);
    CHECK(status("--frames 1 --png /nonexistent-dir/v%d.png", "/nonexistent-dir/v0.png") == 2);
    CHECK(status("--plusarg +polardot_bump=/nonexistent.hex", "/nonexistent.hex") == 2);
    CHECK(status("--plusarg polardot_bump", "+name=value") == 2);
    CHECK(status("--tables " + t.path, video::kLineFile) == 2);
    CHECK(tb::run_shell(sim_cmd("--version") + " >/dev/null") == 0);
}

TEST_CASE("the window without a display fails with a message and exit 2", "[video]") {
    tb::TempDir t;
    const tb::ToolRun r = tb::run_tool(
        "env -u DISPLAY -u WAYLAND_DISPLAY SDL_VIDEODRIVER=x11 " + sim_cmd("--frames 1 --window"),
        t);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("--window"));
}
