// SPDX-License-Identifier: Apache-2.0
#include "polardot/render/image.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "polardot/output_file.hpp"

namespace polardot::render {

namespace {
struct FileCloser {
    void operator()(std::FILE* f) const {
        if (f) std::fclose(f);
    }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

[[noreturn]] void png_fail(png_structp png, png_const_charp message) {
    // libpng calls this on an error; jump back to the setjmp of the caller.
    auto* what = static_cast<std::string*>(png_get_error_ptr(png));
    if (what) *what = message;
    png_longjmp(png, 1);
}
void png_warn(png_structp, png_const_charp) {}
}  // namespace

double HeightMap::sample(double u, double v) const {
    const double x = (u - std::floor(u)) * width - 0.5;
    const double y = (v - std::floor(v)) * height - 0.5;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    auto px = [&](int xi, int yi) {
        xi = ((xi % width) + width) % width;
        yi = ((yi % height) + height) % height;
        return static_cast<double>(h[static_cast<std::size_t>(yi) * width + xi]);
    };
    return (1 - fy) * ((1 - fx) * px(x0, y0) + fx * px(x0 + 1, y0)) +
           fy * ((1 - fx) * px(x0, y0 + 1) + fx * px(x0 + 1, y0 + 1));
}

namespace {
// libpng's write callback: the encoded bytes go to memory, and from there
// through the output layer in one piece.
void append_bytes(png_structp png, png_bytep data, png_size_t size) {
    auto* bytes = static_cast<std::string*>(png_get_io_ptr(png));
    bytes->append(reinterpret_cast<const char*>(data), size);
}
void no_flush(png_structp) {}

std::string encode_png(const std::string& path, const RgbImage& image) {
    std::string bytes;
    std::string what;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &what, png_fail, png_warn);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
        png_destroy_write_struct(&png, nullptr);
        throw std::runtime_error("libpng: out of memory writing " + path);
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw std::runtime_error("libpng: " + what + " writing " + path);
    }
    png_set_write_fn(png, &bytes, append_bytes, no_flush);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
                 static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y) {
        png_write_row(png, &image.rgb[static_cast<std::size_t>(y) * image.width * 3]);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return bytes;
}
}  // namespace

void write_png(const std::string& path, const RgbImage& image) {
    const std::string bytes = encode_png(path, image);
    OutputFile out(path);
    out.write(bytes.data(), bytes.size());
    out.commit();
}

HeightMap read_grey_png(const std::string& path) {
    File f(std::fopen(path.c_str(), "rb"));
    if (!f) throw std::runtime_error("cannot read bump map " + path);
    unsigned char sig[8] = {};
    if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
        throw std::runtime_error("bump map " + path + " is not a PNG file");
    }
    std::string what;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &what, png_fail, png_warn);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        throw std::runtime_error("libpng: out of memory reading " + path);
    }
    HeightMap map;
    std::vector<png_byte> row;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw std::runtime_error("bump map " + path + ": " + what);
    }
    png_init_io(png, f.get());
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);
    // Any PNG becomes 8-bit grey: palette expanded, alpha dropped, colour
    // turned to luminance, 16-bit stripped.
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_strip_alpha(png);
    const png_byte colour = png_get_color_type(png, info);
    if (colour & PNG_COLOR_MASK_COLOR) png_set_rgb_to_gray_fixed(png, 1, -1, -1);
    png_read_update_info(png, info);
    map.width = static_cast<int>(png_get_image_width(png, info));
    map.height = static_cast<int>(png_get_image_height(png, info));
    if (map.width < 2 || map.height < 2 || map.width > 16384 || map.height > 16384) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw std::runtime_error("bump map " + path + ": size " + std::to_string(map.width) + "x" +
                                 std::to_string(map.height) + " outside 2..16384");
    }
    row.resize(png_get_rowbytes(png, info));
    map.h.resize(static_cast<std::size_t>(map.width) * map.height);
    for (int y = 0; y < map.height; ++y) {
        png_read_row(png, row.data(), nullptr);
        for (int x = 0; x < map.width; ++x) {
            map.h[static_cast<std::size_t>(y) * map.width + x] =
                static_cast<float>(row[static_cast<std::size_t>(x)]) / 255.0F;
        }
    }
    png_destroy_read_struct(&png, &info, nullptr);
    return map;
}

double psnr(const RgbImage& a, const RgbImage& b) {
    if (a.rgb.size() != b.rgb.size()) throw std::invalid_argument("psnr: sizes differ");
    double sum = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) {
        const double e = static_cast<double>(a.rgb[i]) - b.rgb[i];
        sum += e * e;
    }
    if (sum == 0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(255.0 * 255.0 / (sum / static_cast<double>(a.rgb.size())));
}

int worst_difference(const RgbImage& a, const RgbImage& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        worst = std::max(worst, std::abs(a.rgb[i] - b.rgb[i]));
    return worst;
}

RgbImage error_map(const RgbImage& a, const RgbImage& b, int gain) {
    RgbImage e(a.width, a.height);
    for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
        int m = 0;
        for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(a.rgb[i + c] - b.rgb[i + c]));
        const auto v = static_cast<std::uint8_t>(std::min(255, m * gain));
        e.rgb[i] = e.rgb[i + 1] = e.rgb[i + 2] = v;
    }
    return e;
}

}  // namespace polardot::render
