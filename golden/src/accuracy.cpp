// SPDX-License-Identifier: Apache-2.0
#include "polardot/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <thread>
#include <vector>

#include "polardot/reference.hpp"

namespace polardot {

double AccuracyResult::rms_lsb() const {
    return vectors ? std::sqrt(sum_sq_lsb / static_cast<double>(vectors)) : 0.0;
}

void AccuracyResult::merge(const AccuracyResult& o) {
    if (o.worst_lsb > worst_lsb || vectors == 0) {
        worst_lsb = o.worst_lsb;
        worst_at = o.worst_at;
    }
    vectors += o.vectors;
    sum_sq_lsb += o.sum_sq_lsb;
}

namespace {

// Any model with dot(AngleVector): GoldenModel or FormulaModel.
struct Accumulator {
    std::function<std::int32_t(const AngleVector&)> dot_of;
    const ExactTable& exact;
    AccuracyResult r;
    void add(const AngleVector& v) {
        const double e = exact.error_lsb(v, dot_of(v));
        r.sum_sq_lsb += e * e;
        ++r.vectors;
        if (e > r.worst_lsb) {
            r.worst_lsb = e;
            r.worst_at = v;
        }
    }
};

// Runs body(alpha_n, accumulator) for alpha_n in [0, 2^angle_w), interleaved
// over the threads, and merges the results.
template <class Model, class Body>
AccuracyResult over_alpha_n(const Widths& widths, unsigned threads, const Model& model, Body body) {
    const ExactTable exact(widths);
    threads = std::max(1U, threads);
    std::vector<AccuracyResult> parts(threads);
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) {
        pool.emplace_back([&, t] {
            Accumulator acc{[&model](const AngleVector& v) { return model.dot(v); }, exact, {}};
            for (std::uint32_t an = t; an < widths.angle_codes(); an += threads) body(an, acc);
            parts[t] = acc.r;
        });
    }
    for (auto& th : pool) th.join();
    AccuracyResult total;
    for (const auto& p : parts) total.merge(p);
    return total;
}

}  // namespace

AccuracyResult sweep_exhaustive(const Widths& widths, unsigned threads) {
    const std::uint32_t n = widths.angle_codes();
    const GoldenModel golden(widths);
    return over_alpha_n(widths, threads, golden, [n](std::uint32_t an, Accumulator& acc) {
        for (std::uint32_t al = 0; al < n; ++al) {
            for (std::uint32_t bn = 0; bn < n; ++bn) acc.add({an, bn, al, 0});
        }
    });
}

namespace {
template <class Model>
AccuracyResult random_sweep(const Model& model, const Widths& widths, std::uint64_t count,
                            std::uint64_t seed) {
    const ExactTable exact(widths);
    Accumulator acc{[&model](const AngleVector& v) { return model.dot(v); }, exact, {}};
    std::mt19937_64 rng(seed);
    const std::uint32_t m = widths.angle_mask();
    for (std::uint64_t i = 0; i < count; ++i) {
        const std::uint64_t a = rng();
        const std::uint64_t b = rng();
        acc.add({static_cast<std::uint32_t>(a) & m, static_cast<std::uint32_t>(a >> 32) & m,
                 static_cast<std::uint32_t>(b) & m, static_cast<std::uint32_t>(b >> 32) & m});
    }
    return acc.r;
}
}  // namespace

AccuracyResult sweep_random(const Widths& widths, std::uint64_t count, std::uint64_t seed) {
    return random_sweep(GoldenModel(widths), widths, count, seed);
}

AccuracyResult sweep_formula_random(Formula formula, const Widths& widths, std::uint64_t count,
                                    std::uint64_t seed, int product_keep) {
    return random_sweep(FormulaModel(formula, widths, product_keep), widths, count, seed);
}

AccuracyResult sweep_formula_exhaustive(Formula formula, const Widths& widths, unsigned threads,
                                        int product_keep) {
    const std::uint32_t n = widths.angle_codes();
    const FormulaModel model(formula, widths, product_keep);
    if (formula != Formula::cartesian) {
        return over_alpha_n(widths, threads, model, [n](std::uint32_t an, Accumulator& acc) {
            for (std::uint32_t al = 0; al < n; ++al) {
                for (std::uint32_t bn = 0; bn < n; ++bn) acc.add({an, bn, al, 0});
            }
        });
    }
    // The Cartesian components depend on each azimuth, not on the difference.
    return over_alpha_n(widths, threads, model, [n](std::uint32_t an, Accumulator& acc) {
        for (std::uint32_t al = 0; al < n; ++al) {
            for (std::uint32_t bn = 0; bn < n; ++bn) {
                for (std::uint32_t bl = 0; bl < n; ++bl) acc.add({an, bn, al, bl});
            }
        }
    });
}

std::vector<std::uint32_t> saturated_codes(const Widths& widths) {
    std::vector<std::uint32_t> codes;
    const double limit = std::ldexp(1.0, widths.cos_w) - 0.5;
    for (std::uint32_t a = 0; a < widths.angle_codes(); ++a) {
        const double c = std::ldexp(std::fabs(std::cos(code_to_radians(widths, a))), widths.cos_w);
        if (c >= limit) codes.push_back(a);
    }
    return codes;
}

AccuracyResult sweep_saturated(const Widths& widths, unsigned threads) {
    const std::vector<std::uint32_t> sat = saturated_codes(widths);
    const std::uint32_t n = widths.angle_codes();
    const std::uint32_t m = widths.angle_mask();
    const GoldenModel golden(widths);
    return over_alpha_n(widths, threads, golden, [&sat, n, m](std::uint32_t an, Accumulator& acc) {
        // alpha_l with alpha_n - alpha_l saturated (G1), then with
        // alpha_n + alpha_l saturated (G2) unless already counted.
        std::vector<std::uint32_t> alphas;
        alphas.reserve(2 * sat.size());
        for (std::uint32_t s : sat) alphas.push_back((an - s) & m);
        for (std::uint32_t s : sat) alphas.push_back((s - an) & m);
        std::sort(alphas.begin(), alphas.end());
        alphas.erase(std::unique(alphas.begin(), alphas.end()), alphas.end());
        for (std::uint32_t al : alphas) {
            for (std::uint32_t bn = 0; bn < n; ++bn) acc.add({an, bn, al, 0});
        }
    });
}

}  // namespace polardot
