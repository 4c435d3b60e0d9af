// SPDX-License-Identifier: Apache-2.0
// The video board's golden model (docs/formats.md, "The video board: the
// shader racing the beam"), written from that section alone: the 640 x 480
// timing, the sphere's two tables, the pixel word of each screen position,
// the light of frame n, the shader (ShaderModel, the board's parameters),
// the 4 x 4 ordered dither to 4-bit levels and the frame's CRC-32.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "polardot/shader.hpp"

namespace polardot {

// The constants of the scene (A, Q, F, R, CX, CY of the contract).
namespace video {
constexpr int kAngleW = 12;                    // A: bits of an angle code
constexpr int kAsinLog2 = 9;                   // Q: the arcsine table has 2^Q words
constexpr int kFracBits = 16;                  // F: fraction bits of k_j and T
constexpr int kRadius = 200;                   // R, pixels
constexpr int kCentreX = 320, kCentreY = 240;  // (CX, CY)
constexpr int kLineWords = 256;                // LINE[j], j in [0, 256)
constexpr int kAsinWords = 1 << kAsinLog2;     // ASIN[i], i in [0, 2^Q)
constexpr int kWidth = 640, kHeight = 480;     // the active area
// The tables' file names (under rtl/prom/) and the shader's on the board.
constexpr const char* kLineFile = "polardot_video_line_r200.hex";
constexpr const char* kAsinFile = "polardot_video_asin_q9.hex";
constexpr const char* kBumpFile = "polardot_shader_bump_b4_p8.hex";
constexpr const char* kSpecFile = "polardot_shader_spec_s10.hex";
constexpr int kBumpLog2 = 4;  // the board's BUMP_LOG2
}  // namespace video

// ---------------------------------------------------------------- timing

// The counts of polardot_video_timing (its defaults: 640 x 480 at 60 Hz).
// Counters x in [0, h_total), y in [0, v_total), x first; (0, 0) starts a frame.
struct VideoTiming {
    int h_active = 640, h_front = 16, h_sync = 96, h_back = 48;
    int v_active = 480, v_front = 10, v_sync = 2, v_back = 33;

    int h_total() const { return h_active + h_front + h_sync + h_back; }  // 800
    int v_total() const { return v_active + v_front + v_sync + v_back; }  // 525
    std::uint64_t frame_clocks() const {
        return static_cast<std::uint64_t>(h_total()) * static_cast<std::uint64_t>(v_total());
    }
    // What each signal is at (x, y), as levels that mean "active" (de high,
    // hsync and vsync in their pulse); the pins carry hsync and vsync low
    // while active.
    bool de(int x, int y) const { return x < h_active && y < v_active; }
    bool hsync(int x) const { return x >= h_active + h_front && x < h_active + h_front + h_sync; }
    bool vsync(int y) const { return y >= v_active + v_front && y < v_active + v_front + v_sync; }
};

// ---------------------------------------------------------------- tables

// LINE[j]: alpha_j in the low 16 bits, k_j in the high 16.
struct LineEntry {
    std::uint32_t alpha = 0;  // round(asin(j / R) 2^A / 2 pi)
    std::uint32_t k = 0;      // round(2^F / sqrt(R^2 - j^2))
};
// The contract's formulas; both 0 for j >= R. Throw std::out_of_range for an
// index outside the table.
LineEntry line_entry(int j);
std::uint32_t asin_entry(int i);              // beta_i = round(asin((i + 1/2) / 2^Q) 2^A / 2 pi)
std::uint32_t pack_line(const LineEntry& e);  // {k, alpha}
LineEntry unpack_line(std::uint32_t word);

// The two tables' words, as the files hold them.
struct VideoTables {
    std::vector<std::uint32_t> line;  // 256 words of 32 bits
    std::vector<std::uint32_t> asin;  // 512 words of 16 bits
};
VideoTables video_tables();  // from the formulas
// $readmemh text: one word a line, lower case, no header; 8 and 4 digits.
std::string line_hex_text();
std::string asin_hex_text();
// Written through the output layer (a temporary renamed into place); in
// polardot_common (common/src/video_hex.cpp) like the shader's writers.
// Throw WriteError naming the file.
void write_line_hex(const std::string& path);
void write_asin_hex(const std::string& path);

// A $readmemh file read as a simulator reads it: hex words separated by
// white space, // and /* */ comments skipped. Throws std::runtime_error
// naming the file for a file that cannot be read, a word that is not hex or
// does not fit `bits`, an address (@), or a count other than `words`.
std::vector<std::uint32_t> read_hex_words(const std::string& path, std::size_t words, int bits);

// ---------------------------------------------------------------- scene

// Every intermediate of the scene at one pixel (steps 1 to 4).
struct ScenePixel {
    int dx = 0, dy = 0, j = 0;
    std::int64_t t = 0;  // dx k_j
    bool fg = false;
    std::uint32_t i = 0;  // |T| >> (F - Q), fg only
    std::uint32_t alpha = 0, beta = 0, u = 0, v = 0;
};
// Throws std::out_of_range outside the active area or for tables of another size.
ScenePixel scene_steps(const VideoTables& tables, int x, int y);
// The shader's pixel word (step 5): alpha_n, beta_n, u, v, fg, and tuser at
// (0, 0), tlast at x = 639.
ShaderPixelIn scene_pixel(const VideoTables& tables, int x, int y);

// ---------------------------------------------------------------- light

// The board's parameters ALPHA_L, BETA_L0 and STEP (angle codes).
struct VideoLightParams {
    std::uint32_t alpha_l = 341;   // 30 degrees
    std::uint32_t beta_l0 = 3584;  // -45 degrees
    std::uint32_t step = 8;        // codes a frame
};
struct VideoLight {
    std::uint32_t alpha_l = 0, beta_l = 0, alpha_h = 0, beta_h = 0;
};
// code >>> 1: the A-bit code read as signed, shifted right arithmetically,
// back to A bits (0x800 -> 0xC00).
std::uint32_t half_angle(std::uint32_t code);
// Frame n's light (n counts from 0, the first frame after reset).
VideoLight frame_light(const VideoLightParams& params, std::uint64_t n);

// ---------------------------------------------------------------- pixels out

// D[y mod 4][x mod 4], the 4 x 4 ordered (Bayer) matrix.
int bayer4(int x, int y);
// q = (15 c + 16 D + 15) >> 8, a 4-bit level.
std::uint8_t dither4(std::uint8_t level, int x, int y);

struct Rgb4 {
    std::uint8_t r = 0, g = 0, b = 0;  // 4-bit levels
};
bool operator==(const Rgb4& a, const Rgb4& b);
inline bool operator!=(const Rgb4& a, const Rgb4& b) {
    return !(a == b);
}

// CRC-32/ISO-HDLC: polynomial 0x04C11DB7 reflected (0xEDB88320), initial
// value and final XOR 0xFFFFFFFF.
class Crc32 {
public:
    void update(std::uint8_t byte);
    void update(const void* data, std::size_t size);
    // A pixel's two bytes: {g, b}, then {0000, r}.
    void update(const Rgb4& pixel);
    std::uint32_t value() const { return state_ ^ 0xFFFFFFFFU; }

private:
    std::uint32_t state_ = 0xFFFFFFFFU;
};
std::uint32_t crc32(const std::string& bytes);

// ---------------------------------------------------------------- the board

// One frame as the beam shows it.
struct VideoFrame {
    std::uint64_t n = 0;
    VideoLight light;
    std::vector<Rgb4> pixels;  // 640 x 480, raster order
    std::uint32_t crc = 0;     // CRC-32 of the pixels in raster order
    const Rgb4& at(int x, int y) const {
        return pixels[static_cast<std::size_t>(y) * video::kWidth + static_cast<std::size_t>(x)];
    }
};

// The five table files the board loads (absolute paths or not).
struct VideoFiles {
    std::string line, asin, bump, spec;
    // dir/<the contract's name> for each.
    static VideoFiles in(const std::string& dir);
};

class VideoModel {
public:
    // The shader on the board: A = C = 12, UNIT 0, PIXEL_LH 0, BUMP_LOG2 4,
    // PERT_W 8, SPEC_A 10.
    static ShaderParams shader_params();

    // Reads the four files as the RTL loads them (read_hex_words). Throws
    // std::runtime_error naming a file that is missing or malformed.
    explicit VideoModel(const VideoFiles& files, const VideoLightParams& light = {});
    // From tables in memory (spec banks of 2^10 words, 256 bump entries).
    VideoModel(VideoTables tables, std::vector<BumpEntry> bump, std::vector<std::uint8_t> spec0,
               std::vector<std::uint8_t> spec1, const VideoLightParams& light = {});

    const VideoTables& tables() const { return tables_; }
    const ShaderModel& shader() const { return shader_; }
    const VideoLightParams& light_params() const { return light_; }

    // Frame n's active registers: the reset values with its LIGHT and HALF.
    ShaderConfig config(std::uint64_t n) const;
    // The shader's 8-bit output at (x, y) of frame n, and its dithered levels.
    Rgb shade(std::uint64_t n, int x, int y) const;
    Rgb4 pixel(std::uint64_t n, int x, int y) const;
    VideoFrame frame(std::uint64_t n) const;

private:
    VideoTables tables_;
    ShaderModel shader_;
    VideoLightParams light_;
};

}  // namespace polardot
