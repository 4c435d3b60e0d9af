// SPDX-License-Identifier: Apache-2.0
#include "polardot/study_cycle_model.hpp"

#include <sstream>
#include <stdexcept>

namespace polardot {

bool operator==(const StudyRegisters& a, const StudyRegisters& b) {
    return a.in_spare_valid == b.in_spare_valid && a.in_spare == b.in_spare &&
           a.out_spare_valid == b.out_spare_valid && a.out_spare == b.out_spare &&
           a.held == b.held && a.valid1 == b.valid1 && a.valid2 == b.valid2 &&
           a.valid3 == b.valid3 && a.busy == b.busy && a.phase == b.phase &&
           a.rd_valid == b.rd_valid && a.rd_idx == b.rd_idx && a.set_valid == b.set_valid &&
           a.cos == b.cos && a.stage_valid == b.stage_valid && a.out_valid == b.out_valid &&
           a.dot == b.dot;
}

std::string describe(const StudyRegisters& r) {
    std::ostringstream s;
    s << "in spare " << r.in_spare_valid << "/" << std::hex << r.in_spare << " held " << r.held
      << std::dec << " valid " << r.valid1 << r.valid2 << r.valid3
      << " busy " << r.busy << " phase " << r.phase << " rd " << r.rd_valid << "/" << r.rd_idx
      << " set " << r.set_valid << " cos";
    for (std::int32_t c : r.cos) s << " " << c;
    s << " stages " << r.stage_valid << " out " << r.out_valid << " dot " << r.dot << " out spare "
      << r.out_spare_valid << "/" << r.out_spare;
    return s.str();
}

StudyCycleModel::StudyCycleModel(const FormulaModel& formula, bool one_prom, int stages)
    : formula_(formula),
      one_prom_(one_prom),
      stages_(stages),
      lookups_(formula_lookups(formula.formula())) {
    if (lookups_ < 2) throw std::invalid_argument("StudyCycleModel: a polar formula is needed");
    if (stages < 0 || stages > 3) throw std::invalid_argument("StudyCycleModel: STAGES 0..3");
}

StudyCycleModel::StudyCycleModel(const GoldenModel& golden)
    : own_formula_(std::make_shared<const FormulaModel>(Formula::paper, golden.widths())),
      formula_(*own_formula_),
      one_prom_(false),
      stages_(0),
      lookups_(formula_lookups(Formula::paper)) {}

int StudyCycleModel::latency() const {
    return (one_prom_ ? lookups_ + 3 : 4) + stages_;
}

namespace {
// Enable of arithmetic stage j (1-based) of polardot_outstage: dot_q loads,
// or some stage from j on is empty.
bool stage_en(std::uint32_t valid, int stages, int j, bool en_out) {
    const std::uint32_t from_j = (valid >> (j - 1)) & ((1U << (stages - j + 1)) - 1U);
    return en_out || from_j != ((1U << (stages - j + 1)) - 1U);
}
}  // namespace

bool StudyCycleModel::take() const {
    const bool en_out = !regs_.out_valid || !regs_.out_spare_valid;  // the output skid's ready
    return stages_ == 0 ? en_out : stage_en(regs_.stage_valid, stages_, 1, en_out);
}

FormulaModel::Lookups StudyCycleModel::addresses(std::uint64_t held) const {
    const std::uint32_t w = static_cast<std::uint32_t>(formula_.widths().angle_w);
    const std::uint32_t m = formula_.widths().angle_mask();
    const AngleVector v{static_cast<std::uint32_t>(held >> (3 * w)) & m,
                        static_cast<std::uint32_t>(held >> (2 * w)) & m,
                        static_cast<std::uint32_t>(held >> w) & m,
                        static_cast<std::uint32_t>(held) & m};
    return formula_.lookup_angles(v);
}

bool StudyCycleModel::in_ready(bool /*out_ready*/, bool rst_n) const {
    return rst_n && !regs_.in_spare_valid;
}

bool StudyCycleModel::in_take() const {
    const bool tk = take();
    if (!one_prom_) {
        const bool en3 = !regs_.valid3 || tk;
        const bool en2 = !regs_.valid2 || en3;
        return !regs_.valid1 || en2;
    }
    const bool adv = !(regs_.set_valid && !tk);
    const bool last_issue =
        regs_.busy && adv && regs_.phase == static_cast<std::uint32_t>(lookups_ - 1);
    return !regs_.busy || last_issue;
}

void StudyCycleModel::step(const BlockInputs& in) {
    if (!in.rst_n) {
        regs_ = StudyRegisters{};
        return;  // the PROM output and arithmetic registers have no reset
    }
    const StudyRegisters q = regs_;
    const CosTable& table = formula_.table();
    const bool tk = take();
    const bool held_takes = in_take();
    const bool cos_valid = one_prom_ ? q.set_valid : q.valid3;
    const std::uint32_t w = static_cast<std::uint32_t>(formula_.widths().angle_w);
    const std::uint64_t pins = (std::uint64_t{in.vector.alpha_n} << (3 * w)) |
                               (std::uint64_t{in.vector.beta_n} << (2 * w)) |
                               (std::uint64_t{in.vector.alpha_l} << w) | in.vector.beta_l;

    // ---------------------------------------------------------- input skid
    // held_q sees the spare while it is full, else the pins.
    const bool word_valid = q.in_spare_valid || in.in_valid;
    const std::uint64_t word = q.in_spare_valid ? q.in_spare : pins;
    if (q.in_spare_valid) {
        if (held_takes) regs_.in_spare_valid = false;
    } else if (in.in_valid && !held_takes) {
        regs_.in_spare_valid = true;
        regs_.in_spare = pins;
    }

    // ---------------------------------------------------------- lookups
    const std::array<std::int32_t, 5> prom = prom_;  // before this edge
    if (!one_prom_) {
        const bool en3 = !q.valid3 || tk;
        const bool en2 = !q.valid2 || en3;
        const bool en1 = !q.valid1 || en2;
        if (en1) regs_.valid1 = word_valid;
        if (en2) regs_.valid2 = q.valid1;
        if (en3) regs_.valid3 = q.valid2;
        if (en1 && word_valid) regs_.held = word;
        if (en2) {
            const FormulaModel::Lookups addr = addresses(q.held);
            for (int k = 0; k < lookups_; ++k) prom_[k] = table.cos(addr[k]);
        }
        if (en3 && q.valid2) regs_.cos = prom;
    } else {
        const std::uint32_t last = static_cast<std::uint32_t>(lookups_ - 1);
        const bool adv = !(q.set_valid && !tk);
        const bool issue = q.busy && adv;
        const bool last_issue = issue && q.phase == last;
        if (adv) {
            regs_.rd_valid = issue;
            regs_.rd_idx = q.phase;
            regs_.set_valid = q.rd_valid && q.rd_idx == last;
            if (q.rd_valid) regs_.cos[q.rd_idx] = prom[0];
            if (issue) regs_.phase = q.phase == last ? 0 : q.phase + 1;
            prom_[0] = table.cos(addresses(q.held)[q.phase]);
        }
        if (last_issue) regs_.busy = false;
        if (word_valid && held_takes) {
            regs_.busy = true;
            regs_.held = word;
        }
    }

    // ---------------------------------------------------------- arithmetic and output
    const bool en_out = !q.out_valid || !q.out_spare_valid;  // the output skid's ready
    const std::int32_t result_now = formula_.combine(q.cos.data());
    const bool last_valid = stages_ == 0 ? cos_valid : ((q.stage_valid >> (stages_ - 1)) & 1U) != 0;
    const std::int32_t last_dot = stages_ == 0 ? result_now : stage_dot_[stages_ - 1];
    for (int j = stages_; j >= 1; --j) {
        if (!stage_en(q.stage_valid, stages_, j, en_out)) continue;
        const bool in_valid = j == 1 ? cos_valid : ((q.stage_valid >> (j - 2)) & 1U) != 0;
        regs_.stage_valid =
            (regs_.stage_valid & ~(1U << (j - 1))) | (in_valid ? 1U << (j - 1) : 0U);
        stage_dot_[j - 1] = j == 1 ? result_now : stage_dot_[j - 2];
    }
    if (en_out) {
        regs_.out_valid = last_valid;
        if (last_valid) regs_.dot = last_dot;
    }
    // ---------------------------------------------------------- output skid
    if (q.out_spare_valid) {
        if (in.out_ready) regs_.out_spare_valid = false;
    } else if (q.out_valid && !in.out_ready) {
        regs_.out_spare_valid = true;
        regs_.out_spare = q.dot;
    }
}

}  // namespace polardot
