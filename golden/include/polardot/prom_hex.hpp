// SPDX-License-Identifier: Apache-2.0
// The text of PROM1's $readmemh file, from table_word().
#pragma once

#include <string>

#include "polardot/widths.hpp"

namespace polardot {

// A comment line naming the widths, then one hex word per line, 2^(angle_w-2)
// words, ceil(cos_w / 4) digits each, lower case.
std::string prom_hex_text(const Widths& widths);

// File name of the committed table: "polardot_cos_a12_c12.hex".
std::string prom_hex_name(const Widths& widths);

}  // namespace polardot
