// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_ikedo: the dot product by formula (3), Ikedo 2003, corrected:
// cos(aL - aN) + cos aN cos aL (cos(bL - bN) - 1).  Four cosine reads, two
// multipliers.
//
//   RG1..RG4 --> aL - aN, aN, aL, bL - bN --> PROM1 x 4 (or 1 x 4 reads)
//            --> G1, cos aN, cos aL, C --> u_combine (2 multipliers) --> dot_q
// The shell is shared with every block of the cost study: polardot_lookups
// (input register, the cosine reads, the cosine registers) and
// polardot_outstage (output register and handshake); only the angles to
// look up and the arithmetic are this formula's own.
//
// ONE_PROM = 0: 4 copies of PROM1, one result per clock, latency 4.
// ONE_PROM = 1: one PROM1 read 4 times, one result every 4 clocks,
//               latency 7 clocks.
// (latency L: a vector taken in clock 0 is on dot_o from clock L.)
//
// Parameters
//   ANGLE_W    angle code width: code k means 2*pi*k / 2^ANGLE_W
//   COS_W      PROM1 word width; results are x 2^-COS_W
//   ONE_PROM   0: 4 PROM1 copies, 1: one PROM1 through a multiplexer
//   PROM_FILE  absolute path of PROM1's $readmemh file
//
// Ports: as polardot_fig2.
//   clk_i, rst_ni (asynchronous, active low), in_valid_i, in_ready_o,
//   alpha_n_i, beta_n_i, alpha_l_i, beta_l_i (ANGLE_W each),
//   out_valid_o, out_ready_i, dot_o (COS_W+2 signed, x 2^-COS_W)
module polardot_ikedo #(
    parameter integer ANGLE_W   = 12,
    parameter integer COS_W     = 12,
    parameter integer ONE_PROM  = 0,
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
      .MODULE   ("polardot_ikedo"),
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .ONE_PROM (ONE_PROM),
      .PROM_FILE(PROM_FILE)
  ) u_check ();

  localparam integer LOOKUPS = 4;
  localparam integer CW = COS_W + 1;  // one cosine: COS_W+1 bits signed, x 2^-COS_W

  wire [4*ANGLE_W-1:0] held;  // {aN, bN, aL, bL}, held in the input register
  wire [ANGLE_W-1:0] rg1 = held[3*ANGLE_W+:ANGLE_W];  // aN
  wire [ANGLE_W-1:0] rg2 = held[2*ANGLE_W+:ANGLE_W];  // bN
  wire [ANGLE_W-1:0] rg3 = held[1*ANGLE_W+:ANGLE_W];  // aL
  wire [ANGLE_W-1:0] rg4 = held[0*ANGLE_W+:ANGLE_W];  // bL

  wire [ANGLE_W-1:0] d_alpha = rg3 - rg1;  // ANGLE_W bits, mod 2^ANGLE_W: aL - aN
  wire [ANGLE_W-1:0] d_beta = rg4 - rg2;  // ANGLE_W bits, mod 2^ANGLE_W: bL - bN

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
      .addr_i     ({d_beta, rg3, rg1, d_alpha}),
      .cos_valid_o(cos_valid),
      .take_i     (take),
      .cos_o      (cos)
  );

  localparam integer EN_W = (0 > 0) ? 0 : 1;
  wire [EN_W-1:0] stage_en;
  wire signed [COS_W+1:0] result;  // COS_W+2 bits signed, x 2^-COS_W
  polardot_combine_ikedo #(
      .COS_W(COS_W)
  ) u_combine (
      .g1_i (cos[0*CW+:CW]),
      .cn_i (cos[1*CW+:CW]),
      .cl_i (cos[2*CW+:CW]),
      .c_i  (cos[3*CW+:CW]),
      .dot_o(result)
  );

  polardot_outstage #(
      .WIDTH (COS_W + 2),
      .STAGES(0)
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

  wire unused_ok = &{1'b0, stage_en};

endmodule
`default_nettype wire
