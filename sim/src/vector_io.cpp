#include "polardot/sim/vector_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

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

}  // namespace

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
            error = quoted(text) + " is not a decimal integer";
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
                return 0;
            }
            if (value > (std::uint64_t{1} << 40)) too_big = true;
            if (!too_big) value = value * 10 + static_cast<std::uint64_t>(ch - '0');
        }
        if (too_big || value > widths.angle_mask()) {
            error = "code " + quoted(text) + " is out of range [0, " +
                    std::to_string(widths.angle_mask()) + "]";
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

std::vector<AngleVector> read_vectors(std::istream& in, const std::string& source,
                                      const Widths& widths, AngleUnit unit) {
    std::vector<AngleVector> out;
    std::string line;
    std::uint64_t number = 0;
    bool seen_data = false;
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
        if (!seen_data && fields.size() == 4 && fields[0] == "alpha_n" && fields[1] == "beta_n" &&
            fields[2] == "alpha_l" && fields[3] == "beta_l") {
            seen_data = true;
            continue;  // header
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
            codes[f] = parse_angle_field(fields[f], widths, unit, error);
            if (!error.empty()) throw InputError(source, number, f + 1, error);
        }
        out.push_back({codes[0], codes[1], codes[2], codes[3]});
    }
    if (in.bad()) throw InputError(source, number, 0, "read error");
    return out;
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

}  // namespace polardot::sim
