// SPDX-License-Identifier: Apache-2.0
#include "video/frame_compare.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <stdexcept>

namespace polardot::sim {

namespace {

std::string levels(const Rgb4& p) {
    return std::to_string(p.r) + " " + std::to_string(p.g) + " " + std::to_string(p.b);
}

std::string hex32(std::uint32_t v) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%08x", static_cast<unsigned>(v));
    return text;
}

// The conversion at pattern[at] (a '%' not followed by '%'): its width and
// zero flag, and where it ends; throws unless it is %d, %Nd or %0Nd.
struct Conversion {
    bool zero = false;
    int width = 0;
    std::size_t end = 0;
};
Conversion parse_conversion(const std::string& pattern, std::size_t at) {
    Conversion c;
    std::size_t i = at + 1;
    if (i < pattern.size() && pattern[i] == '0') {
        c.zero = true;
        ++i;
    }
    while (i < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[i])) &&
           c.width < 100) {
        c.width = c.width * 10 + (pattern[i++] - '0');
    }
    if (i >= pattern.size() || pattern[i] != 'd' || c.width > 20) {
        throw std::invalid_argument("--png " + pattern +
                                    ": the pattern's conversion must be %d, %Nd or %0Nd "
                                    "(N at most 20; %% for a percent sign)");
    }
    c.end = i + 1;
    return c;
}

}  // namespace

FrameCheck compare_frame(const CapturedFrame& got, const VideoFrame& want, std::size_t show) {
    FrameCheck check;
    check.index = got.index;
    check.model_crc = want.crc;
    check.light = want.light;
    Crc32 crc;
    const std::size_t n = std::min(got.pixels.size(), want.pixels.size());
    for (std::size_t i = 0; i < n; ++i) {
        const Rgb4& g = got.pixels[i];
        crc.update(g);
        ++check.pixels;
        if (g == want.pixels[i]) continue;
        if (check.differing++ < show) {
            const std::size_t x = i % video::kWidth, y = i / video::kWidth;
            check.first.push_back("(" + std::to_string(x) + ", " + std::to_string(y) + "): board " +
                                  levels(g) + ", model " + levels(want.pixels[i]));
        }
    }
    check.captured_crc = crc.value();
    if (got.pixels.size() != want.pixels.size()) {
        check.differing += want.pixels.size() > n ? want.pixels.size() - n : 0;
        check.first.push_back("the frame has " + std::to_string(got.pixels.size()) +
                              " pixels, the model's " + std::to_string(want.pixels.size()));
    }
    return check;
}

void compare_done(FrameCheck& check, const FrameDone& done, const VideoFrame& want) {
    check.done = done;
    auto expect = [&](const char* name, std::uint32_t board, std::uint32_t model, bool hex) {
        if (board == model) return;
        check.done_problems.push_back(std::string(name) + " " +
                                      (hex ? hex32(board) : std::to_string(board)) + ", model " +
                                      (hex ? hex32(model) : std::to_string(model)));
    };
    expect("frame_n_o", done.frame_n, static_cast<std::uint32_t>(want.n & 0xFFFFU), false);
    expect("crc_o", done.crc, want.crc, true);
    expect("alpha_l_o", done.alpha_l, want.light.alpha_l, false);
    expect("beta_l_o", done.beta_l, want.light.beta_l, false);
}

render::RgbImage frame_image(const std::vector<Rgb4>& pixels, int width, int height) {
    render::RgbImage img(width, height);
    const std::size_t n = std::min(pixels.size(), static_cast<std::size_t>(width) * height);
    for (std::size_t i = 0; i < n; ++i) {
        img.rgb[3 * i] = static_cast<std::uint8_t>(17 * (pixels[i].r & 0xFU));
        img.rgb[3 * i + 1] = static_cast<std::uint8_t>(17 * (pixels[i].g & 0xFU));
        img.rgb[3 * i + 2] = static_cast<std::uint8_t>(17 * (pixels[i].b & 0xFU));
    }
    return img;
}

void check_frame_pattern(const std::string& pattern) {
    int conversions = 0;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') continue;
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            ++i;
            continue;
        }
        i = parse_conversion(pattern, i).end - 1;
        ++conversions;
    }
    if (conversions != 1) {
        throw std::invalid_argument("--png " + pattern +
                                    ": the pattern needs one %d for the frame number, it has " +
                                    std::to_string(conversions));
    }
}

std::string frame_file(const std::string& pattern, std::uint64_t frame) {
    check_frame_pattern(pattern);
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            out += pattern[i];
        } else if (pattern[i + 1] == '%') {
            out += '%';
            ++i;
        } else {
            const Conversion c = parse_conversion(pattern, i);
            std::string digits = std::to_string(frame);
            if (static_cast<int>(digits.size()) < c.width)
                digits.insert(0, static_cast<std::size_t>(c.width) - digits.size(),
                              c.zero ? '0' : ' ');
            out += digits;
            i = c.end - 1;
        }
    }
    return out;
}

}  // namespace polardot::sim
