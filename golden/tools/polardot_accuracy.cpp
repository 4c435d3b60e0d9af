// polardot-accuracy: the golden model's error against double precision,
// exhaustive, random, or over the saturated neighbourhoods (docs/accuracy.md).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>

#include "polardot/accuracy.hpp"
#include "polardot/widths.hpp"

namespace {
void print(const char* what, const polardot::Widths& w, const polardot::AccuracyResult& r,
           double seconds) {
    std::printf(
        "%-11s ANGLE_W=%-2d COS_W=%-2d vectors %-12llu worst %.4f LSB at %u,%u,%u,%u  "
        "rms %.4f LSB  (%.1f s)\n",
        what, w.angle_w, w.cos_w, static_cast<unsigned long long>(r.vectors), r.worst_lsb,
        r.worst_at.alpha_n, r.worst_at.beta_n, r.worst_at.alpha_l, r.worst_at.beta_l, r.rms_lsb(),
        seconds);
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
    app.add_option("--assert-bound", bound, "exit 1 when the worst error exceeds B LSB");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    if (!exhaustive && !saturated && random == 0) {
        std::cerr << "polardot-accuracy: choose --exhaustive, --saturated or --random N\n";
        return 2;
    }
    if (exhaustive && w.angle_w > 12) {
        std::cerr << "polardot-accuracy: --exhaustive is limited to ANGLE_W <= 12\n";
        return 2;
    }
    double worst = 0.0;
    auto timed = [&](const char* what, auto run) {
        const auto t0 = std::chrono::steady_clock::now();
        const polardot::AccuracyResult r = run();
        print(what, w, r,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        worst = std::max(worst, r.worst_lsb);
    };
    if (exhaustive) timed("exhaustive", [&] { return polardot::sweep_exhaustive(w, threads); });
    if (saturated) timed("saturated", [&] { return polardot::sweep_saturated(w, threads); });
    if (random) timed("random", [&] { return polardot::sweep_random(w, random, seed); });
    if (bound >= 0.0 && worst > bound) {
        std::printf("FAIL: worst error %.6f LSB exceeds the bound %.6f LSB\n", worst, bound);
        return 1;
    }
    return 0;
}
