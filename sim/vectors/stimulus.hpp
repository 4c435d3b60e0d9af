// SPDX-License-Identifier: Apache-2.0
// Stimulus: corner vectors, seeded random vectors, and stall patterns.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "polardot/golden.hpp"

namespace polardot::sim {

// A source of vectors: writes the next one and returns true, or returns false
// when exhausted.
using VectorSource = std::function<bool(AngleVector&)>;

VectorSource from_list(std::vector<AngleVector> list);

// Corner cases: every quadrant boundary (and its neighbours) of SUM1, SUM2 and
// SUM3, code 0, the largest code, N = L, opposite and orthogonal vectors.
std::vector<AngleVector> corner_vectors(const Widths& widths);

// Random vectors, uniform over all codes.  The sequence depends on the seed
// alone (std::mt19937_64 is fully specified; no distribution object is used).
class RandomVectors {
public:
    RandomVectors(const Widths& widths, std::uint64_t seed)
        : mask_(widths.angle_mask()), rng_(seed) {}
    AngleVector next() {
        const std::uint64_t a = rng_();
        const std::uint64_t b = rng_();
        return {static_cast<std::uint32_t>(a) & mask_, static_cast<std::uint32_t>(a >> 32) & mask_,
                static_cast<std::uint32_t>(b) & mask_, static_cast<std::uint32_t>(b >> 32) & mask_};
    }

private:
    std::uint32_t mask_;
    std::mt19937_64 rng_;
};

std::vector<AngleVector> random_vectors(const Widths& widths, std::uint64_t count,
                                        std::uint64_t seed);
VectorSource random_source(const Widths& widths, std::uint64_t count, std::uint64_t seed);

// Every (alpha_n, alpha_l, beta_n) with beta_l = 0 (beta_l_fixed) or beta_l
// drawn at random per vector from the seed.
VectorSource exhaustive_source(const Widths& widths, bool random_beta_l, std::uint64_t seed);

// Stall pattern: stalled() is true on a fraction `probability` of clocks.
// Independent clocks by default; with mean_burst > 1 the stalls come in
// runs whose mean length is mean_burst (a two-state Markov chain with the
// same long-run fraction).
class StallPattern {
public:
    StallPattern(double probability, double mean_burst, std::uint64_t seed);
    bool stalled();

private:
    double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
    double p_enter_;
    double p_stay_;
    bool in_stall_ = false;
    std::mt19937_64 rng_;
};

}  // namespace polardot::sim
