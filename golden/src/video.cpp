// SPDX-License-Identifier: Apache-2.0
// The video board's model, step by step as docs/formats.md ("The video
// board: the shader racing the beam") says.  The table files' writers are in
// common/src/video_hex.cpp (the output layer is polardot_common's).
#include "polardot/video.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace polardot {

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr std::uint32_t kAngleMask = (1U << video::kAngleW) - 1U;

// x (radians) in angle codes, rounded half away from zero.
std::uint32_t radians_to_code(double x) {
    return static_cast<std::uint32_t>(std::round(x * (1 << video::kAngleW) / (2.0 * kPi)));
}

void check_index(const char* table, int index, int size) {
    if (index < 0 || index >= size) {
        throw std::out_of_range(std::string(table) + ": index " + std::to_string(index) +
                                " outside [0, " + std::to_string(size) + ")");
    }
}

std::string hex_text(const std::vector<std::uint32_t>& words, int digits) {
    std::string text;
    text.reserve(words.size() * static_cast<std::size_t>(digits + 1));
    char word[16];
    for (std::uint32_t w : words) {
        std::snprintf(word, sizeof word, "%0*x\n", digits, static_cast<unsigned>(w));
        text += word;
    }
    return text;
}

// (2^A - code) mod 2^A: the code of the negated angle.
std::uint32_t negate_angle(std::uint32_t code) {
    return ((1U << video::kAngleW) - code) & kAngleMask;
}

// ---------------------------------------------------------------- $readmemh

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read the table " + path);
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) throw std::runtime_error("cannot read the table " + path);
    return s.str();
}

// The text with its comments replaced by spaces; throws on an unclosed /*.
std::string strip_comments(const std::string& text, const std::string& path) {
    std::string out(text);
    for (std::size_t i = 0; i + 1 < out.size(); ++i) {
        if (out[i] == '/' && out[i + 1] == '/') {
            while (i < out.size() && out[i] != '\n') out[i++] = ' ';
        } else if (out[i] == '/' && out[i + 1] == '*') {
            const std::size_t end = out.find("*/", i + 2);
            if (end == std::string::npos) throw std::runtime_error(path + ": an unclosed /*");
            for (std::size_t k = i; k < end + 2; ++k)
                if (out[k] != '\n') out[k] = ' ';
            i = end + 1;
        }
    }
    return out;
}

std::uint32_t parse_word(const std::string& token, int bits, const std::string& where) {
    if (token[0] == '@') throw std::runtime_error(where + ": addresses (@) are not supported");
    std::uint64_t value = 0;
    bool digits = false;
    for (char ch : token) {
        if (ch == '_' && digits) continue;  // Verilog's digit separator
        if (!std::isxdigit(static_cast<unsigned char>(ch)))
            throw std::runtime_error(where + ": '" + token + "' is not a hex word");
        const int d = std::isdigit(static_cast<unsigned char>(ch))
                          ? ch - '0'
                          : std::tolower(static_cast<unsigned char>(ch)) - 'a' + 10;
        value = value * 16 + static_cast<std::uint64_t>(d);
        digits = true;
        if (value >> bits) {
            throw std::runtime_error(where + ": " + token + " does not fit " +
                                     std::to_string(bits) + " bits");
        }
    }
    return static_cast<std::uint32_t>(value);
}

// ---------------------------------------------------------------- dither, shader

constexpr int kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

std::vector<BumpEntry> bump_from_words(const std::vector<std::uint32_t>& words) {
    const ShaderParams params = VideoModel::shader_params();
    std::vector<BumpEntry> bump;
    bump.reserve(words.size());
    for (std::uint32_t w : words) bump.push_back(unpack_bump(params, w));
    return bump;
}

std::vector<std::uint8_t> spec_bank(const std::vector<std::uint32_t>& words, int bank) {
    const std::size_t n = words.size() / 2;
    std::vector<std::uint8_t> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::uint8_t>(words[bank * n + i]);
    return out;
}

// The board's shader with the tables its RAMs load: the bump table's
// 2^(2B) words of 2P bits, the specular table's two banks of 2^S bytes.
ShaderModel shader_from_files(const std::string& bump, const std::string& spec) {
    const ShaderParams p = VideoModel::shader_params();
    const std::vector<std::uint32_t> bump_words =
        read_hex_words(bump, std::size_t{1} << (2 * p.bump_log2), 2 * p.pert_w);
    const std::vector<std::uint32_t> spec_words =
        read_hex_words(spec, std::size_t{2} << p.spec_a, 8);
    return ShaderModel(p, bump_from_words(bump_words), spec_bank(spec_words, 0),
                       spec_bank(spec_words, 1));
}

void check_tables(const VideoTables& t) {
    if (t.line.size() != video::kLineWords || t.asin.size() != video::kAsinWords) {
        throw std::invalid_argument("video tables: LINE must have 256 words and ASIN 512, got " +
                                    std::to_string(t.line.size()) + " and " +
                                    std::to_string(t.asin.size()));
    }
}

}  // namespace

// ---------------------------------------------------------------- tables

LineEntry line_entry(int j) {
    check_index("LINE", j, video::kLineWords);
    LineEntry e;
    if (j >= video::kRadius) return e;
    const double r = video::kRadius;
    e.alpha = radians_to_code(std::asin(j / r));
    e.k = static_cast<std::uint32_t>(
        std::round(std::ldexp(1.0, video::kFracBits) / std::sqrt(r * r - double(j) * j)));
    return e;
}

std::uint32_t asin_entry(int i) {
    check_index("ASIN", i, video::kAsinWords);
    return radians_to_code(std::asin((i + 0.5) / video::kAsinWords));
}

std::uint32_t pack_line(const LineEntry& e) {
    return (e.alpha & 0xFFFFU) | ((e.k & 0xFFFFU) << 16);
}

LineEntry unpack_line(std::uint32_t word) {
    return LineEntry{word & 0xFFFFU, word >> 16};
}

VideoTables video_tables() {
    VideoTables t;
    for (int j = 0; j < video::kLineWords; ++j) t.line.push_back(pack_line(line_entry(j)));
    for (int i = 0; i < video::kAsinWords; ++i) t.asin.push_back(asin_entry(i));
    return t;
}

std::string line_hex_text() {
    return hex_text(video_tables().line, 8);
}

std::string asin_hex_text() {
    return hex_text(video_tables().asin, 4);
}

std::vector<std::uint32_t> read_hex_words(const std::string& path, std::size_t words, int bits) {
    std::istringstream in(strip_comments(slurp(path), path));
    std::vector<std::uint32_t> out;
    std::string token;
    while (in >> token) {
        out.push_back(parse_word(token, bits, path + ": word " + std::to_string(out.size())));
    }
    if (out.size() != words) {
        throw std::runtime_error(path + ": " + std::to_string(out.size()) + " words, expected " +
                                 std::to_string(words) + " (make prom regenerates the tables)");
    }
    return out;
}

// ---------------------------------------------------------------- scene

ScenePixel scene_steps(const VideoTables& tables, int x, int y) {
    check_tables(tables);
    check_index("scene x", x, video::kWidth);
    check_index("scene y", y, video::kHeight);
    ScenePixel p;
    p.dy = video::kCentreY - y;
    p.j = std::abs(p.dy);
    p.dx = x - video::kCentreX;
    const LineEntry line = unpack_line(tables.line[static_cast<std::size_t>(p.j)]);
    p.t = static_cast<std::int64_t>(p.dx) * line.k;
    const std::int64_t mag = p.t < 0 ? -p.t : p.t;
    p.fg = p.j < video::kRadius && mag < (std::int64_t{1} << video::kFracBits);
    if (!p.fg) return p;
    p.alpha = p.dy >= 0 ? line.alpha & kAngleMask : negate_angle(line.alpha);
    p.i = static_cast<std::uint32_t>(mag >> (video::kFracBits - video::kAsinLog2));
    const std::uint32_t beta_i = tables.asin[p.i];
    p.beta = p.t >= 0 ? beta_i & kAngleMask : negate_angle(beta_i);
    p.u = p.beta >> (video::kAngleW - 8);
    p.v = p.alpha >> (video::kAngleW - 8);
    return p;
}

ShaderPixelIn scene_pixel(const VideoTables& tables, int x, int y) {
    const ScenePixel s = scene_steps(tables, x, y);
    ShaderPixelIn px;
    px.alpha_n = s.alpha;
    px.beta_n = s.beta;
    px.u = s.u;
    px.v = s.v;
    px.fg = s.fg;
    px.sof = x == 0 && y == 0;
    px.eol = x == video::kWidth - 1;
    return px;
}

// ---------------------------------------------------------------- light

std::uint32_t half_angle(std::uint32_t code) {
    const std::int32_t half = 1 << (video::kAngleW - 1);
    const std::int32_t s =
        static_cast<std::int32_t>(code & kAngleMask) - (code & half ? 2 * half : 0);
    const std::int32_t floor_half = s >= 0 ? s / 2 : -((1 - s) / 2);  // floor(s / 2)
    return static_cast<std::uint32_t>(floor_half) & kAngleMask;
}

VideoLight frame_light(const VideoLightParams& params, std::uint64_t n) {
    VideoLight l;
    l.alpha_l = params.alpha_l & kAngleMask;
    // Mod 2^64 and then mod 2^A: the same, 2^A dividing 2^64.
    l.beta_l = static_cast<std::uint32_t>((params.beta_l0 + n * params.step) & kAngleMask);
    l.alpha_h = half_angle(l.alpha_l);
    l.beta_h = half_angle(l.beta_l);
    return l;
}

// ---------------------------------------------------------------- pixels out

int bayer4(int x, int y) {
    return kBayer[y & 3][x & 3];
}

std::uint8_t dither4(std::uint8_t level, int x, int y) {
    return static_cast<std::uint8_t>((15 * level + 16 * bayer4(x, y) + 15) >> 8);
}

bool operator==(const Rgb4& a, const Rgb4& b) {
    return a.r == b.r && a.g == b.g && a.b == b.b;
}

void Crc32::update(std::uint8_t byte) {
    state_ ^= byte;
    for (int bit = 0; bit < 8; ++bit) state_ = (state_ >> 1) ^ (0xEDB88320U & (0U - (state_ & 1U)));
}

void Crc32::update(const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    for (std::size_t i = 0; i < size; ++i) update(p[i]);
}

void Crc32::update(const Rgb4& pixel) {
    update(static_cast<std::uint8_t>(((pixel.g & 0xFU) << 4) | (pixel.b & 0xFU)));
    update(static_cast<std::uint8_t>(pixel.r & 0xFU));
}

std::uint32_t crc32(const std::string& bytes) {
    Crc32 c;
    c.update(bytes.data(), bytes.size());
    return c.value();
}

// ---------------------------------------------------------------- the board

VideoFiles VideoFiles::in(const std::string& dir) {
    const std::string d = dir.empty() || dir.back() == '/' ? dir : dir + "/";
    return {d + video::kLineFile, d + video::kAsinFile, d + video::kBumpFile, d + video::kSpecFile};
}

ShaderParams VideoModel::shader_params() {
    ShaderParams p;
    p.widths = Widths{video::kAngleW, 12};
    p.unit = ShaderUnit::paper7;
    p.bump_log2 = video::kBumpLog2;
    p.pert_w = 8;
    p.spec_a = 10;
    p.pixel_lh = false;
    return p;
}

VideoModel::VideoModel(const VideoFiles& files, const VideoLightParams& light)
    : tables_{read_hex_words(files.line, video::kLineWords, 32),
              read_hex_words(files.asin, video::kAsinWords, 16)},
      shader_(shader_from_files(files.bump, files.spec)),
      light_(light) {}

VideoModel::VideoModel(VideoTables tables, std::vector<BumpEntry> bump,
                       std::vector<std::uint8_t> spec0, std::vector<std::uint8_t> spec1,
                       const VideoLightParams& light)
    : tables_(std::move(tables)),
      shader_(shader_params(), std::move(bump), std::move(spec0), std::move(spec1)),
      light_(light) {
    check_tables(tables_);
}

ShaderConfig VideoModel::config(std::uint64_t n) const {
    const VideoLight l = frame_light(light_, n);
    ShaderConfig c;  // the reset values of COLOUR, WEIGHTS, BACKGROUND, SPEC_BANK
    c.alpha_l = l.alpha_l;
    c.beta_l = l.beta_l;
    c.alpha_h = l.alpha_h;
    c.beta_h = l.beta_h;
    return c;
}

Rgb VideoModel::shade(std::uint64_t n, int x, int y) const {
    return shader_.shade(config(n), scene_pixel(tables_, x, y));
}

Rgb4 VideoModel::pixel(std::uint64_t n, int x, int y) const {
    const Rgb c = shade(n, x, y);
    return Rgb4{dither4(c.r, x, y), dither4(c.g, x, y), dither4(c.b, x, y)};
}

VideoFrame VideoModel::frame(std::uint64_t n) const {
    VideoFrame f;
    f.n = n;
    f.light = frame_light(light_, n);
    const ShaderConfig c = config(n);
    f.pixels.reserve(static_cast<std::size_t>(video::kWidth) * video::kHeight);
    Crc32 crc;
    for (int y = 0; y < video::kHeight; ++y) {
        for (int x = 0; x < video::kWidth; ++x) {
            const Rgb s = shader_.shade(c, scene_pixel(tables_, x, y));
            const Rgb4 q{dither4(s.r, x, y), dither4(s.g, x, y), dither4(s.b, x, y)};
            f.pixels.push_back(q);
            crc.update(q);
        }
    }
    f.crc = crc.value();
    return f;
}

}  // namespace polardot
