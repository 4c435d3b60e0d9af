#include "polardot/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace polardot {

namespace {

// Temporary files in flight, removed if SIGINT or SIGTERM ends the process
// (the requested names are never touched before the rename).  Fixed slots:
// the handler may only call async-signal-safe functions.
constexpr int kSlots = 8;
char g_temp_names[kSlots][4096];
volatile std::sig_atomic_t g_temp_used[kSlots];

extern "C" void remove_temps_and_exit(int sig) {
    for (int i = 0; i < kSlots; ++i) {
        if (g_temp_used[i]) ::unlink(g_temp_names[i]);
    }
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

}  // namespace

void track_temporary(const std::string& temp) {
    static bool installed = false;
    if (!installed) {
        std::signal(SIGINT, remove_temps_and_exit);
        std::signal(SIGTERM, remove_temps_and_exit);
        installed = true;
    }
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

std::string temporary_name_for(const std::string& path) {
    const auto slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? std::string{} : path.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    return dir + "." + base + ".tmp" + std::to_string(::getpid());
}

void rename_into_place(const std::string& temp, const std::string& path) {
    untrack_temporary(temp);
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(temp.c_str());
        throw std::runtime_error("cannot write " + path + ": " + why);
    }
}

void check_writable_target(const std::string& path) {
    struct stat st;
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
        throw std::runtime_error("cannot write " + path + ": it is a directory");
    }
}

OutputFile::OutputFile(const std::string& path) : path_(path) {
    if (is_stdout()) return;
    check_writable_target(path);
    temp_path_ = temporary_name_for(path);
    track_temporary(temp_path_);
    file_.open(temp_path_, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!file_) {
        throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    }
}

OutputFile::~OutputFile() {
    if (!is_stdout() && !committed_) {
        file_.close();
        std::remove(temp_path_.c_str());
        untrack_temporary(temp_path_);
    }
}

std::ostream& OutputFile::stream() {
    return is_stdout() ? std::cout : file_;
}

void OutputFile::commit() {
    if (is_stdout()) {
        std::cout.flush();
        if (!std::cout) throw std::runtime_error("cannot write to standard output");
        committed_ = true;
        return;
    }
    file_.flush();
    file_.close();
    if (!file_) throw std::runtime_error("cannot write " + path_);
    rename_into_place(temp_path_, path_);
    committed_ = true;
}

}  // namespace polardot
