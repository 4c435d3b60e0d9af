// SPDX-License-Identifier: Apache-2.0
// polardot-render: the image through the RTL is the golden model's bit for
// bit, close to double precision, and its inputs are checked.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cmath>

#include <cstdio>
#include <string>

#include "polardot/render/image.hpp"
#include "polardot/render/render.hpp"
#include "tb_common.hpp"

using namespace polardot::render;

namespace {
RenderOptions small(Scene scene, Shading shading) {
    RenderOptions o;
    o.size = 96;
    o.scene = scene;
    o.shading = shading;
    return o;
}
std::string temp_path(const std::string& name) {
    return "/tmp/polardot-render-test-" + std::to_string(::getpid()) + "-" + name;
}
}  // namespace

TEST_CASE("render: RTL and golden model give the same image, every scene and shading", "[render]") {
    for (const Scene scene : {Scene::sphere, Scene::plane, Scene::torus}) {
        for (const Shading shading : {Shading::blinn, Shading::cook_torrance}) {
            const RenderOptions o = small(scene, shading);
            const RenderResult rtl = render(o, Engine::rtl);
            const RenderResult golden = render(o, Engine::golden);
            REQUIRE(rtl.rtl_mismatches == 0);
            REQUIRE(rtl.dot_products == golden.dot_products);
            REQUIRE(rtl.dot_products > 0);
            REQUIRE(rtl.image.rgb == golden.image.rgb);
            REQUIRE(rtl.intensity == golden.intensity);
        }
    }
}

// The floor: every dot product is within 2 LSB = 2^-11 of the exact one
// (docs/accuracy.md).  A Lambert term moves by at most kd 2^-11, under a
// tenth of an 8-bit level; the Blinn term n NH^(n-1) 2^-11 with n = 32 is
// at most 0.016, about 4 levels at the brightest highlight after gamma, on
// a few pixels.  Even if every pixel were off by one level the PSNR would
// be 48 dB; 40 dB leaves room for the highlight and the Cook-Torrance terms.
TEST_CASE("render: PSNR against double precision is above 40 dB", "[render]") {
    for (const Scene scene : {Scene::sphere, Scene::plane, Scene::torus}) {
        for (const Shading shading : {Shading::blinn, Shading::cook_torrance}) {
            RenderOptions o = small(scene, shading);
            o.size = 160;
            const RenderResult rtl = render(o, Engine::rtl);
            const RenderResult ref = render(o, Engine::exact);
            const double p = psnr(rtl.image, ref.image);
            INFO("scene " << static_cast<int>(scene) << " shading " << static_cast<int>(shading)
                          << ": PSNR " << p << " dB, worst "
                          << worst_difference(rtl.image, ref.image));
            REQUIRE(p > 40.0);
            REQUIRE(worst_difference(rtl.image, ref.image) <= 8);
        }
    }
}

TEST_CASE("render: bumps change the image, from a PNG height map too", "[render]") {
    RenderOptions o = small(Scene::sphere, Shading::blinn);
    const RenderResult procedural = render(o, Engine::golden);
    o.bump = 0.0;
    const RenderResult smooth = render(o, Engine::golden);
    REQUIRE(procedural.image.rgb != smooth.image.rgb);

    // A height map of stripes, written as an RGB PNG and read back as grey.
    RgbImage stripes(64, 64);
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const auto v = static_cast<std::uint8_t>(127.5 + 127.5 * std::sin(x * 0.4));
            std::uint8_t* p = stripes.at(x, y);
            p[0] = p[1] = p[2] = v;
        }
    }
    const std::string path = temp_path("stripes.png");
    write_png(path, stripes);
    const HeightMap map = read_grey_png(path);
    std::remove(path.c_str());
    REQUIRE(map.width == 64);
    REQUIRE(std::fabs(map.sample((10 + 0.5) / 64, 0.5) - (127.5 + 127.5 * std::sin(4.0)) / 255.0) <
            0.01);
    o.bump = 0.6;
    o.bump_map = &map;
    const RenderResult from_png = render(o, Engine::golden);
    REQUIRE(from_png.image.rgb != smooth.image.rgb);
    REQUIRE(from_png.image.rgb != procedural.image.rgb);
}

TEST_CASE("render: unreadable bump maps and bad options are refused with a clear message",
          "[render]") {
    const std::string not_png = temp_path("not.png");
    {
        std::FILE* f = std::fopen(not_png.c_str(), "w");
        std::fputs("this is not a PNG\n", f);
        std::fclose(f);
    }
    CHECK_THROWS_WITH(read_grey_png(not_png), Catch::Contains("is not a PNG file"));
    CHECK_THROWS_WITH(read_grey_png("/nonexistent/h.png"), Catch::Contains("cannot read bump map"));
    const std::string exe = POLARDOT_RENDER_EXE;
    const std::string out = temp_path("out.png");
    auto run = [&](const std::string& args) {
        return polardot::tb::run_shell(exe + " " + args + " -o " + out + " > " + out + ".log 2>&1");
    };
    CHECK(run("--bump-map " + not_png) == 2);
    CHECK(polardot::tb::read_file(out + ".log").find("is not a PNG file") != std::string::npos);
    CHECK(run("--size 4") == 2);
    CHECK(run("--engine fpga") == 2);
    CHECK(run("--scene cube") == 2);
    CHECK(polardot::tb::run_shell(exe + " --size 32 -o /nonexistent/x.png > " + out +
                                  ".log 2>&1") == 2);
    CHECK(polardot::tb::read_file(out + ".log")
              .find("cannot write /nonexistent/x.png: no directory") != std::string::npos);
    CHECK(run("--size 32 --scene torus --shading cook-torrance") == 0);
    CHECK(polardot::tb::read_file(out + ".log").find("through the RTL") != std::string::npos);
    std::remove(not_png.c_str());
    std::remove(out.c_str());
    std::remove((out + ".log").c_str());
}
