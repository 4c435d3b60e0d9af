// SPDX-License-Identifier: Apache-2.0
#include "polardot/prom_locate.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "polardot/cos_table.hpp"
#include "polardot/prom_hex.hpp"

namespace polardot {

namespace {

const char* const kRemedy =
    "; run 'make prom' to regenerate rtl/prom/*.hex and rebuild (the build copies them to "
    "build/prom/)";

std::mutex g_mutex;
std::string g_prom_dir;                      // --prom-dir of this process
std::map<std::string, std::string> g_found;  // widths tag -> checked path

bool is_file(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string join(const std::string& dir, const std::string& name) {
    if (!dir.empty() && dir.back() == '/') return dir + name;
    return dir + "/" + name;
}

std::string widths_text(const Widths& w) {
    return "ANGLE_W=" + std::to_string(w.angle_w) + " COS_W=" + std::to_string(w.cos_w);
}

}  // namespace

const char* const kPromLookupHelp =
    "directory holding PROM1's table polardot_cos_a<ANGLE_W>_c<COS_W>.hex (it must be there). "
    "Without it: $POLARDOT_PROM_DIR, then prom/ beside this executable, then "
    "../share/polardot/prom/ from it; the first that has the file wins. The table is checked "
    "against the golden model's before anything runs: missing or different, exit 2.";

std::string executable_dir() {
    std::string buf(4096, '\0');
    const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
    if (n <= 0) return {};
    buf.resize(static_cast<std::size_t>(n));
    const auto slash = buf.rfind('/');
    if (slash == std::string::npos) return {};
    return slash == 0 ? "/" : buf.substr(0, slash);
}

std::string locate_prom(const Widths& widths, const std::string& prom_dir_option) {
    const std::string name = prom_hex_name(widths);
    if (!prom_dir_option.empty()) {
        std::string path = join(prom_dir_option, name);
        if (is_file(path)) return path;
        throw PromError("--prom-dir " + prom_dir_option + " has no PROM table " + name + " (for " +
                        widths_text(widths) + ")" + kRemedy);
    }
    std::vector<std::string> looked;
    const char* env = std::getenv("POLARDOT_PROM_DIR");
    if (env != nullptr && *env != '\0') {
        std::string path = join(env, name);
        if (is_file(path)) return path;
        looked.push_back(path + " ($POLARDOT_PROM_DIR)");
    }
    const std::string exe = executable_dir();
    if (!exe.empty()) {
        for (const std::string& dir : {join(exe, "prom"), join(exe, "../share/polardot/prom")}) {
            std::string path = join(dir, name);
            if (is_file(path)) return path;
            looked.push_back(path);
        }
    }
    std::string where;
    for (const auto& l : looked) where += (where.empty() ? "" : ", ") + l;
    throw PromError("cannot find the PROM table " + name + " (for " + widths_text(widths) +
                    "); looked in " + (where.empty() ? "no directory" : where) +
                    (env == nullptr || *env == '\0' ? " ($POLARDOT_PROM_DIR not set)" : "") +
                    "; give --prom-dir DIR or set POLARDOT_PROM_DIR" + kRemedy);
}

void check_prom_file(const std::string& path, const Widths& widths) {
    widths.validate();
    const std::string what = "PROM table " + path + ": ";
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw PromError(what + "cannot open for reading (" + std::strerror(errno) + ")" + kRemedy);
    }
    in.peek();
    if (in.bad()) throw PromError(what + "cannot read (is it a directory?)" + kRemedy);
    const int digits = (widths.cos_w + 3) / 4;
    const std::uint32_t expected_words = widths.quarter();
    std::uint32_t words = 0;
    std::string line;
    std::uint64_t number = 0;
    while (std::getline(in, line)) {
        ++number;
        const auto comment = line.find("//");
        if (comment != std::string::npos) line.erase(comment);
        std::istringstream fields(line);
        std::string word;
        while (fields >> word) {
            const std::string at = what + "line " + std::to_string(number) + ": ";
            if (word.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) {
                throw PromError(at + "'" + word.substr(0, 20) + "' is not a hex word" + kRemedy);
            }
            if (static_cast<int>(word.size()) != digits) {
                throw PromError(at + "word '" + word.substr(0, 20) + "' has " +
                                std::to_string(word.size()) + " hex digits, expected " +
                                std::to_string(digits) +
                                " for COS_W=" + std::to_string(widths.cos_w) +
                                " (a table for other widths?)" + kRemedy);
            }
            if (words == expected_words) {
                throw PromError(what + "more than the " + std::to_string(expected_words) +
                                " words of a table for " + widths_text(widths) +
                                " (a table for other widths?)" + kRemedy);
            }
            const auto value = static_cast<std::uint32_t>(std::stoul(word, nullptr, 16));
            const std::uint32_t want = table_word(widths, words);
            if (value != want) {
                char buf[16];
                std::snprintf(buf, sizeof buf, "%0*x", digits, want);
                throw PromError(at + "word " + std::to_string(words) + " is '" + word +
                                "', the golden model's table has '" + buf + "'" + kRemedy);
            }
            ++words;
        }
    }
    if (in.bad()) throw PromError(what + "read error" + kRemedy);
    if (words != expected_words) {
        throw PromError(what + "has " + std::to_string(words) + " words, a table for " +
                        widths_text(widths) + " has " + std::to_string(expected_words) +
                        " (truncated?)" + kRemedy);
    }
}

void set_prom_dir(const std::string& dir) {
    const std::lock_guard<std::mutex> lock(g_mutex);
    if (dir != g_prom_dir) g_found.clear();
    g_prom_dir = dir;
}

std::string prom_table(const Widths& widths) {
    const std::lock_guard<std::mutex> lock(g_mutex);
    const std::string tag = widths.tag();
    const auto it = g_found.find(tag);
    if (it != g_found.end()) return it->second;
    std::string path = locate_prom(widths, g_prom_dir);
    check_prom_file(path, widths);
    // The model opens the file itself, maybe after a chdir: give it an
    // absolute path (rtl/polardot_rom.v holds up to 1024 characters).
    if (char* real = ::realpath(path.c_str(), nullptr)) {
        path = real;
        std::free(real);
    }
    if (path.size() > 1000) {
        throw PromError("PROM table " + path.substr(0, 60) +
                        "...: the path is longer than the 1000 characters the RTL's plusarg holds");
    }
    g_found[tag] = path;
    return path;
}

std::string prom_plusarg(const std::string& path) {
    return "+polardot_prom=" + path;
}

}  // namespace polardot
