// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_combine_cart: the arithmetic of formula (1), the Cartesian dot
// product Nx Lx + Ny Ly + Nz Lz: three multipliers, two adders, exact
// integers, one final rounding (round half up).
//
//   nx_i, lx_i --> MUL_X --+
//   ny_i, ly_i --> MUL_Y --+--> SUM_D --> round --> dot_o
//   nz_i, lz_i --> MUL_Z --+
//
// Parameters
//   COS_W   component fraction bits
//
// Ports (components COS_W+1 bits signed, x 2^-COS_W)
//   nx_i, ny_i, nz_i   N
//   lx_i, ly_i, lz_i   L
//   dot_o              COS_W+2 bits signed, x 2^-COS_W
module polardot_combine_cart #(
    parameter integer COS_W = 12
) (
    input  wire signed [  COS_W:0] nx_i,
    input  wire signed [  COS_W:0] ny_i,
    input  wire signed [  COS_W:0] nz_i,
    input  wire signed [  COS_W:0] lx_i,
    input  wire signed [  COS_W:0] ly_i,
    input  wire signed [  COS_W:0] lz_i,
    output wire signed [COS_W+1:0] dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE("polardot_combine_cart"),
      .COS_W (COS_W)
  ) u_check ();

  localparam integer D_W = 2 * COS_W + 4;  // three products of 2 COS_W + 2 bits
  localparam signed [D_W-1:0] HALF_LSB = {{(COS_W + 4) {1'b0}}, 1'b1, {(COS_W - 1) {1'b0}}};  // 2^(COS_W - 1): 1/2 LSB x 2^-2COS_W

  wire signed [2*COS_W+1:0] mul_x = nx_i * lx_i;  // 2 COS_W + 2 bits, x 2^-2COS_W
  wire signed [2*COS_W+1:0] mul_y = ny_i * ly_i;  // 2 COS_W + 2 bits, x 2^-2COS_W
  wire signed [2*COS_W+1:0] mul_z = nz_i * lz_i;  // 2 COS_W + 2 bits, x 2^-2COS_W
  wire signed [D_W-1:0] sum_d = $signed({{2{mul_x[2*COS_W+1]}}, mul_x}) + $signed({{2{mul_y[2*COS_W+1]}}, mul_y})
                              + $signed({{2{mul_z[2*COS_W+1]}}, mul_z});  // D_W bits, x 2^-2COS_W
  wire signed [D_W-1:0] sum_d_rounded = sum_d + HALF_LSB;  // D_W bits, x 2^-2COS_W

  assign dot_o = sum_d_rounded[2*COS_W+1:COS_W];  // COS_W+2 bits, x 2^-COS_W (arithmetic shift)

  // The top bits and the dropped fraction bits are unused on purpose: the
  // result of two unit vectors lies within +-(1 + a few LSB).
  wire unused_ok = &{1'b0, sum_d_rounded[D_W-1:2*COS_W+2], sum_d_rounded[COS_W-1:0]};

endmodule
`default_nettype wire
