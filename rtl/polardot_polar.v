// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_polar: the polar blocks of the cost study (docs/hardware.md), one
// formula each, chosen by FORMULA, the paper's equation number:
//
//   FORMULA  lookups (addr_i, in this order)        arithmetic
//   2        aN, aL, aN - 90, aL - 90, bL - bN      polardot_combine_kim: Kim et al. 2001,
//                                                   sin aN sin aL + cos aN cos aL cos(bL - bN)
//   3        aL - aN, aN, aL, bL - bN               polardot_combine_ikedo: Ikedo 2003, corrected,
//                                                   cos(aL - aN) + cos aN cos aL (cos(bL - bN) - 1)
//   5        aN + aL, aN - aL, bN - bL (SUM1..3)    polardot_combine_pts: the paper's intermediate
//                                                   form, 1/2 (G1 + G2) C + 1/2 (G1 - G2)
//   7        aN + aL, aN - aL, bN - bL (SUM1..3)    polardot_combine (the Fig. 2 block's):
//                                                   1/2 (G1 + G2) (C + 1) - G2
//
// (Formula (1), the Cartesian one, has no lookup: polardot_cart.)  Sines
// are read as cosines of the angle minus a quarter turn.
//
//   RG1..RG4 (u_shell.held_q) --> the formula's angles --> PROM1 x LOOKUPS (or 1 x LOOKUPS reads)
//            --> u_shell.cos_q --> u_combine (STAGES registers) --> u_shell.u_out.dot_q
//
// Everything but the angles to look up and the arithmetic is the shell,
// polardot_shell (u_shell): input register, cosine reads, cosine registers,
// stage valid bits, output register and handshakes.
//
// ONE_PROM = 0: LOOKUPS copies of PROM1, one result per clock, latency
//               4 + STAGES.
// ONE_PROM = 1: one PROM1 read LOOKUPS times, one result every LOOKUPS
//               clocks, latency LOOKUPS + 3 + STAGES.
// (latency L: a vector taken in clock 0 is on dot_o from clock L.)
//
// Parameters
//   FORMULA    2, 3, 5 or 7: the equation computed (table above)
//   ANGLE_W    angle code width: code k means 2*pi*k / 2^ANGLE_W
//   COS_W      PROM1 word width; results are x 2^-COS_W
//   ONE_PROM   0: LOOKUPS PROM1 copies, 1: one PROM1 through a multiplexer
//   STAGES     register stages in the arithmetic; where each formula
//              places them: its combine's header (polardot_combine,
//              _kim, _ikedo, _pts)
//   MUL_CHUNKS slices of the last multiplier when its partial products are
//              registered (the combine's header says from which STAGES)
//   KEEP       fraction bits beyond COS_W kept of cos aN cos aL before it is
//              multiplied again, FORMULA 2 and 3 only (polardot_combine_kim,
//              _ikedo); COS_W (the default) keeps it exact
//   PROM_FILE  absolute path of PROM1's $readmemh file
//   (ranges and the FORMULA rules: rtl/polardot_check.v)
//
// Ports: as polardot_fig2.
//   clk_i, rst_ni (asynchronous, active low), in_valid_i, in_ready_o,
//   alpha_n_i, beta_n_i, alpha_l_i, beta_l_i (ANGLE_W each),
//   out_valid_o, out_ready_i, dot_o (COS_W+2 signed, x 2^-COS_W)
module polardot_polar #(
    parameter integer FORMULA    = 7,
    parameter integer ANGLE_W    = 12,
    parameter integer COS_W      = 12,
    parameter integer ONE_PROM   = 0,
    parameter integer STAGES     = 0,
    parameter integer MUL_CHUNKS = 2,
    parameter integer KEEP       = COS_W,
    parameter         PROM_FILE  = ""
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

  // Parameter ranges and rules (rtl/polardot_check.v): a bad value stops
  // elaboration.
  polardot_check #(
      .MODULE    ("polardot_polar"),
      .FORMULA   (FORMULA),
      .ANGLE_W   (ANGLE_W),
      .COS_W     (COS_W),
      .ONE_PROM  (ONE_PROM),
      .STAGES    (STAGES),
      .MUL_CHUNKS(MUL_CHUNKS),
      .KEEP      (KEEP),
      .PROM_FILE (PROM_FILE)
  ) u_check ();

  // Cosine reads per result (as formula_lookups() of golden/include/polardot/formulas.hpp).
  localparam integer LOOKUPS = (FORMULA == 2) ? 5 : (FORMULA == 3) ? 4 : 3;
  localparam integer CW = COS_W + 1;  // one cosine: COS_W+1 bits signed, x 2^-COS_W
  localparam integer EN_W = (STAGES > 0) ? STAGES : 1;

  wire [4*ANGLE_W-1:0] held;  // {aN, bN, aL, bL}, held in u_shell.held_q
  wire [ANGLE_W-1:0] rg1 = held[3*ANGLE_W+:ANGLE_W];  // aN
  wire [ANGLE_W-1:0] rg2 = held[2*ANGLE_W+:ANGLE_W];  // bN
  wire [ANGLE_W-1:0] rg3 = held[1*ANGLE_W+:ANGLE_W];  // aL
  wire [ANGLE_W-1:0] rg4 = held[0*ANGLE_W+:ANGLE_W];  // bL

  wire [LOOKUPS*ANGLE_W-1:0] addr;  // the angles to look up, lookup k in bits [k*ANGLE_W +: ANGLE_W]
  wire [     LOOKUPS*CW-1:0] cos;  // the cosines read, in the order of addr
  wire [           EN_W-1:0] stage_en;  // load enables of the arithmetic's stages
  wire signed [COS_W+1:0] result;  // COS_W+2 bits signed, x 2^-COS_W

  polardot_shell #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .IN_W     (4 * ANGLE_W),
      .LOOKUPS  (LOOKUPS),
      .ONE_PROM (ONE_PROM),
      .STAGES   (STAGES),
      .PROM_FILE(PROM_FILE)
  ) u_shell (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .in_valid_i (in_valid_i),
      .in_ready_o (in_ready_o),
      .in_data_i  ({alpha_n_i, beta_n_i, alpha_l_i, beta_l_i}),
      .held_o     (held),
      .addr_i     (addr),
      .cos_o      (cos),
      .stage_en_o (stage_en),
      .result_i   (result),
      .out_valid_o(out_valid_o),
      .out_ready_i(out_ready_i),
      .dot_o      (dot_o)
  );

  // The formula: its angles and its arithmetic.  A FORMULA other than 2, 3,
  // 5 or 7 is stopped by u_check; the default branch only gives it a body.
  generate
    case (FORMULA)
      2: begin : g_kim
        localparam [ANGLE_W-1:0] QUARTER = {2'b01, {(ANGLE_W - 2) {1'b0}}};  // 90 degrees
        wire [ANGLE_W-1:0] sin_n = rg1 - QUARTER;  // ANGLE_W bits, mod 2^ANGLE_W: sin aN = cos(aN - 90)
        wire [ANGLE_W-1:0] sin_l = rg3 - QUARTER;  // ANGLE_W bits, mod 2^ANGLE_W: sin aL = cos(aL - 90)
        wire [ANGLE_W-1:0] d_beta = rg4 - rg2;  // ANGLE_W bits, mod 2^ANGLE_W: bL - bN
        assign addr = {d_beta, sin_l, sin_n, rg3, rg1};

        polardot_combine_kim #(
            .COS_W     (COS_W),
            .KEEP      (KEEP),
            .STAGES    (STAGES),
            .MUL_CHUNKS(MUL_CHUNKS)
        ) u_combine (
            .clk_i(clk_i),
            .en_i (stage_en),
            .cn_i (cos[0*CW+:CW]),
            .cl_i (cos[1*CW+:CW]),
            .sn_i (cos[2*CW+:CW]),
            .sl_i (cos[3*CW+:CW]),
            .c_i  (cos[4*CW+:CW]),
            .dot_o(result)
        );
      end
      3: begin : g_ikedo
        wire [ANGLE_W-1:0] d_alpha = rg3 - rg1;  // ANGLE_W bits, mod 2^ANGLE_W: aL - aN
        wire [ANGLE_W-1:0] d_beta = rg4 - rg2;  // ANGLE_W bits, mod 2^ANGLE_W: bL - bN
        assign addr = {d_beta, rg3, rg1, d_alpha};

        polardot_combine_ikedo #(
            .COS_W     (COS_W),
            .KEEP      (KEEP),
            .STAGES    (STAGES),
            .MUL_CHUNKS(MUL_CHUNKS)
        ) u_combine (
            .clk_i(clk_i),
            .en_i (stage_en),
            .g1_i (cos[0*CW+:CW]),
            .cn_i (cos[1*CW+:CW]),
            .cl_i (cos[2*CW+:CW]),
            .c_i  (cos[3*CW+:CW]),
            .dot_o(result)
        );
      end
      5: begin : g_pts
        wire [ANGLE_W-1:0] sum1 = rg1 + rg3;  // ANGLE_W bits, mod 2^ANGLE_W: aN + aL
        wire [ANGLE_W-1:0] sum2 = rg1 - rg3;  // ANGLE_W bits, mod 2^ANGLE_W: aN - aL
        wire [ANGLE_W-1:0] sum3 = rg2 - rg4;  // ANGLE_W bits, mod 2^ANGLE_W: bN - bL
        assign addr = {sum3, sum2, sum1};

        polardot_combine_pts #(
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
      end
      default: begin : g_paper  // 7
        wire [ANGLE_W-1:0] sum1 = rg1 + rg3;  // ANGLE_W bits, mod 2^ANGLE_W: aN + aL
        wire [ANGLE_W-1:0] sum2 = rg1 - rg3;  // ANGLE_W bits, mod 2^ANGLE_W: aN - aL
        wire [ANGLE_W-1:0] sum3 = rg2 - rg4;  // ANGLE_W bits, mod 2^ANGLE_W: bN - bL
        assign addr = {sum3, sum2, sum1};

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
      end
    endcase
  endgenerate

endmodule
`default_nettype wire
