// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_icebreaker: the block on the iCEBreaker (iCE40UP5K-SG48, 12 MHz
// oscillator, FT2232H channel B as the UART; docs/board.md).
//
//   CLK (12 MHz) --> u_pll (SB_PLL40_PAD) --> clk, CLK_HZ --> u_board
//   BTN_N, lock --> u_por --> rst_n
//   RX --> u_board --> TX;  LEDR_N: an error was counted;  LEDG_N: results
//
// The board's FPGA has no RTS/CTS line to the FT2232H, so there is no
// hardware flow control: the host keeps at most VEC_DEPTH (16) vectors
// unanswered (polardot-uart --window; rtl/polardot_board.v).
//
// Parameters
//   CLK_HZ     the PLL's output frequency (icepll's "achieved" figure)
//   BAUD       UART bits per second
//   DESIGN     the block (rtl/polardot_board.v)
//   PROM_FILE  absolute path of PROM1's table, rtl/prom/polardot_cos_a12_c12.hex
//   PLL_DIVR, PLL_DIVF, PLL_DIVQ, PLL_FILTER_RANGE   from `icepll -p -o MHz`
//              (board/bitstream.py runs it; the defaults are 12 -> 30 MHz)
//
// Ports: the pins of board/icebreaker/icebreaker.pcf
//   CLK      12 MHz oscillator
//   RX, TX   UART from and to the FT2232H
//   BTN_N    the user button: pressed (low) resets the board
//   LEDR_N   red LED, lit (low) once an error was counted
//   LEDG_N   green LED, lit (low) while results are flowing
module polardot_icebreaker #(
    parameter integer CLK_HZ           = 30000000,
    parameter integer BAUD             = 3000000,
    parameter integer DESIGN           = 0,
    parameter         PROM_FILE        = "",
    parameter integer PLL_DIVR         = 0,
    parameter integer PLL_DIVF         = 79,
    parameter integer PLL_DIVQ         = 5,
    parameter integer PLL_FILTER_RANGE = 1
) (
    input  wire CLK,
    input  wire RX,
    output wire TX,
    input  wire BTN_N,
    output wire LEDR_N,
    output wire LEDG_N
);

  wire clk, lock, rst_n, err_led, act_led;
  wire unused_cts_n, unused_global;  // no RTS/CTS on this board; the PLL's global output

  SB_PLL40_PAD #(
      .FEEDBACK_PATH("SIMPLE"),
      .DIVR         (PLL_DIVR[3:0]),
      .DIVF         (PLL_DIVF[6:0]),
      .DIVQ         (PLL_DIVQ[2:0]),
      .FILTER_RANGE (PLL_FILTER_RANGE[2:0])
  ) u_pll (
      .PACKAGEPIN  (CLK),
      .PLLOUTCORE  (clk),
      .PLLOUTGLOBAL(unused_global),
      .LOCK        (lock),
      .RESETB      (1'b1),
      .BYPASS      (1'b0)
  );

  polardot_por #(
      .HOLD(1024)
  ) u_por (
      .clk_i (clk),
      .lock_i(lock),
      .btn_ni(BTN_N),
      .rst_no(rst_n)
  );

  polardot_board #(
      .DESIGN   (DESIGN),
      .ANGLE_W  (12),
      .COS_W    (12),
      .PROM_FILE(PROM_FILE),
      .CLK_HZ   (CLK_HZ),
      .BAUD     (BAUD)
  ) u_board (
      .clk_i    (clk),
      .rst_ni   (rst_n),
      .rx_i     (RX),
      .tx_o     (TX),
      .rts_ni   (1'b0),
      .cts_no   (unused_cts_n),
      .err_led_o(err_led),
      .act_led_o(act_led)
  );

  assign LEDR_N = !err_led;
  assign LEDG_N = !act_led;

endmodule
`default_nettype wire
