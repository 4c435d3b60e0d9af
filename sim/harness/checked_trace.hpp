// SPDX-License-Identifier: Apache-2.0
// Waveform writers that report their write errors (docs/reliability.md).
//
// Verilator's VCD and FST writers do not: on a full disk its VCD writer
// raises a fatal error under its own lock and hangs (Verilator 5.006), and
// its FST writer (GTKWave's fstapi) drops the failed writes and closes a
// truncated file as if it were whole.  So:
//   - CheckedVcdC hands Verilator a VerilatedVcdFile that writes through an
//     OutputFile: every write is checked, a failure is kept (Verilator is
//     told the write went through, so that it never reaches its fatal path)
//     and check() throws it;
//   - CheckedFstC lets the FST writer write a temporary of an OutputByName;
//     check() throws when the file system is full or the file has reached
//     the process's file-size limit, and commit() reads the closed file
//     back with fstapi's reader and refuses it unless it opens, has its
//     signals and ends at the last time dumped.
// Both write the final name only in commit(), through the one output layer
// (a temporary renamed into place, or in place for a device or FIFO).
#pragma once

#ifndef POLARDOT_TRACE
#define POLARDOT_TRACE 1
#endif

#if POLARDOT_TRACE
#include <verilated_fst_c.h>
#include <verilated_vcd_c.h>

#include "gtkwave/fstapi.h"
#endif

#include <cstdint>
#include <memory>
#include <string>

#include "polardot/output_file.hpp"

namespace polardot::sim {

#if POLARDOT_TRACE

// The VerilatedVcdFile behind CheckedVcdC.
class CheckedVcdFile final : public VerilatedVcdFile {
public:
    bool open(const std::string& name) override {
        try {
            out_ = std::make_unique<OutputFile>(name);
            return true;
        } catch (const std::exception& e) {
            open_error_ = e.what();
            return false;
        }
    }
    void close() override {}  // the file stays open until commit() or destruction
    ssize_t write(const char* bufp, ssize_t len) override {
        if (out_) out_->write_noexcept(bufp, static_cast<std::size_t>(len));
        return len;
    }
    std::string error() const {
        if (!open_error_.empty()) return open_error_;
        return out_ ? out_->error() : std::string{};
    }
    void commit() {
        if (out_) out_->commit();
    }

private:
    std::unique_ptr<OutputFile> out_;
    std::string open_error_;
};

namespace detail {
struct VcdFileHolder {
    CheckedVcdFile file;
};
}  // namespace detail

// The holder is the first base, so the file outlives VerilatedVcdC, whose
// destructor flushes into it.
class CheckedVcdC : private detail::VcdFileHolder, public VerilatedVcdC {
public:
    CheckedVcdC() : VerilatedVcdC(&file) {}

    // Opens path (through the output layer); throws WriteError.
    void open_checked(const std::string& path) {
        open(path.c_str());
        if (!isOpen()) {
            const std::string why = file.error();
            throw WriteError(why.empty() ? "cannot write " + path : why);
        }
    }
    // Throws the first failed write, if any.
    void check() const {
        if (const std::string why = file.error(); !why.empty()) throw WriteError(why);
    }
    // Flush, close and move into place; throws WriteError.
    void commit() {
        close();
        check();
        file.commit();
    }
};

// Empty when the closed FST file at path reads back whole with fstapi's
// reader (it opens, has signals and, if anything was dumped, value changes
// ending at last_time), else what is wrong.
inline std::string fst_file_problem(const std::string& path, bool dumped, std::uint64_t last_time) {
    void* reader = fstReaderOpen(path.c_str());
    if (!reader) return "the FST file is incomplete (a write failed)";
    std::string problem;
    if (fstReaderGetVarCount(reader) == 0) {
        problem = "the FST file has no signals (a write failed)";
    } else if (dumped && (fstReaderGetValueChangeSectionCount(reader) == 0 ||
                          fstReaderGetEndTime(reader) != last_time)) {
        problem = "the FST file ends before the last time dumped (a write failed)";
    }
    fstReaderClose(reader);
    return problem;
}

class CheckedFstC : public VerilatedFstC {
public:
    void open_checked(const std::string& path) {
        out_ = std::make_unique<OutputByName>(path);
        open(out_->writer_path().c_str());
        if (!isOpen()) throw WriteError("cannot write " + path + ": the FST writer cannot open it");
    }
    void dump(std::uint64_t time) {
        VerilatedFstC::dump(time);
        last_time_ = time;
        dumped_ = true;
    }
    void check() const {
        if (out_) out_->check_room();
    }
    void commit() {
        close();
        if (out_) out_->commit(fst_file_problem(out_->writer_path(), dumped_, last_time_));
    }

private:
    std::unique_ptr<OutputByName> out_;
    std::uint64_t last_time_ = 0;
    bool dumped_ = false;
};

#endif  // POLARDOT_TRACE

}  // namespace polardot::sim
