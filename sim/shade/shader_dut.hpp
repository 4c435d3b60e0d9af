// SPDX-License-Identifier: Apache-2.0
// ShaderDut: the Verilated shader (rtl/polardot_shader.v) driven clock by
// clock: a pixel stream in and out with stall policies, and an AXI4-Lite
// master whose register writes and reads are issued at chosen points of the
// stream.  Every clock it checks the handshake rules the shader promises
// (docs/formats.md, "The shader"): an output pixel holds while valid is high
// and ready low, and in reset neither tready nor tvalid is high.
//
// One loop drives every pin (run()); what varies is the stimulus (pixels,
// register operations) and the policies (input gaps, output stalls).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "harness/harness.hpp"
#include "polardot/shader.hpp"
#include "polardot/shader_cycle_model.hpp"
#include "vectors/stimulus.hpp"

namespace polardot::sim {

// A pixel that left the shader.
struct ShaderBeat {
    std::uint32_t tdata = 0;  // {red, blue, green}
    bool sof = false, eol = false;
    std::uint64_t clock = 0;  // the clock it was taken in
};

// One AXI4-Lite transaction, issued once at least `after_pixels` pixels have
// been taken (and the one before it has finished).
struct AxilOp {
    bool write = true;
    std::uint32_t address = 0;
    std::uint32_t data = 0;
    std::uint8_t strb = 0xF;
    std::uint64_t after_pixels = 0;
};
struct AxilResult {
    std::uint32_t data = 0;  // reads
    int resp = 0;            // 0 OKAY, 2 SLVERR, 3 DECERR
    std::uint64_t clock = 0;           // the clock its response was taken in
    std::uint64_t pixels_taken = 0;    // pixels taken when the response came
};

struct ShaderRunOptions {
    double stall_in = 0.0;   // probability that the source has no pixel ready
    double stall_out = 0.0;  // probability that the sink is not ready
    double mean_burst = 1.0;
    std::uint64_t seed = 1;
    std::uint64_t max_clocks = 0;  // 0: 64 + 4 x (pixels + 2^16)
};

struct ShaderRunReport {
    std::vector<ShaderBeat> out;
    std::vector<AxilResult> ops;
    std::uint64_t clocks = 0;
    std::uint64_t input_wait_clocks = 0;  // a pixel offered and not taken
    std::vector<std::uint64_t> taken_at;  // the clock each pixel was taken in
    std::uint64_t protocol_errors = 0;
    std::string first_protocol_error;
    std::uint64_t cycle_mismatches = 0;  // clocks where the cycle model disagreed
    std::string first_cycle_mismatch;
    bool timed_out = false;
};

template <class VModel>
class ShaderDut {
public:
    // prom, bump, spec: the tables' paths, passed as plusargs ("" keeps the
    // file the model was built with).
    ShaderDut(const ShaderParams& params, const std::string& prom, const std::string& bump,
              const std::string& spec, bool tracing_allowed = false)
        : params_(params),
          harness_(tracing_allowed, prom, plusargs(bump, spec)) {
        idle_inputs();
    }

    Harness<VModel>& harness() { return harness_; }
    // Compare every clock with a cycle model (docs/shader.md), from now on.
    void attach(ShaderCycleModel* model) { cycle_ = model; }
    VModel& top() { return harness_.top(); }

    // Reset for `clocks` clocks, checking that nothing is offered or taken.
    void reset(int clocks = 4) {
        VModel& t = top();
        idle_inputs();
        t.rst_ni = 0;
        for (int i = 0; i < clocks; ++i) {
            if (cycle_) cycle_->edge(ShaderCycleIn{false, false, {}, false}, std::nullopt);
            harness_.eval();
            if (t.s_axis_tready || t.m_axis_tvalid || t.s_axil_awready || t.s_axil_arready)
                ++reset_errors_;
            harness_.tick_settled();
        }
        t.rst_ni = 1;
        harness_.eval();
        stalled_out_ = false;
    }

    ShaderRunReport run(const std::vector<ShaderPixelIn>& pixels, const std::vector<AxilOp>& ops,
                        const ShaderRunOptions& o) {
        VModel& t = top();
        StallPattern gaps(o.stall_in, o.mean_burst, o.seed);
        StallPattern stalls(o.stall_out, o.mean_burst, o.seed ^ 0x5DEECE66DULL);
        report_ = ShaderRunReport{};
        if (reset_errors_) {
            report_.protocol_errors = reset_errors_;
            report_.first_protocol_error = "a ready or valid was high in reset";
            reset_errors_ = 0;
        }
        const std::uint64_t limit =
            o.max_clocks ? o.max_clocks : 64 + 4 * (pixels.size() + (std::uint64_t{1} << 16));
        std::size_t next_pixel = 0, next_op = 0;
        bool offering = false;      // s_axis_tvalid high since an earlier clock
        bool aw_done = false, w_done = false, ar_done = false, op_active = false;
        std::uint64_t start = harness_.clocks();
        while (report_.out.size() < pixels.size() || next_op < ops.size() || op_active) {
            if (harness_.clocks() - start >= limit) {
                report_.timed_out = true;
                break;
            }
            // The source: a pixel, unless a gap (a pixel once offered stays).
            if (!offering && next_pixel < pixels.size() && !gaps.stalled()) offering = true;
            if (offering) set_pixel(pixels[next_pixel]);
            t.s_axis_tvalid = offering;
            t.m_axis_tready = !stalls.stalled();
            // The register port: one transaction at a time.
            if (!op_active && next_op < ops.size() && ops[next_op].after_pixels <= next_pixel) {
                op_active = true;
                aw_done = w_done = ar_done = false;
            }
            const AxilOp* op = op_active ? &ops[next_op] : nullptr;
            t.s_axil_awvalid = op && op->write && !aw_done;
            t.s_axil_wvalid = op && op->write && !w_done;
            t.s_axil_arvalid = op && !op->write && !ar_done;
            if (op) {
                t.s_axil_awaddr = op->address;
                t.s_axil_araddr = op->address;
                t.s_axil_wdata = op->data;
                t.s_axil_wstrb = op->strb;
            }
            t.s_axil_bready = 1;
            t.s_axil_rready = 1;
            harness_.eval();
            // What the shader shows before the edge.
            const bool in_take = t.s_axis_tvalid && t.s_axis_tready;
            const bool out_valid = t.m_axis_tvalid, out_ready = t.m_axis_tready;
            const ShaderBeat beat{static_cast<std::uint32_t>(t.m_axis_tdata), t.m_axis_tuser != 0,
                                  t.m_axis_tlast != 0, harness_.clocks()};
            check_output_hold(out_valid, beat);
            if (offering && !t.s_axis_tready) ++report_.input_wait_clocks;
            const bool aw_take = t.s_axil_awvalid && t.s_axil_awready;
            const bool w_take = t.s_axil_wvalid && t.s_axil_wready;
            const bool ar_take = t.s_axil_arvalid && t.s_axil_arready;
            const bool b_take = t.s_axil_bvalid && t.s_axil_bready;
            const bool r_take = t.s_axil_rvalid && t.s_axil_rready;
            const AxilResult response{static_cast<std::uint32_t>(t.s_axil_rdata),
                                      b_take ? int{t.s_axil_bresp} : int{t.s_axil_rresp},
                                      harness_.clocks(), next_pixel};
            const bool bvalid_before = t.s_axil_bvalid;
            ShaderCycleIn cin{true, offering, offering ? pixels[next_pixel] : ShaderPixelIn{},
                              out_ready};
            if (cycle_) compare_cycle(cycle_->outputs(cin), t.s_axis_tready != 0, out_valid, beat);
            harness_.tick_settled();
            if (cycle_) {
                // The port committed a write on this edge: its bvalid rose.
                std::optional<shader_reg::Write> commit;
                if (op && op->write && !bvalid_before && t.s_axil_bvalid && t.s_axil_bresp == 0)
                    commit = shader_reg::Write{op->address, op->data};
                cycle_->edge(cin, commit, op ? op->strb : 0xF);
            }
            // After the edge.
            if (in_take) {
                report_.taken_at.push_back(beat.clock);
                ++next_pixel;
                offering = false;
            }
            if (out_valid && out_ready) report_.out.push_back(beat);
            stalled_out_ = out_valid && !out_ready;
            held_ = beat;
            if (op) {
                aw_done = aw_done || aw_take;
                w_done = w_done || w_take;
                ar_done = ar_done || ar_take;
                if ((op->write && b_take) || (!op->write && r_take)) {
                    report_.ops.push_back(response);
                    op_active = false;
                    ++next_op;
                }
            }
        }
        report_.clocks = harness_.clocks() - start;
        t.s_axis_tvalid = 0;
        t.s_axil_awvalid = t.s_axil_wvalid = t.s_axil_arvalid = 0;
        return report_;
    }

    // Register access outside a stream: one transaction, its result.
    AxilResult write(std::uint32_t address, std::uint32_t data, std::uint8_t strb = 0xF) {
        return run({}, {AxilOp{true, address, data, strb, 0}}, {}).ops.at(0);
    }
    AxilResult read(std::uint32_t address) {
        return run({}, {AxilOp{false, address, 0, 0xF, 0}}, {}).ops.at(0);
    }

    // Read STATUS until the unit's reload (busy, bit 1) is over; the reads
    // it took.  Throws after `limit` reads.
    int wait_idle(int limit = 100000) {
        for (int reads = 1; reads <= limit; ++reads)
            if ((read(shader_reg::kStatus).data & 2U) == 0) return reads;
        throw std::runtime_error("the shader stayed busy");
    }

    std::uint64_t protocol_errors() const { return report_.protocol_errors; }

private:
    static std::vector<std::string> plusargs(const std::string& bump, const std::string& spec) {
        std::vector<std::string> args;
        if (!bump.empty()) args.push_back("+polardot_bump=" + bump);
        if (!spec.empty()) args.push_back("+polardot_spec=" + spec);
        return args;
    }

    void idle_inputs() {
        VModel& t = top();
        t.s_axis_tvalid = 0;
        t.s_axis_tuser = 0;
        t.s_axis_tlast = 0;
        t.m_axis_tready = 0;
        t.s_axil_awvalid = 0;
        t.s_axil_wvalid = 0;
        t.s_axil_bready = 0;
        t.s_axil_arvalid = 0;
        t.s_axil_rready = 0;
        t.s_axil_awaddr = 0;
        t.s_axil_araddr = 0;
        t.s_axil_wdata = 0;
        t.s_axil_wstrb = 0;
    }

    void set_pixel(const ShaderPixelIn& px) {
        VModel& t = top();
        const std::uint64_t low = pack_tdata(params_, px);
        if constexpr (std::is_same_v<std::decay_t<decltype(t.s_axis_tdata)>, QData>) {
            t.s_axis_tdata = low;
        } else {
            const std::uint64_t high = pack_tdata_high(params_, px);
            t.s_axis_tdata[0] = static_cast<std::uint32_t>(low);
            t.s_axis_tdata[1] = static_cast<std::uint32_t>(low >> 32);
            t.s_axis_tdata[2] = static_cast<std::uint32_t>(high);
            t.s_axis_tdata[3] = static_cast<std::uint32_t>(high >> 32);
        }
        t.s_axis_tuser = px.sof;
        t.s_axis_tlast = px.eol;
    }

    void check_output_hold(bool out_valid, const ShaderBeat& beat) {
        if (!stalled_out_) return;
        if (!out_valid || beat.tdata != held_.tdata || beat.sof != held_.sof ||
            beat.eol != held_.eol)
            note("an output pixel changed or vanished while stalled, clock " +
                 std::to_string(beat.clock));
    }

    void compare_cycle(const ShaderCycleOut& want, bool s_ready, bool m_valid,
                       const ShaderBeat& beat) {
        std::string what;
        if (want.s_ready != s_ready) what = "s_axis_tready " + std::to_string(s_ready);
        else if (want.m_valid != m_valid) what = "m_axis_tvalid " + std::to_string(m_valid);
        else if (m_valid && (pack_rgb(want.rgb) != beat.tdata || want.sof != beat.sof ||
                             want.eol != beat.eol))
            what = "m_axis_tdata " + std::to_string(beat.tdata) + " (model " +
                   std::to_string(pack_rgb(want.rgb)) + ")";
        if (what.empty()) return;
        if (report_.cycle_mismatches++ == 0)
            report_.first_cycle_mismatch =
                "clock " + std::to_string(beat.clock) + ": RTL " + what + ", cycle model differs";
    }

    void note(const std::string& what) {
        if (report_.protocol_errors++ == 0) report_.first_protocol_error = what;
    }

    ShaderParams params_;
    Harness<VModel> harness_;
    ShaderRunReport report_;
    bool stalled_out_ = false;
    ShaderBeat held_;
    std::uint64_t reset_errors_ = 0;
    ShaderCycleModel* cycle_ = nullptr;
};

}  // namespace polardot::sim
