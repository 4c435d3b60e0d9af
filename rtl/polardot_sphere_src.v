// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_sphere_src: the video board's scene (docs/formats.md, "The
// scene: a sphere's normals, computed per pixel"): for every pixel of the
// H_ACTIVE x V_ACTIVE area, in raster order, the shader's pixel word
// {fg, v, u, beta, alpha} of a sphere of radius R centred at (CX, CY),
// as an AXI4-Stream source (tuser: start of frame, tlast: end of line).
//
//   head: x_q, y_q, t_q = T of (x_q, y_q), the line's {k_j, alpha_j} -- issue -->
//   S1  |T|, its sign, fg       --> u_asin: ASIN[|T| >> (F - Q)]
//   S2  beta_i, sideband        -->
//   S3  {fg, v, u, beta, alpha}: m_axis_tdata (m_axis_tvalid is S3's valid)
//
// Per line the head reads the line table LINE[j], j = |CY - y| (u_line),
// and starts T at -CX * k_j (a constant multiply: shifts and adds, no
// multiplier); along the line T grows by k_j a pixel, so T = dx * k_j with
// dx = x - CX.  This costs the head four clocks at each line's start, each
// with one register's worth of logic: the table's address follows y, its
// word is there two clocks later, CX * k_j a clock after that, its
// negation the next.
// Then, per pixel, fg = (j < R) and (|T| < 2^F); i = |T| >> (F - Q) reads
// the arcsine table; beta = +-beta_i by the sign of T, alpha = +-alpha_j by
// the sign of dy = CY - y (negated mod 2^A), u and v their top 8 bits.  A
// background pixel (fg = 0) is the word 0.  A = 12, Q = 9, F = 16, as the
// tables are written (polardot-video-tables).
//
// The head issues a pixel (it enters S1; issue_o) only in a clock where
// allow_i is high, and a frame's first pixel, (0, 0), only where frame_i is
// high too: so the caller bounds how far the source runs ahead (it counts
// issue_o against what it has consumed) and holds a frame back until its
// light is written.  The three stages move on one enable, adv, low only
// while S3 holds a pixel m_axis does not take; tvalid is a register, and
// tdata, tuser, tlast, eof_o hold while tvalid is high and tready low.
// While rst_ni is low, m_axis_tvalid is low and nothing is issued; the
// first pixel after reset is frame 0's (0, 0).
//
// Parameters
//   H_ACTIVE   pixels a line, [1, 4095]
//   V_ACTIVE   lines a frame, [1, 4095]
//   CX, CY     the sphere's centre on the screen (x right, y down), [0, 4095]
//   R          its radius in pixels, [1, 256] (the line table has 256 lines;
//              LINE_FILE must be written for this R)
//   LINE_FILE  the line table: 256 words of 32 bits {k_j, alpha_j}
//              (absolute path; rtl/prom/polardot_video_line_r200.hex)
//   ASIN_FILE  the arcsine table: 512 words of 16 bits, beta_i
//              (rtl/prom/polardot_video_asin_q9.hex)
//
// Ports
//   clk_i, rst_ni        1    clock, asynchronous reset (active low)
//   allow_i              1    the head may issue a pixel this clock
//   frame_i              1    ... and a frame's first pixel
//   issue_o              1    a pixel was issued this clock (raster order)
//   issue_sof_o          1    ... and it is a frame's first, (0, 0)
//   m_axis_tvalid        1    S3 holds a pixel
//   m_axis_tready        1    the shader takes it
//   m_axis_tdata        56    {7'b0, fg, v, u, beta (16 bits), alpha (16 bits)}
//   m_axis_tuser         1    (0, 0): a frame's first pixel
//   m_axis_tlast         1    x = H_ACTIVE - 1: a line's last
//   eof_o                1    (H_ACTIVE - 1, V_ACTIVE - 1): the frame's last (with tvalid)
module polardot_sphere_src #(
    parameter integer H_ACTIVE  = 640,
    parameter integer V_ACTIVE  = 480,
    parameter integer CX        = 320,
    parameter integer CY        = 240,
    parameter integer R         = 200,
    parameter         LINE_FILE = "",
    parameter         ASIN_FILE = ""
) (
    input  wire        clk_i,
    input  wire        rst_ni,
    input  wire        allow_i,
    input  wire        frame_i,
    output wire        issue_o,
    output wire        issue_sof_o,
    output wire        m_axis_tvalid,
    input  wire        m_axis_tready,
    output wire [55:0] m_axis_tdata,
    output wire        m_axis_tuser,
    output wire        m_axis_tlast,
    output wire        eof_o
);

  polardot_check_range #(.MODULE("polardot_sphere_src"), .NAME("H_ACTIVE"), .VALUE(H_ACTIVE),
                         .MIN(1), .MAX(4095)) u_check_h_active ();
  polardot_check_range #(.MODULE("polardot_sphere_src"), .NAME("V_ACTIVE"), .VALUE(V_ACTIVE),
                         .MIN(1), .MAX(4095)) u_check_v_active ();
  polardot_check_range #(.MODULE("polardot_sphere_src"), .NAME("CX"), .VALUE(CX),
                         .MIN(0), .MAX(4095)) u_check_cx ();
  polardot_check_range #(.MODULE("polardot_sphere_src"), .NAME("CY"), .VALUE(CY),
                         .MIN(0), .MAX(4095)) u_check_cy ();
  polardot_check_range #(.MODULE("polardot_sphere_src"), .NAME("R"), .VALUE(R),
                         .MIN(1), .MAX(256)) u_check_r ();
  polardot_check_file #(.MODULE("polardot_sphere_src"), .NAME("LINE_FILE"), .FILE(LINE_FILE),
                        .HINT("the line table (polardot-video-tables)")) u_check_line_file ();
  polardot_check_file #(.MODULE("polardot_sphere_src"), .NAME("ASIN_FILE"), .FILE(ASIN_FILE),
                        .HINT("the arcsine table (polardot-video-tables)")) u_check_asin_file ();

  // The contract's widths: angle codes of A = 12 bits, F = 16 fraction bits
  // of T, Q = 9 address bits of the arcsine table.
  localparam integer A = 12;
  localparam integer F = 16;
  localparam integer Q = 9;
  // T = dx * k_j: |dx| < 2^12, k_j < 2^16, so |T| < 2^28: 29 bits signed.
  localparam integer TW = 29;
  localparam [11:0] XLast = H_ACTIVE[11:0] - 12'd1;
  localparam [11:0] YLast = V_ACTIVE[11:0] - 12'd1;
  localparam [11:0] CentreX = CX[11:0];
  localparam [11:0] CentreY = CY[11:0];
  localparam [8:0] Radius = R[8:0];

  // ------------------------------------------------------------ the head
  reg  [11:0] x_q, y_q;  // the next pixel to issue
  reg  [2:0] phase_q;  // 0, 1: the line's table word is on its way; 2: CX k_j; 3: -CX k_j; 4: pixels
  reg  [TW-1:0] p_q;  // CX * k_j: TW bits, < 2^28
  reg  [TW-1:0] t_q;  // T of (x_q, y_q): TW bits signed, x 2^-F
  reg  [15:0] k_q;  // the line's k_j: 16 bits unsigned, x 2^-F per pixel
  reg  [A-1:0] alpha_j_q;  // the line's alpha_j
  reg         below_q;  // dy = CY - y < 0: the lower half
  reg         on_q;  // j < R: the line crosses the sphere

  // j = |CY - y| for the line of y_q, and the table's address.
  wire        below = ({1'b0, y_q} > {1'b0, CentreY});  // 13 bits: CY may be 4095
  wire [11:0] j = below ? y_q - CentreY : CentreY - y_q;  // 12 bits, |dy|
  wire        j_on = (j < {3'd0, Radius});  // j < R (<= 256)
  wire [31:0] line_word;  // LINE[j]: {k_j, alpha_j}, read two clocks after y_q changed
  polardot_ram #(
      .WIDTH   (32),
      .ADDR_W  (8),
      .MEM_FILE(LINE_FILE),
      .PLUSARG ("polardot_video_line")
  ) u_line (
      .clk_i  (clk_i),
      .we_i   (1'b0),
      .waddr_i(8'd0),
      .wdata_i(32'd0),
      .re_i   (1'b1),
      .raddr_i(j[7:0]),
      .rdata_o(line_word)
  );

  // CX * k as shifts and adds over the bits of CX (a constant: no multiplier).
  function automatic [TW-1:0] times_cx(input [15:0] k);
    integer b;
    begin
      times_cx = {TW{1'b0}};
      for (b = 0; b < 12; b = b + 1) begin
        if (CentreX[b]) times_cx = times_cx + ({{(TW - 16) {1'b0}}, k} << b);  // TW bits, < 2^28
      end
    end
  endfunction

  wire        adv;  // the stages move
  wire        at_sof = (x_q == 12'd0) && (y_q == 12'd0);
  wire        at_eol = (x_q == XLast);
  wire        issue = (phase_q == 3'd4) && adv && allow_i && (!at_sof || frame_i);

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      x_q       <= 12'd0;
      y_q       <= 12'd0;
      phase_q   <= 3'd0;
      p_q       <= {TW{1'b0}};
      t_q       <= {TW{1'b0}};
      k_q       <= 16'd0;
      alpha_j_q <= {A{1'b0}};
      below_q   <= 1'b0;
      on_q      <= 1'b0;
    end else if (phase_q == 3'd0) begin
      phase_q <= 3'd1;  // u_line reads LINE[j] of the new y_q on this edge
    end else if (phase_q == 3'd1) begin
      phase_q   <= 3'd2;
      k_q       <= line_word[31:16];
      alpha_j_q <= line_word[A-1:0];
      below_q   <= below;
      on_q      <= j_on;
    end else if (phase_q == 3'd2) begin
      phase_q <= 3'd3;
      p_q     <= times_cx(k_q);  // CX * k_j: TW bits, < 2^28
    end else if (phase_q == 3'd3) begin
      phase_q <= 3'd4;
      t_q     <= {TW{1'b0}} - p_q;  // -CX * k_j: TW bits signed, x 2^-F
    end else if (issue) begin
      if (at_eol) begin
        x_q     <= 12'd0;
        y_q     <= (y_q == YLast) ? 12'd0 : y_q + 12'd1;  // 12 bits, 0..V_ACTIVE-1
        phase_q <= 3'd0;
      end else begin
        x_q <= x_q + 12'd1;  // 12 bits, < H_ACTIVE
        t_q <= t_q + {{(TW - 16) {1'b0}}, k_q};  // T + k_j: TW bits signed
      end
    end
  end

  assign issue_o     = issue;
  assign issue_sof_o = issue && at_sof;

  // ---------------------------------------------- S1: |T|, fg, the address
  wire          t_neg = t_q[TW-1];
  wire [TW-1:0] t_mag = t_neg ? {TW{1'b0}} - t_q : t_q;  // |T|: TW bits, < 2^28
  reg v1_q, sof1_q, eol1_q, eof1_q, fg1_q, tneg1_q, below1_q;
  reg [Q-1:0] i1_q;  // |T| >> (F - Q): the arcsine table's address
  reg [A-1:0] alpha1_q;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      v1_q <= 1'b0;
    end else if (adv) begin
      v1_q <= issue;
    end
  end
  always @(posedge clk_i) begin
    if (adv) begin
      sof1_q   <= at_sof;
      eol1_q   <= at_eol;
      eof1_q   <= at_eol && (y_q == YLast);
      fg1_q    <= on_q && (t_mag[TW-1:F] == {(TW - F) {1'b0}});  // j < R and |T| < 2^F
      tneg1_q  <= t_neg;
      i1_q     <= t_mag[F-1:F-Q];
      below1_q <= below_q;
      alpha1_q <= alpha_j_q;
    end
  end

  // ------------------------------------------------- S2: the arcsine read
  wire [15:0] asin_word;  // ASIN[i]: beta_i in the low A bits
  polardot_ram #(
      .WIDTH   (16),
      .ADDR_W  (Q),
      .MEM_FILE(ASIN_FILE),
      .PLUSARG ("polardot_video_asin")
  ) u_asin (
      .clk_i  (clk_i),
      .we_i   (1'b0),
      .waddr_i({Q{1'b0}}),
      .wdata_i(16'd0),
      .re_i   (adv),
      .raddr_i(i1_q),
      .rdata_o(asin_word)
  );
  reg v2_q, sof2_q, eol2_q, eof2_q, fg2_q, tneg2_q, below2_q;
  reg [A-1:0] alpha2_q;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      v2_q <= 1'b0;
    end else if (adv) begin
      v2_q <= v1_q;
    end
  end
  always @(posedge clk_i) begin
    if (adv) begin
      sof2_q   <= sof1_q;
      eol2_q   <= eol1_q;
      eof2_q   <= eof1_q;
      fg2_q    <= fg1_q;
      tneg2_q  <= tneg1_q;
      below2_q <= below1_q;
      alpha2_q <= alpha1_q;
    end
  end

  // ---------------------------------------------------- S3: the pixel word
  wire [A-1:0] beta_i = asin_word[A-1:0];
  wire [A-1:0] beta = tneg2_q ? {A{1'b0}} - beta_i : beta_i;  // (2^A - beta_i) mod 2^A for T < 0
  wire [A-1:0] alpha = below2_q ? {A{1'b0}} - alpha2_q : alpha2_q;  // (2^A - alpha_j) mod 2^A for dy < 0
  wire [55:0] word = fg2_q ? {7'd0, 1'b1, alpha[A-1:A-8], beta[A-1:A-8], 4'd0, beta, 4'd0, alpha}
                           : 56'd0;  // {fg, v, u, beta, alpha}; background: 0
  reg v3_q, sof3_q, eol3_q, eof3_q;
  reg [55:0] data3_q;
  assign adv = !v3_q || m_axis_tready;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      v3_q <= 1'b0;
    end else if (adv) begin
      v3_q <= v2_q;
    end
  end
  always @(posedge clk_i) begin
    if (adv) begin
      sof3_q  <= sof2_q;
      eol3_q  <= eol2_q;
      eof3_q  <= eof2_q;
      data3_q <= word;
    end
  end

  assign m_axis_tvalid = v3_q;
  assign m_axis_tdata  = data3_q;
  assign m_axis_tuser  = sof3_q;
  assign m_axis_tlast  = eol3_q;
  assign eof_o         = eof3_q;

  // Unused on purpose: the table words' bits above the codes (alpha_j and
  // beta_i are below 2^A), the table address's bits above j's low 8 (j >= 256
  // is outside every sphere the table holds: on_q is 0 there), the bits of
  // |T| below the arcsine table's address.
  wire unused_ok = &{1'b0, line_word[15:A], asin_word[15:A], j[11:8], t_mag[F-Q-1:0]};

endmodule
`default_nettype wire
