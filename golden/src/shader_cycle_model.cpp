// SPDX-License-Identifier: Apache-2.0
#include "polardot/shader_cycle_model.hpp"

namespace polardot {

ShaderCycleModel::ShaderCycleModel(const ShaderModel& model, std::uint64_t reload_clocks)
    : model_(model), reload_clocks_(reload_clocks) {
    reset();
}

void ShaderCycleModel::reset() {
    in_spare_ = Skid{};
    out_spare_ = Skid{};
    stage_.fill(std::nullopt);
    pending_ = active_ = ShaderConfig{};
    pending_flag_ = latched_ = false;
    busy_left_ = reload_clocks_;
}

bool ShaderCycleModel::pipe_empty() const {
    for (const auto& s : stage_)
        if (s) return false;
    return true;
}

ShaderCycleOut ShaderCycleModel::outputs(const ShaderCycleIn& in) const {
    ShaderCycleOut o;
    if (!in.rst_n) return o;  // tready and tvalid low in reset
    o.s_ready = !in_spare_.full;
    const std::optional<Word>& last = stage_[kStages - 1];
    o.m_valid = out_spare_.full || last.has_value();
    const Word w = out_spare_.full ? out_spare_.word : (last ? *last : Word{});
    o.rgb = w.rgb;
    o.sof = w.sof;
    o.eol = w.eol;
    o.hold = in_valid(in) && in_pixel(in).sof;
    return o;
}

void ShaderCycleModel::edge(const ShaderCycleIn& in,
                            const std::optional<shader_reg::Write>& commit, std::uint8_t strb) {
    if (!in.rst_n) {
        reset();
        return;
    }
    const bool valid = in_valid(in);
    const ShaderPixelIn px = in_pixel(in);
    const bool busy_now = busy_left_ > 0;
    const bool wait = wait_latch(in);
    const bool latch = wait && pipe_empty() && !busy_now;
    const bool advance = adv();
    const bool in_ready = advance && !wait && !busy_now;
    const bool take = valid && in_ready;
    const std::optional<Word> last = stage_[kStages - 1];

    // The input skid: a word offered and not taken in goes to the spare.
    if (in_spare_.full) {
        if (in_ready) in_spare_.full = false;
    } else if (in.s_valid && !in_ready) {
        in_spare_.full = true;
        in_spare_.px = in.px;
    }
    // The output skid, receiver m_ready.
    if (out_spare_.full) {
        if (in.m_ready) out_spare_.full = false;
    } else if (last && !in.m_ready) {
        out_spare_.full = true;
        out_spare_.word = *last;
    }
    // The stages (the pixel's colour with the set active when it enters).
    if (advance) {
        for (int k = kStages - 1; k > 0; --k) stage_[k] = stage_[k - 1];
        stage_[0] = std::nullopt;
        // (No pixel enters on a latch clock: the latch waits for it.)
        if (take) stage_[0] = Word{model_.shade(active_, px), px.sof, px.eol};
    }
    // The unit's reload, the latch, the register port.
    if (busy_left_ > 0) --busy_left_;
    const ShaderConfig before = pending_;
    if (latch) {
        active_ = before;
        latched_ = true;
        busy_left_ = reload_clocks_;
    } else if (take && px.sof) {
        latched_ = false;
    }
    bool reg_write = false;
    if (commit) {
        if (commit->address >= shader_reg::kSpecBase) {
            const std::uint32_t word = (commit->address - shader_reg::kSpecBase) >> 2;
            const int bank = static_cast<int>(word >> model_.params().spec_a);
            const std::uint32_t index = word & ((1U << model_.params().spec_a) - 1U);
            if ((strb & 1U) != 0) model_.write_spec(bank, index, static_cast<std::uint8_t>(commit->data));
        } else {
            pending_ = apply_write(model_.params(), pending_, commit->address, commit->data, strb);
            reg_write = true;
        }
    }
    pending_flag_ = reg_write || (pending_flag_ && !latch);
}

ShaderConfig ShaderCycleModel::apply_write(const ShaderParams& p, const ShaderConfig& c,
                                           std::uint32_t address, std::uint32_t data,
                                           std::uint8_t strb) {
    const std::uint32_t m = p.widths.angle_mask();
    auto byte_of = [&](std::uint32_t word, int k) {
        return static_cast<std::uint8_t>(word >> (8 * k));
    };
    auto merge = [&](std::uint32_t old) {
        std::uint32_t out = 0;
        for (int k = 0; k < 4; ++k)
            out |= std::uint32_t{(strb >> k) & 1U ? byte_of(data, k) : byte_of(old, k)} << (8 * k);
        return out;
    };
    auto angles = [&](std::uint32_t a, std::uint32_t b) { return (a & m) | ((b & m) << 16); };
    auto bytes = [](std::uint8_t x, std::uint8_t y, std::uint8_t z) {
        return std::uint32_t{x} | (std::uint32_t{y} << 8) | (std::uint32_t{z} << 16);
    };
    ShaderConfig n = c;
    switch (address & ~3U) {
        case shader_reg::kLight: {
            const std::uint32_t w = merge(angles(c.alpha_l, c.beta_l));
            n.alpha_l = w & m, n.beta_l = (w >> 16) & m;
            break;
        }
        case shader_reg::kHalf: {
            const std::uint32_t w = merge(angles(c.alpha_h, c.beta_h));
            n.alpha_h = w & m, n.beta_h = (w >> 16) & m;
            break;
        }
        case shader_reg::kColour: {
            const std::uint32_t w = merge(bytes(c.base_r, c.base_g, c.base_b));
            n.base_r = byte_of(w, 0), n.base_g = byte_of(w, 1), n.base_b = byte_of(w, 2);
            break;
        }
        case shader_reg::kWeights: {
            const std::uint32_t w = merge(bytes(c.ka, c.kd, c.ks));
            n.ka = byte_of(w, 0), n.kd = byte_of(w, 1), n.ks = byte_of(w, 2);
            break;
        }
        case shader_reg::kBackground: {
            const std::uint32_t w = merge(bytes(c.bg_r, c.bg_g, c.bg_b));
            n.bg_r = byte_of(w, 0), n.bg_g = byte_of(w, 1), n.bg_b = byte_of(w, 2);
            break;
        }
        case shader_reg::kSpecBank:
            if ((strb & 1U) != 0) n.spec_bank = static_cast<int>(data & 1U);
            break;
        default:
            break;
    }
    return n;
}

}  // namespace polardot
