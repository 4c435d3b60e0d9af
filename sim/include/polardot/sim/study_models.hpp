// The Verilated C++ builds of the cost study's blocks (see CMakeLists.txt,
// polardot_verilate_study): one class per block, mode and parameter set.
#pragma once

#include "Vstudy_cart_a12_c12.h"
#include "Vstudy_ikedo_pipe_a12_c12.h"
#include "Vstudy_ikedo_pipe_a8_c8.h"
#include "Vstudy_ikedo_seq_a12_c12.h"
#include "Vstudy_kim_pipe_a12_c12.h"
#include "Vstudy_kim_pipe_a8_c8.h"
#include "Vstudy_kim_seq_a12_c12.h"
#include "Vstudy_paper_fast_a12_c12.h"
#include "Vstudy_paper_fast_a8_c8.h"
#include "Vstudy_paper_pipe_a12_c12.h"
#include "Vstudy_paper_pipe_a8_c8.h"
#include "Vstudy_paper_seq_a12_c12.h"
#include "Vstudy_pts_pipe_a12_c12.h"
#include "Vstudy_pts_pipe_a8_c8.h"
#include "Vstudy_pts_seq_a12_c12.h"
