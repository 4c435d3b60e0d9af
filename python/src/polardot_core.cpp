// SPDX-License-Identifier: Apache-2.0
// polardot._core: the C++ golden model (golden/) for Python.  The contract is
// docs/formats.md.  This layer is thin: the argument checks a user meets, with
// their messages, are in python/polardot/__init__.py; the checks here keep
// the C++ safe from whatever reaches it directly.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "polardot/fig2_cycle_model.hpp"
#include "polardot/formulas.hpp"
#include "polardot/golden.hpp"
#include "polardot/shader.hpp"
#include "polardot/study_cycle_model.hpp"
#include "polardot/widths.hpp"

#ifndef POLARDOT_VERSION
#error "POLARDOT_VERSION is defined by setup.py from the project() line of CMakeLists.txt"
#endif

namespace py = pybind11;
namespace pd = polardot;

namespace {

using Codes = py::array_t<std::int64_t, py::array::c_style>;
using Words = py::array_t<std::uint32_t, py::array::c_style>;
using Vector = std::array<std::int64_t, 4>;  // alpha_n, beta_n, alpha_l, beta_l

constexpr std::array<const char*, 4> kCodeNames{"alpha_n", "beta_n", "alpha_l", "beta_l"};

// ANGLE_W and COS_W in the golden model's range (std::invalid_argument, which
// pybind11 raises as ValueError).
pd::Widths checked_widths(int angle_w, int cos_w) {
    const pd::Widths w{angle_w, cos_w};
    w.validate();
    return w;
}

pd::Formula checked_formula(const std::string& name) {
    const std::optional<pd::Formula> f = pd::parse_formula(name);
    if (!f) throw py::value_error("unknown formula '" + name + "'");
    return *f;
}

int keep_or_exact(std::optional<int> product_keep) {
    return product_keep.value_or(pd::kExactProduct);
}

// An angle code of angle_w bits (docs/formats.md, "Angles"): 0 <= code < 2^angle_w.
// The message names the code as name[index].
std::uint32_t checked_code(const pd::Widths& w, const char* name, py::ssize_t index,
                           std::int64_t value) {
    if (value < 0 || value >= std::int64_t{w.angle_codes()}) {
        throw py::value_error(std::string(name) + "[" + std::to_string(index) +
                              "] = " + std::to_string(value) + " is not an angle code of " +
                              std::to_string(w.angle_w) + " bits");
    }
    return static_cast<std::uint32_t>(value);
}

pd::AngleVector checked_vector(const pd::Widths& w, const Vector& v) {
    return {checked_code(w, "vector", 0, v[0]), checked_code(w, "vector", 1, v[1]),
            checked_code(w, "vector", 2, v[2]), checked_code(w, "vector", 3, v[3])};
}

pd::BlockInputs block_inputs(const pd::Widths& w, bool in_valid, const Vector& vector,
                             bool out_ready, bool rst_n) {
    pd::BlockInputs in;
    in.rst_n = rst_n;
    in.in_valid = in_valid;
    in.vector = checked_vector(w, vector);
    in.out_ready = out_ready;
    return in;
}

// One formula on flat arrays of codes: (7) through GoldenModel, the other
// formulas of the cost study through FormulaModel (docs/hardware.md).
class Evaluator {
public:
    Evaluator(int angle_w, int cos_w, const std::string& formula, std::optional<int> product_keep)
        : golden_(checked_widths(angle_w, cos_w)) {
        const pd::Formula f = checked_formula(formula);
        if (f != pd::Formula::paper || product_keep) {
            formula_ = std::make_unique<const pd::FormulaModel>(f, golden_.widths(),
                                                                keep_or_exact(product_keep));
        }
    }

    Codes dot(const Codes& an, const Codes& bn, const Codes& al, const Codes& bl) const {
        const py::ssize_t n = an.size();
        if (bn.size() != n || al.size() != n || bl.size() != n) {
            throw py::value_error("the four code arrays differ in size");
        }
        Codes out(n);
        const std::array<const std::int64_t*, 4> in{an.data(), bn.data(), al.data(), bl.data()};
        std::int64_t* o = out.mutable_data();
        {
            py::gil_scoped_release unlocked;  // no Python object is touched in here
            for (py::ssize_t i = 0; i < n; ++i) o[i] = one(vector_at(in, i));
        }
        return out;
    }

    Words table() const {
        const std::vector<std::uint32_t>& words = golden_.table().words();
        Words out(static_cast<py::ssize_t>(words.size()));
        std::copy(words.begin(), words.end(), out.mutable_data());
        return out;
    }

private:
    pd::AngleVector vector_at(const std::array<const std::int64_t*, 4>& in, py::ssize_t i) const {
        const pd::Widths& w = golden_.widths();
        return {checked_code(w, kCodeNames[0], i, in[0][i]),
                checked_code(w, kCodeNames[1], i, in[1][i]),
                checked_code(w, kCodeNames[2], i, in[2][i]),
                checked_code(w, kCodeNames[3], i, in[3][i])};
    }

    std::int64_t one(const pd::AngleVector& v) const {
        return formula_ ? formula_->dot(v) : golden_.dot(v);
    }

    pd::GoldenModel golden_;
    std::unique_ptr<const pd::FormulaModel> formula_;  // null: (7), the golden model
};

py::dict fig2_registers(const pd::Fig2Registers& r) {
    py::dict d;
    d["rg1"] = r.rg1;
    d["rg2"] = r.rg2;
    d["rg3"] = r.rg3;
    d["rg4"] = r.rg4;
    d["busy"] = r.busy;
    d["phase"] = r.phase;
    d["rd_valid"] = r.rd_valid;
    d["rd_sel"] = r.rd_sel;
    d["rg5"] = r.rg5;
    d["rg6"] = r.rg6;
    d["rg7"] = r.rg7;
    d["rg567_valid"] = r.rg567_valid;
    d["out_valid"] = r.out_valid;
    d["dot"] = r.dot;
    return d;
}

// Fig2CycleModel with the golden model it reads PROM1 from, owned here.
class Fig2 {
public:
    Fig2(int angle_w, int cos_w)
        : golden_(std::make_unique<const pd::GoldenModel>(checked_widths(angle_w, cos_w))),
          model_(*golden_) {}

    void step(bool in_valid, const Vector& vector, bool out_ready, bool rst_n) {
        model_.step(block_inputs(golden_->widths(), in_valid, vector, out_ready, rst_n));
    }
    bool in_ready(bool out_ready, bool rst_n) const { return model_.in_ready(out_ready, rst_n); }
    bool out_valid() const { return model_.out_valid(); }
    std::int32_t dot() const { return model_.dot(); }
    py::dict registers() const { return fig2_registers(model_.registers()); }

private:
    std::unique_ptr<const pd::GoldenModel> golden_;
    pd::Fig2CycleModel model_;
};

py::dict study_registers(const pd::StudyRegisters& r) {
    py::dict d;
    d["in_spare_valid"] = r.in_spare_valid;
    d["in_spare"] = r.in_spare;
    d["held"] = r.held;
    d["valid1"] = r.valid1;
    d["valid2"] = r.valid2;
    d["valid3"] = r.valid3;
    d["busy"] = r.busy;
    d["phase"] = r.phase;
    d["rd_valid"] = r.rd_valid;
    d["rd_idx"] = r.rd_idx;
    d["set_valid"] = r.set_valid;
    d["cos"] = py::tuple(py::cast(r.cos));
    d["stage_valid"] = r.stage_valid;
    d["out_valid"] = r.out_valid;
    d["dot"] = r.dot;
    d["out_spare_valid"] = r.out_spare_valid;
    d["out_spare"] = r.out_spare;
    return d;
}

// held_q packs the four codes into 64 bits (StudyRegisters::held).
pd::Widths study_widths(int angle_w, int cos_w) {
    const pd::Widths w = checked_widths(angle_w, cos_w);
    if (4 * w.angle_w > 64) {
        throw py::value_error(
            "the study cycle model holds 4 ANGLE_W bits in 64: ANGLE_W <= 16, got " +
            std::to_string(w.angle_w));
    }
    return w;
}

// StudyCycleModel with its formula model, owned here.
class Study {
public:
    Study(int angle_w, int cos_w, const std::string& formula, bool one_prom, int stages,
          std::optional<int> product_keep)
        : formula_(std::make_unique<const pd::FormulaModel>(
              checked_formula(formula), study_widths(angle_w, cos_w), keep_or_exact(product_keep))),
          model_(*formula_, one_prom, stages) {}

    void step(bool in_valid, const Vector& vector, bool out_ready, bool rst_n) {
        model_.step(block_inputs(formula_->widths(), in_valid, vector, out_ready, rst_n));
    }
    bool in_ready(bool out_ready, bool rst_n) const { return model_.in_ready(out_ready, rst_n); }
    // The port, out_valid_o and dot_o: the output skid buffer's spare while
    // it is full, else dot_q (rtl/polardot_skid.v, valid_o and data_o).
    bool out_valid() const {
        const pd::StudyRegisters& r = model_.registers();
        return r.out_spare_valid || r.out_valid;
    }
    std::int32_t dot() const {
        const pd::StudyRegisters& r = model_.registers();
        return r.out_spare_valid ? r.out_spare : r.dot;
    }
    py::dict registers() const { return study_registers(model_.registers()); }
    int latency() const { return model_.latency(); }
    int clocks_per_result() const { return model_.clocks_per_result(); }

private:
    std::unique_ptr<const pd::FormulaModel> formula_;
    pd::StudyCycleModel model_;
};

py::tuple formula_names() {
    py::list names;
    for (pd::Formula f : pd::kFormulas) names.append(pd::formula_name(f));
    return py::tuple(names);
}

void bind_evaluator(py::module_& m) {
    py::class_<Evaluator>(m, "Evaluator",
                          "A formula of the cost study at fixed widths, on flat int64 code "
                          "arrays (internal; use polardot.dot and polardot.table).")
        .def(py::init<int, int, const std::string&, std::optional<int>>(), py::arg("angle_w"),
             py::arg("cos_w"), py::arg("formula") = "paper", py::arg("product_keep") = py::none())
        .def("dot", &Evaluator::dot, py::arg("alpha_n"), py::arg("beta_n"), py::arg("alpha_l"),
             py::arg("beta_l"), "dot_code of each vector (four flat int64 arrays of one size).")
        .def("table", &Evaluator::table, "PROM1's 2^(ANGLE_W-2) words, uint32.");
}

// The methods the two cycle models share, named as in C++.
template <typename Model>
void bind_cycle_methods(py::class_<Model>& c) {
    c.def("step", &Model::step, py::arg("in_valid"), py::arg("vector"), py::arg("out_ready"),
          py::arg("rst_n"), "One rising clock edge (rst_n low: the reset).")
        .def("in_ready", &Model::in_ready, py::arg("out_ready"), py::arg("rst_n"),
             "in_ready during the current clock.")
        .def("out_valid", &Model::out_valid, "out_valid_o during the current clock.")
        .def("dot", &Model::dot, "dot_o during the current clock.")
        .def("registers", &Model::registers, "The registers, a dict by their C++ names.");
}

void bind_cycle_models(py::module_& m) {
    py::class_<Fig2> fig2(m, "Fig2", "Fig2CycleModel (internal; use polardot.Fig2CycleModel).");
    fig2.def(py::init<int, int>(), py::arg("angle_w"), py::arg("cos_w"));
    bind_cycle_methods(fig2);
    fig2.attr("latency") = pd::Fig2CycleModel::kLatency;
    fig2.attr("clocks_per_result") = pd::Fig2CycleModel::kClocksPerResult;

    py::class_<Study> study(m, "Study",
                            "StudyCycleModel (internal; use polardot.StudyCycleModel).");
    study.def(py::init<int, int, const std::string&, bool, int, std::optional<int>>(),
              py::arg("angle_w"), py::arg("cos_w"), py::arg("formula"), py::arg("one_prom"),
              py::arg("stages"), py::arg("product_keep") = py::none());
    bind_cycle_methods(study);
    study.def("latency", &Study::latency, "Clocks from a vector taken to its result on dot_o.")
        .def("clocks_per_result", &Study::clocks_per_result, "Sustained, without stalls.");
}

// ---------------------------------------------------------------- the shader

using Bytes = py::array_t<std::uint8_t, py::array::c_style>;
using Signed = py::array_t<std::int32_t, py::array::c_style>;

// The fields of ShaderConfig by name, in the order of the register table.
constexpr std::array<const char*, 14> kConfigNames{
    "alpha_l", "beta_l", "alpha_h", "beta_h", "base_r", "base_g", "base_b",
    "ka",      "kd",     "ks",      "bg_r",   "bg_g",   "bg_b",   "spec_bank"};

constexpr std::array<std::uint32_t pd::ShaderConfig::*, 4> kConfigAngles{
    &pd::ShaderConfig::alpha_l, &pd::ShaderConfig::beta_l, &pd::ShaderConfig::alpha_h,
    &pd::ShaderConfig::beta_h};
constexpr std::array<std::uint8_t pd::ShaderConfig::*, 9> kConfigBytes{
    &pd::ShaderConfig::base_r, &pd::ShaderConfig::base_g, &pd::ShaderConfig::base_b,
    &pd::ShaderConfig::ka,     &pd::ShaderConfig::kd,     &pd::ShaderConfig::ks,
    &pd::ShaderConfig::bg_r,   &pd::ShaderConfig::bg_g,   &pd::ShaderConfig::bg_b};

// The columns of a pixel array: s_axis_tdata's fields (PIXEL_LH: all nine).
constexpr std::array<const char*, 9> kPixelNames{"alpha_n", "beta_n", "u",       "v",     "fg",
                                                 "alpha_l", "beta_l", "alpha_h", "beta_h"};

std::int64_t checked_field(const char* name, std::int64_t value, std::int64_t hi) {
    if (value < 0 || value > hi) {
        throw py::value_error(std::string(name) + " = " + std::to_string(value) +
                              " is outside 0.." + std::to_string(hi));
    }
    return value;
}

pd::ShaderParams shader_params(int angle_w, int cos_w, const std::string& unit, int bump_log2,
                               int pert_w, int spec_a, bool pixel_lh) {
    pd::ShaderParams p;
    p.widths = pd::Widths{angle_w, cos_w};
    p.unit = pd::shader_unit_from_name(unit);
    p.bump_log2 = bump_log2;
    p.pert_w = pert_w;
    p.spec_a = spec_a;
    p.pixel_lh = pixel_lh;
    p.validate();
    return p;
}

std::vector<std::uint8_t> bank_of(const Bytes& bank) {
    return std::vector<std::uint8_t>(bank.data(), bank.data() + bank.size());
}

// ShaderModel with its tables, on arrays of pixels.
class Shader {
public:
    Shader(int angle_w, int cos_w, const std::string& unit, int bump_log2, int pert_w, int spec_a,
           bool pixel_lh, const Signed& bump, const Bytes& spec0, const Bytes& spec1)
        : model_(shader_params(angle_w, cos_w, unit, bump_log2, pert_w, spec_a, pixel_lh),
                 bump_of(bump), bank_of(spec0), bank_of(spec1)) {}

    // Every step of every pixel: a dict of arrays named as ShaderSteps' fields.
    py::dict steps(const std::map<std::string, std::int64_t>& config_fields,
                   const Codes& pixels) const {
        const pd::ShaderConfig config = config_of(config_fields);
        const pd::ShaderParams& p = model_.params();
        const py::ssize_t columns = p.pixel_lh ? 9 : 5;
        if (pixels.ndim() != 2 || pixels.shape(1) != columns) {
            throw py::value_error("pixels must be an (N, " + std::to_string(columns) +
                                  ") int64 array");
        }
        const py::ssize_t n = pixels.shape(0);
        const std::int64_t code_max = std::int64_t{p.widths.angle_codes()} - 1;
        std::vector<pd::ShaderPixelIn> in(static_cast<std::size_t>(n));
        const std::int64_t* d = pixels.data();
        for (py::ssize_t i = 0; i < n; ++i) {
            const std::int64_t* row = d + i * columns;
            const std::int64_t hi[9] = {code_max, code_max, 255,      255,     1,
                                        code_max, code_max, code_max, code_max};
            for (py::ssize_t k = 0; k < columns; ++k) {
                if (row[k] < 0 || row[k] > hi[k]) {
                    throw py::value_error(std::string(kPixelNames[k]) + "[" + std::to_string(i) +
                                          "] = " + std::to_string(row[k]) + " is outside 0.." +
                                          std::to_string(hi[k]));
                }
            }
            pd::ShaderPixelIn& px = in[static_cast<std::size_t>(i)];
            px.alpha_n = static_cast<std::uint32_t>(row[0]);
            px.beta_n = static_cast<std::uint32_t>(row[1]);
            px.u = static_cast<std::uint32_t>(row[2]);
            px.v = static_cast<std::uint32_t>(row[3]);
            px.fg = row[4] != 0;
            if (p.pixel_lh) {
                px.alpha_l = static_cast<std::uint32_t>(row[5]);
                px.beta_l = static_cast<std::uint32_t>(row[6]);
                px.alpha_h = static_cast<std::uint32_t>(row[7]);
                px.beta_h = static_cast<std::uint32_t>(row[8]);
            }
        }
        static const char* const names[] = {"alpha_p",    "beta_p", "nl",  "nh", "d", "h",
                                            "spec_index", "s",      "lum", "r",  "g", "b"};
        constexpr std::size_t kSteps = std::size(names);
        std::vector<Codes> out;
        out.reserve(kSteps);
        std::array<std::int64_t*, kSteps> o{};
        for (std::size_t k = 0; k < kSteps; ++k) o[k] = out.emplace_back(n).mutable_data();
        {
            py::gil_scoped_release unlocked;
            for (py::ssize_t i = 0; i < n; ++i) {
                const pd::ShaderSteps st = model_.steps(config, in[static_cast<std::size_t>(i)]);
                const std::int64_t v[] = {
                    st.alpha_p,    st.beta_p, st.nl,
                    st.nh,         st.d,      st.h,
                    st.spec_index, st.s,      static_cast<std::int64_t>(st.lum),
                    st.out.r,      st.out.g,  st.out.b};
                for (std::size_t k = 0; k < std::size(names); ++k) o[k][i] = v[k];
            }
        }
        py::dict result;
        for (std::size_t k = 0; k < std::size(names); ++k) result[names[k]] = out[k];
        return result;
    }

    Codes dot(const Codes& ap, const Codes& bp, const Codes& ax, const Codes& bx) const {
        const py::ssize_t n = ap.size();
        if (bp.size() != n || ax.size() != n || bx.size() != n) {
            throw py::value_error("the four code arrays differ in size");
        }
        const pd::Widths& w = model_.params().widths;
        static const char* const names[] = {"alpha_p", "beta_p", "alpha_x", "beta_x"};
        const std::array<const std::int64_t*, 4> in{ap.data(), bp.data(), ax.data(), bx.data()};
        for (std::size_t k = 0; k < 4; ++k) {
            for (py::ssize_t i = 0; i < n; ++i) checked_code(w, names[k], i, in[k][i]);
        }
        Codes out(n);
        std::int64_t* o = out.mutable_data();
        {
            py::gil_scoped_release unlocked;
            for (py::ssize_t i = 0; i < n; ++i) {
                o[i] = model_.dot(
                    static_cast<std::uint32_t>(in[0][i]), static_cast<std::uint32_t>(in[1][i]),
                    static_cast<std::uint32_t>(in[2][i]), static_cast<std::uint32_t>(in[3][i]));
            }
        }
        return out;
    }

private:
    static std::vector<pd::BumpEntry> bump_of(const Signed& bump) {
        if (bump.ndim() != 2 || bump.shape(1) != 2) {
            throw py::value_error("bump must be an (N, 2) int32 array of (d_alpha, d_beta)");
        }
        std::vector<pd::BumpEntry> t(static_cast<std::size_t>(bump.shape(0)));
        for (std::size_t i = 0; i < t.size(); ++i) {
            t[i].d_alpha = bump.data()[2 * i];
            t[i].d_beta = bump.data()[2 * i + 1];
        }
        return t;
    }

    pd::ShaderConfig config_of(const std::map<std::string, std::int64_t>& fields) const {
        const std::int64_t code_max = std::int64_t{model_.params().widths.angle_codes()} - 1;
        pd::ShaderConfig c;
        for (const auto& field : fields) {
            const std::string& name = field.first;
            const std::int64_t value = field.second;
            const auto at = std::find_if(kConfigNames.begin(), kConfigNames.end(),
                                         [&](const char* n) { return name == n; });
            if (at == kConfigNames.end()) {
                throw py::value_error("unknown config field '" + name + "'");
            }
            const std::size_t k = static_cast<std::size_t>(at - kConfigNames.begin());
            const std::int64_t hi = k < 4 ? code_max : k == 13 ? 1 : 255;
            const auto v = checked_field(name.c_str(), value, hi);
            if (k < 4) {
                c.*kConfigAngles[k] = static_cast<std::uint32_t>(v);
            } else if (k < 13) {
                c.*kConfigBytes[k - 4] = static_cast<std::uint8_t>(v);
            } else {
                c.spec_bank = static_cast<int>(v);
            }
        }
        return c;
    }

    pd::ShaderModel model_;
};

Bytes blinn_bank(int spec_a, double exponent) {
    const std::vector<std::uint8_t> bank = pd::blinn_spec_bank(spec_a, exponent);
    Bytes out(static_cast<py::ssize_t>(bank.size()));
    std::copy(bank.begin(), bank.end(), out.mutable_data());
    return out;
}

Signed dimple_table(int angle_w, int cos_w, int bump_log2, int pert_w, double strength) {
    const pd::ShaderParams p =
        shader_params(angle_w, cos_w, "paper7", bump_log2, pert_w, std::min(10, cos_w), false);
    const std::vector<pd::BumpEntry> t = pd::dimple_bump_table(p, strength);
    Signed out({static_cast<py::ssize_t>(t.size()), py::ssize_t{2}});
    std::int32_t* o = out.mutable_data();
    for (std::size_t i = 0; i < t.size(); ++i) {
        o[2 * i] = t[i].d_alpha;
        o[2 * i + 1] = t[i].d_beta;
    }
    return out;
}

void bind_shader(py::module_& m) {
    py::class_<Shader>(m, "Shader",
                       "ShaderModel with its tables (internal; use polardot.shade and "
                       "polardot.shader_dot).")
        .def(py::init<int, int, const std::string&, int, int, int, bool, const Signed&,
                      const Bytes&, const Bytes&>(),
             py::arg("angle_w"), py::arg("cos_w"), py::arg("unit"), py::arg("bump_log2"),
             py::arg("pert_w"), py::arg("spec_a"), py::arg("pixel_lh"), py::arg("bump"),
             py::arg("spec0"), py::arg("spec1"))
        .def("steps", &Shader::steps, py::arg("config"), py::arg("pixels"),
             "Every step of every pixel (an (N, 5) or, PIXEL_LH, (N, 9) int64 array), a dict "
             "of int64 arrays.")
        .def("dot", &Shader::dot, py::arg("alpha_p"), py::arg("beta_p"), py::arg("alpha_x"),
             py::arg("beta_x"), "The unit's dot product (four flat int64 arrays of one size).");
    m.def("blinn_spec_bank", &blinn_bank, py::arg("spec_a"), py::arg("exponent"),
          "blinn_spec_bank(): one bank of 2^spec_a uint8 words (internal).");
    m.def("dimple_bump_table", &dimple_table, py::arg("angle_w"), py::arg("cos_w"),
          py::arg("bump_log2"), py::arg("pert_w"), py::arg("strength"),
          "dimple_bump_table(): (2^(2B), 2) int32 (d_alpha, d_beta) (internal).");
    py::tuple units(3);
    for (int u = 0; u < 3; ++u) units[u] = pd::shader_unit_name(static_cast<pd::ShaderUnit>(u));
    m.attr("SHADER_UNITS") = units;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
    m.doc() =
        "The C++ golden model of polardot (golden/, docs/formats.md), bound with pybind11. "
        "Internal: the package polardot is its interface.";
    m.attr("__version__") = POLARDOT_VERSION;
    m.attr("MIN_ANGLE_W") = pd::Widths::kMinAngleW;
    m.attr("MAX_ANGLE_W") = pd::Widths::kMaxAngleW;
    m.attr("MIN_COS_W") = pd::Widths::kMinCosW;
    m.attr("MAX_COS_W") = pd::Widths::kMaxCosW;
    m.attr("FORMULAS") = formula_names();
    bind_evaluator(m);
    bind_cycle_models(m);
    bind_shader(m);
}
