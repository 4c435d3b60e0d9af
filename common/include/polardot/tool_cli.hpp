// SPDX-License-Identifier: Apache-2.0
// What every polardot tool's command line shares: --version from the one
// project version (CMakeLists.txt, project(VERSION)), an unknown option
// named with the nearest valid one, --prom-dir, and the exit statuses
// (0 success, 2 bad options).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace polardot {

// "0.1.0": CMake's PROJECT_VERSION, compiled into tool_cli.cpp alone.
const char* project_version();

// The first option in argv (up to "--") that the app does not define, as
// "unknown option --unit; did you mean --units?" (nearest by edit
// distance <= 2, or a name it begins), or "" when every option is known.
// Values (anything not starting with '-', a lone "-", a number) are
// skipped.
std::string unknown_option_message(const CLI::App& app, int argc, const char* const* argv);

// Adds --version ("<program> <version>"), checks argv with
// unknown_option_message(), checks standard output at exit
// (check_standard_output_at_exit()), then parses.  Returns -1 when the tool should
// go on, else the exit status: 0 after --help or --version, 2 on an
// unknown option or a parse error (the message is on standard error,
// prefixed with the program name for an unknown option).
int parse_command_line(CLI::App& app, int argc, char** argv, const std::string& program);

// The --prom-dir DIR option (see polardot/prom_locate.hpp).
CLI::Option* add_prom_dir_option(CLI::App& app, std::string& dir);

}  // namespace polardot
