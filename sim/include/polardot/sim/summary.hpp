// The run summary polardot-sim prints on standard error.
#pragma once

#include <ostream>
#include <string>

#include "polardot/sim/stream.hpp"

namespace polardot::sim {

void print_summary(std::ostream& out, const std::string& program, const std::string& design,
                   const Widths& widths, const StreamReport& report);

}  // namespace polardot::sim
