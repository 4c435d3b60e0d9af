// SPDX-License-Identifier: Apache-2.0
// A reproducer, not part of the design: rtl/polardot_mul.v as it was before
// commit 9558a75 (partial products registered already sign-extended and
// shifted).  Yosys ice40_dsp packs that register into SB_MAC16 and leaves
// the sign copies without a driver; synth/dsp-bug-repro.sh builds
// paper_fast with this file in place of rtl/polardot_mul.v.
`default_nettype none
// polardot_mul: a signed multiplier, optionally split in two pipeline
// steps for speed.  B is cut into CHUNKS slices; each slice times A is a
// partial product (a short adder array), registered when REG = 1; the
// shifted partial products are then added.  CHUNKS = 1 and REG = 0 is the
// plain a_i * b_i.
//
//   a_i --+--> x b slice 0 --[reg]--+
//         +--> x b slice 1 --[reg]--+--> sum of shifted slices --> p_o
//         ...                       |
//
// Parameters
//   A_W      width of a_i (signed)
//   B_W      width of b_i (signed)
//   CHUNKS   slices of b_i (1..4); the top slice carries the sign
//   REG      1: register the partial products (one clock of latency)
//
// Ports
//   clk_i, en_i        1            clock and load enable (REG = 1)
//   a_i              A_W            signed
//   b_i              B_W            signed
//   p_o          A_W+B_W            signed product, exact
module polardot_mul #(
    parameter integer A_W    = 14,
    parameter integer B_W    = 14,
    parameter integer CHUNKS = 1,
    parameter integer REG    = 0
) (
    input  wire                      clk_i,
    input  wire                      en_i,
    input  wire signed [A_W-1:0]     a_i,
    input  wire signed [B_W-1:0]     b_i,
    output wire signed [A_W+B_W-1:0] p_o
);

  localparam integer P_W = A_W + B_W;
  localparam integer SL_W = (B_W + CHUNKS - 1) / CHUNKS;  // bits of a low slice
  localparam integer TOP_W = B_W - (CHUNKS - 1) * SL_W;  // bits of the top slice (signed)

  wire [CHUNKS*P_W-1:0] pp;  // CHUNKS partial products, P_W bits signed each, aligned
  wire [CHUNKS*P_W-1:0] pp_q;  // the same after the optional register

  genvar k;
  generate
    for (k = 0; k < CHUNKS; k = k + 1) begin : g_slice
      if (k == CHUNKS - 1) begin : g_top
        wire signed [TOP_W-1:0] slice = b_i[B_W-1:k*SL_W];  // TOP_W bits signed, x 2^(k SL_W)
        wire signed [P_W-1:0] part = a_i * slice;  // A_W+TOP_W bits in P_W, x 2^(k SL_W)
        assign pp[k*P_W+:P_W] = part <<< (k * SL_W);  // P_W bits signed, x 1
      end else begin : g_low
        wire signed [SL_W:0] slice = $signed({1'b0, b_i[k*SL_W+:SL_W]});  // SL_W+1 bits, >= 0
        wire signed [P_W-1:0] part = a_i * slice;  // A_W+SL_W+1 bits in P_W, x 2^(k SL_W)
        assign pp[k*P_W+:P_W] = part <<< (k * SL_W);  // P_W bits signed, x 1
      end
    end
  endgenerate

  polardot_pipereg #(
      .WIDTH (CHUNKS * P_W),
      .ENABLE(REG)
  ) u_pp (
      .clk_i(clk_i),
      .en_i (en_i),
      .d_i  (pp),
      .q_o  (pp_q)
  );

  // The sum of the slices, P_W bits signed (exact: the product fits P_W).
  generate
    if (CHUNKS == 1) begin : g_one
      assign p_o = pp_q[P_W-1:0];
    end else if (CHUNKS == 2) begin : g_two
      assign p_o = $signed(pp_q[0+:P_W]) + $signed(pp_q[P_W+:P_W]);
    end else if (CHUNKS == 3) begin : g_three
      assign p_o = $signed(pp_q[0+:P_W]) + $signed(pp_q[P_W+:P_W]) + $signed(pp_q[2*P_W+:P_W]);
    end else begin : g_four
      wire signed [P_W-1:0] lo = $signed(pp_q[0+:P_W]) + $signed(pp_q[P_W+:P_W]);  // slices 0, 1
      wire signed [P_W-1:0] hi = $signed(pp_q[2*P_W+:P_W]) + $signed(pp_q[3*P_W+:P_W]);  // slices 2, 3
      assign p_o = lo + hi;
    end
  endgenerate

endmodule
`default_nettype wire
