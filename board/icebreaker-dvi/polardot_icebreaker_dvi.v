// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_icebreaker_dvi: the video board on the iCEBreaker (iCE40UP5K-SG48,
// 12 MHz oscillator) with the 12-bit DVI PMOD on PMOD 1A and 1B: 640 x 480
// at 59.82 frames a second, every pixel shaded as the beam comes to it
// (rtl/polardot_video_board.v; docs/formats.md, "The video board").
//
//   CLK (12 MHz) --> u_pll (SB_PLL40_PAD: 12 * 67 / 2^5 = 25.125 MHz) --> clk
//   BTN_N, lock --> u_por --> rst_n
//   clk, rst_n --> u_core --> de, syncs, r, g, b --> g_pin (SB_IO, registered) --> DVI_*
//   clk --> u_dvi_clk (SB_IO, DDR: 0 then 1) --> DVI_CLK
//   LEDR_N: lit once the beam found a pixel not ready (underflow, sticky until reset)
//   LEDG_N: frames are flowing: lit for 32 frames, dark for 32 (about 1.07 s a period)
//
// The pins.  Every data pin (DVI_DE, DVI_HSYNC, DVI_VSYNC, DVI_R, DVI_G,
// DVI_B) leaves the register of its own I/O cell (SB_IO, PIN_TYPE 010100:
// registered output), which the core's registered outputs feed: all fifteen
// change together just after the pixel clock's rising edge, one clock
// after the core's outputs.  The DVI clock is the pixel clock inverted, made
// by the DDR register of its I/O cell (PIN_TYPE 010000, D_OUT_0 = 0 for the
// half period after the rising edge, D_OUT_1 = 1 for the half after the
// falling edge): its rising edge, where the transmitter samples, comes half
// a period (19.9 ns) after the data changed, in the middle of each pixel.
// A DDR cell rather than an inverter in the fabric: the clock pin then
// leaves through the same kind of I/O register as the data, with the same
// clock-to-pin delay, where a LUT and its routing on the clock's path would
// move the edge by an amount nextpnr does not constrain.
//
// Parameters
//   PROM_FILE, BUMP_FILE, SPEC_FILE, LINE_FILE, ASIN_FILE   the core's tables
//              (absolute paths; board/bitstream.py passes rtl/prom/'s)
//   ALPHA_L, BETA_L0, STEP   the light's orbit (rtl/polardot_video_board.v)
//   PLL_DIVR, PLL_DIVF, PLL_DIVQ, PLL_FILTER_RANGE   from `icepll -i 12 -o 25.125`
//              (board/bitstream.py runs it): DIVR 0, DIVF 66, DIVQ 5, FILTER_RANGE 1
//
// Ports: the pins of board/icebreaker-dvi/icebreaker-dvi.pcf
//   CLK          12 MHz oscillator
//   BTN_N        the user button: pressed (low) resets the board
//   LEDR_N       red LED (low: lit), see above
//   LEDG_N       green LED (low: lit), see above
//   DVI_CLK      the pixel clock to the transmitter
//   DVI_HSYNC    horizontal sync (active low)
//   DVI_VSYNC    vertical sync (active low)
//   DVI_DE       data enable (active high)
//   DVI_R, DVI_G, DVI_B   4 bits each, 0 while DVI_DE is low
module polardot_icebreaker_dvi #(
    parameter         PROM_FILE        = "",
    parameter         BUMP_FILE        = "",
    parameter         SPEC_FILE        = "",
    parameter         LINE_FILE        = "",
    parameter         ASIN_FILE        = "",
    parameter integer ALPHA_L          = 341,
    parameter integer BETA_L0          = 3584,
    parameter integer STEP             = 8,
    parameter integer PLL_DIVR         = 0,
    parameter integer PLL_DIVF         = 66,
    parameter integer PLL_DIVQ         = 5,
    parameter integer PLL_FILTER_RANGE = 1
) (
    input  wire       CLK,
    input  wire       BTN_N,
    output wire       LEDR_N,
    output wire       LEDG_N,
    output wire       DVI_CLK,
    output wire       DVI_HSYNC,
    output wire       DVI_VSYNC,
    output wire       DVI_DE,
    output wire [3:0] DVI_R,
    output wire [3:0] DVI_G,
    output wire [3:0] DVI_B
);

  polardot_check_range #(.MODULE("polardot_icebreaker_dvi"), .NAME("PLL_DIVR"), .VALUE(PLL_DIVR),
                         .MIN(0), .MAX(15)) u_check_divr ();
  polardot_check_range #(.MODULE("polardot_icebreaker_dvi"), .NAME("PLL_DIVF"), .VALUE(PLL_DIVF),
                         .MIN(0), .MAX(127)) u_check_divf ();
  polardot_check_range #(.MODULE("polardot_icebreaker_dvi"), .NAME("PLL_DIVQ"), .VALUE(PLL_DIVQ),
                         .MIN(1), .MAX(6)) u_check_divq ();
  polardot_check_range #(.MODULE("polardot_icebreaker_dvi"), .NAME("PLL_FILTER_RANGE"),
                         .VALUE(PLL_FILTER_RANGE), .MIN(0), .MAX(7)) u_check_filter ();

  wire clk, lock, rst_n;
  wire unused_global;  // the PLL's global output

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

  wire de, hsync_n, vsync_n, frame_done, underflow;
  wire [3:0] r, g, b;
  wire [15:0] frame_n;
  wire [31:0] unused_crc;
  wire [11:0] unused_alpha, unused_beta;
  polardot_video_board #(
      .PROM_FILE(PROM_FILE),
      .BUMP_FILE(BUMP_FILE),
      .SPEC_FILE(SPEC_FILE),
      .LINE_FILE(LINE_FILE),
      .ASIN_FILE(ASIN_FILE),
      .ALPHA_L  (ALPHA_L),
      .BETA_L0  (BETA_L0),
      .STEP     (STEP)
  ) u_core (
      .clk_i       (clk),
      .rst_ni      (rst_n),
      .de_o        (de),
      .hsync_no    (hsync_n),
      .vsync_no    (vsync_n),
      .r_o         (r),
      .g_o         (g),
      .b_o         (b),
      .frame_done_o(frame_done),
      .frame_n_o   (frame_n),
      .crc_o       (unused_crc),
      .alpha_l_o   (unused_alpha),
      .beta_l_o    (unused_beta),
      .underflow_o (underflow)
  );

  // ------------------------------------------------------------ the pins
  wire [14:0] pin_d = {de, hsync_n, vsync_n, r, g, b};  // the core's registers
  wire [14:0] pin_q;  // the I/O cells' registers
  genvar i;
  generate
    for (i = 0; i < 15; i = i + 1) begin : g_pin
      SB_IO #(
          .PIN_TYPE(6'b010100)  // output registered, always enabled
      ) u_io (
          .PACKAGE_PIN (pin_q[i]),
          .OUTPUT_CLK  (clk),
          .CLOCK_ENABLE(1'b1),
          .D_OUT_0     (pin_d[i]),
          .D_OUT_1     (1'b0)
      );
    end
  endgenerate
  assign {DVI_DE, DVI_HSYNC, DVI_VSYNC, DVI_R, DVI_G, DVI_B} = pin_q;

  SB_IO #(
      .PIN_TYPE(6'b010000)  // output DDR, always enabled
  ) u_dvi_clk (
      .PACKAGE_PIN (DVI_CLK),
      .OUTPUT_CLK  (clk),
      .CLOCK_ENABLE(1'b1),
      .D_OUT_0     (1'b0),  // low for the half period after the rising edge
      .D_OUT_1     (1'b1)   // high after the falling edge: the pixel clock inverted
  );

  // The LEDs (active low).
  assign LEDR_N = !underflow;
  assign LEDG_N = !frame_n[5];

  // Unused on purpose: the frame's check and light (the simulations read
  // them from the core), the frame strobe, the PLL's global output, the
  // frame number's other bits.
  wire unused_ok = &{1'b0, unused_crc, unused_alpha, unused_beta, frame_done, unused_global,
                     frame_n[15:6], frame_n[4:0]};

endmodule
`default_nettype wire
