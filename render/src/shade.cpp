// SPDX-License-Identifier: Apache-2.0
#include "polardot/render/shade.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "Vshader_cart.h"
#include "Vshader_ikedo.h"
#include "Vshader_paper7.h"
#include "polardot/angles.hpp"
#include "polardot/reference.hpp"
#include "shade/shader_dut.hpp"

namespace polardot::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

double radians(double degrees) {
    return degrees * kPi / 180.0;
}

std::uint32_t code_of(const Widths& w, double rad) {
    const auto code = angle_to_code(w, rad, AngleUnit::radians);
    if (!code) throw std::invalid_argument("an angle of the scene is not finite");
    return *code;
}

// The parameters of the Verilated builds (rtl/blocks.json, "shaders").
ShaderParams build_params(ShaderUnit unit) {
    ShaderParams p;
    p.unit = unit;
    return p;
}

// A scratch directory for a bump table other than the committed one.
struct ScratchDir {
    std::string path;
    ScratchDir() {
        std::string tmpl =
            (std::filesystem::temp_directory_path() / "polardot-shade-XXXXXX").string();
        if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot make a scratch directory");
        path = tmpl;
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
};

std::uint8_t to_level(double v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

void put(RgbImage& img, std::size_t i, const Rgb& c) {
    std::uint8_t* p = &img.rgb[i * 3];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
}

// Every frame through one Verilated build.
template <class VModel>
ShadeResult run_frames(const ShadeOptions& o, const FrameSink& on_frame) {
    const ShaderParams params = build_params(o.unit);
    const std::vector<ShaderPixelIn> frame_in = gbuffer_pixels(params, o);
    const std::size_t n = frame_in.size();

    // Tables: the bump table (the committed file unless the strength
    // differs), the specular bank 1 for the exponent, written by the host.
    const std::vector<BumpEntry> bump = dimple_bump_table(params, o.bump_strength);
    std::unique_ptr<ScratchDir> scratch;
    std::string bump_file = POLARDOT_SHADER_BUMP;
    if (o.bump_strength != 16.0) {
        scratch = std::make_unique<ScratchDir>();
        bump_file = scratch->path + "/bump.hex";
        write_bump_hex(bump_file, params, bump);
    }
    const std::vector<std::uint8_t> bank0 = blinn_spec_bank(params.spec_a, 32.0);
    const std::vector<std::uint8_t> bank1 = blinn_spec_bank(params.spec_a, o.exponent);
    ShaderModel model(params, bump, bank0, blinn_spec_bank(params.spec_a, 8.0));

    sim::ShaderDut<VModel> dut(params, "", bump_file, POLARDOT_SHADER_SPEC, !o.vcd.empty());
    if (!o.vcd.empty()) dut.harness().open_trace(o.vcd, {0, o.trace_to});
    dut.reset();

    // The stream: every frame's pixels; each frame's registers written while
    // the frame before it streams (they wait in the pending set until its
    // start of frame).  Bank 1 is written before the first frame.
    std::vector<ShaderPixelIn> stream;
    stream.reserve(n * o.frames);
    std::vector<sim::AxilOp> setup, ops;  // before the stream, during it
    for (std::uint32_t i = 0; i < bank1.size(); ++i) {
        setup.push_back({true, shader_reg::spec_address(params, 1, i), bank1[i], 0xF, 0});
        model.write_spec(1, i, bank1[i]);
    }
    std::vector<ShaderConfig> configs;
    for (int f = 0; f < o.frames; ++f) {
        configs.push_back(frame_config(params, o, f));
        const std::uint64_t after = f == 0 ? 0 : (f - 1) * n + 1;
        for (const auto& w : shader_reg::writes_for(params, configs.back()))
            (f == 0 ? setup : ops).push_back({true, w.address, w.data, 0xF, after});
        stream.insert(stream.end(), frame_in.begin(), frame_in.end());
    }
    const sim::ShaderRunReport pre = dut.run({}, setup, {});

    sim::ShaderRunOptions ro;
    ro.stall_in = o.stall_in;
    ro.stall_out = o.stall_out;
    ro.seed = o.seed;
    const auto t0 = std::chrono::steady_clock::now();
    const sim::ShaderRunReport rep = dut.run(stream, ops, ro);
    const auto t1 = std::chrono::steady_clock::now();
    if (!o.vcd.empty()) dut.harness().close_trace();

    ShadeResult r;
    r.clocks = rep.clocks;
    r.sim_seconds = std::chrono::duration<double>(t1 - t0).count();
    r.protocol_errors = pre.protocol_errors + rep.protocol_errors;
    r.first_protocol_error =
        pre.protocol_errors ? pre.first_protocol_error : rep.first_protocol_error;
    auto protocol = [&](const std::string& what) {
        if (r.protocol_errors++ == 0) r.first_protocol_error = what;
    };
    if (rep.timed_out) protocol("the run timed out");
    if (rep.out.size() != stream.size())
        protocol(std::to_string(stream.size()) + " pixels in, " + std::to_string(rep.out.size()) +
                 " out");
    if (pre.timed_out || pre.ops.size() != setup.size()) protocol("the register setup timed out");
    for (const auto& op : pre.ops)
        if (op.resp != 0) protocol("a register write was refused (resp " + std::to_string(op.resp) + ")");
    for (const auto& op : rep.ops)
        if (op.resp != 0) protocol("a register write was refused (resp " + std::to_string(op.resp) + ")");
    r.worst_psnr = std::numeric_limits<double>::infinity();

    for (int f = 0; f < o.frames; ++f) {
        ShadeFrame frame;
        frame.index = f;
        frame.config = configs[f];
        frame.rtl = frame.model = frame.reference = RgbImage(o.size, o.size);
        for (std::size_t i = 0; i < n; ++i) {
            const ShaderPixelIn& px = frame_in[i];
            const Rgb want = model.shade(frame.config, px);
            put(frame.model, i, want);
            const RgbDouble ref = blinn_reference(params, frame.config, px, bump, o.exponent);
            put(frame.reference, i, Rgb{to_level(ref.r), to_level(ref.g), to_level(ref.b)});
            const std::size_t k = f * n + i;
            if (k >= rep.out.size()) continue;
            const sim::ShaderBeat& beat = rep.out[k];
            const Rgb got = unpack_rgb(beat.tdata);
            put(frame.rtl, i, got);
            ++r.pixels;
            if (beat.sof != px.sof || beat.eol != px.eol)
                protocol("tuser/tlast of pixel " + std::to_string(i) + " of frame " +
                         std::to_string(f) + " differ from the input's");
            if (got != want && r.differing_pixels++ == 0) {
                r.first_difference =
                    "frame " + std::to_string(f) + " pixel (" + std::to_string(i % o.size) + ", " +
                    std::to_string(i / o.size) + "): RTL " + std::to_string(got.r) + "," +
                    std::to_string(got.g) + "," + std::to_string(got.b) + ", model " +
                    std::to_string(want.r) + "," + std::to_string(want.g) + "," +
                    std::to_string(want.b) + " (alpha_n " + std::to_string(px.alpha_n) +
                    ", beta_n " + std::to_string(px.beta_n) + ", u " + std::to_string(px.u) +
                    ", v " + std::to_string(px.v) + ")";
            }
        }
        r.worst_psnr = std::min(r.worst_psnr, psnr(frame.rtl, frame.reference));
        r.worst_level = std::max(r.worst_level, worst_difference(frame.rtl, frame.reference));
        ++r.frames;
        if (on_frame) on_frame(frame);
    }
    return r;
}

}  // namespace

std::vector<ShaderPixelIn> gbuffer_pixels(const ShaderParams& params, const ShadeOptions& o) {
    const std::vector<GeometrySample> geometry = scene_geometry(o.scene, o.size);
    const int tile = 1 << params.bump_log2;
    std::vector<ShaderPixelIn> px(geometry.size());
    for (std::size_t i = 0; i < geometry.size(); ++i) {
        const GeometrySample& g = geometry[i];
        ShaderPixelIn& p = px[i];
        p.fg = g.hit;
        if (g.hit) {
            p.alpha_n = code_of(params.widths, g.alpha);
            p.beta_n = code_of(params.widths, g.beta);
            p.u = static_cast<std::uint32_t>(std::floor(g.u * o.tiles_u * tile)) & 0xFFU;
            p.v = static_cast<std::uint32_t>(std::floor(g.v * o.tiles_v * tile)) & 0xFFU;
        }
        p.sof = i == 0;
        p.eol = (i + 1) % static_cast<std::size_t>(o.size) == 0;
    }
    return px;
}

ShaderConfig frame_config(const ShaderParams& params, const ShadeOptions& o, int frame) {
    ShaderConfig c = o.material;
    const double beta =
        radians(o.light_beta + (o.frames > 1 ? o.light_orbit * frame / o.frames : 0.0));
    const double alpha = radians(o.light_alpha);
    c.alpha_l = code_of(params.widths, alpha);
    c.beta_l = code_of(params.widths, beta);
    // H = normalize(L + V), the viewer distant along +z, from the quantized L.
    const Vec3 l = polar_to_cartesian(code_to_radians(params.widths, c.alpha_l),
                                      code_to_radians(params.widths, c.beta_l));
    const Vec3 h{l.x, l.y, l.z + 1.0};
    const double len = std::sqrt(h.x * h.x + h.y * h.y + h.z * h.z);
    c.alpha_h = code_of(params.widths, std::asin(std::clamp(h.y / len, -1.0, 1.0)));
    c.beta_h = code_of(params.widths, std::atan2(h.x, h.z));
    c.spec_bank = 1;
    return c;
}

ShadeResult shade(const ShadeOptions& o, const FrameSink& on_frame) {
    if (o.size < 8 || o.size > 4096) throw std::invalid_argument("size must be 8..4096");
    if (o.frames < 1 || o.frames > 10000) throw std::invalid_argument("frames must be 1..10000");
    switch (o.unit) {
        case ShaderUnit::paper7:
            return run_frames<Vshader_paper7>(o, on_frame);
        case ShaderUnit::ikedo:
            return run_frames<Vshader_ikedo>(o, on_frame);
        case ShaderUnit::cartesian:
            return run_frames<Vshader_cart>(o, on_frame);
    }
    throw std::invalid_argument("no Verilated shader for that unit");
}

}  // namespace polardot::render
