// SPDX-License-Identifier: Apache-2.0
// The video board's table files (golden/include/polardot/video.hpp), written
// through the output layer, as common/src/shader_hex.cpp writes the shader's.
#include <string>

#include "polardot/output_file.hpp"
#include "polardot/video.hpp"

namespace polardot {

namespace {
void write_text(const std::string& path, const std::string& text) {
    OutputFile out(path);
    out.write(text.data(), text.size());
    out.commit();
}
}  // namespace

void write_line_hex(const std::string& path) {
    write_text(path, line_hex_text());
}

void write_asin_hex(const std::string& path) {
    write_text(path, asin_hex_text());
}

}  // namespace polardot
