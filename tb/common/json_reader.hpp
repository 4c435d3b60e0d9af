// SPDX-License-Identifier: Apache-2.0
// A small strict JSON reader for the tests of the tools' --json output
// (tb/tools/test_cli.cpp): objects, arrays, strings (with \" \\ \n \t \uXXXX for
// ASCII), numbers, true, false, null.  A syntax error, trailing text or a
// duplicate key throws JsonError naming the offset, so a test fails when a
// tool writes malformed JSON.
#pragma once

#include <cctype>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace polardot::tb {

class JsonError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct JsonValue {
    enum class Kind { null, boolean, number, string, array, object };
    Kind kind = Kind::null;
    bool boolean = false;
    double number = 0.0;
    std::string text;  // a string's value; a number's digits as written
    std::vector<JsonValue> items;
    std::map<std::string, JsonValue> members;
    std::vector<std::string> order;  // the members' keys as written

    bool is(Kind k) const { return kind == k; }
    // A member of an object; throws JsonError when absent.
    const JsonValue& at(const std::string& key) const {
        if (kind != Kind::object) throw JsonError("not an object (looking up '" + key + "')");
        const auto it = members.find(key);
        if (it == members.end()) throw JsonError("no member '" + key + "'");
        return it->second;
    }
    bool has(const std::string& key) const { return members.count(key) != 0; }
};

class JsonReader {
public:
    static JsonValue parse(const std::string& text) {
        JsonReader r(text);
        JsonValue v = r.value();
        r.space();
        if (r.pos_ != text.size()) r.fail("text after the document");
        return v;
    }

private:
    explicit JsonReader(const std::string& text) : s_(text) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw JsonError("JSON: " + what + " at offset " + std::to_string(pos_));
    }
    void space() {
        while (pos_ < s_.size() &&
               (s_[pos_] == ' ' || s_[pos_] == '\n' || s_[pos_] == '\t' || s_[pos_] == '\r')) {
            ++pos_;
        }
    }
    char peek() {
        space();
        if (pos_ >= s_.size()) fail("unexpected end");
        return s_[pos_];
    }
    void expect(char c) {
        if (peek() != c) fail(std::string("expected '") + c + "'");
        ++pos_;
    }
    bool word(const char* w) {
        const std::string ws(w);
        if (s_.compare(pos_, ws.size(), ws) != 0) return false;
        pos_ += ws.size();
        return true;
    }

    JsonValue value() {
        const char c = peek();
        JsonValue v;
        if (c == '{') return object();
        if (c == '[') return array();
        if (c == '"') {
            v.kind = JsonValue::Kind::string;
            v.text = string();
            return v;
        }
        if (word("true")) {
            v.kind = JsonValue::Kind::boolean;
            v.boolean = true;
            return v;
        }
        if (word("false")) {
            v.kind = JsonValue::Kind::boolean;
            return v;
        }
        if (word("null")) return v;
        return number();
    }
    JsonValue object() {
        JsonValue v;
        v.kind = JsonValue::Kind::object;
        expect('{');
        if (peek() == '}') {
            ++pos_;
            return v;
        }
        for (;;) {
            if (peek() != '"') fail("expected a key");
            const std::string key = string();
            expect(':');
            if (v.members.count(key)) fail("duplicate key '" + key + "'");
            v.members.emplace(key, value());
            v.order.push_back(key);
            if (peek() == ',') {
                ++pos_;
                continue;
            }
            expect('}');
            return v;
        }
    }
    JsonValue array() {
        JsonValue v;
        v.kind = JsonValue::Kind::array;
        expect('[');
        if (peek() == ']') {
            ++pos_;
            return v;
        }
        for (;;) {
            v.items.push_back(value());
            if (peek() == ',') {
                ++pos_;
                continue;
            }
            expect(']');
            return v;
        }
    }
    std::string string() {
        expect('"');
        std::string out;
        while (pos_ < s_.size() && s_[pos_] != '"') {
            const char c = s_[pos_++];
            if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
            if (c != '\\') {
                out += c;
                continue;
            }
            if (pos_ >= s_.size()) fail("unexpected end in an escape");
            const char e = s_[pos_++];
            switch (e) {
                case '"':
                case '\\':
                case '/':
                    out += e;
                    break;
                case 'n':
                    out += '\n';
                    break;
                case 't':
                    out += '\t';
                    break;
                case 'u': {
                    if (pos_ + 4 > s_.size()) fail("short \\u escape");
                    const long code = std::strtol(s_.substr(pos_, 4).c_str(), nullptr, 16);
                    if (code > 0x7f) fail("non-ASCII \\u escape (not needed by the tools)");
                    out += static_cast<char>(code);
                    pos_ += 4;
                    break;
                }
                default:
                    fail("bad escape");
            }
        }
        if (pos_ >= s_.size()) fail("unterminated string");
        ++pos_;
        return out;
    }
    JsonValue number() {
        const std::size_t start = pos_;
        if (pos_ < s_.size() && s_[pos_] == '-') ++pos_;
        auto digits = [&] {
            const std::size_t from = pos_;
            while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
            return pos_ > from;
        };
        if (!digits()) fail("expected a value");
        if (pos_ < s_.size() && s_[pos_] == '.') {
            ++pos_;
            if (!digits()) fail("digits after '.'");
        }
        if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
            ++pos_;
            if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
            if (!digits()) fail("digits in an exponent");
        }
        JsonValue v;
        v.kind = JsonValue::Kind::number;
        v.text = s_.substr(start, pos_ - start);
        const std::size_t lead = v.text[0] == '-' ? 1 : 0;
        if (v.text.size() > lead + 1 && v.text[lead] == '0' &&
            std::isdigit(static_cast<unsigned char>(v.text[lead + 1]))) {
            fail("a number with a leading zero");
        }
        v.number = std::strtod(v.text.c_str(), nullptr);
        return v;
    }

    const std::string& s_;
    std::size_t pos_ = 0;
};

}  // namespace polardot::tb
