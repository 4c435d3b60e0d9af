// SPDX-License-Identifier: Apache-2.0
// The Verilated C++ builds of polardot_fig2 and polardot_pipe (see
// CMakeLists.txt): one class per block and parameter set, each with its root
// structure for the register probe.
#pragma once

#include "Vpolardot_fig2_a10_c14.h"
#include "Vpolardot_fig2_a10_c14___024root.h"
#include "Vpolardot_fig2_a12_c12.h"
#include "Vpolardot_fig2_a12_c12___024root.h"
#include "Vpolardot_fig2_a12_c12_fst.h"
#include "Vpolardot_fig2_a12_c12_fst___024root.h"
#include "Vpolardot_fig2_a8_c8.h"
#include "Vpolardot_fig2_a8_c8___024root.h"
#include "Vpolardot_pipe_a10_c14.h"
#include "Vpolardot_pipe_a10_c14___024root.h"
#include "Vpolardot_pipe_a12_c12.h"
#include "Vpolardot_pipe_a12_c12___024root.h"
#include "Vpolardot_pipe_a12_c12_fst.h"
#include "Vpolardot_pipe_a12_c12_fst___024root.h"
#include "Vpolardot_pipe_a8_c8.h"
#include "Vpolardot_pipe_a8_c8___024root.h"

namespace polardot::sim {
using Fig2Model_a12_c12 = Vpolardot_fig2_a12_c12;
using Fig2Model_a12_c12_fst = Vpolardot_fig2_a12_c12_fst;  // built with --trace-fst
using Fig2Model_a8_c8 = Vpolardot_fig2_a8_c8;
using Fig2Model_a10_c14 = Vpolardot_fig2_a10_c14;
using PipeModel_a12_c12 = Vpolardot_pipe_a12_c12;
using PipeModel_a12_c12_fst = Vpolardot_pipe_a12_c12_fst;  // built with --trace-fst
using PipeModel_a8_c8 = Vpolardot_pipe_a8_c8;
using PipeModel_a10_c14 = Vpolardot_pipe_a10_c14;
}  // namespace polardot::sim
