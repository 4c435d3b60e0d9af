// SPDX-License-Identifier: Apache-2.0
// polardot-accuracy: the golden model's error against double precision,
// exhaustive, random, or over the saturated neighbourhoods (docs/accuracy.md);
// --list-formulas: the formulas of the cost study and their operation counts.
// --json FILE writes either as JSON for scripts/report.py (docs/formats.md).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "polardot/accuracy.hpp"
#include "polardot/json_writer.hpp"
#include "polardot/output_file.hpp"
#include "polardot/tool_cli.hpp"
#include "polardot/widths.hpp"

namespace {

// One sweep of one formula, as printed and as written to --json.
struct Sweep {
    polardot::Formula formula;
    const char* mode;  // "exhaustive", "saturated", "random"
    polardot::AccuracyResult result;
    double seconds;
    int product_keep;  // polardot::kExactProduct, or --product-keep
};

// The formula's name, with "/K" for a narrower product (--product-keep K).
std::string name(const Sweep& s) {
    std::string n = polardot::formula_name(s.formula);
    if (s.product_keep != polardot::kExactProduct) n += "/" + std::to_string(s.product_keep);
    return n;
}

void print(const polardot::Widths& w, const Sweep& s) {
    const polardot::AccuracyResult& r = s.result;
    std::printf(
        "%-6s %-11s ANGLE_W=%-2d COS_W=%-2d vectors %-12llu worst %.4f LSB at %u,%u,%u,%u  "
        "rms %.4f LSB  (%.1f s)\n",
        name(s).c_str(), s.mode, w.angle_w, w.cos_w, static_cast<unsigned long long>(r.vectors),
        r.worst_lsb, r.worst_at.alpha_n, r.worst_at.beta_n, r.worst_at.alpha_l, r.worst_at.beta_l,
        r.rms_lsb(), s.seconds);
}

void print_formulas() {
    for (const polardot::Formula f : polardot::kFormulas) {
        const polardot::FormulaOperations p = polardot::paper_operations(f);
        std::printf(
            "%-6s %-4s lookups %d  multipliers %d  paper: mult %d shift %d incr %d add %d cos %d  "
            "%s\n",
            polardot::formula_name(f), polardot::formula_equation(f), polardot::formula_lookups(f),
            polardot::formula_multipliers(f), p.multiplications, p.shifts, p.increments,
            p.additions, p.cosines, polardot::formula_text(f));
    }
}

void begin_document(polardot::JsonWriter& json) {
    json.begin_object();
    json.field("tool", "polardot-accuracy");
    json.field("version", polardot::project_version());
}

void write_formulas_json(const std::string& path) {
    polardot::OutputFile file(path);
    polardot::JsonWriter json(file.stream());
    begin_document(json);
    json.key("formulas");
    json.begin_array();
    for (const polardot::Formula f : polardot::kFormulas) {
        const polardot::FormulaOperations p = polardot::paper_operations(f);
        json.begin_object();
        json.field("name", polardot::formula_name(f));
        json.field("equation", polardot::formula_equation(f));
        json.field("text", polardot::formula_text(f));
        json.field("lookups", polardot::formula_lookups(f));
        json.field("multipliers", polardot::formula_multipliers(f));
        json.key("paper_operations");
        json.begin_object();
        json.field("mult", p.multiplications);
        json.field("shift", p.shifts);
        json.field("incr", p.increments);
        json.field("add", p.additions);
        json.field("cos", p.cosines);
        json.end_object();
        json.end_object();
    }
    json.end_array();
    json.end_object();
    json.finish();
    file.commit();
}

void write_sweeps_json(const std::string& path, const polardot::Widths& w,
                       const std::vector<Sweep>& sweeps) {
    polardot::OutputFile file(path);
    polardot::JsonWriter json(file.stream());
    begin_document(json);
    json.field("angle_w", w.angle_w);
    json.field("cos_w", w.cos_w);
    json.key("sweeps");
    json.begin_array();
    for (const Sweep& s : sweeps) {
        const polardot::AccuracyResult& r = s.result;
        json.begin_object();
        json.field("formula", polardot::formula_name(s.formula));
        json.field("mode", s.mode);
        if (s.product_keep != polardot::kExactProduct) json.field("product_keep", s.product_keep);
        json.field("vectors", r.vectors);
        json.field("worst", r.worst_lsb);
        json.field("rms", r.rms_lsb());
        json.key("at");
        json.begin_object();
        json.field("alpha_n", static_cast<std::uint64_t>(r.worst_at.alpha_n));
        json.field("beta_n", static_cast<std::uint64_t>(r.worst_at.beta_n));
        json.field("alpha_l", static_cast<std::uint64_t>(r.worst_at.alpha_l));
        json.field("beta_l", static_cast<std::uint64_t>(r.worst_at.beta_l));
        json.end_object();
        json.field("seconds", s.seconds);
        json.end_object();
    }
    json.end_array();
    json.end_object();
    json.finish();
    file.commit();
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
    bool list_formulas = false;
    std::string json_path;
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
    int product_keep = polardot::kExactProduct;
    app.add_option("--product-keep", product_keep,
                   "K: formulas (2) and (3) with cos aN cos aL rounded to COS_W + K fraction bits "
                   "before its second multiply (docs/accuracy.md, \"Narrower products\"); "
                   "default exact")
        ->check(CLI::Range(-30, 30));
    app.add_option("--assert-bound", bound, "exit 1 when the worst error exceeds B LSB");
    app.add_flag("--list-formulas", list_formulas,
                 "list every formula: equation, text, lookups, multipliers and the paper's "
                 "operation counts (no sweep)");
    app.add_option("--json", json_path,
                   "also write the sweeps (or, with --list-formulas, the formulas) to FILE as "
                   "JSON (docs/formats.md), - for standard output");
    if (const int rc = polardot::parse_command_line(app, argc, argv, "polardot-accuracy");
        rc >= 0) {
        return rc;
    }
    try {  // a bad --json path fails before the sweeps, not after them
        if (!json_path.empty()) polardot::check_writable_target(json_path);
        if (list_formulas) {
            print_formulas();
            if (!json_path.empty()) write_formulas_json(json_path);
            return 0;
        }
    } catch (const std::exception& e) {
        std::cerr << "polardot-accuracy: " << e.what() << '\n';
        return 2;
    }
    if (!exhaustive && !saturated && random == 0) {
        std::cerr << "polardot-accuracy: choose --exhaustive, --saturated or --random N "
                     "(or --list-formulas)\n";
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
    for (const polardot::Formula f : formulas) {
        if (product_keep != polardot::kExactProduct &&
            (!polardot::formula_has_product_keep(f) || product_keep > w.cos_w ||
             product_keep < 2 - w.cos_w)) {
            std::cerr << "polardot-accuracy: --product-keep " << product_keep
                      << " needs --formula kim or ikedo and 2 - COS_W <= K <= COS_W\n";
            return 2;
        }
    }
    std::vector<Sweep> sweeps;
    auto timed = [&](polardot::Formula f, const char* what, auto run) {
        const auto t0 = std::chrono::steady_clock::now();
        const polardot::AccuracyResult r = run();
        sweeps.push_back(
            {f, what, r,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
             product_keep});
        print(w, sweeps.back());
        worst = std::max(worst, r.worst_lsb);
    };
    for (const polardot::Formula f : formulas) {
        // Formula (7) is the golden model itself; the others are FormulaModel.
        const bool golden = f == polardot::Formula::paper;
        if (exhaustive) {
            timed(f, "exhaustive", [&] {
                return golden ? polardot::sweep_exhaustive(w, threads)
                              : polardot::sweep_formula_exhaustive(f, w, threads, product_keep);
            });
        }
        if (saturated) timed(f, "saturated", [&] { return polardot::sweep_saturated(w, threads); });
        if (random) {
            timed(f, "random", [&] {
                return golden ? polardot::sweep_random(w, random, seed)
                              : polardot::sweep_formula_random(f, w, random, seed, product_keep);
            });
        }
    }
    if (!json_path.empty()) {
        try {
            write_sweeps_json(json_path, w, sweeps);
        } catch (const std::exception& e) {
            std::cerr << "polardot-accuracy: " << e.what() << '\n';
            return 2;
        }
    }
    if (bound >= 0.0 && worst > bound) {
        std::printf("FAIL: worst error %.6f LSB exceeds the bound %.6f LSB\n", worst, bound);
        return 1;
    }
    return 0;
}
