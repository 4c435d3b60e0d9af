// SPDX-License-Identifier: Apache-2.0
#include "vectors/stimulus.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <utility>

namespace polardot::sim {

VectorSource from_list(std::vector<AngleVector> list) {
    auto shared = std::make_shared<std::vector<AngleVector>>(std::move(list));
    auto next = std::make_shared<std::size_t>(0);
    return [shared, next](AngleVector& v) {
        if (*next >= shared->size()) return false;
        v = (*shared)[(*next)++];
        return true;
    };
}

std::vector<AngleVector> corner_vectors(const Widths& widths) {
    const std::uint32_t n = widths.angle_codes();
    const std::uint32_t m = widths.angle_mask();
    const std::uint32_t q = widths.quarter();
    const std::uint32_t half = n / 2;
    std::vector<AngleVector> out;
    auto add = [&](std::uint32_t an, std::uint32_t bn, std::uint32_t al, std::uint32_t bl) {
        out.push_back({an & m, bn & m, al & m, bl & m});
    };

    // Every quadrant boundary of each sum, and one code either side of it.
    std::vector<std::uint32_t> boundaries;
    for (std::uint32_t k = 0; k < 4; ++k) {
        for (std::uint32_t d : {m, 0U, 1U}) boundaries.push_back((k * q + d) & m);
    }
    const std::uint32_t offsets[] = {0, 1, q - 1, q, half, m};
    for (std::uint32_t b : boundaries) {
        for (std::uint32_t x : offsets) {
            add(x, 0, b - x, 0);          // SUM1 = aN + aL = b
            add(b + x, q / 2, x, q / 3);  // SUM2 = aN - aL = b
            add(q / 3, x, q / 5, x - b);  // SUM3 = bN - bL = b
        }
    }
    // Code 0 and the largest code, alone and mixed.
    for (std::uint32_t mask = 0; mask < 16; ++mask) {
        add(mask & 1 ? m : 0, mask & 2 ? m : 0, mask & 4 ? m : 0, mask & 8 ? m : 0);
    }
    // N = L, opposite (L = -N) and orthogonal vectors, at several directions.
    const std::uint32_t alphas[] = {0, 1, q / 3, q / 2, q - 1, q, q + 1, half, 3 * q - 1, 3 * q, m};
    const std::uint32_t betas[] = {0, 1, q / 2, q, half - 1, half, 3 * q, m};
    for (std::uint32_t a : alphas) {
        for (std::uint32_t b : betas) {
            add(a, b, a, b);             // N = L: N.L = 1
            add(a, b, n - a, b + half);  // L = -N: N.L = -1
            add(0, b, q, b + a);         // L at the pole, N on the equator: 0
            add(0, b, 0, b + q);         // both on the equator, 90 degrees apart: 0
            add(0, b, 0, b + 3 * q);     // ... and -90 degrees
            add(a, b, a + q, b);         // elevations 90 degrees apart, same azimuth: 0
        }
    }
    return out;
}

std::vector<AngleVector> random_vectors(const Widths& widths, std::uint64_t count,
                                        std::uint64_t seed) {
    RandomVectors gen(widths, seed);
    std::vector<AngleVector> out;
    out.reserve(count);
    for (std::uint64_t i = 0; i < count; ++i) out.push_back(gen.next());
    return out;
}

VectorSource random_source(const Widths& widths, std::uint64_t count, std::uint64_t seed) {
    auto gen = std::make_shared<RandomVectors>(widths, seed);
    auto left = std::make_shared<std::uint64_t>(count);
    return [gen, left](AngleVector& v) {
        if (*left == 0) return false;
        --*left;
        v = gen->next();
        return true;
    };
}

VectorSource exhaustive_source(const Widths& widths, bool random_beta_l, std::uint64_t seed) {
    struct State {
        std::uint64_t index = 0;
        std::uint64_t total;
        int w;
        std::uint32_t mask;
        bool random_beta_l;
        std::mt19937_64 rng;
    };
    auto s = std::make_shared<State>();
    s->w = widths.angle_w;
    s->mask = widths.angle_mask();
    s->total = std::uint64_t{1} << (3 * widths.angle_w);
    s->random_beta_l = random_beta_l;
    s->rng.seed(seed);
    return [s](AngleVector& v) {
        if (s->index >= s->total) return false;
        const std::uint64_t i = s->index++;
        v.alpha_n = static_cast<std::uint32_t>(i >> (2 * s->w)) & s->mask;
        v.alpha_l = static_cast<std::uint32_t>(i >> s->w) & s->mask;
        v.beta_n = static_cast<std::uint32_t>(i) & s->mask;
        v.beta_l = s->random_beta_l ? static_cast<std::uint32_t>(s->rng()) & s->mask : 0U;
        return true;
    };
}

StallPattern::StallPattern(double probability, double mean_burst, std::uint64_t seed) : rng_(seed) {
    if (!(probability >= 0.0 && probability < 1.0)) {
        throw std::invalid_argument("stall probability must be in [0, 1)");
    }
    if (!(mean_burst >= 1.0)) throw std::invalid_argument("mean stall burst must be >= 1");
    // Leave a stall with probability 1/mean_burst; enter one at the rate that
    // makes the long-run stalled fraction equal `probability`.
    p_stay_ = 1.0 - 1.0 / mean_burst;
    p_enter_ = probability == 0.0 ? 0.0 : probability / (mean_burst * (1.0 - probability));
    p_enter_ = std::min(p_enter_, 1.0);
}

bool StallPattern::stalled() {
    if (p_enter_ == 0.0) return false;
    in_stall_ = uniform() < (in_stall_ ? p_stay_ : p_enter_);
    return in_stall_;
}

}  // namespace polardot::sim
