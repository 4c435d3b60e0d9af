// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_board_pins: a board top (board/icebreaker/, board/hx8k/) with
// its pins as ports named for the harness (sim/harness/harness.hpp drives
// clk_i), for polardot-board-sim (sim/board/polardot_board_sim.cpp).  The
// PLL is bypassed (sim/board/SB_PLL40_CORE.v): one clock per oscillator
// clock, and CLK_HZ / BAUD clocks per UART bit as on the board.
//
//   clk_i, rx_i, rts_ni --> polardot_icebreaker | polardot_hx8k --> tx_o, cts_no, led_o
//
// Parameters
//   BOARD      0 the iCEBreaker, 1 the HX8K breakout board
//   CLK_HZ, BAUD, DESIGN, PROM_FILE   the top's (rtl/polardot_board.v)
//
// Ports
//   clk_i    1   the board's clock
//   rx_i     1   UART from the host
//   tx_o     1   UART to the host
//   rts_ni   1   HX8K: the host can take bytes when low (the iCEBreaker has no RTS)
//   cts_no   1   HX8K: the board can take frames when low (iCEBreaker: always 0)
//   led_o    8   the LEDs, 1 = lit: iCEBreaker {6'b0, green, red}; HX8K LED[7:0]
module polardot_board_pins #(
    parameter integer BOARD     = 1,
    parameter integer CLK_HZ    = 48000000,
    parameter integer BAUD      = 3000000,
    parameter integer DESIGN    = 0,
    parameter         PROM_FILE = ""
) (
    input  wire       clk_i,
    input  wire       rx_i,
    output wire       tx_o,
    input  wire       rts_ni,
    output wire       cts_no,
    output wire [7:0] led_o
);

  generate
    if (BOARD == 0) begin : g_icebreaker
      wire ledr_n, ledg_n;
      wire unused_rts = rts_ni;
      polardot_icebreaker #(
          .CLK_HZ   (CLK_HZ),
          .BAUD     (BAUD),
          .DESIGN   (DESIGN),
          .PROM_FILE(PROM_FILE)
      ) u_top (
          .CLK   (clk_i),
          .RX    (rx_i),
          .TX    (tx_o),
          .BTN_N (1'b1),
          .LEDR_N(ledr_n),
          .LEDG_N(ledg_n)
      );
      assign cts_no = 1'b0;
      assign led_o  = {6'd0, !ledg_n, !ledr_n};
    end else begin : g_hx8k
      polardot_hx8k #(
          .CLK_HZ   (CLK_HZ),
          .BAUD     (BAUD),
          .DESIGN   (DESIGN),
          .PROM_FILE(PROM_FILE)
      ) u_top (
          .CLK  (clk_i),
          .RX   (rx_i),
          .TX   (tx_o),
          .RTS_N(rts_ni),
          .CTS_N(cts_no),
          .LED  (led_o)
      );
    end
  endgenerate

endmodule
`default_nettype wire
