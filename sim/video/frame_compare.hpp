// SPDX-License-Identifier: Apache-2.0
// A captured frame against VideoModel's frame n: pixel for pixel, and the
// values beside its frame_done pulse (frame_n, crc, alpha_l, beta_l)
// against the model's.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "polardot/render/image.hpp"
#include "polardot/video.hpp"
#include "video/beam_check.hpp"

namespace polardot::sim {

struct FrameCheck {
    std::uint64_t index = 0;
    std::uint64_t pixels = 0, differing = 0;
    std::vector<std::string> first;  // "(x, y): board r g b, model r g b", the first few
    std::uint32_t model_crc = 0, captured_crc = 0;  // the model's; of the pixels captured
    VideoLight light;                               // the model's
    std::optional<FrameDone> done;                  // the board's pulse, if it came
    std::vector<std::string> done_problems;         // its values against the model's
    bool passed() const { return differing == 0 && done && done_problems.empty(); }
};

// Pixels of `got` against `want`, the first `show` differences described.
FrameCheck compare_frame(const CapturedFrame& got, const VideoFrame& want, std::size_t show);
// The pulse's values against the model's frame (frame_n = n mod 2^16, the
// CRC, alpha_l and beta_l); fills check.done and check.done_problems.
void compare_done(FrameCheck& check, const FrameDone& done, const VideoFrame& want);

// 4-bit levels as 8-bit ones (x 17), for a PNG or a window.
render::RgbImage frame_image(const std::vector<Rgb4>& pixels, int width, int height);

// "out/f%04d.png" with frame 3 -> "out/f0003.png": the pattern's one
// conversion %d, %Nd or %0Nd (and %% for a percent sign). Throws
// std::invalid_argument for a pattern with none, two, or another one.
std::string frame_file(const std::string& pattern, std::uint64_t frame);
void check_frame_pattern(const std::string& pattern);

}  // namespace polardot::sim
