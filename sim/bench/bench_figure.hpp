// SPDX-License-Identifier: Apache-2.0
// The figures of polardot-bench: a rate per repetition, the median of
// them, and the fingerprint of the results (no Verilator here, so the
// timing code and the golden model's figure build without a model).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "polardot/fingerprint.hpp"
#include "polardot/golden.hpp"
#include "polardot/json_writer.hpp"

namespace polardot::sim {

struct BenchFigure {
    std::string name;           // "bare/pipe", "check/seq", ...
    std::uint64_t results = 0;  // per repetition (all threads together)
    std::vector<double> rates;  // results per second, one per repetition
    std::uint64_t fingerprint = 0;
    bool passed = true;  // every result checked matched (checking cases)

    double median() const {
        std::vector<double> r = rates;
        std::sort(r.begin(), r.end());
        const std::size_t n = r.size();
        return n == 0 ? 0.0 : (n % 2 ? r[n / 2] : 0.5 * (r[n / 2 - 1] + r[n / 2]));
    }
    double lowest() const {
        return rates.empty() ? 0.0 : *std::min_element(rates.begin(), rates.end());
    }
    double highest() const {
        return rates.empty() ? 0.0 : *std::max_element(rates.begin(), rates.end());
    }
};

// Adds the repetitions of `f` to the figure of the same name in `all` (or
// appends it): rates add up, a failure or a different fingerprint fails it.
void merge_repetition(std::vector<BenchFigure>& all, const BenchFigure& f);

// One line a person reads: name, results, median, min, max, reps, pass.
void print_figure(std::ostream& os, const BenchFigure& f);

// What a run of polardot-bench or of a bench variant was asked to do, for
// the head of its --json document.
struct BenchRunInfo {
    std::string tool;     // "polardot-bench", "polardot-bench-variant"
    std::string variant;  // the variant's name ("project", ...); "" for polardot-bench
    Widths widths;
    std::uint64_t vectors = 0;        // per figure without a waveform
    std::uint64_t trace_vectors = 0;  // per figure with one (0: none run)
    std::uint64_t seed = 0;
    int reps = 0;  // repetitions of every figure (polardot-bench: rounds)
};

// One figure as a JSON object: name, results, median, min, max, reps,
// passed, fingerprint (16 hex digits) and the rate of every repetition.
void write_figure_json(JsonWriter& json, const BenchFigure& f);

// The --json document of a run (docs/formats.md, "polardot-bench --json"):
// the run's parameters, then "figures", one object each, and "passed".
// Written through OutputFile; throws WriteError.
void write_bench_json(const std::string& path, const BenchRunInfo& run,
                      const std::vector<BenchFigure>& figures);

// One repetition as the timed function sees it: it sets `passed`, and calls
// start_clock() once its set-up (building the model, loading PROM1) is
// done, so that only the loop is timed.
struct Rep {
    bool passed = true;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    void start_clock() { start = std::chrono::steady_clock::now(); }
};

// Times `run` (which returns the fingerprint of its results) `reps` times.
BenchFigure time_case(const std::string& name, std::uint64_t results, int reps,
                      const std::function<std::uint64_t(Rep&)>& run);

// The golden model alone: dot() of every vector (the table is built once).
BenchFigure bench_golden(const Widths& widths, const std::vector<AngleVector>& vectors, int reps);

}  // namespace polardot::sim
