// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_shader: the paper's application in hardware, a Blinn shader at
// one pixel a clock.  Each pixel's normal comes as polar angles and is
// bump-mapped by adding a tiled table's angles to them (Kim's angular
// perturbation); N.L and N.H come from the dot-product unit UNIT picks; the
// diffuse term is clamped at 0, the specular one read from a table indexed
// by N.H, and each channel saturated to 8 bits.  docs/formats.md ("The
// shader") is the arithmetic bit for bit; docs/shader.md draws this.
//
//   s_axis --> u_in_skid --> P0 --> P1 u_bump --> P2 perturb --> u_dot (UNIT)
//     --> P(3+DL) clamp, u_spec --> lum, spec --> colour --> round, saturate
//     --> u_out_skid --> m_axis
//
// Pixels: AXI4-Stream, UG934's video convention (tuser[0] start of frame,
// tlast end of line, both carried with the pixel).  Registers: AXI4-Lite
// (polardot_shader_regs); a write waits in the pending set until the next
// start of frame, where the shader drains the pixels before it, copies the
// pending set into the active one (the latch) and lets the unit reload what
// depends on L and H.  Without a pending write a start of frame costs
// nothing.
//
// Flow control: one enable, adv, moves every stage at once; it is low only
// while the last stage holds a pixel the output skid cannot take.  Bubbles
// travel with the pixels.  A skid buffer at each end makes s_axis_tready
// and m_axis_tvalid registers (and the reset): valid never waits for
// ready, and a pixel holds while valid is high and ready low.  While rst_ni
// is low both are low.
//
// Latency: a pixel taken in clock t leaves in clock t + LATENCY at the
// earliest, LATENCY = 7 + DL (DL: the unit's, 7 for UNIT 0).
//
// Parameters
//   ANGLE_W    angle code bits [4, 16]
//   COS_W      PROM1 word bits [8, 16]
//   UNIT       the dot-product unit: 0 eq. (7), 1 Ikedo's patent form,
//              2 Cartesian (1)  [0, 2]
//   PIXEL_LH   1: L and H come with each pixel (not with UNIT 1)  [0, 1]
//   BUMP_LOG2  the bump tile is 2^BUMP_LOG2 texels square  [1, 8]
//   PERT_W     bits of a perturbation angle  [2, ANGLE_W]
//   SPEC_A     specular entries a bank, 2^SPEC_A  [4, min(10, COS_W)]
//   PROM_FILE  PROM1's table (absolute path)
//   BUMP_FILE  the bump table: 2^(2 BUMP_LOG2) words {d_beta, d_alpha}
//   SPEC_FILE  the specular table at configuration: 2 x 2^SPEC_A bytes
//
// Ports
//   clk_i, rst_ni                 clock, asynchronous reset (active low)
//   s_axis_t{valid,ready,data,user,last}   pixels in: tdata IN_W bits
//                                 (56, or 120 with PIXEL_LH), tuser 1 bit
//   m_axis_t{valid,ready,data,user,last}   pixels out: tdata 24 bits
//                                 {red, blue, green}
//   s_axil_*                      the register port (polardot_shader_regs)
module polardot_shader #(
    parameter integer ANGLE_W   = 12,
    parameter integer COS_W     = 12,
    parameter integer UNIT      = 0,
    parameter integer PIXEL_LH  = 0,
    parameter integer BUMP_LOG2 = 5,
    parameter integer PERT_W    = 8,
    parameter integer SPEC_A    = 10,
    parameter         PROM_FILE = "",
    parameter         BUMP_FILE = "",
    parameter         SPEC_FILE = "",
    // Derived: the pixel word's width.
    parameter integer IN_W      = (PIXEL_LH != 0) ? 120 : 56
) (
    input  wire            clk_i,
    input  wire            rst_ni,
    input  wire            s_axis_tvalid,
    output wire            s_axis_tready,
    input  wire [IN_W-1:0] s_axis_tdata,
    input  wire            s_axis_tuser,
    input  wire            s_axis_tlast,
    output wire            m_axis_tvalid,
    input  wire            m_axis_tready,
    output wire [    23:0] m_axis_tdata,
    output wire            m_axis_tuser,
    output wire            m_axis_tlast,
    input  wire            s_axil_awvalid,
    output wire            s_axil_awready,
    input  wire [    13:0] s_axil_awaddr,
    input  wire            s_axil_wvalid,
    output wire            s_axil_wready,
    input  wire [    31:0] s_axil_wdata,
    input  wire [     3:0] s_axil_wstrb,
    output wire            s_axil_bvalid,
    input  wire            s_axil_bready,
    output wire [     1:0] s_axil_bresp,
    input  wire            s_axil_arvalid,
    output wire            s_axil_arready,
    input  wire [    13:0] s_axil_araddr,
    output wire            s_axil_rvalid,
    input  wire            s_axil_rready,
    output wire [    31:0] s_axil_rdata,
    output wire [     1:0] s_axil_rresp
);

  // ------------------------------------------------ parameter ranges
  polardot_check_range #(.MODULE("polardot_shader"), .NAME("ANGLE_W"), .VALUE(ANGLE_W),
                         .MIN(4), .MAX(16)) u_check_angle ();
  polardot_check_range #(.MODULE("polardot_shader"), .NAME("COS_W"), .VALUE(COS_W),
                         .MIN(8), .MAX(16)) u_check_cos ();
  polardot_check_range #(.MODULE("polardot_shader"), .NAME("UNIT"), .VALUE(UNIT),
                         .MIN(0), .MAX(2)) u_check_unit ();
  // UNIT 1 keeps one light's product in its RAMs: a light per pixel would
  // need (3)'s second multiplier back.
  polardot_check_range #(.MODULE("polardot_shader"),
                         .NAME("PIXEL_LH (UNIT 1 holds one light in its RAMs)"),
                         .VALUE(PIXEL_LH), .MIN(0), .MAX((UNIT == 1) ? 0 : 1)) u_check_lh ();
  polardot_check_range #(.MODULE("polardot_shader"), .NAME("BUMP_LOG2"), .VALUE(BUMP_LOG2),
                         .MIN(1), .MAX(8)) u_check_bump ();
  polardot_check_range #(.MODULE("polardot_shader"), .NAME("PERT_W"), .VALUE(PERT_W),
                         .MIN(2), .MAX(ANGLE_W)) u_check_pert ();
  polardot_check_range #(.MODULE("polardot_shader"), .NAME("SPEC_A"), .VALUE(SPEC_A),
                         .MIN(4), .MAX((COS_W < 10) ? COS_W : 10)) u_check_spec ();
  polardot_check_range #(.MODULE("polardot_shader"), .NAME("IN_W"), .VALUE(IN_W),
                         .MIN((PIXEL_LH != 0) ? 120 : 56), .MAX((PIXEL_LH != 0) ? 120 : 56))
      u_check_in_w ();
  polardot_check_file #(.MODULE("polardot_shader"), .NAME("BUMP_FILE"), .FILE(BUMP_FILE),
                        .HINT("the bump table (polardot-shade --write-bump)")) u_check_bump_file ();
  polardot_check_file #(.MODULE("polardot_shader"), .NAME("SPEC_FILE"), .FILE(SPEC_FILE),
                        .HINT("the specular table (polardot-shade --write-spec)")) u_check_spec_file ();

  localparam integer A = ANGLE_W;
  localparam integer C = COS_W;
  // BUMP_LOG2 clamped at 1 so that a rejected 0 still elaborates far enough
  // for u_check_bump's message (as polardot_cos clamps its address width).
  localparam integer B = (BUMP_LOG2 < 1) ? 1 : BUMP_LOG2;
  localparam integer P = PERT_W;
  localparam integer S = SPEC_A;
  // The unit's latency: every unit takes DL = 7 enabled clocks from its
  // inputs to nl_o, nh_o (each unit's header shows its stages).
  localparam integer DL = 7;
  // Stages: P0 input, P1 bump read, P2 perturbed, P3..P(2+DL) the unit,
  // then clamp (CL), light (CL + 1), colour (CO), out (OU).
  localparam integer CL = 3 + DL;
  localparam integer CO = CL + 2;
  localparam integer OU = CL + 3;
  localparam integer NST = OU + 1;  // stages with a valid bit
  localparam integer LH_W = (PIXEL_LH != 0) ? 4 * A : 1;

  // ------------------------------------------------------ registers
  wire          pending, bank, busy;
  wire [ 2*A-1:0] light, half;
  wire [  23:0] colour, weights, background;
  wire          spec_we;
  wire [   S:0] spec_waddr;
  wire [   7:0] spec_wdata;
  wire          latch;
  wire          sof_taken;
  wire            in_valid;  // the input skid offers a pixel
  wire [IN_W+1:0] in_word;  // {tlast, tuser, tdata}
  wire            in_sof = in_word[IN_W];  // it starts a frame
  polardot_shader_regs #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .UNIT     (UNIT),
      .PIXEL_LH (PIXEL_LH),
      .SPEC_A   (SPEC_A),
      .BUMP_LOG2(BUMP_LOG2)
  ) u_regs (
      .clk_i         (clk_i),
      .rst_ni        (rst_ni),
      .s_axil_awvalid(s_axil_awvalid),
      .s_axil_awready(s_axil_awready),
      .s_axil_awaddr (s_axil_awaddr),
      .s_axil_wvalid (s_axil_wvalid),
      .s_axil_wready (s_axil_wready),
      .s_axil_wdata  (s_axil_wdata),
      .s_axil_wstrb  (s_axil_wstrb),
      .s_axil_bvalid (s_axil_bvalid),
      .s_axil_bready (s_axil_bready),
      .s_axil_bresp  (s_axil_bresp),
      .s_axil_arvalid(s_axil_arvalid),
      .s_axil_arready(s_axil_arready),
      .s_axil_araddr (s_axil_araddr),
      .s_axil_rvalid (s_axil_rvalid),
      .s_axil_rready (s_axil_rready),
      .s_axil_rdata  (s_axil_rdata),
      .s_axil_rresp  (s_axil_rresp),
      .hold_i        (in_valid && in_sof),
      .latch_i       (latch),
      .sof_taken_i   (sof_taken),
      .busy_i        (busy),
      .pending_o     (pending),
      .light_o       (light),
      .half_o        (half),
      .colour_o      (colour),
      .weights_o     (weights),
      .background_o  (background),
      .bank_o        (bank),
      .spec_we_o     (spec_we),
      .spec_waddr_o  (spec_waddr),
      .spec_wdata_o  (spec_wdata)
  );

  // ------------------------------------------------------ the input
  wire            in_ready;
  polardot_skid #(
      .WIDTH(IN_W + 2)
  ) u_in_skid (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .valid_i(s_axis_tvalid),
      .ready_o(s_axis_tready),
      .data_i ({s_axis_tlast, s_axis_tuser, s_axis_tdata}),
      .valid_o(in_valid),
      .ready_i(in_ready),
      .data_o (in_word)
  );

  reg  [NST-1:0] valid_q;  // valid_q[k]: stage Pk holds a pixel
  reg  [NST-1:0] sof_q, eol_q, fg_q;  // each stage's sideband
  wire           out_ready;  // the output skid takes a word
  wire           adv = !(valid_q[OU] && !out_ready);  // every stage moves
  wire           pipe_empty = ~|valid_q;

  // The latch: a start of frame with pending writes waits for the pipeline
  // to drain, latches, waits for the unit's reload, then enters.
  reg            latched_q;  // this start of frame has latched
  wire           wait_latch = in_valid && in_sof && pending && !latched_q;
  assign latch     = wait_latch && pipe_empty && !busy;
  assign in_ready  = adv && !wait_latch && !busy;
  wire           take = in_valid && in_ready;
  assign sof_taken = take && in_sof;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      latched_q <= 1'b0;
    end else if (latch) begin
      latched_q <= 1'b1;
    end else if (sof_taken) begin
      latched_q <= 1'b0;
    end
  end

  // ------------------------------------------- the valid and sideband chain
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= {NST{1'b0}};
    end else if (adv) begin
      valid_q <= {valid_q[NST-2:0], take};
    end
  end
  always @(posedge clk_i) begin
    if (adv) begin
      sof_q <= {sof_q[NST-2:0], in_sof};
      eol_q <= {eol_q[NST-2:0], in_word[IN_W+1]};
      fg_q  <= {fg_q[NST-2:0], in_word[48]};
    end
  end

  // ------------------------------------------------ P0: the pixel taken
  reg [A-1:0] alpha0_q, beta0_q, alpha1_q, beta1_q;
  reg [B-1:0] u0_q, v0_q;
  reg [LH_W-1:0] lh0_q, lh1_q, lh2_q;  // {beta_h, alpha_h, beta_l, alpha_l} (PIXEL_LH)
  wire [LH_W-1:0] in_lh;
  generate
    if (PIXEL_LH != 0) begin : g_lh_in
      assign in_lh = {in_word[104+:A], in_word[88+:A], in_word[72+:A], in_word[56+:A]};
    end else begin : g_no_lh_in
      assign in_lh = 1'b0;
    end
  endgenerate
  always @(posedge clk_i) begin
    if (adv) begin
      alpha0_q <= in_word[0+:A];
      beta0_q  <= in_word[16+:A];
      u0_q     <= in_word[32+:B];
      v0_q     <= in_word[40+:B];
      lh0_q    <= in_lh;
      alpha1_q <= alpha0_q;
      beta1_q  <= beta0_q;
      lh1_q    <= lh0_q;
      lh2_q    <= lh1_q;
    end
  end

  // ------------------------------------------ P1: the bump table read
  wire [2*P-1:0] bump;  // {d_beta, d_alpha}, P bits each, two's complement angle codes
  polardot_ram #(
      .WIDTH   (2 * P),
      .ADDR_W  (2 * B),
      .MEM_FILE(BUMP_FILE),
      .PLUSARG ("polardot_bump")
  ) u_bump (
      .clk_i  (clk_i),
      .we_i   (1'b0),
      .waddr_i({2 * B{1'b0}}),
      .wdata_i({2 * P{1'b0}}),
      .re_i   (adv),
      .raddr_i({v0_q, u0_q}),
      .rdata_o(bump)
  );

  // ------------------------------------------ P2: the perturbed normal
  wire [A-1:0] d_alpha, d_beta;  // A bits, sign-extended, mod 2^A
  generate
    if (A > P) begin : g_extend
      assign d_alpha = {{(A - P) {bump[P-1]}}, bump[P-1:0]};
      assign d_beta  = {{(A - P) {bump[2*P-1]}}, bump[P+:P]};
    end else begin : g_same  // PERT_W = ANGLE_W (a larger PERT_W stops at u_check_pert)
      assign d_alpha = bump[A-1:0];
      assign d_beta  = bump[P+:A];
    end
  endgenerate
  reg  [A-1:0] alpha_p_q, beta_p_q;
  always @(posedge clk_i) begin
    if (adv) begin
      alpha_p_q <= alpha1_q + d_alpha;  // A bits, mod 2^A
      beta_p_q  <= beta1_q + d_beta;  // A bits, mod 2^A
    end
  end

  // --------------------------------------- P3..P(2+DL): the dot products
  wire [A-1:0] al, bl, ah, bh;  // L and H for the unit
  generate
    if (PIXEL_LH != 0) begin : g_lh_pixel
      assign {bh, ah, bl, al} = lh2_q;
    end else begin : g_lh_frame
      assign {bl, al} = light;
      assign {bh, ah} = half;
    end
  endgenerate

  wire signed [C+1:0] nl, nh;  // C+2 bits signed, x 2^-C
  generate
    if (UNIT == 0) begin : g_unit7
      polardot_shader_dot7 #(
          .ANGLE_W  (ANGLE_W),
          .COS_W    (COS_W),
          .PROM_FILE(PROM_FILE)
      ) u_dot (
          .clk_i    (clk_i),
          .rst_ni   (rst_ni),
          .en_i     (adv),
          .load_i   (latch),
          .busy_o   (busy),
          .alpha_i  (alpha_p_q),
          .beta_i   (beta_p_q),
          .alpha_l_i(al),
          .beta_l_i (bl),
          .alpha_h_i(ah),
          .beta_h_i (bh),
          .nl_o     (nl),
          .nh_o     (nh)
      );
    end else if (UNIT == 1) begin : g_unit_ikedo
      polardot_shader_dot_ikedo #(
          .ANGLE_W  (ANGLE_W),
          .COS_W    (COS_W),
          .PROM_FILE(PROM_FILE)
      ) u_dot (
          .clk_i    (clk_i),
          .rst_ni   (rst_ni),
          .en_i     (adv),
          .load_i   (latch),
          .busy_o   (busy),
          .alpha_i  (alpha_p_q),
          .beta_i   (beta_p_q),
          .alpha_l_i(al),
          .beta_l_i (bl),
          .alpha_h_i(ah),
          .beta_h_i (bh),
          .nl_o     (nl),
          .nh_o     (nh)
      );
    end else begin : g_unit_cart
      polardot_shader_dot_cart #(
          .ANGLE_W  (ANGLE_W),
          .COS_W    (COS_W),
          .PIXEL_LH (PIXEL_LH),
          .PROM_FILE(PROM_FILE)
      ) u_dot (
          .clk_i    (clk_i),
          .rst_ni   (rst_ni),
          .en_i     (adv),
          .load_i   (latch),
          .busy_o   (busy),
          .alpha_i  (alpha_p_q),
          .beta_i   (beta_p_q),
          .alpha_l_i(al),
          .beta_l_i (bl),
          .alpha_h_i(ah),
          .beta_h_i (bh),
          .nl_o     (nl),
          .nh_o     (nh)
      );
    end
  endgenerate

  // --------------------------- CL: clamps, the specular table read
  localparam signed [C+1:0] ONE = {2'b01, {C{1'b0}}};  // 2^C: 1.0 x 2^-C
  wire [C:0] d = nl[C+1] ? {(C + 1) {1'b0}} : (nl > ONE) ? ONE[C:0] : nl[C:0];  // C+1 bits, x 2^-C
  wire [C:0] h = nh[C+1] ? {(C + 1) {1'b0}} : (nh > ONE) ? ONE[C:0] : nh[C:0];  // C+1 bits, x 2^-C
  wire [S:0] h_top = h[C:C-S];  // h >> (C - S): S+1 bits, in [0, 2^S]
  wire [S-1:0] spec_index = h_top[S] ? {S{1'b1}} : h_top[S-1:0];  // min(h >> (C-S), 2^S - 1)
  wire [7:0] spec;  // SPEC[bank][spec_index], 8 bits, x 2^-8 (level / 256 of ks)
  polardot_ram #(
      .WIDTH   (8),
      .ADDR_W  (S + 1),
      .MEM_FILE(SPEC_FILE),
      .PLUSARG ("polardot_spec")
  ) u_spec (
      .clk_i  (clk_i),
      .we_i   (spec_we),
      .waddr_i(spec_waddr),
      .wdata_i(spec_wdata),
      .re_i   (adv),
      .raddr_i({bank, spec_index}),
      .rdata_o(spec)
  );
  reg [C:0] d_q;
  reg       lit_q;  // N.L > 0: a highlight is allowed
  always @(posedge clk_i) begin
    if (adv) begin
      d_q   <= d;
      lit_q <= !nl[C+1] && (nl != {(C + 2) {1'b0}});
    end
  end

  // ----------------------------------------------- LU: light, specular
  wire [7:0] ka = weights[7:0];  // x 2^-7
  wire [7:0] kd = weights[15:8];  // x 2^-7
  wire [7:0] ks = weights[23:16];  // x 2^-7
  wire [7:0] s_eff = lit_q ? spec : 8'd0;  // 8 bits
  reg  [C+8:0] lum_q;  // C+9 bits, x 2^-(C+7)
  reg  [15:0] sp_q, sp2_q;  // ks * s: 16 bits, x 2^-7 levels
  always @(posedge clk_i) begin
    if (adv) begin
      lum_q <= {ka, {C{1'b0}}} + kd * d_q;  // C+9 bits, x 2^-(C+7)
      sp_q  <= ks * s_eff;  // 16 bits, x 2^-7 levels
      sp2_q <= sp_q;
    end
  end

  // ---------------------------------------------------- CO: colour
  reg [C+16:0] col_r_q, col_g_q, col_b_q;  // base * lum: C+17 bits, x 2^-(C+7) levels
  always @(posedge clk_i) begin
    if (adv) begin
      col_r_q <= colour[7:0] * lum_q;
      col_g_q <= colour[15:8] * lum_q;
      col_b_q <= colour[23:16] * lum_q;
    end
  end

  // ---------------------------------------- OU: round, saturate, select
  localparam [C+17:0] HALF_LEVEL = {{11{1'b0}}, 1'b1, {(C + 6) {1'b0}}};  // 2^(C+6): 1/2 level
  wire [C+17:0] sp_aligned = {2'b00, sp2_q, {C{1'b0}}} + HALF_LEVEL;  // C+18 bits: (ks s) 2^C + 1/2
  wire [C+17:0] t_r = {1'b0, col_r_q} + sp_aligned;  // C+18 bits, x 2^-(C+7)
  wire [C+17:0] t_g = {1'b0, col_g_q} + sp_aligned;
  wire [C+17:0] t_b = {1'b0, col_b_q} + sp_aligned;
  // (t + 2^(C+6)) >> (C+7) is 11 bits; saturate at 255.
  wire [10:0] lvl_r = t_r[C+17:C+7], lvl_g = t_g[C+17:C+7], lvl_b = t_b[C+17:C+7];
  wire [7:0] out_r = (lvl_r > 11'd255) ? 8'd255 : lvl_r[7:0];
  wire [7:0] out_g = (lvl_g > 11'd255) ? 8'd255 : lvl_g[7:0];
  wire [7:0] out_b = (lvl_b > 11'd255) ? 8'd255 : lvl_b[7:0];
  reg  [23:0] rgb_q;  // {red, blue, green}: UG934's order
  always @(posedge clk_i) begin
    if (adv) begin
      rgb_q <= fg_q[CO] ? {out_r, out_b, out_g}
                        : {background[7:0], background[23:16], background[15:8]};
    end
  end

  // --------------------------------------------------------- the output
  wire [25:0] out_word;  // {tlast, tuser, tdata}
  polardot_skid #(
      .WIDTH(26)
  ) u_out_skid (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .valid_i(valid_q[OU]),
      .ready_o(out_ready),
      .data_i ({eol_q[OU], sof_q[OU], rgb_q}),
      .valid_o(m_axis_tvalid),
      .ready_i(m_axis_tready),
      .data_o (out_word)
  );
  assign m_axis_tdata = out_word[23:0];
  assign m_axis_tuser = out_word[24];
  assign m_axis_tlast = out_word[25];

  // Unused on purpose: the ignored bits of the pixel word, the unit's
  // latch-free outputs' upper bits, the low bits of the clamp.
  wire unused_ok = &{1'b0, in_word, h, fg_q[OU], lh2_q, t_r, t_g, t_b, light, half};

endmodule
`default_nettype wire
