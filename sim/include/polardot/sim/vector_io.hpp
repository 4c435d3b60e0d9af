// Reading angle vectors from CSV and writing results as CSV.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "polardot/angles.hpp"
#include "polardot/golden.hpp"

namespace polardot::sim {

// An input error, naming the source, line and (when known) field.
class InputError : public std::runtime_error {
public:
    InputError(const std::string& source, std::uint64_t line, int field, const std::string& what);
    std::uint64_t line() const { return line_; }
    int field() const { return field_; }  // 1-based, 0 when the whole line is at fault

private:
    std::uint64_t line_;
    int field_;
};

// One vector per line: alpha_n,beta_n,alpha_l,beta_l.  Blank lines and text
// after '#' are ignored, as are a UTF-8 byte-order mark, CR before LF, spaces
// around fields and a header line "alpha_n,beta_n,alpha_l,beta_l".  Codes are
// decimal integers in [0, 2^angle_w); degrees and radians are decimal reals,
// converted by angle_to_code().  Throws InputError on the first bad line.
std::vector<AngleVector> read_vectors(std::istream& in, const std::string& source,
                                      const Widths& widths, AngleUnit unit);

// Parse one field; exposed for the tests and the fuzzer.
std::uint32_t parse_angle_field(const std::string& text, const Widths& widths, AngleUnit unit,
                                std::string& error);

AngleUnit parse_unit(const std::string& name);  // "code", "deg", "rad"

// The result CSV: header, then alpha_n,beta_n,alpha_l,beta_l,dot_code,dot.
extern const char* const kResultHeader;
void write_result_line(std::ostream& out, const AngleVector& v, std::int32_t dot_code, int cos_w);

// dot_code / 2^cos_w written exactly: shortest decimal without trailing zeros.
std::string format_fixed(std::int32_t code, int frac_bits);

}  // namespace polardot::sim
