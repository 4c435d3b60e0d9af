// Helpers shared by the tests.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <string>

namespace polardot::tb {

// The seed of a seeded test: POLARDOT_SEED from the environment when set
// (to replay or vary a run), else the test's fixed default.  Every failure
// message prints it.
inline std::uint64_t test_seed(std::uint64_t fallback) {
    if (const char* s = std::getenv("POLARDOT_SEED")) return std::strtoull(s, nullptr, 0);
    return fallback;
}

}  // namespace polardot::tb
