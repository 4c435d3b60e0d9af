// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_pipereg: an optional pipeline register.  With ENABLE = 1 it is a
// WIDTH-bit register loaded on en_i; with ENABLE = 0 it is a wire, so an
// arithmetic module can place its stage boundaries by parameter and write
// each line of arithmetic once.
//
// Parameters
//   WIDTH    bits
//   ENABLE   1: register, 0: wire (clk_i and en_i unused)
//
// Ports
//   clk_i    1        clock
//   en_i     1        load enable (ENABLE = 1)
//   d_i      WIDTH    input
//   q_o      WIDTH    d_i one enabled edge later (ENABLE = 1), or d_i
module polardot_pipereg #(
    parameter integer WIDTH  = 1,
    parameter integer ENABLE = 1
) (
    input  wire             clk_i,
    input  wire             en_i,
    input  wire [WIDTH-1:0] d_i,
    output wire [WIDTH-1:0] q_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE("polardot_pipereg"),
      .WIDTH (WIDTH),
      .ENABLE(ENABLE)
  ) u_check ();

  generate
    if (ENABLE != 0) begin : g_reg
      reg [WIDTH-1:0] q_q;
      always @(posedge clk_i) begin
        if (en_i) q_q <= d_i;
      end
      assign q_o = q_q;
    end else begin : g_wire
      assign q_o = d_i;
      wire unused_ok = &{1'b0, clk_i, en_i};
    end
  endgenerate

endmodule
`default_nettype wire
