// SPDX-License-Identifier: Apache-2.0
#include "cli/summary.hpp"

#include <cmath>
#include <cstdio>

#include "polardot/tool_cli.hpp"

namespace polardot::sim {

namespace {
std::string fmt(const char* format, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}
}  // namespace

namespace {
double results_per_second(const StreamReport& r) {
    return r.seconds > 0 ? static_cast<double>(r.results) / r.seconds : 0.0;
}
}  // namespace

void print_summary(std::ostream& out, const std::string& program, const std::string& design,
                   const Widths& widths, const RunInput& input, const StreamReport& r) {
    print_summary_head(out, program, design, widths, input);
    out << "  vectors             " << r.vectors << '\n';
    out << "  results             " << r.results << '\n';
    out << "  clocks              " << r.clocks << '\n';
    out << "  clocks per result   " << fmt("%.2f", r.clocks_per_result()) << '\n';
    out << "  input gap clocks    " << r.in_gap_clocks << '\n';
    out << "  output stall clocks " << r.out_stall_clocks << '\n';
    out << "  mismatches          " << r.mismatches << " (golden model), " << r.cycle_mismatches
        << " (cycle model), " << r.protocol_errors << " (handshake), " << r.spurious
        << " spurious, " << r.lost << " lost\n";
    print_summary_tail(out, widths, r, r.passed());
}

void print_summary_head(std::ostream& out, const std::string& program, const std::string& design,
                        const Widths& widths, const RunInput& input) {
    out << program << ": design " << design << ", ANGLE_W=" << widths.angle_w
        << " COS_W=" << widths.cos_w << '\n';
    out << "  input units         " << input.units << '\n';
    out << "  PROM table          " << input.prom_table << '\n';
}

void print_summary_tail(std::ostream& out, const Widths& widths, const StreamReport& r,
                        bool passed) {
    const double lsb = std::ldexp(1.0, -widths.cos_w);
    out << "  worst error         " << fmt("%.3f", r.error.worst_lsb) << " LSB ("
        << fmt("%.3g", r.error.worst_lsb * lsb) << ") vs double precision, at "
        << format_vector(r.error.worst_vector) << '\n';
    out << "  rms error           " << fmt("%.3f", r.error.rms_lsb()) << " LSB\n";
    out << "  results per second  " << fmt("%.3g", results_per_second(r)) << " ("
        << fmt("%.3f", r.seconds) << " s)\n";
    for (const auto& f : r.failures) out << "  FAIL " << f << '\n';
    out << (passed ? "PASS" : "FAIL") << ": " << r.results << " results, " << r.mismatches
        << " mismatches\n";
}

void write_summary_json(std::ostream& out, const std::string& program, const std::string& design,
                        const Widths& widths, const RunInput& input, const StreamReport& r) {
    JsonWriter json(out);
    json.begin_object();
    write_summary_fields(json, program, design, widths, input, r, r.passed());
    json.end_object();
    json.finish();
}

void write_summary_fields(JsonWriter& json, const std::string& program, const std::string& design,
                          const Widths& widths, const RunInput& input, const StreamReport& r,
                          bool passed) {
    json.field("tool", program);
    json.field("version", project_version());
    json.field("design", design);
    json.field("angle_w", widths.angle_w);
    json.field("cos_w", widths.cos_w);
    json.field("input_units", input.units);
    json.field("prom_table", input.prom_table);
    json.field("vectors", r.vectors);
    json.field("results", r.results);
    json.field("clocks", r.clocks);
    json.field("clocks_per_result", r.clocks_per_result());
    json.field("input_gap_clocks", r.in_gap_clocks);
    json.field("output_stall_clocks", r.out_stall_clocks);
    json.field("mismatches", r.mismatches);
    json.field("cycle_mismatches", r.cycle_mismatches);
    json.field("protocol_errors", r.protocol_errors);
    json.field("spurious", r.spurious);
    json.field("lost", r.lost);
    json.field("worst_lsb", r.error.worst_lsb);
    json.field("worst_at", format_vector(r.error.worst_vector));
    json.field("rms_lsb", r.error.rms_lsb());
    json.field("seconds", r.seconds);
    json.field("results_per_second", results_per_second(r));
    json.field("passed", passed);
}

}  // namespace polardot::sim
