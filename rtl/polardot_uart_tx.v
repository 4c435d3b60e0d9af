// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_uart_tx: a UART transmitter, 8 data bits, no parity, 1 stop bit,
// least significant bit first, idle high (docs/formats.md, "The UART
// frames").
//
//   data_i, valid_i/ready_o --> shift_q: stop, 8 data, start --> tx_o
//
// ready_o is high while nothing is being sent; a byte is taken on a clock
// with valid_i and ready_o high and leaves in 10 bits of CLKS_PER_BIT clocks
// each, the stop bit last.  ready_o comes from a register.
//
// Parameters
//   CLKS_PER_BIT  clocks per bit, CLK_HZ / BAUD rounded, [4, 65535]
//
// Ports
//   clk_i, rst_ni      1   clock, asynchronous reset (active low): idle line
//   data_i             8   the byte to send
//   valid_i, ready_o   1   the byte's handshake
//   tx_o               1   the line to the other side (a register)
module polardot_uart_tx #(
    parameter integer CLKS_PER_BIT = 16
) (
    input  wire       clk_i,
    input  wire       rst_ni,
    input  wire [7:0] data_i,
    input  wire       valid_i,
    output wire       ready_o,
    output wire       tx_o
);

  polardot_check_range #(
      .MODULE("polardot_uart_tx"),
      .NAME  ("CLKS_PER_BIT"),
      .VALUE (CLKS_PER_BIT),
      .MIN   (4),
      .MAX   (65535)
  ) u_check_clks ();

  localparam integer CountW = $clog2(CLKS_PER_BIT);  // a count of clocks within a bit
  localparam integer FullI = CLKS_PER_BIT - 1;
  localparam [CountW-1:0] Full = FullI[CountW-1:0];

  reg [8:0] shift_q;  // the bits still to send after the one on the line, stop bit on top
  reg [3:0] bits_q;  // bits left to send including the one on the line, 0..10
  reg [CountW-1:0] count_q;  // clocks left of the bit on the line
  reg tx_q;

  wire idle = (bits_q == 4'd0);
  wire take = valid_i && idle;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      shift_q <= 9'h1ff;
      bits_q  <= 4'd0;
      count_q <= {CountW{1'b0}};
      tx_q    <= 1'b1;
    end else if (take) begin
      tx_q    <= 1'b0;  // the start bit
      shift_q <= {1'b1, data_i};
      bits_q  <= 4'd10;
      count_q <= Full;
    end else if (!idle) begin
      if (count_q != 0) count_q <= count_q - 1'b1;
      else begin
        bits_q  <= bits_q - 1'b1;
        count_q <= Full;
        tx_q    <= (bits_q == 4'd1) ? 1'b1 : shift_q[0];
        shift_q <= {1'b1, shift_q[8:1]};
      end
    end
  end

  assign ready_o = idle;
  assign tx_o    = tx_q;

endmodule
`default_nettype wire
