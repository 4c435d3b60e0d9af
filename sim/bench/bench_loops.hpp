// SPDX-License-Identifier: Apache-2.0
// The loops polardot-bench times and polardot-verify runs.
//
// Both are drive_pins (sim/harness/drive.hpp) with a policy:
//
// bare_loop: the practical limit of a Verilated block, with nothing but the
// pins driven (input always valid, output always ready) and the results
// folded into a checksum so the compiler cannot drop them.
//
// checked_sweep: the same drive with every result compared bit for bit
// against an expectation queued when its vector was taken (a ring, since
// with output always ready no more than the block's depth is in flight).
// polardot-verify's exhaustive sweep is this, on every input.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "bench/bench_figure.hpp"
#include "harness/block_dut.hpp"
#include "harness/drive.hpp"
#include "polardot/golden.hpp"
#include "polardot/reference.hpp"

namespace polardot::sim {

// The pins of a clock with the output always ready: the vector, offered or not.
inline BlockInputs offered(const AngleVector& v, bool offer) {
    BlockInputs in;
    in.vector = v;
    in.in_valid = offer;
    in.out_ready = true;
    return in;
}

// drive_pins policy of bare_loop: offer each vector until taken, fold every
// result into the fingerprint.  With four_evals, each clock costs the four
// evaluations the harness used to spend (a settle the edge repeated, and one
// after the falling edge), for the bench to show what the two-evaluation
// clock saves.
template <class Dut>
class BarePolicy {
public:
    BarePolicy(Dut& dut, const std::vector<AngleVector>& vectors, bool four_evals)
        : dut_(dut), vectors_(vectors), four_evals_(four_evals) {}
    bool more() const { return done_ < vectors_.size(); }
    BlockInputs inputs() const {
        const bool offer = next_ < vectors_.size();
        return offered(offer ? vectors_[next_] : AngleVector{}, offer);
    }
    void sample(const BlockInputs& in, const PinSample& pins) {
        if (in.in_valid && pins.in_ready) ++next_;
        if (pins.out_valid) {
            fp_.add(pins.dot);
            ++done_;
        }
        if (four_evals_) dut_.eval();
    }
    void edge(const BlockInputs&, const PinSample&) {
        if (four_evals_) dut_.eval();
    }
    std::uint64_t fingerprint() const { return fp_.value(); }

private:
    Dut& dut_;
    const std::vector<AngleVector>& vectors_;
    const bool four_evals_;
    std::size_t next_ = 0;
    std::size_t done_ = 0;
    Fingerprint fp_;
};

// Runs the vectors through the block with no checking; returns the
// fingerprint of the results in output order.
template <class Dut>
std::uint64_t bare_loop(Dut& dut, const std::vector<AngleVector>& vectors,
                        bool four_evals = false) {
    BarePolicy<Dut> policy(dut, vectors, four_evals);
    drive_pins(dut, policy);
    return policy.fingerprint();
}

// Expected results in flight, oldest first.
template <class Expected, std::size_t Capacity = 16>
class ResultRing {
public:
    void push(const Expected& e) {
        if (size_ == Capacity)
            throw std::logic_error("ResultRing: more results in flight than the block holds");
        slots_[(head_ + size_) % Capacity] = e;
        ++size_;
    }
    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }
    Expected pop() {
        const Expected e = slots_[head_];
        head_ = (head_ + 1) % Capacity;
        --size_;
        return e;
    }

private:
    std::array<Expected, Capacity> slots_{};
    std::size_t head_ = 0;
    std::size_t size_ = 0;
};

// What a checked sweep found.
struct SweepResult {
    std::uint64_t vectors = 0;     // taken by the block
    std::uint64_t results = 0;     // left it
    std::uint64_t mismatches = 0;  // results that differ, plus spurious and lost ones
    AngleVector first_bad{};       // the first mismatching vector
    std::int32_t first_got = 0;    // what the block gave for it
    std::int32_t first_want = 0;   // what was expected
    double worst_lsb = 0.0;        // largest |result - exact| in LSB (with an ExactTable)
    AngleVector worst_vector{};
    std::uint64_t fingerprint = 0;  // of the results in output order
    std::uint64_t clocks = 0;
};

// Feeds vector_at(0) .. vector_at(count - 1) through the block (input always
// offered, output always ready), and compares each result with expect(v),
// computed when v was taken.  With `exact`, measures the error against the
// exact dot product too.  A result with nothing expected, or an expected one
// that never comes within idle_limit clocks, counts as a mismatch.
// after_edge(v) is called after each edge that took a vector v, for probes
// of the registers it just loaded.
struct NoProbeAfterEdge {
    void operator()(const AngleVector&) const {}
};
// drive_pins policy of checked_sweep.
template <class VectorAt, class Expect, class AfterEdge>
class SweepPolicy {
public:
    SweepPolicy(std::uint64_t count, VectorAt& vector_at, Expect& expect, const ExactTable* exact,
                AfterEdge& after_edge, std::uint64_t idle_limit)
        : count_(count),
          vector_at_(vector_at),
          expect_(expect),
          exact_(exact),
          after_edge_(after_edge),
          idle_limit_(idle_limit),
          v_(count ? vector_at(0) : AngleVector{}) {}

    bool more() const { return !stop_ && (r_.vectors < count_ || !ring_.empty()); }
    BlockInputs inputs() const { return offered(v_, r_.vectors < count_); }

    void sample(const BlockInputs& in, const PinSample& pins) {
        progress_ = false;
        if (pins.out_valid) {
            fp_.add(pins.dot);
            ++r_.results;
            if (ring_.empty()) {
                note_bad(AngleVector{}, pins.dot, 0);  // spurious
            } else {
                const InFlight f = ring_.pop();
                if (pins.dot != f.want) note_bad(f.vector, pins.dot, f.want);
                if (exact_) {
                    const double e = exact_->error_lsb(f.vector, pins.dot);
                    if (e > r_.worst_lsb) {
                        r_.worst_lsb = e;
                        r_.worst_vector = f.vector;
                    }
                }
            }
            progress_ = true;
        }
        took_ = in.in_valid && pins.in_ready;
        if (took_) {
            ring_.push({v_, expect_(v_)});
            progress_ = true;
        }
    }

    void edge(const BlockInputs&, const PinSample&) {
        if (took_) {
            after_edge_(v_);
            ++r_.vectors;
            if (r_.vectors < count_) v_ = vector_at_(r_.vectors);
        }
        ++r_.clocks;
        idle_ = progress_ ? 0 : idle_ + 1;
        if (idle_ > idle_limit_) {
            while (!ring_.empty()) {
                const InFlight f = ring_.pop();
                note_bad(f.vector, 0, f.want);  // lost
            }
            stop_ = true;
        }
    }

    SweepResult result() {
        // Vectors the block never took count as mismatches too.
        if (r_.vectors < count_) {
            const AngleVector untaken = vector_at_(r_.vectors);
            note_bad(untaken, 0, expect_(untaken));
            r_.mismatches += count_ - r_.vectors - 1;
        }
        r_.fingerprint = fp_.value();
        return r_;
    }

private:
    struct InFlight {
        AngleVector vector;
        std::int32_t want;
    };
    void note_bad(const AngleVector& bad, std::int32_t got, std::int32_t want) {
        if (r_.mismatches++ == 0) {
            r_.first_bad = bad;
            r_.first_got = got;
            r_.first_want = want;
        }
    }

    const std::uint64_t count_;
    VectorAt& vector_at_;
    Expect& expect_;
    const ExactTable* exact_;
    AfterEdge& after_edge_;
    const std::uint64_t idle_limit_;
    AngleVector v_;
    ResultRing<InFlight> ring_;
    SweepResult r_;
    Fingerprint fp_;
    std::uint64_t idle_ = 0;
    bool progress_ = false;
    bool took_ = false;
    bool stop_ = false;
};

template <class Dut, class VectorAt, class Expect, class AfterEdge = NoProbeAfterEdge>
SweepResult checked_sweep(Dut& dut, std::uint64_t count, VectorAt vector_at, Expect expect,
                          const ExactTable* exact, AfterEdge after_edge = {},
                          std::uint64_t idle_limit = 64) {
    SweepPolicy<VectorAt, Expect, AfterEdge> policy(count, vector_at, expect, exact, after_edge,
                                                    idle_limit);
    drive_pins(dut, policy);
    return policy.result();
}

}  // namespace polardot::sim
