// SPDX-License-Identifier: Apache-2.0
// ShaderCycleModel: the shader's handshakes and pipeline clock by clock
// (docs/shader.md, "The pipeline"; docs/formats.md, "When a write takes
// effect"), written from those pages: the input skid, fourteen stages that
// move on one enable, the output skid, the pending and active register sets,
// the drain and latch at a start of frame, and the unit's reload.  Each
// pixel's colour comes from ShaderModel with the active set of the frame it
// entered in.  The testbench compares tready, tvalid and every output word
// with the RTL on every clock.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "polardot/shader.hpp"

namespace polardot {

// What the pins carry into one clock.
struct ShaderCycleIn {
    bool rst_n = true;
    bool s_valid = false;
    ShaderPixelIn px;
    bool m_ready = false;
};

// What the shader shows in that clock, before its edge.
struct ShaderCycleOut {
    bool s_ready = false;
    bool m_valid = false;
    Rgb rgb;
    bool sof = false, eol = false;
    bool hold = false;  // no register write may commit on this clock's edge
};

class ShaderCycleModel {
public:
    // reload_clocks: how long the unit stays busy after a latch, and after
    // reset (0 for UNIT 0, 2^(A-2) + 7 for UNIT 1: their headers).
    ShaderCycleModel(const ShaderModel& model, std::uint64_t reload_clocks);

    static constexpr int kStages = 14;  // P0 .. P13

    ShaderCycleOut outputs(const ShaderCycleIn& in) const;
    // The edge; `commit`: a register or table write the port committed on
    // it (the RTL's bvalid rose), applied to the pending set or the table.
    void edge(const ShaderCycleIn& in, const std::optional<shader_reg::Write>& commit,
              std::uint8_t strb = 0xF);

    const ShaderConfig& pending() const { return pending_; }
    const ShaderConfig& active() const { return active_; }
    bool pending_flag() const { return pending_flag_; }
    bool busy() const { return busy_left_ > 0; }

    // The pending set after one write (docs/formats.md: fields, masks,
    // strobes); tables go to the model.  Exposed for the tests.
    static ShaderConfig apply_write(const ShaderParams& p, const ShaderConfig& c,
                                    std::uint32_t address, std::uint32_t data, std::uint8_t strb);

private:
    struct Word {
        Rgb rgb;
        bool sof = false, eol = false;
    };
    struct Skid {
        bool full = false;
        ShaderPixelIn px;  // input skid
        Word word;         // output skid
    };
    bool in_valid(const ShaderCycleIn& in) const { return in_spare_.full || in.s_valid; }
    const ShaderPixelIn& in_pixel(const ShaderCycleIn& in) const {
        return in_spare_.full ? in_spare_.px : in.px;
    }
    bool pipe_empty() const;
    bool adv() const { return !(stage_[kStages - 1].has_value() && out_spare_.full); }
    bool wait_latch(const ShaderCycleIn& in) const {
        return in_valid(in) && in_pixel(in).sof && pending_flag_ && !latched_;
    }
    void reset();

    ShaderModel model_;
    std::uint64_t reload_clocks_;
    Skid in_spare_, out_spare_;
    std::array<std::optional<Word>, kStages> stage_{};
    ShaderConfig pending_{}, active_{};
    bool pending_flag_ = false, latched_ = false;
    std::uint64_t busy_left_ = 0;
};

}  // namespace polardot
