// SPDX-License-Identifier: Apache-2.0
// polardot-prom: writes PROM1's $readmemh file from table_word(), the same
// function the golden model builds its table with.
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <sstream>

#include "polardot/output_file.hpp"
#include "polardot/prom_hex.hpp"
#include "polardot/tool_cli.hpp"
#include "polardot/widths.hpp"

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-prom: write the quarter-wave cosine table that PROM1 loads with $readmemh.\n"
        "Word r is min(round(2^COS_W cos(2 pi r / 2^ANGLE_W)), 2^COS_W - 1), r < 2^(ANGLE_W-2)."};
    polardot::Widths widths;
    std::string output;
    std::string check;
    app.add_option("--angle-w", widths.angle_w, "angle code width ANGLE_W")
        ->capture_default_str()
        ->check(CLI::Range(polardot::Widths::kMinAngleW, polardot::Widths::kMaxAngleW));
    app.add_option("--cos-w", widths.cos_w, "PROM word width COS_W")
        ->capture_default_str()
        ->check(CLI::Range(polardot::Widths::kMinCosW, polardot::Widths::kMaxCosW));
    auto* out_opt = app.add_option("-o,--output", output,
                                   "file to write, or - for standard output "
                                   "(written to a temporary file, renamed on success)");
    auto* check_opt = app.add_option("--check", check,
                                     "compare FILE with a fresh table instead of writing; "
                                     "exit 1 when they differ");
    out_opt->excludes(check_opt);
    bool print_name = false;
    app.add_flag("--name", print_name, "print the canonical file name for these widths and exit");

    if (const int rc = polardot::parse_command_line(app, argc, argv, "polardot-prom"); rc >= 0) {
        return rc;
    }
    if (print_name) {
        std::cout << polardot::prom_hex_name(widths) << '\n';
        return 0;
    }
    if (output.empty() && check.empty()) {
        std::cerr << "polardot-prom: give --output FILE (or -) or --check FILE\n";
        return 2;
    }
    try {
        const std::string text = polardot::prom_hex_text(widths);
        if (!check.empty()) {
            std::ifstream in(check, std::ios::binary);
            if (!in) {
                std::cerr << "polardot-prom: cannot read " << check << '\n';
                return 2;
            }
            std::ostringstream have;
            have << in.rdbuf();
            if (have.str() != text) {
                std::cerr << "polardot-prom: " << check
                          << " differs from a fresh table for ANGLE_W=" << widths.angle_w
                          << " COS_W=" << widths.cos_w << "; run 'make prom' to regenerate it\n";
                return 1;
            }
            std::cerr << "polardot-prom: " << check << " matches\n";
            return 0;
        }
        polardot::OutputFile out(output);
        out.stream() << text;
        out.commit();
    } catch (const std::exception& e) {
        std::cerr << "polardot-prom: " << e.what() << '\n';
        return 2;
    }
    return 0;
}
