// SPDX-License-Identifier: Apache-2.0
#include "polardot/output_file.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <streambuf>

namespace polardot {

namespace {

// ---------------------------------------------------------------- signals
// Temporary files in flight, removed if a signal ends the process (the
// requested names are never touched before the rename).  Fixed slots: the
// handler may only call async-signal-safe functions.
constexpr int kSlots = 16;
char g_temp_names[kSlots][4096];
volatile std::sig_atomic_t g_temp_used[kSlots];

extern "C" void remove_temps_and_die(int sig) {
    for (int i = 0; i < kSlots; ++i) {
        if (g_temp_used[i]) ::unlink(g_temp_names[i]);
    }
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

void install_signal_handlers() {
    static std::atomic<bool> installed{false};
    if (installed.exchange(true)) return;
    for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
        struct sigaction old {};
        ::sigaction(sig, nullptr, &old);
        if (old.sa_handler == SIG_IGN) continue;  // nohup and friends: keep ignoring
        std::signal(sig, remove_temps_and_die);
    }
    std::signal(SIGXFSZ, SIG_IGN);  // a file-size limit then shows as EFBIG
}

std::string reason(int err) {
    return std::strerror(err);
}

WriteError write_error(const std::string& path, const std::string& why) {
    return WriteError("cannot write " + path + ": " + why);
}

std::string directory_of(const std::string& path) {
    const auto slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

// "/dev/stdout"-style names: the descriptor they stand for, or -1.
int descriptor_alias(const std::string& path) {
    if (path == "-" || path == "/dev/stdout") return STDOUT_FILENO;
    if (path == "/dev/stderr") return STDERR_FILENO;
    for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
        const std::size_t n = std::strlen(prefix);
        if (path.compare(0, n, prefix) == 0 && path.size() > n &&
            path.find_first_not_of("0123456789", n) == std::string::npos) {
            return std::atoi(path.c_str() + n);
        }
    }
    return -1;
}

// Follows a chain of symbolic links to the name at its end (which may not
// exist yet).
std::string follow_links(const std::string& path) {
    std::string at = path;
    for (int depth = 0; depth < 40; ++depth) {
        struct stat st {};
        if (::lstat(at.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return at;
        std::string link(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 4096) + 1, '\0');
        const ssize_t n = ::readlink(at.c_str(), link.data(), link.size());
        if (n < 0)
            throw write_error(path, "cannot read the symbolic link " + at + ": " + reason(errno));
        link.resize(static_cast<std::size_t>(n));
        at = link.front() == '/' ? link : directory_of(at) + "/" + link;
    }
    throw write_error(path, "too many levels of symbolic links");
}

// 0, or the errno of the write that failed.
int write_all(int fd, const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        if (n == 0) return EIO;
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return 0;
}

int open_socket(const std::string& path) {
    sockaddr_un addr{};
    if (path.size() >= sizeof addr.sun_path) {
        errno = ENAMETOOLONG;
        return -1;
    }
    addr.sun_family = AF_UNIX;
    std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
    const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return -1;
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
        const int err = errno;
        ::close(fd);
        errno = err;
        return -1;
    }
    return fd;
}

// Opens the in-place target (device, FIFO, socket) for writing.
int open_in_place(const OutputTarget& t) {
    const int fd = t.is_socket ? open_socket(t.final)
                               : ::open(t.final.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) throw write_error(t.path, reason(errno));
    return fd;
}

// Creates the temporary for a replace target, with the mode the file has
// (or would get).
int open_temporary(const OutputTarget& t, std::string& temp) {
    temp = temporary_name_for(t.final);
    track_temporary(temp);
    ::unlink(temp.c_str());  // a stale one from a killed run of this pid
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
        const int err = errno;
        untrack_temporary(temp);
        throw write_error(t.path, reason(err));
    }
    struct stat st {};
    if (::stat(t.final.c_str(), &st) == 0) ::fchmod(fd, st.st_mode & 07777);
    return fd;
}

void sync_directory(const std::string& file) {
    const int dfd = ::open(directory_of(file).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd < 0) return;
    ::fsync(dfd);  // best effort: the rename is done either way
    ::close(dfd);
}

void rename_into_place(const std::string& temp, const OutputTarget& t) {
    untrack_temporary(temp);
    if (std::rename(temp.c_str(), t.final.c_str()) != 0) {
        const int err = errno;
        ::unlink(temp.c_str());
        throw write_error(t.path, reason(err));
    }
    sync_directory(t.final);
}

}  // namespace

// ---------------------------------------------------------------- targets
OutputTarget resolve_output(const std::string& path) {
    install_signal_handlers();
    OutputTarget t;
    t.path = path == "-" ? "standard output" : path;
    if (path.empty()) throw write_error("''", "empty file name");
    if (const int fd = descriptor_alias(path); fd >= 0) {
        t.kind = OutputKind::descriptor;
        t.fd = fd;
        return t;
    }
    t.final = follow_links(path);
    struct stat st {};
    if (::stat(t.final.c_str(), &st) != 0) {
        if (errno != ENOENT) throw write_error(path, reason(errno));
        t.kind = OutputKind::replace;  // a new file
        return t;
    }
    if (S_ISDIR(st.st_mode)) throw write_error(path, "it is a directory");
    t.kind = S_ISREG(st.st_mode) ? OutputKind::replace : OutputKind::in_place;
    t.is_socket = S_ISSOCK(st.st_mode);
    return t;
}

void check_writable_target(const std::string& path) {
    const OutputTarget t = resolve_output(path);
    if (t.kind != OutputKind::replace) return;
    const std::string dir = directory_of(t.final);
    if (::access(dir.c_str(), W_OK) != 0) {
        throw write_error(path, reason(errno));
    }
}

std::string temporary_name_for(const std::string& path) {
    const auto slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? std::string{} : path.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    return dir + "." + base + ".tmp" + std::to_string(::getpid());
}

void track_temporary(const std::string& temp) {
    install_signal_handlers();
    if (temp.size() >= sizeof g_temp_names[0]) return;
    for (int i = 0; i < kSlots; ++i) {
        if (!g_temp_used[i]) {
            std::memcpy(g_temp_names[i], temp.c_str(), temp.size() + 1);
            g_temp_used[i] = 1;
            return;
        }
    }
}

void untrack_temporary(const std::string& temp) {
    for (int i = 0; i < kSlots; ++i) {
        if (g_temp_used[i] && temp == g_temp_names[i]) g_temp_used[i] = 0;
    }
}

// ---------------------------------------------------------------- OutputFile
// The std::streambuf behind stream(): OutputFile's own buffer, so that a
// failed write throws WriteError through the ostream (badbit is in its
// exception mask, and the streambuf's exception is rethrown as it is).
class OutputFile::Buffer : public std::streambuf {
public:
    explicit Buffer(OutputFile& file) : file_(file) {}

protected:
    int_type overflow(int_type c) override {
        if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
        const char ch = traits_type::to_char_type(c);
        file_.write(&ch, 1);
        return c;
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override {
        file_.write(s, static_cast<std::size_t>(n));
        return n;
    }

private:
    OutputFile& file_;
};

constexpr std::size_t kBufferBytes = 1 << 16;

OutputFile::OutputFile(const std::string& path) : target_(resolve_output(path)) {
    switch (target_.kind) {
        case OutputKind::descriptor:
            fd_ = target_.fd;
            break;
        case OutputKind::in_place:
            fd_ = open_in_place(target_);
            owns_fd_ = true;
            break;
        case OutputKind::replace:
            fd_ = open_temporary(target_, temp_);
            owns_fd_ = true;
            break;
    }
    pending_.reserve(kBufferBytes);
    buffer_ = std::make_unique<Buffer>(*this);
    stream_ = std::make_unique<std::ostream>(buffer_.get());
    stream_->exceptions(std::ios::badbit);
}

OutputFile::~OutputFile() {
    if (committed_) return;
    if (owns_fd_ && fd_ >= 0) ::close(fd_);
    if (!temp_.empty()) {
        ::unlink(temp_.c_str());
        untrack_temporary(temp_);
    }
}

std::ostream& OutputFile::stream() {
    return *stream_;
}

void OutputFile::fail(int err) {
    if (error_.empty()) error_ = write_error(target_.path, reason(err)).what();
}

void OutputFile::raw_write(const char* data, std::size_t size) {
    if (failed()) throw WriteError(error_);
    if (const int err = write_all(fd_, data, size); err != 0) {
        fail(err);
        throw WriteError(error_);
    }
}

void OutputFile::flush_buffer() {
    if (pending_.empty()) return;
    const std::string chunk = std::move(pending_);
    pending_.clear();
    pending_.reserve(kBufferBytes);
    raw_write(chunk.data(), chunk.size());
}

void OutputFile::write(const char* data, std::size_t size) {
    if (failed()) throw WriteError(error_);
    if (pending_.size() + size <= kBufferBytes) {
        pending_.append(data, size);
        return;
    }
    flush_buffer();
    if (size >= kBufferBytes) {
        raw_write(data, size);
    } else {
        pending_.append(data, size);
    }
}

bool OutputFile::write_noexcept(const char* data, std::size_t size) noexcept {
    try {
        write(data, size);
        return true;
    } catch (...) {
        return false;
    }
}

void OutputFile::commit() {
    if (committed_) return;
    stream_->flush();
    flush_buffer();
    if (target_.kind == OutputKind::replace && ::fsync(fd_) != 0) {
        fail(errno);
        throw WriteError(error_);
    }
    if (owns_fd_) {
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0 && errno != EINTR) {
            fail(errno);
            throw WriteError(error_);
        }
    }
    if (target_.kind == OutputKind::replace) rename_into_place(temp_, target_);
    committed_ = true;
}

// ---------------------------------------------------------------- OutputByName
OutputByName::OutputByName(const std::string& path) : target_(resolve_output(path)) {
    if (target_.kind == OutputKind::replace) {
        ::close(open_temporary(target_, temp_));
        return;
    }
    // The writer needs a seekable file of its own; the bytes go to the
    // device, FIFO or descriptor at commit().
    const char* tmpdir = std::getenv("TMPDIR");
    temp_ = std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/polardot-" +
            std::to_string(::getpid()) + "-XXXXXX";
    const int fd = ::mkstemp(temp_.data());
    if (fd < 0) throw write_error(path, "cannot create a temporary in $TMPDIR: " + reason(errno));
    ::close(fd);
    track_temporary(temp_);
}

OutputByName::~OutputByName() {
    if (committed_) return;
    ::unlink(temp_.c_str());
    untrack_temporary(temp_);
}

void OutputByName::check_room() const {
    struct stat st {};
    if (::stat(temp_.c_str(), &st) != 0) throw write_error(target_.path, reason(errno));
    rlimit limit{};
    if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
        static_cast<rlim_t>(st.st_size) >= limit.rlim_cur) {
        throw write_error(target_.path, reason(EFBIG));
    }
    struct statvfs fs {};
    if (::statvfs(temp_.c_str(), &fs) == 0) {
        const auto free_blocks = ::geteuid() == 0 ? fs.f_bfree : fs.f_bavail;
        if (free_blocks == 0) throw write_error(target_.path, reason(ENOSPC));
    }
}

void OutputByName::commit(const std::string& incomplete_reason) {
    check_room();
    if (!incomplete_reason.empty()) throw write_error(target_.path, incomplete_reason);
    const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw write_error(target_.path, reason(errno));
    if (target_.kind == OutputKind::replace) {
        const int err = ::fsync(fd) == 0 ? 0 : errno;
        ::close(fd);
        if (err != 0) throw write_error(target_.path, reason(err));
        rename_into_place(temp_, target_);
        committed_ = true;
        return;
    }
    OutputFile out(target_.path);  // the device, FIFO, socket or descriptor
    std::string chunk(kBufferBytes, '\0');
    for (;;) {
        const ssize_t n = ::read(fd, chunk.data(), chunk.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int err = errno;
            ::close(fd);
            throw write_error(target_.path, "cannot read back " + temp_ + ": " + reason(err));
        }
        if (n == 0) break;
        try {
            out.write(chunk.data(), static_cast<std::size_t>(n));
        } catch (...) {
            ::close(fd);
            throw;
        }
    }
    ::close(fd);
    out.commit();
}

// ---------------------------------------------------------------- standard output
namespace {
std::string g_program = "polardot";  // the name the exit-time check prints
extern "C" void check_standard_output() {
    std::cout.flush();
    const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout;
    if (failed) {
        const int err = errno != 0 ? errno : EIO;
        std::fprintf(stderr, "%s: cannot write standard output: %s\n", g_program.c_str(),
                     std::strerror(err));
        std::_Exit(2);
    }
}
}  // namespace

void check_standard_output_at_exit(const std::string& program) {
    install_signal_handlers();
    g_program = program;
    static const bool registered = std::atexit(check_standard_output) == 0;
    (void)registered;
}

}  // namespace polardot
