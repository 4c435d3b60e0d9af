// SPDX-License-Identifier: Apache-2.0
// Helpers shared by the tests.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace polardot::tb {

// The seed of a seeded test: POLARDOT_SEED from the environment when set
// (to replay or vary a run), else the test's fixed default.  Every failure
// message prints it.
inline std::uint64_t test_seed(std::uint64_t fallback) {
    if (const char* s = std::getenv("POLARDOT_SEED")) return std::strtoull(s, nullptr, 0);
    return fallback;
}

// The whole file, bytes as they are ("" when it cannot be read).
inline std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs a shell command; its exit status, or -1 when it did not exit.
inline int run_shell(const std::string& cmd) {
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// The rows of a catalogue that the page at doc_path does not show as whole
// lines (empty: all there); POLARDOT_PRINT_TABLE=1 prints every row, to
// paste into the page.
inline std::vector<std::string> rows_missing_from(const std::string& doc_path,
                                                  const std::vector<std::string>& rows) {
    const std::string doc = read_file(doc_path);
    const bool print = std::getenv("POLARDOT_PRINT_TABLE") != nullptr;
    std::vector<std::string> missing;
    for (const std::string& r : rows) {
        if (print) std::printf("%s\n", r.c_str());
        if (doc.find(r + "\n") == std::string::npos) missing.push_back(r);
    }
    return missing;
}

// A fresh directory under /tmp, removed with everything in it.
struct TempDir {
    std::string path;
    TempDir() {
        char tmpl[] = "/tmp/polardot-test-XXXXXX";
        const char* made = ::mkdtemp(tmpl);
        path = made ? made : "";
    }
    ~TempDir() {
        if (!path.empty()) run_shell("rm -rf '" + path + "'");
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string operator/(const std::string& name) const { return path + "/" + name; }
    // Writes a file in the directory; returns its path.
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(*this / name, std::ios::binary) << text;
        return *this / name;
    }
};

// What a program printed, and how it ended.
struct ToolRun {
    int status = -1;  // exit status; -1 when it did not exit
    std::string out;  // standard output (and standard error, when merged)
    std::string err;  // standard error, unless merged
};

// Runs `command` (a shell command line) with `stdin_text` on its standard
// input; the captures go through files in `scratch` and are removed.
inline ToolRun run_tool(const std::string& command, const TempDir& scratch,
                        const std::string& stdin_text = "", bool merge_stderr = false) {
    const std::string in = scratch.write(".stdin", stdin_text);
    const std::string out = scratch / ".stdout";
    const std::string err = scratch / ".stderr";
    const std::string redirect = merge_stderr ? " 2>&1" : " 2>'" + err + "'";
    ToolRun r;
    r.status = run_shell(command + " <'" + in + "' >'" + out + "'" + redirect);
    r.out = read_file(out);
    r.err = merge_stderr ? "" : read_file(err);
    std::remove(in.c_str());
    std::remove(out.c_str());
    std::remove(err.c_str());
    return r;
}

// The names under a directory, "./name" one a line, sorted (hidden
// temporaries included): compared before and after a run to show that it
// left nothing behind.
inline std::string listing(const std::string& dir) {
    std::string s;
    if (FILE* p = ::popen(("cd '" + dir + "' && find . -mindepth 1 | sort").c_str(), "r")) {
        char buf[512];
        while (std::fgets(buf, sizeof buf, p)) s += buf;
        ::pclose(p);
    }
    return s;
}

}  // namespace polardot::tb
