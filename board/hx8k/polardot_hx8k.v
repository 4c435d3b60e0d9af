// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_hx8k: the block on the iCE40-HX8K breakout board
// (iCE40HX8K-CT256, 12 MHz oscillator, FT2232H channel B as the UART with
// RTS/CTS; docs/board.md).
//
//   CLK (12 MHz) --> u_pll (SB_PLL40_CORE) --> clk, CLK_HZ --> u_board
//   lock --> u_por --> rst_n
//   RX, RTS_N --> u_board --> TX, CTS_N;  LED[7:0]: see below
//
// The clock pin J3 is not a PLL input pad, so the PLL is SB_PLL40_CORE fed
// from the fabric.  Hardware flow control: RTS_N high (the host cannot take
// more) holds the board's transmitter between bytes; CTS_N high asks the
// host to stop sending while the vector FIFO is nearly full
// (rtl/polardot_board.v).
//
// Parameters
//   CLK_HZ     the PLL's output frequency (icepll's "achieved" figure)
//   BAUD       UART bits per second
//   DESIGN     the block (rtl/polardot_board.v)
//   PROM_FILE  absolute path of PROM1's table, rtl/prom/polardot_cos_a12_c12.hex
//   PLL_DIVR, PLL_DIVF, PLL_DIVQ, PLL_FILTER_RANGE   from `icepll -o MHz`
//              (board/bitstream.py runs it; the defaults are 12 -> 48 MHz)
//
// Ports: the pins of board/hx8k/hx8k.pcf
//   CLK        12 MHz oscillator
//   RX, TX     UART from and to the FT2232H
//   RTS_N      from the FT2232H: low while the host can take bytes
//   CTS_N      to the FT2232H: low while the board can take frames
//   LED[0]     lit once an error was counted
//   LED[1]     lit while results are flowing
//   LED[2]     the PLL is locked
//   LED[3]     CTS_N is high (the vector FIFO is nearly full)
//   LED[7:4]   off
module polardot_hx8k #(
    parameter integer CLK_HZ           = 48000000,
    parameter integer BAUD             = 3000000,
    parameter integer DESIGN           = 0,
    parameter         PROM_FILE        = "",
    parameter integer PLL_DIVR         = 0,
    parameter integer PLL_DIVF         = 63,
    parameter integer PLL_DIVQ         = 4,
    parameter integer PLL_FILTER_RANGE = 1
) (
    input  wire       CLK,
    input  wire       RX,
    output wire       TX,
    input  wire       RTS_N,
    output wire       CTS_N,
    output wire [7:0] LED
);

  wire clk, lock, rst_n, err_led, act_led, cts_n;
  wire unused_global;  // the PLL's global-buffer output; PLLOUTCORE is used

  SB_PLL40_CORE #(
      .FEEDBACK_PATH("SIMPLE"),
      .DIVR         (PLL_DIVR[3:0]),
      .DIVF         (PLL_DIVF[6:0]),
      .DIVQ         (PLL_DIVQ[2:0]),
      .FILTER_RANGE (PLL_FILTER_RANGE[2:0])
  ) u_pll (
      .REFERENCECLK(CLK),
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
      .btn_ni(1'b1),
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
      .rts_ni   (RTS_N),
      .cts_no   (cts_n),
      .err_led_o(err_led),
      .act_led_o(act_led)
  );

  assign CTS_N = cts_n;
  assign LED   = {4'b0000, cts_n, lock, act_led, err_led};

endmodule
`default_nettype wire
