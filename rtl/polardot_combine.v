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
// Parameters
//   COS_W   cosine fraction bits
//
// Ports
//   g1_i    COS_W+1 signed, x 2^-COS_W   cos(aN - aL)
//   g2_i    COS_W+1 signed, x 2^-COS_W   cos(aN + aL)
//   c_i     COS_W+1 signed, x 2^-COS_W   cos(bN - bL)
//   dot_o   COS_W+2 signed, x 2^-COS_W   floor(SUM6 / 2^(COS_W+1) + 1/2)
module polardot_combine #(
    parameter integer COS_W = 12
) (
    input  wire signed [COS_W:0]   g1_i,
    input  wire signed [COS_W:0]   g2_i,
    input  wire signed [COS_W:0]   c_i,
    output wire signed [COS_W+1:0] dot_o
);

  localparam integer PROD_W = 2 * COS_W + 4;  // |SUM6| < 2^(2 COS_W + 2)
  localparam signed [COS_W+1:0] ONE = {2'b01, {COS_W{1'b0}}};  // 2^COS_W: 1.0 x 2^-COS_W
  localparam signed [PROD_W-1:0] HALF_LSB = {{(COS_W + 3) {1'b0}}, 1'b1, {COS_W{1'b0}}};  // 2^COS_W: 1/2 LSB x 2^-(2 COS_W + 1)

  wire signed [COS_W+1:0] sum4 = g1_i + g2_i;  // COS_W+2 bits, x 2^-COS_W
  wire signed [COS_W+1:0] half_sum4 = sum4;  // same bits, x 2^-(COS_W+1): the wired 1/2
  wire signed [COS_W+1:0] sum5 = c_i + ONE;  // COS_W+2 bits, x 2^-COS_W, in [1, 2^(COS_W+1))
  wire signed [PROD_W-1:0] mul1 = half_sum4 * sum5;  // PROD_W bits, x 2^-(2 COS_W + 1)
  wire signed [PROD_W-1:0] g2_aligned = $signed({{2{g2_i[COS_W]}}, g2_i, {(COS_W + 1) {1'b0}}});  // PROD_W bits, x 2^-(2 COS_W + 1)
  wire signed [PROD_W-1:0] sum6 = mul1 - g2_aligned;  // PROD_W bits, x 2^-(2 COS_W + 1)
  wire signed [PROD_W-1:0] sum6_rounded = sum6 + HALF_LSB;  // PROD_W bits, x 2^-(2 COS_W + 1)

  assign dot_o = sum6_rounded[2*COS_W+2:COS_W+1];  // COS_W+2 bits, x 2^-COS_W (arithmetic shift)

  // The top bit and the dropped fraction bits of sum6_rounded are unused on
  // purpose: the result range is +-(1 + 2 LSB), far inside COS_W+2 bits.
  wire unused_ok = &{1'b0, sum6_rounded[PROD_W-1], sum6_rounded[COS_W:0]};

endmodule
`default_nettype wire
