// SPDX-License-Identifier: Apache-2.0
// polardot-shader-tables: writes the shader's two $readmemh tables
// (docs/formats.md, "The shader"): the bump table of Kim's angular
// perturbation from procedural dimples, and the two specular banks for
// Blinn's exponents, from the functions the golden model's tests and
// polardot-shade use.  --check compares committed files with a fresh
// generation (exit 1 when they differ).
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "polardot/fresh_check.hpp"
#include "polardot/shader.hpp"
#include "polardot/tool_cli.hpp"

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-shader-tables: write the shader's bump table (procedural dimples, Kim's angular\n"
        "perturbation) and its specular table (two banks of Blinn's (N.H)^n), as $readmemh files.\n"
        "Exit 0: written (--check: the files equal a fresh generation); 1: --check found a\n"
        "difference; 2: bad options, an unreadable file or a write error."};
    polardot::ShaderParams params;
    double strength = 16.0;
    double exponent0 = 32.0, exponent1 = 8.0;
    std::string bump_file, spec_file;
    bool check = false;
    app.add_option("--bump", bump_file, "the bump table's file");
    app.add_option("--spec", spec_file, "the specular table's file");
    app.add_option("--bump-log2", params.bump_log2, "B: the tile is 2^B texels square")
        ->capture_default_str();
    app.add_option("--pert-w", params.pert_w, "P: bits of a perturbation angle")
        ->capture_default_str();
    app.add_option("--spec-a", params.spec_a, "S: 2^S entries a bank")->capture_default_str();
    app.add_option("--angle-w", params.widths.angle_w, "ANGLE_W")->capture_default_str();
    app.add_option("--cos-w", params.widths.cos_w, "COS_W")->capture_default_str();
    app.add_option("--strength", strength, "angle codes of perturbation per unit of slope")
        ->capture_default_str();
    app.add_option("--exponent0", exponent0, "Blinn's n for bank 0")->capture_default_str();
    app.add_option("--exponent1", exponent1, "Blinn's n for bank 1")->capture_default_str();
    app.add_flag("--check", check, "compare the files with a fresh generation instead of writing");
    if (const int rc = polardot::parse_command_line(app, argc, argv, "polardot-shader-tables");
        rc >= 0) {
        return rc;
    }
    if (bump_file.empty() && spec_file.empty()) {
        std::cerr << "polardot-shader-tables: give --bump FILE, --spec FILE or both\n";
        return 2;
    }
    try {
        params.validate();
        const auto write_bump = [&](const std::string& path) {
            polardot::write_bump_hex(path, params, polardot::dimple_bump_table(params, strength));
        };
        const auto write_spec = [&](const std::string& path) {
            polardot::write_spec_hex(path, polardot::blinn_spec_bank(params.spec_a, exponent0),
                                     polardot::blinn_spec_bank(params.spec_a, exponent1));
        };
        const char* tool = "polardot-shader-tables";
        const int bump = polardot::write_or_check(tool, bump_file, check, "bump table", write_bump);
        const int spec =
            polardot::write_or_check(tool, spec_file, check, "specular table", write_spec);
        return bump | spec;
    } catch (const std::exception& e) {
        std::cerr << "polardot-shader-tables: " << e.what() << '\n';
        return 2;
    }
}
