// SPDX-License-Identifier: Apache-2.0
// polardot-shade: frames of a scene shaded by the Verilated shader
// (rtl/polardot_shader.v), every pixel checked against the shader's golden
// model (golden/include/polardot/shader.hpp) and measured against
// double-precision Blinn (docs/shader.md).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "polardot/render/image.hpp"
#include "polardot/render/scene.hpp"
#include "polardot/shader.hpp"

namespace polardot::render {

struct ShadeOptions {
    Scene scene = Scene::torus;
    int size = 256;
    ShaderUnit unit = ShaderUnit::paper7;
    int frames = 1;
    double light_alpha = 35.0, light_beta = -30.0;  // degrees, eq. (4), frame 0
    double light_orbit = 360.0;  // degrees the light's azimuth turns over all frames
    double exponent = 32.0;      // Blinn's n, loaded into specular bank 1
    double bump_strength = 16.0; // angle codes per unit slope (the committed table's)
    int tiles_u = 8, tiles_v = 4;  // bump tiles around the surface
    // Colour, weights and background (L and H are set per frame): a copper
    // glaze on a dark ground, as polardot-render's torus.
    ShaderConfig material = [] {
        ShaderConfig c;
        c.base_r = 242, c.base_g = 158, c.base_b = 97;
        c.ka = 14, c.kd = 112, c.ks = 96;
        c.bg_r = c.bg_g = c.bg_b = 24;
        return c;
    }();
    double stall_in = 0.0, stall_out = 0.0;
    std::uint64_t seed = 1;
    std::string vcd;                // "" : no waveform
    std::uint64_t trace_to = 200;   // clocks traced
};

struct ShadeFrame {
    int index = 0;
    ShaderConfig config;  // the frame's active registers
    RgbImage rtl{0, 0}, model{0, 0}, reference{0, 0};
};

struct ShadeResult {
    std::uint64_t pixels = 0;            // pixels shaded by the RTL
    std::uint64_t differing_pixels = 0;  // RTL against the model
    std::string first_difference;        // "" when none
    std::uint64_t protocol_errors = 0;   // handshake, sideband, lost pixels
    std::string first_protocol_error;
    std::uint64_t clocks = 0;
    double sim_seconds = 0;              // the simulation loop alone
    double worst_psnr = 0;               // the lowest frame PSNR against double Blinn
    int worst_level = 0;                 // the largest byte difference against it
    int frames = 0;
    bool passed() const { return differing_pixels == 0 && protocol_errors == 0 && frames > 0; }
};

// Called once per frame, in order, after it was checked.
using FrameSink = std::function<void(const ShadeFrame&)>;

ShadeResult shade(const ShadeOptions& options, const FrameSink& on_frame = {});

// The frame's pixels in (the G-buffer as the shader's stream) and its
// configuration: exposed for the tests.
std::vector<ShaderPixelIn> gbuffer_pixels(const ShaderParams& params, const ShadeOptions& o);
ShaderConfig frame_config(const ShaderParams& params, const ShadeOptions& o, int frame);

}  // namespace polardot::render
