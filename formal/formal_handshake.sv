// SPDX-License-Identifier: Apache-2.0
// formal_handshake: the handshake properties of polardot_fig2 (DESIGN 0) or
// polardot_pipe (DESIGN 1), for Yosys (read_verilog -formal -sv; sat).
//
// Environment (assumed): the block starts in reset; the producer holds
// in_valid and the vector while in_valid is high and in_ready low.
// Properties (asserted):
//   out_hold   out_valid high and out_ready low: next clock out_valid is
//              still high and dot unchanged (data stays put, valid never
//              drops without a transfer)
//   no_phantom a result is offered only while some accepted vector has not
//              been delivered (no result without a vector)
//   bounded    results never outnumber accepted vectors, and no more are in
//              flight than the block has stages
//   reset      the clock after a reset, nothing is offered and nothing is
//              in flight
//   in_reset   while rst_n is low, in_ready and out_valid are low: a vector
//              offered during reset is not taken, and no result is offered
// PROM1 is formal/polardot_rom_free.v in formal/prove.sh (PROM_FILE is only
// passed through, and must not be empty: rtl/polardot_check.v).
module formal_handshake #(
    parameter integer DESIGN  = 0,
    parameter integer ANGLE_W = 12,
    parameter integer COS_W   = 12,
    parameter         PROM_FILE = "",
    // 1: replace the properties by "no result ever appears", which must FAIL;
    // it shows the assumptions leave real traffic to check (not vacuous).
    parameter integer WITNESS   = 0
) (
    input wire               clk,
    input wire               rst_n,
    input wire               in_valid,
    input wire [ANGLE_W-1:0] alpha_n,
    input wire [ANGLE_W-1:0] beta_n,
    input wire [ANGLE_W-1:0] alpha_l,
    input wire [ANGLE_W-1:0] beta_l,
    input wire               out_ready
);
  wire in_ready, out_valid;
  wire signed [COS_W+1:0] dot;
  localparam integer CAPACITY = DESIGN == 0 ? 3 : 4;

  generate
    if (DESIGN == 0) begin : g_seq
      polardot_fig2 #(.ANGLE_W(ANGLE_W), .COS_W(COS_W), .PROM_FILE(PROM_FILE)) dut (
          .clk_i(clk), .rst_ni(rst_n), .in_valid_i(in_valid), .in_ready_o(in_ready),
          .alpha_n_i(alpha_n), .beta_n_i(beta_n), .alpha_l_i(alpha_l), .beta_l_i(beta_l),
          .out_valid_o(out_valid), .out_ready_i(out_ready), .dot_o(dot));
    end else begin : g_pipe
      polardot_pipe #(.ANGLE_W(ANGLE_W), .COS_W(COS_W), .PROM_FILE(PROM_FILE)) dut (
          .clk_i(clk), .rst_ni(rst_n), .in_valid_i(in_valid), .in_ready_o(in_ready),
          .alpha_n_i(alpha_n), .beta_n_i(beta_n), .alpha_l_i(alpha_l), .beta_l_i(beta_l),
          .out_valid_o(out_valid), .out_ready_i(out_ready), .dot_o(dot));
    end
  endgenerate

  // Vectors accepted and not yet delivered.
  reg [3:0] in_flight = 0;
  reg       started = 0;  // a reset has been seen
  always @(posedge clk) begin
    if (!rst_n) begin
      in_flight <= 0;
      started   <= 1;
    end else begin
      in_flight <= in_flight + (in_valid && in_ready) - (out_valid && out_ready);
    end
  end

  reg past_valid = 0;
  always @(posedge clk) past_valid <= 1;

  always @(*) begin
    if (!past_valid) assume (!rst_n);
  end

  always @(posedge clk) begin
    if (past_valid && $past(rst_n) && $past(in_valid && !in_ready)) begin
      assume (in_valid);
      assume (alpha_n == $past(alpha_n) && beta_n == $past(beta_n) &&
              alpha_l == $past(alpha_l) && beta_l == $past(beta_l));
    end
    if (WITNESS != 0) begin
      witness : assert (!(out_valid && out_ready && $past(out_valid && !out_ready)));
    end else if (past_valid && started && rst_n && $past(rst_n) && $past(out_valid && !out_ready)) begin
      out_hold : assert (out_valid && dot == $past(dot));
    end
    if (WITNESS == 0 && started && rst_n) begin
      no_phantom : assert (!out_valid || in_flight != 0);
      bounded : assert (in_flight <= CAPACITY);
    end
    if (WITNESS == 0 && past_valid && $past(!rst_n)) begin
      reset : assert (!out_valid && in_flight == 0);
    end
    if (WITNESS == 0 && !rst_n) begin
      in_reset : assert (!in_ready && !out_valid);
    end
  end
endmodule
