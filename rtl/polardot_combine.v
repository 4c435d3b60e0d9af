// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_combine: the arithmetic of the paper's eq. (7), combinational.
//
//   N.L = 1/2 (G1 + G2) (C + 1) - G2,  G1 = cos(aN - aL), G2 = cos(aN + aL),
//                                      C  = cos(bN - bL)
//
// with exact integer arithmetic and one final rounding (round half up):
//
//   g1_i --+
//          +-> SUM4 = G1 + G2 --(wired 1/2)--+
//   g2_i --+----------------------------+    |
//                                       |    v
//   c_i ---> SUM5 = C + 1 ------------> MUL1 = 1/2 SUM4 * SUM5
//                                       |    |
//                                       v    v
//                                  SUM6 = MUL1 - G2 --> round --> dot_o
//
// The 1/2 costs no gate: MUL1 takes the bits of SUM4 unchanged and the
// binary point of the product moves one place left (the paper wires bit i of
// SUM4 to bit i+1 of a multiplier input whose binary point sits one place
// further left; the bits and the value are the same).
//
// Pipelining (for the one-result-per-clock blocks that must run fast):
// STAGES register boundaries are placed, in this order of need, after the
// partial products of MUL1 (MUL1 split in MUL_CHUNKS slices), before MUL1
// (SUM4, SUM5 and G2), and after MUL1 (before SUM6).  STAGES = 0 is the
// combinational arithmetic of the Fig. 2 block; the results are the same
// bits for every STAGES, only later.  Stage j loads on en_i[j-1]; the
// caller keeps the valid bits (polardot_outstage).
//
//   STAGES  boundaries
//   0       none
//   1       MUL1 partial products
//   2       SUM4/SUM5/G2 | MUL1 partial products
//   3       SUM4/SUM5/G2 | MUL1 partial products | MUL1
//
// Parameters
//   COS_W       cosine fraction bits
//   STAGES      register stages (latency in clocks)
//   MUL_CHUNKS  slices of SUM5 in MUL1 when STAGES >= 1
//   (ranges: rtl/polardot_check.v)
//
// Ports
//   clk_i   1                            clock (STAGES >= 1)
//   en_i    max(STAGES,1)                load enable of each stage
//   g1_i    COS_W+1 signed, x 2^-COS_W   cos(aN - aL)
//   g2_i    COS_W+1 signed, x 2^-COS_W   cos(aN + aL)
//   c_i     COS_W+1 signed, x 2^-COS_W   cos(bN - bL)
//   dot_o   COS_W+2 signed, x 2^-COS_W   floor(SUM6 / 2^(COS_W+1) + 1/2)
module polardot_combine #(
    parameter integer COS_W      = 12,
    parameter integer STAGES     = 0,
    parameter integer MUL_CHUNKS = 2
) (
    input  wire                               clk_i,
    input  wire [((STAGES > 0) ? STAGES : 1)-1:0] en_i,
    input  wire signed [COS_W:0]              g1_i,
    input  wire signed [COS_W:0]              g2_i,
    input  wire signed [COS_W:0]              c_i,
    output wire signed [COS_W+1:0]            dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE    ("polardot_combine"),
      .COS_W     (COS_W),
      .STAGES    (STAGES),
      .MUL_CHUNKS(MUL_CHUNKS)
  ) u_check ();

  localparam integer PROD_W = 2 * COS_W + 4;  // |SUM6| < 2^(2 COS_W + 2)
  localparam signed [COS_W+1:0] ONE = {2'b01, {COS_W{1'b0}}};  // 2^COS_W: 1.0 x 2^-COS_W
  localparam signed [PROD_W-1:0] HALF_LSB = {{(COS_W + 3) {1'b0}}, 1'b1, {COS_W{1'b0}}};  // 2^COS_W: 1/2 LSB x 2^-(2 COS_W + 1)
  // Which enable each boundary uses (see the table above).
  localparam integer EN_PRE = 0;
  localparam integer EN_PP = (STAGES >= 2) ? 1 : 0;
  localparam integer EN_POST = 2;

  wire signed [COS_W+1:0] sum4 = g1_i + g2_i;  // COS_W+2 bits, x 2^-COS_W
  wire signed [COS_W+1:0] sum5 = c_i + ONE;  // COS_W+2 bits, x 2^-COS_W, in [1, 2^(COS_W+1))

  // Boundary before MUL1 (STAGES >= 2).
  wire signed [COS_W+1:0] sum4_m, sum5_m;  // as sum4, sum5, at MUL1's input
  wire signed [  COS_W:0] g2_m;  // G2 kept alongside, x 2^-COS_W
  polardot_pipereg #(
      .WIDTH (3 * COS_W + 5),
      .ENABLE((STAGES >= 2) ? 1 : 0)
  ) u_pre (
      .clk_i(clk_i),
      .en_i (en_i[EN_PRE]),
      .d_i  ({sum4, sum5, g2_i}),
      .q_o  ({sum4_m, sum5_m, g2_m})
  );

  wire signed [COS_W+1:0] half_sum4 = sum4_m;  // same bits, x 2^-(COS_W+1): the wired 1/2
  wire signed [2*COS_W+3:0] mul1_p;  // 2 COS_W + 4 bits, x 2^-(2 COS_W + 1)
  polardot_mul #(
      .A_W   (COS_W + 2),
      .B_W   (COS_W + 2),
      .CHUNKS((STAGES >= 1) ? MUL_CHUNKS : 1),
      .REG   ((STAGES >= 1) ? 1 : 0)
  ) u_mul1 (
      .clk_i(clk_i),
      .en_i (en_i[EN_PP]),
      .a_i  (half_sum4),
      .b_i  (sum5_m),
      .p_o  (mul1_p)
  );

  // G2 follows MUL1's partial-product register (STAGES >= 1).
  wire signed [COS_W:0] g2_p;  // x 2^-COS_W
  polardot_pipereg #(
      .WIDTH (COS_W + 1),
      .ENABLE((STAGES >= 1) ? 1 : 0)
  ) u_g2_pp (
      .clk_i(clk_i),
      .en_i (en_i[EN_PP]),
      .d_i  (g2_m),
      .q_o  (g2_p)
  );

  // Boundary after MUL1 (STAGES >= 3).
  wire signed [PROD_W-1:0] mul1;  // PROD_W bits, x 2^-(2 COS_W + 1)
  wire signed [   COS_W:0] g2_s;  // x 2^-COS_W
  polardot_pipereg #(
      .WIDTH (PROD_W + COS_W + 1),
      .ENABLE((STAGES >= 3) ? 1 : 0)
  ) u_post (
      .clk_i(clk_i),
      .en_i (en_i[(STAGES >= 3) ? EN_POST : 0]),
      .d_i  ({mul1_p, g2_p}),
      .q_o  ({mul1, g2_s})
  );

  wire signed [PROD_W-1:0] g2_aligned = $signed({{2{g2_s[COS_W]}}, g2_s, {(COS_W + 1) {1'b0}}});  // PROD_W bits, x 2^-(2 COS_W + 1)
  wire signed [PROD_W-1:0] sum6 = mul1 - g2_aligned;  // PROD_W bits, x 2^-(2 COS_W + 1)
  wire signed [PROD_W-1:0] sum6_rounded = sum6 + HALF_LSB;  // PROD_W bits, x 2^-(2 COS_W + 1)

  assign dot_o = sum6_rounded[2*COS_W+2:COS_W+1];  // COS_W+2 bits, x 2^-COS_W (arithmetic shift)

  // The top bit and the dropped fraction bits of sum6_rounded are unused on
  // purpose: the result range is +-(1 + 2 LSB), far inside COS_W+2 bits.
  // With STAGES = 0 the clock and enables are unused.
  wire unused_ok = &{1'b0, sum6_rounded[PROD_W-1], sum6_rounded[COS_W:0], clk_i, en_i};

endmodule
`default_nettype wire
