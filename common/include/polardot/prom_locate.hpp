// SPDX-License-Identifier: Apache-2.0
// Finding PROM1's table at run time, and checking it before a simulation.
//
// The Verilated blocks load PROM1 with $readmemh from the path in the
// plusarg +polardot_prom=<path> (rtl/polardot_rom.v); this is where that
// path comes from.  The order (docs/formats.md, "Where the tools find the
// table"):
//   1. the tool's --prom-dir DIR (set_prom_dir()); the file must be there
//   2. the environment variable POLARDOT_PROM_DIR
//   3. <directory of the executable>/prom/      (the build copies rtl/prom/*.hex there)
//   4. <directory of the executable>/../share/polardot/prom/   (cmake --install)
// Of 2-4 the first directory that holds the file wins.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "polardot/widths.hpp"

namespace polardot {

// A missing, unreadable or wrong table; the message names the file and
// `make prom`.
class PromError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The directory of the running executable (/proc/self/exe), "" if unknown.
std::string executable_dir();

// The file for these widths, by the order above; throws PromError naming
// every place looked in.
std::string locate_prom(const Widths& widths, const std::string& prom_dir_option);

// Compares the file with the golden model's table word by word; throws
// PromError on a missing or unreadable file, a word that is not hex, the
// wrong number of words, the wrong number of digits (another COS_W) or a
// word that differs.
void check_prom_file(const std::string& path, const Widths& widths);

// The --prom-dir of this process ("" without one), for prom_table().
void set_prom_dir(const std::string& dir);

// locate_prom() then check_prom_file(), once per widths in a process
// (thread-safe); what BlockDut passes to the model as +polardot_prom=.
std::string prom_table(const Widths& widths);

// The plusarg that points a Verilated model at the table.
std::string prom_plusarg(const std::string& path);

// The help of --prom-dir: the lookup order.
extern const char* const kPromLookupHelp;

}  // namespace polardot
