// SPDX-License-Identifier: Apache-2.0
// polardot-video-tables: writes the video board's two $readmemh tables
// (docs/formats.md, "The scene: a sphere's normals, computed per pixel"):
// the line table LINE[j] = {k_j, alpha_j} and the arcsine table ASIN[i],
// from the functions the golden model's tests use.  --check compares
// committed files with a fresh generation (exit 1 when they differ).
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "polardot/fresh_check.hpp"
#include "polardot/tool_cli.hpp"
#include "polardot/video.hpp"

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
        const char* tool = "polardot-video-tables";
        const int line =
            polardot::write_or_check(tool, line_file, check, "line table",
                                     [](const std::string& p) { polardot::write_line_hex(p); });
        const int asin =
            polardot::write_or_check(tool, asin_file, check, "arcsine table",
                                     [](const std::string& p) { polardot::write_asin_hex(p); });
        return line | asin;
    } catch (const std::exception& e) {
        std::cerr << "polardot-video-tables: " << e.what() << '\n';
        return 2;
    }
}
