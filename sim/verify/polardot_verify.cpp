// SPDX-License-Identifier: Apache-2.0
// polardot-verify: a block, polardot_fig2 or polardot_pipe (--design),
// against the golden model on every distinct input (docs/performance.md,
// "Exhaustive verification").
//
// Shard 1 first runs the SUM3 test: every (beta_n, beta_l) pair through the
// block, the SUM3 the block shows compared with beta_n - beta_l and the
// result with the golden model.  The first 1/16 of each unit runs with
// random pauses on both sides (--pressure-share), so results also leave
// under stalls.  Then each shard sweeps its units (one alpha_n each:
// every alpha_l and every SUM3), on all cores, appending a record per unit
// to its log; a re-run skips the units on record, and --merge adds up every
// shard's log in the directory into one summary.
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "bench/bench_loops.hpp"
#include "check/scoreboard.hpp"
#include "harness/block_models.hpp"
#include "polardot/output_file.hpp"
#include "polardot/prom_locate.hpp"
#include "polardot/tool_cli.hpp"
#include "verify/exhaustive.hpp"

namespace {

using namespace polardot;
using namespace polardot::sim;
using Clock = std::chrono::steady_clock;

struct VerifyOptions {
    Space space{};
    std::string out;
    ShardSpec shard{};
    unsigned threads = 1;
    std::uint64_t max_units = 0;  // 0: no limit
    double progress_every = 0;    // seconds; 0: 1 on a terminal, 30 otherwise
    bool sum3 = true;
    long inject_fault = -1;  // unit whose first result the block is made to get wrong
};

std::string mismatch_text(const SweepResult& r) {
    return format_vector(r.first_bad) + " got " + std::to_string(r.first_got) + " want " +
           std::to_string(r.first_want);
}

// What polardot-verify needs of a block beyond its pins: its Verilated
// models, where the model keeps the SUM3 wire, and the output register a
// fault injection forces.
//
// polardot_pipe hands SUM1..SUM3 to its shell, u_shell, as the angles of
// the three PROM1 copies; Verilator names the slice at the third copy's
// port.  Stage 1 holds the vector taken at the last edge, so after that
// edge the wire must be its difference.
struct PipeVerify {
    using Design = PipeDesign;
    template <class Root>
    static bool sum3_visible(const Root&, bool took) {
        return took;
    }
    template <class Root>
    static std::uint32_t sum3(const Root& r) {
        return r.polardot_pipe__DOT__u_shell__DOT____Vcellinp__g_copies__DOT__g_prom1__BRA__2__KET____DOT__u_prom1__angle_i;
    }
    template <class Top>
    static void flip_result_bit(Top& t) {
        t.rootp->polardot_pipe__DOT__u_shell__DOT__u_out__DOT__dot_q ^= 1U;
        t.dot_o ^= 1U;  // the copy of the register Verilator keeps at the port
    }
};
// polardot_fig2's MX1 passes SUM3 to PROM1 in the clocks where RG1..RG4
// hold a vector (busy_q) and phase_q selects SUM3 (2): then MX1 must be
// beta_n - beta_l of the vector last taken.
struct Fig2Verify {
    using Design = Fig2Design;
    template <class Root>
    static bool sum3_visible(const Root& r, bool) {
        return r.polardot_fig2__DOT__busy_q && r.polardot_fig2__DOT__phase_q == 2;
    }
    template <class Root>
    static std::uint32_t sum3(const Root& r) {
        return r.polardot_fig2__DOT__mx1;
    }
    template <class Top>
    static void flip_result_bit(Top& t) {
        t.rootp->polardot_fig2__DOT__dot_q ^= 1U;
        t.dot_o ^= 1U;  // the copy of the register Verilator keeps at the port
    }
};

// The SUM3 probe: after every edge where the block shows SUM3, it must be
// beta_n - beta_l of the vector last taken.
template <class Verify, class Root>
struct Sum3Probe {
    static constexpr bool kTouchesResult = false;
    Sum3Probe(const Root& r, std::uint32_t m) : root(r), mask(m) {}
    const Root& root;
    std::uint32_t mask;
    std::uint64_t checks = 0;
    std::uint64_t mismatches = 0;
    std::string first;
    void after_edge(const AngleVector& v, bool took) {
        if (!Verify::sum3_visible(root, took)) return;
        ++checks;
        const std::uint32_t want = (v.beta_n - v.beta_l) & mask;
        const std::uint32_t got = Verify::sum3(root);
        if (got != want && mismatches++ == 0) {
            first = format_vector(v) + " sum3 " + std::to_string(got) + " want " +
                    std::to_string(want);
        }
    }
    template <class Top>
    void before_result(Top&, const AngleVector&) const {}
};

// --inject-fault: the block's output register is forced (bit 0 flipped,
// like a simulator's force) while it holds the result of `target`, so the
// block itself gives a wrong result; the expectation is untouched.
template <class Verify>
struct FaultProbe {
    static constexpr bool kTouchesResult = true;
    bool armed = false;
    AngleVector target{};
    void after_edge(const AngleVector&, bool) const {}
    template <class Top>
    void before_result(Top& top, const AngleVector& v) {
        if (!armed || !(v == target)) return;
        armed = false;
        Verify::flip_result_bit(top);
    }
};

// Back-pressure on the first vectors of a unit: random pauses of the source
// and the sink while fewer than `until` vectors are taken, none after.
class SharePressure {
public:
    SharePressure(std::uint32_t seed, std::uint64_t until) : random_(seed), until_(until) {}
    bool offer_new(std::uint64_t taken) { return taken >= until_ || random_.offer_new(); }
    bool sink_ready(std::uint64_t taken) { return taken >= until_ || random_.sink_ready(); }

private:
    RandomPressure random_;
    std::uint64_t until_;
};

// The SUM3 test: pair i is beta_n = i >> A, beta_l = i mod 2^A, with the
// alphas drawn from the pair so that the results vary too.
template <class Verify, class Model>
Sum3Record run_sum3(const VerifyOptions& o) {
    const Widths& w = o.space.widths;
    const GoldenModel golden(w);
    BlockDut<Model, typename Verify::Design> dut(w, false);
    const std::uint32_t m = w.angle_mask();
    Sum3Record rec;
    const auto t0 = Clock::now();
    using Root = std::decay_t<decltype(*dut.harness().top().rootp)>;
    Sum3Probe<Verify, Root> probe(*dut.harness().top().rootp, m);
    const SweepResult r = checked_sweep(
        dut, vectors_per_unit(w),
        [&](std::uint64_t i) {
            const auto bn = static_cast<std::uint32_t>(i >> w.angle_w) & m;
            const auto bl = static_cast<std::uint32_t>(i) & m;
            return AngleVector{(bn * 5U + bl) & m, bn, (bl * 3U + 7U) & m, bl};
        },
        [&](const AngleVector& v) { return golden.dot(v); }, nullptr, w.cos_w, probe);
    rec.pairs = r.vectors;
    rec.sum3_mismatches = probe.mismatches;
    // Every pair must have shown its SUM3 once: a probe that never looks
    // proves nothing.
    if (probe.checks != r.vectors && probe.mismatches == 0) {
        rec.sum3_mismatches = 1;
        probe.first = "SUM3 seen " + std::to_string(probe.checks) + " times for " +
                      std::to_string(r.vectors) + " pairs";
    }
    rec.result_mismatches = r.mismatches;
    rec.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (!probe.first.empty()) {
        rec.first_mismatch = probe.first;
    } else if (r.mismatches) {
        rec.first_mismatch = mismatch_text(r);
    }
    return rec;
}

template <class Verify, class Model>
UnitRecord run_unit(const VerifyOptions& o, const GoldenModel& golden, const ExactTable& exact,
                    std::uint32_t unit) {
    const Widths& w = o.space.widths;
    BlockDut<Model, typename Verify::Design> dut(w, false);
    FaultProbe<Verify> fault;
    fault.armed = o.inject_fault == static_cast<long>(unit);
    fault.target = exhaustive_vector(w, unit, 0);
    const auto t0 = Clock::now();
    const SweepResult r = checked_sweep(
        dut, vectors_per_unit(w), [&](std::uint64_t i) { return exhaustive_vector(w, unit, i); },
        [&](const AngleVector& v) { return golden.dot(v); }, &exact, w.cos_w, fault,
        SharePressure(0x9E3779B9U ^ unit, pressured_per_unit(o.space)));
    UnitRecord rec;
    rec.unit = unit;
    rec.vectors = vectors_per_unit(w);  // taken or not: the untaken count as mismatches
    rec.mismatches = r.mismatches;
    rec.worst_lsb = r.worst_lsb;
    rec.worst_vector = r.worst_vector;
    rec.fingerprint = r.fingerprint;
    rec.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (r.mismatches) rec.first_mismatch = mismatch_text(r);
    return rec;
}

void print_progress(std::FILE* f, bool tty, const ShardSpec& shard, std::uint64_t done,
                    std::uint64_t total, std::uint64_t done_now, std::uint64_t vectors_now,
                    std::uint64_t mismatches, double elapsed, std::uint64_t left) {
    const double rate = elapsed > 0 ? static_cast<double>(vectors_now) / elapsed : 0.0;
    const double eta =
        done_now ? elapsed / static_cast<double>(done_now) * static_cast<double>(left) : 0.0;
    std::fprintf(f,
                 "%sverify %s: %llu/%llu units (%.1f%%), %llu mismatches, %.3g vectors/s, "
                 "elapsed %s, ETA %s%s",
                 tty ? "\r" : "", shard.text().c_str(), static_cast<unsigned long long>(done),
                 static_cast<unsigned long long>(total),
                 100.0 * static_cast<double>(done) / static_cast<double>(total ? total : 1),
                 static_cast<unsigned long long>(mismatches), rate,
                 format_duration(elapsed).c_str(), done_now ? format_duration(eta).c_str() : "-",
                 tty ? "   " : "\n");
    std::fflush(f);
}

// Shard 1: the SUM3 test, unless a passing one is on record.
template <class Verify, class Model>
void sum3_test(const VerifyOptions& o) {
    const auto known = read_sum3(o.out, o.space);
    if (known && known->passed(o.space.widths)) {
        std::fprintf(stderr, "verify: SUM3 test on record: %s\n",
                     format_sum3(o.space, *known).c_str());
        return;
    }
    std::fprintf(stderr, "verify: SUM3 test, every (beta_n, beta_l) pair ...\n");
    const Sum3Record s = run_sum3<Verify, Model>(o);
    write_sum3(o.out, o.space, s);
    std::fprintf(stderr, "verify: %s\n", format_sum3(o.space, s).c_str());
}

// What a shard has on record and what it runs now.
struct ShardPlan {
    std::uint64_t total = 0;          // units in the shard
    std::size_t on_record = 0;        // finished before this run
    std::uint64_t mismatches = 0;     // in the records so far
    std::vector<std::uint32_t> todo;  // to run now (--max-units caps it)
    std::size_t pending_all = 0;      // not on record, cap or not
    bool resumed = false;             // some units were on record
};

ShardPlan plan_shard(const VerifyOptions& o) {
    const UnitRange range = shard_units(o.shard, unit_count(o.space.widths));
    const std::vector<UnitRecord> known = load_shard_log(o.out, o.space, o.shard, true);
    std::set<std::uint32_t> on_record;
    ShardPlan p;
    for (const auto& r : known) {
        on_record.insert(r.unit);
        p.mismatches += r.mismatches;
    }
    for (std::uint32_t u = range.first; u < range.last; ++u) {
        if (on_record.count(u) == 0) p.todo.push_back(u);
    }
    p.total = range.last - range.first;
    p.on_record = on_record.size();
    p.pending_all = p.todo.size();
    p.resumed = !known.empty();
    if (o.max_units && p.todo.size() > o.max_units) p.todo.resize(o.max_units);
    if (p.resumed) {
        std::fprintf(stderr, "verify %s: %zu of %llu units on record, %zu to run\n",
                     o.shard.text().c_str(), p.on_record, static_cast<unsigned long long>(p.total),
                     p.todo.size());
    }
    return p;
}

// Finished units, handed from the workers to the thread that logs them.
struct FinishedUnits {
    std::mutex mu;
    std::condition_variable cv;
    std::deque<UnitRecord> records;
    std::string worker_error;
};

// Runs plan.todo on `threads` workers and logs each unit as it finishes,
// with progress lines; returns the units done.  A worker's error is thrown.
template <class Verify, class Model>
std::uint64_t run_units(const VerifyOptions& o, ShardPlan& plan, unsigned threads) {
    const Widths& w = o.space.widths;
    ShardLog log(o.out, o.space, o.shard);
    const GoldenModel golden(w);
    const ExactTable exact(w);
    const std::vector<std::uint32_t>& todo = plan.todo;
    std::atomic<std::size_t> next{0};
    FinishedUnits done;
    std::vector<std::thread> pool;
    pool.reserve(threads);
    for (unsigned k = 0; k < threads; ++k) {
        pool.emplace_back([&] {
            try {
                for (std::size_t i = next++; i < todo.size(); i = next++) {
                    UnitRecord r = run_unit<Verify, Model>(o, golden, exact, todo[i]);
                    std::lock_guard<std::mutex> lock(done.mu);
                    done.records.push_back(std::move(r));
                    done.cv.notify_one();
                }
            } catch (const std::exception& e) {
                std::lock_guard<std::mutex> lock(done.mu);
                done.worker_error = e.what();
                next = todo.size();
                done.cv.notify_one();
            }
        });
    }
    // The workers stop and are joined whatever ends the loop below.
    struct JoinPool {
        std::vector<std::thread>& pool;
        std::atomic<std::size_t>& next;
        std::size_t end;
        ~JoinPool() {
            next = end;
            for (auto& t : pool) {
                if (t.joinable()) t.join();
            }
        }
    } join_pool{pool, next, todo.size()};

    const bool tty = ::isatty(STDERR_FILENO) != 0;
    const double every = o.progress_every > 0 ? o.progress_every : (tty ? 1.0 : 30.0);
    const auto t0 = Clock::now();
    auto last_print = t0;
    std::uint64_t done_now = 0;
    std::uint64_t vectors_now = 0;
    while (done_now < todo.size()) {
        std::unique_lock<std::mutex> lock(done.mu);
        done.cv.wait_for(lock, std::chrono::milliseconds(200),
                         [&] { return !done.records.empty() || !done.worker_error.empty(); });
        if (!done.worker_error.empty()) break;
        std::deque<UnitRecord> batch;
        batch.swap(done.records);
        lock.unlock();
        for (const UnitRecord& r : batch) {
            log.append(r);
            ++done_now;
            vectors_now += r.vectors;
            plan.mismatches += r.mismatches;
            if (r.mismatches) {
                std::fprintf(stderr, "%sverify: MISMATCH in unit %u (alpha_n = %u): %s\n",
                             tty ? "\n" : "", r.unit, r.unit, r.first_mismatch.c_str());
            }
        }
        const auto now = Clock::now();
        if (std::chrono::duration<double>(now - last_print).count() >= every ||
            done_now == todo.size()) {
            last_print = now;
            print_progress(stderr, tty, o.shard, plan.on_record + done_now, plan.total, done_now,
                           vectors_now, plan.mismatches,
                           std::chrono::duration<double>(now - t0).count(),
                           plan.pending_all - done_now);
        }
    }
    for (auto& t : pool) t.join();
    if (tty) std::fputc('\n', stderr);
    if (!done.worker_error.empty()) throw std::runtime_error(done.worker_error);
    return done_now;
}

// Runs the shard's units not on record yet; returns 0 when the shard is
// complete without a mismatch, 1 on a mismatch, 3 when it stopped early.
template <class Verify, class Model>
int run_shard(const VerifyOptions& o) {
    std::filesystem::create_directories(o.out);
    const auto t_start = Clock::now();
    if (const unsigned split = split_in(o.out); split != 0 && split != o.shard.count) {
        throw std::runtime_error(o.out + " holds the logs of a split into " +
                                 std::to_string(split) + " shards, not " +
                                 std::to_string(o.shard.count) + "; keep one split per directory");
    }
    if (o.sum3 && o.shard.index == 1) sum3_test<Verify, Model>(o);

    ShardPlan plan = plan_shard(o);
    const unsigned threads = static_cast<unsigned>(
        std::min<std::size_t>(o.threads, std::max<std::size_t>(plan.todo.size(), 1)));
    const std::uint64_t done_now = run_units<Verify, Model>(o, plan, threads);

    const double wall = std::chrono::duration<double>(Clock::now() - t_start).count();
    const MergedSummary s = merge_shards(o.out, o.space);
    {
        // A wall time only for a whole space done in this one run; a resumed
        // or split run has the thread time alone.
        const bool whole_run = !plan.resumed && s.shards == 1;
        OutputFile json(o.out + "/summary.json");
        json.stream() << summary_json(s, whole_run ? wall : 0.0, threads);
        json.commit();
    }
    std::fprintf(stderr, "verify %s: %llu units this run in %s on %u threads\n",
                 o.shard.text().c_str(), static_cast<unsigned long long>(done_now),
                 format_duration(wall).c_str(), threads);
    std::cerr << format_summary(s);
    if (plan.mismatches) return 1;
    return plan.on_record + done_now == plan.total ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "polardot-verify: a block (--design) against the golden model on every distinct input:\n"
        "all 2^(3*ANGLE_W) (alpha_n, alpha_l, beta_n - beta_l), after a test of SUM3 on every\n"
        "(beta_n, beta_l) pair.  Restartable: each shard logs a record per finished unit in\n"
        "--out, and a re-run does only what is not on record.  Exit status: 0 pass, 1 mismatch,\n"
        "2 bad options or files, 3 not finished (--max-units, or --merge of an unfinished run)."};
    VerifyOptions o;
    std::string widths = "12:12";
    std::string shard = "1/1";
    bool merge = false;
    unsigned list_unfinished = 0;
    o.threads = std::max(1U, std::thread::hardware_concurrency());
    app.add_option("--design", o.space.design,
                   "the block: fig2 (polardot_fig2, the paper's Fig. 2) or pipe (polardot_pipe)")
        ->check(CLI::IsMember({"fig2", "pipe"}));
    app.add_option("--pressure-share", o.space.pressure_share,
                   "the first 1/N of each unit runs with random pauses of input valid and output "
                   "ready (each 1/4 a clock); 0: none (default 16)")
        ->check(CLI::Range(0U, 1U << 20));
    app.add_option("--widths", widths, "ANGLE_W:COS_W of the Verilated build")
        ->check(CLI::IsMember({"12:12", "8:8", "10:14"}));
    app.add_option("--out", o.out, "directory of the shard logs and the summary")->required();
    app.add_option("--shard", shard, "run the K-th of N shards (K/N), e.g. a job array's index");
    app.add_option("--threads", o.threads,
                   "model instances on as many threads (default: all cores)")
        ->check(CLI::Range(1U, 1024U));
    app.add_option("--max-units", o.max_units, "stop after this many units (0: no limit)");
    app.add_option("--progress-every", o.progress_every,
                   "seconds between progress lines (default 1 on a terminal, 30 otherwise)")
        ->check(CLI::Range(0.0, 86400.0));
    app.add_flag("!--no-sum3", o.sum3, "shard 1: skip the SUM3 test");
    app.add_flag("--merge", merge, "run nothing: merge the logs in --out and print the summary");
    app.add_option("--list-unfinished", list_unfinished,
                   "run nothing: print the K of every shard of N not complete (for a job array)")
        ->check(CLI::Range(1U, 1U << 24));
    app.add_option("--inject-fault", o.inject_fault,
                   "self-test: flip a bit of the block's output register while it holds the result of "
                   "this unit's first vector (the block is wrong, the expectation is not)");
    std::string prom_dir;
    polardot::add_prom_dir_option(app, prom_dir);
    if (const int rc = polardot::parse_command_line(app, argc, argv, "polardot-verify"); rc >= 0) {
        return rc;
    }
    try {
        o.shard = parse_shard(shard);
    } catch (const std::exception& e) {
        std::cerr << "polardot-verify: " << e.what() << '\n';
        return 2;
    }
    o.space.rtl = o.space.design == "fig2" ? POLARDOT_RTL_ID_FIG2 : POLARDOT_RTL_ID_PIPE;
    o.space.widths =
        widths == "8:8" ? Widths{8, 8} : widths == "10:14" ? Widths{10, 14} : Widths{12, 12};
    const Widths& w = o.space.widths;
    try {
        if (list_unfinished) {
            std::vector<unsigned> left;
            for (unsigned k = 1; k <= list_unfinished; ++k) {
                const ShardSpec s{k, list_unfinished};
                const UnitRange range = shard_units(s, unit_count(w));
                if (shard_units_done(o.out, o.space, s) != range.last - range.first) {
                    left.push_back(k);
                }
            }
            for (std::size_t i = 0; i < left.size(); ++i) std::cout << (i ? "," : "") << left[i];
            std::cout << '\n';
            return 0;
        }
        if (merge) {
            const MergedSummary s = merge_shards(o.out, o.space);
            std::cout << format_summary(s);
            OutputFile json(o.out + "/summary.json");
            json.stream() << summary_json(s, 0.0, 0);
            json.commit();
            return s.passed() ? 0 : (s.mismatches || (s.sum3 && !s.sum3->passed(w))) ? 1 : 3;
        }
        // PROM1's table, found and checked before anything runs.
        polardot::set_prom_dir(prom_dir);
        (void)polardot::prom_table(w);
        const bool fig2 = o.space.design == "fig2";
        if (w == Widths{8, 8}) {
            return fig2 ? run_shard<Fig2Verify, Fig2Model_a8_c8>(o)
                        : run_shard<PipeVerify, PipeModel_a8_c8>(o);
        }
        if (w == Widths{10, 14}) {
            return fig2 ? run_shard<Fig2Verify, Fig2Model_a10_c14>(o)
                        : run_shard<PipeVerify, PipeModel_a10_c14>(o);
        }
        return fig2 ? run_shard<Fig2Verify, Fig2Model_a12_c12>(o)
                    : run_shard<PipeVerify, PipeModel_a12_c12>(o);
    } catch (const std::exception& e) {
        std::cerr << "polardot-verify: " << e.what() << '\n';
        return 2;
    }
}
