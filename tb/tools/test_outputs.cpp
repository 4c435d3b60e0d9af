// SPDX-License-Identifier: Apache-2.0
// Where results go (docs/reliability.md, "Where results go"): the output
// layer (common/src/output_file.cpp) on its own, and every program and
// output flag run against a symbolic link, a device, a FIFO with a reader,
// a full disk (RLIMIT_FSIZE, which the tools turn into EFBIG), /dev/full as
// standard output, and a standard output whose reader has gone.  No case
// needs root or a mount.  Every program runs under `timeout`, so a hang
// fails the test instead of stalling CI (status 124).  The table below is
// the source of the catalogue's rows; a second test fails when
// docs/reliability.md does not show a row exactly as rendered
// (POLARDOT_PRINT_TABLE=1 prints them).
#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "polardot/output_file.hpp"
#include "harness/checked_trace.hpp"
#include "tb_common.hpp"

namespace {

using polardot::tb::listing;
using polardot::tb::read_file;
using polardot::tb::run_shell;
using polardot::tb::TempDir;

bool is_char_device(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

// ---------------------------------------------------------------- the catalogue
struct OutputCase {
    const char* what;     // where the output goes, in words
    std::string setup;    // shell, run in the case's directory first (not shown)
    std::string command;  // as a user types it (bash, with pipefail)
    int status;           // expected exit status
    std::string message;  // expected in standard error, exactly ("" for none)
    std::string after;    // shell test that must hold afterwards
    bool leaves_nothing;  // the directory is as setup left it
};

const std::string kFifoReader = "mkfifo f; (cat f > got.txt &) ;";

std::vector<OutputCase> cases() {
    const std::string sim = "polardot-sim --random 200000";
    const std::string sc = "polardot-sim-sc --random 100000";
    const std::string limit = "ulimit -f 64; ";  // 64 KiB
    return {
        // ---- polardot-sim, the result CSV
        {"CSV through a symbolic link", "echo old > target.csv; ln -s target.csv link.csv",
         "polardot-sim --random 10 -o link.csv", 0, "PASS: 10 results, 0 mismatches",
         "test -L link.csv && test \"$(readlink link.csv)\" = target.csv && "
         "test $(wc -l < target.csv) = 11",
         false},
        {"CSV to a dangling symbolic link", "ln -s new.csv link.csv",
         "polardot-sim --random 10 -o link.csv", 0, "PASS: 10 results, 0 mismatches",
         "test -L link.csv && test $(wc -l < new.csv) = 11", false},
        {"CSV to /dev/null", "", "polardot-sim --random 10 -o /dev/null", 0,
         "PASS: 10 results, 0 mismatches", "test -c /dev/null", false},
        {"CSV to a FIFO with a reader", kFifoReader, "polardot-sim --random 10 -o f; sleep 0.2", 0,
         "PASS: 10 results, 0 mismatches", "test -p f && test $(wc -l < got.txt) = 11", false},
        {"CSV on a full disk", "", limit + sim + " -o out.csv", 2,
         "polardot-sim: cannot write out.csv: File too large", "", true},
        {"CSV replacing a file on a full disk", "echo old > out.csv", limit + sim + " -o out.csv",
         2, "polardot-sim: cannot write out.csv: File too large", "test \"$(cat out.csv)\" = old",
         true},
        {"CSV to a full standard output", "", sim + " -o - > /dev/full", 2,
         "polardot-sim: cannot write standard output: No space left on device", "", true},
        {"CSV to a standard output whose reader has gone", "",
         sim + " -o - --vcd w.vcd | head -c 1 > /dev/null", 141, "", "", true},
        {"CSV to /dev/full", "", sim + " -o /dev/full", 2,
         "polardot-sim: cannot write /dev/full: No space left on device", "", true},
        // ---- polardot-sim, the waveforms
        {"VCD on a full disk", "", limit + sim + " --vcd w.vcd", 2,
         "polardot-sim: cannot write w.vcd: File too large", "", true},
        {"FST on a full disk", "", limit + sim + " --fst w.fst", 2,
         "polardot-sim: cannot write w.fst: File too large", "", true},
        {"VCD through a symbolic link", "ln -s target.vcd link.vcd",
         "polardot-sim --random 10 --vcd link.vcd", 0, "PASS: 10 results, 0 mismatches",
         "test -L link.vcd && grep -q enddefinitions target.vcd", false},
        {"VCD to /dev/null", "", "polardot-sim --random 10 --vcd /dev/null", 0,
         "PASS: 10 results, 0 mismatches", "test -c /dev/null", false},
        {"FST to a FIFO with a reader", kFifoReader, "polardot-sim --random 10 --fst f; sleep 0.2",
         0, "PASS: 10 results, 0 mismatches", "test -p f && test $(wc -c < got.txt) -gt 100",
         false},
        // ---- polardot-sim-sc
        {"SystemC: CSV on a full disk", "", limit + sc + " -o out.csv", 2,
         "polardot-sim-sc: cannot write out.csv: File too large", "", true},
        {"SystemC: VCD on a full disk", "", limit + sc + " --vcd w.vcd", 2,
         "polardot-sim-sc: cannot write w.vcd: File too large", "", true},
        {"SystemC: FST on a full disk", "", limit + sc + " --fst w.fst", 2,
         "polardot-sim-sc: cannot write w.fst: File too large", "", true},
        {"SystemC: CSV to /dev/null", "", "polardot-sim-sc --random 10 -o /dev/null", 0,
         "PASS: 10 results, 0 mismatches", "test -c /dev/null", false},
        // ---- polardot-prom, the hex table
        {"PROM: hex through a symbolic link", "echo old > t.hex; ln -s t.hex link.hex",
         "polardot-prom -o link.hex", 0, "", "test -L link.hex && test $(grep -c . t.hex) = 1025",
         false},
        {"PROM: hex on a full disk", "", "ulimit -f 2; polardot-prom -o out.hex", 2,
         "polardot-prom: cannot write out.hex: File too large", "", true},
        {"PROM: hex to a full standard output", "", "polardot-prom -o - > /dev/full", 2,
         "polardot-prom: cannot write standard output: No space left on device", "", true},
        // ---- polardot-render, the PNGs
        {"render: PNG on a full disk", "",
         "ulimit -f 4; polardot-render --size 96 --engine golden -o r.png", 2,
         "polardot-render: cannot write r.png: File too large", "", true},
        {"render: PNG through a symbolic link", "ln -s target.png link.png",
         "polardot-render --size 32 --engine golden -o link.png", 0, "",
         "test -L link.png && test -s target.png", false},
        {"render: reference PNG to /dev/null", "",
         "polardot-render --size 32 --engine golden -o r.png --reference /dev/null", 0, "",
         "test -c /dev/null && test -s r.png", false},
        // ---- polardot-accuracy and polardot-bench: their reports on standard output
        {"accuracy: report to a full standard output", "",
         "polardot-accuracy --angle-w 8 --cos-w 8 --exhaustive > /dev/full", 2,
         "polardot-accuracy: cannot write standard output: No space left on device", "", true},
        {"bench: figures to a full standard output", "",
         "polardot-bench --only golden --vectors 1000 --reps 1 > /dev/full", 2,
         "polardot-bench: cannot write standard output: No space left on device", "", true},
        // ---- polardot-verify: the shard log, the summary and its JSON
        {"verify: shard log on a full disk", "mkdir v",
         "ulimit -f 1; polardot-verify --widths 8:8 --out v --threads 1", 2,
         "polardot-verify: cannot write v/shard-1-of-1.log: File too large", "", false},
        {"verify: merged summary to a full standard output",
         "mkdir v; polardot-verify --widths 8:8 --out v --threads 1 --max-units 2 --no-sum3 || "
         "true",
         "polardot-verify --widths 8:8 --out v --merge > /dev/full", 2,
         "polardot-verify: cannot write standard output: No space left on device", "", false},
    };
}

// The markdown row of a case, as docs/reliability.md shows it.
std::string row(std::size_t n, const OutputCase& c) {
    std::string msg = c.message.empty() ? std::string("(none)") : "`" + c.message + "`";
    std::string cmd = c.command;
    for (std::size_t i = 0; (i = cmd.find('|', i)) != std::string::npos; i += 2) {
        cmd.replace(i, 1, "\\|");
    }
    return "| O" + std::to_string(n) + " | " + c.what + " | `" + cmd + "` | " +
           std::to_string(c.status) + " | " + msg + " |";
}

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (const char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return q + "'";
}

}  // namespace

TEST_CASE("every program and flag on links, devices, FIFOs and full disks", "[outputs]") {
    const auto all = cases();
    for (std::size_t n = 0; n < all.size(); ++n) {
        const OutputCase& c = all[n];
        CAPTURE(n + 1, c.what, c.command);
        TempDir dir;
        if (!c.setup.empty()) {
            REQUIRE(run_shell("cd '" + dir.path + "' && PATH=" POLARDOT_BUILD_DIR ":$PATH && (" +
                              c.setup + ") 2>/dev/null") == 0);
        }
        const std::string before = listing(dir.path);
        const std::string err = dir.path + ".stderr";
        const std::string script =
            "set -o pipefail; PATH=" POLARDOT_BUILD_DIR ":$PATH; " + c.command;
        const int status = run_shell("cd '" + dir.path + "' && timeout 120 bash -c " +
                                     quoted(script) + " < /dev/null 2> '" + err + "'");
        const std::string stderr_text = read_file(err);
        std::remove(err.c_str());
        INFO("stderr: " << stderr_text.substr(0, 600));
        CHECK(status == c.status);
        if (!c.message.empty()) CHECK(stderr_text.find(c.message) != std::string::npos);
        if (c.status != 0) CHECK(stderr_text.find("PASS") == std::string::npos);
        if (!c.after.empty()) CHECK(run_shell("cd '" + dir.path + "' && " + c.after) == 0);
        const std::string after = listing(dir.path);
        INFO("before:\n" << before << "after:\n" << after);
        if (c.leaves_nothing) CHECK(after == before);
        CHECK(after.find(".tmp") == std::string::npos);  // never a temporary left
        CHECK(is_char_device("/dev/null"));
    }
}

TEST_CASE("docs/reliability.md shows every row as it is tested", "[outputs]") {
    const auto all = cases();
    std::vector<std::string> rows;
    for (std::size_t n = 0; n < all.size(); ++n) rows.push_back(row(n + 1, all[n]));
    const auto missing = polardot::tb::rows_missing_from(POLARDOT_RELIABILITY_DOC, rows);
    CAPTURE(missing);
    CHECK(missing.empty());
}

// ---------------------------------------------------------------- the layer itself
TEST_CASE("a regular file appears only at commit, whole, with its old mode", "[outputs]") {
    TempDir dir;
    const std::string path = dir / "out.txt";
    {
        std::ofstream(path) << "old\n";
        ::chmod(path.c_str(), 0640);
        polardot::OutputFile out(path);
        out.stream() << "new\n";
        CHECK(read_file(path) == "old\n");  // untouched until commit
        CHECK(listing(dir.path).find(".out.txt.tmp") != std::string::npos);
        out.commit();
    }
    CHECK(read_file(path) == "new\n");
    struct stat st {};
    REQUIRE(::stat(path.c_str(), &st) == 0);
    CHECK((st.st_mode & 0777) == 0640);
    CHECK(listing(dir.path) == "./out.txt\n");
}

TEST_CASE("without commit nothing appears and the old file stays", "[outputs]") {
    TempDir dir;
    {
        polardot::OutputFile out(dir / "new.txt");
        out.stream() << "half";
    }
    CHECK(listing(dir.path).empty());
    std::ofstream(dir / "old.txt") << "old\n";
    {
        polardot::OutputFile out(dir / "old.txt");
        out.stream() << "half";
    }
    CHECK(read_file(dir / "old.txt") == "old\n");
    CHECK(listing(dir.path) == "./old.txt\n");
}

TEST_CASE("a chain of symbolic links stays, its last target is replaced", "[outputs]") {
    TempDir dir;
    std::ofstream(dir / "real.txt") << "old\n";
    REQUIRE(::symlink("real.txt", (dir / "a").c_str()) == 0);
    REQUIRE(::symlink("a", (dir / "b").c_str()) == 0);
    polardot::OutputFile out(dir / "b");
    out.stream() << "new\n";
    out.commit();
    CHECK(read_file(dir / "real.txt") == "new\n");
    char target[64] = {};
    REQUIRE(::readlink((dir / "b").c_str(), target, sizeof target - 1) > 0);
    CHECK(std::string(target) == "a");
    REQUIRE(::symlink("loop2", (dir / "loop1").c_str()) == 0);
    REQUIRE(::symlink("loop1", (dir / "loop2").c_str()) == 0);
    CHECK_THROWS_WITH(polardot::OutputFile(dir / "loop1"),
                      Catch::Contains("too many levels of symbolic links"));
}

TEST_CASE("devices are written in place and never replaced", "[outputs]") {
    for (const char* dev : {"/dev/null", "/dev/zero"}) {
        CAPTURE(dev);
        polardot::OutputFile out(dev);
        CHECK(out.kind() == polardot::OutputKind::in_place);
        out.stream() << std::string(200000, 'x');
        out.commit();
        CHECK(is_char_device(dev));
    }
    polardot::OutputFile full("/dev/full");
    CHECK_THROWS_WITH(full.write(std::string(1 << 17, 'x').data(), 1 << 17),
                      "cannot write /dev/full: No space left on device");
    CHECK(full.failed());
    CHECK_FALSE(full.write_noexcept("y", 1));
    CHECK(is_char_device("/dev/full"));
}

TEST_CASE("a file-size limit fails the write with EFBIG and leaves nothing", "[outputs]") {
    TempDir dir;
    rlimit old{};
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &old) == 0);
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old;
    small.rlim_cur = 4096;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
    std::string what;
    try {
        polardot::OutputFile out(dir / "big.txt");
        out.stream() << std::string(100000, 'x');
        out.commit();
    } catch (const polardot::WriteError& e) {
        what = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, old_handler);
    CHECK(what == "cannot write " + (dir / "big.txt") + ": File too large");
    CHECK(listing(dir.path).empty());
}

TEST_CASE("a library that writes by name commits through the same layer", "[outputs]") {
    TempDir dir;
    {
        polardot::OutputByName out(dir / "w.bin");
        CHECK(out.writer_path() != dir / "w.bin");
        std::ofstream(out.writer_path()) << "bytes";
        out.check_room();
        out.commit();
    }
    CHECK(read_file(dir / "w.bin") == "bytes");
    {
        polardot::OutputByName out(dir / "bad.bin");
        std::ofstream(out.writer_path()) << "half";
        CHECK_THROWS_WITH(out.commit("the file is incomplete"),
                          "cannot write " + (dir / "bad.bin") + ": the file is incomplete");
    }
    CHECK(listing(dir.path) == "./w.bin\n");
    {
        polardot::OutputByName out("/dev/null");  // written elsewhere, copied in place
        std::ofstream(out.writer_path()) << "bytes";
        out.commit();
    }
    CHECK(is_char_device("/dev/null"));
}

TEST_CASE("a directory and /dev/stdout-style names", "[outputs]") {
    TempDir dir;
    CHECK_THROWS_WITH(polardot::OutputFile(dir.path), Catch::EndsWith(": it is a directory"));
    CHECK(polardot::resolve_output("-").kind == polardot::OutputKind::descriptor);
    CHECK(polardot::resolve_output("/dev/stdout").fd == 1);
    CHECK(polardot::resolve_output("/dev/fd/2").fd == 2);
    CHECK(polardot::resolve_output("/proc/self/fd/1").fd == 1);
    CHECK(polardot::resolve_output("-").path == "standard output");
}

TEST_CASE("a truncated FST file is refused, a whole one accepted", "[outputs]") {
    TempDir dir;
    const std::string fst = dir / "w.fst";
    REQUIRE(run_shell("'" POLARDOT_BUILD_DIR "/polardot-sim' --random 50 --fst '" + fst +
                      "' 2>/dev/null") == 0);
    CHECK(polardot::sim::fst_file_problem(fst, false, 0).empty());
    CHECK(polardot::sim::fst_file_problem(fst, true, 1) ==
          "the FST file ends before the last time dumped (a write failed)");
    const std::string whole = read_file(fst);
    REQUIRE(whole.size() > 400);
    for (const std::size_t keep : {whole.size() / 2, whole.size() - 100, std::size_t{64}}) {
        CAPTURE(keep, whole.size());
        const std::string cut = dir / "cut.fst";
        std::ofstream(cut, std::ios::binary) << whole.substr(0, keep);
        CHECK_FALSE(polardot::sim::fst_file_problem(cut, true, 1000).empty());
    }
}
