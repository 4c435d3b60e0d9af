// SPDX-License-Identifier: Apache-2.0
// The measurements of polardot-bench (docs/performance.md), as templates
// over the Verilated class so that every build of a block (trace formats,
// Verilator option variants) is timed by the same code.
//
// Each measurement runs `reps` times on the same vectors and reports the
// median rate; the fingerprint of the results is returned too, so a loop
// whose work the compiler could drop would show up as a wrong fingerprint.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "polardot/golden.hpp"
#include "bench/bench_loops.hpp"
#include "harness/block_dut.hpp"
#include "vectors/stimulus.hpp"
#include "harness/stream.hpp"

namespace polardot::sim {

// The bare evaluation loop: pins driven, nothing checked.
// With four_evals, the clock of the harness before it went to two
// evaluations (see bare_loop).
template <class Model, class Design>
BenchFigure bench_bare(const std::string& name, const Widths& widths,
                       const std::vector<AngleVector>& vectors, int reps, bool four_evals = false) {
    return time_case(name, vectors.size(), reps, [&](Rep& rep) {
        BlockDut<Model, Design> dut(widths, false);
        rep.start_clock();
        return bare_loop(dut, vectors, widths.cos_w, four_evals);
    });
}

// The light checking loop of polardot-verify: every result against the
// golden model through a ring, and the error against the exact product.
template <class Model, class Design>
BenchFigure bench_sweep(const std::string& name, const Widths& widths,
                        const std::vector<AngleVector>& vectors, int reps) {
    const GoldenModel golden(widths);
    const ExactTable exact(widths);
    return time_case(name, vectors.size(), reps, [&](Rep& rep) {
        BlockDut<Model, Design> dut(widths, false);
        rep.start_clock();
        const SweepResult r = checked_sweep(
            dut, vectors.size(), [&](std::uint64_t i) { return vectors[i]; },
            [&](const AngleVector& v) { return golden.dot(v); }, &exact, widths.cos_w);
        rep.passed = r.mismatches == 0 && r.results == vectors.size();
        return r.fingerprint;
    });
}

// The full checking bench of polardot-sim: run_stream with the scoreboard,
// the error against the exact product, and the cycle model compared on
// every clock.  With trace_path, every clock is dumped to that file
// (Trace: VcdTrace or FstTrace, matching how Model was built).
template <class Model, class Design, class Trace = DefaultTrace>
BenchFigure bench_check(const std::string& name, const Widths& widths,
                        const std::vector<AngleVector>& vectors, int reps,
                        const std::string& trace_path = "") {
    const GoldenModel golden(widths);
    return time_case(name, vectors.size(), reps, [&](Rep& rep) {
        typename Design::CycleModel cycle_model(golden);
        BlockDut<Model, Design, Trace> dut(widths, !trace_path.empty());
        if (!trace_path.empty()) dut.harness().open_trace(trace_path);
        rep.start_clock();
        Fingerprint fp;
        StreamOptions so;
        so.on_result = [&fp](const AngleVector&, std::int32_t dot) { fp.add(dot); };
        const StreamReport report = run_stream(dut, &cycle_model, golden, from_list(vectors), so);
        dut.harness().close_trace();
        rep.passed = report.passed() && report.results == vectors.size();
        return fp.value();
    });
}

// N model instances on N threads, each on its own copy of the vectors:
// the rate of all together.
template <class Model, class Design>
BenchFigure bench_threads(const std::string& name, const Widths& widths,
                          const std::vector<AngleVector>& vectors, int reps, int threads,
                          bool check) {
    const GoldenModel golden(widths);
    const ExactTable exact(widths);
    return time_case(
        name, vectors.size() * static_cast<std::uint64_t>(threads), reps, [&](Rep& rep) {
            std::vector<std::uint64_t> prints(static_cast<std::size_t>(threads));
            std::vector<char> ok(static_cast<std::size_t>(threads), 1);
            std::vector<std::thread> pool;
            pool.reserve(static_cast<std::size_t>(threads));
            for (int k = 0; k < threads; ++k) {
                pool.emplace_back([&, k] {
                    BlockDut<Model, Design> dut(widths, false);
                    const auto i = static_cast<std::size_t>(k);
                    if (!check) {
                        prints[i] = bare_loop(dut, vectors, widths.cos_w);
                        return;
                    }
                    const SweepResult r = checked_sweep(
                        dut, vectors.size(), [&](std::uint64_t j) { return vectors[j]; },
                        [&](const AngleVector& v) { return golden.dot(v); }, &exact, widths.cos_w);
                    prints[i] = r.fingerprint;
                    ok[i] = r.mismatches == 0 ? 1 : 0;
                });
            }
            for (auto& t : pool) t.join();
            for (std::size_t i = 1; i < prints.size(); ++i) {
                if (prints[i] != prints[0]) ok[i] = 0;  // same vectors, same results
            }
            rep.passed = std::all_of(ok.begin(), ok.end(), [](char c) { return c != 0; });
            return prints[0];
        });
}

}  // namespace polardot::sim
