// SPDX-License-Identifier: Apache-2.0
// Scoreboard: expected results from the golden model in a queue, compared
// bit for bit as each output appears, with the error against double precision.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "polardot/formulas.hpp"
#include "polardot/golden.hpp"
#include "polardot/reference.hpp"
#include "vectors/vector_io.hpp"  // format_vector

namespace polardot::sim {

struct ErrorStats {
    double worst_lsb = 0.0;
    AngleVector worst_vector{};
    double sum_sq_lsb = 0.0;
    std::uint64_t count = 0;
    double rms_lsb() const;
    void add(double err_lsb, const AngleVector& v);
};

class Scoreboard {
public:
    // context: printed with every failure (the seed and the stream settings).
    Scoreboard(const GoldenModel& golden, std::string context, bool measure_error = true);
    // The expected results of one of the cost study's formulas instead.
    Scoreboard(const FormulaModel& formula, std::string context, bool measure_error = true);

    void expect(const AngleVector& v);
    // A result appeared on the output; returns true when it matched.
    bool observe(std::int32_t dot, std::uint64_t clock);
    // Reset: the results in flight are gone.
    void drop_pending();

    std::size_t pending() const { return queue_.size(); }
    std::uint64_t mismatches() const { return mismatches_; }
    std::uint64_t spurious() const { return spurious_; }
    std::uint64_t dropped() const { return dropped_; }
    const ErrorStats& error() const { return error_; }
    const std::vector<std::string>& failures() const { return failures_; }
    const AngleVector& front_vector() const { return queue_.front().vector; }

    // Record a failure found elsewhere (protocol, cycle model), capped.
    void note_failure(const std::string& what);

private:
    struct Entry {
        AngleVector vector;
        std::int32_t dot;
        std::uint64_t index;
    };
    using DotFunction = std::function<std::int32_t(const AngleVector&)>;
    Scoreboard(const Widths& widths, DotFunction expected, std::string context, bool measure_error);

    DotFunction expected_dot_;
    ExactTable exact_;  // the exact dot product from a table, not trigonometry per result
    std::string context_;
    bool measure_error_;
    std::deque<Entry> queue_;
    std::uint64_t next_index_ = 0, mismatches_ = 0, spurious_ = 0, dropped_ = 0;
    ErrorStats error_;
    std::vector<std::string> failures_;
};

}  // namespace polardot::sim
