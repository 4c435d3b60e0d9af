// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_shader_dot7: the shader's UNIT 0, N.L and N.H by the paper's
// eq. (7), pipelined for one pixel a clock (docs/formats.md, "The three
// dot-product units").  Each dot product is the block's arithmetic: three
// cosine reads (SUM1..SUM3 through PROM1 copies) and the shared combine
// (SUM4..SUM6, MUL1, the wired 1/2), so NL and NH are bit for bit
// polardot_pipe's results for (alpha_i, beta_i, alpha_x, beta_x).
//
//   D1                 D2               D3              D4..D6          D7
//   sum1..3 (L) -q-->  u_cos_l[0..2] --> rg5..7 (L) --> u_comb_l ------> nl_q
//   sum1..3 (H) -q-->  u_cos_h[0..2] --> rg5..7 (H) --> u_comb_h ------> nh_q
//
// The angle sums are registered (D1) before the PROM addresses, so the
// path into each SB_RAM40_4K's RADDR is one fold (a negation and a
// multiplexer), not an adder and a fold; RG5..RG7 are registered (D3)
// after the fold's sign; the combine runs at STAGES = 3 (D4..D6).
//
// Latency: LATENCY = 7 enabled clocks from the inputs to nl_o, nh_o.  The
// unit holds no valid bits: the shader's pipeline advances it with en_i.
//
// Parameters
//   ANGLE_W    angle code width [4, 16]
//   COS_W      PROM word width [8, 16]
//   PROM_FILE  PROM1's table (checked by polardot_cos)
//   MUL_CHUNKS MUL1's slices at STAGES = 3, [1, 4]
//
// Ports
//   clk_i, rst_ni        1          clock, reset (unused: no state but data)
//   en_i                 1          advance every register by one stage
//   load_i               1          the active L and H changed (nothing to reload)
//   busy_o               1          always 0: no table depends on L or H
//   alpha_i, beta_i   ANGLE_W       the perturbed normal
//   alpha_l_i .. beta_h_i ANGLE_W   L and H (held through the frame, or per pixel)
//   nl_o, nh_o        COS_W+2       signed, x 2^-COS_W, LATENCY clocks later
module polardot_shader_dot7 #(
    parameter integer ANGLE_W    = 12,
    parameter integer COS_W      = 12,
    parameter         PROM_FILE  = "",
    parameter integer MUL_CHUNKS = 3
) (
    input  wire                     clk_i,
    input  wire                     rst_ni,
    input  wire                     en_i,
    input  wire                     load_i,
    output wire                     busy_o,
    input  wire       [ANGLE_W-1:0] alpha_i,
    input  wire       [ANGLE_W-1:0] beta_i,
    input  wire       [ANGLE_W-1:0] alpha_l_i,
    input  wire       [ANGLE_W-1:0] beta_l_i,
    input  wire       [ANGLE_W-1:0] alpha_h_i,
    input  wire       [ANGLE_W-1:0] beta_h_i,
    output wire signed [ COS_W+1:0] nl_o,
    output wire signed [ COS_W+1:0] nh_o
);

  polardot_check_range #(
      .MODULE("polardot_shader_dot7"),
      .NAME  ("ANGLE_W"),
      .VALUE (ANGLE_W),
      .MIN   (4),
      .MAX   (16)
  ) u_check_angle ();
  polardot_check_range #(
      .MODULE("polardot_shader_dot7"),
      .NAME  ("COS_W"),
      .VALUE (COS_W),
      .MIN   (8),
      .MAX   (16)
  ) u_check_cos ();
  polardot_check_range #(
      .MODULE("polardot_shader_dot7"),
      .NAME  ("MUL_CHUNKS"),
      .VALUE (MUL_CHUNKS),
      .MIN   (1),
      .MAX   (4)
  ) u_check_chunks ();

  localparam integer A = ANGLE_W;
  localparam integer CW = COS_W + 1;  // one cosine, signed, x 2^-COS_W

  // D1: SUM1..SUM3 of each dot product, registered.
  reg [A-1:0] sum1_l_q, sum2_l_q, sum3_l_q, sum1_h_q, sum2_h_q, sum3_h_q;
  always @(posedge clk_i) begin
    if (en_i) begin
      sum1_l_q <= alpha_i + alpha_l_i;  // A bits, mod 2^A: aN + aL
      sum2_l_q <= alpha_i - alpha_l_i;  // A bits, mod 2^A: aN - aL
      sum3_l_q <= beta_i - beta_l_i;  // A bits, mod 2^A: bN - bL
      sum1_h_q <= alpha_i + alpha_h_i;  // A bits, mod 2^A: aN + aH
      sum2_h_q <= alpha_i - alpha_h_i;  // A bits, mod 2^A: aN - aH
      sum3_h_q <= beta_i - beta_h_i;  // A bits, mod 2^A: bN - bH
    end
  end

  // D2: six PROM1 copies read; D3: RG5..RG7 of each.
  wire [6*A-1:0] addr = {sum3_h_q, sum2_h_q, sum1_h_q, sum3_l_q, sum2_l_q, sum1_l_q};
  wire [6*CW-1:0] cos;
  genvar k;
  generate
    for (k = 0; k < 6; k = k + 1) begin : g_prom1
      polardot_cos #(
          .ANGLE_W  (ANGLE_W),
          .COS_W    (COS_W),
          .PROM_FILE(PROM_FILE)
      ) u_prom1 (
          .clk_i  (clk_i),
          .en_i   (en_i),
          .angle_i(addr[k*A+:A]),
          .cos_o  (cos[k*CW+:CW])
      );
    end
  endgenerate

  reg signed [COS_W:0] rg5_l_q, rg6_l_q, rg7_l_q, rg5_h_q, rg6_h_q, rg7_h_q;  // x 2^-COS_W
  always @(posedge clk_i) begin
    if (en_i) begin
      rg5_l_q <= cos[0*CW+:CW];  // G2 = cos(aN + aL)
      rg6_l_q <= cos[1*CW+:CW];  // G1 = cos(aN - aL)
      rg7_l_q <= cos[2*CW+:CW];  // C  = cos(bN - bL)
      rg5_h_q <= cos[3*CW+:CW];
      rg6_h_q <= cos[4*CW+:CW];
      rg7_h_q <= cos[5*CW+:CW];
    end
  end

  // D4..D6: the combine at STAGES = 3; D7: the result registered.
  wire signed [COS_W+1:0] sum6_l, sum6_h;  // COS_W+2 bits signed, x 2^-COS_W
  polardot_combine #(
      .COS_W     (COS_W),
      .STAGES    (3),
      .MUL_CHUNKS(MUL_CHUNKS)
  ) u_comb_l (
      .clk_i(clk_i),
      .en_i ({3{en_i}}),
      .g1_i (rg6_l_q),
      .g2_i (rg5_l_q),
      .c_i  (rg7_l_q),
      .dot_o(sum6_l)
  );
  polardot_combine #(
      .COS_W     (COS_W),
      .STAGES    (3),
      .MUL_CHUNKS(MUL_CHUNKS)
  ) u_comb_h (
      .clk_i(clk_i),
      .en_i ({3{en_i}}),
      .g1_i (rg6_h_q),
      .g2_i (rg5_h_q),
      .c_i  (rg7_h_q),
      .dot_o(sum6_h)
  );

  reg signed [COS_W+1:0] nl_q, nh_q;
  always @(posedge clk_i) begin
    if (en_i) begin
      nl_q <= sum6_l;
      nh_q <= sum6_h;
    end
  end
  assign nl_o   = nl_q;
  assign nh_o   = nh_q;
  assign busy_o = 1'b0;

  wire unused_ok = &{1'b0, rst_ni, load_i};

endmodule
`default_nettype wire
