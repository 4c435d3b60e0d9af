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

namespace polardot::render {

enum class Scene { sphere, plane, torus };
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

// What the camera sees through each pixel (row-major, size x size): whether
// it hits the surface, the normal's polar angles by eq. (4) in radians, and
// the texture coordinates u, v in [0, 1).  The G-buffer of polardot-shade.
struct GeometrySample {
    bool hit = false;
    double alpha = 0, beta = 0;
    double u = 0, v = 0;
};
std::vector<GeometrySample> scene_geometry(Scene scene, int size);

// Angle code of an angle in radians at ANGLE_W = 12: round, then modulo.
std::uint32_t angle_code(double radians);

// PSNR of a against b over every colour byte, in dB (infinite when equal),
// and the largest difference of one byte.
double psnr(const RgbImage& a, const RgbImage& b);
int worst_difference(const RgbImage& a, const RgbImage& b);
// |a - b| of each byte times gain, as a grey image (the largest channel).
RgbImage error_map(const RgbImage& a, const RgbImage& b, int gain);

}  // namespace polardot::render
