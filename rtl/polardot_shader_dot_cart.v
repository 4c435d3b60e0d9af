// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_shader_dot_cart: the shader's UNIT 2, N.L and N.H by the
// Cartesian (1) at its cheapest for a polar normal, pipelined for one pixel
// a clock (docs/formats.md, "The three dot-product units").  A vector's
// components by eq. (4), rounded to COS_W fraction bits, from four cosine
// reads (sin t = cos(t - 2^(ANGLE_W-2))) and two multipliers:
//
//   x = (cos a sin b + 2^(C-1)) >> C,  y = sin a,  z = (cos a cos b + 2^(C-1)) >> C
//
// and each dot product is formula (1) on them, polardot_combine_cart:
// NX = (nx xx + ny xy + nz xz + 2^(C-1)) >> C, three multipliers.
//
//   D1               D2         D3                  D4         D5, D6      D7
//   u_prom1[0..3] -> ca_q,   -> u_mul_x, u_mul_z -> xyz_q --> u_comb_l --> nl_q
//   a, a-Q, b, b-Q    sa_q,     partial products    (N)   +-> u_comb_h --> nh_q
//                     cb_q,     sa_d3_q (y waits)          |   ^ X = L, H
//                     sb_q                                 |   |
//                                      PIXEL_LH = 0:  l_comp_q, h_comp_q (loaded
//                                      from D4's input during busy_o, then held)
//                                      PIXEL_LH = 1:  g_vec[1], g_vec[2]'s xyz_q
//
// The cosine units read straight from the inputs: the angle for a sine is
// the angle minus a quarter turn, a 2-bit decrement of the quadrant, so the
// path into each SB_RAM40_4K's RADDR is that decrement and the fold (and,
// with PIXEL_LH = 0, a 3-way multiplexer).  D2 registers the cosines after
// the fold's sign; D3 the component products' partial products
// (polardot_mul, MUL_CHUNKS slices); D4 the rounded components; the two
// combines run at STAGES = 2 (D5 partial products, D6 products) and D7
// registers their sum, rounded.
//
// PIXEL_LH = 0: one vector path (g_vec[0], four PROM1 copies, two
// multipliers) and two combines: 4 cosine reads and 8 multipliers.  L's and
// H's components are computed through that same path and held in six
// component registers (l_comp_q, h_comp_q).  The load protocol:
//   - load_i is a one-clock pulse in the clock the shader copies its pending
//     registers into the active set; alpha_l_i .. beta_h_i carry the new
//     values from the next clock and hold them until the next load_i.  The
//     pipeline holds no pixel then, and the shader takes none while busy_o
//     is high.
//   - busy_o (a register) is high for exactly LOAD_CLOCKS = 5 clocks, from
//     the clock after load_i: in its first clock D1 reads L's angles, in
//     its second H's; in its fourth L's components are at D4's input and
//     load l_comp_q, in its fifth H's load h_comp_q.  In the clock after
//     the fifth busy_o is low and the registers hold both vectors.
//   - Reset (rst_ni low, asynchronous) starts the same sequence: busy_o is
//     high in reset and for the first 5 clocks after it, which compute the
//     components of the L and H present on the inputs then.
//   - During busy_o, D1..D4 advance every clock whatever en_i (the pipeline
//     is empty: nothing there to hold); D5..D7 follow en_i as ever.
//   - A load_i while busy_o is high restarts the sequence.
//
// PIXEL_LH = 1: three vector paths (N, L, H: 12 PROM1 copies, 6
// multipliers) and the two combines, 12 cosine reads and 12 multipliers a
// pixel; L and H come with each pixel, aligned with alpha_i and beta_i.
// busy_o is 0, load_i and rst_ni are unused.
//
// Latency: LATENCY = 7 enabled clocks from the inputs to nl_o, nh_o.  The
// unit holds no valid bits: the shader's pipeline advances it with en_i.
// Besides polardot_cos, polardot_mul and polardot_pipereg it uses
// polardot_combine_cart (the Cartesian block's arithmetic).
//
// Parameters
//   ANGLE_W    angle code width [4, 16]
//   COS_W      PROM word width [8, 16]
//   PIXEL_LH   1: L and H come with each pixel [0, 1]
//   PROM_FILE  PROM1's table (checked by polardot_cos)
//   MUL_CHUNKS slices of each multiplier, partial products registered [1, 4]
//
// Ports
//   clk_i, rst_ni        1          clock, asynchronous reset (active low)
//   en_i                 1          advance every register by one stage
//   load_i               1          the active L and H change (PIXEL_LH = 0)
//   busy_o               1          L's and H's components are being loaded
//   alpha_i, beta_i   ANGLE_W       the perturbed normal
//   alpha_l_i .. beta_h_i ANGLE_W   L and H (held through the frame, or per pixel)
//   nl_o, nh_o        COS_W+2       signed, x 2^-COS_W, LATENCY clocks later
module polardot_shader_dot_cart #(
    parameter integer ANGLE_W    = 12,
    parameter integer COS_W      = 12,
    parameter integer PIXEL_LH   = 0,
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
      .MODULE("polardot_shader_dot_cart"),
      .NAME  ("ANGLE_W"),
      .VALUE (ANGLE_W),
      .MIN   (4),
      .MAX   (16)
  ) u_check_angle ();
  polardot_check_range #(
      .MODULE("polardot_shader_dot_cart"),
      .NAME  ("COS_W"),
      .VALUE (COS_W),
      .MIN   (8),
      .MAX   (16)
  ) u_check_cos ();
  polardot_check_range #(
      .MODULE("polardot_shader_dot_cart"),
      .NAME  ("PIXEL_LH"),
      .VALUE (PIXEL_LH),
      .MIN   (0),
      .MAX   (1)
  ) u_check_lh ();
  polardot_check_range #(
      .MODULE("polardot_shader_dot_cart"),
      .NAME  ("MUL_CHUNKS"),
      .VALUE (MUL_CHUNKS),
      .MIN   (1),
      .MAX   (4)
  ) u_check_chunks ();

  localparam integer A = ANGLE_W;
  localparam integer C = COS_W;
  localparam integer CW = C + 1;  // one cosine or component, signed, x 2^-C
  localparam integer P_W = 2 * C + 2;  // one component product, signed, x 2^-2C
  localparam integer NV = (PIXEL_LH != 0) ? 3 : 1;  // vector paths: N (and L, H)
  localparam integer LOAD_CLOCKS = 5;  // busy_o's clocks a load
  localparam [A-1:0] QUARTER = {2'b01, {(A - 2) {1'b0}}};  // 2^(A-2): a quarter turn
  localparam signed [P_W-1:0] HALF_LSB = {{(C + 2) {1'b0}}, 1'b1, {(C - 1) {1'b0}}};  // 2^(C-1) x 2^-2C

  // ------------------------------------------------ the load sequencer
  wire          fe;  // D1..D4 advance
  wire [NV*A-1:0] vec_a, vec_b;  // each path's (alpha, beta) at D1's input
  wire [NV*3*CW-1:0] comp_d;  // each path's {z, y, x} at D4's input, x 2^-C
  wire [NV*3*CW-1:0] comp_q;  // each path's {z, y, x} after D4, x 2^-C
  wire [3*CW-1:0] l_comp, h_comp;  // {z, y, x} of L and H for the combines, x 2^-C

  generate
    if (PIXEL_LH == 0) begin : g_load
      // ph_q[k]: the (k+1)-th busy clock of a load.
      reg [LOAD_CLOCKS-1:0] ph_q;
      reg                   busy_q;
      always @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) begin
          ph_q   <= {{(LOAD_CLOCKS - 1) {1'b0}}, 1'b1};
          busy_q <= 1'b1;
        end else begin
          ph_q   <= load_i ? {{(LOAD_CLOCKS - 1) {1'b0}}, 1'b1} : {ph_q[LOAD_CLOCKS-2:0], 1'b0};
          busy_q <= load_i || (busy_q && !ph_q[LOAD_CLOCKS-1]);
        end
      end
      assign busy_o = busy_q;
      assign fe     = en_i || busy_q;

      // D1's input: L's angles in the first busy clock, H's in the second,
      // else the normal's.
      assign vec_a  = ph_q[0] ? alpha_l_i : ph_q[1] ? alpha_h_i : alpha_i;
      assign vec_b  = ph_q[0] ? beta_l_i : ph_q[1] ? beta_h_i : beta_i;

      // L's components reach D4's input in the fourth busy clock, H's in
      // the fifth; held until the next load.
      reg [3*CW-1:0] l_comp_q, h_comp_q;  // {z, y, x}, each C+1 bits signed, x 2^-C
      always @(posedge clk_i) begin
        if (ph_q[3]) l_comp_q <= comp_d;
        if (ph_q[4]) h_comp_q <= comp_d;
      end
      assign l_comp = l_comp_q;
      assign h_comp = h_comp_q;

      wire unused_ok = &{1'b0, ph_q[2]};
    end else begin : g_pixel_lh
      assign busy_o = 1'b0;
      assign fe     = en_i;
      assign vec_a  = {alpha_h_i, alpha_l_i, alpha_i};
      assign vec_b  = {beta_h_i, beta_l_i, beta_i};
      assign l_comp = comp_q[1*3*CW+:3*CW];
      assign h_comp = comp_q[2*3*CW+:3*CW];

      wire unused_ok = &{1'b0, rst_ni, load_i};
    end
  endgenerate

  // ------------------------------------------------ D1..D4: the components
  genvar v, k;
  generate
    for (v = 0; v < NV; v = v + 1) begin : g_vec
      wire [A-1:0] a = vec_a[v*A+:A];
      wire [A-1:0] b = vec_b[v*A+:A];
      wire [A-1:0] a_s = a - QUARTER;  // A bits, mod 2^A: sin a = cos(a - 2^(A-2))
      wire [A-1:0] b_s = b - QUARTER;  // A bits, mod 2^A: sin b = cos(b - 2^(A-2))

      // D1: four PROM1 copies read.
      wire [4*A-1:0] addr = {b_s, b, a_s, a};
      wire [4*CW-1:0] cs;  // {sin b, cos b, sin a, cos a}, each C+1 bits signed, x 2^-C
      for (k = 0; k < 4; k = k + 1) begin : g_prom1
        polardot_cos #(
            .ANGLE_W  (ANGLE_W),
            .COS_W    (COS_W),
            .PROM_FILE(PROM_FILE)
        ) u_prom1 (
            .clk_i  (clk_i),
            .en_i   (fe),
            .angle_i(addr[k*A+:A]),
            .cos_o  (cs[k*CW+:CW])
        );
      end

      // D2: the cosines registered.
      reg signed [C:0] ca_q, sa_q, cb_q, sb_q;  // C+1 bits signed, x 2^-C
      always @(posedge clk_i) begin
        if (fe) begin
          ca_q <= cs[0*CW+:CW];  // cos a
          sa_q <= cs[1*CW+:CW];  // sin a
          cb_q <= cs[2*CW+:CW];  // cos b
          sb_q <= cs[3*CW+:CW];  // sin b
        end
      end

      // D3: the partial products of cos a sin b and cos a cos b; y waits.
      wire signed [P_W-1:0] px, pz;  // 2C+2 bits signed, x 2^-2C
      polardot_mul #(
          .A_W   (CW),
          .B_W   (CW),
          .CHUNKS(MUL_CHUNKS),
          .REG   (1)
      ) u_mul_x (
          .clk_i(clk_i),
          .en_i (fe),
          .a_i  (ca_q),
          .b_i  (sb_q),
          .p_o  (px)
      );
      polardot_mul #(
          .A_W   (CW),
          .B_W   (CW),
          .CHUNKS(MUL_CHUNKS),
          .REG   (1)
      ) u_mul_z (
          .clk_i(clk_i),
          .en_i (fe),
          .a_i  (ca_q),
          .b_i  (cb_q),
          .p_o  (pz)
      );
      reg signed [C:0] sa_d3_q;  // C+1 bits signed, x 2^-C: sin a
      always @(posedge clk_i) begin
        if (fe) sa_d3_q <= sa_q;
      end

      // D4: the components, rounded half up to C fraction bits.
      wire signed [P_W-1:0] px_r = px + HALF_LSB;  // 2C+2 bits signed, x 2^-2C
      wire signed [P_W-1:0] pz_r = pz + HALF_LSB;  // 2C+2 bits signed, x 2^-2C
      wire signed [C:0] x_d = px_r[2*C:C];  // C+1 bits signed, x 2^-C: (cos a sin b + 2^(C-1)) >> C
      wire signed [C:0] z_d = pz_r[2*C:C];  // C+1 bits signed, x 2^-C: (cos a cos b + 2^(C-1)) >> C
      assign comp_d[v*3*CW+:3*CW] = {z_d, sa_d3_q, x_d};
      reg [3*CW-1:0] xyz_q;  // {z, y, x}, each C+1 bits signed, x 2^-C
      always @(posedge clk_i) begin
        if (fe) xyz_q <= comp_d[v*3*CW+:3*CW];
      end
      assign comp_q[v*3*CW+:3*CW] = xyz_q;

      // |cos a sin b| <= (2^C - 1)^2 < 2^2C: the top bit only copies the
      // sign; the dropped fraction bits are the rounding.
      wire unused_ok = &{1'b0, px_r[P_W-1], px_r[C-1:0], pz_r[P_W-1], pz_r[C-1:0]};
    end
  endgenerate

  // ------------------------------------------- D5..D7: the dot products
  wire signed [C:0] nx = comp_q[0*CW+:CW];  // C+1 bits signed, x 2^-C
  wire signed [C:0] ny = comp_q[1*CW+:CW];
  wire signed [C:0] nz = comp_q[2*CW+:CW];
  wire signed [C+1:0] dot_l, dot_h;  // C+2 bits signed, x 2^-C
  polardot_combine_cart #(
      .COS_W     (COS_W),
      .STAGES    (2),
      .MUL_CHUNKS(MUL_CHUNKS)
  ) u_comb_l (
      .clk_i(clk_i),
      .en_i ({2{en_i}}),
      .nx_i (nx),
      .ny_i (ny),
      .nz_i (nz),
      .lx_i (l_comp[0*CW+:CW]),
      .ly_i (l_comp[1*CW+:CW]),
      .lz_i (l_comp[2*CW+:CW]),
      .dot_o(dot_l)
  );
  polardot_combine_cart #(
      .COS_W     (COS_W),
      .STAGES    (2),
      .MUL_CHUNKS(MUL_CHUNKS)
  ) u_comb_h (
      .clk_i(clk_i),
      .en_i ({2{en_i}}),
      .nx_i (nx),
      .ny_i (ny),
      .nz_i (nz),
      .lx_i (h_comp[0*CW+:CW]),
      .ly_i (h_comp[1*CW+:CW]),
      .lz_i (h_comp[2*CW+:CW]),
      .dot_o(dot_h)
  );

  reg signed [C+1:0] nl_q, nh_q;  // C+2 bits signed, x 2^-C
  always @(posedge clk_i) begin
    if (en_i) begin
      nl_q <= dot_l;
      nh_q <= dot_h;
    end
  end
  assign nl_o = nl_q;
  assign nh_o = nh_q;

endmodule
`default_nettype wire
