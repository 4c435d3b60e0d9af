// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_combine_kim: the arithmetic of formula (2), Kim et al. 2001, in
// the elevation convention of eq. (4):
//
//   N.L = sin aN sin aL + cos aN cos aL cos(bL - bN)
//
// three multipliers, one final rounding (round half up), and one optional
// earlier rounding, of MUL_C (KEEP below):
//
//   sn_i, sl_i --> MUL_S = sn sl -----------------------------(aligned)--+
//   cn_i, cl_i --> MUL_C = cn cl --> round to KEEP --> MUL_CC = MUL_C c_i -+--> SUM_D --> round --> dot_o
//
// KEEP (the cheaper variants of docs/accuracy.md, "Narrower products";
// the bit-exact model is kim_dot() with product_keep = KEEP): MUL_C is
// rounded half up to x 2^-(COS_W + KEEP) before it is multiplied again,
// so MUL_CC is (COS_W + KEEP + 2) x (COS_W + 1) bits instead of
// (2 COS_W + 2) x (COS_W + 1).  KEEP = COS_W keeps MUL_C exact (no
// rounding but the last).
//
// Pipelining (STAGES register boundaries, in this order of need; the
// results are the same bits for every STAGES, only later; stage j loads on
// en_i[j-1], the caller keeps the valid bits):
//
//   STAGES  boundaries
//   0       none
//   1       MUL_S/MUL_C (between the two multipliers in series)
//   2       MUL_S/MUL_C | MUL_CC partial products (MUL_CC in MUL_CHUNKS slices)
//   3       MUL_S/MUL_C | MUL_CC partial products | MUL_CC (before SUM_D)
//
// Parameters
//   COS_W       cosine fraction bits
//   KEEP        fraction bits of MUL_C beyond COS_W   [2 - COS_W, COS_W]
//   STAGES      register stages (latency in clocks)   [0, 3]
//   MUL_CHUNKS  slices of c_i in MUL_CC when STAGES >= 2
//   (ranges: rtl/polardot_check.v)
//
// Ports (cosines COS_W+1 bits signed, x 2^-COS_W)
//   clk_i        clock (STAGES >= 1)
//   en_i         max(STAGES,1) bits: load enable of each stage
//   cn_i, cl_i   cos aN, cos aL
//   sn_i, sl_i   sin aN, sin aL (cosines of aN - 90 deg, aL - 90 deg)
//   c_i          cos(bL - bN)
//   dot_o        COS_W+2 bits signed, x 2^-COS_W
module polardot_combine_kim #(
    parameter integer COS_W      = 12,
    parameter integer KEEP       = COS_W,
    parameter integer STAGES     = 0,
    parameter integer MUL_CHUNKS = 2
) (
    input  wire                                   clk_i,
    input  wire [((STAGES > 0) ? STAGES : 1)-1:0] en_i,
    input  wire signed [  COS_W:0]                cn_i,
    input  wire signed [  COS_W:0]                cl_i,
    input  wire signed [  COS_W:0]                sn_i,
    input  wire signed [  COS_W:0]                sl_i,
    input  wire signed [  COS_W:0]                c_i,
    output wire signed [COS_W+1:0]                dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE    ("polardot_combine_kim"),
      .FORMULA   (2),
      .COS_W     (COS_W),
      .KEEP      (KEEP),
      .STAGES    (STAGES),
      .MUL_CHUNKS(MUL_CHUNKS)
  ) u_check ();

  // KEEP clamped to its range, so that a rejected value still elaborates far
  // enough for u_check's message (equal to KEEP for every accepted value).
  localparam integer K = (KEEP > COS_W) ? COS_W : (KEEP < 2 - COS_W) ? 2 - COS_W : KEEP;
  localparam integer MC_F = COS_W + K;  // fraction bits of MUL_C as multiplied again
  localparam integer MC_W = MC_F + 2;  // its width: |MUL_C| <= 1
  localparam integer CC_F = MC_F + COS_W;  // fraction bits of MUL_CC
  localparam integer F = (CC_F > 2 * COS_W) ? CC_F : 2 * COS_W;  // fraction bits of SUM_D
  localparam integer D_W = F + 4;  // SUM_D: |SUM_D| < 2^(F + 2), with headroom
  localparam integer EN_MC = 0;  // the enables of the boundaries (table above)
  localparam integer EN_PP = (STAGES >= 2) ? 1 : 0;
  localparam integer EN_POST = (STAGES >= 3) ? 2 : 0;

  // First level: two COS_W+1 x COS_W+1 products.
  wire signed [2*COS_W+1:0] mul_s = sn_i * sl_i;  // 2 COS_W + 2 bits, x 2^-2COS_W
  wire signed [2*COS_W+1:0] mul_c = cn_i * cl_i;  // 2 COS_W + 2 bits, x 2^-2COS_W
  wire signed [MC_W-1:0] mul_c_k;  // MC_W bits, x 2^-MC_F
  polardot_narrow #(
      .IN_W(2 * COS_W + 2),
      .DROP(COS_W - K)
  ) u_narrow (
      .d_i(mul_c),
      .q_o(mul_c_k)
  );

  // Boundary 1: between the multipliers (STAGES >= 1); two registers, each
  // within polardot_pipereg's widths at every COS_W.
  wire signed [2*COS_W+1:0] mul_s_m;  // x 2^-2COS_W
  wire signed [MC_W-1:0] mul_c_m;  // x 2^-MC_F
  wire signed [COS_W:0] c_m;  // x 2^-COS_W
  polardot_pipereg #(
      .WIDTH (2 * COS_W + 2),
      .ENABLE((STAGES >= 1) ? 1 : 0)
  ) u_s_mc (
      .clk_i(clk_i),
      .en_i (en_i[EN_MC]),
      .d_i  (mul_s),
      .q_o  (mul_s_m)
  );
  polardot_pipereg #(
      .WIDTH (MC_W + COS_W + 1),
      .ENABLE((STAGES >= 1) ? 1 : 0)
  ) u_mc (
      .clk_i(clk_i),
      .en_i (en_i[EN_MC]),
      .d_i  ({mul_c_k, c_i}),
      .q_o  ({mul_c_m, c_m})
  );

  // Second level: MUL_CC, its partial products registered (STAGES >= 2).
  wire signed [MC_W+COS_W:0] mul_cc_p;  // MC_W + COS_W + 1 bits, x 2^-CC_F
  polardot_mul #(
      .A_W   (MC_W),
      .B_W   (COS_W + 1),
      .CHUNKS((STAGES >= 2) ? MUL_CHUNKS : 1),
      .REG   ((STAGES >= 2) ? 1 : 0)
  ) u_mul_cc (
      .clk_i(clk_i),
      .en_i (en_i[EN_PP]),
      .a_i  (mul_c_m),
      .b_i  (c_m),
      .p_o  (mul_cc_p)
  );
  wire signed [2*COS_W+1:0] mul_s_p;  // MUL_S alongside, x 2^-2COS_W
  polardot_pipereg #(
      .WIDTH (2 * COS_W + 2),
      .ENABLE((STAGES >= 2) ? 1 : 0)
  ) u_s_pp (
      .clk_i(clk_i),
      .en_i (en_i[EN_PP]),
      .d_i  (mul_s_m),
      .q_o  (mul_s_p)
  );

  // Boundary 3: after MUL_CC (STAGES >= 3).
  wire signed [MC_W+COS_W:0] mul_cc;  // x 2^-CC_F
  wire signed [2*COS_W+1:0] mul_s_s;  // x 2^-2COS_W
  polardot_pipereg #(
      .WIDTH (MC_W + COS_W + 1),
      .ENABLE((STAGES >= 3) ? 1 : 0)
  ) u_post (
      .clk_i(clk_i),
      .en_i (en_i[EN_POST]),
      .d_i  (mul_cc_p),
      .q_o  (mul_cc)
  );
  polardot_pipereg #(
      .WIDTH (2 * COS_W + 2),
      .ENABLE((STAGES >= 3) ? 1 : 0)
  ) u_s_post (
      .clk_i(clk_i),
      .en_i (en_i[EN_POST]),
      .d_i  (mul_s_p),
      .q_o  (mul_s_s)
  );

  // SUM_D at the finer of the two scales, F fraction bits.
  localparam signed [D_W-1:0] HALF_LSB = {{(D_W - (F - COS_W)) {1'b0}}, 1'b1, {(F - COS_W - 1) {1'b0}}};  // 2^(F - COS_W - 1): 1/2 LSB x 2^-F
  wire signed [D_W-1:0] mul_s_x = $signed({{(D_W - 2 * COS_W - 2) {mul_s_s[2*COS_W+1]}}, mul_s_s});  // D_W bits, x 2^-2COS_W
  wire signed [D_W-1:0] mul_cc_x = $signed({{(D_W - CC_F - 3) {mul_cc[MC_W+COS_W]}}, mul_cc});  // D_W bits, x 2^-CC_F
  wire signed [D_W-1:0] mul_s_aligned = mul_s_x <<< (F - 2 * COS_W);  // D_W bits, x 2^-F
  wire signed [D_W-1:0] mul_cc_aligned = mul_cc_x <<< (F - CC_F);  // D_W bits, x 2^-F
  wire signed [D_W-1:0] sum_d = mul_s_aligned + mul_cc_aligned;  // D_W bits, x 2^-F
  wire signed [D_W-1:0] sum_d_rounded = sum_d + HALF_LSB;  // D_W bits, x 2^-F

  assign dot_o = sum_d_rounded[F+1:F-COS_W];  // COS_W+2 bits, x 2^-COS_W (arithmetic shift)

  // The top bits and the dropped fraction bits are unused on purpose: the
  // result lies within +-(1 + a few LSB).  With STAGES = 0 the clock and
  // enables are unused.
  wire unused_ok = &{1'b0, sum_d_rounded[D_W-1:F+2], sum_d_rounded[F-COS_W-1:0], clk_i, en_i};

endmodule
`default_nettype wire
