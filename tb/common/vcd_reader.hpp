// SPDX-License-Identifier: Apache-2.0
// A small VCD reader for the waveform tests: signal names with their
// scopes, widths, and the value of a signal at a time.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace polardot::tb {

class VcdReader {
public:
    explicit VcdReader(const std::string& path) {
        std::ifstream in(path);
        if (!in) throw std::runtime_error("cannot read " + path);
        std::vector<std::string> scopes;
        std::string tok;
        std::uint64_t now = 0;
        bool header = true;
        while (in >> tok) {
            if (header) {
                if (tok == "$scope") {
                    std::string kind, name;
                    in >> kind >> name;
                    scopes.push_back(name);
                    skip_to_end(in);
                } else if (tok == "$upscope") {
                    scopes.pop_back();
                    skip_to_end(in);
                } else if (tok == "$var") {
                    std::string type, id, name;
                    int width = 0;
                    in >> type >> width >> id >> name;
                    std::string full;
                    for (const auto& s : scopes) full += s + ".";
                    full += name;
                    ids_[full] = id;
                    widths_[full] = width;
                    skip_to_end(in);
                } else if (tok == "$timescale") {
                    std::string unit;
                    std::getline(in, unit, '$');  // up to "$end"
                    timescale_ = trim(unit);
                    std::string end;
                    in >> end;
                } else if (tok == "$enddefinitions") {
                    skip_to_end(in);
                    header = false;
                } else if (tok[0] == '$') {
                    skip_to_end(in);
                }
                continue;
            }
            if (tok[0] == '#') {
                now = std::stoull(tok.substr(1));
                times_.push_back(now);
            } else if (tok[0] == 'b' || tok[0] == 'B') {
                std::string id;
                in >> id;
                changes_[id].push_back({now, parse_bits(tok.substr(1))});
            } else if (tok[0] == '0' || tok[0] == '1' || tok[0] == 'x' || tok[0] == 'z') {
                changes_[tok.substr(1)].push_back({now, tok[0] == '1' ? 1U : 0U});
            } else if (tok[0] == '$') {
                // $dumpvars / $end around the initial values
            }
        }
    }

    bool has(const std::string& name) const { return ids_.count(name) != 0; }
    int width(const std::string& name) const { return widths_.at(name); }
    const std::string& timescale() const { return timescale_; }
    const std::vector<std::uint64_t>& times() const { return times_; }
    std::vector<std::string> names() const {
        std::vector<std::string> n;
        for (const auto& kv : ids_) n.push_back(kv.first);
        return n;
    }

    // The value of a signal at time t (the last change at or before t).
    std::uint64_t at(const std::string& name, std::uint64_t t) const {
        const auto id = ids_.find(name);
        if (id == ids_.end()) throw std::out_of_range("no signal " + name);
        const auto& ch = changes_.at(id->second);
        std::uint64_t v = 0;
        bool seen = false;
        for (const auto& c : ch) {
            if (c.time > t) break;
            v = c.value;
            seen = true;
        }
        if (!seen) throw std::out_of_range(name + " has no value at " + std::to_string(t));
        return v;
    }

    std::int64_t signed_at(const std::string& name, std::uint64_t t) const {
        const int w = width(name);
        const std::uint64_t v = at(name, t);
        const std::uint64_t sign = std::uint64_t{1} << (w - 1);
        return static_cast<std::int64_t>(v ^ sign) - static_cast<std::int64_t>(sign);
    }

private:
    struct Change {
        std::uint64_t time;
        std::uint64_t value;
    };
    static void skip_to_end(std::istream& in) {
        std::string t;
        while (in >> t && t != "$end") {
        }
    }
    static std::string trim(const std::string& s) {
        const auto b = s.find_first_not_of(" \t\r\n");
        const auto e = s.find_last_not_of(" \t\r\n");
        return b == std::string::npos ? std::string{} : s.substr(b, e - b + 1);
    }
    static std::uint64_t parse_bits(const std::string& bits) {
        std::uint64_t v = 0;
        for (char c : bits) v = (v << 1) | (c == '1' ? 1U : 0U);
        return v;
    }
    std::map<std::string, std::string> ids_;
    std::map<std::string, int> widths_;
    std::map<std::string, std::vector<Change>> changes_;
    std::vector<std::uint64_t> times_;
    std::string timescale_;
};

}  // namespace polardot::tb
