// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_shader_regs: the shader's register port, an AXI4-Lite slave
// (AMBA AXI4-Lite, ARM IHI 0022), with the pending and active register sets
// and the write port of the specular table (docs/formats.md, "The
// registers").
//
//   AW, W --> held until both are in --> pending set, or SPEC[bank][i] --> B
//   AR ----------------------------------> INFO, pending set, STATUS ----> R
//   latch_i: active set <= pending set (the shader's start of frame)
//
// A write is committed on the edge that raises bvalid.  While a start of
// frame waits inside the shader (hold_i, from the clock its pixel is
// transferred until it is taken in), no write commits: so every write
// whose response came before that transfer belongs to its frame, and every
// later one to the next.  The host may have one write
// and one read outstanding; AW and W may come in any order.
//
// Parameters
//   ANGLE_W, COS_W, UNIT, PIXEL_LH, SPEC_A, BUMP_LOG2: the shader's, for
//             INFO and the field widths (ranges: polardot_shader)
//
// Ports
//   clk_i, rst_ni        1          clock, asynchronous reset (active low)
//   s_axil_*                        AXI4-Lite slave: 14-bit byte addresses,
//                                   32-bit data, wstrb, OKAY/SLVERR/DECERR
//   hold_i               1          commit no write this clock (a start of frame
//                                   waits inside the shader)
//   latch_i              1          copy the pending set into the active set
//   sof_taken_i          1          a start-of-frame pixel was taken (STATUS)
//   busy_i               1          the unit reloads its tables (STATUS)
//   pending_o            1          a register was written since the last latch
//   light_o         2*ANGLE_W       active {beta_l, alpha_l}
//   half_o          2*ANGLE_W       active {beta_h, alpha_h}
//   colour_o            24          active {base_b, base_g, base_r}
//   weights_o           24          active {ks, kd, ka}, each x 2^-7
//   background_o        24          active {blue, green, red}
//   bank_o               1          active SPEC_BANK
//   spec_we_o            1          write SPEC[spec_waddr_o] this clock
//   spec_waddr_o     SPEC_A+1       {bank, index}
//   spec_wdata_o         8          the word
module polardot_shader_regs #(
    parameter integer ANGLE_W   = 12,
    parameter integer COS_W     = 12,
    parameter integer UNIT      = 0,
    parameter integer PIXEL_LH  = 0,
    parameter integer SPEC_A    = 10,
    parameter integer BUMP_LOG2 = 5
) (
    input  wire                   clk_i,
    input  wire                   rst_ni,
    input  wire                   s_axil_awvalid,
    output wire                   s_axil_awready,
    input  wire [           13:0] s_axil_awaddr,
    input  wire                   s_axil_wvalid,
    output wire                   s_axil_wready,
    input  wire [           31:0] s_axil_wdata,
    input  wire [            3:0] s_axil_wstrb,
    output wire                   s_axil_bvalid,
    input  wire                   s_axil_bready,
    output wire [            1:0] s_axil_bresp,
    input  wire                   s_axil_arvalid,
    output wire                   s_axil_arready,
    input  wire [           13:0] s_axil_araddr,
    output wire                   s_axil_rvalid,
    input  wire                   s_axil_rready,
    output wire [           31:0] s_axil_rdata,
    output wire [            1:0] s_axil_rresp,
    input  wire                   hold_i,
    input  wire                   latch_i,
    input  wire                   sof_taken_i,
    input  wire                   busy_i,
    output wire                   pending_o,
    output wire [  2*ANGLE_W-1:0] light_o,
    output wire [  2*ANGLE_W-1:0] half_o,
    output wire [           23:0] colour_o,
    output wire [           23:0] weights_o,
    output wire [           23:0] background_o,
    output wire                   bank_o,
    output wire                   spec_we_o,
    output wire [     SPEC_A:0]   spec_waddr_o,
    output wire [            7:0] spec_wdata_o
);

  polardot_check_range #(
      .MODULE("polardot_shader_regs"),
      .NAME  ("ANGLE_W"),
      .VALUE (ANGLE_W),
      .MIN   (4),
      .MAX   (16)
  ) u_check_angle ();
  polardot_check_range #(
      .MODULE("polardot_shader_regs"),
      .NAME  ("SPEC_A"),
      .VALUE (SPEC_A),
      .MIN   (4),
      .MAX   (10)
  ) u_check_spec ();

  localparam [1:0] OKAY = 2'b00, SLVERR = 2'b10, DECERR = 2'b11;
  localparam integer A = ANGLE_W;
  // Word indices (byte address >> 2).
  localparam [11:0] W_INFO = 12'h000, W_LIGHT = 12'h001, W_HALF = 12'h002, W_COLOUR = 12'h003,
                    W_WEIGHTS = 12'h004, W_BACKGROUND = 12'h005, W_BANK = 12'h006,
                    W_STATUS = 12'h007;
  localparam [31:0] INFO = {4'd0, BUMP_LOG2[3:0], SPEC_A[3:0], 1'b0, PIXEL_LH[0], UNIT[1:0],
                            COS_W[7:0], ANGLE_W[7:0]};
  // Reset values (docs/formats.md).
  localparam [23:0] COLOUR_RESET = 24'hC0C0C0;
  localparam [23:0] WEIGHTS_RESET = {8'd128, 8'd102, 8'd26};  // ks, kd, ka

  // ------------------------------------------------------ the two sets
  // A register's 32-bit image: the field bits, the rest 0.
  reg [2*A-1:0] light_p_q, half_p_q, light_a_q, half_a_q;  // {beta, alpha}
  reg [23:0] colour_p_q, weights_p_q, bg_p_q, colour_a_q, weights_a_q, bg_a_q;
  reg bank_p_q, bank_a_q, pending_q;
  reg [15:0] frames_q;

  function automatic [31:0] angle_image(input [2*A-1:0] pair);  // {beta, alpha} -> [16+A-1:16], [A-1:0]
    begin
      angle_image = 32'd0;
      angle_image[A-1:0] = pair[A-1:0];
      angle_image[16+:A] = pair[A+:A];
    end
  endfunction
  function automatic [31:0] merge(input [31:0] old, input [31:0] data, input [3:0] strb);
    begin
      merge = {strb[3] ? data[31:24] : old[31:24], strb[2] ? data[23:16] : old[23:16],
               strb[1] ? data[15:8] : old[15:8], strb[0] ? data[7:0] : old[7:0]};
    end
  endfunction

  // ------------------------------------------------------------ writes
  reg aw_full_q, w_full_q, bvalid_q;
  reg [13:0] awaddr_q;
  reg [31:0] wdata_q;
  reg [3:0] wstrb_q;
  reg [1:0] bresp_q;

  assign s_axil_awready = rst_ni && !aw_full_q && !bvalid_q;
  assign s_axil_wready  = rst_ni && !w_full_q && !bvalid_q;
  assign s_axil_bvalid  = bvalid_q;
  assign s_axil_bresp   = bresp_q;

  wire        do_write = aw_full_q && w_full_q && !bvalid_q && !hold_i;  // commits on this edge
  wire [11:0] wword = awaddr_q[13:2];
  wire        w_table = awaddr_q[13] && (awaddr_q[12:2] >> (SPEC_A + 1)) == 11'd0;
  wire        w_bank = awaddr_q[2+SPEC_A];  // SPEC[bank][i]: bank
  wire        w_is_reg = !awaddr_q[13] && wword >= W_LIGHT && wword <= W_BANK;
  wire        w_readonly = !awaddr_q[13] && (wword == W_INFO || wword == W_STATUS);
  wire        w_refused = w_table && (w_bank == bank_a_q);  // the bank the frame reads
  wire [ 1:0] w_resp = (w_is_reg || (w_table && !w_refused)) ? OKAY :
                       (w_readonly || w_refused) ? SLVERR : DECERR;
  wire        reg_write = do_write && w_is_reg;

  assign spec_we_o    = do_write && w_table && !w_refused && wstrb_q[0];
  assign spec_waddr_o = awaddr_q[2+:SPEC_A+1];
  assign spec_wdata_o = wdata_q[7:0];

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      aw_full_q <= 1'b0;
      w_full_q  <= 1'b0;
      bvalid_q  <= 1'b0;
      bresp_q   <= OKAY;
      awaddr_q  <= 14'd0;
      wdata_q   <= 32'd0;
      wstrb_q   <= 4'd0;
    end else begin
      if (s_axil_awvalid && s_axil_awready) begin
        aw_full_q <= 1'b1;
        awaddr_q  <= s_axil_awaddr;
      end
      if (s_axil_wvalid && s_axil_wready) begin
        w_full_q <= 1'b1;
        wdata_q  <= s_axil_wdata;
        wstrb_q  <= s_axil_wstrb;
      end
      if (do_write) begin
        aw_full_q <= 1'b0;
        w_full_q  <= 1'b0;
        bvalid_q  <= 1'b1;
        bresp_q   <= w_resp;
      end else if (bvalid_q && s_axil_bready) begin
        bvalid_q <= 1'b0;
      end
    end
  end

  // Each register's image with the write's bytes merged in.
  wire [31:0] light_m = merge(angle_image(light_p_q), wdata_q, wstrb_q);
  wire [31:0] half_m = merge(angle_image(half_p_q), wdata_q, wstrb_q);
  wire [31:0] colour_m = merge({8'd0, colour_p_q}, wdata_q, wstrb_q);
  wire [31:0] weights_m = merge({8'd0, weights_p_q}, wdata_q, wstrb_q);
  wire [31:0] bg_m = merge({8'd0, bg_p_q}, wdata_q, wstrb_q);

  // The pending set: written by the host; the active set: loaded at a latch.
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      light_p_q   <= {2 * A{1'b0}};
      half_p_q    <= {2 * A{1'b0}};
      colour_p_q  <= COLOUR_RESET;
      weights_p_q <= WEIGHTS_RESET;
      bg_p_q      <= 24'd0;
      bank_p_q    <= 1'b0;
      light_a_q   <= {2 * A{1'b0}};
      half_a_q    <= {2 * A{1'b0}};
      colour_a_q  <= COLOUR_RESET;
      weights_a_q <= WEIGHTS_RESET;
      bg_a_q      <= 24'd0;
      bank_a_q    <= 1'b0;
      pending_q   <= 1'b0;
      frames_q    <= 16'd0;
    end else begin
      if (latch_i) begin
        light_a_q   <= light_p_q;
        half_a_q    <= half_p_q;
        colour_a_q  <= colour_p_q;
        weights_a_q <= weights_p_q;
        bg_a_q      <= bg_p_q;
        bank_a_q    <= bank_p_q;
      end
      pending_q <= reg_write || (pending_q && !latch_i);
      if (sof_taken_i) frames_q <= frames_q + 16'd1;
      if (reg_write) begin
        case (wword)
          W_LIGHT: light_p_q <= {light_m[16+:A], light_m[A-1:0]};
          W_HALF: half_p_q <= {half_m[16+:A], half_m[A-1:0]};
          W_COLOUR: colour_p_q <= colour_m[23:0];
          W_WEIGHTS: weights_p_q <= weights_m[23:0];
          W_BACKGROUND: bg_p_q <= bg_m[23:0];
          default: bank_p_q <= wstrb_q[0] ? wdata_q[0] : bank_p_q;  // W_BANK
        endcase
      end
    end
  end

  // ------------------------------------------------------------- reads
  reg rvalid_q;
  reg [31:0] rdata_q;
  reg [1:0] rresp_q;
  assign s_axil_arready = rst_ni && !rvalid_q;
  assign s_axil_rvalid  = rvalid_q;
  assign s_axil_rdata   = rdata_q;
  assign s_axil_rresp   = rresp_q;

  wire [11:0] rword = s_axil_araddr[13:2];
  reg  [31:0] r_data;
  reg  [ 1:0] r_resp;
  always @(*) begin
    r_data = 32'd0;
    r_resp = OKAY;
    if (s_axil_araddr[13]) begin
      r_resp = ((s_axil_araddr[12:2] >> (SPEC_A + 1)) == 11'd0) ? SLVERR : DECERR;
    end else begin
      case (rword)
        W_INFO: r_data = INFO;
        W_LIGHT: r_data = angle_image(light_p_q);
        W_HALF: r_data = angle_image(half_p_q);
        W_COLOUR: r_data = {8'd0, colour_p_q};
        W_WEIGHTS: r_data = {8'd0, weights_p_q};
        W_BACKGROUND: r_data = {8'd0, bg_p_q};
        W_BANK: r_data = {31'd0, bank_p_q};
        W_STATUS: r_data = {frames_q, 13'd0, bank_a_q, busy_i, pending_q};
        default: r_resp = DECERR;
      endcase
    end
  end

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rvalid_q <= 1'b0;
      rdata_q  <= 32'd0;
      rresp_q  <= OKAY;
    end else if (s_axil_arvalid && s_axil_arready) begin
      rvalid_q <= 1'b1;
      rdata_q  <= r_data;
      rresp_q  <= r_resp;
    end else if (rvalid_q && s_axil_rready) begin
      rvalid_q <= 1'b0;
    end
  end

  assign pending_o    = pending_q;
  assign light_o      = light_a_q;
  assign half_o       = half_a_q;
  assign colour_o     = colour_a_q;
  assign weights_o    = weights_a_q;
  assign background_o = bg_a_q;
  assign bank_o       = bank_a_q;

  // Bytes within a word (address bits 1:0) and the bits of a merged image
  // outside its fields are ignored (docs/formats.md).
  wire unused_ok = &{1'b0, awaddr_q[1:0], s_axil_araddr[1:0], light_m, half_m, colour_m,
                     weights_m, bg_m};

endmodule
`default_nettype wire
