// SPDX-License-Identifier: Apache-2.0
#include "verify/exhaustive.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "polardot/fingerprint.hpp"
#include "polardot/output_file.hpp"
#include "vectors/vector_io.hpp"  // format_vector

namespace polardot::sim {

namespace {

std::string widths_text(const Widths& w) {
    return std::to_string(w.angle_w) + ":" + std::to_string(w.cos_w);
}

bool parse_vector(const std::string& text, AngleVector& v) {
    unsigned a = 0, b = 0, c = 0, d = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%u,%u,%u,%u%c", &a, &b, &c, &d, &tail) != 4) return false;
    v = {a, b, c, d};
    return true;
}

// "key=value" fields of a line, in order.
std::map<std::string, std::string> fields(const std::string& line) {
    std::map<std::string, std::string> f;
    std::istringstream in(line);
    std::string word;
    while (in >> word) {
        const auto eq = word.find('=');
        if (eq != std::string::npos) f[word.substr(0, eq)] = word.substr(eq + 1);
    }
    return f;
}

std::string hex64(std::uint64_t v) {
    char b[17];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
    return b;
}

std::string real(double v, int digits = 17) {
    char b[40];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

// The first mismatch is written with '_' for spaces, so a record stays
// one word per field.
std::string squash(std::string s) {
    std::replace(s.begin(), s.end(), ' ', '_');
    return s;
}
std::string unsquash(std::string s) {
    std::replace(s.begin(), s.end(), '_', ' ');
    return s;
}

void write_all(int fd, const std::string& text, const std::string& path) {
    const char* p = text.data();
    std::size_t left = text.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) {
        throw std::runtime_error("cannot sync " + path + ": " + std::strerror(errno));
    }
}

}  // namespace

ShardSpec parse_shard(const std::string& text) {
    unsigned k = 0, n = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%u/%u%c", &k, &n, &tail) != 2 ||
        text.find_first_not_of("0123456789/") != std::string::npos) {
        throw std::invalid_argument("--shard wants K/N, e.g. 3/8, got '" + text + "'");
    }
    if (n == 0 || k == 0 || k > n) {
        throw std::invalid_argument("--shard " + text + ": K must be between 1 and N");
    }
    return {k, n};
}

UnitRange shard_units(const ShardSpec& shard, std::uint32_t units) {
    if (shard.count > units) {
        throw std::invalid_argument("more shards (" + std::to_string(shard.count) +
                                    ") than units (" + std::to_string(units) + ")");
    }
    const auto at = [&](std::uint64_t k) {
        return static_cast<std::uint32_t>(k * units / shard.count);
    };
    return {at(shard.index - 1U), at(shard.index)};
}

std::string format_record(const UnitRecord& r) {
    return "unit=" + std::to_string(r.unit) + " vectors=" + std::to_string(r.vectors) +
           " mismatches=" + std::to_string(r.mismatches) + " worst_lsb=" + real(r.worst_lsb) +
           " worst=" + format_vector(r.worst_vector) + " fingerprint=" + hex64(r.fingerprint) +
           " seconds=" + real(r.seconds, 6) + " first=" + squash(r.first_mismatch) + " end";
}

bool parse_record(const std::string& line, UnitRecord& r) {
    if (line.rfind("unit=", 0) != 0) return false;
    const auto f = fields(line);
    for (const char* key : {"unit", "vectors", "mismatches", "worst_lsb", "worst", "fingerprint",
                            "seconds", "first"}) {
        if (f.find(key) == f.end()) return false;
    }
    if (line.size() < 4 || line.compare(line.size() - 4, 4, " end") != 0) return false;
    try {
        UnitRecord p;
        p.unit = static_cast<std::uint32_t>(std::stoul(f.at("unit")));
        p.vectors = std::stoull(f.at("vectors"));
        p.mismatches = std::stoull(f.at("mismatches"));
        p.worst_lsb = std::stod(f.at("worst_lsb"));
        if (!parse_vector(f.at("worst"), p.worst_vector)) return false;
        p.fingerprint = std::stoull(f.at("fingerprint"), nullptr, 16);
        p.seconds = std::stod(f.at("seconds"));
        p.first_mismatch = unsquash(f.at("first"));
        r = p;
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

std::string format_sum3(const Space& sp, const Sum3Record& r) {
    return "sum3 design=" + sp.design + " rtl=" + sp.rtl + " widths=" + widths_text(sp.widths) + " pairs=" + std::to_string(r.pairs) +
           " sum3_mismatches=" + std::to_string(r.sum3_mismatches) +
           " result_mismatches=" + std::to_string(r.result_mismatches) +
           " seconds=" + real(r.seconds, 6) + " first=" + squash(r.first_mismatch) + " end";
}

std::optional<Sum3Record> read_sum3(const std::string& dir, const Space& sp) {
    std::ifstream in(dir + "/sum3.log");
    std::string line;
    if (!in || !std::getline(in, line)) return std::nullopt;
    const auto f = fields(line);
    if (line.rfind("sum3 ", 0) != 0 || f.count("widths") == 0 ||
        f.at("widths") != widths_text(sp.widths) || f.count("design") == 0 ||
        f.at("design") != sp.design || f.count("rtl") == 0 || f.at("rtl") != sp.rtl) {
        return std::nullopt;
    }
    try {
        Sum3Record r;
        r.pairs = std::stoull(f.at("pairs"));
        r.sum3_mismatches = std::stoull(f.at("sum3_mismatches"));
        r.result_mismatches = std::stoull(f.at("result_mismatches"));
        r.seconds = std::stod(f.at("seconds"));
        r.first_mismatch = unsquash(f.at("first"));
        return r;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

void write_sum3(const std::string& dir, const Space& sp, const Sum3Record& r) {
    OutputFile out(dir + "/sum3.log");
    out.stream() << format_sum3(sp, r) << '\n';
    out.commit();
}

std::string shard_log_path(const std::string& dir, const ShardSpec& shard) {
    return dir + "/shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) +
           ".log";
}

std::string shard_header(const Space& sp, const ShardSpec& shard) {
    return "polardot-verify 3 design=" + sp.design + " rtl=" + sp.rtl + " widths=" + widths_text(sp.widths) +
           " pressure=" + (sp.pressure_share ? "1/" + std::to_string(sp.pressure_share) : "0") +
           " shard=" + shard.text();
}

std::vector<UnitRecord> load_shard_log(const std::string& dir, const Space& sp,
                                       const ShardSpec& shard, bool repair) {
    const Widths& w = sp.widths;
    const std::string path = shard_log_path(dir, shard);
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    std::ostringstream whole;
    whole << in.rdbuf();
    const std::string text = whole.str();
    std::vector<std::string> lines;
    std::size_t at = 0;
    bool cut = false;
    while (at < text.size()) {
        const std::size_t nl = text.find('\n', at);
        if (nl == std::string::npos) {
            cut = true;  // the last line never got its newline
            break;
        }
        lines.push_back(text.substr(at, nl - at));
        at = nl + 1;
    }
    if (lines.empty()) {
        if (repair) std::filesystem::remove(path);  // not even a whole header
        return {};
    }
    if (lines[0] != shard_header(sp, shard)) {
        throw std::runtime_error(path + " is from another run: '" + lines[0] + "', this run is '" +
                                 shard_header(sp, shard) + "'");
    }
    const UnitRange range = shard_units(shard, unit_count(w));
    std::vector<UnitRecord> records;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        UnitRecord r;
        if (!parse_record(lines[i], r)) {
            throw std::runtime_error(path + " line " + std::to_string(i + 1) +
                                     " is not a unit record: '" + lines[i] + "'");
        }
        if (r.unit < range.first || r.unit >= range.last || r.vectors != vectors_per_unit(w)) {
            throw std::runtime_error(path + " line " + std::to_string(i + 1) + ": unit " +
                                     std::to_string(r.unit) + " does not belong to shard " +
                                     shard.text());
        }
        records.push_back(r);
    }
    if (cut && repair) {
        // Rewrite the log without the piece of line a kill left behind.
        OutputFile out(path);
        for (const auto& l : lines) out.stream() << l << '\n';
        out.commit();
    }
    return records;
}

ShardLog::ShardLog(const std::string& dir, const Space& sp, const ShardSpec& shard)
    : path_(shard_log_path(dir, shard)) {
    const bool fresh = !std::filesystem::exists(path_);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot open " + path_ + ": " + std::strerror(errno));
    if (fresh) write_all(fd_, shard_header(sp, shard) + "\n", path_);
}

ShardLog::~ShardLog() {
    if (fd_ >= 0) ::close(fd_);
}

void ShardLog::append(const UnitRecord& r) {
    write_all(fd_, format_record(r) + "\n", path_);
}

std::size_t shard_units_done(const std::string& dir, const Space& sp, const ShardSpec& shard) {
    std::set<std::uint32_t> units;
    for (const UnitRecord& r : load_shard_log(dir, sp, shard)) units.insert(r.unit);
    return units.size();
}

unsigned split_in(const std::string& dir) {
    namespace fs = std::filesystem;
    unsigned split = 0;
    if (fs::is_directory(dir)) {
        for (const auto& entry : fs::directory_iterator(dir)) {
            unsigned k = 0, n = 0;
            char tail = 0;
            const std::string name = entry.path().filename().string();
            if (std::sscanf(name.c_str(), "shard-%u-of-%u.lo%c", &k, &n, &tail) == 3 &&
                name == shard_log_path("", {k, n}).substr(1)) {  // exactly, no temporaries
                if (split != 0 && n != split) {
                    throw std::runtime_error(dir + " holds logs of two splits (" +
                                             std::to_string(split) + " and " + std::to_string(n) +
                                             " shards); keep one split per directory");
                }
                split = n;
            }
        }
    }
    return split;
}

MergedSummary merge_shards(const std::string& dir, const Space& sp) {
    MergedSummary s;
    s.design = sp.design;
    s.rtl = sp.rtl;
    s.widths = sp.widths;
    s.pressure_share = sp.pressure_share;
    s.units = unit_count(sp.widths);
    s.sum3 = read_sum3(dir, sp);
    const unsigned split = split_in(dir);
    s.shards = split;
    if (split == 0) return s;
    std::vector<const UnitRecord*> by_unit(s.units, nullptr);
    std::vector<UnitRecord> all;
    all.reserve(s.units);
    for (unsigned k = 1; k <= split; ++k) {
        const ShardSpec shard{k, split};
        const std::vector<UnitRecord> records = load_shard_log(dir, sp, shard);
        const UnitRange range = shard_units(shard, s.units);
        std::vector<char> seen(range.last - range.first, 0);
        for (const UnitRecord& r : records) {
            seen[r.unit - range.first] = 1;
            all.push_back(r);
        }
        if (std::all_of(seen.begin(), seen.end(), [](char c) { return c != 0; })) {
            ++s.shards_complete;
        } else {
            s.unfinished.push_back(k);
        }
    }
    for (const UnitRecord& r : all) {
        if (by_unit[r.unit] == nullptr) {
            by_unit[r.unit] = &r;
        } else if (by_unit[r.unit]->fingerprint != r.fingerprint ||
                   by_unit[r.unit]->mismatches != r.mismatches) {
            // A unit run twice (a restart after its record was written but
            // before the process knew) must give the same results.
            throw std::runtime_error("unit " + std::to_string(r.unit) +
                                     " was run twice with different results");
        }
    }
    Fingerprint fp;
    for (const UnitRecord* r : by_unit) {
        if (r == nullptr) continue;
        ++s.units_done;
        s.vectors += r->vectors;
        s.mismatches += r->mismatches;
        s.unit_seconds += r->seconds;
        if (r->worst_lsb > s.worst_lsb) {
            s.worst_lsb = r->worst_lsb;
            s.worst_vector = r->worst_vector;
        }
        if (r->mismatches && s.first_mismatches.size() < 10) {
            s.first_mismatches.push_back("unit " + std::to_string(r->unit) + ": " +
                                         r->first_mismatch);
        }
        fp.add(static_cast<std::int32_t>(r->fingerprint));
        fp.add(static_cast<std::int32_t>(r->fingerprint >> 32));
    }
    s.fingerprint = fp.value();
    return s;
}

std::string format_duration(double seconds) {
    if (!(seconds >= 0)) seconds = 0;
    const auto t = static_cast<unsigned long long>(std::llround(seconds));
    char b[32];
    std::snprintf(b, sizeof b, "%llu:%02llu:%02llu", t / 3600, t / 60 % 60, t % 60);
    return b;
}

std::string design_title(const std::string& design) {
    if (design == "fig2") return "the Fig. 2 block (polardot_fig2)";
    if (design == "pipe") return "the pipelined block (polardot_pipe)";
    return design;
}

std::string format_summary(const MergedSummary& s) {
    std::ostringstream o;
    char b[160];
    o << "polardot-verify summary: " << design_title(s.design)
      << " against the golden model, ANGLE_W=" << s.widths.angle_w << " COS_W=" << s.widths.cos_w << "\n"
      << "  RTL                " << (s.rtl.empty() ? "-" : s.rtl) << " (SHA-256 of its source files)\n";
    if (s.sum3) {
        o << "  SUM3 test          " << s.sum3->pairs << " (beta_n, beta_l) pairs, "
          << s.sum3->sum3_mismatches << " SUM3 mismatches, " << s.sum3->result_mismatches
          << " result mismatches" << (s.sum3->passed(s.widths) ? "" : "  FAILED") << "\n";
    } else {
        o << "  SUM3 test          not run yet (shard 1 runs it)\n";
    }
    o << "  back-pressure      ";
    if (s.pressure_share) {
        o << "first 1/" << s.pressure_share << " of each unit ("
          << vectors_per_unit(s.widths) / s.pressure_share
          << " vectors), input valid and output ready paused at random\n";
    } else {
        o << "none\n";
    }
    o << "  shards             " << s.shards_complete << " of " << s.shards << " complete";
    if (!s.unfinished.empty()) {
        o << "; unfinished:";
        for (std::size_t i = 0; i < s.unfinished.size() && i < 20; ++i) o << ' ' << s.unfinished[i];
        if (s.unfinished.size() > 20) o << " ...";
    }
    o << "\n";
    std::snprintf(b, sizeof b, "  units              %u of %u (%.2f%%)\n", s.units_done, s.units,
                  100.0 * s.units_done / (s.units ? s.units : 1));
    o << b;
    o << "  vectors            " << s.vectors << " of " << vectors_per_unit(s.widths) * s.units
      << "\n";
    o << "  mismatches         " << s.mismatches << "\n";
    for (const auto& m : s.first_mismatches) o << "    " << m << "\n";
    std::snprintf(b, sizeof b, "  worst error        %.4f LSB at %s\n", s.worst_lsb,
                  format_vector(s.worst_vector).c_str());
    o << b;
    o << "  fingerprint        " << hex64(s.fingerprint) << "\n";
    o << "  thread time        " << format_duration(s.unit_seconds) << "\n";
    if (s.passed()) {
        o << "PASS: every input checked, 0 mismatches\n";
    } else if (!s.complete()) {
        o << "INCOMPLETE: re-run the unfinished shards (the same command resumes them)\n";
    } else {
        o << "FAIL: mismatches found\n";
    }
    return o.str();
}

std::string summary_json(const MergedSummary& s, double wall_seconds, unsigned threads) {
    std::ostringstream o;
    o << "{\n  \"design\": \"" << s.design << "\",\n  \"rtl\": \"" << s.rtl
      << "\",\n  \"pressure_share\": " << s.pressure_share
      << ",\n  \"angle_w\": " << s.widths.angle_w << ",\n  \"cos_w\": " << s.widths.cos_w
      << ",\n  \"shards\": " << s.shards << ",\n  \"shards_complete\": " << s.shards_complete
      << ",\n  \"units\": " << s.units << ",\n  \"units_done\": " << s.units_done
      << ",\n  \"vectors\": " << s.vectors << ",\n  \"mismatches\": " << s.mismatches
      << ",\n  \"worst_lsb\": " << real(s.worst_lsb) << ",\n  \"worst_vector\": \""
      << format_vector(s.worst_vector) << "\",\n  \"fingerprint\": \"" << hex64(s.fingerprint)
      << "\",\n  \"thread_seconds\": " << real(s.unit_seconds)
      << ",\n  \"wall_seconds\": " << real(wall_seconds) << ",\n  \"threads\": " << threads
      << ",\n  \"sum3_pairs\": " << (s.sum3 ? s.sum3->pairs : 0) << ",\n  \"sum3_mismatches\": "
      << (s.sum3 ? s.sum3->sum3_mismatches + s.sum3->result_mismatches : 0)
      << ",\n  \"sum3_seconds\": " << real(s.sum3 ? s.sum3->seconds : 0.0)
      << ",\n  \"passed\": " << (s.passed() ? "true" : "false") << "\n}\n";
    return o.str();
}

}  // namespace polardot::sim
