// SPDX-License-Identifier: Apache-2.0
// polardot-render: a scene whose normals are polar angle codes, perturbed by
// a bump map by adding to the angles (Kim et al.'s angular perturbation),
// shaded with dot products from the simulated hardware (docs/render.md).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "polardot/golden.hpp"
#include "polardot/render/image.hpp"
#include "polardot/render/scene.hpp"

namespace polardot::render {

enum class Engine { rtl, golden, exact };  // exact: double precision ("double")
enum class Shading { blinn, cook_torrance };

struct RenderOptions {
    int size = 256;
    Scene scene = Scene::sphere;
    Shading shading = Shading::blinn;
    double light_alpha = 35.0, light_beta = -30.0;  // degrees, eq. (4) convention
    double view_alpha = 0.0, view_beta = 0.0;       // degrees: (0, 0) looks along -z
    double shininess = 32.0;                        // Blinn exponent n
    double roughness = 0.3;                         // Cook-Torrance (Beckmann) m
    double fresnel = 0.4;                           // Cook-Torrance F0 (a glaze)
    double bump = 0.6;                              // perturbation strength, 0: none
    const HeightMap* bump_map = nullptr;            // nullptr: procedural dimples
};

struct RenderResult {
    RgbImage image{0, 0};
    std::vector<float> intensity;      // linear, per pixel (negative: background)
    std::uint64_t dot_products = 0;    // computed by the engine
    std::uint64_t rtl_mismatches = 0;  // RTL results that differed from the golden model
    std::uint64_t rtl_clocks = 0;
};

using Progress = std::function<void(std::uint64_t done, std::uint64_t total)>;

RenderResult render(const RenderOptions& options, Engine engine, const Progress& progress = {});


// Angle code of an angle in radians at ANGLE_W = 12: round, then modulo.
std::uint32_t angle_code(double radians);


}  // namespace polardot::render
