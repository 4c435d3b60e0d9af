// SPDX-License-Identifier: Apache-2.0
// polardot-render: renders a bump-mapped scene whose normals are polar angle
// codes, with every dot product from the Verilated pipelined block (checked
// against the golden model), the golden model, or double precision, and
// compares the image with the double-precision reference (docs/render.md).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>

#include "polardot/output_file.hpp"
#include "polardot/prom_locate.hpp"
#include "polardot/render/image.hpp"
#include "polardot/render/render.hpp"
#include "polardot/tool_cli.hpp"

int main(int argc, char** argv) {
    using namespace polardot::render;
    CLI::App app{
        "polardot-render: a bump-mapped scene shaded through the simulated hardware.\n"
        "Normals are polar angle codes (ANGLE_W = COS_W = 12), perturbed by adding to their\n"
        "angles; every dot product comes from the engine chosen. The image is compared\n"
        "with the double-precision reference (PSNR, worst pixel)."};
    RenderOptions o;
    std::string engine_name = "rtl", scene_name = "sphere", shading_name = "blinn";
    std::string output = "render.png", reference, errors, bump_png;
    int gain = 32;
    const std::map<std::string, Engine> engines{
        {"rtl", Engine::rtl}, {"golden", Engine::golden}, {"double", Engine::exact}};
    const std::map<std::string, Scene> scenes{
        {"sphere", Scene::sphere}, {"plane", Scene::plane}, {"torus", Scene::torus}};
    const std::map<std::string, Shading> shadings{{"blinn", Shading::blinn},
                                                  {"cook-torrance", Shading::cook_torrance}};
    app.add_option("--engine", engine_name, "rtl (Verilated pipelined block), golden, or double")
        ->capture_default_str()
        ->check(CLI::IsMember({"rtl", "golden", "double"}));
    app.add_option("--scene", scene_name, "sphere, plane or torus")
        ->capture_default_str()
        ->check(CLI::IsMember({"sphere", "plane", "torus"}));
    app.add_option("--shading", shading_name,
                   "blinn (Lambert N.L + Blinn (N.H)^n: 2 dot products a pixel) or cook-torrance "
                   "(N.L, N.H, N.V, H.L, H.V: 5)")
        ->capture_default_str()
        ->check(CLI::IsMember({"blinn", "cook-torrance"}));
    app.add_option("--size", o.size, "image width and height in pixels")
        ->capture_default_str()
        ->check(CLI::Range(8, 8192));
    app.add_option("--light-alpha", o.light_alpha, "light elevation, degrees")
        ->capture_default_str();
    app.add_option("--light-beta", o.light_beta, "light azimuth, degrees")->capture_default_str();
    app.add_option("--view-alpha", o.view_alpha, "viewer elevation, degrees")
        ->capture_default_str();
    app.add_option("--view-beta", o.view_beta, "viewer azimuth, degrees")->capture_default_str();
    app.add_option("--shininess", o.shininess, "Blinn exponent n")
        ->capture_default_str()
        ->check(CLI::Range(1.0, 10000.0));
    app.add_option("--roughness", o.roughness, "Cook-Torrance roughness m (Beckmann)")
        ->capture_default_str()
        ->check(CLI::Range(0.01, 1.0));
    app.add_option("--bump", o.bump, "bump strength (0: smooth)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 10.0));
    app.add_option("--bump-map", bump_png,
                   "grey-scale PNG height map (default: procedural dimples)");
    app.add_option("-o,--output", output, "the rendered PNG")->capture_default_str();
    app.add_option("--reference", reference, "also write the double-precision reference PNG");
    app.add_option("--error-map", errors, "also write |image - reference| x gain as a PNG");
    app.add_option("--error-gain", gain, "amplification of the error map")
        ->capture_default_str()
        ->check(CLI::Range(1, 255));
    std::string prom_dir;
    polardot::add_prom_dir_option(app, prom_dir);
    if (const int rc = polardot::parse_command_line(app, argc, argv, "polardot-render"); rc >= 0) {
        return rc;
    }
    o.scene = scenes.at(scene_name);
    o.shading = shadings.at(shading_name);
    const Engine engine = engines.at(engine_name);
    try {
        if (engine == Engine::rtl) {  // PROM1's table, found and checked before anything runs
            polardot::set_prom_dir(prom_dir);
            (void)polardot::prom_table(polardot::Widths{12, 12});
        }
        for (const std::string* path : {&output, &reference, &errors}) {
            if (path->empty()) continue;
            const std::filesystem::path parent = std::filesystem::path(*path).parent_path();
            if (!parent.empty() && !std::filesystem::is_directory(parent)) {
                throw std::runtime_error("cannot write " + *path + ": no directory " +
                                         parent.string());
            }
            polardot::check_writable_target(*path);
        }
        std::optional<HeightMap> map;
        if (!bump_png.empty()) {
            map = read_grey_png(bump_png);
            o.bump_map = &*map;
        }
        const bool big = o.size >= 512;
        const auto t0 = std::chrono::steady_clock::now();
        const RenderResult r = render(o, engine, [&](std::uint64_t done, std::uint64_t total) {
            if (!big) return;
            const double percent = 100.0 * static_cast<double>(done) / static_cast<double>(total);
            std::fprintf(stderr, "\rpolardot-render: %3.0f%% of %llu dot products", percent,
                         static_cast<unsigned long long>(total));
        });
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (big) std::fprintf(stderr, "\n");
        const RenderResult ref = engine == Engine::exact ? r : render(o, Engine::exact);
        write_png(output, r.image);
        if (!reference.empty()) write_png(reference, ref.image);
        if (!errors.empty()) write_png(errors, error_map(r.image, ref.image, gain));
        std::fprintf(
            stderr,
            "polardot-render: %s, %dx%d, %s, engine %s\n"
            "  dot products        %llu%s\n"
            "  render time         %.2f s\n"
            "  PSNR vs double      %.2f dB\n"
            "  worst pixel error   %d of 255 (error map: x %d)\n",
            scene_name.c_str(), o.size, o.size, shading_name.c_str(), engine_name.c_str(),
            static_cast<unsigned long long>(r.dot_products),
            engine == Engine::rtl ? " through the RTL, each checked against the golden model" : "",
            seconds, psnr(r.image, ref.image), worst_difference(r.image, ref.image), gain);
        if (r.rtl_mismatches != 0) {
            std::fprintf(stderr, "FAIL: %llu RTL results differ from the golden model\n",
                         static_cast<unsigned long long>(r.rtl_mismatches));
            return 1;
        }
    } catch (const std::exception& e) {
        std::cerr << "polardot-render: " << e.what() << '\n';
        return 2;
    }
    return 0;
}
