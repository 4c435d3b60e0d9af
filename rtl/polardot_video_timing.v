// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_video_timing: the beam of a raster display, one pixel a clock:
// the counters x (pixels of a line, x first) and y (lines of a frame) and,
// for the same (x, y), data enable, horizontal and vertical sync
// (docs/formats.md, "The timing: 640 x 480 at 60 Hz").  The defaults are
// that section's 640 x 480: 800 clocks a line, 525 lines a frame.
//
//   x: | active H_ACTIVE | front H_FRONT | sync H_SYNC | back H_BACK |
//   y: | active V_ACTIVE | front V_FRONT | sync V_SYNC | back V_BACK |
//   de_o = x < H_ACTIVE and y < V_ACTIVE
//   hsync active while H_ACTIVE + H_FRONT <= x < H_ACTIVE + H_FRONT + H_SYNC
//   vsync active while V_ACTIVE + V_FRONT <= y < V_ACTIVE + V_FRONT + V_SYNC
//
// Every output comes from a register (hsync_o and vsync_o through their
// polarity, a constant) and all of them describe the same position: in the
// clock where x_o, y_o read (x, y), de_o, hsync_o, vsync_o and the strobes
// are those of (x, y).  Each is set from equality comparisons of the
// position before, so no carry chain lies before them.  A frame starts at (0, 0).  The reset puts
// the beam at (0, V_ACTIVE), the first line of the vertical blanking, so
// that the first frame after reset starts V_FRONT + V_SYNC + V_BACK lines
// later and whatever feeds the beam has those lines to fill its queue.
//
// Parameters
//   H_ACTIVE   pixels a line shown, [1, 4093]
//   H_FRONT    clocks of the horizontal front porch, [0, 4094]
//   H_SYNC     clocks of horizontal sync, [1, 4095]
//   H_BACK     clocks of the horizontal back porch, [0, 4094]
//   V_ACTIVE   lines a frame shown, [1, 4093]
//   V_FRONT    lines of the vertical front porch, [0, 4094]
//   V_SYNC     lines of vertical sync, [1, 4095]
//   V_BACK     lines of the vertical back porch, [0, 4094]
//              (each total, active + front + sync + back, at most 4096)
//   HSYNC_POL  hsync_o's level during sync: 1 active high, 0 active low, [0, 1]
//   VSYNC_POL  vsync_o's level during sync, likewise, [0, 1]
//
// Ports
//   clk_i, rst_ni        1    the pixel clock, asynchronous reset (active low)
//   x_o, y_o            12    the position of this clock
//   de_o                 1    (x, y) is in the active area
//   hsync_o, vsync_o     1    the sync levels (HSYNC_POL, VSYNC_POL)
//   sof_o                1    (x, y) = (0, 0): a frame's first pixel
//   sol_o                1    x = 0 and y < V_ACTIVE: an active line's first pixel
//   eof_o                1    (x, y) = (H_ACTIVE - 1, V_ACTIVE - 1): a frame's last pixel
module polardot_video_timing #(
    parameter integer H_ACTIVE  = 640,
    parameter integer H_FRONT   = 16,
    parameter integer H_SYNC    = 96,
    parameter integer H_BACK    = 48,
    parameter integer V_ACTIVE  = 480,
    parameter integer V_FRONT   = 10,
    parameter integer V_SYNC    = 2,
    parameter integer V_BACK    = 33,
    parameter integer HSYNC_POL = 0,
    parameter integer VSYNC_POL = 0
) (
    input  wire        clk_i,
    input  wire        rst_ni,
    output wire [11:0] x_o,
    output wire [11:0] y_o,
    output wire        de_o,
    output wire        hsync_o,
    output wire        vsync_o,
    output wire        sof_o,
    output wire        sol_o,
    output wire        eof_o
);

  localparam integer HTotal = H_ACTIVE + H_FRONT + H_SYNC + H_BACK;
  localparam integer VTotal = V_ACTIVE + V_FRONT + V_SYNC + V_BACK;

  polardot_check_range #(.MODULE("polardot_video_timing"), .NAME("H_ACTIVE"), .VALUE(H_ACTIVE),
                         .MIN(1), .MAX(4093)) u_check_h_active ();
  polardot_check_range #(.MODULE("polardot_video_timing"), .NAME("H_FRONT"), .VALUE(H_FRONT),
                         .MIN(0), .MAX(4094)) u_check_h_front ();
  polardot_check_range #(.MODULE("polardot_video_timing"), .NAME("H_SYNC"), .VALUE(H_SYNC),
                         .MIN(1), .MAX(4095)) u_check_h_sync ();
  polardot_check_range #(.MODULE("polardot_video_timing"), .NAME("H_BACK"), .VALUE(H_BACK),
                         .MIN(0), .MAX(4094)) u_check_h_back ();
  polardot_check_range #(.MODULE("polardot_video_timing"),
                         .NAME("H_ACTIVE + H_FRONT + H_SYNC + H_BACK"), .VALUE(HTotal),
                         .MIN(2), .MAX(4096)) u_check_h_total ();
  polardot_check_range #(.MODULE("polardot_video_timing"), .NAME("V_ACTIVE"), .VALUE(V_ACTIVE),
                         .MIN(1), .MAX(4093)) u_check_v_active ();
  polardot_check_range #(.MODULE("polardot_video_timing"), .NAME("V_FRONT"), .VALUE(V_FRONT),
                         .MIN(0), .MAX(4094)) u_check_v_front ();
  polardot_check_range #(.MODULE("polardot_video_timing"), .NAME("V_SYNC"), .VALUE(V_SYNC),
                         .MIN(1), .MAX(4095)) u_check_v_sync ();
  polardot_check_range #(.MODULE("polardot_video_timing"), .NAME("V_BACK"), .VALUE(V_BACK),
                         .MIN(0), .MAX(4094)) u_check_v_back ();
  polardot_check_range #(.MODULE("polardot_video_timing"),
                         .NAME("V_ACTIVE + V_FRONT + V_SYNC + V_BACK"), .VALUE(VTotal),
                         .MIN(2), .MAX(4096)) u_check_v_total ();
  polardot_check_range #(.MODULE("polardot_video_timing"), .NAME("HSYNC_POL"), .VALUE(HSYNC_POL),
                         .MIN(0), .MAX(1)) u_check_hsync_pol ();
  polardot_check_range #(.MODULE("polardot_video_timing"), .NAME("VSYNC_POL"), .VALUE(VSYNC_POL),
                         .MIN(0), .MAX(1)) u_check_vsync_pol ();

  // The positions where something changes, as 13-bit constants (a total
  // of 4096 needs the 13th bit).  Every output is set from equalities on
  // the current position: the position before the one where it changes.
  localparam [12:0] HLast = HTotal[12:0] - 13'd1;  // the line's last clock
  localparam [12:0] VLast = VTotal[12:0] - 13'd1;  // the frame's last line
  localparam [12:0] HActEnd = H_ACTIVE[12:0] - 13'd1;  // x before the blanking
  localparam [12:0] HSyncOn = H_ACTIVE[12:0] + H_FRONT[12:0] - 13'd1;  // x before hsync
  localparam [12:0] HSyncOff = HSyncOn + H_SYNC[12:0];  // x before its end (HLast: the wrap)
  localparam [12:0] VActEnd = V_ACTIVE[12:0] - 13'd1;  // y before the blanking
  localparam [12:0] VSyncOn = V_ACTIVE[12:0] + V_FRONT[12:0] - 13'd1;  // y before vsync
  localparam [12:0] VSyncOff = VSyncOn + V_SYNC[12:0];  // y before its end
  // The frame's last pixel (H_ACTIVE - 1, V_ACTIVE - 1) comes after
  // (H_ACTIVE - 2, V_ACTIVE - 1), or with one pixel a line after the wrap
  // of the line before (the frame's last line when it has one line).
  localparam [0:0] OnePixel = (H_ACTIVE == 1);
  localparam [12:0] XBeforeEnd = OnePixel ? HLast : H_ACTIVE[12:0] - 13'd2;
  localparam [12:0] YBeforeEnd = !OnePixel ? VActEnd : (V_ACTIVE == 1) ? VLast : V_ACTIVE[12:0] - 13'd2;
  localparam [0:0] HPol = (HSYNC_POL != 0);
  localparam [0:0] VPol = (VSYNC_POL != 0);
  // The reset position (0, V_ACTIVE): vsync there only without a front porch.
  localparam [0:0] VsAtReset = (V_FRONT == 0);

  reg [12:0] x_q, y_q;  // the position, 13 bits (x, y < 4096)
  reg h_act_q, v_act_q, h_sync_q, v_sync_q;  // x < H_ACTIVE, y < V_ACTIVE; in sync
  reg de_q, sof_q, sol_q, eof_q;

  wire x_wrap = (x_q == HLast);
  // The flags of the next position.
  wire h_act_d = x_wrap ? 1'b1 : (x_q == HActEnd) ? 1'b0 : h_act_q;
  wire h_sync_d = (x_q == HSyncOn) ? 1'b1 : (x_q == HSyncOff) ? 1'b0 : h_sync_q;
  wire v_act_d = !x_wrap ? v_act_q : (y_q == VLast) ? 1'b1 : (y_q == VActEnd) ? 1'b0 : v_act_q;
  wire v_sync_d = !x_wrap ? v_sync_q : (y_q == VSyncOn) ? 1'b1 : (y_q == VSyncOff) ? 1'b0 : v_sync_q;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      x_q      <= 13'd0;
      y_q      <= V_ACTIVE[12:0];
      h_act_q  <= 1'b1;
      v_act_q  <= 1'b0;
      h_sync_q <= 1'b0;
      v_sync_q <= VsAtReset;
      de_q     <= 1'b0;
      sof_q    <= 1'b0;
      sol_q    <= 1'b0;
      eof_q    <= 1'b0;
    end else begin
      x_q      <= x_wrap ? 13'd0 : x_q + 13'd1;  // 13 bits, 0..HTotal-1
      if (x_wrap) y_q <= (y_q == VLast) ? 13'd0 : y_q + 13'd1;  // 13 bits, 0..VTotal-1
      h_act_q  <= h_act_d;
      v_act_q  <= v_act_d;
      h_sync_q <= h_sync_d;
      v_sync_q <= v_sync_d;
      de_q     <= h_act_d && v_act_d;
      sof_q    <= x_wrap && (y_q == VLast);
      sol_q    <= x_wrap && v_act_d;
      eof_q    <= (x_q == XBeforeEnd) && (y_q == YBeforeEnd);
    end
  end

  assign x_o     = x_q[11:0];
  assign y_o     = y_q[11:0];
  assign de_o    = de_q;
  assign hsync_o = h_sync_q ? HPol : !HPol;
  assign vsync_o = v_sync_q ? VPol : !VPol;
  assign sof_o   = sof_q;
  assign sol_o   = sol_q;
  assign eof_o   = eof_q;

  // Bit 12 of the position is always 0 (x, y < 4096): the 13th bit only
  // keeps the comparisons with a total of 4096 exact.
  wire unused_ok = &{1'b0, x_q[12], y_q[12]};

endmodule
`default_nettype wire
