// SPDX-License-Identifier: Apache-2.0
// Accuracy sweeps of the golden model against double precision: exhaustive,
// random, and over the neighbourhoods where a PROM word saturates.
#pragma once

#include <cstdint>

#include "polardot/formulas.hpp"
#include "polardot/golden.hpp"

namespace polardot {

struct AccuracyResult {
    std::uint64_t vectors = 0;
    double worst_lsb = 0.0;
    AngleVector worst_at{};
    double sum_sq_lsb = 0.0;
    double rms_lsb() const;
    void merge(const AccuracyResult& other);
};

// Every (alpha_n, alpha_l, beta_n) with beta_l = 0: every distinct input,
// since the result depends on beta_n - beta_l alone.  Split over `threads`.
AccuracyResult sweep_exhaustive(const Widths& widths, unsigned threads);

// Uniform random vectors from std::mt19937_64(seed).
AccuracyResult sweep_random(const Widths& widths, std::uint64_t count, std::uint64_t seed);

// Codes a whose word saturates: 2^cos_w |cos a| >= 2^cos_w - 1/2 (near 0 and
// half a turn).  These are the only reads with an error above 1/2 LSB.
std::vector<std::uint32_t> saturated_codes(const Widths& widths);

// Every input in which G1 or G2 is a saturated read: alpha_n free, alpha_l
// such that alpha_n -+ alpha_l is a saturated code, every beta_n - beta_l.
// With the analysis of docs/accuracy.md for the other inputs, this makes the
// 2 LSB bound complete at a given width.
AccuracyResult sweep_saturated(const Widths& widths, unsigned threads);

// The same for any formula of the cost study.  Exhaustive: every distinct
// input, 2^(3 ANGLE_W) vectors for the polar formulas (the result depends on
// the azimuth difference alone) and 2^(4 ANGLE_W) for the Cartesian one,
// whose components depend on each azimuth.
// product_keep: FormulaModel's (kExactProduct, or a narrower product of (2)
// and (3)).
AccuracyResult sweep_formula_exhaustive(Formula formula, const Widths& widths, unsigned threads,
                                        int product_keep = kExactProduct);
AccuracyResult sweep_formula_random(Formula formula, const Widths& widths, std::uint64_t count,
                                    std::uint64_t seed, int product_keep = kExactProduct);

}  // namespace polardot
