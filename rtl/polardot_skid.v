// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_skid: a skid buffer on a valid/ready channel, so that the ready
// the sender sees (ready_o) comes from a register instead of from the
// receiver's ready (ready_i).  A pipeline whose stages load when the next
// one is empty or moving on has a combinational chain from its output
// ready back to its input ready; a skid buffer at each end cuts it, so
// out_ready_i reaches one register's logic only and in_ready_o is a
// register's output (docs/pipeline.md).
//
//   valid_i, data_i --+------------------------> valid_o, data_o
//                     |                    mux /
//                     +--> spare_q (skid) ----+
//   ready_o = !spare_valid_q                      <-- ready_i
//
// While the spare is empty, words pass straight through (no clock of
// latency) and ready_o is high.  A word that arrives in a clock where the
// receiver does not take it goes into the spare; ready_o is low from the
// next clock until the receiver has taken the spare, which it is offered
// first.  Order is kept, nothing is lost or duplicated, and data_o holds
// while valid_o is high and ready_i low.  The cost: one WIDTH-bit register,
// one flag and a WIDTH-bit multiplexer.
//
// Parameters
//   WIDTH   word width, [1, 128] (rtl/polardot_check.v)
//
// Ports
//   clk_i, rst_ni          1       clock, asynchronous reset (active low);
//                                  ready_o is low and the spare empty in reset
//   valid_i, ready_o       1       from the sender
//   data_i               WIDTH
//   valid_o, ready_i       1       to the receiver
//   data_o               WIDTH     the spare while it is full, else data_i
module polardot_skid #(
    parameter integer WIDTH = 48
) (
    input  wire             clk_i,
    input  wire             rst_ni,
    input  wire             valid_i,
    output wire             ready_o,
    input  wire [WIDTH-1:0] data_i,
    output wire             valid_o,
    input  wire             ready_i,
    output wire [WIDTH-1:0] data_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE("polardot_skid"),
      .WIDTH (WIDTH)
  ) u_check ();

  reg             spare_valid_q;  // spare_q holds a word the receiver has not taken
  reg [WIDTH-1:0] spare_q;

  assign ready_o = rst_ni && !spare_valid_q;  // a register (and the reset)
  assign valid_o = spare_valid_q || valid_i;
  assign data_o  = spare_valid_q ? spare_q : data_i;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      spare_valid_q <= 1'b0;
      spare_q       <= {WIDTH{1'b0}};
    end else if (spare_valid_q) begin
      if (ready_i) spare_valid_q <= 1'b0;  // the receiver took the spare
    end else if (valid_i && !ready_i) begin
      spare_valid_q <= 1'b1;  // taken from the sender, not by the receiver
      spare_q       <= data_i;
    end
  end

endmodule
`default_nettype wire
