// SPDX-License-Identifier: Apache-2.0
// The shader's golden model, step by step as docs/formats.md ("The shader:
// Blinn per pixel") says.  The hex writers are in common/src/shader_hex.cpp
// (they write through the output layer, which is polardot_common's).
#include "polardot/shader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "polardot/golden.hpp"
#include "polardot/reference.hpp"

namespace polardot {

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;

std::string range_text(int lo, int hi) {
    return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

void check_range(const char* name, int value, int lo, int hi, const std::string& range) {
    if (value < lo || value > hi) {
        throw std::invalid_argument(std::string("shader: ") + name + " must be in " + range +
                                    ", got " + std::to_string(value));
    }
}

std::uint32_t mask_bits(int bits) {
    return bits >= 32 ? 0xFFFFFFFFU : (std::uint32_t{1} << bits) - 1U;
}

// A P-bit two's-complement field as a signed value.
std::int32_t sign_extend(std::uint32_t field, int bits) {
    const std::uint32_t m = mask_bits(bits);
    const std::uint32_t sign = std::uint32_t{1} << (bits - 1);
    field &= m;
    return static_cast<std::int32_t>(field ^ sign) - static_cast<std::int32_t>(sign);
}

std::int32_t pert_min(int pert_w) {
    return -(std::int32_t{1} << (pert_w - 1));
}
std::int32_t pert_max(int pert_w) {
    return (std::int32_t{1} << (pert_w - 1)) - 1;
}

void check_bump_entry(const ShaderParams& params, const BumpEntry& e, const std::string& where) {
    const std::int32_t lo = pert_min(params.pert_w), hi = pert_max(params.pert_w);
    if (e.d_alpha < lo || e.d_alpha > hi || e.d_beta < lo || e.d_beta > hi) {
        throw std::invalid_argument(where + ": (d_alpha, d_beta) = (" + std::to_string(e.d_alpha) +
                                    ", " + std::to_string(e.d_beta) +
                                    ") does not fit PERT_W = " + std::to_string(params.pert_w) +
                                    " bits signed " + range_text(lo, hi));
    }
}

// (x + 2^(C-1)) >> C with an arithmetic shift: round half up.
std::int64_t round_shift(std::int64_t x, int c) {
    return (x + (std::int64_t{1} << (c - 1))) >> c;
}

// The Cartesian components of UNIT 2, x 2^-C.
struct Components {
    std::int64_t x, y, z;
};
Components components(const CosTable& t, std::uint32_t alpha, std::uint32_t beta) {
    const Widths& w = t.widths();
    const std::uint32_t m = w.angle_mask();
    const std::uint32_t quarter = w.quarter();
    const std::int64_t ca = t.cos(alpha & m);
    const std::int64_t cb = t.cos(beta & m);
    const std::int64_t sa = t.cos((alpha - quarter) & m);
    const std::int64_t sb = t.cos((beta - quarter) & m);
    return {round_shift(ca * sb, w.cos_w), sa, round_shift(ca * cb, w.cos_w)};
}

ShaderParams validated(const ShaderParams& params) {
    params.validate();
    return params;
}

}  // namespace

// ---------------------------------------------------------------- names, parameters

const char* shader_unit_name(ShaderUnit unit) {
    switch (unit) {
        case ShaderUnit::paper7:
            return "paper7";
        case ShaderUnit::ikedo:
            return "ikedo";
        case ShaderUnit::cartesian:
            return "cartesian";
    }
    return "?";
}

ShaderUnit shader_unit_from_name(const std::string& name) {
    for (ShaderUnit u : {ShaderUnit::paper7, ShaderUnit::ikedo, ShaderUnit::cartesian}) {
        if (name == shader_unit_name(u)) return u;
    }
    throw std::invalid_argument("unknown shader unit '" + name + "' (paper7, ikedo or cartesian)");
}

void ShaderParams::validate() const {
    check_range("ANGLE_W (A)", widths.angle_w, 4, 16, range_text(4, 16));
    check_range("COS_W (C)", widths.cos_w, 8, 16, range_text(8, 16));
    const int u = static_cast<int>(unit);
    check_range("UNIT", u, 0, 2, "[0, 2] (0 paper7, 1 ikedo, 2 cartesian)");
    check_range("BUMP_LOG2 (B)", bump_log2, 1, 8, range_text(1, 8));
    check_range("PERT_W (P)", pert_w, 2, widths.angle_w,
                "[2, ANGLE_W] = " + range_text(2, widths.angle_w));
    const int s_max = std::min(10, widths.cos_w);
    check_range("SPEC_A (S)", spec_a, 4, s_max, "[4, min(10, COS_W)] = " + range_text(4, s_max));
    if (pixel_lh && unit == ShaderUnit::ikedo) {
        throw std::invalid_argument(
            "shader: PIXEL_LH = 1 is not available with UNIT 1 (ikedo): its RAMs hold a factor "
            "of L and H, loaded at the latch; use UNIT 0 (paper7) or 2 (cartesian)");
    }
}

// ---------------------------------------------------------------- registers

namespace shader_reg {

std::vector<Write> writes_for(const ShaderParams& params, const ShaderConfig& config) {
    params.validate();
    const std::uint32_t m = params.widths.angle_mask();
    auto angles = [m](std::uint32_t alpha, std::uint32_t beta) {
        return (alpha & m) | ((beta & m) << 16);
    };
    auto bytes = [](std::uint8_t a, std::uint8_t b, std::uint8_t c) {
        return std::uint32_t{a} | (std::uint32_t{b} << 8) | (std::uint32_t{c} << 16);
    };
    return {
        {kLight, angles(config.alpha_l, config.beta_l)},
        {kHalf, angles(config.alpha_h, config.beta_h)},
        {kColour, bytes(config.base_r, config.base_g, config.base_b)},
        {kWeights, bytes(config.ka, config.kd, config.ks)},
        {kBackground, bytes(config.bg_r, config.bg_g, config.bg_b)},
        {kSpecBank, static_cast<std::uint32_t>(config.spec_bank) & 1U},
    };
}

std::uint32_t info_word(const ShaderParams& params) {
    params.validate();
    return static_cast<std::uint32_t>(params.widths.angle_w) |
           (static_cast<std::uint32_t>(params.widths.cos_w) << 8) |
           (static_cast<std::uint32_t>(params.unit) << 16) |
           (std::uint32_t{params.pixel_lh ? 1U : 0U} << 18) |
           (static_cast<std::uint32_t>(params.spec_a) << 20) |
           (static_cast<std::uint32_t>(params.bump_log2) << 24);
}

std::uint32_t spec_address(const ShaderParams& params, int bank, std::uint32_t index) {
    params.validate();
    const std::uint32_t entries = std::uint32_t{1} << params.spec_a;
    if (bank != 0 && bank != 1) {
        throw std::out_of_range("spec_address: bank " + std::to_string(bank) + " is not 0 or 1");
    }
    if (index >= entries) {
        throw std::out_of_range("spec_address: index " + std::to_string(index) +
                                " is past the 2^SPEC_A = " + std::to_string(entries) +
                                " entries of a bank");
    }
    return kSpecBase + 4U * (static_cast<std::uint32_t>(bank) * entries + index);
}

}  // namespace shader_reg

// ---------------------------------------------------------------- stream words

std::uint64_t pack_tdata(const ShaderParams& params, const ShaderPixelIn& px) {
    std::uint64_t word = std::uint64_t{px.alpha_n & 0xFFFFU} |
                         (std::uint64_t{px.beta_n & 0xFFFFU} << 16) |
                         (std::uint64_t{px.u & 0xFFU} << 32) | (std::uint64_t{px.v & 0xFFU} << 40) |
                         (std::uint64_t{px.fg ? 1U : 0U} << 48);
    if (params.pixel_lh) word |= std::uint64_t{px.alpha_l & 0xFFU} << 56;  // alpha_l[7:0]
    return word;
}

std::uint64_t pack_tdata_high(const ShaderParams& params, const ShaderPixelIn& px) {
    if (!params.pixel_lh) return 0;
    // Bits [119:64] of the 120-bit word, shifted down by 64.
    return std::uint64_t{(px.alpha_l >> 8) & 0xFFU} |     // alpha_l[15:8] at [71:64]
           (std::uint64_t{px.beta_l & 0xFFFFU} << 8) |    // [87:72]
           (std::uint64_t{px.alpha_h & 0xFFFFU} << 24) |  // [103:88]
           (std::uint64_t{px.beta_h & 0xFFFFU} << 40);    // [119:104]
}

bool operator==(const Rgb& a, const Rgb& b) {
    return a.r == b.r && a.g == b.g && a.b == b.b;
}

std::uint32_t pack_rgb(const Rgb& c) {
    return std::uint32_t{c.g} | (std::uint32_t{c.b} << 8) | (std::uint32_t{c.r} << 16);
}

Rgb unpack_rgb(std::uint32_t tdata) {
    Rgb c;
    c.g = static_cast<std::uint8_t>(tdata & 0xFFU);
    c.b = static_cast<std::uint8_t>((tdata >> 8) & 0xFFU);
    c.r = static_cast<std::uint8_t>((tdata >> 16) & 0xFFU);
    return c;
}

// ---------------------------------------------------------------- tables

std::vector<std::uint8_t> blinn_spec_bank(int spec_a, double exponent) {
    if (spec_a < 4 || spec_a > 10) {
        throw std::invalid_argument("blinn_spec_bank: SPEC_A (S) must be in [4, 10], got " +
                                    std::to_string(spec_a));
    }
    if (!std::isfinite(exponent) || exponent < 0) {
        throw std::invalid_argument("blinn_spec_bank: the exponent must be finite and >= 0");
    }
    const std::uint32_t entries = std::uint32_t{1} << spec_a;
    std::vector<std::uint8_t> bank(entries);
    for (std::uint32_t i = 0; i < entries; ++i) {
        const double x = (static_cast<double>(i) + 0.5) / static_cast<double>(entries);
        const double level = std::floor(255.0 * std::pow(x, exponent) + 0.5);
        bank[i] = static_cast<std::uint8_t>(std::min(255.0, level));
    }
    return bank;
}

std::vector<BumpEntry> dimple_bump_table(const ShaderParams& params, double strength) {
    params.validate();
    if (!std::isfinite(strength)) {
        throw std::invalid_argument("dimple_bump_table: the strength must be finite");
    }
    const int b = params.bump_log2;
    const std::uint32_t side = std::uint32_t{1} << b;
    const double k = 2.0;
    const double lo = pert_min(params.pert_w), hi = pert_max(params.pert_w);
    auto code = [&](double slope) {
        // Round half away from zero, then saturate to P bits signed.
        const double r = std::round(strength * slope);
        return static_cast<std::int32_t>(std::min(hi, std::max(lo, r)));
    };
    std::vector<BumpEntry> table(std::size_t{side} * side);
    for (std::uint32_t iv = 0; iv < side; ++iv) {
        for (std::uint32_t iu = 0; iu < side; ++iu) {
            const double u = (iu + 0.5) / side, v = (iv + 0.5) / side;
            const double su = std::sin(2 * kPi * k * u), cu = std::cos(2 * kPi * k * u);
            const double sv = std::sin(2 * kPi * k * v), cv = std::cos(2 * kPi * k * v);
            // h = 1/2 + 1/2 sin(2 pi k u) sin(2 pi k v)
            const double dh_du = kPi * k * cu * sv;
            const double dh_dv = kPi * k * su * cv;
            BumpEntry& e = table[std::size_t{iv} * side + iu];
            e.d_alpha = code(dh_dv);
            e.d_beta = code(dh_du);
        }
    }
    return table;
}

std::uint32_t pack_bump(const ShaderParams& params, const BumpEntry& e) {
    params.validate();
    check_bump_entry(params, e, "pack_bump");
    const int p = params.pert_w;
    const std::uint32_t m = mask_bits(p);
    return (static_cast<std::uint32_t>(e.d_alpha) & m) |
           ((static_cast<std::uint32_t>(e.d_beta) & m) << p);
}

BumpEntry unpack_bump(const ShaderParams& params, std::uint32_t word) {
    params.validate();
    const int p = params.pert_w;
    BumpEntry e;
    e.d_alpha = sign_extend(word, p);
    e.d_beta = sign_extend(word >> p, p);
    return e;
}

std::string spec_hex_text(const std::vector<std::uint8_t>& bank0,
                          const std::vector<std::uint8_t>& bank1) {
    const std::size_t n = bank0.size();
    if (bank1.size() != n || n < 16 || n > 1024 || (n & (n - 1)) != 0) {
        throw std::invalid_argument(
            "spec hex: the two banks must have one size, 2^SPEC_A with SPEC_A in [4, 10]; got " +
            std::to_string(bank0.size()) + " and " + std::to_string(bank1.size()));
    }
    std::string text;
    text.reserve(6 * n);
    char word[8];
    for (const std::vector<std::uint8_t>* bank : {&bank0, &bank1}) {
        for (std::uint8_t v : *bank) {
            std::snprintf(word, sizeof word, "%02x\n", static_cast<unsigned>(v));
            text += word;
        }
    }
    return text;
}

std::string bump_hex_text(const ShaderParams& params, const std::vector<BumpEntry>& table) {
    params.validate();
    const std::size_t n = std::size_t{1} << (2 * params.bump_log2);
    if (table.size() != n) {
        throw std::invalid_argument(
            "bump hex: the table must have 2^(2 BUMP_LOG2) = " + std::to_string(n) +
            " entries, got " + std::to_string(table.size()));
    }
    const int digits = (2 * params.pert_w + 3) / 4;
    std::string text;
    text.reserve((digits + 1) * n);
    char word[16];
    for (std::size_t i = 0; i < n; ++i) {
        check_bump_entry(params, table[i], "bump hex: entry " + std::to_string(i));
        std::snprintf(word, sizeof word, "%0*x\n", digits, pack_bump(params, table[i]));
        text += word;
    }
    return text;
}

// ---------------------------------------------------------------- the model

ShaderModel::ShaderModel(const ShaderParams& params, std::vector<BumpEntry> bump,
                         std::vector<std::uint8_t> spec_bank0, std::vector<std::uint8_t> spec_bank1)
    : params_(validated(params)),
      table_(params.widths),
      bump_(std::move(bump)),
      spec_{std::move(spec_bank0), std::move(spec_bank1)} {
    const std::size_t texels = std::size_t{1} << (2 * params_.bump_log2);
    if (bump_.size() != texels) {
        throw std::invalid_argument(
            "ShaderModel: the bump table must have 2^(2 BUMP_LOG2) = " + std::to_string(texels) +
            " entries, got " + std::to_string(bump_.size()));
    }
    for (std::size_t i = 0; i < texels; ++i) {
        check_bump_entry(params_, bump_[i], "ShaderModel: bump entry " + std::to_string(i));
    }
    const std::size_t entries = std::size_t{1} << params_.spec_a;
    for (int bank = 0; bank < 2; ++bank) {
        if (spec_[bank].size() != entries) {
            throw std::invalid_argument("ShaderModel: specular bank " + std::to_string(bank) +
                                        " must have 2^SPEC_A = " + std::to_string(entries) +
                                        " entries, got " + std::to_string(spec_[bank].size()));
        }
    }
}

void ShaderModel::write_spec(int bank, std::uint32_t index, std::uint8_t value) {
    const std::uint32_t entries = std::uint32_t{1} << params_.spec_a;
    if (bank != 0 && bank != 1) {
        throw std::out_of_range("write_spec: bank " + std::to_string(bank) + " is not 0 or 1");
    }
    if (index >= entries) {
        throw std::out_of_range("write_spec: index " + std::to_string(index) + " is past the " +
                                std::to_string(entries) + " entries of a bank");
    }
    spec_[bank][index] = value;
}

const std::vector<std::uint8_t>& ShaderModel::spec_bank(int bank) const {
    if (bank != 0 && bank != 1) {
        throw std::out_of_range("spec_bank: bank " + std::to_string(bank) + " is not 0 or 1");
    }
    return spec_[bank];
}

std::int32_t ShaderModel::dot(std::uint32_t alpha_p, std::uint32_t beta_p, std::uint32_t alpha_x,
                              std::uint32_t beta_x) const {
    const Widths& w = params_.widths;
    const std::uint32_t m = w.angle_mask();
    const int c = w.cos_w;
    alpha_p &= m;
    beta_p &= m;
    alpha_x &= m;
    beta_x &= m;
    switch (params_.unit) {
        case ShaderUnit::paper7:
            return combine_dot(c, table_.cos((alpha_p - alpha_x) & m),
                               table_.cos((alpha_p + alpha_x) & m),
                               table_.cos((beta_p - beta_x) & m));
        case ShaderUnit::ikedo: {
            const std::int64_t cx = table_.cos(alpha_x);
            // j = J_X[address] of the folded e, J_X[r] = (cX T[r] + 2^(C-1)) >> C.
            const CosFold f = fold_angle(w, (beta_p - beta_x) & m);
            std::int64_t j = f.zero ? 0 : round_shift(cx * table_.words()[f.address], c);
            if (f.negative) j = -j;
            const std::int64_t k = j - cx;
            const std::int64_t g = table_.cos((alpha_p - alpha_x) & m);
            const std::int64_t cn = table_.cos(alpha_p);
            return static_cast<std::int32_t>(round_shift(cn * k + g * w.one(), c));
        }
        case ShaderUnit::cartesian: {
            const Components n = components(table_, alpha_p, beta_p);
            const Components x = components(table_, alpha_x, beta_x);
            return static_cast<std::int32_t>(round_shift(n.x * x.x + n.y * x.y + n.z * x.z, c));
        }
    }
    throw std::logic_error("ShaderModel: unknown unit");
}

ShaderSteps ShaderModel::steps(const ShaderConfig& config, const ShaderPixelIn& px) const {
    const std::uint32_t m = params_.widths.angle_mask();

    // 1. Perturbation.
    const std::uint32_t tile = (std::uint32_t{1} << params_.bump_log2) - 1U;
    const BumpEntry& e =
        bump_[((std::size_t{px.v} & tile) << params_.bump_log2) | (std::size_t{px.u} & tile)];
    const std::uint32_t alpha_p = (px.alpha_n + static_cast<std::uint32_t>(e.d_alpha)) & m;
    const std::uint32_t beta_p = (px.beta_n + static_cast<std::uint32_t>(e.d_beta)) & m;

    // 2. The dot products, with L and H of the registers or of the pixel.
    const bool own = params_.pixel_lh;
    const std::int32_t nl =
        dot(alpha_p, beta_p, own ? px.alpha_l : config.alpha_l, own ? px.beta_l : config.beta_l);
    const std::int32_t nh =
        dot(alpha_p, beta_p, own ? px.alpha_h : config.alpha_h, own ? px.beta_h : config.beta_h);

    ShaderSteps st = lighting(config, nl, nh, px.fg);
    st.alpha_p = alpha_p;
    st.beta_p = beta_p;
    return st;
}

ShaderSteps ShaderModel::lighting(const ShaderConfig& config, std::int32_t nl, std::int32_t nh,
                                  bool fg) const {
    const int c = params_.widths.cos_w, s_bits = params_.spec_a;
    const std::int64_t one = params_.widths.one();
    ShaderSteps st;
    st.nl = nl;
    st.nh = nh;

    // 3. Clamps.
    st.d = static_cast<std::uint32_t>(std::min<std::int64_t>(std::max<std::int64_t>(nl, 0), one));
    st.h = static_cast<std::uint32_t>(std::min<std::int64_t>(std::max<std::int64_t>(nh, 0), one));

    // 4. Specular: no highlight where the light is behind the surface.
    st.spec_index = std::min(st.h >> (c - s_bits), (std::uint32_t{1} << s_bits) - 1U);
    st.s = nl > 0 ? spec_[config.spec_bank & 1][st.spec_index] : 0U;

    // 5. Light, x 2^-(C+7).
    st.lum = std::uint64_t{config.ka} * static_cast<std::uint64_t>(one) +
             std::uint64_t{config.kd} * st.d;

    // 6. Colour: rounded half up, saturated at 255.
    auto channel = [&](std::uint8_t base) {
        const std::uint64_t t = std::uint64_t{base} * st.lum +
                                std::uint64_t{config.ks} * st.s * static_cast<std::uint64_t>(one);
        const std::uint64_t out = (t + (std::uint64_t{1} << (c + 6))) >> (c + 7);
        return static_cast<std::uint8_t>(std::min<std::uint64_t>(255, out));
    };

    // 7. Background: the dot products are computed and dropped.
    if (fg) {
        st.out.r = channel(config.base_r);
        st.out.g = channel(config.base_g);
        st.out.b = channel(config.base_b);
    } else {
        st.out.r = config.bg_r;
        st.out.g = config.bg_g;
        st.out.b = config.bg_b;
    }
    return st;
}

// ---------------------------------------------------------------- the reference

RgbDouble blinn_reference(const ShaderParams& params, const ShaderConfig& config,
                          const ShaderPixelIn& px, const std::vector<BumpEntry>& bump,
                          double exponent) {
    params.validate();
    const Widths& w = params.widths;
    const std::uint32_t m = w.angle_mask();
    if (bump.size() != (std::size_t{1} << (2 * params.bump_log2))) {
        throw std::invalid_argument(
            "blinn_reference: the bump table must have 2^(2 BUMP_LOG2) "
            "entries");
    }
    if (!px.fg) {
        return {static_cast<double>(config.bg_r), static_cast<double>(config.bg_g),
                static_cast<double>(config.bg_b)};
    }
    const std::uint32_t tile = (std::uint32_t{1} << params.bump_log2) - 1U;
    const BumpEntry& e =
        bump[((std::size_t{px.v} & tile) << params.bump_log2) | (std::size_t{px.u} & tile)];
    const std::uint32_t alpha_p = (px.alpha_n + static_cast<std::uint32_t>(e.d_alpha)) & m;
    const std::uint32_t beta_p = (px.beta_n + static_cast<std::uint32_t>(e.d_beta)) & m;
    auto vec = [&](std::uint32_t a, std::uint32_t b) {
        return polar_to_cartesian(code_to_radians(w, a & m), code_to_radians(w, b & m));
    };
    const Vec3 n = vec(alpha_p, beta_p);
    const bool own = params.pixel_lh;
    const Vec3 l = vec(own ? px.alpha_l : config.alpha_l, own ? px.beta_l : config.beta_l);
    const Vec3 h = vec(own ? px.alpha_h : config.alpha_h, own ? px.beta_h : config.beta_h);
    const double nl = n.x * l.x + n.y * l.y + n.z * l.z;
    const double nh = n.x * h.x + n.y * h.y + n.z * h.z;
    const double diffuse = (config.ka + config.kd * std::max(0.0, nl)) / 128.0;
    const double spec =
        nl > 0 ? config.ks * 255.0 * std::pow(std::max(0.0, nh), exponent) / 128.0 : 0.0;
    auto level = [&](std::uint8_t base) {
        return std::min(255.0, std::max(0.0, base * diffuse + spec));
    };
    return {level(config.base_r), level(config.base_g), level(config.base_b)};
}

}  // namespace polardot
