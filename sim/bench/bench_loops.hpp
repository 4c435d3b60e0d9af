// SPDX-License-Identifier: Apache-2.0
// The loops polardot-bench times and polardot-verify runs, written out by
// hand rather than as policies of drive_pins (sim/harness/drive.hpp): as
// policies they ran 14% (bare) and 21% (sweep) slower, see there.
//
// bare_loop: the practical limit of a Verilated block, with nothing but the
// pins driven (input always valid, output always ready) and the results
// folded into a checksum so the compiler cannot drop them.
//
// StreamChecker: the same drive with every result compared bit for bit
// against an expectation queued when its vector was taken (a ring, since
// with output always ready no more than the block's depth is in flight).
// polardot-verify's exhaustive sweep is this, on every input.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "polardot/golden.hpp"
#include "polardot/reference.hpp"
#include "bench/bench_figure.hpp"
#include "harness/block_dut.hpp"

namespace polardot::sim {

// Puts a vector on the input pins, valid when `offer` (the loops below keep
// the output always ready).
template <class Top>
void drive_input(Top& t, const AngleVector& v, bool offer) {
    t.alpha_n_i = v.alpha_n;
    t.beta_n_i = v.beta_n;
    t.alpha_l_i = v.alpha_l;
    t.beta_l_i = v.beta_l;
    t.in_valid_i = offer ? 1 : 0;
}

// Runs the vectors through the block with no checking; returns the
// fingerprint of the results in output order.  With four_evals, each clock
// costs the four evaluations the harness used to spend (a settle the edge
// repeated, and one after the falling edge), for the bench to show what
// the two-evaluation clock saves.
template <class Dut>
std::uint64_t bare_loop(Dut& dut, const std::vector<AngleVector>& vectors, int cos_w,
                        bool four_evals = false) {
    auto& h = dut.harness();
    auto& t = h.top();
    const std::size_t n = vectors.size();
    std::size_t next = 0;
    std::size_t done = 0;
    Fingerprint fp;
    t.rst_ni = 1;
    t.out_ready_i = 1;
    while (done < n) {
        const bool offer = next < n;
        drive_input(t, offer ? vectors[next] : AngleVector{}, offer);
        h.eval();
        if (offer && t.in_ready_o) ++next;
        if (t.out_valid_o) {
            fp.add(sign_extend(t.dot_o, cos_w + 2));
            ++done;
        }
        if (four_evals) h.eval();
        h.tick_settled();
        if (four_evals) h.eval();
    }
    return fp.value();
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
    const Expected& front() const { return slots_[head_]; }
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

// Back-pressure for checked_sweep: whether the source offers a new vector
// and whether the sink is ready, asked once a clock.  A vector once offered
// stays offered until it is taken (valid never waits for ready), so
// offer_new() is only asked when none is waiting.  Both are told how many
// vectors the block has taken so far.
struct NoPressure {
    static constexpr bool offer_new(std::uint64_t) { return true; }
    static constexpr bool sink_ready(std::uint64_t) { return true; }
};
// Random pauses on both sides from a xorshift32 seeded per run: a new
// vector is held back and the sink is not ready each with probability 1/4.
class RandomPressure {
public:
    explicit RandomPressure(std::uint32_t seed) : state_(seed | 1U) {}
    bool offer_new(std::uint64_t = 0) { return (next() & 3U) != 0; }
    bool sink_ready(std::uint64_t = 0) { return (next() & 3U) != 0; }

private:
    std::uint32_t next() {
        state_ ^= state_ << 13;
        state_ ^= state_ >> 17;
        state_ ^= state_ << 5;
        return state_;
    }
    std::uint32_t state_;
};

// Probes of the block's registers for checked_sweep.  after_edge(v, took)
// runs after every edge, v being the last vector taken and took whether
// this edge took it; before_result(top, v) runs before the result for v is
// read off dot_o (a fault injector may force the output register there).
struct NoSweepProbe {
    static constexpr bool kTouchesResult = false;
    void after_edge(const AngleVector&, bool) const {}
    template <class Top>
    void before_result(Top&, const AngleVector&) const {}
};

// Feeds vector_at(0) .. vector_at(count - 1) through the block and compares
// each result with expect(v), computed when v was taken.  With `exact`,
// measures the error against the exact dot product too.  A result with
// nothing expected, or an expected one that never comes within idle_limit
// clocks of the sink being ready, counts as a mismatch.  `pressure` pauses
// the source and the sink (NoPressure: input always offered, output always
// ready); `probe` looks at the registers (NoSweepProbe: nothing).
template <class Dut, class VectorAt, class Expect, class Probe = NoSweepProbe,
          class Pressure = NoPressure>
SweepResult checked_sweep(Dut& dut, std::uint64_t count, VectorAt vector_at, Expect expect,
                          const ExactTable* exact, int cos_w, Probe&& probe = {},
                          Pressure&& pressure = {}, std::uint64_t idle_limit = 64) {
    struct InFlight {
        AngleVector vector;
        std::int32_t want;
    };
    ResultRing<InFlight> ring;
    auto& h = dut.harness();
    auto& t = h.top();
    SweepResult r;
    Fingerprint fp;
    std::uint64_t idle = 0;
    AngleVector v = count ? vector_at(0) : AngleVector{};
    AngleVector last_taken{};
    bool offering = false;  // v is on the pins, valid, not taken yet
    auto note_bad = [&](const AngleVector& bad, std::int32_t got, std::int32_t want) {
        if (r.mismatches++ == 0) {
            r.first_bad = bad;
            r.first_got = got;
            r.first_want = want;
        }
    };
    t.rst_ni = 1;
    while (r.vectors < count || !ring.empty()) {
        if (!offering) offering = r.vectors < count && pressure.offer_new(r.vectors);
        const bool ready = pressure.sink_ready(r.vectors);
        t.out_ready_i = ready ? 1 : 0;
        drive_input(t, v, offering);
        h.eval();
        bool progress = false;
        if (ready && t.out_valid_o) {
            if constexpr (std::decay_t<Probe>::kTouchesResult) {
                if (!ring.empty()) probe.before_result(t, ring.front().vector);
            }
            const std::int32_t got = sign_extend(t.dot_o, cos_w + 2);
            fp.add(got);
            ++r.results;
            if (ring.empty()) {
                note_bad(AngleVector{}, got, 0);  // spurious
            } else {
                const InFlight f = ring.pop();
                if (got != f.want) note_bad(f.vector, got, f.want);
                if (exact) {
                    const double e = exact->error_lsb(f.vector, got);
                    if (e > r.worst_lsb) {
                        r.worst_lsb = e;
                        r.worst_vector = f.vector;
                    }
                }
            }
            progress = true;
        }
        const bool took = offering && t.in_ready_o;
        if (took) {
            ring.push({v, expect(v)});
            progress = true;
        }
        h.tick_settled();
        if (took) {
            last_taken = v;
            offering = false;
            ++r.vectors;
            if (r.vectors < count) v = vector_at(r.vectors);
        }
        probe.after_edge(last_taken, took);
        ++r.clocks;
        if (ready) idle = progress ? 0 : idle + 1;
        if (idle > idle_limit) {
            while (!ring.empty()) {
                const InFlight f = ring.pop();
                note_bad(f.vector, 0, f.want);  // lost
            }
            break;
        }
    }
    // Vectors the block never took count as mismatches too.
    if (r.vectors < count) {
        const AngleVector untaken = vector_at(r.vectors);
        note_bad(untaken, 0, expect(untaken));
        r.mismatches += count - r.vectors - 1;
    }
    r.fingerprint = fp.value();
    return r;
}

}  // namespace polardot::sim
