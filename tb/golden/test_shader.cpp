// SPDX-License-Identifier: Apache-2.0
// The shader's golden model (golden/include/polardot/shader.hpp) against its
// contract, docs/formats.md ("The shader: Blinn per pixel"): worked examples
// whose every step is computed by hand in the comments, each unit's dot
// product against the exact dot product of the quantized angles, whole
// pixels against the double-precision Blinn, the clamps and saturations,
// the bit positions of the stream words and registers, the parameter
// checks and the table files.  The measured bounds are printed ("shader
// bound: ...").
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "polardot/reference.hpp"
#include "polardot/shader.hpp"
#include "tb_common.hpp"

using namespace polardot;

namespace {

const ShaderUnit kUnits[3] = {ShaderUnit::paper7, ShaderUnit::ikedo, ShaderUnit::cartesian};

ShaderParams params_for(ShaderUnit unit, int angle_w = 12, int cos_w = 12) {
    ShaderParams p;
    p.widths = Widths{angle_w, cos_w};
    p.unit = unit;
    p.spec_a = std::min(10, cos_w);
    p.pert_w = std::min(8, angle_w);
    return p;
}

// Bank 0: SPEC[i] = i >> 2 (a ramp whose word is easy to follow by hand);
// bank 1: 255 - (i >> 2).  At S = 10 both span 0..255.
std::vector<std::uint8_t> ramp(int spec_a, bool down) {
    std::vector<std::uint8_t> bank(std::size_t{1} << spec_a);
    for (std::size_t i = 0; i < bank.size(); ++i) {
        const unsigned v = static_cast<unsigned>((i >> 2) & 0xFFU);
        bank[i] = static_cast<std::uint8_t>(down ? 255U - v : v);
    }
    return bank;
}

ShaderModel ramp_model(const ShaderParams& p, std::vector<BumpEntry> bump = {}) {
    if (bump.empty()) bump.resize(std::size_t{1} << (2 * p.bump_log2));
    return ShaderModel(p, std::move(bump), ramp(p.spec_a, false), ramp(p.spec_a, true));
}

// The configuration of the worked examples.
ShaderConfig example_config() {
    ShaderConfig c;
    c.base_r = 120;
    c.base_g = 100;
    c.base_b = 50;
    c.ka = 26;
    c.kd = 102;
    c.ks = 40;
    c.bg_r = 1;
    c.bg_g = 2;
    c.bg_b = 3;
    return c;
}

struct Expected {
    std::uint32_t alpha_p, beta_p;
    std::int32_t nl, nh;
    std::uint32_t d, h, spec_index, s;
    std::uint64_t lum;
    int r, g, b;
};

void check_steps(const ShaderSteps& st, const Expected& e) {
    CHECK(st.alpha_p == e.alpha_p);
    CHECK(st.beta_p == e.beta_p);
    CHECK(st.nl == e.nl);
    CHECK(st.nh == e.nh);
    CHECK(st.d == e.d);
    CHECK(st.h == e.h);
    CHECK(st.spec_index == e.spec_index);
    CHECK(st.s == e.s);
    CHECK(st.lum == e.lum);
    CHECK(int{st.out.r} == e.r);
    CHECK(int{st.out.g} == e.g);
    CHECK(int{st.out.b} == e.b);
}

// Error statistics in LSB.
struct Stats {
    double worst = 0, sum_sq = 0;
    std::uint64_t count = 0;
    std::int32_t lo = 0, hi = 0;
    void add(double err, std::int32_t value) {
        err = std::fabs(err);
        worst = std::max(worst, err);
        sum_sq += err * err;
        ++count;
        lo = std::min(lo, value);
        hi = std::max(hi, value);
    }
    double rms() const { return std::sqrt(sum_sq / static_cast<double>(count)); }
};

void print_bound(const std::string& what, const Stats& s) {
    std::cout << "shader bound: " << what << ": worst " << s.worst << " LSB, rms " << s.rms()
              << " LSB over " << s.count << " (results " << s.lo << " .. " << s.hi << ")\n";
}

}  // namespace

// ---------------------------------------------------------------- worked examples

TEST_CASE("shader: worked example N = L = H = (0, 0) at 12/12, every unit", "[golden]") {
    // Every cosine of a zero angle reads T[0] = 4095 (saturated); every sine
    // of a zero angle is cos(-1024) = cos(3072): quadrant 3, r = 0, exactly 0.
    //
    // UNIT 0: G1 = G2 = C = 4095, S = 8190, I = 8191, P = 67 084 290,
    //   D = 33 538 050, dot = floor((D + 4096) / 8192) = 4094 (formats.md).
    // UNIT 1: cX = 4095; e = 0 (q 0, r 0): j = J[0] = (4095 * 4095 + 2048) >> 12
    //   = 16 771 073 >> 12 = 4094; K = 4094 - 4095 = -1; G = cN = 4095;
    //   NX = (4095 * -1 + 4095 * 4096 + 2048) >> 12 = 16 771 073 >> 12 = 4094.
    // UNIT 2: x = (4095 * 0 + 2048) >> 12 = 0, y = 0,
    //   z = (4095 * 4095 + 2048) >> 12 = 4094, for N and for X alike;
    //   NX = (4094 * 4094 + 2048) >> 12 = 16 762 884 >> 12 = 4092.
    // Then, with base (120, 100, 50), ka 26, kd 102, ks 40, SPEC[i] = i >> 2:
    //   UNIT 0, 1: d = h = 4094, i = min(4094 >> 2, 1023) = 1023, s = 255,
    //     lum = 26 * 4096 + 102 * 4094 = 106 496 + 417 588 = 524 084,
    //     t_r = 120 * 524 084 + 40 * 255 * 4096 = 62 890 080 + 41 779 200
    //         = 104 669 280, out_r = (t_r + 2^18) >> 19 = 200 (200.14);
    //     t_g = 52 408 400 + 41 779 200 = 94 187 600 -> 180 (180.14);
    //     t_b = 26 204 200 + 41 779 200 = 67 983 400 -> 130 (130.17).
    //   UNIT 2: d = h = 4092, i = 1023, s = 255, lum = 106 496 + 417 384 = 523 880,
    //     t_r = 104 644 800 -> 200, t_g = 94 167 200 -> 180, t_b = 67 973 200 -> 130.
    const Expected expected[3] = {
        {0, 0, 4094, 4094, 4094, 4094, 1023, 255, 524084, 200, 180, 130},
        {0, 0, 4094, 4094, 4094, 4094, 1023, 255, 524084, 200, 180, 130},
        {0, 0, 4092, 4092, 4092, 4092, 1023, 255, 523880, 200, 180, 130},
    };
    for (int u = 0; u < 3; ++u) {
        INFO("unit " << shader_unit_name(kUnits[u]));
        const ShaderModel m = ramp_model(params_for(kUnits[u]));
        CHECK(m.dot(0, 0, 0, 0) == expected[u].nl);
        check_steps(m.steps(example_config(), ShaderPixelIn{}), expected[u]);
    }
}

TEST_CASE("shader: worked example off axis at 12/12 with a wrapping bump, every unit", "[golden]") {
    // The pixel: alpha_n = 4094, beta_n = 1, u = 35, v = 66; B = 5 reads texel
    // (u 3, v 2), entry 2 * 32 + 3 = 67 = (d_alpha +5, d_beta -3):
    //   alpha_p = (4094 + 5) mod 4096 = 3, beta_p = (1 - 3) mod 4096 = 4094.
    // L = (100, 3900), H = (400, 50).  Cosines (T[r] = round(4096 cos(2 pi r / 4096))):
    //   cos 3 = 4095 (4095.96, saturated), cos 100 = 4048, cos 400 = 3349,
    //   cos 103 = 4045, cos 3999 = T[97] = 4051, cos 194 = 3916, cos 403 = 3338,
    //   cos 3699 = 3360, cos 4044 = T[52] = 4083, cos 4094 = T[2] = 4095,
    //   sines: sin 3 = cos 3075 = 19, sin 4094 = cos 3070 = -13, sin 100 = cos 3172
    //   = 626, sin 3900 = cos 2876 = -1213, sin 400 = cos 3472 = 2359, sin 50 =
    //   cos 3122 = 314, cos 3900 = 3912, cos 50 = 4084.
    // Exact: N.L = 3872.82 / 4096, N.H = 3349.00 / 4096.
    //
    // UNIT 0, N.L: SUM1 = 103, SUM2 = 3999, SUM3 = 4094 - 3900 = 194:
    //   G2 = 4045, G1 = 4051, C = 3916; S = 8096, I = 8012, P = 64 865 152,
    //   D = P - 4045 * 8192 = 31 728 512, dot = (D + 4096) >> 13 = 3873.
    // UNIT 0, N.H: SUM1 = 403, SUM2 = 3699, SUM3 = 4044: G2 = 3338, G1 = 3360,
    //   C = 4083; S = 6698, I = 8179, P = 54 782 942, D = P - 3338 * 8192
    //   = 27 438 046, dot = 27 442 142 >> 13 = 3349.
    // UNIT 1, N.L: cX = 4048; e = 194 (q 0, r 194): j = (4048 * 3916 + 2048) >> 12
    //   = 15 854 016 >> 12 = 3870; K = -178; G = cos 3999 = 4051, cN = 4095;
    //   NX = (4095 * -178 + 4051 * 4096 + 2048) >> 12 = 15 866 034 >> 12 = 3873.
    // UNIT 1, N.H: cX = 3349; e = 4044 (q 3, r 972): j = J[1024 - 972 = 52]
    //   = (3349 * 4083 + 2048) >> 12 = 13 676 015 >> 12 = 3338, not negated;
    //   K = -11; G = cos 3699 = 3360; NX = (-45 045 + 13 762 560 + 2048) >> 12
    //   = 13 719 563 >> 12 = 3349.
    // UNIT 2: N = ((4095 * -13 + 2048) >> 12, 19, (4095 * 4095 + 2048) >> 12)
    //   = (floor(-12.50) = -13, 19, 4094);
    //   L = ((4048 * -1213 + 2048) >> 12, 626, (4048 * 3912 + 2048) >> 12)
    //     = (-1199, 626, 3866);  H = ((3349 * 314 + 2048) >> 12, 2359,
    //     (3349 * 4084 + 2048) >> 12) = (257, 2359, 3339);
    //   N.L = (15 587 + 11 894 + 15 827 404 + 2048) >> 12 = 15 856 933 >> 12 = 3871;
    //   N.H = (-3341 + 44 821 + 13 669 866 + 2048) >> 12 = 13 713 394 >> 12 = 3347.
    // Light, UNIT 0 and 1: d = 3873, h = 3349, i = 3349 >> 2 = 837,
    //   s = SPEC[837] = 837 >> 2 = 209, lum = 106 496 + 102 * 3873 = 501 542,
    //   ks s 2^C = 40 * 209 * 4096 = 34 242 560;
    //   t_r = 60 185 040 + 34 242 560 = 94 427 600 -> (t + 2^18) >> 19 = 180 (180.6),
    //   t_g = 50 154 200 + .. = 84 396 760 -> 161, t_b = 25 077 100 + .. = 59 319 660
    //   -> 113.
    // UNIT 2: d = 3871, h = 3347, i = 836, s = 209, lum = 106 496 + 394 842 = 501 338,
    //   t_r = 94 403 120 -> 180, t_g = 84 376 360 -> 161, t_b = 59 309 460 -> 113.
    const Expected expected[3] = {
        {3, 4094, 3873, 3349, 3873, 3349, 837, 209, 501542, 180, 161, 113},
        {3, 4094, 3873, 3349, 3873, 3349, 837, 209, 501542, 180, 161, 113},
        {3, 4094, 3871, 3347, 3871, 3347, 836, 209, 501338, 180, 161, 113},
    };
    ShaderConfig c = example_config();
    c.alpha_l = 100;
    c.beta_l = 3900;
    c.alpha_h = 400;
    c.beta_h = 50;
    ShaderPixelIn px;
    px.alpha_n = 4094;
    px.beta_n = 1;
    px.u = 35;
    px.v = 66;
    for (int u = 0; u < 3; ++u) {
        INFO("unit " << shader_unit_name(kUnits[u]));
        const ShaderParams p = params_for(kUnits[u]);
        std::vector<BumpEntry> bump(std::size_t{1} << (2 * p.bump_log2));
        bump[67] = BumpEntry{5, -3};
        const ShaderModel m = ramp_model(p, bump);
        const ShaderSteps st = m.steps(c, px);
        check_steps(st, expected[u]);
        CHECK(m.dot(3, 4094, 100, 3900) == expected[u].nl);
        CHECK(m.dot(3, 4094, 400, 50) == expected[u].nh);
        // The bits above A and above B are ignored.
        ShaderPixelIn high = px;
        high.alpha_n |= 0xF000U;
        high.beta_n |= 0x3000U;
        high.u |= 0xE0U;
        high.v |= 0x80U;
        check_steps(m.steps(c, high), expected[u]);
        CHECK(m.dot(3 | 0x1000U, 4094 | 0x8000U, 100 | 0x2000U, 3900) == expected[u].nl);
        // The background: the same dot products, the BACKGROUND colour out.
        ShaderPixelIn bg = px;
        bg.fg = false;
        Expected e = expected[u];
        e.r = 1;
        e.g = 2;
        e.b = 3;
        check_steps(m.steps(c, bg), e);
    }
}

TEST_CASE("shader: round half up at the ties of UNIT 1 and UNIT 2, at 12/12", "[golden]") {
    // UNIT 1, a tie in the RAM word: X = (40, 0), cX = cos 40 = 4088; T[901] =
    // 768 and 4088 * 768 = 3 139 584 = 766.5 * 4096, so J[901] = 767 (up).
    //   N = (0, 901): e = 901 (q 0): j = 767, K = 767 - 4088 = -3321, cN = 4095,
    //     G = cos(-40) = 4088: NX = (-13 599 495 + 16 744 448 + 2048) >> 12
    //     = 3 147 001 >> 12 = 768 (half down would give J = 766 and 767).
    //   N = (0, 2949): e = 2949 (q 2, r 901): j = -J[901] = -767 (negated after
    //     the rounding), K = -4855: NX = (-19 881 225 + 16 746 496) >> 12
    //     = -3 134 729 >> 12 = floor(-765.3) = -766 (j = -766 would give -765).
    // UNIT 1, a tie in NX: X = (28, 0), cX = 4092, N = (0, 683): e = 683,
    //   j = (4092 * T[683] + 2048) >> 12 = 2044, K = -2048; cN K = -8 386 560
    //   = -2047.5 * 4096: NX = (-8 386 560 + 4092 * 4096 + 2048) >> 12
    //   = 8 376 320 >> 12 = 2045 exactly (up from 2044.5).
    const ShaderModel m1 = ramp_model(params_for(ShaderUnit::ikedo));
    CHECK(m1.dot(0, 901, 40, 0) == 768);
    CHECK(m1.dot(0, 2949, 40, 0) == -766);
    CHECK(m1.dot(0, 683, 28, 0) == 2045);
    // UNIT 2, a tie in a component: N = (40, 123): cos 40 = 4088, sin 123 =
    //   cos 3195 = T[901] = 768: x = (3 139 584 + 2048) >> 12 = 767 (up from
    //   766.5); y = sin 40 = 251, z = (4088 * 4023 + 2048) >> 12 = 4015.
    //   X = (0, 1024): x = (4095 * 4095 + 2048) >> 12 = 4094, y = 0, z = 0:
    //   NX = (767 * 4094 + 2048) >> 12 = 3 142 146 >> 12 = 767 (766 from x = 766).
    // UNIT 2, a tie in the sum: N = (0, 471): sin 471 = cos 3543 = T[553] = 2709,
    //   cos 471 = 3073: N = (2708, 0, 3072); X = (0, 0) = (0, 0, 4094):
    //   NX = (3072 * 4094 + 2048) >> 12 = 12 578 816 >> 12 = 3071 (3070.5 up).
    const ShaderModel m2 = ramp_model(params_for(ShaderUnit::cartesian));
    CHECK(m2.dot(40, 123, 0, 1024) == 767);
    CHECK(m2.dot(0, 471, 0, 0) == 3071);
}

// ---------------------------------------------------------------- accuracy of the units

TEST_CASE("shader: each unit's dot product against the exact one, 10^5 random at 12/12",
          "[golden]") {
    // The exact dot product of the quantized angles (ExactTable: eq. (5) from
    // std::cos of every code, within 1e-15 of the Cartesian form).  Bounds:
    // UNIT 0 is within 2 LSB (docs/accuracy.md); UNIT 1 and 2 measured here
    // and at 8/8 exhaustively (below), asserted with a small margin.
    const std::uint64_t seed = tb::test_seed(20240613);
    INFO("seed " << seed);
    // UNIT 1's bound is exhaustive (every alpha_x, every N, beta_x = 0: all of
    // its inputs, run once): 4.390 LSB at N = (1954, 2048), X = (1, 0), rms
    // 0.601.  UNIT 2's is measured: 3 10^8 random inputs, worst 4.021.
    const double worst_bound[3] = {2.0, 4.39, 4.1};
    const double rms_bound[3] = {0.42, 0.62, 0.60};
    const Widths w{12, 12};
    const ExactTable exact(w);
    for (int u = 0; u < 3; ++u) {
        INFO("unit " << shader_unit_name(kUnits[u]));
        const ShaderModel m = ramp_model(params_for(kUnits[u]));
        std::mt19937_64 rng(seed);
        Stats s;
        for (int i = 0; i < 100000; ++i) {
            const std::uint64_t r = rng();
            const AngleVector v{static_cast<std::uint32_t>(r & 4095U),
                                static_cast<std::uint32_t>((r >> 12) & 4095U),
                                static_cast<std::uint32_t>((r >> 24) & 4095U),
                                static_cast<std::uint32_t>((r >> 36) & 4095U)};
            const std::int32_t nx = m.dot(v.alpha_n, v.beta_n, v.alpha_l, v.beta_l);
            s.add(nx - 4096.0 * exact.dot(v), nx);
        }
        print_bound(std::string("UNIT ") + shader_unit_name(kUnits[u]) + " 12/12 random", s);
        CHECK(s.worst <= worst_bound[u] + 1e-9);
        CHECK(s.rms() <= rms_bound[u]);
        CHECK(s.lo >= -(1 << 13));  // C + 2 bits signed
        CHECK(s.hi < (1 << 13));
    }
    // UNIT 1's worst input: cX = cos 1 = 4095; e = 2048 (q 2, r 0): j = -J[0]
    //   = -4094, K = -8189; G = cos 1953 = -4053, cN = cos 1954 = -4053:
    //   NX = (33 190 017 - 16 601 088 + 2048) >> 12 = 16 590 977 >> 12 = 4050,
    //   against the exact 4054.39.
    const ShaderModel m1 = ramp_model(params_for(ShaderUnit::ikedo));
    CHECK(m1.dot(1954, 2048, 1, 0) == 4050);
    CHECK(4096.0 * exact.dot(AngleVector{1954, 2048, 1, 0}) == Approx(4054.3899).margin(1e-4));
}

TEST_CASE("shader: each unit's dot product against the exact one, every N at 8/8", "[golden]") {
    // UNIT 0 and 1 see beta only as beta_p - beta_x: every alpha_x with
    // beta_x = 0 and every N is every input.  UNIT 2 rounds each vector's
    // components, so beta_x matters: every alpha_x with five beta_x.  The
    // whole 2^32 of UNIT 2 (run once, 2 min): worst 4.044 LSB at N = (1, 39),
    // X = (1, 25), rms 0.630; beta_x = 25 is among the five.
    const Widths w{8, 8};
    const ExactTable exact(w);
    const double worst_bound[3] = {2.0, 4.04, 4.05};
    const double rms_bound[3] = {0.44, 0.65, 0.71};
    for (int u = 0; u < 3; ++u) {
        INFO("unit " << shader_unit_name(kUnits[u]));
        const ShaderModel m = ramp_model(params_for(kUnits[u], 8, 8));
        const std::vector<std::uint32_t> betas =
            kUnits[u] == ShaderUnit::cartesian ? std::vector<std::uint32_t>{0, 25, 64, 100, 200}
                                               : std::vector<std::uint32_t>{0};
        Stats s;
        for (std::uint32_t bx : betas) {
            for (std::uint32_t ax = 0; ax < 256; ++ax) {
                for (std::uint32_t an = 0; an < 256; ++an) {
                    for (std::uint32_t bn = 0; bn < 256; ++bn) {
                        const std::int32_t nx = m.dot(an, bn, ax, bx);
                        s.add(nx - 256.0 * exact.dot(AngleVector{an, bn, ax, bx}), nx);
                    }
                }
            }
        }
        print_bound(std::string("UNIT ") + shader_unit_name(kUnits[u]) + " 8/8 exhaustive", s);
        CHECK(s.worst <= worst_bound[u] + 1e-9);
        CHECK(s.rms() <= rms_bound[u]);
        CHECK(s.lo >= -(1 << 9));
        CHECK(s.hi < (1 << 9));
        // UNIT 0's 2 LSB is attained (the equator, formats.md); the other two
        // are worse than it, by their extra roundings.
        CHECK(s.worst >= (kUnits[u] == ShaderUnit::paper7 ? 2.0 - 1e-9 : 4.0 - 1e-9));
    }
}

// ---------------------------------------------------------------- whole pixels

TEST_CASE("shader: pixels against the double-precision Blinn at 12/12, every unit", "[golden]") {
    // Random pixels, lights, half vectors, colours and weights (any byte),
    // the dimple bump at 20 codes a unit of slope, Blinn tables of n = 1 and
    // n = 16.  Away from the terminator (|exact N.L| > 4.5 LSB, beyond any
    // unit's error, 4.39) the shader is within a few levels; at it, the shader and
    // the reference may disagree on N.L > 0, and then differ by the
    // specular term, plus at most the rounding.
    const std::uint64_t seed = tb::test_seed(77);
    INFO("seed " << seed);
    const double away_bound[2] = {2.0, 3.5};  // n = 1, n = 16
    const double exps[2] = {1.0, 16.0};
    for (int u = 0; u < 3; ++u) {
        for (int k = 0; k < 2; ++k) {
            const double n = exps[k];
            INFO("unit " << shader_unit_name(kUnits[u]) << ", n = " << n);
            const ShaderParams p = params_for(kUnits[u]);
            const std::vector<BumpEntry> bump = dimple_bump_table(p, 20.0);
            const std::vector<std::uint8_t> spec = blinn_spec_bank(p.spec_a, n);
            const ShaderModel m(p, bump, spec, spec);
            std::mt19937_64 rng(seed);
            double away = 0, near_excess = -1e9;
            int near = 0;
            for (int i = 0; i < 100000; ++i) {
                const std::uint64_t a = rng(), b = rng(), e = rng();
                ShaderConfig c;
                c.alpha_l = a & 4095U;
                c.beta_l = (a >> 16) & 4095U;
                c.alpha_h = (a >> 32) & 4095U;
                c.beta_h = (a >> 48) & 4095U;
                c.base_r = static_cast<std::uint8_t>(b);
                c.base_g = static_cast<std::uint8_t>(b >> 8);
                c.base_b = static_cast<std::uint8_t>(b >> 16);
                c.ka = static_cast<std::uint8_t>(b >> 24);
                c.kd = static_cast<std::uint8_t>(b >> 32);
                c.ks = static_cast<std::uint8_t>(b >> 40);
                ShaderPixelIn px;
                px.alpha_n = e & 4095U;
                px.beta_n = (e >> 16) & 4095U;
                px.u = (e >> 32) & 255U;
                px.v = (e >> 40) & 255U;
                const ShaderSteps st = m.steps(c, px);
                const RgbDouble ref = blinn_reference(p, c, px, bump, n);
                const double diff =
                    std::max({std::fabs(st.out.r - ref.r), std::fabs(st.out.g - ref.g),
                              std::fabs(st.out.b - ref.b)});
                const Vec3 nv = polar_to_cartesian(code_to_radians(p.widths, st.alpha_p),
                                                   code_to_radians(p.widths, st.beta_p));
                const Vec3 lv = polar_to_cartesian(code_to_radians(p.widths, c.alpha_l),
                                                   code_to_radians(p.widths, c.beta_l));
                const Vec3 hv = polar_to_cartesian(code_to_radians(p.widths, c.alpha_h),
                                                   code_to_radians(p.widths, c.beta_h));
                const double nl = nv.x * lv.x + nv.y * lv.y + nv.z * lv.z;
                const double nh = nv.x * hv.x + nv.y * hv.y + nv.z * hv.z;
                if (std::fabs(nl) * 4096.0 > 4.5) {
                    away = std::max(away, diff);
                } else {
                    ++near;
                    const double spec_term = c.ks * 255.0 * std::pow(std::max(0.0, nh), n) / 128.0;
                    near_excess = std::max(near_excess, diff - spec_term);
                }
            }
            std::cout << "shader bound: pixel vs blinn_reference, UNIT "
                      << shader_unit_name(kUnits[u]) << " 12/12 n = " << n << ": worst " << away
                      << " levels away from the terminator; " << near
                      << " pixels at it, worst (difference - specular term) " << near_excess
                      << "\n";
            CHECK(away <= away_bound[k]);
            CHECK(near_excess <= 1.0);
            CHECK(near > 0);
        }
    }
    // The reference itself: background, and a hand value.  N = L = H = (0, 0),
    // base 100, ka 26, kd 102, ks 40, n = 2: 100 * 128 / 128 + 40 * 255 / 128
    // = 179.6875 levels.
    const ShaderParams p = params_for(ShaderUnit::paper7);
    const std::vector<BumpEntry> flat(std::size_t{1} << (2 * p.bump_log2));
    ShaderConfig c = example_config();
    c.base_r = c.base_g = c.base_b = 100;
    ShaderPixelIn px;
    CHECK(blinn_reference(p, c, px, flat, 2.0).r == Approx(179.6875).margin(1e-9));
    px.fg = false;
    const RgbDouble bg = blinn_reference(p, c, px, flat, 2.0);
    CHECK((bg.r == 1.0 && bg.g == 2.0 && bg.b == 3.0));
}

// ---------------------------------------------------------------- clamps and saturation

TEST_CASE("shader: clamps, saturation at 255, no highlight behind the surface, background",
          "[golden]") {
    const ShaderParams p = params_for(ShaderUnit::paper7);
    ShaderModel m = ramp_model(p);
    ShaderConfig c = example_config();

    SECTION("ka = kd = 255 with the brightest base saturates at 255") {
        c.base_r = c.base_g = c.base_b = 255;
        c.ka = c.kd = 255;
        c.ks = 0;
        // lum = 255 * 4096 + 255 * 4096 = 2 088 960; t = 255 * lum = 532 684 800;
        // (t + 2^18) >> 19 = 1016 -> 255.
        const ShaderSteps st = m.lighting(c, 4096, 0, true);
        CHECK(st.lum == 2088960U);
        CHECK(st.out == (Rgb{255, 255, 255}));
        // Through a whole pixel: N = L = (0, 0), NL = 4094: still 255.
        CHECK(m.shade(c, ShaderPixelIn{}) == (Rgb{255, 255, 255}));
        // ks = 255 with s = 255 alone: 255 * 255 * 4096 = 266 342 400 -> 508 -> 255.
        c.ka = c.kd = 0;
        c.ks = 255;
        c.base_r = c.base_g = c.base_b = 0;
        CHECK(m.lighting(c, 1, 4095, true).out == (Rgb{255, 255, 255}));
    }
    SECTION("the clamps of NL and NH") {
        ShaderSteps st = m.lighting(c, -5, -7, true);
        CHECK((st.d == 0 && st.h == 0 && st.spec_index == 0 && st.s == 0));
        st = m.lighting(c, 4096 + 300, 4096 + 9, true);  // above 1: clamped to 2^C
        CHECK((st.d == 4096 && st.h == 4096));
        CHECK(st.lum == 26U * 4096U + 102U * 4096U);
    }
    SECTION("the spec index: h = 2^C maps to 2^S - 1, and the bins") {
        CHECK(m.lighting(c, 100, 4096, true).spec_index == 1023);  // 4096 >> 2 = 1024 -> 1023
        CHECK(m.lighting(c, 100, 4095, true).spec_index == 1023);
        CHECK(m.lighting(c, 100, 4092, true).spec_index == 1023);
        CHECK(m.lighting(c, 100, 4091, true).spec_index == 1022);
        CHECK(m.lighting(c, 100, 3, true).spec_index == 0);
        CHECK(m.lighting(c, 100, 4, true).spec_index == 1);
        ShaderParams p4 = p;
        p4.spec_a = 4;  // i = min(h >> 8, 15)
        const ShaderModel m4 = ramp_model(p4);
        CHECK(m4.lighting(c, 100, 4096, true).spec_index == 15);
        CHECK(m4.lighting(c, 100, 4095, true).spec_index == 15);
        CHECK(m4.lighting(c, 100, 3839, true).spec_index == 14);
        CHECK(m4.lighting(c, 100, 255, true).spec_index == 0);
        CHECK(m4.lighting(c, 100, 256, true).spec_index == 1);
        // UNIT 2 reaches past 2^C on real inputs: N = (1935, 2790), H = (1936, 2787).
        //   N: cos a = -4035, sin a = cos 911 = 706, cos b = -1717, sin b = cos 1766
        //     = -3719; x = (15 006 165 + 2048) >> 12 = 3664, y = 706,
        //     z = (6 928 095 + 2048) >> 12 = 1691.
        //   H: -4036, 700, -1734, -3711; x = (14 977 596 + 2048) >> 12 = 3657, y = 700,
        //     z = (6 998 424 + 2048) >> 12 = 1709.
        //   NH = (13 399 248 + 494 200 + 2 889 919 + 2048) >> 12 = 16 785 415 >> 12
        //      = 4098 (exact 4095.95): h = 4096, i = min(1024, 1023) = 1023.
        const ShaderModel mc = ramp_model(params_for(ShaderUnit::cartesian));
        ShaderConfig ch = c;
        ch.alpha_h = 1936;
        ch.beta_h = 2787;
        ShaderPixelIn px;
        px.alpha_n = 1935;
        px.beta_n = 2790;
        const ShaderSteps st = mc.steps(ch, px);
        CHECK(st.nh == 4098);
        CHECK(st.h == 4096);
        CHECK(st.spec_index == 1023);
    }
    SECTION("NL <= 0 gives no highlight, whatever NH") {
        // N = H = (0, 0), L = (0, 2048) behind it: NL = -4094, NH = 4094;
        // d = 0, i = 1023 but s = 0: lum = 26 * 4096 = 106 496,
        // t_r = 120 * 106 496 = 12 779 520 -> (t + 2^18) >> 19 = 24.
        c.beta_l = 2048;
        const ShaderSteps st = m.steps(c, ShaderPixelIn{});
        CHECK(st.nl == -4094);
        CHECK(st.nh == 4094);
        CHECK((st.d == 0 && st.spec_index == 1023 && st.s == 0));
        CHECK(st.out == (Rgb{24, 20, 10}));  // 20.31, 10.16
        // NL = 0 exactly: still none; NL = 1: the table's word.
        CHECK(m.lighting(c, 0, 4000, true).s == 0);
        CHECK(m.lighting(c, 1, 4000, true).s == 250);  // SPEC[1000] = 1000 >> 2
    }
    SECTION("rounding half up: t = 2^(C+6) gives 1") {
        c.base_r = 1;
        c.kd = 0;
        c.ks = 0;
        c.ka = 64;  // t = 64 * 4096 = 2^18, exactly half a level
        CHECK(m.lighting(c, 0, 0, true).out.r == 1);
        c.ka = 63;
        CHECK(m.lighting(c, 0, 0, true).out.r == 0);
    }
    SECTION("the specular bank: SPEC_BANK selects, bit 0 only, and the host's writes") {
        c.spec_bank = 1;
        CHECK(m.lighting(c, 1, 4000, true).s == 5);  // 255 - 250
        c.spec_bank = 2;                             // bit 0 only
        CHECK(m.lighting(c, 1, 4000, true).s == 250);
        m.write_spec(0, 1000, 17);
        CHECK(m.lighting(c, 1, 4000, true).s == 17);
        CHECK(m.spec_bank(0)[1000] == 17);
        CHECK_THROWS_AS(m.write_spec(2, 0, 0), std::out_of_range);
        CHECK_THROWS_AS(m.write_spec(0, 1024, 0), std::out_of_range);
        CHECK_THROWS_AS(m.spec_bank(-1), std::out_of_range);
    }
    SECTION("fg = 0 gives the background, whatever the light") {
        c.bg_r = 9;
        c.bg_g = 8;
        c.bg_b = 7;
        ShaderPixelIn px;
        px.fg = false;
        const ShaderSteps st = m.steps(c, px);
        CHECK(st.out == (Rgb{9, 8, 7}));
        CHECK(st.nl == 4094);  // computed and dropped
        CHECK(m.lighting(c, 4096, 4096, false).out == (Rgb{9, 8, 7}));
    }
}

TEST_CASE("shader: PIXEL_LH takes L and H from the pixel, not the registers", "[golden]") {
    for (ShaderUnit unit : {ShaderUnit::paper7, ShaderUnit::cartesian}) {
        INFO("unit " << shader_unit_name(unit));
        ShaderParams own = params_for(unit);
        own.pixel_lh = true;
        const ShaderModel m_own = ramp_model(own);
        const ShaderModel m_reg = ramp_model(params_for(unit));
        std::mt19937_64 rng(5);
        for (int i = 0; i < 2000; ++i) {
            const std::uint64_t a = rng(), b = rng();
            ShaderPixelIn px;
            px.alpha_n = a & 4095U;
            px.beta_n = (a >> 12) & 4095U;
            px.alpha_l = (a >> 24) & 4095U;
            px.beta_l = (a >> 36) & 4095U;
            px.alpha_h = b & 4095U;
            px.beta_h = (b >> 12) & 4095U;
            ShaderConfig regs = example_config();
            regs.alpha_l = (b >> 24) & 4095U;  // ignored by m_own
            regs.beta_l = (b >> 36) & 4095U;
            ShaderConfig same = regs;
            same.alpha_l = px.alpha_l;
            same.beta_l = px.beta_l;
            same.alpha_h = px.alpha_h;
            same.beta_h = px.beta_h;
            const ShaderSteps got = m_own.steps(regs, px);
            const ShaderSteps want = m_reg.steps(same, px);
            REQUIRE(got.nl == want.nl);
            REQUIRE(got.nh == want.nh);
            REQUIRE(got.out == want.out);
        }
    }
}

// ---------------------------------------------------------------- words and registers

TEST_CASE("shader: s_axis_tdata bit positions, the 64-bit split with PIXEL_LH", "[golden]") {
    ShaderParams p = params_for(ShaderUnit::paper7);
    ShaderPixelIn px;
    px.alpha_n = 0x0ABC;
    px.beta_n = 0x0123;
    px.u = 0x45;
    px.v = 0x67;
    px.fg = true;
    px.alpha_l = 0x0F1E;
    px.beta_l = 0x0D2C;
    px.alpha_h = 0x0B3A;
    px.beta_h = 0x0948;
    // [15:0] alpha_n, [31:16] beta_n, [39:32] u, [47:40] v, [48] fg.
    CHECK(pack_tdata(p, px) == 0x0001'6745'0123'0ABCULL);
    CHECK(pack_tdata_high(p, px) == 0);  // no L and H in the word without PIXEL_LH
    px.fg = false;
    CHECK(pack_tdata(p, px) == 0x0000'6745'0123'0ABCULL);
    px.fg = true;
    p.pixel_lh = true;
    // [71:56] alpha_l: its bits [7:0] (0x1E) at [63:56], its bits [15:8] (0x0F)
    // at [71:64] = bits [7:0] of the high word; [87:72] beta_l, [103:88]
    // alpha_h, [119:104] beta_h at bits [23:8], [39:24], [55:40] of it.
    CHECK(pack_tdata(p, px) == 0x1E01'6745'0123'0ABCULL);
    CHECK(pack_tdata_high(p, px) == 0x0009'480B'3A0D'2C0FULL);

    // Round trip of every field, read back from the 120-bit word by the
    // table's bit ranges.
    __extension__ typedef unsigned __int128 Word;
    auto field = [](Word w, int hi, int lo) {
        return static_cast<std::uint32_t>((w >> lo) & ((Word{1} << (hi - lo + 1)) - 1));
    };
    std::mt19937_64 rng(3);
    for (int i = 0; i < 1000; ++i) {
        const std::uint64_t a = rng(), b = rng();
        ShaderPixelIn q;
        q.alpha_n = a & 0xFFFFU;
        q.beta_n = (a >> 16) & 0xFFFFU;
        q.u = (a >> 32) & 0xFFU;
        q.v = (a >> 40) & 0xFFU;
        q.fg = ((a >> 48) & 1U) != 0;
        q.alpha_l = b & 0xFFFFU;
        q.beta_l = (b >> 16) & 0xFFFFU;
        q.alpha_h = (b >> 32) & 0xFFFFU;
        q.beta_h = (b >> 48) & 0xFFFFU;
        const Word w = Word{pack_tdata(p, q)} | (Word{pack_tdata_high(p, q)} << 64);
        REQUIRE(field(w, 15, 0) == q.alpha_n);
        REQUIRE(field(w, 31, 16) == q.beta_n);
        REQUIRE(field(w, 39, 32) == q.u);
        REQUIRE(field(w, 47, 40) == q.v);
        REQUIRE((field(w, 48, 48) != 0) == q.fg);
        REQUIRE(field(w, 55, 49) == 0);
        REQUIRE(field(w, 71, 56) == q.alpha_l);
        REQUIRE(field(w, 87, 72) == q.beta_l);
        REQUIRE(field(w, 103, 88) == q.alpha_h);
        REQUIRE(field(w, 119, 104) == q.beta_h);
        REQUIRE(field(w, 127, 120) == 0);
    }
}

TEST_CASE("shader: m_axis_tdata, the registers, INFO and the table addresses", "[golden]") {
    // [7:0] green, [15:8] blue, [23:16] red.
    CHECK(pack_rgb(Rgb{0x11, 0x22, 0x33}) == 0x113322U);
    const Rgb back = unpack_rgb(0xFF113322U);  // bits above 23 ignored
    CHECK(back == (Rgb{0x11, 0x22, 0x33}));
    for (std::uint32_t v = 0; v < (1U << 24); v += 0x10101U * 7U + 1U) {
        REQUIRE(pack_rgb(unpack_rgb(v)) == v);
    }

    ShaderParams p = params_for(ShaderUnit::paper7);
    // INFO: [7:0] A, [15:8] C, [17:16] UNIT, [18] PIXEL_LH, [23:20] S, [27:24] B.
    CHECK(shader_reg::info_word(p) == 0x05A0'0C0CU);  // 12, 12, 0, 0, 10, 5
    ShaderParams q = params_for(ShaderUnit::cartesian, 8, 10);
    q.pixel_lh = true;
    q.spec_a = 6;
    q.bump_log2 = 3;
    CHECK(shader_reg::info_word(q) == 0x0366'0A08U);
    q.pixel_lh = false;
    q.unit = ShaderUnit::ikedo;
    CHECK(shader_reg::info_word(q) == 0x0361'0A08U);

    // SPEC[bank][i] at 0x2000 + 4 (bank 2^S + i).
    CHECK(shader_reg::spec_address(p, 0, 0) == 0x2000U);
    CHECK(shader_reg::spec_address(p, 0, 1023) == 0x2FFCU);
    CHECK(shader_reg::spec_address(p, 1, 5) == 0x3014U);
    CHECK(shader_reg::spec_address(q, 1, 0) == 0x2100U);  // S = 6: 64 words a bank
    CHECK_THROWS_AS(shader_reg::spec_address(p, 2, 0), std::out_of_range);
    CHECK_THROWS_AS(shader_reg::spec_address(p, 0, 1024), std::out_of_range);

    ShaderConfig c;
    c.alpha_l = 0xF123;  // bits above A = 12 dropped
    c.beta_l = 0x0456;
    c.alpha_h = 0x0789;
    c.beta_h = 0x0ABC;
    c.base_r = 1;
    c.base_g = 2;
    c.base_b = 3;
    c.ka = 4;
    c.kd = 5;
    c.ks = 6;
    c.bg_r = 7;
    c.bg_g = 8;
    c.bg_b = 9;
    c.spec_bank = 1;
    const std::vector<shader_reg::Write> writes = shader_reg::writes_for(p, c);
    const std::vector<std::pair<std::uint32_t, std::uint32_t>> want = {
        {0x04, 0x0456'0123}, {0x08, 0x0ABC'0789}, {0x0C, 0x0003'0201},
        {0x10, 0x0006'0504}, {0x14, 0x0009'0807}, {0x18, 0x0000'0001}};
    REQUIRE(writes.size() == want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
        CHECK(writes[i].address == want[i].first);
        CHECK(writes[i].data == want[i].second);
    }
    c.spec_bank = 2;  // SPEC_BANK holds bit 0 alone
    CHECK(shader_reg::writes_for(p, c).back().data == 0);
    // The reset values of the register table.
    const ShaderConfig reset;
    CHECK((reset.base_r == 0xC0 && reset.base_g == 0xC0 && reset.base_b == 0xC0));
    CHECK((reset.ka == 26 && reset.kd == 102 && reset.ks == 128));
    CHECK((reset.bg_r == 0 && reset.alpha_l == 0 && reset.spec_bank == 0));
}

// ---------------------------------------------------------------- parameters

TEST_CASE("shader: validate() refuses each parameter out of range, naming it", "[golden]") {
    const ShaderParams good = params_for(ShaderUnit::paper7);
    CHECK_NOTHROW(good.validate());
    struct Bad {
        ShaderParams p;
        const char* message;
    };
    std::vector<Bad> bad;
    auto with = [&](auto change, const char* message) {
        ShaderParams p = good;
        change(p);
        bad.push_back({p, message});
    };
    with([](ShaderParams& p) { p.widths.angle_w = 3; }, "ANGLE_W (A) must be in [4, 16], got 3");
    with([](ShaderParams& p) { p.widths.angle_w = 17; }, "ANGLE_W (A) must be in [4, 16], got 17");
    with([](ShaderParams& p) { p.widths.cos_w = 7; }, "COS_W (C) must be in [8, 16], got 7");
    with([](ShaderParams& p) { p.widths.cos_w = 17; }, "COS_W (C) must be in [8, 16], got 17");
    with([](ShaderParams& p) { p.bump_log2 = 0; }, "BUMP_LOG2 (B) must be in [1, 8], got 0");
    with([](ShaderParams& p) { p.bump_log2 = 9; }, "BUMP_LOG2 (B) must be in [1, 8], got 9");
    with([](ShaderParams& p) { p.pert_w = 1; },
         "PERT_W (P) must be in [2, ANGLE_W] = [2, 12], got 1");
    with([](ShaderParams& p) { p.pert_w = 13; },
         "PERT_W (P) must be in [2, ANGLE_W] = [2, 12], got 13");
    with([](ShaderParams& p) { p.spec_a = 3; },
         "SPEC_A (S) must be in [4, min(10, COS_W)] = [4, 10], got 3");
    with([](ShaderParams& p) { p.spec_a = 11; },
         "SPEC_A (S) must be in [4, min(10, COS_W)] = [4, 10], got 11");
    with(
        [](ShaderParams& p) {
            p.widths.cos_w = 8;
            p.spec_a = 9;
        },
        "SPEC_A (S) must be in [4, min(10, COS_W)] = [4, 8], got 9");
    with([](ShaderParams& p) { p.unit = static_cast<ShaderUnit>(3); }, "UNIT must be in [0, 2]");
    with(
        [](ShaderParams& p) {
            p.unit = ShaderUnit::ikedo;
            p.pixel_lh = true;
        },
        "PIXEL_LH = 1 is not available with UNIT 1 (ikedo)");
    for (const Bad& b : bad) {
        INFO(b.message);
        CHECK_THROWS_WITH(b.p.validate(), Catch::Contains(b.message));
        CHECK_THROWS_AS(b.p.validate(), std::invalid_argument);
    }
    // The edges are valid.
    ShaderParams edge = good;
    edge.widths = Widths{4, 8};
    edge.pert_w = 4;
    edge.spec_a = 8;
    edge.bump_log2 = 1;
    CHECK_NOTHROW(edge.validate());
    edge.widths = Widths{16, 16};
    edge.pert_w = 16;
    edge.spec_a = 10;
    edge.bump_log2 = 8;
    edge.pixel_lh = true;
    edge.unit = ShaderUnit::cartesian;
    CHECK_NOTHROW(edge.validate());

    // The unit's names.
    CHECK(shader_unit_from_name("ikedo") == ShaderUnit::ikedo);
    CHECK(std::string(shader_unit_name(ShaderUnit::cartesian)) == "cartesian");
    CHECK_THROWS_WITH(shader_unit_from_name("cart"),
                      Catch::Contains("unknown shader unit 'cart' (paper7, ikedo or cartesian)"));

    // The model's tables: sizes and ranges.
    const std::vector<BumpEntry> bump(1024);
    const std::vector<std::uint8_t> spec(1024);
    CHECK_THROWS_WITH(ShaderModel(good, std::vector<BumpEntry>(1023), spec, spec),
                      Catch::Contains("2^(2 BUMP_LOG2) = 1024 entries, got 1023"));
    CHECK_THROWS_WITH(
        ShaderModel(good, bump, spec, std::vector<std::uint8_t>(512)),
        Catch::Contains("specular bank 1 must have 2^SPEC_A = 1024 entries, got 512"));
    std::vector<BumpEntry> wide = bump;
    wide[7] = BumpEntry{128, 0};  // P = 8: -128 .. 127
    CHECK_THROWS_WITH(ShaderModel(good, wide, spec, spec),
                      Catch::Contains("bump entry 7: (d_alpha, d_beta) = (128, 0) does not fit "
                                      "PERT_W = 8 bits"));
    CHECK_THROWS_AS(ShaderModel(bad[0].p, bump, spec, spec), std::invalid_argument);
}

// ---------------------------------------------------------------- tables and files

TEST_CASE("shader: the Blinn table and the dimple bump, by hand", "[golden]") {
    // n = 1, S = 4: floor(255 (i + 1/2) / 16 + 1/2): 7.97 -> 8, 23.9 -> 24, ...
    const std::vector<std::uint8_t> lin = blinn_spec_bank(4, 1.0);
    const std::vector<std::uint8_t> lin_want = {8,   24,  40,  56,  72,  88,  104, 120,
                                                135, 151, 167, 183, 199, 215, 231, 247};
    CHECK(lin == lin_want);
    // n = 2, S = 4: 255 (1/32)^2 = 0.249 -> 0, ..., 255 (31/32)^2 = 239.3 -> 239.
    const std::vector<std::uint8_t> sq_want = {0,  2,  6,   12,  20,  30,  42,  56,
                                               72, 90, 110, 132, 156, 182, 209, 239};
    CHECK(blinn_spec_bank(4, 2.0) == sq_want);
    // n = 16, S = 10: 255 (1023.5 / 1024)^16 = 253.02 -> 253; (1000.5/1024)^16 -> 175.88 -> 176.
    const std::vector<std::uint8_t> b16 = blinn_spec_bank(10, 16.0);
    CHECK((b16.size() == 1024 && b16[1023] == 253 && b16[1000] == 176 && b16[0] == 0));
    // n = 0: 255 everywhere (min(255, ...) never needed past it).
    for (std::uint8_t v : blinn_spec_bank(5, 0.0)) REQUIRE(v == 255);
    CHECK_THROWS_AS(blinn_spec_bank(3, 1.0), std::invalid_argument);
    CHECK_THROWS_AS(blinn_spec_bank(11, 1.0), std::invalid_argument);
    CHECK_THROWS_AS(blinn_spec_bank(10, std::nan("")), std::invalid_argument);

    // B = 3: texel centres at 4 pi u = (iu + 1/2) pi / 2, every sine and cosine
    // +-sqrt(2)/2, so dh/du = 2 pi cos(4 pi u) sin(4 pi v) = +-pi, and
    // dh/dv = 2 pi sin(4 pi u) cos(4 pi v) = +-pi.  Strength 10: round(+-31.4) = +-31.
    ShaderParams p = params_for(ShaderUnit::paper7);
    p.bump_log2 = 3;
    const std::vector<BumpEntry> t = dimple_bump_table(p, 10.0);
    REQUIRE(t.size() == 64);
    // (iu 0, iv 0): cos, sin at pi/4 both +: d_beta = +31, d_alpha = +31.
    CHECK((t[0].d_alpha == 31 && t[0].d_beta == 31));
    // (iu 1, iv 0): 3 pi / 4: cos -, sin +; dh/du = -pi, dh/dv = +pi.
    CHECK((t[1].d_alpha == 31 && t[1].d_beta == -31));
    // (iu 0, iv 1): dh/du = 2 pi cos(pi/4) sin(3pi/4) = +pi, dh/dv = 2 pi sin(pi/4) cos(3pi/4) =
    // -pi.
    CHECK((t[8].d_alpha == -31 && t[8].d_beta == 31));
    // (iu 2, iv 3): 5 pi/4 (cos -, sin -), 7 pi/4 (cos +, sin -):
    // dh/du = 2 pi (-)(-) = +pi, dh/dv = 2 pi (-)(+) = -pi.
    CHECK((t[3 * 8 + 2].d_alpha == -31 && t[3 * 8 + 2].d_beta == 31));
    // Saturation at P = 8 bits: 100 pi = 314 -> 127, -314 -> -128.
    const std::vector<BumpEntry> s = dimple_bump_table(p, 100.0);
    CHECK((s[1].d_alpha == 127 && s[1].d_beta == -128));
    // B = 2: every centre sits on a crest or a trough: all slopes 0.
    p.bump_log2 = 2;
    for (const BumpEntry& e : dimple_bump_table(p, 50.0)) {
        REQUIRE((e.d_alpha == 0 && e.d_beta == 0));
    }

    // {d_beta, d_alpha}, P bits each, d_alpha low; unpacking sign-extends.
    p.pert_w = 8;
    CHECK(pack_bump(p, BumpEntry{31, -31}) == 0xE11FU);
    CHECK(pack_bump(p, BumpEntry{-128, 127}) == 0x7F80U);
    p.pert_w = 5;
    CHECK(pack_bump(p, BumpEntry{-1, 15}) == ((15U << 5) | 31U));
    CHECK_THROWS_AS(pack_bump(p, BumpEntry{16, 0}), std::invalid_argument);
    for (int pw : {2, 5, 8, 12}) {
        p.pert_w = pw;
        for (std::int32_t a = -(1 << (pw - 1)); a < (1 << (pw - 1)); a += std::max(1, pw - 3)) {
            for (std::int32_t b = -(1 << (pw - 1)); b < (1 << (pw - 1)); b += pw) {
                const BumpEntry e = unpack_bump(p, pack_bump(p, BumpEntry{a, b}));
                REQUIRE((e.d_alpha == a && e.d_beta == b));
            }
        }
    }
}

TEST_CASE("shader: the spec and bump hex files read back equal, through the output layer",
          "[golden]") {
    tb::TempDir dir;
    REQUIRE(!dir.path.empty());
    auto lines = [](const std::string& text) {
        std::vector<std::string> out;
        std::istringstream in(text);
        for (std::string l; std::getline(in, l);) out.push_back(l);
        return out;
    };

    const std::vector<std::uint8_t> b0 = blinn_spec_bank(10, 16.0), b1 = ramp(10, true);
    write_spec_hex(dir / "spec.hex", b0, b1);
    const std::vector<std::string> spec = lines(tb::read_file(dir / "spec.hex"));
    REQUIRE(spec.size() == 2048);  // 2 2^S words, bank 0 first
    for (std::size_t i = 0; i < 2048; ++i) {
        const std::uint8_t want = i < 1024 ? b0[i] : b1[i - 1024];
        REQUIRE(spec[i].size() == 2);
        REQUIRE(std::stoul(spec[i], nullptr, 16) == want);
    }
    CHECK(spec[1023] == "fd");  // 253
    CHECK(spec[1024] == "ff");

    ShaderParams p = params_for(ShaderUnit::paper7);
    const std::vector<BumpEntry> bump = dimple_bump_table(p, 20.0);
    write_bump_hex(dir / "bump.hex", p, bump);
    const std::vector<std::string> words = lines(tb::read_file(dir / "bump.hex"));
    REQUIRE(words.size() == 1024);  // 2^(2B)
    for (std::size_t i = 0; i < words.size(); ++i) {
        REQUIRE(words[i].size() == 4);  // 2P = 16 bits
        const BumpEntry e =
            unpack_bump(p, static_cast<std::uint32_t>(std::stoul(words[i], nullptr, 16)));
        REQUIRE((e.d_alpha == bump[i].d_alpha && e.d_beta == bump[i].d_beta));
    }
    // P = 5: 10 bits, 3 digits a word.
    ShaderParams p5 = p;
    p5.pert_w = 5;
    p5.bump_log2 = 1;
    write_bump_hex(dir / "bump5.hex", p5, {{-1, 15}, {0, 0}, {1, -16}, {-16, 1}});
    CHECK(tb::read_file(dir / "bump5.hex") == "1ff\n000\n201\n030\n");

    // Nothing but the three files is left (no temporaries).
    CHECK(tb::listing(dir.path) == "./bump.hex\n./bump5.hex\n./spec.hex\n");

    // Failures: a bad table before any file, an unwritable path naming it.
    CHECK_THROWS_AS(write_spec_hex(dir / "x.hex", b0, ramp(9, false)), std::invalid_argument);
    CHECK_THROWS_AS(write_bump_hex(dir / "y.hex", p, std::vector<BumpEntry>(10)),
                    std::invalid_argument);
    const std::string bad = dir / "no-such-dir/spec.hex";
    CHECK_THROWS_AS(write_spec_hex(bad, b0, b1), std::runtime_error);
    CHECK_THROWS_WITH(write_spec_hex(bad, b0, b1), Catch::Contains(bad));
    CHECK(tb::listing(dir.path) == "./bump.hex\n./bump5.hex\n./spec.hex\n");
}
