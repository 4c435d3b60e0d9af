// SPDX-License-Identifier: Apache-2.0
// The register probe of rtl/polardot_shell.v, the shell of polardot_pipe and
// of the cost study's polar blocks (polardot_polar, polardot_paper_fast): it
// reads the shell's registers (StudyRegisters) from a Verilated root
// structure, for StudyCycleModel to compare on every clock.
//
// Verilator keeps the registers in the root structure under their RTL paths
// (polardot_pipe__DOT__u_shell__DOT__held_q).  Marking them public_flat_rd
// instead would add VerilatedScope objects, whose destructors deadlock in
// Verilator 5.006 when two models are alive.  So the path of each block's
// shell is pasted into member names, once per block, by
// POLARDOT_SHELL_PROBE(NAME, PATH): NAME<Lookups, OneProm, Stages> is a
// Probe (a static read(root, widths) returning StudyRegisters) for the shell
// under PATH (polardot_pipe__DOT__, polardot_polar__DOT__, or
// polardot_paper_fast__DOT__u_polar__DOT__ for the wrapper).  The fields of
// the mode not built are never named (if constexpr).  The macro stays
// defined for the headers that declare probes (block_dut.hpp,
// study_dut.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "polardot/study_cycle_model.hpp"
#include "polardot/widths.hpp"
#include "harness/verilated_bits.hpp"

// The shell's registers: its input skid's spare, held_q and cos_q (u_shell), the read side of the
// mode built (g_copies or g_one), and the output side (u_shell.u_out,
// polardot_outstage) with its stage valid bits when Stages > 0 and its skid's spare.
#define POLARDOT_SHELL_PROBE(NAME, PATH)                                                      \
    template <int Lookups, bool OneProm, int Stages>                                          \
    struct NAME {                                                                             \
        using Registers = ::polardot::StudyRegisters;                                         \
        template <class Root>                                                                 \
        static Registers read(const Root& r, const ::polardot::Widths& w) {                   \
            using ::polardot::sim::sign_extend;                                               \
            using ::polardot::sim::verilated_bits;                                            \
            Registers g;                                                                      \
            g.in_spare_valid = r.PATH##u_shell__DOT__u_skid__DOT__spare_valid_q != 0;         \
            g.in_spare = r.PATH##u_shell__DOT__u_skid__DOT__spare_q;                          \
            g.held = r.PATH##u_shell__DOT__held_q;                                            \
            const int cw = w.cos_w + 1;                                                       \
            for (int k = 0; k < Lookups; ++k) {                                               \
                g.cos[static_cast<std::size_t>(k)] =                                          \
                    sign_extend(verilated_bits(r.PATH##u_shell__DOT__cos_q, k * cw, cw), cw); \
            }                                                                                 \
            if constexpr (OneProm) {                                                          \
                g.busy = r.PATH##u_shell__DOT__g_one__DOT__busy_q != 0;                       \
                g.phase = r.PATH##u_shell__DOT__g_one__DOT__phase_q;                          \
                g.rd_valid = r.PATH##u_shell__DOT__g_one__DOT__rd_valid_q != 0;               \
                g.rd_idx = r.PATH##u_shell__DOT__g_one__DOT__rd_idx_q;                        \
                g.set_valid = r.PATH##u_shell__DOT__g_one__DOT__set_valid_q != 0;             \
            } else {                                                                          \
                const unsigned v = r.PATH##u_shell__DOT__g_copies__DOT__valid_q; /* [3:1] */  \
                g.valid1 = (v & 1U) != 0;                                                     \
                g.valid2 = (v & 2U) != 0;                                                     \
                g.valid3 = (v & 4U) != 0;                                                     \
            }                                                                                 \
            if constexpr (Stages > 0) {                                                       \
                g.stage_valid = r.PATH##u_shell__DOT__u_out__DOT__g_stages__DOT__valid_q;     \
            }                                                                                 \
            g.out_valid = r.PATH##u_shell__DOT__u_out__DOT__out_valid_q != 0;                 \
            g.dot = sign_extend(r.PATH##u_shell__DOT__u_out__DOT__dot_q, w.cos_w + 2);        \
            g.out_spare_valid =                                                               \
                r.PATH##u_shell__DOT__u_out__DOT__u_skid__DOT__spare_valid_q != 0;            \
            g.out_spare = sign_extend(r.PATH##u_shell__DOT__u_out__DOT__u_skid__DOT__spare_q, \
                                      w.cos_w + 2);                                           \
            return g;                                                                         \
        }                                                                                     \
    };
