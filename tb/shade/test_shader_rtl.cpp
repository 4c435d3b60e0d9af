// SPDX-License-Identifier: Apache-2.0
// The Verilated shader (rtl/polardot_shader.v) against its golden model
// (golden/include/polardot/shader.hpp), written from docs/formats.md ("The
// shader"): random pixels under stalls, the register latch at a start of
// frame, the register port's responses and masks, the reset, the tables.
// Every failure prints its seed (POLARDOT_SEED replays it) and the pixel.
#include <catch2/catch.hpp>

#include <random>
#include <string>
#include <vector>

#include "Vshader_cart.h"
#include "Vshader_ikedo.h"
#include "Vshader_paper7.h"
#include "Vshader_paper7_lh.h"
#include "polardot/shader.hpp"
#include "polardot/shader_cycle_model.hpp"
#include "shade/shader_dut.hpp"
#include "tb_common.hpp"

namespace {

using namespace polardot;

// The Verilated builds (rtl/blocks.json, "shaders"), each with its unit and
// the clocks its unit spends reloading at a latch (its header says why).
struct Paper7 {
    using Model = Vshader_paper7;
    static constexpr ShaderUnit kUnit = ShaderUnit::paper7;
    static constexpr bool kPixelLh = false;
    static constexpr std::uint64_t kReload = 0;
};
struct Ikedo {
    using Model = Vshader_ikedo;
    static constexpr ShaderUnit kUnit = ShaderUnit::ikedo;
    static constexpr bool kPixelLh = false;
    static constexpr std::uint64_t kReload = (1U << 10) + 7;  // 2^(A-2) + 7
};
struct Cart {
    using Model = Vshader_cart;
    static constexpr ShaderUnit kUnit = ShaderUnit::cartesian;
    static constexpr bool kPixelLh = false;
    static constexpr std::uint64_t kReload = 5;  // L's and H's components
};
// (7) with L and H in every pixel (a point light, a near viewer).
struct Paper7Lh {
    using Model = Vshader_paper7_lh;
    static constexpr ShaderUnit kUnit = ShaderUnit::paper7;
    static constexpr bool kPixelLh = true;
    static constexpr std::uint64_t kReload = 0;
};

template <class Build>
ShaderParams params_of() {
    ShaderParams p;
    p.unit = Build::kUnit;
    p.pixel_lh = Build::kPixelLh;
    return p;
}

// The model with the committed tables (their generators' defaults, which
// tb checks against the files: shade.tables_committed).
ShaderModel committed_model(const ShaderParams& p) {
    return ShaderModel(p, dimple_bump_table(p, 16.0), blinn_spec_bank(p.spec_a, 32.0),
                       blinn_spec_bank(p.spec_a, 8.0));
}

std::vector<ShaderPixelIn> random_frame(const ShaderParams& p, std::size_t n, std::mt19937_64& rng) {
    std::vector<ShaderPixelIn> px(n);
    const std::uint32_t mask = p.widths.angle_mask();
    for (std::size_t i = 0; i < n; ++i) {
        px[i].alpha_n = static_cast<std::uint32_t>(rng()) & mask;
        px[i].beta_n = static_cast<std::uint32_t>(rng()) & mask;
        px[i].u = static_cast<std::uint32_t>(rng()) & 0xFF;
        px[i].v = static_cast<std::uint32_t>(rng()) & 0xFF;
        px[i].fg = (rng() % 10) != 0;
        if (p.pixel_lh) {  // a light and a viewer of the pixel's own
            px[i].alpha_l = static_cast<std::uint32_t>(rng()) & mask;
            px[i].beta_l = static_cast<std::uint32_t>(rng()) & mask;
            px[i].alpha_h = static_cast<std::uint32_t>(rng()) & mask;
            px[i].beta_h = static_cast<std::uint32_t>(rng()) & mask;
        }
        px[i].sof = i == 0;
        px[i].eol = (i % 17) == 16;
    }
    return px;
}

ShaderConfig random_config(const ShaderParams& p, std::mt19937_64& rng) {
    const std::uint32_t mask = p.widths.angle_mask();
    ShaderConfig c;
    c.alpha_l = static_cast<std::uint32_t>(rng()) & mask;
    c.beta_l = static_cast<std::uint32_t>(rng()) & mask;
    c.alpha_h = static_cast<std::uint32_t>(rng()) & mask;
    c.beta_h = static_cast<std::uint32_t>(rng()) & mask;
    auto byte = [&] { return static_cast<std::uint8_t>(rng()); };
    c.base_r = byte(), c.base_g = byte(), c.base_b = byte();
    c.ka = byte(), c.kd = byte(), c.ks = byte();
    c.bg_r = byte(), c.bg_g = byte(), c.bg_b = byte();
    c.spec_bank = static_cast<int>(rng() & 1);
    return c;
}

void append_writes(std::vector<sim::AxilOp>& ops, const ShaderParams& p, const ShaderConfig& c,
                   std::uint64_t after) {
    for (const auto& w : shader_reg::writes_for(p, c)) ops.push_back({true, w.address, w.data, 0xF, after});
}

// Every pixel out against the model with the configuration of its frame.
void check_frames(const ShaderModel& model, const std::vector<ShaderPixelIn>& in,
                  const std::vector<ShaderConfig>& config_of_pixel, const sim::ShaderRunReport& r,
                  std::uint64_t seed) {
    INFO("seed " << seed);
    REQUIRE_FALSE(r.timed_out);
    REQUIRE(r.protocol_errors == 0);
    INFO(r.first_cycle_mismatch);
    CHECK(r.cycle_mismatches == 0);
    REQUIRE(r.out.size() == in.size());
    std::size_t bad = 0;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const Rgb want = model.shade(config_of_pixel[i], in[i]);
        const Rgb got = unpack_rgb(r.out[i].tdata);
        if ((got != want || r.out[i].sof != in[i].sof || r.out[i].eol != in[i].eol) && bad++ < 3) {
            UNSCOPED_INFO("pixel " << i << ": alpha_n " << in[i].alpha_n << " beta_n " << in[i].beta_n
                                   << " u " << in[i].u << " v " << in[i].v << " fg " << in[i].fg
                                   << ": RTL " << int{got.r} << "," << int{got.g} << "," << int{got.b}
                                   << " model " << int{want.r} << "," << int{want.g} << ","
                                   << int{want.b});
        }
    }
    CHECK(bad == 0);
}

}  // namespace

TEMPLATE_TEST_CASE("random pixels in three frames under bursty stalls equal the model", "[shade]", Paper7, Ikedo, Cart, Paper7Lh) {
    using Dut = sim::ShaderDut<typename TestType::Model>;
    const ShaderParams p = params_of<TestType>();
    const ShaderModel model = committed_model(p);
    const std::uint64_t seed = tb::test_seed(28);
    std::mt19937_64 rng(seed);
    Dut dut(p, "", "", "");
    ShaderCycleModel cycle(committed_model(p), TestType::kReload);
    dut.attach(&cycle);
    dut.reset();
    dut.wait_idle();
    constexpr std::size_t kFrame = 700;
    std::vector<ShaderPixelIn> stream;
    std::vector<ShaderConfig> config_of_pixel;
    std::vector<sim::AxilOp> ops;
    for (int f = 0; f < 3; ++f) {
        const ShaderConfig c = random_config(p, rng);
        // Frame f's registers are written while frame f - 1 streams.
        append_writes(ops, p, c, f == 0 ? 0 : (f - 1) * kFrame + 1);
        const auto frame = random_frame(p, kFrame, rng);
        stream.insert(stream.end(), frame.begin(), frame.end());
        config_of_pixel.insert(config_of_pixel.end(), kFrame, c);
    }
    // Frame 0's writes before its first pixel: the stream waits for them.
    std::vector<sim::AxilOp> first(ops.begin(), ops.begin() + 6);
    ops.erase(ops.begin(), ops.begin() + 6);
    REQUIRE(dut.run({}, first, {}).ops.size() == 6);
    sim::ShaderRunOptions o;
    o.stall_in = 0.3;
    o.stall_out = 0.4;
    o.mean_burst = 3.0;
    o.seed = seed;
    const auto r = dut.run(stream, ops, o);
    check_frames(model, stream, config_of_pixel, r, seed);
    for (const auto& op : r.ops) CHECK(op.resp == 0);
}

TEMPLATE_TEST_CASE("a register write waits for the next start of frame, never changes a started one", "[shade]", Paper7, Ikedo, Cart, Paper7Lh) {
    using Dut = sim::ShaderDut<typename TestType::Model>;
    const ShaderParams p = params_of<TestType>();
    const ShaderModel model = committed_model(p);
    const std::uint64_t seed = tb::test_seed(7);
    std::mt19937_64 rng(seed);
    Dut dut(p, "", "", "");
    ShaderCycleModel cycle(committed_model(p), TestType::kReload);
    dut.attach(&cycle);
    dut.reset();
    dut.wait_idle();
    const ShaderConfig reset_config{};  // the reset values
    const ShaderConfig c1 = random_config(p, rng);
    auto frame_a = random_frame(p, 300, rng);
    auto frame_b = random_frame(p, 300, rng);
    std::vector<ShaderPixelIn> stream = frame_a;
    stream.insert(stream.end(), frame_b.begin(), frame_b.end());
    // The writes land in the middle of frame A (after its pixel 50).
    std::vector<sim::AxilOp> ops;
    append_writes(ops, p, c1, 50);
    std::vector<ShaderConfig> config_of_pixel(300, reset_config);
    config_of_pixel.insert(config_of_pixel.end(), 300, c1);
    const auto r = dut.run(stream, ops, {});
    check_frames(model, stream, config_of_pixel, r, seed);
    // Every response came before frame B began.
    for (const auto& op : r.ops) CHECK(op.pixels_taken < 300);

    SECTION("without a later start of frame the pending writes never apply") {
        const ShaderConfig c2 = random_config(p, rng);
        std::vector<sim::AxilOp> more;
        append_writes(more, p, c2, 0);
        REQUIRE(dut.run({}, more, {}).ops.size() == 6);
        auto tail = random_frame(p, 200, rng);
        tail[0].sof = false;  // no start of frame: the frame B goes on
        const auto r2 = dut.run(tail, {}, {});
        check_frames(model, tail, std::vector<ShaderConfig>(200, c1), r2, seed);
        CHECK((dut.read(shader_reg::kStatus).data & 1U) == 1U);  // still pending
    }
}

TEMPLATE_TEST_CASE("a start of frame costs no clock without pending writes and drains the pipeline with them", "[shade]", Paper7, Ikedo, Cart, Paper7Lh) {
    using Dut = sim::ShaderDut<typename TestType::Model>;
    const ShaderParams p = params_of<TestType>();
    std::mt19937_64 rng(3);
    Dut dut(p, "", "", "");
    ShaderCycleModel cycle(committed_model(p), TestType::kReload);
    dut.attach(&cycle);
    dut.reset();
    dut.wait_idle();
    auto a = random_frame(p, 100, rng);
    auto b = random_frame(p, 100, rng);
    std::vector<ShaderPixelIn> two = a;
    two.insert(two.end(), b.begin(), b.end());
    // No write pending: every pixel is taken the clock it is offered.
    const auto quiet = dut.run(two, {}, {});
    REQUIRE(quiet.protocol_errors == 0);
    CHECK(quiet.input_wait_clocks == 0);
    // The latency (docs/shader.md): a pixel taken in clock t leaves in t + 14.
    REQUIRE(quiet.taken_at.size() == two.size());
    for (std::size_t i = 0; i < two.size(); ++i) CHECK(quiet.out[i].clock - quiet.taken_at[i] == 14U);
    // A write pending at frame B's start: B's first pixel waits until frame
    // A's pixels have left the pipeline (its latency), then one latch clock.
    std::vector<sim::AxilOp> ops{{true, shader_reg::kWeights, 0x00405060, 0xF, 10}};
    const auto drained = dut.run(two, ops, {});
    REQUIRE(drained.protocol_errors == 0);
    INFO("input wait clocks " << drained.input_wait_clocks);
    CHECK(drained.input_wait_clocks >= 12 + TestType::kReload);
    CHECK(drained.input_wait_clocks <= 16 + TestType::kReload);
    CHECK((dut.read(shader_reg::kStatus).data & 1U) == 0U);  // latched
}

TEMPLATE_TEST_CASE("register values out of range, byte strobes and refused accesses are defined", "[shade]", Paper7, Ikedo, Cart, Paper7Lh) {
    using Dut = sim::ShaderDut<typename TestType::Model>;
    const ShaderParams p = params_of<TestType>();
    Dut dut(p, "", "", "");
    ShaderCycleModel cycle(committed_model(p), TestType::kReload);
    dut.attach(&cycle);
    dut.reset();
    dut.wait_idle();
    using namespace shader_reg;
    CHECK(dut.read(kInfo).data == info_word(p));
    CHECK(dut.read(kInfo).resp == 0);
    // Bits outside the fields are ignored and read as 0.
    CHECK(dut.write(kLight, 0xFFFFFFFFU).resp == 0);
    CHECK(dut.read(kLight).data == 0x0FFF0FFFU);
    CHECK(dut.write(kColour, 0xFFFFFFFFU).resp == 0);
    CHECK(dut.read(kColour).data == 0x00FFFFFFU);
    CHECK(dut.write(kSpecBank, 0xFFFFFFFEU).resp == 0);
    CHECK(dut.read(kSpecBank).data == 0U);
    CHECK(dut.write(kSpecBank, 3U).resp == 0);
    CHECK(dut.read(kSpecBank).data == 1U);
    // Byte strobes: only byte 1 of WEIGHTS changes (kd).
    CHECK(dut.write(kWeights, 0x00AABBCCU, 0x2).resp == 0);
    CHECK(dut.read(kWeights).data == ((128U << 16) | (0xBBU << 8) | 26U));
    // Responses: SLVERR for the read-only registers, a table read and the
    // active bank; DECERR elsewhere.
    CHECK(dut.write(kInfo, 1).resp == 2);
    CHECK(dut.write(kStatus, 1).resp == 2);
    CHECK(dut.read(kSpecBase).resp == 2);
    CHECK(dut.read(kSpecBase).data == 0U);
    CHECK(dut.write(spec_address(p, 0, 5), 0x11).resp == 2);  // bank 0 is the active bank
    CHECK(dut.write(spec_address(p, 1, 5), 0x11).resp == 0);
    CHECK(dut.read(0x20).resp == 3);
    CHECK(dut.read(0x20).data == 0U);
    CHECK(dut.write(0x1000, 1).resp == 3);
    CHECK(dut.read(0x1FFC).resp == 3);
}

TEMPLATE_TEST_CASE("table writes reach the pixels; a refused write to the active bank changes nothing", "[shade]", Paper7, Ikedo, Cart, Paper7Lh) {
    using Dut = sim::ShaderDut<typename TestType::Model>;
    const ShaderParams p = params_of<TestType>();
    ShaderModel model = committed_model(p);
    std::mt19937_64 rng(11);
    Dut dut(p, "", "", "");
    ShaderCycleModel cycle(committed_model(p), TestType::kReload);
    dut.attach(&cycle);
    dut.reset();
    dut.wait_idle();
    // Bank 1: a ramp; bank 0 (active): every write refused.
    std::vector<sim::AxilOp> ops;
    for (std::uint32_t i = 0; i < (1U << p.spec_a); ++i) {
        ops.push_back({true, shader_reg::spec_address(p, 1, i), (i * 7U) & 0xFFU, 0xF, 0});
        ops.push_back({true, shader_reg::spec_address(p, 0, i), 0x00, 0xF, 0});
        model.write_spec(1, i, static_cast<std::uint8_t>((i * 7U) & 0xFFU));
    }
    const auto w = dut.run({}, ops, {});
    REQUIRE(w.ops.size() == ops.size());
    for (std::size_t k = 0; k < w.ops.size(); ++k) CHECK(w.ops[k].resp == (k % 2 ? 2 : 0));
    ShaderConfig c;
    c.alpha_l = 300, c.beta_l = 3900, c.alpha_h = 150, c.beta_h = 4000;
    for (int bank : {0, 1}) {
        c.spec_bank = bank;
        std::vector<sim::AxilOp> regs;
        append_writes(regs, p, c, 0);
        REQUIRE(dut.run({}, regs, {}).ops.size() == 6);
        const auto frame = random_frame(p, 400, rng);
        const auto r = dut.run(frame, {}, {});
        INFO("bank " << bank);
        check_frames(model, frame, std::vector<ShaderConfig>(400, c), r, 11);
    }
}

TEMPLATE_TEST_CASE("STATUS counts starts of frame and shows the pending bit and the active bank", "[shade]", Paper7, Ikedo, Cart, Paper7Lh) {
    using Dut = sim::ShaderDut<typename TestType::Model>;
    const ShaderParams p = params_of<TestType>();
    std::mt19937_64 rng(5);
    Dut dut(p, "", "", "");
    ShaderCycleModel cycle(committed_model(p), TestType::kReload);
    dut.attach(&cycle);
    dut.reset();
    dut.wait_idle();
    CHECK(dut.read(shader_reg::kStatus).data == 0U);
    REQUIRE(dut.write(shader_reg::kSpecBank, 1).resp == 0);
    CHECK(dut.read(shader_reg::kStatus).data == 1U);  // pending, bank 0 active
    for (int f = 0; f < 3; ++f) REQUIRE(dut.run(random_frame(p, 20, rng), {}, {}).out.size() == 20);
    CHECK(dut.read(shader_reg::kStatus).data == ((3U << 16) | 4U));  // 3 frames, bank 1, none pending
}

TEMPLATE_TEST_CASE("nothing is offered or taken in reset, and a reset mid-stream starts clean", "[shade]", Paper7, Ikedo, Cart, Paper7Lh) {
    using Dut = sim::ShaderDut<typename TestType::Model>;
    const ShaderParams p = params_of<TestType>();
    const ShaderModel model = committed_model(p);
    std::mt19937_64 rng(9);
    Dut dut(p, "", "", "");
    ShaderCycleModel cycle(committed_model(p), TestType::kReload);
    dut.attach(&cycle);
    dut.reset();
    dut.wait_idle();
    const ShaderConfig c1 = random_config(p, rng);
    std::vector<sim::AxilOp> regs;
    append_writes(regs, p, c1, 0);
    REQUIRE(dut.run({}, regs, {}).ops.size() == 6);
    // Half a frame, with the output stalled so that pixels stay inside.
    sim::ShaderRunOptions stall;
    stall.stall_out = 0.9;
    stall.max_clocks = 60;
    const auto cut = dut.run(random_frame(p, 100, rng), {}, stall);
    CHECK(cut.timed_out);
    dut.reset(5);  // checks tready, tvalid, awready and arready low in reset
    dut.wait_idle();
    // After the reset: the reset values, no pixel of before.
    const auto frame = random_frame(p, 200, rng);
    const auto r = dut.run(frame, {}, {});
    check_frames(model, frame, std::vector<ShaderConfig>(200, ShaderConfig{}), r, 9);
    CHECK(dut.read(shader_reg::kLight).data == 0U);
}

TEMPLATE_TEST_CASE("the bump table and the background reach the pixels", "[shade]", Paper7, Ikedo, Cart, Paper7Lh) {
    using Dut = sim::ShaderDut<typename TestType::Model>;
    const ShaderParams p = params_of<TestType>();
    const ShaderModel model = committed_model(p);
    const ShaderModel flat(p, std::vector<BumpEntry>(std::size_t{1} << (2 * p.bump_log2)),
                           blinn_spec_bank(p.spec_a, 32.0), blinn_spec_bank(p.spec_a, 8.0));
    std::mt19937_64 rng(13);
    Dut dut(p, "", "", "");
    ShaderCycleModel cycle(committed_model(p), TestType::kReload);
    dut.attach(&cycle);
    dut.reset();
    dut.wait_idle();
    ShaderConfig c;
    c.alpha_l = 300, c.beta_l = 3900, c.alpha_h = 150, c.beta_h = 4000;
    c.bg_r = 1, c.bg_g = 2, c.bg_b = 3;
    std::vector<sim::AxilOp> regs;
    append_writes(regs, p, c, 0);
    REQUIRE(dut.run({}, regs, {}).ops.size() == 6);
    const auto frame = random_frame(p, 500, rng);
    const auto r = dut.run(frame, {}, {});
    check_frames(model, frame, std::vector<ShaderConfig>(500, c), r, 13);
    int moved = 0, background = 0;
    for (std::size_t i = 0; i < frame.size(); ++i) {
        const Rgb got = unpack_rgb(r.out[i].tdata);
        if (frame[i].fg && got != flat.shade(c, frame[i])) ++moved;
        if (!frame[i].fg) background += got == Rgb{1, 2, 3};
    }
    CHECK(moved > 100);  // without the perturbation most pixels would differ
    CHECK(background > 20);
}
