// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_video_board: the video board without its PLL and pins
// (docs/formats.md, "The video board: the shader racing the beam"): a
// bump-mapped sphere, every pixel shaded by polardot_shader (UNIT 0,
// eq. (7)) as the beam comes to it, no frame buffer; a light that moves
// from frame to frame; 4 bits a channel, dithered; a CRC-32 of each frame.
//
//   u_src (sphere_src) --s_axis--> u_shader --m_axis--> dither at the
//     shader's own (x, y) --> FIFO (2^FIFO_LOG2 words of {r, g, b}, 12 bits,
//     one SB_RAM40_4K) --> popped by the beam where de --> registers --> pins
//   u_timing (video_timing) --> de, hsync, vsync, the pops --> registers --> pins
//   light writer (AXI4-Lite master) --> u_shader's LIGHT, HALF for frame n
//   pins --> u_crc (crc32) --> at the frame's end: frame_n_o, crc_o, light
//
// Flow.  inflight_q counts the pixels the source has issued and the beam
// has not yet consumed; the source may issue in a clock after one where it
// was below 2^FIFO_LOG2 - 1 (room_q, a register: at most one pixel is
// issued a clock, so the count stays at most 2^FIFO_LOG2).  So the source,
// the shader, the dither register and the FIFO together never hold more
// pixels than the FIFO has places: the FIFO cannot overflow, and the
// shader's m_axis_tready is 1 (it never stalls; only the latch at each
// frame's start drains it).  The source runs ahead of the
// beam by at most that many pixels.  The beam starts at the vertical
// blanking (polardot_video_timing), so the FIFO is full when frame 0 starts;
// in a line's active part the source keeps up (one pixel a clock, the beam
// one a clock), in its blanking it refills.
//
// Underflow.  A pop that finds the FIFO empty shows black, sets
// underflow_o, and counts the pixel it missed as consumed: fifo_n_q goes
// below 0, and the pixels that arrive while it is below 0 (or at 0 in the
// clock of a missed pop) are dropped, so every later pixel is still shown
// at its own place.
//
// The light.  After reset, and again when a frame's last pixel has been
// transferred into the shader, the writer writes LIGHT (0x04) then HALF
// (0x08) for the next frame, each waiting for its response (bresp); only
// then may the source issue that frame's first pixel (frame_i).  So by the
// shader's latch rule frame n is shaded with
//   alpha_l = ALPHA_L, beta_l = (BETA_L0 + n STEP) mod 2^12,
//   alpha_h = alpha_l >>> 1, beta_h = beta_l >>> 1 (12-bit codes read as signed).
//
// The pins.  The timing's position of clock t is on the pins (de_o, syncs,
// levels, all registers) in clock t + 2: the FIFO's read takes one clock,
// the output register the other.  The CRC absorbs each pixel as it goes to
// the pins (two bytes: {g, b}, then {0, r}); in the clock after a frame's
// last active pixel was on the pins, frame_done_o is high for one clock and
// frame_n_o, crc_o, alpha_l_o and beta_l_o hold that frame's values until
// the next frame's end (0 until the first).  After reset the first frame's
// first pixel comes onto the pins (de_o rises) at rising clock edge
// (V_FRONT + V_SYNC + V_BACK) x (H_ACTIVE + H_FRONT + H_SYNC + H_BACK) + 2
// after rst_ni rises (edge 36 002 at the defaults, counting the first edge
// with rst_ni high as 1), and each next frame's a frame's clocks later
// (800 x 525 = 420 000 at the defaults).
//
// No multiplier but the shader's: the source's -CX k_j is shifts and adds,
// the dither's 15 c is 16 c - c.
//
// Parameters
//   PROM_FILE, BUMP_FILE, SPEC_FILE   the shader's tables (absolute paths:
//              rtl/prom/polardot_cos_a12_c12.hex, polardot_shader_bump_b4_p8.hex,
//              polardot_shader_spec_s10.hex)
//   LINE_FILE, ASIN_FILE   the scene's tables (polardot_sphere_src)
//   ALPHA_L    the light's elevation code, [0, 4095]
//   BETA_L0    its azimuth in frame 0, [0, 4095]
//   STEP       codes its azimuth turns a frame, [-4095, 4095]
//   H_ACTIVE, H_FRONT, H_SYNC, H_BACK, V_ACTIVE, V_FRONT, V_SYNC, V_BACK
//              the beam's counts (polardot_video_timing; syncs active low)
//   CX, CY, R  the sphere (polardot_sphere_src)
//   FIFO_LOG2  the FIFO holds 2^FIFO_LOG2 pixels, [6, 8] (256: one SB_RAM40_4K;
//              at 32 the source's four clocks at each line's start and the
//              twenty-odd pixels inside the source and the shader leave the
//              FIFO a single word in simulation: 64 keeps a margin)
//
// Ports
//   clk_i, rst_ni        1    the pixel clock, asynchronous reset (active low)
//   de_o                 1    data enable (active high)
//   hsync_no, vsync_no   1    the syncs (active low)
//   r_o, g_o, b_o        4    the pixel's levels; 0 while de_o is low
//   frame_done_o         1    one clock high after a frame's last active pixel left the pins
//   frame_n_o           16    that frame's number n, from 0 after reset, mod 2^16
//   crc_o               32    its CRC-32
//   alpha_l_o, beta_l_o 12    the light it was shaded with
//   underflow_o          1    sticky until reset: the beam needed a pixel that was not ready
module polardot_video_board #(
    parameter         PROM_FILE = "",
    parameter         BUMP_FILE = "",
    parameter         SPEC_FILE = "",
    parameter         LINE_FILE = "",
    parameter         ASIN_FILE = "",
    parameter integer ALPHA_L   = 341,
    parameter integer BETA_L0   = 3584,
    parameter integer STEP      = 8,
    parameter integer H_ACTIVE  = 640,
    parameter integer H_FRONT   = 16,
    parameter integer H_SYNC    = 96,
    parameter integer H_BACK    = 48,
    parameter integer V_ACTIVE  = 480,
    parameter integer V_FRONT   = 10,
    parameter integer V_SYNC    = 2,
    parameter integer V_BACK    = 33,
    parameter integer CX        = 320,
    parameter integer CY        = 240,
    parameter integer R         = 200,
    parameter integer FIFO_LOG2 = 8
) (
    input  wire        clk_i,
    input  wire        rst_ni,
    output wire        de_o,
    output wire        hsync_no,
    output wire        vsync_no,
    output wire [ 3:0] r_o,
    output wire [ 3:0] g_o,
    output wire [ 3:0] b_o,
    output wire        frame_done_o,
    output wire [15:0] frame_n_o,
    output wire [31:0] crc_o,
    output wire [11:0] alpha_l_o,
    output wire [11:0] beta_l_o,
    output wire        underflow_o
);

  polardot_check_range #(.MODULE("polardot_video_board"), .NAME("ALPHA_L"), .VALUE(ALPHA_L),
                         .MIN(0), .MAX(4095)) u_check_alpha ();
  polardot_check_range #(.MODULE("polardot_video_board"), .NAME("BETA_L0"), .VALUE(BETA_L0),
                         .MIN(0), .MAX(4095)) u_check_beta ();
  polardot_check_range #(.MODULE("polardot_video_board"), .NAME("STEP"), .VALUE(STEP),
                         .MIN(-4095), .MAX(4095)) u_check_step ();
  polardot_check_range #(.MODULE("polardot_video_board"), .NAME("FIFO_LOG2"), .VALUE(FIFO_LOG2),
                         .MIN(6), .MAX(8)) u_check_fifo ();

  localparam [11:0] AlphaL = ALPHA_L[11:0];
  localparam [11:0] BetaL0 = BETA_L0[11:0];
  localparam [11:0] Step = STEP[11:0];  // mod 2^12: a negative STEP turns the other way
  // FIFO_LOG2 clamped into its range so that a rejected value still
  // elaborates far enough for u_check_fifo's message.
  localparam integer FL = (FIFO_LOG2 < 6) ? 6 : (FIFO_LOG2 > 8) ? 8 : FIFO_LOG2;
  // The counts of pixels: signed, 21 bits (a deficit of up to 2^20 pixels,
  // more than three frames, after underflows).
  localparam integer NW = 21;

  // ------------------------------------------------------------ the beam
  wire [11:0] unused_x, unused_y;
  wire beam_de, beam_hs, beam_vs, beam_sof, beam_eof, unused_sol;
  polardot_video_timing #(
      .H_ACTIVE (H_ACTIVE),
      .H_FRONT  (H_FRONT),
      .H_SYNC   (H_SYNC),
      .H_BACK   (H_BACK),
      .V_ACTIVE (V_ACTIVE),
      .V_FRONT  (V_FRONT),
      .V_SYNC   (V_SYNC),
      .V_BACK   (V_BACK),
      .HSYNC_POL(0),
      .VSYNC_POL(0)
  ) u_timing (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .x_o    (unused_x),
      .y_o    (unused_y),
      .de_o   (beam_de),
      .hsync_o(beam_hs),
      .vsync_o(beam_vs),
      .sof_o  (beam_sof),
      .sol_o  (unused_sol),
      .eof_o  (beam_eof)
  );

  // ------------------------------------------------------ the source
  reg  signed [NW-1:0] inflight_q;  // issued, not yet consumed by the beam
  reg                  room_q;  // inflight_q was below 2^FL - 1 a clock ago
  reg                  light_ok_q;  // the next frame's light is written
  wire                 issue, issue_sof;
  wire                 src_valid, src_ready, src_user, src_last, src_eof;
  wire [         55:0] src_data;
  polardot_sphere_src #(
      .H_ACTIVE (H_ACTIVE),
      .V_ACTIVE (V_ACTIVE),
      .CX       (CX),
      .CY       (CY),
      .R        (R),
      .LINE_FILE(LINE_FILE),
      .ASIN_FILE(ASIN_FILE)
  ) u_src (
      .clk_i        (clk_i),
      .rst_ni       (rst_ni),
      .allow_i      (room_q),
      .frame_i      (light_ok_q),
      .issue_o      (issue),
      .issue_sof_o  (issue_sof),
      .m_axis_tvalid(src_valid),
      .m_axis_tready(src_ready),
      .m_axis_tdata (src_data),
      .m_axis_tuser (src_user),
      .m_axis_tlast (src_last),
      .eof_o        (src_eof)
  );
  // The frame's last pixel entered the shader: time to write the next light.
  wire frame_in = src_valid && src_ready && src_eof;

  // ------------------------------------------------ the light writer
  localparam [2:0] WIdle = 3'd0, WLight = 3'd1, WLightB = 3'd2, WHalf = 3'd3, WHalfB = 3'd4;
  reg  [ 2:0] wstate_q;
  reg         start_q;  // a light is to be written (after reset: frame 0's)
  reg  [11:0] beta_w_q;  // beta_l of the frame the writer writes for
  reg         awvalid_q, wvalid_q;
  reg  [13:0] awaddr_q;
  reg  [31:0] wdata_q;
  wire        awready, wready, bvalid;
  wire [ 1:0] unused_bresp;
  wire [11:0] beta_h = {beta_w_q[11], beta_w_q[11:1]};  // beta_l >>> 1
  wire [11:0] alpha_h = {AlphaL[11], AlphaL[11:1]};  // alpha_l >>> 1
  wire        aw_left = awvalid_q && !awready;  // AW still waits after this clock
  wire        w_left = wvalid_q && !wready;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wstate_q   <= WIdle;
      start_q    <= 1'b1;
      beta_w_q   <= BetaL0;
      awvalid_q  <= 1'b0;
      wvalid_q   <= 1'b0;
      awaddr_q   <= 14'd0;
      wdata_q    <= 32'd0;
      light_ok_q <= 1'b0;
    end else begin
      if (frame_in) start_q <= 1'b1;
      if (issue_sof) light_ok_q <= 1'b0;
      case (wstate_q)
        WIdle: begin
          if (start_q) begin
            start_q   <= 1'b0;
            wstate_q  <= WLight;
            awvalid_q <= 1'b1;
            wvalid_q  <= 1'b1;
            awaddr_q  <= 14'h0004;  // LIGHT
            wdata_q   <= {4'd0, beta_w_q, 4'd0, AlphaL};
          end
        end
        WLight, WHalf: begin
          awvalid_q <= aw_left;
          wvalid_q  <= w_left;
          if (!aw_left && !w_left) wstate_q <= (wstate_q == WLight) ? WLightB : WHalfB;
        end
        WLightB: begin
          if (bvalid) begin
            wstate_q  <= WHalf;
            awvalid_q <= 1'b1;
            wvalid_q  <= 1'b1;
            awaddr_q  <= 14'h0008;  // HALF
            wdata_q   <= {4'd0, beta_h, 4'd0, alpha_h};
          end
        end
        default: begin  // WHalfB
          if (bvalid) begin
            wstate_q   <= WIdle;
            light_ok_q <= 1'b1;
            beta_w_q   <= beta_w_q + Step;  // 12 bits, mod 2^12: the next frame's beta_l
          end
        end
      endcase
    end
  end
  wire bready = (wstate_q == WLightB) || (wstate_q == WHalfB);

  // ------------------------------------------------------ the shader
  wire        sh_valid, sh_user, sh_last;
  wire [23:0] sh_data;  // {red, blue, green}
  wire        unused_arready, unused_rvalid;
  wire [31:0] unused_rdata;
  wire [ 1:0] unused_rresp;
  polardot_shader #(
      .ANGLE_W  (12),
      .COS_W    (12),
      .UNIT     (0),
      .PIXEL_LH (0),
      .BUMP_LOG2(4),
      .PERT_W   (8),
      .SPEC_A   (10),
      .PROM_FILE(PROM_FILE),
      .BUMP_FILE(BUMP_FILE),
      .SPEC_FILE(SPEC_FILE)
  ) u_shader (
      .clk_i         (clk_i),
      .rst_ni        (rst_ni),
      .s_axis_tvalid (src_valid),
      .s_axis_tready (src_ready),
      .s_axis_tdata  (src_data),
      .s_axis_tuser  (src_user),
      .s_axis_tlast  (src_last),
      .m_axis_tvalid (sh_valid),
      .m_axis_tready (1'b1),  // the credits leave the FIFO room for every pixel inside
      .m_axis_tdata  (sh_data),
      .m_axis_tuser  (sh_user),
      .m_axis_tlast  (sh_last),
      .s_axil_awvalid(awvalid_q),
      .s_axil_awready(awready),
      .s_axil_awaddr (awaddr_q),
      .s_axil_wvalid (wvalid_q),
      .s_axil_wready (wready),
      .s_axil_wdata  (wdata_q),
      .s_axil_wstrb  (4'hF),
      .s_axil_bvalid (bvalid),
      .s_axil_bready (bready),
      .s_axil_bresp  (unused_bresp),
      .s_axil_arvalid(1'b0),
      .s_axil_arready(unused_arready),
      .s_axil_araddr (14'd0),
      .s_axil_rvalid (unused_rvalid),
      .s_axil_rready (1'b1),
      .s_axil_rdata  (unused_rdata),
      .s_axil_rresp  (unused_rresp)
  );

  // ------------------------------------ the dither, at the shader's (x, y)
  // The position of the next pixel out of the shader, mod 4: a start of
  // frame is (0, 0), the pixel after an end of line starts the next line.
  reg  [1:0] nx_q, ny_q;
  wire [1:0] px = sh_user ? 2'd0 : nx_q;
  wire [1:0] py = sh_user ? 2'd0 : ny_q;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      nx_q <= 2'd0;
      ny_q <= 2'd0;
    end else if (sh_valid) begin
      nx_q <= sh_last ? 2'd0 : px + 2'd1;  // 2 bits, mod 4
      ny_q <= sh_last ? py + 2'd1 : py;  // 2 bits, mod 4
    end
  end
  wire [3:0] dr, dg, db;
  polardot_dither4 u_dither_r (.level_i(sh_data[23:16]), .x_i(px), .y_i(py), .q_o(dr));
  polardot_dither4 u_dither_g (.level_i(sh_data[7:0]), .x_i(px), .y_i(py), .q_o(dg));
  polardot_dither4 u_dither_b (.level_i(sh_data[15:8]), .x_i(px), .y_i(py), .q_o(db));
  reg        push_q;  // word_q is the next pixel for the FIFO
  reg [11:0] word_q;  // {r, g, b}, 4 bits each
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      push_q <= 1'b0;
    end else begin
      push_q <= sh_valid;
    end
  end
  always @(posedge clk_i) begin
    if (sh_valid) word_q <= {dr, dg, db};
  end

  // ------------------------------------------------------------ the FIFO
  // fifo_n_q: the words in the FIFO, or (below 0) the pixels the beam
  // missed whose words are still to come and be dropped.
  reg  signed [NW-1:0] fifo_n_q;
  reg         [FL-1:0] wr_q, rd_q;  // the next place written, the head
  wire                 pop = beam_de;  // the beam consumes a pixel
  wire                 fifo_neg = fifo_n_q[NW-1];  // fifo_n_q < 0
  wire                 fifo_zero = (fifo_n_q == {NW{1'b0}});
  wire                 hit = pop && !fifo_neg && !fifo_zero;  // ... and the FIFO has it
  wire                 keep = push_q && !fifo_neg && !(fifo_zero && pop);
  wire        [  11:0] fifo_word;
  polardot_ram #(
      .WIDTH   (12),
      .ADDR_W  (FL),
      .MEM_FILE(""),
      .PLUSARG ("")
  ) u_fifo (
      .clk_i  (clk_i),
      .we_i   (keep),
      .waddr_i(wr_q),
      .wdata_i(word_q),
      .re_i   (hit),
      .raddr_i(rd_q),
      .rdata_o(fifo_word)
  );
  reg underflow_q;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      fifo_n_q    <= {NW{1'b0}};
      inflight_q  <= {NW{1'b0}};
      room_q      <= 1'b0;
      wr_q        <= {FL{1'b0}};
      rd_q        <= {FL{1'b0}};
      underflow_q <= 1'b0;
    end else begin
      // NW bits signed: + a pushed pixel (kept or dropped), - a consumed one
      // (the step +1, -1 or 0 in NW bits: one adder).
      fifo_n_q   <= fifo_n_q + {{(NW - 1) {pop && !push_q}}, pop ^ push_q};
      // NW bits signed: + an issued pixel, - a consumed one.
      inflight_q <= inflight_q + {{(NW - 1) {pop && !issue}}, pop ^ issue};
      // inflight_q < 2^FL - 1: negative, or the bits above FL clear and the
      // low FL bits not all set.
      room_q     <= inflight_q[NW-1] ||
                    (inflight_q[NW-2:FL] == {(NW - 1 - FL) {1'b0}} && inflight_q[FL-1:0] != {FL{1'b1}});
      if (keep) wr_q <= wr_q + 1'b1;  // FL bits, mod 2^FL
      if (hit) rd_q <= rd_q + 1'b1;  // FL bits, mod 2^FL
      if (pop && !hit) underflow_q <= 1'b1;
    end
  end

  // ------------------------------------------- the read, then the pins
  reg de1_q, hs1_q, vs1_q, hit1_q, sof1_q, eof1_q;  // the beam's clock t, in t + 1
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      de1_q  <= 1'b0;
      hs1_q  <= 1'b1;
      vs1_q  <= 1'b1;
      hit1_q <= 1'b0;
      sof1_q <= 1'b0;
      eof1_q <= 1'b0;
    end else begin
      de1_q  <= beam_de;
      hs1_q  <= beam_hs;
      vs1_q  <= beam_vs;
      hit1_q <= hit;
      sof1_q <= beam_sof;
      eof1_q <= beam_eof;
    end
  end
  wire [11:0] pix = hit1_q ? fifo_word : 12'd0;  // {r, g, b}; black for a missed pixel
  reg de_q, hs_q, vs_q, last_q;
  reg [11:0] rgb_q;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      de_q   <= 1'b0;
      hs_q   <= 1'b1;
      vs_q   <= 1'b1;
      rgb_q  <= 12'd0;
      last_q <= 1'b0;
    end else begin
      de_q   <= de1_q;
      hs_q   <= hs1_q;
      vs_q   <= vs1_q;
      rgb_q  <= pix;  // 0 while de is low: a hit needs de
      last_q <= de1_q && eof1_q;
    end
  end
  assign de_o     = de_q;
  assign hsync_no = hs_q;
  assign vsync_no = vs_q;
  assign r_o      = rgb_q[11:8];
  assign g_o      = rgb_q[7:4];
  assign b_o      = rgb_q[3:0];

  // ----------------------------------------------- the frame's check
  wire [31:0] crc;
  polardot_crc32 u_crc (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .clear_i(de1_q && sof1_q),
      .en_i   (de1_q),
      .data_i ({4'd0, pix[11:8], pix[7:4], pix[3:0]}),  // {0, r} after {g, b}
      .crc_o  (crc)
  );
  reg        done_q;
  reg [15:0] frame_q, frame_n_q;  // the frame on the pins; the last one done
  reg [11:0] beta_b_q, beta_n_q;  // their beta_l
  reg [31:0] crc_n_q;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      done_q    <= 1'b0;
      frame_q   <= 16'd0;
      frame_n_q <= 16'd0;
      beta_b_q  <= BetaL0;
      beta_n_q  <= 12'd0;
      crc_n_q   <= 32'd0;
    end else begin
      done_q <= last_q;
      if (last_q) begin
        frame_n_q <= frame_q;
        beta_n_q  <= beta_b_q;
        crc_n_q   <= crc;
        frame_q   <= frame_q + 16'd1;  // 16 bits, mod 2^16
        beta_b_q  <= beta_b_q + Step;  // 12 bits, mod 2^12
      end
    end
  end
  reg alpha_n_q;  // a frame has been done: alpha_l_o shows ALPHA_L
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      alpha_n_q <= 1'b0;
    end else if (last_q) begin
      alpha_n_q <= 1'b1;
    end
  end
  assign frame_done_o = done_q;
  assign frame_n_o    = frame_n_q;
  assign crc_o        = crc_n_q;
  assign alpha_l_o    = alpha_n_q ? AlphaL : 12'd0;
  assign beta_l_o     = beta_n_q;
  assign underflow_o  = underflow_q;

  // Unused on purpose: the beam's position (the FIFO is in raster order),
  // its line strobe, the register port's responses (every write here is
  // OKAY: LIGHT and HALF with all four strobes) and read channel.
  wire unused_ok = &{1'b0, unused_x, unused_y, unused_sol, unused_bresp, unused_arready,
                     unused_rvalid, unused_rdata, unused_rresp};

endmodule
`default_nettype wire
