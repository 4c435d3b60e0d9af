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
// Parameters
//   COS_W   cosine fraction bits
//
// Ports (cosines COS_W+1 bits signed, x 2^-COS_W)
//   g1_i    cos(aN - aL)
//   g2_i    cos(aN + aL)
//   c_i     cos(bN - bL)
//   dot_o   COS_W+2 bits signed, x 2^-COS_W
module polardot_combine_pts #(
    parameter integer COS_W = 12
) (
    input  wire signed [  COS_W:0] g1_i,
    input  wire signed [  COS_W:0] g2_i,
    input  wire signed [  COS_W:0] c_i,
    output wire signed [COS_W+1:0] dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE("polardot_combine_pts"),
      .COS_W (COS_W)
  ) u_check ();

  localparam integer D_W = 2 * COS_W + 4;  // |SUM_D| < 2^(2 COS_W + 2)
  localparam signed [D_W-1:0] HALF_LSB = {{(COS_W + 3) {1'b0}}, 1'b1, {COS_W{1'b0}}};  // 2^COS_W: 1/2 LSB x 2^-(2 COS_W + 1)

  wire signed [COS_W+1:0] sum_s = g1_i + g2_i;  // COS_W + 2 bits, x 2^-COS_W
  wire signed [COS_W+1:0] sum_f = g1_i - g2_i;  // COS_W + 2 bits, x 2^-COS_W
  wire signed [  D_W-1:0] mul_p = sum_s * c_i;  // 2 COS_W + 3 bits in D_W, x 2^-(2 COS_W + 1): wired 1/2
  wire signed [  D_W-1:0] sum_f_aligned = $signed({{2{sum_f[COS_W+1]}}, sum_f, {COS_W{1'b0}}});  // D_W bits, x 2^-(2 COS_W + 1): 1/2 SUM_F
  wire signed [  D_W-1:0] sum_d = mul_p + sum_f_aligned;  // D_W bits, x 2^-(2 COS_W + 1)
  wire signed [  D_W-1:0] sum_d_rounded = sum_d + HALF_LSB;  // D_W bits, x 2^-(2 COS_W + 1)

  assign dot_o = sum_d_rounded[2*COS_W+2:COS_W+1];  // COS_W+2 bits, x 2^-COS_W (arithmetic shift)

  // The top bit and the dropped fraction bits are unused on purpose.
  wire unused_ok = &{1'b0, sum_d_rounded[D_W-1], sum_d_rounded[COS_W:0]};

endmodule
`default_nettype wire
