// SPDX-License-Identifier: Apache-2.0
// polardot-uart's summary, text and JSON (uart_summary.hpp).
#include "uart/uart_summary.hpp"

#include <cstdio>
#include <limits>
#include <optional>

#include "polardot/json_writer.hpp"

namespace polardot::uart {

namespace {

constexpr const char* kProgram = "polardot-uart";
constexpr const char* kTitle = "board over a UART";
constexpr const char* kDesign = "board";  // the JSON's "design"

std::string counters_text(const std::optional<BoardCounters>& c) {
    if (!c) return "none (no status reply)";
    return "framing " + std::to_string(c->framing_errors) + ", bad check " +
           std::to_string(c->bad_checks) + ", short " + std::to_string(c->short_frames) +
           ", stray " + std::to_string(c->stray_bytes) + ", overflow " +
           std::to_string(c->overflows);
}

std::string notices_text(const ClientReport& r) {
    const char* names[] = {"", "bad check", "short", "framing", "overflow"};
    std::string text;
    for (int code = 1; code < kNoticeCodes; ++code) {
        if (!text.empty()) text += ", ";
        text += std::string(names[code]) + " " +
                std::to_string(r.notices[static_cast<std::size_t>(code)]);
    }
    return text;
}

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g s", s);
    return buf;
}

std::uint64_t not_sent(const LinkSetup& link, const ClientReport& r) {
    return link.vectors_total > r.stream.vectors ? link.vectors_total - r.stream.vectors : 0;
}

// JsonWriter writes a number that is not finite as null.
void null_value(JsonWriter& json) {
    json.number(std::numeric_limits<double>::quiet_NaN());
}

void counters_json(JsonWriter& json, const std::string& name,
                   const std::optional<BoardCounters>& c) {
    json.key(name);
    if (!c) return null_value(json);
    json.begin_object();
    json.field("framing_errors", std::uint64_t{c->framing_errors});
    json.field("bad_checks", std::uint64_t{c->bad_checks});
    json.field("short_frames", std::uint64_t{c->short_frames});
    json.field("stray_bytes", std::uint64_t{c->stray_bytes});
    json.field("overflows", std::uint64_t{c->overflows});
    json.end_object();
}

void notices_json(JsonWriter& json, const ClientReport& r) {
    json.key("notices");
    json.begin_object();
    const char* names[] = {"", "bad_check", "short_frame", "framing", "overflow"};
    for (int code = 1; code < kNoticeCodes; ++code) {
        json.field(names[code], r.notices[static_cast<std::size_t>(code)]);
    }
    json.end_object();
}

}  // namespace

void print_uart_summary(std::ostream& out, const Widths& widths, const sim::RunInput& input,
                        const LinkSetup& link, const ClientReport& r) {
    sim::print_summary_head(out, kProgram, kTitle, widths, input);
    out << "  device              " << link.device << '\n';
    out << "  baud                " << link.baud << '\n';
    out << "  flow                " << link.flow << '\n';
    out << "  window              " << link.client.window << " vectors, at most "
        << link.client.retries << " resends each, timeout "
        << seconds_text(link.client.timeout_seconds) << '\n';
    out << "  vectors             " << r.stream.vectors << '\n';
    out << "  results             " << r.stream.results << '\n';
    out << "  resent              " << r.resent << " (notices: " << notices_text(r) << ")\n";
    out << "  board counters      " << counters_text(r.counters) << '\n';
    out << "    at the start      " << counters_text(r.counters_at_start) << '\n';
    out << "  mismatches          " << r.stream.mismatches << " (golden model), " << r.stream.lost
        << " lost, " << not_sent(link, r) << " not sent\n";
    sim::print_summary_tail(out, widths, r.stream, r.passed());
}

void write_uart_summary_json(std::ostream& out, const Widths& widths, const sim::RunInput& input,
                             const LinkSetup& link, const ClientReport& r) {
    JsonWriter json(out);
    json.begin_object();
    sim::write_summary_fields(json, kProgram, kDesign, widths, input, r.stream, r.passed());
    json.field("device", link.device);
    json.field("baud", static_cast<std::uint64_t>(link.baud));
    json.field("flow", link.flow);
    json.field("window", std::uint64_t{link.client.window});
    json.field("retries", std::uint64_t{link.client.retries});
    json.field("timeout_seconds", link.client.timeout_seconds);
    json.field("not_sent", not_sent(link, r));
    json.field("resent", r.resent);
    notices_json(json, r);
    counters_json(json, "board_counters", r.counters);
    counters_json(json, "board_counters_at_start", r.counters_at_start);
    json.field("error", r.error);
    json.end_object();
    json.finish();
}

}  // namespace polardot::uart
