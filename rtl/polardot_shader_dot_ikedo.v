// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_shader_dot_ikedo: the shader's UNIT 1, N.L and N.H by Ikedo's
// patent form with light-dependent RAMs, pipelined for one pixel a clock
// (docs/formats.md, "The three dot-product units").  For X = L and X = H:
//
//   N.X = cos(aN - aX) + cos aN * [cos aX * cos(bN - bX) - cos aX]
//
// The product cos aX * cos e lives in a RAM per vector, its quarter wave
// J_X[r] = (cX * T[r] + 2^(C-1)) >> C, r in [0, 2^(A-2)), cX = cos(alpha_x),
// T = PROM1, loaded at each latch.  Per pixel, e = (beta_i - beta_x) mod
// 2^A is folded like a cosine (quadrant q, remainder r): j = J_X[r] for q
// even, 0 for q odd and r = 0, else J_X[2^(A-2) - r], negated for q = 1, 2;
// K = j - cX; G = cos(alpha_i - alpha_x); cN = cos(alpha_i);
// NX = (cN * K + G * 2^C + 2^(C-1)) >> C.  Three cosine reads (cN shared),
// two RAM reads, two multipliers.
//
//   D1      D2                D3        D4                     D5        D6        D7
//   an_q -> u_cos_n --------> cn3_q --> cn4_q ---------------+
//                                                            v
//   e_q --> fold -> u_ram_j -> j3_q --> k4_q = j3_q - cx_q -> u_mul pp -> p6_q ---+
//                   zero_q, neg_q ^     (busy: g3_q)                              v
//   d_q --> u_cos_g --------> g3_q --> g4_q (busy: 0) -----> g5_q ----> g6_q --> nx_q
//                               +----> cx_q (loaded while busy)
//
// an_q, u_cos_n, cn3_q, cn4_q are shared; the rest is one chain per vector
// (g_vec[0]: L, nl_o; g_vec[1]: H, nh_o), its J_X in u_ram_j.
//
// D1 registers the angle sums (the PROM and RAM addresses see one fold, not
// an adder and a fold); D2 is the PROM1 and RAM reads; D3 the fold's sign on
// the RAM word; D4 the subtraction K = j - cX; D5 the multiplier's partial
// products (MUL_CHUNKS slices); D6 their sum; D7 NX's add and rounding.
//
// Latency: LATENCY = 7 enabled clocks from alpha_i, beta_i to nl_o, nh_o.
// The unit holds no valid bits: the shader's pipeline advances it with
// en_i.
//
// The reload (J_L, J_H, cX_L, cX_H).  load_i is a one-clock pulse in the
// clock the shader copies its pending registers into the active set; the
// new alpha_l_i .. beta_h_i are read from the next clock on and must stay
// constant until the next load_i; the pipeline holds no pixel at load_i and
// the shader gives none while busy_o is high.  busy_o is a register: it
// rises on the edge that samples load_i and stays high for exactly
// RELOAD = 2^(ANGLE_W-2) + 7 clocks (ANGLE_W = 12: 1031), falling on the
// edge that writes the last RAM word.  Reset (rst_ni low) sets busy_o and
// the same reload runs from the first rising edge after rst_ni rises: it
// falls on the RELOAD-th.  A load_i while busy_o is high restarts it.
//
// While busy_o is high every stage advances on every clock, whatever en_i
// (the stages hold no pixel), and the reload borrows the pixel datapath: in
// its clock n (0 at the first busy clock) D1 gives u_cos_n the angle code
// r = n (quadrant 0: cN = T[r]) and u_cos_l, u_cos_h the codes alpha_l_i,
// alpha_h_i (G = cX); D4 takes K = cX and G = 0; so D7 computes
// (T[r] * cX + 2^(C-1)) >> C = J_X[r] seven clocks later, which is written
// into J_X[r] in clock n = r + 7, r = 0 .. 2^(ANGLE_W-2) - 1.  cX_L, cX_H
// copy D3's G on every busy clock (the value is cos(alpha_x) from clock 3
// on).
//
// Parameters
//   ANGLE_W    angle code width [4, 16]
//   COS_W      PROM word width [8, 16]
//   PROM_FILE  PROM1's table (checked by polardot_cos)
//   MUL_CHUNKS the multipliers' slices of K, [1, 4]
//
// Ports
//   clk_i, rst_ni        1          clock, asynchronous reset (active low):
//                                   the reload's sequencer
//   en_i                 1          advance every register by one stage
//   load_i               1          the active L and H changed: reload
//   busy_o               1          the RAMs reload (a register), see above
//   alpha_i, beta_i   ANGLE_W       the perturbed normal
//   alpha_l_i .. beta_h_i ANGLE_W   L and H (held through the frame)
//   nl_o, nh_o        COS_W+2       signed, x 2^-COS_W, LATENCY clocks later
module polardot_shader_dot_ikedo #(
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
      .MODULE("polardot_shader_dot_ikedo"),
      .NAME  ("ANGLE_W"),
      .VALUE (ANGLE_W),
      .MIN   (4),
      .MAX   (16)
  ) u_check_angle ();
  polardot_check_range #(
      .MODULE("polardot_shader_dot_ikedo"),
      .NAME  ("COS_W"),
      .VALUE (COS_W),
      .MIN   (8),
      .MAX   (16)
  ) u_check_cos ();
  polardot_check_range #(
      .MODULE("polardot_shader_dot_ikedo"),
      .NAME  ("MUL_CHUNKS"),
      .VALUE (MUL_CHUNKS),
      .MIN   (1),
      .MAX   (4)
  ) u_check_chunks ();

  localparam integer A = ANGLE_W;
  localparam integer C = COS_W;
  // Clamped at 1 so that a rejected ANGLE_W still elaborates far enough for
  // u_check_angle's message.
  localparam integer QW = (A > 2) ? A - 2 : 1;  // RAM address bits: r
  localparam integer CW = C + 1;  // a cosine or a J word, signed, x 2^-C
  localparam integer PW = 2 * C + 3;  // cN * K, signed, x 2^-2C
  localparam integer WR_DELAY = 7;  // clocks from a reload word's D1 to its RAM write
  localparam integer RELOAD = (1 << QW) + WR_DELAY;  // busy clocks of a reload
  localparam integer LAST = RELOAD - 1;  // the clock of the last RAM write, < 2^A (A >= 4)
  localparam [A-1:0] N_FIRST = WR_DELAY[A-1:0];  // A bits: the clock of the first RAM write
  localparam [A-1:0] N_LAST = LAST[A-1:0];  // A bits: the clock of the last RAM write
  // 2^(C-1): 1/2 LSB of NX, 2C+3 bits, x 2^-2C
  localparam signed [PW-1:0] HALF = {{(C + 3) {1'b0}}, 1'b1, {(C - 1) {1'b0}}};

  // ------------------------------------------------ the reload's sequencer
  reg         busy_q;  // the RAMs reload; every stage advances
  reg [A-1:0] n_q;  // A bits: the reload's clock, 0 .. RELOAD - 1
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q <= 1'b1;
      n_q    <= {A{1'b0}};
    end else if (load_i) begin
      busy_q <= 1'b1;
      n_q    <= {A{1'b0}};
    end else if (busy_q) begin
      n_q <= n_q + 1'b1;  // A bits, counts to N_LAST
      if (n_q == N_LAST) busy_q <= 1'b0;
    end
  end

  wire          step = en_i || busy_q;  // every stage moves: a pixel, or a reload word
  wire [ A-1:0] n_wr = n_q - N_FIRST;  // A bits: the word written this clock, r = n - 7
  wire          rl_we = busy_q && (n_q >= N_FIRST);  // D7 holds word n - 7
  wire [QW-1:0] rl_addr = n_wr[QW-1:0];  // QW bits: r of the word written
  wire [ A-1:0] rl_code = {2'b00, n_q[QW-1:0]};  // A bits: angle code r, quadrant 0

  // D1: cN's angle (or r), and each vector's sums.
  reg [A-1:0] an_q;  // A bits: alpha_i, or r while busy
  always @(posedge clk_i) begin
    if (step) an_q <= busy_q ? rl_code : alpha_i;
  end

  // D2: cN = cos(alpha_i) (or T[r]), shared by both vectors.
  wire signed [C:0] cn;  // C+1 bits signed, x 2^-C
  polardot_cos #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .PROM_FILE(PROM_FILE)
  ) u_cos_n (
      .clk_i  (clk_i),
      .en_i   (step),
      .angle_i(an_q),
      .cos_o  (cn)
  );

  // D3, D4: cN follows to the multipliers' input.
  reg signed [C:0] cn3_q, cn4_q;  // C+1 bits signed, x 2^-C
  always @(posedge clk_i) begin
    if (step) begin
      cn3_q <= cn;
      cn4_q <= cn3_q;
    end
  end

  // ------------------------------------------------ one chain per vector
  wire [2*(C+2)-1:0] nx;  // {NH, NL}, C+2 bits signed each, x 2^-C
  genvar k;
  generate
    for (k = 0; k < 2; k = k + 1) begin : g_vec  // 0: L, 1: H
      wire [A-1:0] alpha_x = (k == 0) ? alpha_l_i : alpha_h_i;
      wire [A-1:0] beta_x = (k == 0) ? beta_l_i : beta_h_i;
      reg signed [C+1:0] nx_q;  // D7: NX, C+2 bits signed, x 2^-C (busy: J_X[n - 7])

      // D1: G's angle (or alpha_x while busy) and e.
      reg [A-1:0] d_q, e_q;
      always @(posedge clk_i) begin
        if (step) begin
          d_q <= busy_q ? alpha_x : alpha_i - alpha_x;  // A bits, mod 2^A: aN - aX (busy: aX)
          e_q <= beta_i - beta_x;  // A bits, mod 2^A: bN - bX
        end
      end

      // D2: G = cos(aN - aX) (busy: cX), and J_X read at e folded.
      wire signed [C:0] g;  // C+1 bits signed, x 2^-C
      polardot_cos #(
          .ANGLE_W  (ANGLE_W),
          .COS_W    (COS_W),
          .PROM_FILE(PROM_FILE)
      ) u_cos_g (
          .clk_i  (clk_i),
          .en_i   (step),
          .angle_i(d_q),
          .cos_o  (g)
      );

      wire [   1:0] quad = e_q[A-1:A-2];  // 2 bits, quarter turns
      wire [QW-1:0] rem = e_q[QW-1:0];  // QW bits, x 2 pi / 2^A
      wire [QW-1:0] raddr = quad[0] ? (~rem + 1'b1) : rem;  // QW bits, (Q - r) mod Q
      wire          zero_d = quad[0] && (rem == {QW{1'b0}});  // a quarter turn: j = 0
      wire          neg_d = quad[1] ^ quad[0];  // second and third quadrant
      reg zero_q, neg_q;
      always @(posedge clk_i) begin
        if (step) begin
          zero_q <= zero_d;
          neg_q  <= neg_d;
        end
      end

      // No contents at configuration: the reload writes every word.
      wire signed [C:0] jw;  // C+1 bits signed, x 2^-C: J_X[raddr]
      polardot_ram #(
          .WIDTH   (CW),
          .ADDR_W  (QW),
          .MEM_FILE(""),
          .PLUSARG ("")
      ) u_ram_j (
          .clk_i  (clk_i),
          .we_i   (rl_we),
          .waddr_i(rl_addr),
          .wdata_i(nx_q[C:0]),
          .re_i   (step),
          .raddr_i(raddr),
          .rdata_o(jw)
      );

      // D3: j with the fold's sign (|J| <= 2^C - 2: -J fits C+1 bits); G.
      reg signed [C:0] j3_q, g3_q;  // C+1 bits signed, x 2^-C
      always @(posedge clk_i) begin
        if (step) begin
          j3_q <= zero_q ? {CW{1'b0}} : neg_q ? -jw : jw;  // C+1 bits signed, x 2^-C, ~ cX cos e
          g3_q <= g;
        end
      end

      // cX = cos(alpha_x): D3's G while busy.
      reg signed [C:0] cx_q;  // C+1 bits signed, x 2^-C
      always @(posedge clk_i) begin
        if (busy_q) cx_q <= g3_q;
      end

      // D4: K = j - cX (busy: K = cX, G = 0, so D7 gives J_X[r]).
      wire signed [C+1:0] j_x = {j3_q[C], j3_q};  // C+2 bits signed, x 2^-C
      wire signed [C+1:0] cx_x = {cx_q[C], cx_q};  // C+2 bits signed, x 2^-C
      wire signed [C+1:0] g3_x = {g3_q[C], g3_q};  // C+2 bits signed, x 2^-C: cX while busy
      reg signed [C+1:0] k4_q;  // C+2 bits signed, x 2^-C, ~ cX (cos e - 1)
      reg signed [C:0] g4_q;  // C+1 bits signed, x 2^-C
      always @(posedge clk_i) begin
        if (step) begin
          k4_q <= busy_q ? g3_x : j_x - cx_x;  // C+2 bits signed, x 2^-C
          g4_q <= busy_q ? {CW{1'b0}} : g3_q;  // C+1 bits signed, x 2^-C
        end
      end

      // D5: the partial products of cN * K; D6: their sum.
      wire signed [PW-1:0] p;  // 2C+3 bits signed, x 2^-2C
      polardot_mul #(
          .A_W   (C + 1),
          .B_W   (C + 2),
          .CHUNKS(MUL_CHUNKS),
          .REG   (1)
      ) u_mul (
          .clk_i(clk_i),
          .en_i (step),
          .a_i  (cn4_q),
          .b_i  (k4_q),
          .p_o  (p)
      );
      reg signed [PW-1:0] p6_q;  // 2C+3 bits signed, x 2^-2C
      reg signed [C:0] g5_q, g6_q;  // C+1 bits signed, x 2^-C
      always @(posedge clk_i) begin
        if (step) begin
          g5_q <= g4_q;
          p6_q <= p;
          g6_q <= g5_q;
        end
      end

      // D7: NX = (cN K + G 2^C + 2^(C-1)) >> C.  |cN K| < 2^(2C+1) and
      // |G 2^C| < 2^2C, so the sum fits 2C+3 bits; NX itself stays within
      // +-(1 + a few LSB) (a J word while busy: |J| <= 2^C - 2).
      // G 2^C: 2C+3 bits signed, x 2^-2C
      wire signed [PW-1:0] g_al = $signed({{2{g6_q[C]}}, g6_q, {C{1'b0}}});
      wire signed [PW-1:0] sum = p6_q + g_al + HALF;  // 2C+3 bits signed, x 2^-2C
      always @(posedge clk_i) begin
        if (step) nx_q <= sum[2*C+1:C];  // C+2 bits signed, x 2^-C (arithmetic shift)
      end
      assign nx[k*(C+2)+:C+2] = nx_q;

      // Unused on purpose: the sum's top bit (the range is far inside) and
      // its dropped fraction bits.
      wire unused_ok = &{1'b0, sum[PW-1], sum[C-1:0]};
    end
  endgenerate

  assign nl_o   = nx[0+:C+2];
  assign nh_o   = nx[C+2+:C+2];
  assign busy_o = busy_q;

  // Unused on purpose: the write counter's bits above the RAM address.
  wire unused_ok = &{1'b0, n_wr[A-1:QW]};

endmodule
`default_nettype wire
