// SPDX-License-Identifier: Apache-2.0
#include "vectors/vector_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <utility>

namespace polardot::sim {

namespace {

const char* const kFieldNames[4] = {"alpha_n", "beta_n", "alpha_l", "beta_l"};

std::string trim(const std::string& s) {
    const char* ws = " \t";
    const auto b = s.find_first_not_of(ws);
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(ws);
    return s.substr(b, e - b + 1);
}

// The field as the message shows it: bytes that do not print are escaped
// (\xNN), and a long field is cut to its first 40 bytes.
std::string quoted(const std::string& s) {
    constexpr std::size_t kShown = 40;
    std::string shown;
    for (std::size_t i = 0; i < s.size() && i < kShown; ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c >= 0x20 && c < 0x7f) {
            shown += static_cast<char>(c);
        } else {
            static const char* const kHex = "0123456789abcdef";
            shown += "\\x";
            shown += kHex[c >> 4];
            shown += kHex[c & 15];
        }
    }
    if (s.size() <= kShown) return "'" + shown + "'";
    return "'" + shown + "...' (" + std::to_string(s.size()) + " characters)";
}

// Every message about a malformed or out-of-range code says how the field
// was read and how to read degrees or radians instead.
const char* const kCodeHint =
    " (read as an angle code; for degrees or radians give --units deg or --units rad)";

// The unit a header line declares: the four field names, each with the
// same suffix (none, _code, _deg or _rad).  Returns false when the line is
// not a header; sets `declared` when it names a unit.
bool header_unit(const std::vector<std::string>& fields, std::optional<AngleUnit>& declared,
                 std::string& mixed) {
    if (fields.size() != 4) return false;
    static const std::pair<const char*, std::optional<AngleUnit>> kSuffixes[] = {
        {"", std::nullopt},
        {"_code", AngleUnit::code},
        {"_deg", AngleUnit::degrees},
        {"_rad", AngleUnit::radians}};
    int found[4];
    for (int f = 0; f < 4; ++f) {
        found[f] = -1;
        for (int k = 0; k < 4; ++k) {
            if (fields[static_cast<std::size_t>(f)] ==
                std::string(kFieldNames[f]) + kSuffixes[k].first) {
                found[f] = k;
            }
        }
        if (found[f] < 0) return false;
    }
    mixed.clear();
    for (int f = 1; f < 4; ++f) {
        if (found[f] != found[0])
            mixed = "the header mixes units: " + fields[0] + " and " +
                    fields[static_cast<std::size_t>(f)];
    }
    declared = kSuffixes[found[0]].second;
    return true;
}

}  // namespace

const char* unit_name(AngleUnit unit) {
    switch (unit) {
        case AngleUnit::code:
            return "code";
        case AngleUnit::degrees:
            return "deg";
        case AngleUnit::radians:
            return "rad";
    }
    return "?";
}

InputError::InputError(const std::string& source, std::uint64_t line, int field,
                       const std::string& what)
    : std::runtime_error(
          source + (line ? ":" + std::to_string(line) : std::string{}) + ": " +
          (field > 0 ? "field " + std::to_string(field) + " (" + kFieldNames[field - 1] + "): "
                     : std::string{}) +
          what),
      line_(line),
      field_(field) {}

AngleUnit parse_unit(const std::string& name) {
    if (name == "code") return AngleUnit::code;
    if (name == "deg") return AngleUnit::degrees;
    if (name == "rad") return AngleUnit::radians;
    throw std::invalid_argument("unknown unit '" + name + "' (code, deg or rad)");
}

std::uint32_t parse_angle_field(const std::string& text, const Widths& widths, AngleUnit unit,
                                std::string& error) {
    error.clear();
    if (text.empty()) {
        error = "empty field";
        return 0;
    }
    if (unit == AngleUnit::code) {
        std::size_t i = text[0] == '+' ? 1 : 0;
        if (i == text.size()) {
            error = quoted(text) + " is not a decimal integer code" + kCodeHint;
            return 0;
        }
        std::uint64_t value = 0;
        bool too_big = false;
        for (; i < text.size(); ++i) {
            const char ch = text[i];
            if (ch < '0' || ch > '9') {
                error = quoted(text) + " is not a decimal integer code";
                if (text[0] == '-')
                    error = quoted(text) + " is negative; codes are in [0, " +
                            std::to_string(widths.angle_mask()) + "]";
                error += kCodeHint;
                return 0;
            }
            if (value > (std::uint64_t{1} << 40)) too_big = true;
            if (!too_big) value = value * 10 + static_cast<std::uint64_t>(ch - '0');
        }
        if (too_big || value > widths.angle_mask()) {
            error = "code " + quoted(text) + " is out of range [0, " +
                    std::to_string(widths.angle_mask()) + "]" + kCodeHint;
            return 0;
        }
        return static_cast<std::uint32_t>(value);
    }
    // Reals: plain decimal notation only (no hex floats, no inf or nan words).
    for (const char ch : text) {
        const bool ok = (ch >= '0' && ch <= '9') || ch == '.' || ch == '-' || ch == '+' ||
                        ch == 'e' || ch == 'E';
        if (!ok) {
            error = quoted(text) + " is not a decimal number";
            return 0;
        }
    }
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') {
        error = quoted(text) + " is not a decimal number";
        return 0;
    }
    if (errno == ERANGE && std::fabs(value) > 1.0) {
        error = quoted(text) + " is out of the range of a double";
        return 0;
    }
    const auto code = angle_to_code(widths, value, unit);
    if (!code) {
        error = quoted(text) + " is too large to convert to an angle code";
        return 0;
    }
    return *code;
}

VectorFile read_vector_file(std::istream& in, const std::string& source, const Widths& widths,
                            std::optional<AngleUnit> unit_option) {
    VectorFile file;
    file.unit = unit_option.value_or(AngleUnit::code);
    file.unit_from = unit_option ? UnitFrom::option : UnitFrom::fallback;
    std::string line;
    std::uint64_t number = 0;
    bool seen_data = false;
    bool all_small = true;  // every value a code in [0, 360]: degrees read as codes?
    while (std::getline(in, line)) {
        ++number;
        if (number == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        if (trim(line).empty()) continue;

        std::vector<std::string> fields;
        std::size_t start = 0;
        for (;;) {
            const auto comma = line.find(',', start);
            fields.push_back(trim(line.substr(start, comma - start)));
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
        std::optional<AngleUnit> declared;
        std::string mixed;
        if (!seen_data && header_unit(fields, declared, mixed)) {
            seen_data = true;
            if (!mixed.empty()) throw InputError(source, number, 0, mixed);
            if (declared && unit_option && *declared != *unit_option) {
                throw InputError(source, number, 0,
                                 std::string("the header declares units ") + unit_name(*declared) +
                                     " (" + fields[0] + ",...) but --units " +
                                     unit_name(*unit_option) +
                                     " was given; drop --units or make them agree");
            }
            if (declared) {
                file.unit = *declared;
                if (!unit_option) file.unit_from = UnitFrom::header;
            }
            continue;
        }
        seen_data = true;
        if (fields.size() != 4) {
            throw InputError(source, number, 0,
                             "expected 4 fields (alpha_n,beta_n,alpha_l,beta_l), found " +
                                 std::to_string(fields.size()));
        }
        std::uint32_t codes[4];
        for (int f = 0; f < 4; ++f) {
            std::string error;
            codes[f] = parse_angle_field(fields[f], widths, file.unit, error);
            if (!error.empty()) throw InputError(source, number, f + 1, error);
            if (codes[f] > 360) all_small = false;
        }
        file.vectors.push_back({codes[0], codes[1], codes[2], codes[3]});
    }
    if (in.bad()) throw InputError(source, number, 0, "read error");
    if (file.unit == AngleUnit::code && file.unit_from == UnitFrom::fallback && all_small &&
        file.vectors.size() >= kDegreesWarningRows) {
        file.warning = source + ": all " + std::to_string(file.vectors.size()) +
                       " vectors lie in 0..360; if these are degrees, run with --units deg "
                       "(or name the columns alpha_n_deg,beta_n_deg,alpha_l_deg,beta_l_deg)";
    }
    return file;
}

std::vector<AngleVector> read_vectors(std::istream& in, const std::string& source,
                                      const Widths& widths, AngleUnit unit) {
    return read_vector_file(in, source, widths, unit).vectors;
}

const char* const kResultHeader = "alpha_n,beta_n,alpha_l,beta_l,dot_code,dot";

std::string format_fixed(std::int32_t code, int frac_bits) {
    // code / 2^frac_bits has at most frac_bits decimal places.
    const bool negative = code < 0;
    const std::uint64_t mag = negative
                                  ? static_cast<std::uint64_t>(-static_cast<std::int64_t>(code))
                                  : static_cast<std::uint64_t>(code);
    const std::uint64_t whole = mag >> frac_bits;
    std::uint64_t frac = mag & ((std::uint64_t{1} << frac_bits) - 1);
    std::string s = (negative ? "-" : "") + std::to_string(whole);
    if (frac != 0) {
        s += '.';
        while (frac != 0) {
            frac *= 10;
            s += static_cast<char>('0' + (frac >> frac_bits));
            frac &= (std::uint64_t{1} << frac_bits) - 1;
        }
    }
    return s;
}

void write_result_line(std::ostream& out, const AngleVector& v, std::int32_t dot_code, int cos_w) {
    out << v.alpha_n << ',' << v.beta_n << ',' << v.alpha_l << ',' << v.beta_l << ',' << dot_code
        << ',' << format_fixed(dot_code, cos_w) << '\n';
}

std::string format_vector(const AngleVector& v) {
    return std::to_string(v.alpha_n) + "," + std::to_string(v.beta_n) + "," +
           std::to_string(v.alpha_l) + "," + std::to_string(v.beta_l);
}

}  // namespace polardot::sim
