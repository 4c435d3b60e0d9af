// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the CSV vector reader (sim/vectors/vector_io.cpp).
// The first byte picks the widths, the unit and whether it was given as
// --units (else the header's, else codes); the rest is the file.
// Properties: no crash, no undefined behaviour, no exception other than
// InputError; the unit used is the one given, when given; every vector
// read is in range, survives a write-read round trip unchanged, and its
// golden.dot() equals the contract written again in exact integers
// (tb/common/contract.hpp).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>

#include "polardot/golden.hpp"
#include "check/scoreboard.hpp"
#include "vectors/vector_io.hpp"
#include "contract.hpp"

namespace {
const polardot::Widths kWidths[] = {{12, 12}, {8, 8}, {10, 14}, {3, 2}, {24, 28}};

[[noreturn]] void fail() {
    __builtin_trap();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    using namespace polardot;
    const Widths w = kWidths[data[0] % 5];
    const AngleUnit unit = static_cast<AngleUnit>((data[0] / 5) % 3);
    const std::optional<AngleUnit> given =
        (data[0] / 15) % 2 ? std::optional<AngleUnit>(unit) : std::nullopt;
    std::istringstream in(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
    std::vector<AngleVector> vectors;
    try {
        sim::VectorFile file = sim::read_vector_file(in, "fuzz.csv", w, given);
        if (given && (file.unit != *given || file.unit_from != sim::UnitFrom::option)) fail();
        if (!file.warning.empty() && file.warning.rfind("fuzz.csv: ", 0) != 0) fail();
        vectors = std::move(file.vectors);
    } catch (const sim::InputError& e) {
        if (std::string(e.what()).rfind("fuzz.csv", 0) != 0) fail();  // names the source
        return 0;
    }
    if (w.angle_w > 12) return 0;  // a golden table at 24 bits is too big per input
    const GoldenModel golden(w);
    static const contract::Table* tables[5] = {};  // one per width set, kept for the run
    const contract::Table*& table = tables[data[0] % 5];
    if (table == nullptr) table = new contract::Table(w.angle_w, w.cos_w);
    std::string text;
    for (const auto& v : vectors) {
        golden.check_codes(v);  // throws (a finding) if a code is out of range
        if (golden.dot(v) != contract::dot(*table, v.alpha_n, v.beta_n, v.alpha_l, v.beta_l).dot) {
            fail();
        }
        text += sim::format_vector(v) + "\n";
    }
    std::istringstream again(text);
    if (sim::read_vectors(again, "again", w, AngleUnit::code) != vectors) fail();
    return 0;
}
