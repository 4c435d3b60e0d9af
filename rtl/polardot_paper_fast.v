// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_paper_fast: formula (7) at one result per clock, pipelined to run
// at 100 MHz or more on an iCE40 HX8K (docs/hardware.md): polardot_polar at
// FORMULA = 7 with three PROM1 copies and STAGES register stages in the
// arithmetic, MUL1 cut in MUL_CHUNKS slices.  This file is the one place the fast configuration
// is chosen; the tests, the cost study and the report all build this top.
//
// Latency 4 + STAGES clocks; same ports, handshakes and results as
// polardot_pipe.
//
// Parameters
//   ANGLE_W, COS_W, PROM_FILE   as polardot_polar
//
// Ports: as polardot_fig2.
module polardot_paper_fast #(
    parameter integer ANGLE_W   = 12,
    parameter integer COS_W     = 12,
    parameter         PROM_FILE = ""
) (
    input  wire                     clk_i,
    input  wire                     rst_ni,
    input  wire                     in_valid_i,
    output wire                     in_ready_o,
    input  wire       [ANGLE_W-1:0] alpha_n_i,
    input  wire       [ANGLE_W-1:0] beta_n_i,
    input  wire       [ANGLE_W-1:0] alpha_l_i,
    input  wire       [ANGLE_W-1:0] beta_l_i,
    output wire                     out_valid_o,
    input  wire                     out_ready_i,
    output wire signed [ COS_W+1:0] dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE   ("polardot_paper_fast"),
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .PROM_FILE(PROM_FILE)
  ) u_check ();

  localparam integer STAGES = 2;  // register stages in the arithmetic
  localparam integer MUL_CHUNKS = 4;  // slices of MUL1

  polardot_polar #(
      .FORMULA   (7),
      .ANGLE_W   (ANGLE_W),
      .COS_W     (COS_W),
      .ONE_PROM  (0),
      .STAGES    (STAGES),
      .MUL_CHUNKS(MUL_CHUNKS),
      .PROM_FILE (PROM_FILE)
  ) u_polar (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .in_valid_i (in_valid_i),
      .in_ready_o (in_ready_o),
      .alpha_n_i  (alpha_n_i),
      .beta_n_i   (beta_n_i),
      .alpha_l_i  (alpha_l_i),
      .beta_l_i   (beta_l_i),
      .out_valid_o(out_valid_o),
      .out_ready_i(out_ready_i),
      .dot_o      (dot_o)
  );

endmodule
`default_nettype wire
