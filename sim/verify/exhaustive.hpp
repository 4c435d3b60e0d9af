// SPDX-License-Identifier: Apache-2.0
// The exhaustive verification of polardot-verify (docs/performance.md):
// the input space, its split into units and shards, and the shard logs that
// make a run restartable and let shards from many machines merge into one
// summary.  No Verilator here: polardot-verify drives the model.
//
// The space.  The result depends on beta_n and beta_l only through
// SUM3 = beta_n - beta_l (mod 2^A): rg2 and rg4 feed nothing else in
// rtl/polardot_fig2.v and rtl/polardot_pipe.v (formal/reduction.ys proves
// it on the netlist), and the SUM3 test checks that wire on every one of
// the 2^(2A) pairs.  So every distinct input is one (alpha_n, alpha_l,
// d = SUM3): 2^(3A) of them.  Unit u holds alpha_n = u, every alpha_l and
// every d, 2^(2A) vectors; vector i of it has alpha_l = i >> A, d = i mod
// 2^A, and beta_l = (d * 0x9E3779B1 + alpha_l + u) mod 2^A (a different
// beta_l per d, covering every code), beta_n = d + beta_l.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "polardot/golden.hpp"
#include "polardot/widths.hpp"

namespace polardot::sim {

// What a run covers: the block (fig2 or pipe), the RTL it was Verilated
// from, its widths, and the share of each unit run under back-pressure (the
// first 1/pressure_share of its vectors, with random pauses of input valid
// and output ready; 0: none).  Every log names all four, and logs of another
// run are refused, so a run resumed on other sessions or machines, or merged
// from them, is one run of one RTL.
struct Space {
    std::string design = "pipe";
    // The first 16 hex digits of a SHA-256 over the block's source files
    // (sim/verify/CMakeLists.txt computes it when the build is configured);
    // "" in the unit tests of the logs.
    std::string rtl;
    Widths widths{12, 12};
    unsigned pressure_share = 16;
};

// K/N: the K-th of N shards, 1 <= K <= N.
struct ShardSpec {
    unsigned index = 1;
    unsigned count = 1;
    std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};
// Parses "K/N"; throws std::invalid_argument with the reason.
ShardSpec parse_shard(const std::string& text);

// Units [first, last) of shard K/N out of `units` (contiguous, sizes
// differing by at most one).
struct UnitRange {
    std::uint32_t first = 0;
    std::uint32_t last = 0;
};
UnitRange shard_units(const ShardSpec& shard, std::uint32_t units);

inline std::uint32_t unit_count(const Widths& w) {
    return w.angle_codes();
}
inline std::uint64_t vectors_per_unit(const Widths& w) {
    return std::uint64_t{w.angle_codes()} * w.angle_codes();
}
// The vectors of a unit run under back-pressure (the first ones).
inline std::uint64_t pressured_per_unit(const Space& sp) {
    return sp.pressure_share ? vectors_per_unit(sp.widths) / sp.pressure_share : 0;
}
inline AngleVector exhaustive_vector(const Widths& w, std::uint32_t unit, std::uint64_t i) {
    const std::uint32_t m = w.angle_mask();
    const auto alpha_l = static_cast<std::uint32_t>(i >> w.angle_w) & m;
    const auto d = static_cast<std::uint32_t>(i) & m;
    const std::uint32_t beta_l = (d * 0x9E3779B1U + alpha_l + unit) & m;
    return {unit, (d + beta_l) & m, alpha_l, beta_l};
}

// What one unit gave.
struct UnitRecord {
    std::uint32_t unit = 0;
    std::uint64_t vectors = 0;     // of the unit
    std::uint64_t mismatches = 0;  // results wrong, spurious or never given
    double worst_lsb = 0.0;        // against the exact dot product of the codes
    AngleVector worst_vector{};
    std::uint64_t fingerprint = 0;  // of the unit's results in order
    double seconds = 0.0;
    std::string first_mismatch = "-";  // "aN,bN,aL,bL got G want W", or "-"
};
std::string format_record(const UnitRecord& r);
// Parses a line written by format_record; false if it is not one (a line
// cut short by a kill, for instance).
bool parse_record(const std::string& line, UnitRecord& r);

// The SUM3 test's result (sum3.log).
struct Sum3Record {
    std::uint64_t pairs = 0;
    std::uint64_t sum3_mismatches = 0;    // SUM3 wire differs from beta_n - beta_l
    std::uint64_t result_mismatches = 0;  // result differs from the golden model
    std::string first_mismatch = "-";
    double seconds = 0.0;
    bool passed(const Widths& w) const {
        return pairs == vectors_per_unit(w) && sum3_mismatches == 0 && result_mismatches == 0;
    }
};
std::string format_sum3(const Space& sp, const Sum3Record& r);
std::optional<Sum3Record> read_sum3(const std::string& dir, const Space& sp);
void write_sum3(const std::string& dir, const Space& sp, const Sum3Record& r);

// A shard's log: "<dir>/shard-K-of-N.log", a header line naming the
// widths and the shard, then one record per finished unit, appended and
// flushed to disk as each unit ends.
std::string shard_log_path(const std::string& dir, const ShardSpec& shard);
std::string shard_header(const Space& sp, const ShardSpec& shard);

// Reads the log of a shard (empty when there is none, or when it has no
// whole header line yet).  A last line cut short (a kill, or a record
// another process is still writing) is left out; with `repair`, which only
// the shard's own process may ask for before it appends, the file is
// rewritten without it.  Throws std::runtime_error if the log belongs to
// other widths or another split, or holds a unit outside the shard.
std::vector<UnitRecord> load_shard_log(const std::string& dir, const Space& sp,
                                       const ShardSpec& shard, bool repair = false);

// The distinct units of the shard on record in its log.
std::size_t shard_units_done(const std::string& dir, const Space& sp, const ShardSpec& shard);

// The split (N) of the shard logs in a directory, 0 when there are none.
// Throws std::runtime_error if the directory holds logs of two splits.
unsigned split_in(const std::string& dir);

// Appends records to a shard log, each made durable (fsync) before the
// next; creates the log with its header.
class ShardLog {
public:
    ShardLog(const std::string& dir, const Space& sp, const ShardSpec& shard);
    ~ShardLog();
    ShardLog(const ShardLog&) = delete;
    ShardLog& operator=(const ShardLog&) = delete;
    void append(const UnitRecord& r);

private:
    int fd_ = -1;
    std::string path_;
};

// Every shard log of a directory merged.
struct MergedSummary {
    std::string design;
    std::string rtl;  // Space::rtl of the run
    Widths widths{};
    unsigned pressure_share = 0;
    unsigned shards = 0;               // N of the split
    unsigned shards_complete = 0;      // shards with every unit
    std::vector<unsigned> unfinished;  // K of each shard not complete (1-based)
    std::uint32_t units = 0;           // of the whole space
    std::uint32_t units_done = 0;
    std::uint64_t vectors = 0;
    std::uint64_t mismatches = 0;
    double worst_lsb = 0.0;
    AngleVector worst_vector{};
    std::uint64_t fingerprint = 0;  // of the unit fingerprints in unit order (complete runs)
    double unit_seconds = 0.0;      // sum over units (thread time)
    std::vector<std::string> first_mismatches;  // up to 10
    std::optional<Sum3Record> sum3;
    bool complete() const { return units_done == units && sum3.has_value(); }
    bool passed() const { return complete() && mismatches == 0 && sum3->passed(widths); }
};
// Throws std::runtime_error when the directory mixes widths or splits.
MergedSummary merge_shards(const std::string& dir, const Space& sp);
std::string format_summary(const MergedSummary& s);
// The summary as JSON (summary.json, read by scripts/bench.py).
std::string summary_json(const MergedSummary& s, double wall_seconds, unsigned threads);

// "the Fig. 2 block (polardot_fig2)" for "fig2", and so on.
std::string design_title(const std::string& design);

// "1:02:03" for a duration in seconds.
std::string format_duration(double seconds);

}  // namespace polardot::sim
