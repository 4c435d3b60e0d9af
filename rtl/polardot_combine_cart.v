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
// Pipelining (STAGES register boundaries, in this order of need; the
// results are the same bits for every STAGES, only later; stage j loads on
// en_i[j-1], the caller keeps the valid bits):
//
//   STAGES  boundaries
//   0       none
//   1       partial products of MUL_X, MUL_Y, MUL_Z (each in MUL_CHUNKS slices)
//   2       partial products | MUL_X/MUL_Y/MUL_Z (before SUM_D)
//   3       partial products | MUL_X/MUL_Y/MUL_Z | SUM_D (before the rounding)
//
// Parameters
//   COS_W       component fraction bits
//   STAGES      register stages (latency in clocks)   [0, 3]
//   MUL_CHUNKS  slices of l*_i in each product when STAGES >= 1
//   (ranges: rtl/polardot_check.v)
//
// Ports (components COS_W+1 bits signed, x 2^-COS_W)
//   clk_i              clock (STAGES >= 1)
//   en_i               max(STAGES,1) bits: load enable of each stage
//   nx_i, ny_i, nz_i   N
//   lx_i, ly_i, lz_i   L
//   dot_o              COS_W+2 bits signed, x 2^-COS_W
module polardot_combine_cart #(
    parameter integer COS_W      = 12,
    parameter integer STAGES     = 0,
    parameter integer MUL_CHUNKS = 2
) (
    input  wire                                   clk_i,
    input  wire [((STAGES > 0) ? STAGES : 1)-1:0] en_i,
    input  wire signed [  COS_W:0]                nx_i,
    input  wire signed [  COS_W:0]                ny_i,
    input  wire signed [  COS_W:0]                nz_i,
    input  wire signed [  COS_W:0]                lx_i,
    input  wire signed [  COS_W:0]                ly_i,
    input  wire signed [  COS_W:0]                lz_i,
    output wire signed [COS_W+1:0]                dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE    ("polardot_combine_cart"),
      .COS_W     (COS_W),
      .STAGES    (STAGES),
      .MUL_CHUNKS(MUL_CHUNKS)
  ) u_check ();

  localparam integer P_W = 2 * COS_W + 2;  // one product
  localparam integer D_W = 2 * COS_W + 4;  // three products of 2 COS_W + 2 bits
  localparam signed [D_W-1:0] HALF_LSB = {{(COS_W + 4) {1'b0}}, 1'b1, {(COS_W - 1) {1'b0}}};  // 2^(COS_W - 1): 1/2 LSB x 2^-2COS_W
  localparam integer EN_PP = 0;  // the enables of the boundaries (table above)
  localparam integer EN_POST = (STAGES >= 2) ? 1 : 0;
  localparam integer EN_SUM = (STAGES >= 3) ? 2 : 0;

  // The three products, their partial products registered (STAGES >= 1),
  // then the products (STAGES >= 2).
  wire [3*P_W-1:0] mul_p;  // {MUL_X, MUL_Y, MUL_Z}, each P_W bits signed, x 2^-2COS_W
  wire [3*P_W-1:0] mul_q;  // as mul_p, after the boundary (STAGES >= 2)
  wire [3*(COS_W+1)-1:0] n_c = {nx_i, ny_i, nz_i};
  wire [3*(COS_W+1)-1:0] l_c = {lx_i, ly_i, lz_i};
  genvar k;
  generate
    for (k = 0; k < 3; k = k + 1) begin : g_mul
      polardot_mul #(
          .A_W   (COS_W + 1),
          .B_W   (COS_W + 1),
          .CHUNKS((STAGES >= 1) ? MUL_CHUNKS : 1),
          .REG   ((STAGES >= 1) ? 1 : 0)
      ) u_mul (
          .clk_i(clk_i),
          .en_i (en_i[EN_PP]),
          .a_i  (n_c[k*(COS_W+1)+:COS_W+1]),
          .b_i  (l_c[k*(COS_W+1)+:COS_W+1]),
          .p_o  (mul_p[k*P_W+:P_W])
      );
      // Boundary after the products (STAGES >= 2).
      polardot_pipereg #(
          .WIDTH (P_W),
          .ENABLE((STAGES >= 2) ? 1 : 0)
      ) u_post (
          .clk_i(clk_i),
          .en_i (en_i[EN_POST]),
          .d_i  (mul_p[k*P_W+:P_W]),
          .q_o  (mul_q[k*P_W+:P_W])
      );
    end
  endgenerate
  wire signed [P_W-1:0] mul_x = mul_q[2*P_W+:P_W];  // 2 COS_W + 2 bits, x 2^-2COS_W
  wire signed [P_W-1:0] mul_y = mul_q[1*P_W+:P_W];  // 2 COS_W + 2 bits, x 2^-2COS_W
  wire signed [P_W-1:0] mul_z = mul_q[0*P_W+:P_W];  // 2 COS_W + 2 bits, x 2^-2COS_W
  wire signed [D_W-1:0] sum_d_p = $signed({{2{mul_x[P_W-1]}}, mul_x}) + $signed({{2{mul_y[P_W-1]}}, mul_y})
                                + $signed({{2{mul_z[P_W-1]}}, mul_z});  // D_W bits, x 2^-2COS_W

  // Boundary after SUM_D (STAGES >= 3).
  wire signed [D_W-1:0] sum_d;  // x 2^-2COS_W
  polardot_pipereg #(
      .WIDTH (D_W),
      .ENABLE((STAGES >= 3) ? 1 : 0)
  ) u_sum (
      .clk_i(clk_i),
      .en_i (en_i[EN_SUM]),
      .d_i  (sum_d_p),
      .q_o  (sum_d)
  );
  wire signed [D_W-1:0] sum_d_rounded = sum_d + HALF_LSB;  // D_W bits, x 2^-2COS_W

  assign dot_o = sum_d_rounded[2*COS_W+1:COS_W];  // COS_W+2 bits, x 2^-COS_W (arithmetic shift)

  // The top bits and the dropped fraction bits are unused on purpose: the
  // result lies within +-(1 + a few LSB).  With STAGES = 0 the clock and
  // enables are unused.
  wire unused_ok = &{1'b0, sum_d_rounded[D_W-1:2*COS_W+2], sum_d_rounded[COS_W-1:0], clk_i, en_i};

endmodule
`default_nettype wire
