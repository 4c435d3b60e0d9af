// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_mul (formal stand-in): rtl/polardot_mul.v's ports and latency
// (REG = 1: the operands are registered when en_i is high), with any
// product.  formal/polardot_formal.sv reads the operands it multiplies
// (a_eff, b_eff) and assumes one thing: at the operands the contract gives
// the tracked vector, the product is the contract's product (one free
// value, the same in the block and in the contract).  That MUL1 computes
// a_i * b_i for every operand pair is shown apart, by simulating every
// pair (tb/rtl/test_units.cpp); the block proof then holds for the real
// multiplier (docs/verification.md, "Formal proofs").
//
// Parameters and ports: as rtl/polardot_mul.v (CHUNKS only slices the real
// one and changes nothing here).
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
  (* keep *) wire signed [A_W-1:0] a_eff;  // the operands the product is of
  (* keep *) wire signed [B_W-1:0] b_eff;
  generate
    if (REG != 0) begin : g_reg
      reg signed [A_W-1:0] a_q;
      reg signed [B_W-1:0] b_q;
      always @(posedge clk_i) begin
        if (en_i) begin
          a_q <= a_i;
          b_q <= b_i;
        end
      end
      assign a_eff = a_q;
      assign b_eff = b_q;
    end else begin : g_comb
      assign a_eff = a_i;
      assign b_eff = b_i;
    end
  endgenerate
  (* anyseq *) wire signed [A_W+B_W-1:0] any_p;
  assign p_o = any_p;
  wire unused_ok = &{1'b0, CHUNKS[0]};
endmodule
`default_nettype wire
