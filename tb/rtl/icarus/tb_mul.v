// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// tb_mul: polardot_mul against a_i * b_i on every operand pair, for one
// A_W, B_W and CHUNKS (REG = 0: combinational), for tb/rtl/test_elaboration.cpp.
// Prints
//   tb_mul: A_W <a> B_W <b> CHUNKS <c>: <pairs> pairs, <errors> errors
//
// Parameters
//   A_W, B_W, CHUNKS   as polardot_mul
module tb_mul #(
    parameter integer A_W    = 4,
    parameter integer B_W    = 4,
    parameter integer CHUNKS = 1
);
  reg signed  [    A_W-1:0] a = 0;
  reg signed  [    B_W-1:0] b = 0;
  wire signed [A_W+B_W-1:0] p;
  wire signed [A_W+B_W-1:0] expect_p = a * b;  // A_W+B_W bits signed, exact

  polardot_mul #(
      .A_W   (A_W),
      .B_W   (B_W),
      .CHUNKS(CHUNKS),
      .REG   (0)
  ) u_mul (
      .clk_i(1'b0),
      .en_i (1'b0),
      .a_i  (a),
      .b_i  (b),
      .p_o  (p)
  );

  integer i, j, pairs = 0, errors = 0;
  initial begin
    for (i = 0; i < (1 << A_W); i = i + 1) begin
      for (j = 0; j < (1 << B_W); j = j + 1) begin
        a = i[A_W-1:0];
        b = j[B_W-1:0];
        #1;
        pairs = pairs + 1;
        if (p !== expect_p) begin
          if (errors < 5) $display("tb_mul: %0d * %0d gives %0d", a, b, p);
          errors = errors + 1;
        end
      end
    end
    $display("tb_mul: A_W %0d B_W %0d CHUNKS %0d: %0d pairs, %0d errors", A_W, B_W, CHUNKS, pairs,
             errors);
    $finish;
  end
endmodule
`default_nettype wire
