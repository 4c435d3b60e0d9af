// SPDX-License-Identifier: Apache-2.0
#include "polardot/tool_cli.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "polardot/output_file.hpp"
#include "polardot/prom_locate.hpp"

#ifndef POLARDOT_VERSION
#error "POLARDOT_VERSION must come from CMakeLists.txt's project(VERSION)"
#endif

namespace polardot {

namespace {

// Optimal string alignment distance: insertions, deletions, substitutions
// and swaps of two neighbours each cost 1.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i) {
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[n][m];
}

bool is_number(const std::string& s) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return end != s.c_str() && *end == '\0';
}

}  // namespace

const char* project_version() {
    return POLARDOT_VERSION;
}

std::string unknown_option_message(const CLI::App& app, int argc, const char* const* argv) {
    std::vector<std::string> longs;
    std::vector<std::string> shorts;
    for (const CLI::Option* opt : app.get_options()) {
        for (const auto& l : opt->get_lnames()) longs.push_back(l);
        for (const auto& s : opt->get_snames()) shorts.push_back(s);
    }
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--") break;
        if (arg.size() < 2 || arg[0] != '-' || is_number(arg)) continue;
        if (arg[1] != '-') {  // -x, -xVALUE: CLI11 reads the first letter as the option
            const std::string name = arg.substr(1, 1);
            if (std::find(shorts.begin(), shorts.end(), name) != shorts.end()) continue;
            return "unknown option -" + name + (arg.size() > 2 ? " (in " + arg + ")" : "");
        }
        const std::string name = arg.substr(
            2, arg.find('=') == std::string::npos ? std::string::npos : arg.find('=') - 2);
        if (std::find(longs.begin(), longs.end(), name) != longs.end()) continue;
        std::size_t best = 3;
        std::vector<std::string> nearest;
        for (const auto& l : longs) {
            std::size_t d = edit_distance(name, l);
            // One name begins the other (--stall, --output-file): a near miss too.
            const bool prefix = (name.size() >= 2 && l.compare(0, name.size(), name) == 0) ||
                                (l.size() >= 3 && name.compare(0, l.size(), l) == 0);
            if (prefix) d = std::min(d, std::size_t{2});
            if (d < best) {
                best = d;
                nearest.clear();
            }
            if (d == best && std::find(nearest.begin(), nearest.end(), l) == nearest.end()) {
                nearest.push_back(l);
            }
        }
        std::string msg = "unknown option --" + name;
        if (nearest.empty()) return msg + " (--help lists the options)";
        msg += "; did you mean";
        for (std::size_t k = 0; k < nearest.size(); ++k) {
            msg += (k == 0 ? " --" : " or --") + nearest[k];
        }
        return msg + "?";
    }
    return {};
}

int parse_command_line(CLI::App& app, int argc, char** argv, const std::string& program) {
    check_standard_output_at_exit(program);
    app.set_version_flag("--version", program + " " + project_version(),
                         "print the program's name and version and exit");
    if (const std::string why = unknown_option_message(app, argc, argv); !why.empty()) {
        std::cerr << program << ": " << why << '\n';
        return 2;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    return -1;
}

CLI::Option* add_prom_dir_option(CLI::App& app, std::string& dir) {
    return app.add_option("--prom-dir", dir, kPromLookupHelp);
}

}  // namespace polardot
