// SPDX-License-Identifier: Apache-2.0
// Reading angle vectors from CSV and writing results as CSV.
#pragma once

#include <cstdint>
#include <istream>
#include <optional>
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

// Where the unit of a file's angles came from.
enum class UnitFrom {
    option,    // --units given
    header,    // the header line names it (alpha_n_deg,...), no --units
    fallback,  // neither: codes
};

// A file of vectors as read, with the unit its angles were read in.
struct VectorFile {
    std::vector<AngleVector> vectors;
    AngleUnit unit = AngleUnit::code;
    UnitFrom unit_from = UnitFrom::fallback;
    // "" or, for a file read as codes by default whose values all lie in
    // [0, 360] (kDegreesWarningRows rows or more), a warning naming
    // --units deg, prefixed with the source.
    std::string warning;
};
constexpr std::size_t kDegreesWarningRows = 8;

// One vector per line: alpha_n,beta_n,alpha_l,beta_l.  Blank lines and text
// after '#' are ignored, as are a UTF-8 byte-order mark, CR before LF and
// spaces around fields.  The first line that is not blank or a comment may
// be a header: alpha_n,beta_n,alpha_l,beta_l, or the same names each ending
// in _code, _deg or _rad, which declares the unit (docs/formats.md, "Input
// files").  unit_option is --units when given: a header declaring another
// unit is an error; without it the header's unit is used, and without
// either, codes.  Codes are decimal integers in [0, 2^angle_w); degrees and
// radians are decimal reals, converted by angle_to_code().  Throws
// InputError on the first bad line.
VectorFile read_vector_file(std::istream& in, const std::string& source, const Widths& widths,
                            std::optional<AngleUnit> unit_option);

// read_vector_file() with the unit given (as --units).
std::vector<AngleVector> read_vectors(std::istream& in, const std::string& source,
                                      const Widths& widths, AngleUnit unit);

// "code", "deg", "rad": as --units spells it.
const char* unit_name(AngleUnit unit);

// Parse one field; exposed for the tests and the fuzzer.
std::uint32_t parse_angle_field(const std::string& text, const Widths& widths, AngleUnit unit,
                                std::string& error);

AngleUnit parse_unit(const std::string& name);  // "code", "deg", "rad"

// The result CSV: header, then alpha_n,beta_n,alpha_l,beta_l,dot_code,dot.
extern const char* const kResultHeader;
void write_result_line(std::ostream& out, const AngleVector& v, std::int32_t dot_code, int cos_w);

// dot_code / 2^cos_w written exactly: shortest decimal without trailing zeros.
std::string format_fixed(std::int32_t code, int frac_bits);

// "alpha_n,beta_n,alpha_l,beta_l": a vector as codes, for messages and logs.
std::string format_vector(const AngleVector& v);

}  // namespace polardot::sim
