// SPDX-License-Identifier: Apache-2.0
#include "harness/stream.hpp"

namespace polardot::sim {

std::string describe(const Fig2Registers& r) {
    std::ostringstream s;
    s << "rg1..4=" << r.rg1 << "," << r.rg2 << "," << r.rg3 << "," << r.rg4 << " busy=" << r.busy
      << " phase=" << r.phase << " rd=" << r.rd_valid << "/" << r.rd_sel << " rg5..7=" << r.rg5
      << "," << r.rg6 << "," << r.rg7 << " v=" << r.rg567_valid << " out=" << r.out_valid << "/"
      << r.dot;
    return s.str();
}

}  // namespace polardot::sim
