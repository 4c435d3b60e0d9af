// SPDX-License-Identifier: Apache-2.0
#include "bench/bench_figure.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "polardot/output_file.hpp"
#include "polardot/tool_cli.hpp"

namespace polardot::sim {

void print_figure(std::ostream& os, const BenchFigure& f) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "bench %-22s results %10llu  median %12.4e/s  min %12.4e/s  max %12.4e/s  "
                  "reps %zu  %s  fingerprint %016llx\n",
                  f.name.c_str(), static_cast<unsigned long long>(f.results), f.median(),
                  f.lowest(), f.highest(), f.rates.size(), f.passed ? "PASS" : "FAIL",
                  static_cast<unsigned long long>(f.fingerprint));
    os << line << std::flush;
}

void write_figure_json(JsonWriter& json, const BenchFigure& f) {
    json.begin_object();
    json.field("name", f.name);
    json.field("results", f.results);
    json.field("median", f.median());
    json.field("min", f.lowest());
    json.field("max", f.highest());
    json.field("reps", static_cast<std::uint64_t>(f.rates.size()));
    json.field("passed", f.passed);
    json.field("fingerprint", json_hex(f.fingerprint));
    json.key("rates");
    json.begin_array();
    for (const double r : f.rates) json.number(r);
    json.end_array();
    json.end_object();
}

void write_bench_json(const std::string& path, const BenchRunInfo& run,
                      const std::vector<BenchFigure>& figures) {
    OutputFile file(path);
    JsonWriter json(file.stream());
    json.begin_object();
    json.field("tool", run.tool);
    json.field("version", project_version());
    if (!run.variant.empty()) json.field("variant", run.variant);
    json.field("angle_w", run.widths.angle_w);
    json.field("cos_w", run.widths.cos_w);
    json.field("vectors", run.vectors);
    json.field("trace_vectors", run.trace_vectors);
    json.field("seed", run.seed);
    json.field("reps", run.reps);
    bool passed = true;
    json.key("figures");
    json.begin_array();
    for (const BenchFigure& f : figures) {
        write_figure_json(json, f);
        passed = passed && f.passed;
    }
    json.end_array();
    json.field("passed", passed);
    json.end_object();
    json.finish();
    file.commit();
}

void merge_repetition(std::vector<BenchFigure>& all, const BenchFigure& f) {
    for (BenchFigure& g : all) {
        if (g.name == f.name) {
            g.rates.insert(g.rates.end(), f.rates.begin(), f.rates.end());
            g.passed = g.passed && f.passed && g.fingerprint == f.fingerprint;
            return;
        }
    }
    all.push_back(f);
}

BenchFigure time_case(const std::string& name, std::uint64_t results, int reps,
                      const std::function<std::uint64_t(Rep&)>& run) {
    if (reps < 1) throw std::invalid_argument("at least one repetition");
    BenchFigure f;
    f.name = name;
    f.results = results;
    for (int i = 0; i < reps; ++i) {
        Rep rep;
        const std::uint64_t print = run(rep);
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - rep.start).count();
        bool passed = rep.passed;
        f.rates.push_back(static_cast<double>(results) / s);
        if (i > 0 && print != f.fingerprint) passed = false;  // every repetition alike
        f.fingerprint = print;
        f.passed = f.passed && passed;
    }
    return f;
}

BenchFigure bench_golden(const Widths& widths, const std::vector<AngleVector>& vectors, int reps) {
    const GoldenModel golden(widths);
    return time_case("golden", vectors.size(), reps, [&](Rep&) {
        Fingerprint fp;
        for (const AngleVector& v : vectors) fp.add(golden.dot(v));
        return fp.value();
    });
}

}  // namespace polardot::sim
