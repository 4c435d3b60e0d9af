// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_combine_ikedo: the arithmetic of formula (3), Ikedo 2003, in the
// corrected form (the printed form is not an identity; docs/accuracy.md):
//
//   N.L = cos(aL - aN) + cos aN cos aL (cos(bL - bN) - 1)
//
// two multipliers, one final rounding (round half up), and one optional
// earlier rounding, of MUL_C (KEEP below):
//
//   cn_i, cl_i --> MUL_C = cn cl --> round to KEEP --+
//   c_i ---------> SUM_C = c - 1 --------------------+--> MUL_E = MUL_C SUM_C --+
//   g1_i -------------------------------------------------------(aligned)------+--> SUM_D --> round --> dot_o
//
// KEEP (the cheaper variants of docs/accuracy.md, "Narrower products";
// the bit-exact model is ikedo_dot() with product_keep = KEEP): MUL_C is
// rounded half up to x 2^-(COS_W + KEEP) before it is multiplied again,
// so MUL_E is (COS_W + KEEP + 2) x (COS_W + 2) bits instead of
// (2 COS_W + 2) x (COS_W + 2).  KEEP = COS_W keeps MUL_C exact.
//
// Pipelining (STAGES register boundaries, in this order of need; the
// results are the same bits for every STAGES, only later; stage j loads on
// en_i[j-1], the caller keeps the valid bits):
//
//   STAGES  boundaries
//   0       none
//   1       MUL_C/SUM_C/G1 (between the two multipliers in series)
//   2       MUL_C/SUM_C/G1 | MUL_E partial products (MUL_E in MUL_CHUNKS slices)
//   3       MUL_C/SUM_C/G1 | MUL_E partial products | MUL_E (before SUM_D)
//
// Parameters
//   COS_W       cosine fraction bits
//   KEEP        fraction bits of MUL_C beyond COS_W   [2 - COS_W, COS_W]
//   STAGES      register stages (latency in clocks)   [0, 3]
//   MUL_CHUNKS  slices of SUM_C in MUL_E when STAGES >= 2
//   (ranges: rtl/polardot_check.v)
//
// Ports (cosines COS_W+1 bits signed, x 2^-COS_W)
//   clk_i        clock (STAGES >= 1)
//   en_i         max(STAGES,1) bits: load enable of each stage
//   g1_i         cos(aL - aN)
//   cn_i, cl_i   cos aN, cos aL
//   c_i          cos(bL - bN)
//   dot_o        COS_W+2 bits signed, x 2^-COS_W
module polardot_combine_ikedo #(
    parameter integer COS_W      = 12,
    parameter integer KEEP       = COS_W,
    parameter integer STAGES     = 0,
    parameter integer MUL_CHUNKS = 2
) (
    input  wire                                   clk_i,
    input  wire [((STAGES > 0) ? STAGES : 1)-1:0] en_i,
    input  wire signed [  COS_W:0]                g1_i,
    input  wire signed [  COS_W:0]                cn_i,
    input  wire signed [  COS_W:0]                cl_i,
    input  wire signed [  COS_W:0]                c_i,
    output wire signed [COS_W+1:0]                dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE    ("polardot_combine_ikedo"),
      .FORMULA   (3),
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
  localparam integer F = MC_F + COS_W;  // fraction bits of MUL_E and SUM_D
  localparam integer D_W = F + 4;  // SUM_D: |SUM_D| < 2^(F + 2), with headroom
  localparam integer E_W = MC_W + COS_W + 2;  // MUL_E's width, = D_W
  localparam signed [COS_W+1:0] ONE = {2'b01, {COS_W{1'b0}}};  // 2^COS_W: 1.0 x 2^-COS_W
  localparam signed [D_W-1:0] HALF_LSB = {{(D_W - (F - COS_W)) {1'b0}}, 1'b1, {(F - COS_W - 1) {1'b0}}};  // 2^(F - COS_W - 1): 1/2 LSB x 2^-F
  localparam integer EN_MC = 0;  // the enables of the boundaries (table above)
  localparam integer EN_PP = (STAGES >= 2) ? 1 : 0;
  localparam integer EN_POST = (STAGES >= 3) ? 2 : 0;

  wire signed [2*COS_W+1:0] mul_c = cn_i * cl_i;  // 2 COS_W + 2 bits, x 2^-2COS_W
  wire signed [   MC_W-1:0] mul_c_k;  // MC_W bits, x 2^-MC_F
  polardot_narrow #(
      .IN_W(2 * COS_W + 2),
      .DROP(COS_W - K)
  ) u_narrow (
      .d_i(mul_c),
      .q_o(mul_c_k)
  );
  wire signed [COS_W+1:0] sum_c = c_i - ONE;  // COS_W + 2 bits, x 2^-COS_W, in [-2, 0]

  // Boundary 1: between the multipliers (STAGES >= 1).
  wire signed [MC_W-1:0] mul_c_m;  // x 2^-MC_F
  wire signed [COS_W+1:0] sum_c_m;  // x 2^-COS_W
  wire signed [COS_W:0] g1_m;  // x 2^-COS_W
  polardot_pipereg #(
      .WIDTH (MC_W + COS_W + 2 + COS_W + 1),
      .ENABLE((STAGES >= 1) ? 1 : 0)
  ) u_mc (
      .clk_i(clk_i),
      .en_i (en_i[EN_MC]),
      .d_i  ({mul_c_k, sum_c, g1_i}),
      .q_o  ({mul_c_m, sum_c_m, g1_m})
  );

  // MUL_E, its partial products registered (STAGES >= 2).
  wire signed [E_W-1:0] mul_e_p;  // E_W bits, x 2^-F
  polardot_mul #(
      .A_W   (MC_W),
      .B_W   (COS_W + 2),
      .CHUNKS((STAGES >= 2) ? MUL_CHUNKS : 1),
      .REG   ((STAGES >= 2) ? 1 : 0)
  ) u_mul_e (
      .clk_i(clk_i),
      .en_i (en_i[EN_PP]),
      .a_i  (mul_c_m),
      .b_i  (sum_c_m),
      .p_o  (mul_e_p)
  );
  wire signed [COS_W:0] g1_p;  // G1 alongside, x 2^-COS_W
  polardot_pipereg #(
      .WIDTH (COS_W + 1),
      .ENABLE((STAGES >= 2) ? 1 : 0)
  ) u_g1_pp (
      .clk_i(clk_i),
      .en_i (en_i[EN_PP]),
      .d_i  (g1_m),
      .q_o  (g1_p)
  );

  // Boundary 3: after MUL_E (STAGES >= 3).
  wire signed [E_W-1:0] mul_e;  // x 2^-F
  wire signed [COS_W:0] g1_s;  // x 2^-COS_W
  polardot_pipereg #(
      .WIDTH (E_W + COS_W + 1),
      .ENABLE((STAGES >= 3) ? 1 : 0)
  ) u_post (
      .clk_i(clk_i),
      .en_i (en_i[EN_POST]),
      .d_i  ({mul_e_p, g1_p}),
      .q_o  ({mul_e, g1_s})
  );

  wire signed [D_W-1:0] g1_aligned = $signed({{3{g1_s[COS_W]}}, g1_s, {(F - COS_W) {1'b0}}});  // D_W bits, x 2^-F
  wire signed [D_W-1:0] sum_d = g1_aligned + mul_e;  // D_W bits, x 2^-F
  wire signed [D_W-1:0] sum_d_rounded = sum_d + HALF_LSB;  // D_W bits, x 2^-F

  assign dot_o = sum_d_rounded[F+1:F-COS_W];  // COS_W+2 bits, x 2^-COS_W (arithmetic shift)

  // The top bits and the dropped fraction bits are unused on purpose: the
  // result lies within +-(1 + a few LSB).  With STAGES = 0 the clock and
  // enables are unused.
  wire unused_ok = &{1'b0, sum_d_rounded[D_W-1:F+2], sum_d_rounded[F-COS_W-1:0], clk_i, en_i};

endmodule
`default_nettype wire
