// SPDX-License-Identifier: Apache-2.0
// The shader's golden model: Blinn per pixel with polar normals perturbed by
// a bump table, N.L and N.H from one of three dot-product units, exactly as
// docs/formats.md ("The shader") says, written from that page.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "polardot/cos_table.hpp"
#include "polardot/widths.hpp"

namespace polardot {

// The dot-product unit (the RTL's UNIT parameter).
enum class ShaderUnit : int { paper7 = 0, ikedo = 1, cartesian = 2 };
const char* shader_unit_name(ShaderUnit unit);  // "paper7", "ikedo", "cartesian"
// Throws std::invalid_argument naming the accepted names.
ShaderUnit shader_unit_from_name(const std::string& name);

// The shader's parameters besides the two widths.
struct ShaderParams {
    Widths widths{12, 12};
    ShaderUnit unit = ShaderUnit::paper7;
    int bump_log2 = 5;      // B: the bump tile is 2^B x 2^B texels, [1, 8]
    int pert_w = 8;         // P: bits of a perturbation angle, [2, angle_w]
    int spec_a = 10;        // S: 2^S specular entries a bank, [4, min(10, cos_w)]
    bool pixel_lh = false;  // L and H per pixel in the stream (not with ikedo)
    // Throws std::invalid_argument naming the parameter and its range.
    void validate() const;
};

// The active register set (docs/formats.md, "The registers"), field by field.
struct ShaderConfig {
    std::uint32_t alpha_l = 0, beta_l = 0;                     // LIGHT, angle codes
    std::uint32_t alpha_h = 0, beta_h = 0;                     // HALF, angle codes
    std::uint8_t base_r = 0xC0, base_g = 0xC0, base_b = 0xC0;  // COLOUR
    std::uint8_t ka = 26, kd = 102, ks = 128;                  // WEIGHTS, x 2^-7
    std::uint8_t bg_r = 0, bg_g = 0, bg_b = 0;                 // BACKGROUND
    int spec_bank = 0;                                         // SPEC_BANK, 0 or 1
};

// Register addresses and their packing (the host side of AXI4-Lite).
namespace shader_reg {
constexpr std::uint32_t kInfo = 0x00, kLight = 0x04, kHalf = 0x08, kColour = 0x0C, kWeights = 0x10,
                        kBackground = 0x14, kSpecBank = 0x18, kStatus = 0x1C, kSpecBase = 0x2000;
struct Write {
    std::uint32_t address, data;
};
// The register writes that make `config` the pending set (LIGHT .. SPEC_BANK,
// in address order; angle codes masked to A bits, SPEC_BANK to bit 0).
std::vector<Write> writes_for(const ShaderParams& params, const ShaderConfig& config);
// The INFO word the RTL must read back for these parameters.
std::uint32_t info_word(const ShaderParams& params);
// Byte address of SPEC[bank][index]: 0x2000 + 4 (bank 2^S + index). Throws
// std::out_of_range for a bank other than 0, 1 or an index >= 2^S.
std::uint32_t spec_address(const ShaderParams& params, int bank, std::uint32_t index);
}  // namespace shader_reg

// One pixel in, as s_axis_tdata's fields (angle codes already masked or not:
// the model masks to angle_w bits as the RTL ignores the bits above).
struct ShaderPixelIn {
    std::uint32_t alpha_n = 0, beta_n = 0;
    std::uint32_t u = 0, v = 0;  // 8 bits each
    bool fg = true;
    // PIXEL_LH only.
    std::uint32_t alpha_l = 0, beta_l = 0, alpha_h = 0, beta_h = 0;
    bool sof = false, eol = false;  // tuser[0], tlast
};
// s_axis_tdata: bits [63:0] (each field's 16 or 8 bits as given, above A
// included; with PIXEL_LH, alpha_l[7:0] at [63:56]).
std::uint64_t pack_tdata(const ShaderParams& params, const ShaderPixelIn& px);
// With PIXEL_LH the word is 120 bits: bits [119:64], shifted down by 64
// (alpha_l[15:8] at [7:0], beta_l [23:8], alpha_h [39:24], beta_h [55:40]);
// 0 without PIXEL_LH.
std::uint64_t pack_tdata_high(const ShaderParams& params, const ShaderPixelIn& px);

struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
};
bool operator==(const Rgb& a, const Rgb& b);
inline bool operator!=(const Rgb& a, const Rgb& b) {
    return !(a == b);
}
std::uint32_t pack_rgb(const Rgb& c);  // m_axis_tdata: [7:0] g, [15:8] b, [23:16] r
Rgb unpack_rgb(std::uint32_t tdata);

// Every intermediate of one pixel, named as in docs/formats.md.
struct ShaderSteps {
    std::uint32_t alpha_p = 0, beta_p = 0;  // perturbed angles
    std::int32_t nl = 0, nh = 0;            // C + 2 bits signed, x 2^-C
    std::uint32_t d = 0, h = 0;             // clamps, x 2^-C
    std::uint32_t spec_index = 0;           // i
    std::uint32_t s = 0;                    // specular table word used (0 if NL <= 0)
    std::uint64_t lum = 0;                  // x 2^-(C+7)
    Rgb out;
};

// Table generators (the tools and the tests use these; the RTL loads their
// files). Blinn's exponent into one bank of 2^S words; throws
// std::invalid_argument for S outside [4, 10] or an exponent < 0 or not finite.
std::vector<std::uint8_t> blinn_spec_bank(int spec_a, double exponent);
// Kim's angular perturbation from a height map h(u, v) sampled on the tile:
// d_alpha = round(strength * dh/dv), d_beta = round(strength * dh/du), in
// angle codes, saturated to P bits; entry v * 2^B + u, packed {d_beta, d_alpha}.
struct BumpEntry {
    std::int32_t d_alpha = 0, d_beta = 0;
};
// Procedural dimples over the tile, h = 1/2 + 1/2 sin(2 pi k u) sin(2 pi k v)
// with k = 2 and (u, v) = ((iu + 1/2) / 2^B, (iv + 1/2) / 2^B) at texel
// centres, the slopes analytic, at `strength` angle codes per unit of slope.
std::vector<BumpEntry> dimple_bump_table(const ShaderParams& params, double strength);
// {d_beta, d_alpha}, P bits each; throws std::invalid_argument for an entry
// outside P bits signed (the model's constructor refuses such a table too).
std::uint32_t pack_bump(const ShaderParams& params, const BumpEntry& e);
BumpEntry unpack_bump(const ShaderParams& params, std::uint32_t word);

// The text of the hex files as $readmemh reads them (one word a line, no
// header, lower case): SPEC_FILE, 2 digits a word, bank 0 first; BUMP_FILE,
// ceil(2P / 4) digits a word, {d_beta, d_alpha}. Throw std::invalid_argument
// on banks of different or wrong sizes (2^S, S in [4, 10]), a bump table of
// another size than 2^(2B) or an entry that does not fit P bits.
std::string spec_hex_text(const std::vector<std::uint8_t>& bank0,
                          const std::vector<std::uint8_t>& bank1);
std::string bump_hex_text(const ShaderParams& params, const std::vector<BumpEntry>& table);

// Those texts written through the output layer (a temporary renamed into
// place). Throw std::runtime_error (WriteError) naming the file. They are
// defined in polardot_common (common/src/shader_hex.cpp), which has the
// output layer: a program that calls them links polardot_common.
void write_spec_hex(const std::string& path, const std::vector<std::uint8_t>& bank0,
                    const std::vector<std::uint8_t>& bank1);
void write_bump_hex(const std::string& path, const ShaderParams& params,
                    const std::vector<BumpEntry>& table);

class ShaderModel {
public:
    // bump: 2^(2B) entries; spec banks: 2^S entries each. Throws
    // std::invalid_argument on a wrong size or bad parameters.
    ShaderModel(const ShaderParams& params, std::vector<BumpEntry> bump,
                std::vector<std::uint8_t> spec_bank0, std::vector<std::uint8_t> spec_bank1);

    const ShaderParams& params() const { return params_; }
    const CosTable& table() const { return table_; }

    // The host's table write (docs/formats.md: refused for the active bank by
    // the RTL; the model simply stores it).
    void write_spec(int bank, std::uint32_t index, std::uint8_t value);
    const std::vector<std::uint8_t>& spec_bank(int bank) const;

    // One dot product of the chosen unit, N = (alpha_p, beta_p), X = (alpha_x, beta_x).
    std::int32_t dot(std::uint32_t alpha_p, std::uint32_t beta_p, std::uint32_t alpha_x,
                     std::uint32_t beta_x) const;
    ShaderSteps steps(const ShaderConfig& config, const ShaderPixelIn& px) const;
    // Steps 3 to 7 alone, from the two dot products (alpha_p and beta_p are
    // left 0): what steps() does after the unit, for any NL and NH.
    ShaderSteps lighting(const ShaderConfig& config, std::int32_t nl, std::int32_t nh,
                         bool fg) const;
    Rgb shade(const ShaderConfig& config, const ShaderPixelIn& px) const {
        return steps(config, px).out;
    }

private:
    ShaderParams params_;
    CosTable table_;
    std::vector<BumpEntry> bump_;
    std::vector<std::uint8_t> spec_[2];
};

// The double-precision Blinn of the same perturbed angles (exact dot
// products, exact power, no table): what the shader approximates. Levels in
// [0, 255] before rounding; `exponent` is the n the table was made for.
struct RgbDouble {
    double r = 0, g = 0, b = 0;
};
RgbDouble blinn_reference(const ShaderParams& params, const ShaderConfig& config,
                          const ShaderPixelIn& px, const std::vector<BumpEntry>& bump,
                          double exponent);

}  // namespace polardot
