// SPDX-License-Identifier: Apache-2.0
// The blocks' contract at elaboration (rtl/polardot_check.v, rtl/polardot_check_axis.v): every
// parameter outside its supported range, a FORMULA that is none of the
// study's, register stages asked of a formula without them, and an empty
// table name, stops Verilator, Icarus and Yosys with a message naming it; a
// missing table stops each of them too; the supported extremes elaborate.
// The ranges of ANGLE_W and COS_W are the golden model's (Widths::validate).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "polardot/manifest.hpp"
#include "polardot/widths.hpp"
#include "tb_common.hpp"

using namespace polardot;

namespace {

const std::string kRtl = POLARDOT_RTL_DIR;
const std::string kProm = kRtl + "/prom/polardot_cos_a12_c12.hex";
const std::string kPromDir = kRtl + "/prom";

using tb::TempDir;

struct Result {
    int status;          // exit status; -1 when killed by a signal (Verilator's $fatal aborts)
    std::string output;  // standard output and error
};

// Runs a shell command with its output captured.
Result run(const std::string& cmd, const TempDir& dir) {
    const std::string log = dir.path + "/out.log";
    const int status = tb::run_shell("( " + cmd + " ) > '" + log + "' 2>&1");
    return {status, tb::read_file(log)};
}

// The RTL files: every file of every block in rtl/blocks.json, in the
// manifest's order, which every tool accepts (each top elaborates only what
// it instantiates).
bool shader_top(const std::string& top) {
    return top.rfind("polardot_shader", 0) == 0 || top == "polardot_ram" ||
           top == "polardot_check_file";
}
// The video board's core and its units (the manifest's fileset "video").
bool video_top(const std::string& top) {
    return top.rfind("polardot_video", 0) == 0 || top == "polardot_sphere_src" ||
           top == "polardot_dither4" || top == "polardot_crc32";
}
std::string rtl_files(const std::string& top) {
    if (video_top(top)) return std::string(" ") + manifest::kVideoFiles;
    if (shader_top(top)) return std::string(" ") + manifest::kShaderFiles;
    return std::string(" ") + manifest::kAllFiles + " " + manifest::kBoardFiles;
}

// Does the top have a PROM table parameter (PROM_FILE, or MEM_FILE for the ROM)?
std::string table_param(const std::string& top) {
    if (top == "polardot_rom") return "MEM_FILE";
    for (const char* t : {"polardot_fig2", "polardot_pipe", "polardot_polar", "polardot_paper_fast",
                          "polardot_cos", "polardot_shell", "polardot_axis", "polardot_board",
                          "polardot_shader_dot7", "polardot_shader_dot_ikedo",
                          "polardot_shader_dot_cart"}) {
        if (top == t) return "PROM_FILE";
    }
    return "";
}

using Params = std::vector<std::pair<std::string, std::string>>;

// A top at some parameters; the table parameter is set to the real table
// unless `empty_table`, which leaves it at its default "".
struct Elab {
    std::string top;
    Params params;
    bool empty_table = false;

    std::string empty_file{};  // the shader, the video board: which table is left empty

    Params all() const {
        Params p = params;
        const std::string t = table_param(top);
        if (!t.empty() && !empty_table) p.emplace_back(t, "\"" + kProm + "\"");
        std::vector<std::pair<const char*, std::string>> tables;
        if (top == "polardot_shader") {
            tables = {{"PROM_FILE", kProm},
                      {"BUMP_FILE", kPromDir + "/polardot_shader_bump_b5_p8.hex"},
                      {"SPEC_FILE", kPromDir + "/polardot_shader_spec_s10.hex"}};
        } else if (top == "polardot_video_board") {
            tables = {{"PROM_FILE", kProm},
                      {"BUMP_FILE", kPromDir + "/polardot_shader_bump_b4_p8.hex"},
                      {"SPEC_FILE", kPromDir + "/polardot_shader_spec_s10.hex"},
                      {"LINE_FILE", kPromDir + "/polardot_video_line_r200.hex"},
                      {"ASIN_FILE", kPromDir + "/polardot_video_asin_q9.hex"}};
        } else if (top == "polardot_sphere_src") {
            tables = {{"LINE_FILE", kPromDir + "/polardot_video_line_r200.hex"},
                      {"ASIN_FILE", kPromDir + "/polardot_video_asin_q9.hex"}};
        }
        for (const auto& [name, path] : tables)
            if (empty_file != name) p.emplace_back(name, "\"" + path + "\"");
        return p;
    }
};

// Every block with angle inputs, as elaborated for the tests: the polar
// study block at each FORMULA.
std::vector<Elab> angle_blocks() {
    std::vector<Elab> v{{"polardot_fig2", {}}, {"polardot_pipe", {}}};
    for (const char* f : {"2", "3", "5", "7"}) v.push_back({"polardot_polar", {{"FORMULA", f}}});
    v.push_back({"polardot_paper_fast", {}});
    return v;
}

// "top NAME=VALUE ...", for the messages.
std::string describe(const Elab& e) {
    std::string s = e.top;
    for (const auto& [k, v] : e.params) s += " " + k + "=" + v;
    return s;
}

Result verilator(const Elab& e, const TempDir& dir) {
    std::string cmd = std::string(POLARDOT_VERILATOR) + " --lint-only -Wall " + kRtl + "/lint.vlt" +
                      rtl_files(e.top) + " --top-module " + e.top;
    for (const auto& [k, v] : e.all()) cmd += " '-G" + k + "=" + v + "'";
    return run(cmd, dir);
}

// iverilog, then (if it compiled) vvp: Icarus 11 reports at time 0.
Result icarus(const Elab& e, const TempDir& dir) {
    std::string cmd =
        std::string(POLARDOT_IVERILOG) + " -g2005 -o '" + dir.path + "/e.vvp' -s " + e.top;
    for (const auto& [k, v] : e.all()) cmd += " '-P" + e.top + "." + k + "=" + v + "'";
    cmd += rtl_files(e.top) + " && " + POLARDOT_VVP + " -n '" + dir.path + "/e.vvp'";
    return run(cmd, dir);
}

// read_verilog -defer, chparam, hierarchy, proc (as synth/synth.sh reads the RTL).
Result yosys(const Elab& e, const TempDir& dir) {
    std::string script = "read_verilog -defer" + rtl_files(e.top) + "\n";
    if (!e.all().empty()) {
        script += "chparam";
        for (const auto& [k, v] : e.all()) script += " -set " + k + " " + v;
        script += " " + e.top + "\n";
    }
    script += "hierarchy -check -top " + e.top + "\nproc\n";
    std::ofstream(dir.path + "/e.ys") << script;
    return run(std::string(POLARDOT_YOSYS) + " -s '" + dir.path + "/e.ys'", dir);
}

// One rejected value: the top, the parameter and value, and the range the
// message must state ("" for an empty table); or, for a value that is not
// outside a range (FORMULA, the rule between FORMULA and STAGES or
// MUL_CHUNKS), the messages themselves.
struct Rejected {
    std::string top;
    std::string param;
    std::string value;         // as written to the tool; "" with param = table: left empty
    std::string range;         // "[lo, hi]"; "" for an empty table or a message given below
    Params with{};             // set alongside (the FORMULA of a rule)
    std::string sim_text{};    // Verilator's and Icarus' message, when not a range's
    std::string yosys_text{};  // Yosys' message, when not a range's
};

std::string range(int lo, int hi) {
    return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

// Every parameter of every module, one step outside each end of its range,
// and each table parameter left empty.  ANGLE_W and COS_W from the golden
// model's limits: the RTL must reject exactly what Widths::validate rejects.
std::vector<Rejected> rejected_values() {
    const int a0 = Widths::kMinAngleW, a1 = Widths::kMaxAngleW;
    const int c0 = Widths::kMinCosW, c1 = Widths::kMaxCosW;
    std::vector<Rejected> v;
    auto both = [&](const std::string& top, const std::string& p, int lo, int hi) {
        v.push_back({top, p, std::to_string(lo - 1), range(lo, hi)});
        v.push_back({top, p, std::to_string(hi + 1), range(lo, hi)});
    };
    for (const char* top : {"polardot_fig2", "polardot_pipe", "polardot_polar",
                            "polardot_paper_fast", "polardot_cos", "polardot_shell",
                            "polardot_axis"}) {
        both(top, "ANGLE_W", a0, a1);
        both(top, "COS_W", c0, c1);
        v.push_back({top, "PROM_FILE", "", ""});
    }
    for (const char* top :
         {"polardot_cart", "polardot_combine", "polardot_combine_kim", "polardot_combine_ikedo",
          "polardot_combine_pts", "polardot_combine_cart"}) {
        both(top, "COS_W", c0, c1);
    }
    for (const char* top : {"polardot_polar", "polardot_shell"}) {
        both(top, "ONE_PROM", 0, 1);
    }
    both("polardot_polar", "STAGES", 0, 3);
    both("polardot_polar", "MUL_CHUNKS", 1, 4);
    both("polardot_shell", "STAGES", 0, 3);
    // KEEP's range follows COS_W (12 here): [2 - COS_W, COS_W].
    both("polardot_polar", "KEEP", -10, 12);
    both("polardot_combine_kim", "KEEP", -10, 12);
    both("polardot_combine_ikedo", "KEEP", -10, 12);
    for (const char* top : {"polardot_combine_kim", "polardot_combine_ikedo",
                            "polardot_combine_pts", "polardot_combine_cart", "polardot_cart"}) {
        both(top, "STAGES", 0, 3);
        both(top, "MUL_CHUNKS", 1, 4);
    }
    // Values no range describes, with their messages: each FORMULA next to
    // one of the study's polar formulas (2, 3, 5, 7) that is none of them;
    // and for (5) and (7), KEEP one step below COS_W (only (2) and (3)
    // multiply a product again).
    const std::string check = " (rtl/polardot_check.v)";
    auto polar = [&](const std::string& p, const std::string& value, const Params& with,
                     const std::string& sim, const std::string& yosys) {
        v.push_back({"polardot_polar", p, value, "", with, sim + check, yosys + check});
    };
    for (const std::string f : {"1", "4", "6", "8"}) {
        polar(
            "FORMULA", f, {},
            "polardot_polar: FORMULA = " + f + " is not a polar formula of the study: 2, 3, 5 or 7",
            "polardot: FORMULA is not a polar formula of the study: 2, 3, 5 or 7");
    }
    for (const std::string f : {"5", "7"}) {
        polar("KEEP", "11", {{"FORMULA", f}},
              "polardot_polar: KEEP = 11 needs FORMULA 2 or 3; FORMULA = " + f +
                  " multiplies no product again, KEEP = COS_W = 12",
              "polardot: KEEP below COS_W needs FORMULA 2 or 3");
    }
    both("polardot_combine", "STAGES", 0, 3);
    both("polardot_combine", "MUL_CHUNKS", 1, 4);
    both("polardot_outstage", "STAGES", 0, 3);
    both("polardot_outstage", "WIDTH", 1, 128);
    both("polardot_mul", "CHUNKS", 1, 4);
    both("polardot_mul", "REG", 0, 1);
    both("polardot_mul", "A_W", c0 + 1, 2 * c1 + 2);
    both("polardot_mul", "B_W", c0 + 1, 2 * c1 + 2);
    both("polardot_pipereg", "WIDTH", 1, 128);
    both("polardot_pipereg", "ENABLE", 0, 1);
    both("polardot_shell", "LOOKUPS", 2, 5);
    both("polardot_shell", "IN_W", 1, 4 * a1);
    both("polardot_rom", "WIDTH", 1, 128);
    both("polardot_rom", "ADDR_W", a0 - 2, a1 - 2);
    v.push_back({"polardot_rom", "MEM_FILE", "", ""});
    // The AXI4-Stream wrapper and its FIFO: their own ranges are in
    // rtl/polardot_check_axis.v, whose messages name that file.
    const std::string axis_file = " is outside its supported range";
    auto axis = [&](const std::string& top, const std::string& p, int lo, int hi) {
        for (const int value : {lo - 1, hi + 1}) {
            const std::string val = std::to_string(value);
            v.push_back({top, p, val, "", {},
                         top + ": " + p + " = " + val + axis_file + " " + range(lo, hi) +
                             " (rtl/polardot_check_axis.v)",
                         "polardot: " + p + axis_file + " (rtl/polardot_check_axis.v)"});
        }
    };
    axis("polardot_axis", "DESIGN", 0, 2);
    axis("polardot_axis", "DEPTH", 2, 64);
    for (const char* p : {"ID_W", "USER_W"}) axis("polardot_axis", p, 1, 128);
    for (const char* p : {"LAST_EN", "ID_EN", "USER_EN"}) axis("polardot_axis", p, 0, 1);
    axis("polardot_fifo", "DEPTH", 2, 64);
    both("polardot_fifo", "WIDTH", 1, 128);
    // The board's modules: one rtl/polardot_check_range.v per parameter.
    auto board = [&](const std::string& top, const std::string& p, const std::string& name,
                     const std::string& value, const std::string& shown, int lo, int hi) {
        v.push_back({top, p, value, "", {},
                     top + ": " + name + " = " + shown + axis_file + " " + range(lo, hi),
                     "polardot: " + name + axis_file + " (rtl/polardot_check_range.v)"});
    };
    auto board_both = [&](const std::string& top, const std::string& p, int lo, int hi) {
        for (const int value : {lo - 1, hi + 1}) {
            board(top, p, p, std::to_string(value), std::to_string(value), lo, hi);
        }
    };
    // CLK_HZ below its range at 9600 baud (else the clocks per bit are out
    // of range too), VEC_DEPTH above it is polardot_fifo's DEPTH as well.
    v.push_back({"polardot_board", "CLK_HZ", "999999", "", {{"BAUD", "9600"}},
                 "polardot_board: CLK_HZ = 999999" + axis_file + " " + range(1000000, 400000000),
                 "polardot: CLK_HZ" + axis_file + " (rtl/polardot_check_range.v)"});
    board("polardot_board", "CLK_HZ", "CLK_HZ", "400000001", "400000001", 1000000, 400000000);
    board("polardot_board", "VEC_DEPTH", "VEC_DEPTH", "3", "3", 4, 64);
    board_both("polardot_board", "ACT_HOLD", 1, 1 << 25);
    // BAUD through what it sets: at 48 MHz, 16 Mbaud is 3 clocks a bit, and
    // 2.9 Mbaud is 17 clocks, 2.7 % off.
    board("polardot_board", "BAUD", "CLK_HZ / BAUD", "16000000", "3", 4, 65535);
    board("polardot_board", "BAUD", "the baud rate's error in per mille", "2900000", "27", 0, 20);
    for (const char* top : {"polardot_uart_rx", "polardot_uart_tx"}) {
        board_both(top, "CLKS_PER_BIT", 4, 65535);
    }
    board_both("polardot_por", "HOLD", 2, 1 << 24);
    // The shader's modules: one polardot_check_range per parameter too
    // (docs/formats.md, "The shader"), polardot_check_file for its tables.
    // Below ANGLE_W's and COS_W's ranges with PERT_W and SPEC_A inside theirs
    // (which follow them): Yosys stops at the first message.
    v.push_back({"polardot_shader", "ANGLE_W", "3", "", {{"PERT_W", "2"}},
                 "polardot_shader: ANGLE_W = 3" + axis_file + " " + range(4, 16),
                 "polardot: ANGLE_W" + axis_file + " (rtl/polardot_check_range.v)"});
    board("polardot_shader", "ANGLE_W", "ANGLE_W", "17", "17", 4, 16);
    v.push_back({"polardot_shader", "COS_W", "7", "", {{"SPEC_A", "4"}},
                 "polardot_shader: COS_W = 7" + axis_file + " " + range(8, 16),
                 "polardot: COS_W" + axis_file + " (rtl/polardot_check_range.v)"});
    board("polardot_shader", "COS_W", "COS_W", "17", "17", 8, 16);
    board_both("polardot_shader", "UNIT", 0, 2);
    board_both("polardot_shader", "BUMP_LOG2", 1, 8);
    board_both("polardot_shader", "PERT_W", 2, 12);
    board("polardot_shader", "SPEC_A", "SPEC_A", "3", "3", 4, 10);
    board("polardot_shader", "SPEC_A", "SPEC_A", "11", "11", 4, 10);
    v.push_back({"polardot_shader", "SPEC_A", "9", "", {{"COS_W", "8"}},
                 "polardot_shader: SPEC_A = 9" + axis_file + " " + range(4, 8),
                 "polardot: SPEC_A" + axis_file + " (rtl/polardot_check_range.v)"});
    board("polardot_shader", "PIXEL_LH", "PIXEL_LH (UNIT 1 holds one light in its RAMs)", "2", "2", 0,
          1);
    v.push_back({"polardot_shader", "PIXEL_LH", "1", "", {{"UNIT", "1"}},
                 "polardot_shader: PIXEL_LH (UNIT 1 holds one light in its RAMs) = 1" + axis_file +
                     " " + range(0, 0),
                 "polardot: PIXEL_LH (UNIT 1 holds one light in its RAMs)" + axis_file +
                     " (rtl/polardot_check_range.v)"});
    for (const char* table : {"BUMP_FILE", "SPEC_FILE"}) {
        v.push_back({"polardot_shader", table, "", "", {},
                     std::string("polardot_shader: ") + table + " is empty; give the absolute path",
                     std::string("polardot: ") + table + " is empty; give the absolute path"});
    }
    board_both("polardot_shader_regs", "ANGLE_W", 4, 16);
    board_both("polardot_shader_regs", "SPEC_A", 4, 10);
    for (const char* unit : {"polardot_shader_dot7", "polardot_shader_dot_ikedo"}) {
        board_both(unit, "ANGLE_W", 4, 16);
        board_both(unit, "COS_W", 8, 16);
        board_both(unit, "MUL_CHUNKS", 1, 4);
    }
    board_both("polardot_ram", "WIDTH", 1, 64);
    board_both("polardot_ram", "ADDR_W", 1, 16);
    // The video board (docs/formats.md, "The video board"): its core's own
    // parameters and tables, the beam's counts, the scene's.
    board("polardot_video_board", "ALPHA_L", "ALPHA_L", "-1", "-1", 0, 4095);
    board("polardot_video_board", "ALPHA_L", "ALPHA_L", "4096", "4096", 0, 4095);
    board("polardot_video_board", "BETA_L0", "BETA_L0", "4096", "4096", 0, 4095);
    board_both("polardot_video_board", "STEP", -4095, 4095);
    board_both("polardot_video_board", "FIFO_LOG2", 6, 8);
    for (const char* table : {"LINE_FILE", "ASIN_FILE"}) {
        for (const char* top : {"polardot_video_board", "polardot_sphere_src"}) {
            v.push_back({top, table, "", "", {},
                         std::string("polardot_sphere_src: ") + table + " is empty; give the absolute path",
                         std::string("polardot: ") + table + " is empty; give the absolute path"});
        }
    }
    v.push_back({"polardot_video_board", "BUMP_FILE", "", "", {},
                 "polardot_shader: BUMP_FILE is empty; give the absolute path",
                 "polardot: BUMP_FILE is empty; give the absolute path"});
    // The beam: each count below its range alone; above it, with the
    // others at their smallest, so that the line or frame still fits 4096
    // (H_ACTIVE, V_ACTIVE) or does not (the porches and syncs: Yosys then
    // stops at the total's message, the simulators print both).
    const std::string vt = "polardot_video_timing";
    const std::string total_msg = " is outside its supported range (rtl/polardot_check_range.v)";
    for (const char* d : {"H", "V"}) {
        const std::string a = std::string(d) + "_ACTIVE", f = std::string(d) + "_FRONT",
                          sy = std::string(d) + "_SYNC", b = std::string(d) + "_BACK";
        const std::string total = a + " + " + f + " + " + sy + " + " + b;
        const Params smallest{{f, "0"}, {sy, "1"}, {b, "0"}};
        board(vt, a, a, "0", "0", 1, 4093);
        v.push_back({vt, a, "4094", "", smallest, vt + ": " + a + " = 4094" + axis_file + " " + range(1, 4093),
                     "polardot: " + a + total_msg});
        board(vt, f, f, "-1", "-1", 0, 4094);
        board(vt, sy, sy, "0", "0", 1, 4095);
        board(vt, b, b, "-1", "-1", 0, 4094);
        for (const auto& [p, hi, with] :
             {std::tuple{f, 4094, Params{{a, "1"}, {sy, "1"}, {b, "0"}}},
              std::tuple{sy, 4095, Params{{a, "1"}, {f, "0"}, {b, "0"}}},
              std::tuple{b, 4094, Params{{a, "1"}, {f, "0"}, {sy, "1"}}}}) {
            const int lo = p == sy ? 1 : 0;
            const std::string val = std::to_string(hi + 1);
            v.push_back({vt, p, val, "", with, vt + ": " + p + " = " + val + axis_file + " " + range(lo, hi),
                         "polardot: " + total + total_msg});
        }
        // The counts each in range, their sum not: 4093 + 1 + 1 + 2 = 4097.
        v.push_back({vt, b, "2", "", {{a, "4093"}, {f, "1"}, {sy, "1"}},
                     vt + ": " + total + " = 4097" + axis_file + " " + range(2, 4096),
                     "polardot: " + total + total_msg});
    }
    board_both(vt, "HSYNC_POL", 0, 1);
    board_both(vt, "VSYNC_POL", 0, 1);
    for (const char* p : {"H_ACTIVE", "V_ACTIVE"}) board_both("polardot_sphere_src", p, 1, 4095);
    for (const char* p : {"CX", "CY"}) board_both("polardot_sphere_src", p, 0, 4095);
    board_both("polardot_sphere_src", "R", 1, 256);
    return v;
}

Elab elab_of(const Rejected& r) {
    Elab e{r.top, r.with, false};
    if (r.param == table_param(r.top)) {
        e.empty_table = true;
    } else if ((r.top == "polardot_shader" || r.top == "polardot_video_board" ||
                r.top == "polardot_sphere_src") &&
               r.value.empty()) {
        e.empty_file = r.param;
    } else {
        e.params.emplace_back(r.param, r.value);
    }
    return e;
}

// The simulators' message (Verilator, Icarus): module, parameter, value, range.
std::string sim_message(const Rejected& r) {
    if (!r.sim_text.empty()) return r.sim_text;
    if (r.range.empty()) return r.top + ": " + r.param + " is empty; give the absolute path";
    return r.top + ": " + r.param + " = " + r.value + " is outside its supported range " + r.range +
           " (rtl/polardot_check.v)";
}

// Yosys 0.23 prints an elaboration $error's text without its arguments.
std::string yosys_message(const Rejected& r) {
    if (!r.yosys_text.empty()) return "ERROR: " + r.yosys_text;
    if (r.range.empty()) return "ERROR: polardot: PROM_FILE is empty; give the absolute path";
    return "ERROR: polardot: " + r.param + " is outside its supported range (rtl/polardot_check.v)";
}

template <class Tool>
void check_rejects(Tool tool, const char* name, bool negatives, bool (*skip)(const Rejected&)) {
    TempDir dir;
    int checked = 0;
    for (const Rejected& r : rejected_values()) {
        if (!negatives && !r.value.empty() && r.value[0] == '-') continue;
        if (skip != nullptr && skip(r)) continue;
        const Result res = tool(elab_of(r), dir);
        const std::string want = std::string(name) == "yosys" ? yosys_message(r) : sim_message(r);
        std::string with;
        for (const auto& [k, val] : r.with) with += " " + k + "=" + val;
        INFO(name << ": " << r.top << with << " " << r.param << "="
                  << (r.value.empty() ? "\"\"" : r.value) << "\nexpected: " << want
                  << "\n--- output ---\n"
                  << res.output);
        CHECK(res.status != 0);
        CHECK(res.output.find(want) != std::string::npos);
        ++checked;
    }
    CHECK(checked > 60);
}

}  // namespace

TEST_CASE("the RTL's ranges of ANGLE_W and COS_W are the golden model's", "[elab]") {
    const std::string rtl = tb::read_file(kRtl + "/polardot_check.v");
    REQUIRE_FALSE(rtl.empty());
    auto localparam = [&](const std::string& name) {
        const std::regex re("localparam integer " + name + " = (-?\\d+);");
        std::smatch m;
        REQUIRE(std::regex_search(rtl, m, re));
        return std::stoi(m[1]);
    };
    CHECK(localparam("AngleWMin") == Widths::kMinAngleW);
    CHECK(localparam("AngleWMax") == Widths::kMaxAngleW);
    CHECK(localparam("CosWMin") == Widths::kMinCosW);
    CHECK(localparam("CosWMax") == Widths::kMaxCosW);
    // And Widths::validate draws the line at the same places.
    CHECK_NOTHROW(Widths{Widths::kMinAngleW, Widths::kMinCosW}.validate());
    CHECK_NOTHROW(Widths{Widths::kMaxAngleW, Widths::kMaxCosW}.validate());
    CHECK_THROWS(Widths{Widths::kMinAngleW - 1, 12}.validate());
    CHECK_THROWS(Widths{Widths::kMaxAngleW + 1, 12}.validate());
    CHECK_THROWS(Widths{12, Widths::kMinCosW - 1}.validate());
    CHECK_THROWS(Widths{12, Widths::kMaxCosW + 1}.validate());
}

TEST_CASE("verilator rejects every out-of-range parameter and an empty PROM_FILE, naming it",
          "[elab]") {
    check_rejects(verilator, "verilator", true, nullptr);
}

TEST_CASE("icarus rejects every out-of-range parameter and an empty PROM_FILE at time 0",
          "[elab]") {
    // A width of 0 on the shell's generic WIDTH/IN_W, on the wrapper's ID_W
    // and USER_W and on the FIFO's WIDTH: Icarus stops the compile itself
    // ("Concatenation repeat may not be zero", "Indexed part widths must be
    // constant and greater than zero") before any check can run; non-zero
    // status all the same (checked here).
    auto zero_width = [](const Rejected& r) {
        return r.value == "0" && ((r.param == "WIDTH" && r.top == "polardot_outstage") ||
                                  (r.param == "IN_W" && r.top == "polardot_shell") ||
                                  (r.param == "ID_W" && r.top == "polardot_axis") ||
                                  (r.param == "USER_W" && r.top == "polardot_axis") ||
                                  (r.param == "WIDTH" && r.top == "polardot_fifo"));
    };
    TempDir dir;
    int zero = 0;
    for (const Rejected& r : rejected_values()) {
        if (!zero_width(r)) continue;
        const Result res = icarus(elab_of(r), dir);
        INFO(r.top << " " << r.param << "=0\n" << res.output);
        CHECK(res.status != 0);
        CHECK((res.output.find("Concatenation repeat may not be zero") != std::string::npos ||
               res.output.find("Indexed part widths must be constant and greater than zero") !=
                   std::string::npos));
        ++zero;
    }
    CHECK(zero == 5);
    check_rejects(icarus, "icarus", true, +zero_width);
}

TEST_CASE("yosys rejects every out-of-range parameter and an empty PROM_FILE", "[elab]") {
    // chparam cannot set a negative value; an ROM of 2^23 words is not built
    // just to be rejected (its $readmemh would fill it first).
    check_rejects(yosys, "yosys", false, [](const Rejected& r) {
        return r.top == "polardot_rom" && r.param == "ADDR_W" && r.value != "0";
    });
}

TEST_CASE("each tool accepts the supported extremes", "[elab]") {
    TempDir dir;
    const std::string a0 = std::to_string(Widths::kMinAngleW),
                      a1 = std::to_string(Widths::kMaxAngleW),
                      c0 = std::to_string(Widths::kMinCosW), c1 = std::to_string(Widths::kMaxCosW);
    SECTION("verilator: every block at the smallest and largest widths, lint clean") {
        for (const Elab& block : angle_blocks()) {
            for (const auto& [a, c] : {std::pair{a0, c0}, std::pair{a1, c1}}) {
                Elab e = block;
                e.params.emplace_back("ANGLE_W", a);
                e.params.emplace_back("COS_W", c);
                const Result r = verilator(e, dir);
                INFO(describe(block) << " at " << a << "/" << c << "\n" << r.output);
                CHECK(r.status == 0);
            }
        }
        for (const std::string& c : {c0, c1}) {
            const Result r = verilator({"polardot_cart", {{"COS_W", c}}}, dir);
            INFO("polardot_cart at COS_W " << c << "\n" << r.output);
            CHECK(r.status == 0);
        }
        // FORMULA 7 at its most stages and slices in both modes; the other
        // formulas at MUL_CHUNKS 1 (below the default, which they ignore).
        for (const char* one : {"0", "1"}) {
            const Result r = verilator(
                {"polardot_polar",
                 {{"FORMULA", "7"}, {"ONE_PROM", one}, {"STAGES", "3"}, {"MUL_CHUNKS", "4"}}},
                dir);
            INFO("polardot_polar FORMULA 7 STAGES 3 MUL_CHUNKS 4 ONE_PROM " << one << "\n"
                                                                            << r.output);
            CHECK(r.status == 0);
        }
        for (const char* f : {"2", "3", "5"}) {
            const Result r =
                verilator({"polardot_polar", {{"FORMULA", f}, {"MUL_CHUNKS", "1"}}}, dir);
            INFO("polardot_polar FORMULA " << f << " MUL_CHUNKS 1\n" << r.output);
            CHECK(r.status == 0);
        }
        // MUL1 in every slicing at every COS_W where ceil(B_W / CHUNKS) would
        // leave the top slice empty.
        for (const char* c : {"2", "3", "4", "7"}) {
            for (const char* chunks : {"1", "2", "3", "4"}) {
                const Result r = verilator(
                    {"polardot_combine", {{"COS_W", c}, {"STAGES", "1"}, {"MUL_CHUNKS", chunks}}},
                    dir);
                INFO("polardot_combine COS_W " << c << " MUL_CHUNKS " << chunks << "\n"
                                               << r.output);
                CHECK(r.status == 0);
            }
        }
    }
    SECTION("icarus: each block at 12/12 runs past time 0; the checker at the extremes") {
        std::vector<Elab> blocks = angle_blocks();
        blocks.push_back({"polardot_cart", {}});
        for (const Elab& block : blocks) {
            const Result r = icarus(block, dir);
            INFO(describe(block) << "\n" << r.output);
            CHECK(r.status == 0);
            CHECK(r.output.find("FATAL") == std::string::npos);
        }
        for (const auto& [a, c] : {std::pair{a0, c0}, std::pair{a1, c1}}) {
            const Result r = icarus({"polardot_check",
                                     {{"ANGLE_W", a},
                                      {"COS_W", c},
                                      {"STAGES", "3"},
                                      {"MUL_CHUNKS", "4"},
                                      {"LOOKUPS", "5"},
                                      {"WIDTH", "128"}}},
                                    dir);
            INFO(r.output);
            CHECK(r.status == 0);
            CHECK(r.output.find("FATAL") == std::string::npos);
        }
    }
    SECTION("the shader: every unit at the edges of its ranges in Verilator, at 12/12 in Icarus and Yosys") {
        for (const char* unit : {"0", "1", "2"}) {
            const Params smallest{{"UNIT", unit},      {"ANGLE_W", "4"}, {"COS_W", "8"},
                                  {"BUMP_LOG2", "1"},  {"PERT_W", "2"},  {"SPEC_A", "4"}};
            const Params largest{{"UNIT", unit},      {"ANGLE_W", "16"}, {"COS_W", "16"},
                                 {"BUMP_LOG2", "8"},  {"PERT_W", "16"},  {"SPEC_A", "10"}};
            for (const Params& p : {smallest, largest}) {
                const Elab e{"polardot_shader", p};
                const Result r = verilator(e, dir);
                INFO(describe(e) << "\n" << r.output);
                CHECK(r.status == 0);
            }
            const Elab e{"polardot_shader", {{"UNIT", unit}}};
            const Result ri = icarus(e, dir);
            INFO(describe(e) << "\n" << ri.output);
            CHECK(ri.status == 0);
            CHECK(ri.output.find("FATAL") == std::string::npos);
            const Result ry = yosys(e, dir);
            INFO(ry.output);
            CHECK(ry.status == 0);
            CHECK(ry.output.find("ERROR") == std::string::npos);
        }
    }
    SECTION("the video board: its core at the edges of its ranges in Verilator, at the defaults in Icarus and Yosys") {
        const Params edges{{"ALPHA_L", "4095"}, {"BETA_L0", "0"},   {"STEP", "-4095"},
                           {"FIFO_LOG2", "6"},  {"H_ACTIVE", "8"},  {"H_FRONT", "0"},
                           {"H_SYNC", "1"},     {"H_BACK", "0"},    {"V_ACTIVE", "4"},
                           {"V_FRONT", "0"},    {"V_SYNC", "1"},    {"V_BACK", "0"},
                           {"CX", "0"},         {"CY", "3"},        {"R", "256"}};
        for (const Params& p : {Params{}, edges, Params{{"STEP", "4095"}, {"FIFO_LOG2", "8"}}}) {
            const Elab e{"polardot_video_board", p};
            const Result r = verilator(e, dir);
            INFO(describe(e) << "\n" << r.output);
            CHECK(r.status == 0);
        }
        const Elab e{"polardot_video_board", {}};
        const Result ri = icarus(e, dir);
        INFO(ri.output);
        CHECK(ri.status == 0);
        CHECK(ri.output.find("FATAL") == std::string::npos);
        const Result ry = yosys(e, dir);
        INFO(ry.output);
        CHECK(ry.status == 0);
        CHECK(ry.output.find("ERROR") == std::string::npos);
        // The beam's counts at the ends of their ranges: a total of 4096.
        for (const Params& p :
             {Params{{"H_ACTIVE", "1"}, {"H_FRONT", "0"}, {"H_SYNC", "1"}, {"H_BACK", "0"},
                     {"V_ACTIVE", "1"}, {"V_FRONT", "0"}, {"V_SYNC", "1"}, {"V_BACK", "0"}},
              Params{{"H_ACTIVE", "4093"}, {"H_FRONT", "1"}, {"H_SYNC", "1"}, {"H_BACK", "1"},
                     {"V_ACTIVE", "1"}, {"V_FRONT", "4094"}, {"V_SYNC", "1"}, {"V_BACK", "0"},
                     {"HSYNC_POL", "1"}, {"VSYNC_POL", "1"}}}) {
            const Elab t{"polardot_video_timing", p};
            const Result r = verilator(t, dir);
            INFO(describe(t) << "\n" << r.output);
            CHECK(r.status == 0);
        }
    }
    SECTION("yosys: fig2, paper_fast and (2) with one PROM at 12/12; the checker at the extremes") {
        for (const Elab& block : {Elab{"polardot_fig2", {}}, Elab{"polardot_paper_fast", {}},
                                  Elab{"polardot_polar", {{"FORMULA", "2"}, {"ONE_PROM", "1"}}}}) {
            const Result r = yosys(block, dir);
            INFO(describe(block) << "\n" << r.output);
            CHECK(r.status == 0);
            CHECK(r.output.find("ERROR") == std::string::npos);
        }
        for (const auto& [a, c] : {std::pair{a0, c0}, std::pair{a1, c1}}) {
            const Result r = yosys({"polardot_check", {{"ANGLE_W", a}, {"COS_W", c}}}, dir);
            INFO(r.output);
            CHECK(r.status == 0);
        }
    }
}

TEST_CASE(
    "a missing PROM table stops each tool, naming the file, and +polardot_prom= loads another",
    "[elab]") {
    TempDir dir;
    const std::string table = dir.path + "/table.hex";  // MEM_FILE of the builds below
    const std::string other = dir.path + "/other.hex";  // given by +polardot_prom=
    const std::string missing = dir.path + "/no-such-table.hex";
    auto write_table = [](const std::string& path, const char* w0, const char* w1) {
        std::ofstream out(path);
        out << w0 << "\n" << w1 << "\n";
        for (int i = 2; i < 1024; ++i) out << "000\n";
    };
    write_table(table, "abc", "123");
    write_table(other, "5a5", "0f0");
    const std::string params = "-GWIDTH=12 -GADDR_W=10 '-GMEM_FILE=\"" + table + "\"'";
    const std::string tb_rom = std::string(POLARDOT_ICARUS_DIR) + "/tb_rom.v";
    const std::string from_mem_file = "polardot_rom: cannot open the PROM table '" + table +
                                      "' (MEM_FILE); `make prom` regenerates the tables";
    const std::string from_plusarg = "polardot_rom: cannot open the PROM table '" + missing +
                                     "' given by +polardot_prom=; the path is wrong";

    // Each binary: the table is loaded; another by plusarg; a plusarg naming a
    // missing file stops; with MEM_FILE gone, the run stops.
    auto check_binary = [&](const std::string& exe, const char* tool) {
        INFO(tool);
        write_table(table, "abc", "123");
        Result r = run(exe, dir);
        INFO(r.output);
        CHECK(r.status == 0);
        CHECK(r.output.find("tb_rom: word0 abc word1 123") != std::string::npos);
        r = run(exe + " +polardot_prom=" + other, dir);
        INFO(r.output);
        CHECK(r.status == 0);
        CHECK(r.output.find("tb_rom: word0 5a5 word1 0f0") != std::string::npos);
        r = run(exe + " +polardot_prom=" + missing, dir);
        INFO(r.output);
        CHECK(r.status != 0);
        CHECK(r.output.find(from_plusarg) != std::string::npos);
        CHECK(r.output.find("tb_rom: word0") == std::string::npos);
        std::remove(table.c_str());
        r = run(exe, dir);
        INFO(r.output);
        CHECK(r.status != 0);
        CHECK(r.output.find(from_mem_file) != std::string::npos);
        CHECK(r.output.find("tb_rom: word0") == std::string::npos);
    };

    SECTION("icarus") {
        const Result c = run(std::string(POLARDOT_IVERILOG) + " -g2005 -o '" + dir.path +
                                 "/rom.vvp' -s tb_rom '-Ptb_rom.MEM_FILE=\"" + table + "\"' " +
                                 kRtl + "/polardot_check.v " + kRtl + "/polardot_rom.v " + tb_rom,
                             dir);
        INFO(c.output);
        REQUIRE(c.status == 0);
        check_binary(std::string(POLARDOT_VVP) + " -n '" + dir.path + "/rom.vvp'", "icarus");
    }
    SECTION("verilator") {
        const Result c = run(std::string(POLARDOT_VERILATOR) + " --binary -O0 --Mdir '" + dir.path +
                                 "/obj' -o tb_rom --top-module tb_rom " + params + " " + kRtl +
                                 "/polardot_check.v " + kRtl + "/polardot_rom.v " + tb_rom,
                             dir);
        INFO(c.output);
        REQUIRE(c.status == 0);
        check_binary("'" + dir.path + "/obj/tb_rom'", "verilator");
    }
    SECTION("yosys") {
        const Result r =
            yosys({"polardot_fig2", {{"PROM_FILE", "\"" + missing + "\""}}, true}, dir);
        INFO(r.output);
        CHECK(r.status != 0);
        CHECK(r.output.find("ERROR: Can not open file `" + missing + "` for \\$readmemh.") !=
              std::string::npos);
    }
}

TEST_CASE("polardot_mul is exact in every slicing, on every operand pair (Icarus)", "[elab]") {
    // B_W from the smallest the blocks use (3: the Cartesian products at
    // COS_W = 2) up, with the widths where ceil(B_W / CHUNKS) leaves the top
    // slice no bit (5, 6, 9 at 4 slices; 4, 7 at 3); A_W = 8 at B_W = 8 for
    // a square case.
    TempDir dir;
    for (const auto& [a_w, b_w] :
         {std::pair{3, 3}, std::pair{4, 3}, std::pair{4, 4}, std::pair{4, 5}, std::pair{4, 6}, std::pair{4, 7}, std::pair{4, 9},
          std::pair{4, 10}, std::pair{8, 8}}) {
        for (int chunks = 1; chunks <= 4; ++chunks) {
            const std::string cmd =
                std::string(POLARDOT_IVERILOG) + " -g2005 -o '" + dir.path + "/mul.vvp' -s tb_mul" +
                " -Ptb_mul.A_W=" + std::to_string(a_w) + " -Ptb_mul.B_W=" + std::to_string(b_w) +
                " -Ptb_mul.CHUNKS=" + std::to_string(chunks) + " " + kRtl + "/polardot_check.v " +
                kRtl + "/polardot_pipereg.v " + kRtl + "/polardot_mul.v " + POLARDOT_ICARUS_DIR +
                "/tb_mul.v && " + POLARDOT_VVP + " -n '" + dir.path + "/mul.vvp'";
            const Result r = run(cmd, dir);
            INFO(r.output);
            const std::string want = "A_W " + std::to_string(a_w) + " B_W " + std::to_string(b_w) +
                                     " CHUNKS " + std::to_string(chunks) + ": " +
                                     std::to_string(1 << (a_w + b_w)) + " pairs, 0 errors";
            CHECK(r.status == 0);
            CHECK(r.output.find(want) != std::string::npos);
        }
    }
}
