// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_combine_pts: the arithmetic of the paper's intermediate form (5),
// product to sum:
//
//   N.L = 1/2 (G1 + G2) C + 1/2 (G1 - G2)
//
// one multiplier and a subtractor instead of (7)'s increment; exact
// integers, one final rounding (round half up).  The wired 1/2 moves the
// binary point as in polardot_combine, and the exact sum equals (7)'s SUM6
// bit for bit, so the results are the same as the Fig. 2 block's.
//
//   g1_i, g2_i --> SUM_S = G1 + G2 --> MUL_P = 1/2 SUM_S C --+
//   c_i ---------------------------------^                   +--> SUM_D --> round --> dot_o
//   g1_i, g2_i --> SUM_F = G1 - G2 --------(<< COS_W)--------+
//
// Pipelining, as polardot_combine's (STAGES register boundaries, in this
// order of need; the results are the same bits for every STAGES, only
// later; stage j loads on en_i[j-1], the caller keeps the valid bits):
//
//   STAGES  boundaries
//   0       none
//   1       MUL_P partial products (MUL_P in MUL_CHUNKS slices)
//   2       SUM_S/SUM_F/C | MUL_P partial products
//   3       SUM_S/SUM_F/C | MUL_P partial products | MUL_P (before SUM_D)
//
// Parameters
//   COS_W       cosine fraction bits
//   STAGES      register stages (latency in clocks)   [0, 3]
//   MUL_CHUNKS  slices of c_i in MUL_P when STAGES >= 1
//   (ranges: rtl/polardot_check.v)
//
// Ports (cosines COS_W+1 bits signed, x 2^-COS_W)
//   clk_i   clock (STAGES >= 1)
//   en_i    max(STAGES,1) bits: load enable of each stage
//   g1_i    cos(aN - aL)
//   g2_i    cos(aN + aL)
//   c_i     cos(bN - bL)
//   dot_o   COS_W+2 bits signed, x 2^-COS_W
module polardot_combine_pts #(
    parameter integer COS_W      = 12,
    parameter integer STAGES     = 0,
    parameter integer MUL_CHUNKS = 2
) (
    input  wire                                   clk_i,
    input  wire [((STAGES > 0) ? STAGES : 1)-1:0] en_i,
    input  wire signed [  COS_W:0]                g1_i,
    input  wire signed [  COS_W:0]                g2_i,
    input  wire signed [  COS_W:0]                c_i,
    output wire signed [COS_W+1:0]                dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE    ("polardot_combine_pts"),
      .FORMULA   (5),
      .COS_W     (COS_W),
      .STAGES    (STAGES),
      .MUL_CHUNKS(MUL_CHUNKS)
  ) u_check ();

  localparam integer D_W = 2 * COS_W + 4;  // |SUM_D| < 2^(2 COS_W + 2)
  localparam signed [D_W-1:0] HALF_LSB = {{(COS_W + 3) {1'b0}}, 1'b1, {COS_W{1'b0}}};  // 2^COS_W: 1/2 LSB x 2^-(2 COS_W + 1)
  localparam integer EN_PRE = 0;  // the enables of the boundaries (table above)
  localparam integer EN_PP = (STAGES >= 2) ? 1 : 0;
  localparam integer EN_POST = (STAGES >= 3) ? 2 : 0;

  wire signed [COS_W+1:0] sum_s = g1_i + g2_i;  // COS_W + 2 bits, x 2^-COS_W
  wire signed [COS_W+1:0] sum_f = g1_i - g2_i;  // COS_W + 2 bits, x 2^-COS_W

  // Boundary before MUL_P (STAGES >= 2).
  wire signed [COS_W+1:0] sum_s_m, sum_f_m;  // x 2^-COS_W
  wire signed [  COS_W:0] c_m;  // x 2^-COS_W
  polardot_pipereg #(
      .WIDTH (3 * COS_W + 5),
      .ENABLE((STAGES >= 2) ? 1 : 0)
  ) u_pre (
      .clk_i(clk_i),
      .en_i (en_i[EN_PRE]),
      .d_i  ({sum_s, sum_f, c_i}),
      .q_o  ({sum_s_m, sum_f_m, c_m})
  );

  // MUL_P, its partial products registered (STAGES >= 1).
  wire signed [2*COS_W+2:0] mul_p_p;  // 2 COS_W + 3 bits, x 2^-(2 COS_W + 1): wired 1/2
  polardot_mul #(
      .A_W   (COS_W + 2),
      .B_W   (COS_W + 1),
      .CHUNKS((STAGES >= 1) ? MUL_CHUNKS : 1),
      .REG   ((STAGES >= 1) ? 1 : 0)
  ) u_mul_p (
      .clk_i(clk_i),
      .en_i (en_i[EN_PP]),
      .a_i  (sum_s_m),
      .b_i  (c_m),
      .p_o  (mul_p_p)
  );
  wire signed [COS_W+1:0] sum_f_p;  // SUM_F alongside, x 2^-COS_W
  polardot_pipereg #(
      .WIDTH (COS_W + 2),
      .ENABLE((STAGES >= 1) ? 1 : 0)
  ) u_f_pp (
      .clk_i(clk_i),
      .en_i (en_i[EN_PP]),
      .d_i  (sum_f_m),
      .q_o  (sum_f_p)
  );

  // Boundary after MUL_P (STAGES >= 3).
  wire signed [2*COS_W+2:0] mul_p;  // x 2^-(2 COS_W + 1)
  wire signed [  COS_W+1:0] sum_f_s;  // x 2^-COS_W
  polardot_pipereg #(
      .WIDTH (3 * COS_W + 5),
      .ENABLE((STAGES >= 3) ? 1 : 0)
  ) u_post (
      .clk_i(clk_i),
      .en_i (en_i[EN_POST]),
      .d_i  ({mul_p_p, sum_f_p}),
      .q_o  ({mul_p, sum_f_s})
  );

  wire signed [D_W-1:0] mul_p_x = $signed({mul_p[2*COS_W+2], mul_p});  // D_W bits, x 2^-(2 COS_W + 1)
  wire signed [D_W-1:0] sum_f_aligned = $signed({{2{sum_f_s[COS_W+1]}}, sum_f_s, {COS_W{1'b0}}});  // D_W bits, x 2^-(2 COS_W + 1): 1/2 SUM_F
  wire signed [D_W-1:0] sum_d = mul_p_x + sum_f_aligned;  // D_W bits, x 2^-(2 COS_W + 1)
  wire signed [D_W-1:0] sum_d_rounded = sum_d + HALF_LSB;  // D_W bits, x 2^-(2 COS_W + 1)

  assign dot_o = sum_d_rounded[2*COS_W+2:COS_W+1];  // COS_W+2 bits, x 2^-COS_W (arithmetic shift)

  // The top bit and the dropped fraction bits are unused on purpose: the
  // result lies within +-(1 + 2 LSB).  With STAGES = 0 the clock and
  // enables are unused.
  wire unused_ok = &{1'b0, sum_d_rounded[D_W-1], sum_d_rounded[COS_W:0], clk_i, en_i};

endmodule
`default_nettype wire
