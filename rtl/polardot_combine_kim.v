// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_combine_kim: the arithmetic of formula (2), Kim et al. 2001, in
// the elevation convention of eq. (4):
//
//   N.L = sin aN sin aL + cos aN cos aL cos(bL - bN)
//
// three multipliers, exact integers, one final rounding (round half up):
//
//   sn_i, sl_i --> MUL_S = sn sl ---------------(<< COS_W)--+
//   cn_i, cl_i --> MUL_C = cn cl --> MUL_CC = MUL_C c_i ----+--> SUM_D --> round --> dot_o
//
// Parameters
//   COS_W   cosine fraction bits
//
// Ports (cosines COS_W+1 bits signed, x 2^-COS_W)
//   cn_i, cl_i   cos aN, cos aL
//   sn_i, sl_i   sin aN, sin aL (cosines of aN - 90 deg, aL - 90 deg)
//   c_i          cos(bL - bN)
//   dot_o        COS_W+2 bits signed, x 2^-COS_W
module polardot_combine_kim #(
    parameter integer COS_W = 12
) (
    input  wire signed [  COS_W:0] cn_i,
    input  wire signed [  COS_W:0] cl_i,
    input  wire signed [  COS_W:0] sn_i,
    input  wire signed [  COS_W:0] sl_i,
    input  wire signed [  COS_W:0] c_i,
    output wire signed [COS_W+1:0] dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE("polardot_combine_kim"),
      .COS_W (COS_W)
  ) u_check ();

  localparam integer D_W = 3 * COS_W + 4;  // |SUM_D| < 2^(3 COS_W + 2), with headroom
  localparam signed [D_W-1:0] HALF_LSB = {{(COS_W + 4) {1'b0}}, 1'b1, {(2 * COS_W - 1) {1'b0}}};  // 2^(2 COS_W - 1): 1/2 LSB x 2^-3COS_W

  wire signed [2*COS_W+1:0] mul_s = sn_i * sl_i;  // 2 COS_W + 2 bits, x 2^-2COS_W
  wire signed [2*COS_W+1:0] mul_c = cn_i * cl_i;  // 2 COS_W + 2 bits, x 2^-2COS_W
  wire signed [3*COS_W+2:0] mul_cc = mul_c * c_i;  // 3 COS_W + 3 bits, x 2^-3COS_W
  wire signed [D_W-1:0] mul_s_aligned = $signed({{2{mul_s[2*COS_W+1]}}, mul_s, {COS_W{1'b0}}});  // D_W bits, x 2^-3COS_W
  wire signed [D_W-1:0] sum_d = mul_s_aligned + mul_cc;  // D_W bits, x 2^-3COS_W
  wire signed [D_W-1:0] sum_d_rounded = sum_d + HALF_LSB;  // D_W bits, x 2^-3COS_W

  assign dot_o = sum_d_rounded[3*COS_W+1:2*COS_W];  // COS_W+2 bits, x 2^-COS_W (arithmetic shift)

  // The top bits and the dropped fraction bits are unused on purpose: the
  // result lies within +-(1 + a few LSB).
  wire unused_ok = &{1'b0, sum_d_rounded[D_W-1:3*COS_W+2], sum_d_rounded[2*COS_W-1:0]};

endmodule
`default_nettype wire
