// SPDX-License-Identifier: Apache-2.0
// The table tools' --check (polardot-shader-tables, polardot-video-tables):
// write a table, or compare a committed file with a fresh generation.
#pragma once

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace polardot {

// The whole file; throws std::runtime_error naming it when it cannot be read.
inline std::string read_whole_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Whether `path` equals what `write` writes: the committed file is read
// first (a missing one throws before anything is written), the fresh one
// goes to a scratch file beside it, which is removed.
template <class Write>
bool same_as_fresh(const std::string& path, Write write) {
    const std::string committed = read_whole_file(path);
    const std::string scratch = path + ".fresh.tmp";
    write(scratch);
    const bool same = read_whole_file(scratch) == committed;
    std::filesystem::remove(scratch);
    return same;
}

// `write` into `path` (nothing when it is empty), or with `check` compare:
// 0 written or equal, 1 differs (said on stderr as `tool`'s, naming `what`).
template <class Write>
int write_or_check(const char* tool, const std::string& path, bool check, const char* what,
                   Write write) {
    if (path.empty()) return 0;
    if (!check) {
        write(path);
        return 0;
    }
    if (same_as_fresh(path, write)) return 0;
    std::cerr << tool << ": " << path << " differs from a fresh " << what
              << " (make prom regenerates it)\n";
    return 1;
}

}  // namespace polardot
