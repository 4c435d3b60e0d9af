// SPDX-License-Identifier: Apache-2.0
// polardot-accuracy: the golden model's error against double precision,
// exhaustive, random, or over the saturated neighbourhoods (docs/accuracy.md).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "polardot/accuracy.hpp"
#include "polardot/tool_cli.hpp"
#include "polardot/widths.hpp"

namespace {
void print(const std::string& formula, const char* what, const polardot::Widths& w,
           const polardot::AccuracyResult& r, double seconds) {
    std::printf(
        "%-6s %-11s ANGLE_W=%-2d COS_W=%-2d vectors %-12llu worst %.4f LSB at %u,%u,%u,%u  "
        "rms %.4f LSB  (%.1f s)\n",
        formula.c_str(), what, w.angle_w, w.cos_w, static_cast<unsigned long long>(r.vectors),
        r.worst_lsb, r.worst_at.alpha_n, r.worst_at.beta_n, r.worst_at.alpha_l, r.worst_at.beta_l,
        r.rms_lsb(), seconds);
}
}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-accuracy: worst and RMS error of the bit-exact result against the exact dot "
        "product\nof the quantized angles, in LSB (2^-COS_W)."};
    polardot::Widths w;
    bool exhaustive = false;
    bool saturated = false;
    std::uint64_t random = 0;
    std::uint64_t seed = 1;
    unsigned threads = std::max(1U, std::thread::hardware_concurrency());
    double bound = -1.0;
    std::string formula_opt = "paper";
    app.add_option("--angle-w", w.angle_w, "ANGLE_W")
        ->capture_default_str()
        ->check(CLI::Range(polardot::Widths::kMinAngleW, 16));
    app.add_option("--cos-w", w.cos_w, "COS_W")
        ->capture_default_str()
        ->check(CLI::Range(polardot::Widths::kMinCosW, polardot::Widths::kMaxCosW));
    app.add_flag("--exhaustive", exhaustive,
                 "every (alpha_n, alpha_l, beta_n - beta_l): 2^(3 ANGLE_W) vectors");
    app.add_flag("--saturated", saturated,
                 "every input where G1 or G2 reads a saturated PROM word");
    app.add_option("--random", random, "N uniform random vectors");
    app.add_option("--seed", seed, "seed of --random")->capture_default_str();
    app.add_option("--threads", threads, "worker threads")
        ->capture_default_str()
        ->check(CLI::Range(1U, 256U));
    app.add_option("--formula", formula_opt,
                   "paper (7, the golden model), pts (5), ikedo (3 corrected), kim (2), cart (1), "
                   "or all")
        ->capture_default_str();
    app.add_option("--assert-bound", bound, "exit 1 when the worst error exceeds B LSB");
    if (const int rc = polardot::parse_command_line(app, argc, argv, "polardot-accuracy");
        rc >= 0) {
        return rc;
    }
    if (!exhaustive && !saturated && random == 0) {
        std::cerr << "polardot-accuracy: choose --exhaustive, --saturated or --random N\n";
        return 2;
    }
    if (exhaustive && w.angle_w > 12) {
        std::cerr << "polardot-accuracy: --exhaustive is limited to ANGLE_W <= 12\n";
        return 2;
    }
    std::vector<polardot::Formula> formulas;
    if (formula_opt == "all") {
        formulas.assign(polardot::kFormulas.begin(), polardot::kFormulas.end());
    } else if (const auto f = polardot::parse_formula(formula_opt)) {
        formulas.push_back(*f);
    } else {
        std::cerr << "polardot-accuracy: unknown formula '" << formula_opt
                  << "' (paper, pts, ikedo, kim, cart, all)\n";
        return 2;
    }
    if (saturated && (formulas.size() != 1 || formulas[0] != polardot::Formula::paper)) {
        std::cerr << "polardot-accuracy: --saturated is the proof of the bound of formula (7) "
                     "alone (--formula paper)\n";
        return 2;
    }
    double worst = 0.0;
    auto timed = [&](polardot::Formula f, const char* what, auto run) {
        const auto t0 = std::chrono::steady_clock::now();
        const polardot::AccuracyResult r = run();
        print(polardot::formula_name(f), what, w, r,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        worst = std::max(worst, r.worst_lsb);
    };
    for (const polardot::Formula f : formulas) {
        // Formula (7) is the golden model itself; the others are FormulaModel.
        const bool golden = f == polardot::Formula::paper;
        if (exhaustive) {
            timed(f, "exhaustive", [&] {
                return golden ? polardot::sweep_exhaustive(w, threads)
                              : polardot::sweep_formula_exhaustive(f, w, threads);
            });
        }
        if (saturated) timed(f, "saturated", [&] { return polardot::sweep_saturated(w, threads); });
        if (random) {
            timed(f, "random", [&] {
                return golden ? polardot::sweep_random(w, random, seed)
                              : polardot::sweep_formula_random(f, w, random, seed);
            });
        }
    }
    if (bound >= 0.0 && worst > bound) {
        std::printf("FAIL: worst error %.6f LSB exceeds the bound %.6f LSB\n", worst, bound);
        return 1;
    }
    return 0;
}
