// SPDX-License-Identifier: Apache-2.0
// The shader (rtl/polardot_shader.v) in two simulators on the same frames:
// Icarus Verilog through the file-driven bench tb/shade/icarus/tb_shader_file.v,
// Verilator through sim/shade/shader_dut.hpp, each under its own random
// stalls.  Three frames of 64 x 64: the torus's G-buffer as polardot-shade
// streams it, twice, the light turned half a turn between them, then random
// pixels with a random register set and specular entries rewritten; each
// frame's registers written over AXI4-Lite after the start of frame before
// it (so they apply to it, docs/formats.md "When a write takes effect").
// Every pixel out (tdata, tuser, tlast) and every response must be the same
// in both, and the golden model's (golden/include/polardot/shader.hpp).
// The seed of the stimulus and the stalls: POLARDOT_SEED (else fixed).
#include <catch2/catch.hpp>

#include <cstdio>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include POLARDOT_SHADER_CART_HEADER
#include "Vshader_ikedo.h"
#include "Vshader_paper7.h"
#include "polardot/manifest.hpp"
#include "polardot/render/shade.hpp"
#include "polardot/shader.hpp"
#include "shade/shader_dut.hpp"
#include "tb_common.hpp"

namespace {

using namespace polardot;

constexpr int kSize = 64;  // the frame's width and height

// The Verilated builds, one a unit (rtl/blocks.json "shaders"; UNIT 2's from
// tb/shade/CMakeLists.txt while the manifest has none).
struct Paper7 {
    using Model = Vshader_paper7;
    static constexpr ShaderUnit kUnit = ShaderUnit::paper7;
};
struct Ikedo {
    using Model = Vshader_ikedo;
    static constexpr ShaderUnit kUnit = ShaderUnit::ikedo;
};
struct Cartesian {
    using Model = POLARDOT_SHADER_CART_MODEL;
    static constexpr ShaderUnit kUnit = ShaderUnit::cartesian;
};

// One step of the stimulus: a pixel, or a register transaction that starts
// once every pixel before it has been taken.
struct Entry {
    enum Kind { kPixel = 1, kWrite = 2, kRead = 3 } kind = kPixel;
    ShaderPixelIn px;
    std::uint32_t address = 0, data = 0;
    std::uint8_t strb = 0xF;
    int resp = 0;                 // the response the contract gives
    std::uint32_t read_data = 0;  // a read's data
};

struct Plan {
    std::vector<Entry> entries;
    std::vector<ShaderConfig> configs;     // each frame's registers
    std::vector<std::size_t> frame_first;  // each frame's first pixel
    std::vector<ShaderPixelIn> pixels;     // the stream
    std::vector<std::size_t> frame_of;     // each pixel's frame
};

void add_writes(Plan& plan, const ShaderParams& p, const ShaderConfig& c) {
    for (const auto& w : shader_reg::writes_for(p, c)) {
        Entry e;
        e.kind = Entry::kWrite;
        e.address = w.address;
        e.data = w.data;
        plan.entries.push_back(e);
    }
}

void add_frame(Plan& plan, const std::vector<ShaderPixelIn>& frame, const ShaderConfig& config,
               const std::vector<Entry>& after_sof) {
    plan.frame_first.push_back(plan.pixels.size());
    plan.configs.push_back(config);
    for (std::size_t i = 0; i < frame.size(); ++i) {
        Entry e;
        e.px = frame[i];
        plan.entries.push_back(e);
        plan.pixels.push_back(frame[i]);
        plan.frame_of.push_back(plan.configs.size() - 1);
        if (i == 0) plan.entries.insert(plan.entries.end(), after_sof.begin(), after_sof.end());
    }
}

std::vector<Entry> writes_of(const ShaderParams& p, const ShaderConfig& c) {
    Plan scratch;
    add_writes(scratch, p, c);
    return scratch.entries;
}

// The three frames, their writes and the reads at the end; `model` gets the
// table writes the contract accepts.
Plan make_plan(const ShaderParams& p, ShaderModel& model, std::mt19937_64& rng) {
    render::ShadeOptions o;
    o.size = kSize;
    o.frames = 2;
    o.unit = p.unit;
    const std::vector<ShaderPixelIn> torus = render::gbuffer_pixels(p, o);
    Plan plan;
    const ShaderConfig c0 = render::frame_config(p, o, 0), c1 = render::frame_config(p, o, 1);
    // Frame 2: random pixels and registers, reading bank 0 while frames 0
    // and 1 read bank 1 (render's frame_config).
    const std::uint32_t mask = p.widths.angle_mask();
    std::vector<ShaderPixelIn> noise(torus.size());
    for (std::size_t i = 0; i < noise.size(); ++i) {
        ShaderPixelIn& px = noise[i];
        px.alpha_n = static_cast<std::uint32_t>(rng()) & 0xFFFF;  // bits above A: ignored
        px.beta_n = static_cast<std::uint32_t>(rng()) & 0xFFFF;
        px.u = static_cast<std::uint32_t>(rng()) & 0xFF;
        px.v = static_cast<std::uint32_t>(rng()) & 0xFF;
        px.fg = rng() % 8 != 0;
        px.sof = i == 0;
        px.eol = (i + 1) % kSize == 0;
    }
    ShaderConfig c2;
    c2.alpha_l = static_cast<std::uint32_t>(rng()) & mask;
    c2.beta_l = static_cast<std::uint32_t>(rng()) & mask;
    c2.alpha_h = static_cast<std::uint32_t>(rng()) & mask;
    c2.beta_h = static_cast<std::uint32_t>(rng()) & mask;
    auto byte = [&] { return static_cast<std::uint8_t>(rng()); };
    c2.base_r = byte(), c2.base_g = byte(), c2.base_b = byte();
    c2.ka = byte() >> 2, c2.kd = byte() >> 1, c2.ks = byte() >> 1;
    c2.bg_r = byte(), c2.bg_g = byte(), c2.bg_b = byte();
    c2.spec_bank = 0;
    // While frame 1 (bank 1) streams: frame 2's registers; bank 0's entries
    // frame 2 reads, rewritten (some strobes without byte 0: not written); a
    // write to bank 1, the active one (SLVERR); an undecoded one (DECERR).
    std::vector<Entry> during1 = writes_of(p, c2);
    std::set<std::uint32_t> used;
    for (const auto& px : noise)
        if (model.steps(c2, px).nl > 0) used.insert(model.steps(c2, px).spec_index);
    int n = 0;
    for (std::uint32_t i : used) {
        if (n++ == 48) break;
        Entry e;
        e.kind = Entry::kWrite;
        e.address = shader_reg::spec_address(p, 0, i);
        e.data = static_cast<std::uint32_t>(rng());
        e.strb = (n % 5 == 0) ? 0xE : 0xF;
        if (e.strb & 1) model.write_spec(0, i, static_cast<std::uint8_t>(e.data));
        during1.push_back(e);
    }
    Entry refused;
    refused.kind = Entry::kWrite;
    refused.address = shader_reg::spec_address(p, 1, 3);
    refused.data = 0x5A;
    refused.resp = 2;
    during1.push_back(refused);
    Entry undecoded = refused;
    undecoded.address = 0x40;
    undecoded.resp = 3;
    during1.push_back(undecoded);

    add_writes(plan, p, c0);
    add_frame(plan, torus, c0, writes_of(p, c1));
    add_frame(plan, torus, c1, during1);
    add_frame(plan, noise, c2, {});
    // The reads at the end: INFO, STATUS (three frames, bank 0 active,
    // nothing pending, not busy), LIGHT (frame 2's), a table word (SLVERR).
    auto read = [&](std::uint32_t address, std::uint32_t data, int resp) {
        Entry e;
        e.kind = Entry::kRead;
        e.address = address;
        e.read_data = data;
        e.resp = resp;
        plan.entries.push_back(e);
    };
    read(shader_reg::kInfo, shader_reg::info_word(p), 0);
    read(shader_reg::kStatus, 3U << 16, 0);
    read(shader_reg::kLight, c2.alpha_l | c2.beta_l << 16, 0);
    read(shader_reg::kSpecBase, 0, 2);
    return plan;
}

struct Response {
    std::uint32_t address = 0, data = 0;
    int resp = -1;
    bool read = false;
};

struct RunResult {
    std::vector<sim::ShaderBeat> out;
    std::vector<Response> responses;
    std::string log;  // what went wrong, "" if nothing
};

std::string hex128(std::uint64_t hi, std::uint64_t lo) {
    char s[40];
    std::snprintf(s, sizeof s, "%016llx%016llx", static_cast<unsigned long long>(hi),
                  static_cast<unsigned long long>(lo));
    return s;
}

// tb_shader_file.v's +stim= file.
std::string stimulus_text(const ShaderParams& p, const Plan& plan) {
    std::string text;
    for (const Entry& e : plan.entries) {
        std::uint64_t hi = static_cast<std::uint64_t>(e.kind) << 60, lo = 0;
        if (e.kind == Entry::kPixel) {
            lo = pack_tdata(p, e.px);
            hi |= pack_tdata_high(p, e.px) & 0xFFFFFFFFFFFFFFULL;
            hi |= static_cast<std::uint64_t>(e.px.sof) << 56 | static_cast<std::uint64_t>(e.px.eol) << 57;
        } else {
            lo = static_cast<std::uint64_t>(e.strb) << 48 | static_cast<std::uint64_t>(e.address) << 32 |
                 e.data;
        }
        text += hex128(hi, lo) + "\n";
    }
    return text + hex128(0, 0) + "\n";
}

RunResult run_icarus(const ShaderParams& p, const Plan& plan, std::uint64_t seed) {
    RunResult r;
    tb::TempDir dir;
    const std::string stim = dir.write("stim.hex", stimulus_text(p, plan));
    const std::string prom = std::string(POLARDOT_PROM_DIR) + "/polardot_cos_a12_c12.hex";
    const std::string compile =
        std::string(POLARDOT_IVERILOG) + " -g2005 -s tb_shader_file -o '" + dir.path +
        "/tb.vvp' -Ptb_shader_file.UNIT=" + std::to_string(static_cast<int>(p.unit)) +
        " -Ptb_shader_file.MAX_N=" + std::to_string(plan.entries.size() + 1) +
        " '-Ptb_shader_file.PROM_FILE=\"" + prom + "\"' '-Ptb_shader_file.BUMP_FILE=\"" +
        POLARDOT_SHADER_BUMP + "\"' '-Ptb_shader_file.SPEC_FILE=\"" + POLARDOT_SHADER_SPEC +
        "\"' " + manifest::kShaderFiles + " " + POLARDOT_SHADER_ICARUS_TB + " > '" + dir.path +
        "/compile.log' 2>&1";
    if (tb::run_shell(compile) != 0) {
        r.log = "iverilog failed:\n" + tb::read_file(dir / "compile.log");
        return r;
    }
    const std::string simulate = std::string(POLARDOT_VVP) + " -n '" + dir.path + "/tb.vvp' +stim=" +
                                 stim + " +out=" + dir.path + "/out.txt +seed=" +
                                 std::to_string(seed % 0x7FFFFFFF) +
                                 " +stall_in=30 +stall_out=30 > '" + dir.path + "/run.log' 2>&1";
    tb::run_shell(simulate);
    const std::string log = tb::read_file(dir / "run.log");
    if (log.find("ERROR") != std::string::npos || log.find("DONE") == std::string::npos ||
        log.find("errors 0") == std::string::npos)
        r.log = "Icarus: " + log.substr(0, 2000);
    std::istringstream out(tb::read_file(dir / "out.txt"));
    std::string tag;
    while (out >> tag) {
        if (tag == "p") {
            unsigned tdata = 0;
            int user = 0, last = 0;
            out >> std::hex >> tdata >> std::dec >> user >> last;
            sim::ShaderBeat b;
            b.tdata = tdata;
            b.sof = user != 0;
            b.eol = last != 0;
            r.out.push_back(b);
        } else if (tag == "w" || tag == "r") {
            Response x;
            x.read = tag == "r";
            out >> std::hex >> x.address;
            if (x.read) out >> x.data;
            out >> std::dec >> x.resp;
            r.responses.push_back(x);
        } else {
            r.log += "Icarus: unknown line '" + tag + "' in out.txt\n";
            break;
        }
    }
    return r;
}

template <class VModel>
RunResult run_verilated(const ShaderParams& p, const Plan& plan, std::uint64_t seed) {
    sim::ShaderDut<VModel> dut(p, "", "", "");
    dut.reset();
    // The transactions before the first pixel, alone (the stream must not
    // start before they are done); then the stream with the rest, each
    // issued once the pixels before it have been taken.
    std::vector<sim::AxilOp> setup, ops;
    std::vector<std::size_t> op_limit;  // the pixel it must be answered before
    std::size_t pixels = 0;
    for (const Entry& e : plan.entries) {
        if (e.kind == Entry::kPixel) {
            ++pixels;
            continue;
        }
        const sim::AxilOp op{e.kind == Entry::kWrite, e.address, e.data, e.strb, pixels};
        (pixels == 0 ? setup : ops).push_back(op);
        if (pixels > 0) {
            std::size_t limit = plan.pixels.size();
            for (std::size_t f : plan.frame_first)
                if (f >= pixels) {
                    limit = f;
                    break;
                }
            op_limit.push_back(limit);
        }
    }
    RunResult r;
    const auto pre = dut.run({}, setup, {});
    sim::ShaderRunOptions o;
    o.stall_in = 0.3;
    o.stall_out = 0.3;
    o.mean_burst = 3.0;
    o.seed = seed;
    const auto rep = dut.run(plan.pixels, ops, o);
    if (pre.timed_out || rep.timed_out) r.log += "Verilator: timed out\n";
    if (pre.protocol_errors || rep.protocol_errors)
        r.log += "Verilator: protocol: " + pre.first_protocol_error + rep.first_protocol_error + "\n";
    r.out = rep.out;
    std::vector<sim::AxilOp> all = setup;
    all.insert(all.end(), ops.begin(), ops.end());
    std::vector<sim::AxilResult> results = pre.ops;
    results.insert(results.end(), rep.ops.begin(), rep.ops.end());
    for (std::size_t k = 0; k < results.size() && k < all.size(); ++k) {
        Response x;
        x.address = all[k].address;
        x.read = !all[k].write;
        x.data = x.read ? results[k].data : 0;
        x.resp = results[k].resp;
        r.responses.push_back(x);
        // Each write answered before the next start of frame was taken:
        // the frame it applies to is the plan's.
        if (k >= setup.size() && results[k].pixels_taken > op_limit[k - setup.size()])
            r.log += "Verilator: transaction " + std::to_string(k) + " answered after the start of frame it must precede\n";
    }
    return r;
}

std::string beat_text(const sim::ShaderBeat& b) {
    char s[48];
    std::snprintf(s, sizeof s, "tdata %06x tuser %d tlast %d", b.tdata, int{b.sof}, int{b.eol});
    return s;
}

}  // namespace

TEMPLATE_TEST_CASE("three frames of 64 x 64 come out of Icarus and Verilator pixel for pixel the same", "[shade]",
                   Paper7, Ikedo, Cartesian) {
    ShaderParams p;
    p.unit = TestType::kUnit;
    const std::uint64_t seed = tb::test_seed(64);
    INFO("unit " << shader_unit_name(p.unit) << ", seed " << seed << " (POLARDOT_SEED)");
    std::mt19937_64 rng(seed);
    ShaderModel model(p, dimple_bump_table(p, 16.0), blinn_spec_bank(p.spec_a, 32.0),
                      blinn_spec_bank(p.spec_a, 8.0));  // the committed tables
    const Plan plan = make_plan(p, model, rng);
    const RunResult icarus = run_icarus(p, plan, seed);
    const RunResult verilated = run_verilated<typename TestType::Model>(p, plan, seed ^ 0x9E3779B97F4A7C15ULL);
    INFO(icarus.log << verilated.log);
    REQUIRE(icarus.log.empty());
    REQUIRE(verilated.log.empty());
    REQUIRE(icarus.out.size() == plan.pixels.size());
    REQUIRE(verilated.out.size() == plan.pixels.size());
    std::size_t differ = 0, wrong = 0;
    for (std::size_t i = 0; i < plan.pixels.size(); ++i) {
        const sim::ShaderBeat& a = icarus.out[i];
        const sim::ShaderBeat& b = verilated.out[i];
        const ShaderPixelIn& px = plan.pixels[i];
        const std::size_t f = plan.frame_of[i];
        const std::size_t k = i - plan.frame_first[f];
        if ((a.tdata != b.tdata || a.sof != b.sof || a.eol != b.eol) && differ++ < 3)
            UNSCOPED_INFO("frame " << f << " pixel (" << k % kSize << ", " << k / kSize << "): Icarus "
                                   << beat_text(a) << ", Verilator " << beat_text(b));
        const sim::ShaderBeat want{pack_rgb(model.shade(plan.configs[f], px)), px.sof, px.eol, 0};
        if ((b.tdata != want.tdata || b.sof != want.sof || b.eol != want.eol) && wrong++ < 3)
            UNSCOPED_INFO("frame " << f << " pixel (" << k % kSize << ", " << k / kSize
                                   << "): Verilator " << beat_text(b) << ", the model "
                                   << beat_text(want));
    }
    CHECK(differ == 0);
    CHECK(wrong == 0);
    // Every response: the same in both, and the contract's.
    std::vector<const Entry*> ops;
    for (const Entry& e : plan.entries)
        if (e.kind != Entry::kPixel) ops.push_back(&e);
    REQUIRE(icarus.responses.size() == ops.size());
    REQUIRE(verilated.responses.size() == ops.size());
    for (std::size_t k = 0; k < ops.size(); ++k) {
        const Response& a = icarus.responses[k];
        const Response& b = verilated.responses[k];
        INFO("transaction " << k << " at 0x" << std::hex << ops[k]->address << std::dec);
        CHECK(a.address == ops[k]->address);
        CHECK(a.resp == b.resp);
        CHECK(a.data == b.data);
        CHECK(b.resp == ops[k]->resp);
        if (ops[k]->kind == Entry::kRead) CHECK(b.data == ops[k]->read_data);
    }
}
