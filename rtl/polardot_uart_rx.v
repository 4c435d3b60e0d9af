// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_uart_rx: a UART receiver, 8 data bits, no parity, 1 stop bit,
// least significant bit first, idle high (docs/formats.md, "The UART
// frames").
//
//   rx_i --> sync_q (2 flip-flops) --> start / 8 data / stop, each sampled
//            in the middle of its bit --> data_o, valid_o, frame_err_o
//
// A start bit is a low line seen again half a bit later (a shorter low
// pulse is a glitch and ignored).  After the stop bit's sample valid_o is
// high for one clock with the byte on data_o; frame_err_o is high with it
// when the stop bit was low (a framing error: the byte is not to be used).
// After a framing error the receiver waits for the line to go high before
// it looks for a start bit again, so a held-low line (a break) gives one
// error, not a stream of them.
//
// Parameters
//   CLKS_PER_BIT  clocks per bit, CLK_HZ / BAUD rounded, [4, 65535]
//
// Ports
//   clk_i, rst_ni   1   clock, asynchronous reset (active low)
//   rx_i            1   the line from the other side (asynchronous)
//   data_o          8   the byte received (valid with valid_o)
//   valid_o         1   a byte has ended: data_o and frame_err_o are its
//   frame_err_o     1   the byte's stop bit was low
module polardot_uart_rx #(
    parameter integer CLKS_PER_BIT = 16
) (
    input  wire       clk_i,
    input  wire       rst_ni,
    input  wire       rx_i,
    output wire [7:0] data_o,
    output wire       valid_o,
    output wire       frame_err_o
);

  polardot_check_range #(
      .MODULE("polardot_uart_rx"),
      .NAME  ("CLKS_PER_BIT"),
      .VALUE (CLKS_PER_BIT),
      .MIN   (4),
      .MAX   (65535)
  ) u_check_clks ();

  localparam integer CountW = $clog2(CLKS_PER_BIT);  // a count of clocks within a bit
  localparam integer HalfI = (CLKS_PER_BIT - 1) / 2;
  localparam integer FullI = CLKS_PER_BIT - 1;
  localparam [CountW-1:0] Half = HalfI[CountW-1:0];  // start edge to the middle of the start bit
  localparam [CountW-1:0] Full = FullI[CountW-1:0];  // one bit to the next

  localparam [2:0] Idle = 3'd0, Start = 3'd1, Data = 3'd2, Stop = 3'd3, WaitHigh = 3'd4;

  reg [1:0] sync_q;  // rx_i through two flip-flops; sync_q[1] is the line
  reg [2:0] state_q, state_d;
  reg [CountW-1:0] count_q, count_d;  // clocks left to the next sample
  reg [2:0] bit_q, bit_d;  // the data bit being received, 0..7
  reg [7:0] shift_q, shift_d;  // the data bits so far, the newest on top
  reg valid_q, valid_d;
  reg err_q, err_d;

  wire line = sync_q[1];

  always @* begin
    state_d = state_q;
    count_d = count_q;
    bit_d   = bit_q;
    shift_d = shift_q;
    valid_d = 1'b0;
    err_d   = 1'b0;
    case (state_q)
      Idle:
      if (!line) begin
        state_d = Start;
        count_d = Half;
      end
      Start:
      if (count_q != 0) count_d = count_q - 1'b1;
      else if (line) state_d = Idle;  // a glitch, not a start bit
      else begin
        state_d = Data;
        count_d = Full;
        bit_d   = 3'd0;
      end
      Data:
      if (count_q != 0) count_d = count_q - 1'b1;
      else begin
        shift_d = {line, shift_q[7:1]};
        count_d = Full;
        bit_d   = bit_q + 1'b1;
        if (bit_q == 3'd7) state_d = Stop;
      end
      Stop:
      if (count_q != 0) count_d = count_q - 1'b1;
      else begin
        valid_d = 1'b1;
        err_d   = !line;
        state_d = line ? Idle : WaitHigh;
      end
      default:  // WaitHigh: after a framing error, until the line is idle again
      if (line) state_d = Idle;
    endcase
  end

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sync_q  <= 2'b11;
      state_q <= Idle;
      count_q <= {CountW{1'b0}};
      bit_q   <= 3'd0;
      shift_q <= 8'd0;
      valid_q <= 1'b0;
      err_q   <= 1'b0;
    end else begin
      sync_q  <= {sync_q[0], rx_i};
      state_q <= state_d;
      count_q <= count_d;
      bit_q   <= bit_d;
      shift_q <= shift_d;
      valid_q <= valid_d;
      err_q   <= err_d;
    end
  end

  assign data_o      = shift_q;
  assign valid_o     = valid_q;
  assign frame_err_o = err_q;

endmodule
`default_nettype wire
