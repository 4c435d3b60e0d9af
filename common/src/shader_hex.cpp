// SPDX-License-Identifier: Apache-2.0
// The shader's table files (golden/include/polardot/shader.hpp), written
// through the output layer. Here and not in polardot_golden, which does not
// depend on the output layer (polardot_common depends on it).
#include <string>

#include "polardot/output_file.hpp"
#include "polardot/shader.hpp"

namespace polardot {

namespace {
void write_text(const std::string& path, const std::string& text) {
    OutputFile out(path);
    out.write(text.data(), text.size());
    out.commit();
}
}  // namespace

void write_spec_hex(const std::string& path, const std::vector<std::uint8_t>& bank0,
                    const std::vector<std::uint8_t>& bank1) {
    write_text(path, spec_hex_text(bank0, bank1));
}

void write_bump_hex(const std::string& path, const ShaderParams& params,
                    const std::vector<BumpEntry>& table) {
    write_text(path, bump_hex_text(params, table));
}

}  // namespace polardot
