// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_paper: the paper's formula (7) in the shell of the cost study,
// 1/2 (G1 + G2) (C + 1) - G2, with the same polardot_combine as the Fig. 2
// block, optionally pipelined (STAGES) to run fast.  ONE_PROM = 1 is the
// Fig. 2 trade-off in the common shell; polardot_fig2 is the block as the
// paper draws it.
//
//   RG1..RG4 --> SUM1..SUM3 --> PROM1 x 3 (or 1 x 3 reads) --> G2, G1, C
//            --> u_combine (SUM4, wired 1/2, SUM5, MUL1, SUM6; STAGES registers) --> dot_q
// The shell is shared with every block of the cost study: polardot_lookups
// (input register, the cosine reads, the cosine registers) and
// polardot_outstage (output register and handshake); only the angles to
// look up and the arithmetic are this formula's own.
//
// ONE_PROM = 0: 3 copies of PROM1, one result per clock, latency 4 + STAGES.
// ONE_PROM = 1: one PROM1 read 3 times, one result every 3 clocks,
//               latency 6 + STAGES clocks.
// (latency L: a vector taken in clock 0 is on dot_o from clock L.)
//
// Parameters
//   ANGLE_W    angle code width: code k means 2*pi*k / 2^ANGLE_W
//   COS_W      PROM1 word width; results are x 2^-COS_W
//   ONE_PROM   0: 3 PROM1 copies, 1: one PROM1 through a multiplexer
//   PROM_FILE  absolute path of PROM1's $readmemh file
//   STAGES     register stages in the arithmetic, see polardot_combine
//   MUL_CHUNKS slices of MUL1 when STAGES >= 1
//
// Ports: as polardot_fig2.
//   clk_i, rst_ni (asynchronous, active low), in_valid_i, in_ready_o,
//   alpha_n_i, beta_n_i, alpha_l_i, beta_l_i (ANGLE_W each),
//   out_valid_o, out_ready_i, dot_o (COS_W+2 signed, x 2^-COS_W)
module polardot_paper #(
    parameter integer ANGLE_W   = 12,
    parameter integer COS_W     = 12,
    parameter integer ONE_PROM  = 0,
    parameter integer STAGES    = 0,
    parameter integer MUL_CHUNKS = 2,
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
      .MODULE    ("polardot_paper"),
      .ANGLE_W   (ANGLE_W),
      .COS_W     (COS_W),
      .ONE_PROM  (ONE_PROM),
      .STAGES    (STAGES),
      .MUL_CHUNKS(MUL_CHUNKS),
      .PROM_FILE (PROM_FILE)
  ) u_check ();

  localparam integer LOOKUPS = 3;
  localparam integer CW = COS_W + 1;  // one cosine: COS_W+1 bits signed, x 2^-COS_W

  wire [4*ANGLE_W-1:0] held;  // {aN, bN, aL, bL}, held in the input register
  wire [ANGLE_W-1:0] rg1 = held[3*ANGLE_W+:ANGLE_W];  // aN
  wire [ANGLE_W-1:0] rg2 = held[2*ANGLE_W+:ANGLE_W];  // bN
  wire [ANGLE_W-1:0] rg3 = held[1*ANGLE_W+:ANGLE_W];  // aL
  wire [ANGLE_W-1:0] rg4 = held[0*ANGLE_W+:ANGLE_W];  // bL

  wire [ANGLE_W-1:0] sum1 = rg1 + rg3;  // ANGLE_W bits, mod 2^ANGLE_W: aN + aL
  wire [ANGLE_W-1:0] sum2 = rg1 - rg3;  // ANGLE_W bits, mod 2^ANGLE_W: aN - aL
  wire [ANGLE_W-1:0] sum3 = rg2 - rg4;  // ANGLE_W bits, mod 2^ANGLE_W: bN - bL

  wire                  cos_valid, take;
  wire [LOOKUPS*CW-1:0] cos;  // the cosines, in the order of the addresses
  polardot_lookups #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .IN_W     (4 * ANGLE_W),
      .LOOKUPS  (LOOKUPS),
      .ONE_PROM (ONE_PROM),
      .PROM_FILE(PROM_FILE)
  ) u_lookups (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .in_valid_i (in_valid_i),
      .in_ready_o (in_ready_o),
      .in_data_i  ({alpha_n_i, beta_n_i, alpha_l_i, beta_l_i}),
      .held_o     (held),
      .addr_i     ({sum3, sum2, sum1}),
      .cos_valid_o(cos_valid),
      .take_i     (take),
      .cos_o      (cos)
  );

  localparam integer EN_W = (STAGES > 0) ? STAGES : 1;
  wire [EN_W-1:0] stage_en;
  wire signed [COS_W+1:0] result;  // COS_W+2 bits signed, x 2^-COS_W
  polardot_combine #(
      .COS_W     (COS_W),
      .STAGES    (STAGES),
      .MUL_CHUNKS(MUL_CHUNKS)
  ) u_combine (
      .clk_i(clk_i),
      .en_i (stage_en),
      .g1_i (cos[1*CW+:CW]),
      .g2_i (cos[0*CW+:CW]),
      .c_i  (cos[2*CW+:CW]),
      .dot_o(result)
  );

  polardot_outstage #(
      .WIDTH (COS_W + 2),
      .STAGES(STAGES)
  ) u_out (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .valid_i    (cos_valid),
      .take_o     (take),
      .stage_en_o (stage_en),
      .result_i   (result),
      .out_valid_o(out_valid_o),
      .out_ready_i(out_ready_i),
      .dot_o      (dot_o)
  );

endmodule
`default_nettype wire
