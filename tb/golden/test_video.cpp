// SPDX-License-Identifier: Apache-2.0
// The video board's model (golden/include/polardot/video.hpp) against its
// contract, docs/formats.md ("The video board: the shader racing the
// beam").  Every expected value comes from the contract by other means than
// the model's code: hand arithmetic in the comments, std::asin and std::sqrt
// in another arrangement, zlib's crc32 for the frames' CRC, the cosine table
// of tb/common/contract.hpp for the worked pixel.
#include <zlib.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "contract.hpp"
#include "polardot/video.hpp"
#include "tb_common.hpp"

using namespace polardot;

namespace {

const double kPi = std::acos(-1.0);

// The contract's round(asin(x) 2^12 / 2 pi), written as asin(x) / pi 2^11,
// with the distance of the unrounded value from a tie.
double asin_codes(double x) {
    return std::asin(x) / kPi * 2048.0;
}
double tie_distance(double v) {
    return std::fabs(v - std::floor(v) - 0.5);
}

std::string prom(const char* name) {
    return std::string(POLARDOT_PROM_DIR) + "/" + name;
}

const VideoModel& committed_model() {
    static const VideoModel model(VideoFiles::in(POLARDOT_PROM_DIR));
    return model;
}

// The frame's bytes as the contract feeds them to the CRC.
std::string frame_bytes(const VideoFrame& f) {
    std::string bytes;
    for (const Rgb4& p : f.pixels) {
        bytes += static_cast<char>((p.g << 4) | p.b);
        bytes += static_cast<char>(p.r);
    }
    return bytes;
}

std::uint32_t zlib_crc(const std::string& bytes) {
    const uLong c = ::crc32(0L, Z_NULL, 0);
    return static_cast<std::uint32_t>(
        ::crc32(c, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

}  // namespace

// ---------------------------------------------------------------- CRC

TEST_CASE("CRC-32/ISO-HDLC: the check value and zlib's known values", "[golden]") {
    CHECK(polardot::crc32("123456789") == 0xCBF43926U);  // the catalogue's check value
    CHECK(polardot::crc32("") == 0x00000000U);           // init ^ final XOR
    CHECK(polardot::crc32(std::string(1, '\0')) == 0xD202EF8DU);
    CHECK(polardot::crc32("a") == 0xE8B7BE43U);
    // Byte by byte equals all at once.
    Crc32 c;
    for (char ch : std::string("123456789")) c.update(static_cast<std::uint8_t>(ch));
    CHECK(c.value() == 0xCBF43926U);
}

TEST_CASE("CRC of a pixel: the bytes {g, b} then {0000, r}", "[golden]") {
    Crc32 c;
    c.update(Rgb4{0x1, 0xA, 0xB});  // r 1, g A, b B: the bytes 0xAB, 0x01
    CHECK(c.value() == polardot::crc32(std::string("\xAB\x01", 2)));
    CHECK(c.value() == zlib_crc(std::string("\xAB\x01", 2)));
    Crc32 d;
    d.update(Rgb4{0xF, 0x0, 0x0});  // 0x00, 0x0F
    CHECK(d.value() == zlib_crc(std::string("\x00\x0F", 2)));
}

// ---------------------------------------------------------------- dither

TEST_CASE("dither: the Bayer matrix and the corners of q = (15 c + 16 D + 15) >> 8", "[golden]") {
    // D = [[0, 8, 2, 10], [12, 4, 14, 6], [3, 11, 1, 9], [15, 7, 13, 5]], D[y mod 4][x mod 4].
    CHECK(bayer4(0, 0) == 0);
    CHECK(bayer4(1, 0) == 8);
    CHECK(bayer4(0, 1) == 12);
    CHECK(bayer4(2, 1) == 14);
    CHECK(bayer4(0, 3) == 15);
    CHECK(bayer4(3, 3) == 5);
    CHECK(bayer4(4, 4) == 0);      // repeats every 4
    CHECK(bayer4(5, 6) == 11);     // D[2][1]
    CHECK(bayer4(639, 479) == 5);  // D[3][3]
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) CHECK(dither4(0, x, y) == 0);  // (16 D + 15) <= 255
    CHECK(dither4(255, 0, 0) == 15);  // (3825 + 0 + 15) >> 8 = 3840 >> 8
    CHECK(dither4(255, 2, 2) == 15);  // D 1: 3825 + 16 + 15 = 3856
    CHECK(dither4(255, 0, 3) == 15);  // D 15: 4080 >> 8, never 16
    CHECK(dither4(254, 0, 0) == 14);  // 3810 + 15 = 3825 < 3840
    CHECK(dither4(254, 2, 2) == 15);  // D 1: 3810 + 16 + 15 = 3841
    CHECK(dither4(128, 0, 0) == 7);   // 1920 + 15 = 1935
    CHECK(dither4(128, 0, 3) == 8);   // 1920 + 240 + 15 = 2175
    CHECK(dither4(17, 0, 0) == 1);    // 255 + 15 = 270
    CHECK(dither4(16, 0, 0) == 0);    // 240 + 15 = 255
    CHECK(dither4(16, 2, 2) == 1);    // 240 + 16 + 15 = 271
    // Over the 16 positions a level's mean is within 0.056 of 15 c / 255.
    for (int c = 0; c < 256; ++c) {
        int sum = 0;
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) sum += dither4(static_cast<std::uint8_t>(c), x, y);
        CHECK(std::fabs(sum / 16.0 - 15.0 * c / 255.0) <= 0.056);
    }
}

// ---------------------------------------------------------------- tables

TEST_CASE("line table: j = 0, j = 100, j = R - 1 by hand, 0 from j = R", "[golden]") {
    // j = 0: asin 0 = 0; k = round(65536 / 200) = round(327.68) = 328.
    CHECK(line_entry(0).alpha == 0);
    CHECK(line_entry(0).k == 328);
    // j = 100: asin(1/2) = pi/6 = 4096/12 = 341.33 codes; 65536 / sqrt(30000) = 378.37.
    CHECK(line_entry(100).alpha == 341);
    CHECK(line_entry(100).k == 378);
    // j = 199: asin(0.995) = 1.47075 rad = 958.78 codes; 65536 / sqrt(399) = 3280.90.
    CHECK(line_entry(199).alpha == 959);
    CHECK(line_entry(199).k == 3281);
    for (int j : {200, 201, 240, 255}) {
        CHECK(line_entry(j).alpha == 0);
        CHECK(line_entry(j).k == 0);
    }
    CHECK_THROWS_AS(line_entry(256), std::out_of_range);
    CHECK_THROWS_AS(line_entry(-1), std::out_of_range);
    // The word: {k_j, alpha_j}, alpha_j in [15:0].
    CHECK(pack_line(line_entry(199)) == ((3281U << 16) | 959U));
    CHECK(unpack_line(0x0CD103BFU).k == 3281);
    CHECK(unpack_line(0x0CD103BFU).alpha == 959);
}

TEST_CASE("arcsine table: i = 0, 2, 255, 511 by hand", "[golden]") {
    // i = 0: asin(0.5 / 512) = 0.000977 rad = 0.637 codes.
    CHECK(asin_entry(0) == 1);
    CHECK(asin_entry(2) == 3);      // asin(2.5 / 512): 3.183 codes
    CHECK(asin_entry(255) == 341);  // asin(255.5 / 512): 340.60 codes
    CHECK(asin_entry(511) == 995);  // asin(511.5 / 512) = 1.52660 rad: 995.19 codes
    CHECK_THROWS_AS(asin_entry(512), std::out_of_range);
}

TEST_CASE("both tables equal std::asin in another arrangement, no word near a tie", "[golden]") {
    double nearest = 1.0;
    const VideoTables t = video_tables();
    REQUIRE(t.line.size() == 256);
    REQUIRE(t.asin.size() == 512);
    for (int j = 0; j < 200; ++j) {
        CAPTURE(j);
        const double a = asin_codes(j / 200.0);
        const double k = 65536.0 / std::sqrt(40000.0 - j * j);
        CHECK(unpack_line(t.line[j]).alpha == static_cast<std::uint32_t>(std::floor(a + 0.5)));
        CHECK(unpack_line(t.line[j]).k == static_cast<std::uint32_t>(std::floor(k + 0.5)));
        nearest = std::min({nearest, tie_distance(a), tie_distance(k)});
    }
    for (int j = 200; j < 256; ++j) CHECK(t.line[j] == 0);
    for (int i = 0; i < 512; ++i) {
        CAPTURE(i);
        const double b = asin_codes((2 * i + 1) / 1024.0);
        CHECK(t.asin[i] == static_cast<std::uint32_t>(std::floor(b + 0.5)));
        nearest = std::min(nearest, tie_distance(b));
    }
    // No value within 10^-4 of a tie: any double-precision arcsine and
    // square root give these tables.
    CHECK(nearest > 1e-4);
}

TEST_CASE("the committed table files are the tables, read as $readmemh reads them", "[golden]") {
    const VideoTables t = video_tables();
    CHECK(read_hex_words(prom(video::kLineFile), 256, 32) == t.line);
    CHECK(read_hex_words(prom(video::kAsinFile), 512, 16) == t.asin);
    CHECK(tb::read_file(prom(video::kLineFile)) == line_hex_text());
    CHECK(tb::read_file(prom(video::kAsinFile)) == asin_hex_text());
    // The text: 8 and 4 lower-case digits a line.
    CHECK(line_hex_text().substr(0, 18) == "01480000\n01480003\n");
    CHECK(asin_hex_text().substr(0, 10) == "0001\n0002\n");
}

TEST_CASE("read_hex_words: comments, separators, and the errors that name the file", "[golden]") {
    tb::TempDir dir;
    const std::string good = dir.write("good.hex", "// a comment\n1f /* two\nwords */ 0_2\nA\n");
    CHECK(read_hex_words(good, 3, 8) == std::vector<std::uint32_t>{0x1F, 0x02, 0x0A});
    CHECK_THROWS_WITH(read_hex_words(good, 4, 8),
                      Catch::Contains("good.hex") && Catch::Contains("3 words, expected 4"));
    CHECK_THROWS_WITH(read_hex_words(good, 3, 4), Catch::Contains("does not fit 4 bits"));
    CHECK_THROWS_WITH(read_hex_words(dir.write("at.hex", "@10\n1\n"), 1, 8),
                      Catch::Contains("addresses"));
    CHECK_THROWS_WITH(read_hex_words(dir.write("x.hex", "1x\n"), 1, 8),
                      Catch::Contains("not a hex word"));
    CHECK_THROWS_WITH(read_hex_words(dir / "missing.hex", 1, 8), Catch::Contains("missing.hex"));
    CHECK_THROWS_AS(VideoModel(VideoFiles::in(dir.path)), std::runtime_error);
}

// ---------------------------------------------------------------- scene

TEST_CASE("scene: the centre, its neighbours and the pixel word", "[golden]") {
    const VideoTables t = video_tables();
    // (320, 240): dy = 0, dx = 0, T = 0: alpha 0, i = 0, beta = ASIN[0] = 1.
    ScenePixel c = scene_steps(t, 320, 240);
    CHECK(c.fg);
    CHECK(c.j == 0);
    CHECK(c.t == 0);
    CHECK(c.alpha == 0);
    CHECK(c.beta == 1);
    CHECK(c.u == 0);
    CHECK(c.v == 0);
    // (321, 240): T = 328, i = 328 >> 7 = 2, beta = ASIN[2] = 3.
    ScenePixel r = scene_steps(t, 321, 240);
    CHECK(r.t == 328);
    CHECK(r.i == 2);
    CHECK(r.beta == 3);
    // (319, 240): T = -328: beta = 4096 - 3 = 4093, u = 4093 >> 4 = 255.
    ScenePixel l = scene_steps(t, 319, 240);
    CHECK(l.t == -328);
    CHECK(l.beta == 4093);
    CHECK(l.u == 255);
    // (320, 239): dy = 1, alpha = LINE[1] = round(asin(0.005) 651.9) = 3; (320, 241): 4093.
    CHECK(scene_steps(t, 320, 239).alpha == 3);
    CHECK(scene_steps(t, 320, 241).alpha == 4093);
    CHECK(scene_steps(t, 320, 241).v == 255);
    const ShaderPixelIn px = scene_pixel(t, 320, 240);
    CHECK(px.fg);
    CHECK(px.alpha_n == 0);
    CHECK(px.beta_n == 1);
    CHECK_FALSE(px.sof);
    CHECK_FALSE(px.eol);
}

TEST_CASE("scene: the sphere's edges, left and right, top and bottom", "[golden]") {
    const VideoTables t = video_tables();
    // Row 240 (k = 328): |dx| 328 < 65536 for |dx| <= 199 (65272), not 200 (65600).
    const ScenePixel right = scene_steps(t, 519, 240);
    CHECK(right.fg);
    CHECK(right.t == 65272);
    CHECK(right.i == 509);  // 65272 / 128 = 509.9
    // beta = ASIN[509] = round(asin(509.5 / 512) 651.9) = round(959.55) = 960, u = 60.
    CHECK(right.beta == static_cast<std::uint32_t>(std::floor(asin_codes(509.5 / 512) + 0.5)));
    CHECK(right.beta == 960);
    CHECK(right.u == 60);
    CHECK_FALSE(scene_steps(t, 520, 240).fg);
    CHECK(scene_steps(t, 121, 240).fg);
    CHECK(scene_steps(t, 121, 240).beta == 4096 - 960);
    CHECK_FALSE(scene_steps(t, 120, 240).fg);
    // Top: y = 41 is dy = 199 (alpha 959, v = 59), y = 40 is j = R: outside.
    const ScenePixel top = scene_steps(t, 320, 41);
    CHECK(top.fg);
    CHECK(top.alpha == 959);
    CHECK(top.v == 59);
    CHECK_FALSE(scene_steps(t, 320, 40).fg);
    // Bottom: y = 439 is dy = -199: alpha = 4096 - 959 = 3137, v = 196.
    const ScenePixel bottom = scene_steps(t, 320, 439);
    CHECK(bottom.fg);
    CHECK(bottom.alpha == 3137);
    CHECK(bottom.v == 196);
    CHECK_FALSE(scene_steps(t, 320, 440).fg);
    // Row 41 (k = 3281): |dx| <= 19 (62339), not 20 (65620); at dx = 19,
    // i = 62339 >> 7 = 487, beta = round(asin(487.5 / 512) 651.9) = 822, u = 51.
    const ScenePixel corner = scene_steps(t, 339, 41);
    CHECK(corner.fg);
    CHECK(corner.i == 487);
    CHECK(corner.beta == 822);
    CHECK(corner.u == 51);
    CHECK_FALSE(scene_steps(t, 340, 41).fg);
    CHECK_FALSE(scene_steps(t, 300, 41).fg);  // dx = -20
    CHECK(scene_steps(t, 301, 41).fg);
}

TEST_CASE("scene: outside the sphere every field is 0; tuser at (0, 0), tlast at x = 639",
          "[golden]") {
    const VideoTables t = video_tables();
    for (const auto& xy : {std::pair<int, int>{0, 0},
                           {639, 479},
                           {0, 240},
                           {639, 240},
                           {320, 0},
                           {320, 479},
                           {600, 100}}) {
        CAPTURE(xy.first, xy.second);
        const ShaderPixelIn px = scene_pixel(t, xy.first, xy.second);
        CHECK_FALSE(px.fg);
        CHECK(px.alpha_n == 0);
        CHECK(px.beta_n == 0);
        CHECK(px.u == 0);
        CHECK(px.v == 0);
    }
    CHECK(scene_pixel(t, 0, 0).sof);
    CHECK_FALSE(scene_pixel(t, 1, 0).sof);
    CHECK_FALSE(scene_pixel(t, 0, 1).sof);
    CHECK(scene_pixel(t, 639, 0).eol);
    CHECK(scene_pixel(t, 639, 479).eol);
    CHECK_FALSE(scene_pixel(t, 638, 0).eol);
    CHECK_THROWS_AS(scene_pixel(t, 640, 0), std::out_of_range);
    CHECK_THROWS_AS(scene_pixel(t, 0, 480), std::out_of_range);
}

// ---------------------------------------------------------------- light

TEST_CASE("light: frames 0, 1, the last before the wrap and after it", "[golden]") {
    const VideoLightParams p;  // 341, 3584, 8
    // Frame 0: beta_l 3584 = -512 -> beta_h -256 = 3840; alpha_h = 341 >> 1 = 170.
    VideoLight l = frame_light(p, 0);
    CHECK(l.alpha_l == 341);
    CHECK(l.beta_l == 3584);
    CHECK(l.alpha_h == 170);
    CHECK(l.beta_h == 3840);
    // Frame 1: 3592 = -504 -> -252 = 3844.
    l = frame_light(p, 1);
    CHECK(l.beta_l == 3592);
    CHECK(l.beta_h == 3844);
    CHECK(l.alpha_h == 170);
    // Frame 63: 3584 + 504 = 4088 = -8 -> -4 = 4092; frame 64: 4096 mod 4096 = 0.
    CHECK(frame_light(p, 63).beta_l == 4088);
    CHECK(frame_light(p, 63).beta_h == 4092);
    CHECK(frame_light(p, 64).beta_l == 0);
    CHECK(frame_light(p, 64).beta_h == 0);
    CHECK(frame_light(p, 65).beta_l == 8);
    CHECK(frame_light(p, 65).beta_h == 4);
    // A turn every 512 frames; frame_n's wrap at 2^16 is 128 turns.
    CHECK(frame_light(p, 512).beta_l == 3584);
    CHECK(frame_light(p, 65536).beta_l == 3584);
    CHECK(frame_light(p, 65537).beta_l == 3592);
    // 255 frames after frame 0: 3584 + 2040 - 4096 = 1528 (positive: 764).
    CHECK(frame_light(p, 255).beta_l == 1528);
    CHECK(frame_light(p, 255).beta_h == 764);
}

TEST_CASE("H: the arithmetic shift of negative codes is a floor", "[golden]") {
    CHECK(half_angle(0) == 0);
    CHECK(half_angle(1) == 0);
    CHECK(half_angle(3) == 1);
    CHECK(half_angle(2047) == 1023);  // the largest positive code
    CHECK(half_angle(2048) == 3072);  // -2048 -> -1024
    CHECK(half_angle(2049) == 3072);  // -2047 -> floor(-1023.5) = -1024
    CHECK(half_angle(4095) == 4095);  // -1 -> -1, not 0
    CHECK(half_angle(4093) == 4094);  // -3 -> -2
    CHECK(half_angle(4094) == 4095);  // -2 -> -1
    CHECK(half_angle(3584) == 3840);
    VideoLightParams below;
    below.alpha_l = 4096 - 341;  // -30 degrees: alpha_h -171 (floor of -170.5)
    CHECK(frame_light(below, 0).alpha_h == 4096 - 171);
}

// ---------------------------------------------------------------- the board

TEST_CASE("the board's shader: its parameters and the committed files' tables", "[golden]") {
    const ShaderParams p = VideoModel::shader_params();
    CHECK(p.widths.angle_w == 12);
    CHECK(p.widths.cos_w == 12);
    CHECK(p.unit == ShaderUnit::paper7);
    CHECK(p.bump_log2 == 4);
    CHECK(p.pert_w == 8);
    CHECK(p.spec_a == 10);
    CHECK_FALSE(p.pixel_lh);
    const VideoModel& m = committed_model();
    // The committed files hold the generators' tables: the dimples at
    // strength 16 on a 16 x 16 tile, Blinn's n = 32 and 8.
    CHECK(m.tables().line == video_tables().line);
    CHECK(m.tables().asin == video_tables().asin);
    CHECK(m.shader().spec_bank(0) == blinn_spec_bank(10, 32.0));
    CHECK(m.shader().spec_bank(1) == blinn_spec_bank(10, 8.0));
    // Frame n's registers: the reset values with its light.
    const ShaderConfig c = m.config(1);
    CHECK(c.alpha_l == 341);
    CHECK(c.beta_l == 3592);
    CHECK(c.alpha_h == 170);
    CHECK(c.beta_h == 3844);
    CHECK(c.base_r == 0xC0);
    CHECK(c.ka == 26);
    CHECK(c.kd == 102);
    CHECK(c.ks == 128);
    CHECK(c.bg_r == 0);
    CHECK(c.spec_bank == 0);
}

TEST_CASE("a worked pixel end to end: the centre of frame 0", "[golden]") {
    // (320, 240): alpha 0, beta 1, u = v = 0.  Bump texel (0, 0) of the
    // committed b4 table: word 0x2424, d_alpha = d_beta = 36 (the dimples at
    // u = v = 1/32: 2 pi cos(pi/8) sin(pi/8) = 2.2214, x 16 = 35.5 -> 36).
    // alpha_p = 36, beta_p = 37.
    const contract::Table cos(12, 12);
    // N.L with L = (341, 3584): G2 = cos(377) = 3430, G1 = cos(36 - 341 =
    // 3791) = 3656, C = cos(37 - 3584 = 549) = 2727; S = 7086, I = 6823,
    // P = 48 347 778, D = P - 3430 x 8192 = 20 249 218,
    // NL = (20 249 218 + 4096) >> 13 = 2472 (exact: 2471.99).
    CHECK(cos.cosine(377) == 3430);
    CHECK(cos.cosine(3791) == 3656);
    CHECK(cos.cosine(549) == 2727);
    CHECK(((7086LL * 6823 - 3430LL * 8192 + 4096) >> 13) == 2472);
    // N.H with H = (170, 3840): G2 = cos(206) = 3893, G1 = cos(3962) = 4010,
    // C = cos(293) = 3689; S = 7903, I = 7785, P = 61 524 855,
    // D = 29 633 399, NH = 3617 (exact: 3617.32).
    CHECK(cos.cosine(206) == 3893);
    CHECK(cos.cosine(3962) == 4010);
    CHECK(cos.cosine(293) == 3689);
    CHECK(((7903LL * 7785 - 3893LL * 8192 + 4096) >> 13) == 3617);
    // d = 2472, h = 3617; i = 3617 >> 2 = 904; s = SPEC[0][904] =
    // floor(255 (904.5 / 1024)^32 + 1/2) = floor(4.81 + 0.5) = 5;
    // lum = 26 x 4096 + 102 x 2472 = 358 640; t = 192 x 358 640 + 128 x 5 x 4096
    // = 71 480 320; out = (71 480 320 + 2^18) >> 19 = 136 (136.3); q = (15 x 136
    // + 16 x 0 + 15) >> 8 = 2055 >> 8 = 8.
    const VideoModel& m = committed_model();
    const ShaderPixelIn px = scene_pixel(m.tables(), 320, 240);
    const ShaderSteps st = m.shader().steps(m.config(0), px);
    CHECK(st.alpha_p == 36);
    CHECK(st.beta_p == 37);
    CHECK(st.nl == 2472);
    CHECK(st.nh == 3617);
    CHECK(st.spec_index == 904);
    CHECK(st.s == 5);
    CHECK(st.lum == 358640);
    CHECK(st.out.r == 136);
    CHECK(st.out.g == 136);
    CHECK(st.out.b == 136);
    CHECK(m.shade(0, 320, 240).r == 136);
    CHECK(m.pixel(0, 320, 240) == Rgb4{8, 8, 8});
    // Outside the sphere: the background 0, dithered to 0.
    CHECK(m.pixel(0, 0, 0) == Rgb4{0, 0, 0});
}

TEST_CASE("a whole frame: black outside the sphere, the CRC zlib's, frames 0 and 1 differ",
          "[golden]") {
    const VideoModel& m = committed_model();
    const VideoFrame f0 = m.frame(0);
    REQUIRE(f0.pixels.size() == 307200U);  // 640 x 480
    CHECK(f0.crc == zlib_crc(frame_bytes(f0)));
    CHECK(f0.light.beta_l == 3584);
    CHECK(f0.at(320, 240) == Rgb4{8, 8, 8});
    const VideoTables t = video_tables();
    std::size_t fg = 0, lit = 0, lit_outside = 0, too_large = 0;
    for (int y = 0; y < 480; ++y) {
        for (int x = 0; x < 640; ++x) {
            const Rgb4& p = f0.at(x, y);
            const bool in = scene_pixel(t, x, y).fg;
            fg += in ? 1 : 0;
            if (in) lit += p.r > 0 ? 1 : 0;
            if (!in && p != Rgb4{0, 0, 0}) ++lit_outside;
            if (p.r > 15 || p.g > 15 || p.b > 15) ++too_large;
        }
    }
    CHECK(lit_outside == 0);
    CHECK(too_large == 0);
    // pi R^2 = 125 664, within a perimeter (2 pi R = 1257) of it.
    CHECK(fg > 125664 - 1257);
    CHECK(fg < 125664 + 1257);
    CHECK(lit == fg);  // ka 26: even the far side is 26 x 192 / 128 = 39 levels, q >= 2
    const VideoFrame f1 = m.frame(1);
    CHECK(f1.crc == zlib_crc(frame_bytes(f1)));
    CHECK(f1.crc != f0.crc);
    // Independent of the model's order: the frame equals pixel() everywhere sampled.
    for (int y = 0; y < 480; y += 37)
        for (int x = 0; x < 640; x += 29) CHECK(f1.at(x, y) == m.pixel(1, x, y));
    // The same model from the tables in memory gives the same frame.
    const VideoModel mem(video_tables(), dimple_bump_table(VideoModel::shader_params(), 16.0),
                         blinn_spec_bank(10, 32.0), blinn_spec_bank(10, 8.0));
    CHECK(mem.frame(0).crc == f0.crc);
}
