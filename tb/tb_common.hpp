// Helpers shared by the tests.
#pragma once

#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace polardot::tb {

// The seed of a seeded test: POLARDOT_SEED from the environment when set
// (to replay or vary a run), else the test's fixed default.  Every failure
// message prints it.
inline std::uint64_t test_seed(std::uint64_t fallback) {
    if (const char* s = std::getenv("POLARDOT_SEED")) return std::strtoull(s, nullptr, 0);
    return fallback;
}

// The whole file, bytes as they are ("" when it cannot be read).
inline std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs a shell command; its exit status, or -1 when it did not exit.
inline int run_shell(const std::string& cmd) {
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

}  // namespace polardot::tb
