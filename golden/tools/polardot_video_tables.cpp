// SPDX-License-Identifier: Apache-2.0
// polardot-video-tables: writes the video board's two $readmemh tables
// (docs/formats.md, "The scene: a sphere's normals, computed per pixel"):
// the line table LINE[j] = {k_j, alpha_j} and the arcsine table ASIN[i],
// from the functions the golden model's tests use.  --check compares
// committed files with a fresh generation (exit 1 when they differ).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "polardot/tool_cli.hpp"
#include "polardot/video.hpp"

namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Write through `write` into a scratch file beside `path`, compare, remove.
template <class Write>
bool same_as_fresh(const std::string& path, Write write) {
    const std::string fresh = slurp(path);  // first: a missing file is exit 2
    const std::string scratch = path + ".fresh.tmp";
    write(scratch);
    const bool same = slurp(scratch) == fresh;
    std::filesystem::remove(scratch);
    return same;
}

// 0 written or equal, 1 differs.
template <class Write>
int write_or_check(const std::string& path, bool check, const char* what, Write write) {
    if (path.empty()) return 0;
    if (!check) {
        write(path);
        return 0;
    }
    if (same_as_fresh(path, write)) return 0;
    std::cerr << "polardot-video-tables: " << path << " differs from a fresh " << what
              << " (make prom regenerates it)\n";
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-video-tables: write the video board's line table (256 words {k_j, alpha_j})\n"
        "and arcsine table (512 words beta_i) for the sphere of radius 200, as $readmemh files.\n"
        "Exit 0: written (--check: the files equal a fresh generation); 1: --check found a\n"
        "difference; 2: bad options, an unreadable file or a write error."};
    std::string line_file, asin_file;
    bool check = false;
    app.add_option("--line", line_file, "the line table's file (polardot_video_line_r200.hex)");
    app.add_option("--asin", asin_file, "the arcsine table's file (polardot_video_asin_q9.hex)");
    app.add_flag("--check", check, "compare the files with a fresh generation instead of writing");
    if (const int rc = polardot::parse_command_line(app, argc, argv, "polardot-video-tables");
        rc >= 0) {
        return rc;
    }
    if (line_file.empty() && asin_file.empty()) {
        std::cerr << "polardot-video-tables: give --line FILE, --asin FILE or both\n";
        return 2;
    }
    try {
        const int line = write_or_check(line_file, check, "line table",
                                        [](const std::string& p) { polardot::write_line_hex(p); });
        const int asin = write_or_check(asin_file, check, "arcsine table",
                                        [](const std::string& p) { polardot::write_asin_hex(p); });
        return line | asin;
    } catch (const std::exception& e) {
        std::cerr << "polardot-video-tables: " << e.what() << '\n';
        return 2;
    }
}
