// SPDX-License-Identifier: Apache-2.0
// JsonWriter: the JSON documents the tools write for scripts (--json,
// --summary-json; docs/formats.md, "Files a tool writes").  Objects,
// arrays, strings, booleans and numbers, two spaces of indent a level.
// A double is written in its shortest form that reads back to the same
// value; a NaN or an infinity, which JSON cannot hold, as null.  A 64-bit
// fingerprint goes in as a string of 16 hex digits (json_hex), since a JSON
// reader may hold numbers as doubles.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace polardot {

class JsonWriter {
public:
    explicit JsonWriter(std::ostream& out) : out_(out) {}

    void begin_object() { open('{', true); }
    void end_object() { close('}', true); }
    void begin_array() { open('[', false); }
    void end_array() { close(']', false); }

    // The name of the next value of the current object.
    void key(const std::string& name) {
        if (levels_.empty() || !levels_.back().object || key_pending_) {
            throw std::logic_error("JsonWriter: a key outside an object");
        }
        separate();
        quoted(name);
        out_ << ": ";
        key_pending_ = true;
    }

    void string(const std::string& text) {
        before_value();
        quoted(text);
    }
    void boolean(bool b) {
        before_value();
        out_ << (b ? "true" : "false");
    }
    void integer(std::uint64_t n) {
        before_value();
        out_ << n;
    }
    void signed_integer(std::int64_t n) {
        before_value();
        out_ << n;
    }
    void number(double x) {
        before_value();
        if (!std::isfinite(x)) {
            out_ << "null";
            return;
        }
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, x);
        out_.write(buf, r.ptr - buf);
    }

    // key() and a value in one call.
    void field(const std::string& name, const std::string& text) {
        key(name);
        string(text);
    }
    void field(const std::string& name, const char* text) { field(name, std::string(text)); }
    void field(const std::string& name, bool b) {
        key(name);
        boolean(b);
    }
    void field(const std::string& name, double x) {
        key(name);
        number(x);
    }
    void field(const std::string& name, std::uint64_t n) {
        key(name);
        integer(n);
    }
    void field(const std::string& name, int n) {
        key(name);
        signed_integer(n);
    }

    // After the outermost value: a final newline; throws if a container is open.
    void finish() {
        if (!levels_.empty() || key_pending_) {
            throw std::logic_error("JsonWriter: finish() inside a container");
        }
        out_ << '\n';
    }

private:
    struct Level {
        bool object;
        bool empty = true;
    };

    void open(char bracket, bool object) {
        before_value();
        out_ << bracket;
        levels_.push_back({object});
    }
    void close(char bracket, bool object) {
        if (levels_.empty() || levels_.back().object != object || key_pending_) {
            throw std::logic_error("JsonWriter: unbalanced close");
        }
        const bool empty = levels_.back().empty;
        levels_.pop_back();
        if (!empty) newline();
        out_ << bracket;
    }
    // A value: after its key in an object, or as the next item of an array.
    void before_value() {
        if (key_pending_) {
            key_pending_ = false;
            return;
        }
        if (!levels_.empty()) {
            if (levels_.back().object) throw std::logic_error("JsonWriter: a value without a key");
            separate();
        }
    }
    void separate() {
        Level& l = levels_.back();
        if (!l.empty) out_ << ',';
        l.empty = false;
        newline();
    }
    void newline() { out_ << '\n' << std::string(2 * levels_.size(), ' '); }
    void quoted(const std::string& text) {
        out_ << '"';
        for (const char c : text) {
            const auto u = static_cast<unsigned char>(c);
            if (c == '"' || c == '\\') {
                out_ << '\\' << c;
            } else if (c == '\n') {
                out_ << "\\n";
            } else if (c == '\t') {
                out_ << "\\t";
            } else if (u < 0x20) {
                char esc[8];
                std::snprintf(esc, sizeof esc, "\\u%04x", u);
                out_ << esc;
            } else {
                out_ << c;
            }
        }
        out_ << '"';
    }

    std::ostream& out_;
    std::vector<Level> levels_;
    bool key_pending_ = false;
};

// A 64-bit value as 16 lower-case hex digits ("948f3a29ad790fd7").
inline std::string json_hex(std::uint64_t v) {
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

}  // namespace polardot
