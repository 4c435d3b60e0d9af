// SPDX-License-Identifier: Apache-2.0
// The committed PROM tables equal a fresh regeneration from table_word().
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "polardot/cos_table.hpp"
#include "polardot/prom_hex.hpp"
#include "contract.hpp"
#include "tb_common.hpp"

using namespace polardot;
using polardot::tb::read_file;

namespace {}  // namespace

TEST_CASE("committed PROM tables match a fresh regeneration", "[prom]") {
    for (const Widths& w : {Widths{12, 12}, Widths{8, 8}, Widths{10, 14}}) {
        const std::string path = std::string(POLARDOT_PROM_DIR) + "/" + prom_hex_name(w);
        CAPTURE(path);
        const std::string committed = read_file(path);
        REQUIRE_FALSE(committed.empty());
        INFO("regenerate with: make prom");
        REQUIRE(committed == prom_hex_text(w));
    }
}

TEST_CASE("PROM text: 1024 words of 3 hex digits at 12/12, first 0xfff", "[prom]") {
    const std::string text = prom_hex_text(Widths{12, 12});
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    CHECK(line.rfind("// ", 0) == 0);
    int words = 0;
    std::string first;
    while (std::getline(in, line)) {
        REQUIRE(line.size() == 3);
        if (words == 0) first = line;
        ++words;
    }
    CHECK(words == 1024);
    CHECK(first == "fff");
    CHECK(prom_hex_name(Widths{12, 12}) == "polardot_cos_a12_c12.hex");
}

TEST_CASE("PROM text holds the contract's table, word for word, at every width set", "[prom]") {
    // The words from std::cos as docs/formats.md defines them
    // (tb/common/contract.hpp), not from the generator's own table.
    for (const Widths w : {Widths{12, 12}, Widths{8, 8}, Widths{10, 14}}) {
        CAPTURE(w.angle_w, w.cos_w);
        std::istringstream in(prom_hex_text(w));
        std::string line;
        std::getline(in, line);
        for (std::uint32_t r = 0; r < w.quarter(); ++r) {
            CAPTURE(r);
            REQUIRE(std::getline(in, line));
            REQUIRE(static_cast<std::int64_t>(std::stoul(line, nullptr, 16)) ==
                    contract::table_word(w.angle_w, w.cos_w, r));
        }
        CHECK_FALSE(std::getline(in, line));
    }
}
