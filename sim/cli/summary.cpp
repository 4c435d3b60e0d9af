// SPDX-License-Identifier: Apache-2.0
#include "cli/summary.hpp"

#include <cmath>
#include <cstdio>

namespace polardot::sim {

namespace {
std::string fmt(const char* format, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}
}  // namespace

void print_summary(std::ostream& out, const std::string& program, const std::string& design,
                   const Widths& widths, const RunInput& input, const StreamReport& r) {
    const double lsb = std::ldexp(1.0, -widths.cos_w);
    out << program << ": design " << design << ", ANGLE_W=" << widths.angle_w
        << " COS_W=" << widths.cos_w << '\n';
    out << "  input units         " << input.units << '\n';
    out << "  PROM table          " << input.prom_table << '\n';
    out << "  vectors             " << r.vectors << '\n';
    out << "  results             " << r.results << '\n';
    out << "  clocks              " << r.clocks << '\n';
    out << "  clocks per result   " << fmt("%.2f", r.clocks_per_result()) << '\n';
    out << "  input gap clocks    " << r.in_gap_clocks << '\n';
    out << "  output stall clocks " << r.out_stall_clocks << '\n';
    out << "  mismatches          " << r.mismatches << " (golden model), " << r.cycle_mismatches
        << " (cycle model), " << r.protocol_errors << " (handshake), " << r.spurious
        << " spurious, " << r.lost << " lost\n";
    out << "  worst error         " << fmt("%.3f", r.error.worst_lsb) << " LSB ("
        << fmt("%.3g", r.error.worst_lsb * lsb) << ") vs double precision, at "
        << format_vector(r.error.worst_vector) << '\n';
    out << "  rms error           " << fmt("%.3f", r.error.rms_lsb()) << " LSB\n";
    out << "  results per second  "
        << fmt("%.3g", r.seconds > 0 ? static_cast<double>(r.results) / r.seconds : 0.0) << " ("
        << fmt("%.3f", r.seconds) << " s)\n";
    for (const auto& f : r.failures) out << "  FAIL " << f << '\n';
    out << (r.passed() ? "PASS" : "FAIL") << ": " << r.results << " results, " << r.mismatches
        << " mismatches\n";
}

}  // namespace polardot::sim
