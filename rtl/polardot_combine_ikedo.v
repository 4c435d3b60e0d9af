// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_combine_ikedo: the arithmetic of formula (3), Ikedo 2003, in the
// corrected form (the printed form is not an identity; docs/accuracy.md):
//
//   N.L = cos(aL - aN) + cos aN cos aL (cos(bL - bN) - 1)
//
// two multipliers, exact integers, one final rounding (round half up):
//
//   cn_i, cl_i --> MUL_C = cn cl --+
//   c_i ---------> SUM_C = c - 1 --+--> MUL_E = MUL_C SUM_C --+
//   g1_i -----------------------------------(<< 2 COS_W)------+--> SUM_D --> round --> dot_o
//
// Parameters
//   COS_W   cosine fraction bits
//
// Ports (cosines COS_W+1 bits signed, x 2^-COS_W)
//   g1_i         cos(aL - aN)
//   cn_i, cl_i   cos aN, cos aL
//   c_i          cos(bL - bN)
//   dot_o        COS_W+2 bits signed, x 2^-COS_W
module polardot_combine_ikedo #(
    parameter integer COS_W = 12
) (
    input  wire signed [  COS_W:0] g1_i,
    input  wire signed [  COS_W:0] cn_i,
    input  wire signed [  COS_W:0] cl_i,
    input  wire signed [  COS_W:0] c_i,
    output wire signed [COS_W+1:0] dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE("polardot_combine_ikedo"),
      .COS_W (COS_W)
  ) u_check ();

  localparam integer D_W = 3 * COS_W + 4;  // |SUM_D| < 2^(3 COS_W + 2), with headroom
  localparam signed [COS_W+1:0] ONE = {2'b01, {COS_W{1'b0}}};  // 2^COS_W: 1.0 x 2^-COS_W
  localparam signed [D_W-1:0] HALF_LSB = {{(COS_W + 4) {1'b0}}, 1'b1, {(2 * COS_W - 1) {1'b0}}};  // 2^(2 COS_W - 1): 1/2 LSB x 2^-3COS_W

  wire signed [2*COS_W+1:0] mul_c = cn_i * cl_i;  // 2 COS_W + 2 bits, x 2^-2COS_W
  wire signed [  COS_W+1:0] sum_c = c_i - ONE;  // COS_W + 2 bits, x 2^-COS_W, in [-2, 0]
  wire signed [     D_W-1:0] mul_e = mul_c * sum_c;  // 3 COS_W + 4 bits, x 2^-3COS_W
  wire signed [     D_W-1:0] g1_aligned = $signed({{3{g1_i[COS_W]}}, g1_i, {(2 * COS_W) {1'b0}}});  // D_W bits, x 2^-3COS_W
  wire signed [     D_W-1:0] sum_d = g1_aligned + mul_e;  // D_W bits, x 2^-3COS_W
  wire signed [     D_W-1:0] sum_d_rounded = sum_d + HALF_LSB;  // D_W bits, x 2^-3COS_W

  assign dot_o = sum_d_rounded[3*COS_W+1:2*COS_W];  // COS_W+2 bits, x 2^-COS_W (arithmetic shift)

  // The top bits and the dropped fraction bits are unused on purpose: the
  // result lies within +-(1 + a few LSB).
  wire unused_ok = &{1'b0, sum_d_rounded[D_W-1:3*COS_W+2], sum_d_rounded[2*COS_W-1:0]};

endmodule
`default_nettype wire
