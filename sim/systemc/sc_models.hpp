// SPDX-License-Identifier: Apache-2.0
// The SystemC (--sc) builds of polardot_fig2 and polardot_pipe (see
// CMakeLists.txt), each with its root structure for the register probe.
#pragma once

#include "Vpolardot_fig2_sc_a12_c12.h"
#include "Vpolardot_fig2_sc_a12_c12___024root.h"
#include "Vpolardot_fig2_sc_a12_c12_fst.h"
#include "Vpolardot_fig2_sc_a12_c12_fst___024root.h"
#include "Vpolardot_pipe_sc_a12_c12.h"
#include "Vpolardot_pipe_sc_a12_c12___024root.h"
#include "Vpolardot_pipe_sc_a12_c12_fst.h"
#include "Vpolardot_pipe_sc_a12_c12_fst___024root.h"

namespace polardot::sim {
using Fig2ScModel_a12_c12 = Vpolardot_fig2_sc_a12_c12;
using Fig2ScModel_a12_c12_fst = Vpolardot_fig2_sc_a12_c12_fst;  // built with --trace-fst
using PipeScModel_a12_c12 = Vpolardot_pipe_sc_a12_c12;
using PipeScModel_a12_c12_fst = Vpolardot_pipe_sc_a12_c12_fst;  // built with --trace-fst
}  // namespace polardot::sim
