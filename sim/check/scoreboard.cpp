// SPDX-License-Identifier: Apache-2.0
#include "check/scoreboard.hpp"

#include <cmath>
#include <utility>

namespace polardot::sim {

namespace {
constexpr std::size_t kMaxFailures = 10;
}

double ErrorStats::rms_lsb() const {
    return count ? std::sqrt(sum_sq_lsb / static_cast<double>(count)) : 0.0;
}

void ErrorStats::add(double err_lsb, const AngleVector& v) {
    if (err_lsb > worst_lsb || count == 0) {
        worst_lsb = err_lsb;
        worst_vector = v;
    }
    sum_sq_lsb += err_lsb * err_lsb;
    ++count;
}

Scoreboard::Scoreboard(const GoldenModel& golden, std::string context, bool measure_error)
    : Scoreboard(
          golden.widths(), [&golden](const AngleVector& v) { return golden.dot(v); },
          std::move(context), measure_error) {}

Scoreboard::Scoreboard(const FormulaModel& formula, std::string context, bool measure_error)
    : Scoreboard(
          formula.widths(), [&formula](const AngleVector& v) { return formula.dot(v); },
          std::move(context), measure_error) {}

Scoreboard::Scoreboard(const Widths& widths, DotFunction expected, std::string context,
                       bool measure_error)
    : expected_dot_(std::move(expected)),
      exact_(widths),
      context_(std::move(context)),
      measure_error_(measure_error) {}

void Scoreboard::expect(const AngleVector& v) {
    queue_.push_back({v, expected_dot_(v), next_index_++});
}

bool Scoreboard::observe(std::int32_t dot, std::uint64_t clock) {
    if (queue_.empty()) {
        ++spurious_;
        note_failure("clock " + std::to_string(clock) + ": result " + std::to_string(dot) +
                     " with no vector outstanding");
        return false;
    }
    const Entry e = queue_.front();
    queue_.pop_front();
    if (measure_error_) error_.add(exact_.error_lsb(e.vector, dot), e.vector);
    if (dot == e.dot) {
        return true;
    }
    ++mismatches_;
    note_failure("clock " + std::to_string(clock) + ": vector #" + std::to_string(e.index) + " (" +
                 format_vector(e.vector) + "): rtl " + std::to_string(dot) + ", golden " +
                 std::to_string(e.dot));
    return false;
}

void Scoreboard::drop_pending() {
    dropped_ += queue_.size();
    queue_.clear();
}

void Scoreboard::note_failure(const std::string& what) {
    if (failures_.size() < kMaxFailures) {
        failures_.push_back(context_.empty() ? what : context_ + ": " + what);
    }
}

}  // namespace polardot::sim
