// SPDX-License-Identifier: Apache-2.0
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
//   CHUNKS   slices of b_i; the top slice carries the sign
//   (ranges: rtl/polardot_check.v)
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

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE("polardot_mul"),
      .A_W   (A_W),
      .B_W   (B_W),
      .CHUNKS(CHUNKS),
      .REG   (REG)
  ) u_check ();

  localparam integer P_W = A_W + B_W;
  // The slice count, clamped to [1, min(4, B_W)] so that a rejected CHUNKS
  // still elaborates far enough for u_check's message (equal to CHUNKS for
  // every accepted value).
  localparam integer NCH_HI = (B_W < 4) ? ((B_W < 1) ? 1 : B_W) : 4;
  localparam integer NCH = (CHUNKS < 1) ? 1 : (CHUNKS > NCH_HI) ? NCH_HI : CHUNKS;
  // Low slices of ceil(B_W / NCH) bits, unless that leaves the top slice no
  // bit (B_W = 9, NCH = 4: 3 + 3 + 3 + 0); then floor(B_W / NCH), which
  // always leaves it at least one (B_W >= NCH).
  localparam integer SL_CEIL = (B_W + NCH - 1) / NCH;
  localparam integer SL_W = (B_W - (NCH - 1) * SL_CEIL >= 1) ? SL_CEIL : B_W / NCH;  // bits of a low slice
  localparam integer TOP_W = B_W - (NCH - 1) * SL_W;  // bits of the top slice (signed), >= 1

  wire [NCH*P_W-1:0] pp_q;  // NCH partial products after the optional register, aligned

  // Each partial product is registered at its natural width (no sign copies
  // in the register: Yosys 0.23 ice40_dsp packs such a register into
  // SB_MAC16 and leaves the copies undriven), then sign-extended and shifted.
  genvar k;
  generate
    for (k = 0; k < NCH; k = k + 1) begin : g_slice
      localparam integer S_W = (k == NCH - 1) ? TOP_W : SL_W + 1;  // slice bits (signed)
      localparam integer N_W = A_W + S_W;  // natural product width
      wire signed [S_W-1:0] slice;
      if (k == NCH - 1) begin : g_top
        assign slice = b_i[B_W-1:k*SL_W];  // TOP_W bits signed, x 2^(k SL_W)
      end else begin : g_low
        assign slice = $signed({1'b0, b_i[k*SL_W+:SL_W]});  // SL_W+1 bits, >= 0
      end
      wire signed [N_W-1:0] part = a_i * slice;  // N_W bits, x 2^(k SL_W)
      wire signed [N_W-1:0] part_q;
      polardot_pipereg #(
          .WIDTH (N_W),
          .ENABLE(REG)
      ) u_pp (
          .clk_i(clk_i),
          .en_i (en_i),
          .d_i  (part),
          .q_o  (part_q)
      );
      wire signed [P_W-1:0] part_x;  // part_q sign-extended to P_W bits
      if (N_W < P_W) begin : g_ext
        assign part_x = {{(P_W - N_W) {part_q[N_W-1]}}, part_q};
      end else begin : g_full
        assign part_x = part_q;
      end
      assign pp_q[k*P_W+:P_W] = part_x <<< (k * SL_W);  // P_W bits signed, x 1
    end
  endgenerate

  // The sum of the slices, P_W bits signed (exact: the product fits P_W).
  generate
    if (NCH == 1) begin : g_one
      assign p_o = pp_q[P_W-1:0];
    end else if (NCH == 2) begin : g_two
      assign p_o = $signed(pp_q[0+:P_W]) + $signed(pp_q[P_W+:P_W]);
    end else if (NCH == 3) begin : g_three
      assign p_o = $signed(pp_q[0+:P_W]) + $signed(pp_q[P_W+:P_W]) + $signed(pp_q[2*P_W+:P_W]);
    end else begin : g_four
      wire signed [P_W-1:0] lo = $signed(pp_q[0+:P_W]) + $signed(pp_q[P_W+:P_W]);  // slices 0, 1
      wire signed [P_W-1:0] hi = $signed(pp_q[2*P_W+:P_W]) + $signed(pp_q[3*P_W+:P_W]);  // slices 2, 3
      assign p_o = lo + hi;
    end
  endgenerate

endmodule
`default_nettype wire
