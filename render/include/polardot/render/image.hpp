// SPDX-License-Identifier: Apache-2.0
// 8-bit RGB images written as PNG, and grey-scale PNG bump maps read, with
// Debian's libpng.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace polardot::render {

struct RgbImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // row-major, 3 bytes a pixel
    RgbImage(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
    std::uint8_t* at(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

// Heights in [0, 1], row-major.
struct HeightMap {
    int width = 0, height = 0;
    std::vector<float> h;
    // Bilinear, wrapping at the edges; u, v in [0, 1).
    double sample(double u, double v) const;
};

// Through the output layer (polardot/output_file.hpp): a temporary renamed
// into place, or in place for a device or FIFO.  Throws std::runtime_error
// naming the file and what is wrong.
void write_png(const std::string& path, const RgbImage& image);
HeightMap read_grey_png(const std::string& path);

// PSNR of a against b over every colour byte, in dB (infinite when equal),
// and the largest difference of one byte.
double psnr(const RgbImage& a, const RgbImage& b);
int worst_difference(const RgbImage& a, const RgbImage& b);
// |a - b| of each byte times gain, as a grey image (the largest channel).
RgbImage error_map(const RgbImage& a, const RgbImage& b, int gain);

}  // namespace polardot::render
