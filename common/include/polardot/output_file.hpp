// SPDX-License-Identifier: Apache-2.0
// The one output layer of every polardot tool (docs/formats.md, "Files a
// tool writes").
//
// Where a path leads decides how it is written:
//   - a regular file or a new name: a temporary in the same directory,
//     written, flushed, fsynced and renamed into place by commit();
//   - a symbolic link: followed (to any depth), and its final target
//     written as above, so the link stays a link;
//   - a character or block device, a FIFO or a socket: written in place,
//     never renamed over, never removed;
//   - "-", /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N: the open
//     descriptor itself.
// Every write, flush, sync, close and rename is checked; a failure throws
// WriteError "cannot write PATH: REASON", the temporary is removed, and
// nothing appears under the final name.  A kill by SIGINT, SIGTERM, SIGHUP
// or SIGPIPE removes the temporaries in flight and then ends the process by
// that signal (a standard output whose reader has gone: status 141).
// SIGXFSZ is ignored, so that a file-size limit shows as EFBIG and is
// reported like a full disk.
#pragma once

#include <cstddef>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>

namespace polardot {

// A failed write, naming the file and the system's reason.
class WriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// How a requested path is written.
enum class OutputKind {
    descriptor,  // "-" or /dev/stdout-style: an already open descriptor
    in_place,    // a device, FIFO or socket
    replace,     // a regular file or a new name: temporary, then rename
};

struct OutputTarget {
    OutputKind kind = OutputKind::replace;
    std::string path;   // as the user gave it (for messages)
    std::string final;  // the file to create or replace (symbolic links followed)
    int fd = -1;        // for descriptor
    bool is_socket = false;
};

// Where path leads; throws WriteError for a directory, a dangling chain of
// more than 40 links, or an unreadable link.
OutputTarget resolve_output(const std::string& path);

// Throws WriteError when path cannot be written (a directory, or a link
// loop), so that a tool fails before its work and not after it.
void check_writable_target(const std::string& path);

class OutputFile {
public:
    // Opens the temporary (or the device, FIFO, socket or descriptor) now;
    // throws WriteError when that fails.
    explicit OutputFile(const std::string& path);
    ~OutputFile();  // without commit(): the temporary is removed

    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    // Buffered text or bytes; a failed write throws WriteError at once.
    std::ostream& stream();
    void write(const char* data, std::size_t size);
    // The same without exceptions, for writers that must not unwind
    // (Verilator's VCD writer): false once any write failed.
    bool write_noexcept(const char* data, std::size_t size) noexcept;
    bool failed() const { return !error_.empty(); }
    const std::string& error() const { return error_; }  // "cannot write PATH: REASON"

    // Flush, fsync, close and rename into place; throws WriteError.
    void commit();

    const std::string& path() const { return target_.path; }
    OutputKind kind() const { return target_.kind; }

private:
    class Buffer;
    void fail(int err);
    void raw_write(const char* data, std::size_t size);  // throws
    void flush_buffer();                                 // throws

    OutputTarget target_;
    std::string temp_;  // replace: the temporary's name
    int fd_ = -1;
    bool owns_fd_ = false;
    std::string pending_;  // buffered bytes
    std::string error_;
    bool committed_ = false;
    std::unique_ptr<Buffer> buffer_;
    std::unique_ptr<std::ostream> stream_;
};

// For a library that opens its file by name (the FST writer): it writes to
// writer_path(), a temporary beside the target (or, for a device, FIFO or
// descriptor target, in $TMPDIR); commit() checks, fsyncs and renames it
// into place, or copies it into the in-place target.
class OutputByName {
public:
    explicit OutputByName(const std::string& path);  // throws WriteError
    ~OutputByName();                                 // without commit(): removed

    OutputByName(const OutputByName&) = delete;
    OutputByName& operator=(const OutputByName&) = delete;

    const std::string& writer_path() const { return temp_; }
    const std::string& path() const { return target_.path; }
    // Throws WriteError when the file system is full or the file has reached
    // the process's file-size limit: the writer's own writes are failing
    // although it does not say so.
    void check_room() const;
    // After the writer closed the file: throws WriteError if it is short
    // (check_room) or fails `complete` (a reason, empty when the file is
    // whole), else moves it into place.
    void commit(const std::string& incomplete_reason = {});

private:
    OutputTarget target_;
    std::string temp_;
    bool committed_ = false;
};

// The temporary name for path (a hidden file beside it, per process).
std::string temporary_name_for(const std::string& path);
// Temporary files to remove if a signal ends the process.
void track_temporary(const std::string& temp);
void untrack_temporary(const std::string& temp);

// Checks, at exit, that everything written to standard output with printf
// or std::cout reached it: otherwise prints "PROGRAM: cannot write standard
// output: REASON" and ends with status 2.  parse_command_line()
// (tool_cli.hpp) calls it for every tool; registered once, the name kept.
void check_standard_output_at_exit(const std::string& program);

}  // namespace polardot
