// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// The shader's dot-product units (formal stand-ins): the ports of
// rtl/polardot_shader_dot7.v (UNIT 0), rtl/polardot_shader_dot_ikedo.v
// (UNIT 1) and rtl/polardot_shader_dot_cart.v (UNIT 2), each replaced by
// its contract, so that the shader's proof (formal/prove_shader.py) holds
// for every function the unit could compute (docs/verification.md, "The
// shader"):
//
//   - a pure pipeline of LATENCY = 7 steps: the inputs sampled at a step
//     {beta_h, alpha_h, beta_l, alpha_l, beta, alpha} (the key) reach the
//     last stage 7 steps later; a step is a clock with en_i high, or, in
//     UNIT 1 and UNIT 2, a clock with busy_o high (their stages move while
//     they reload);
//   - nl_o and nh_o are free on every clock (anyseq); the harness assumes
//     one thing of them: while the last stage holds the tracked pixel's key
//     and is clean, they are the tracked pixel's NL and NH (two free
//     constants).  So they are some function f of the key, the same f in
//     the shader and in the harness's reference;
//   - UNIT 1 and UNIT 2 (RELOAD > 0): busy_o is high in reset and for
//     RELOAD clocks after it, and for RELOAD clocks from the clock after a
//     load_i (a load_i while busy restarts it): the sequencer of each
//     unit's header (formal/polardot_shader_reload.v), which
//     prove_shader.py's unit jobs prove equal to the real unit's.  Their f also depends on what they loaded: L and H as the
//     reload saw them.  A stage is clean when it was sampled outside a
//     reload and no reload clock has passed since (a reload overwrites every
//     stage), and the reload is good when L and H were the same on each of
//     its clocks; the assumption holds only at a clean stage after a good
//     reload whose L and H are the key's.  Anything else gives free
//     results: a pixel that meets a reload, or a light changed after one, is
//     shaded wrong in the proof, as it would be in the unit.
//
// That f is each unit's formula of docs/formats.md is shown apart, by
// simulation against the golden model (tb/shade).  Formal runs only.
//
// Parameters and ports: as the units (PROM_FILE and MUL_CHUNKS are not
// read).  RELOAD: UNIT 0 none, UNIT 1 2^(ANGLE_W-2) + 7 clocks, UNIT 2
// 5 clocks (0 with PIXEL_LH = 1).
module polardot_shader_dot_free #(
    parameter integer ANGLE_W = 12,
    parameter integer COS_W   = 12,
    parameter integer RELOAD  = 0
) (
    input  wire                      clk_i,
    input  wire                      rst_ni,
    input  wire                      en_i,
    input  wire                      load_i,
    output wire                      busy_o,
    input  wire        [ANGLE_W-1:0] alpha_i,
    input  wire        [ANGLE_W-1:0] beta_i,
    input  wire        [ANGLE_W-1:0] alpha_l_i,
    input  wire        [ANGLE_W-1:0] beta_l_i,
    input  wire        [ANGLE_W-1:0] alpha_h_i,
    input  wire        [ANGLE_W-1:0] beta_h_i,
    output wire signed [  COS_W+1:0] nl_o,
    output wire signed [  COS_W+1:0] nh_o
);
  localparam integer A = ANGLE_W;
  localparam integer DL = 7;  // the units' latency, in steps
  localparam integer KW = 6 * A;  // a key
  localparam integer NW = (RELOAD > 1) ? $clog2(RELOAD) : 1;  // the reload's clock

  wire [4*A-1:0] lh = {beta_h_i, alpha_h_i, beta_l_i, alpha_l_i};
  wire [ KW-1:0] key_in = {lh, beta_i, alpha_i};

  // ------------------------------------------------------- the reload
  (* keep *) wire          busy;  // a reload runs: every stage moves
  (* keep *) wire [NW-1:0] n;  // its clock, 0 .. RELOAD - 1
  (* keep *) wire [4*A-1:0] gen;  // L and H as the reload saw them
  (* keep *) wire          gen_ok;  // ... the same on each of its clocks so far
  generate
    if (RELOAD > 0) begin : g_reload
      wire          busy_q;
      wire [NW-1:0] n_q;
      polardot_shader_reload #(
          .RELOAD(RELOAD),
          .NW    (NW)
      ) u_seq (
          .clk_i (clk_i),
          .rst_ni(rst_ni),
          .load_i(load_i),
          .busy_o(busy_q),
          .n_o   (n_q)
      );
      reg [4*A-1:0] gen_q;
      reg           gen_ok_q;
      always @(posedge clk_i) begin
        if (busy_q) begin
          gen_q    <= lh;
          gen_ok_q <= (n_q == {NW{1'b0}}) || (gen_ok_q && lh == gen_q);
        end
      end
      assign busy   = busy_q;
      assign n      = n_q;
      assign gen    = gen_q;
      assign gen_ok = gen_ok_q;
    end else begin : g_no_reload
      assign busy   = 1'b0;
      assign n      = {NW{1'b0}};
      assign gen    = {4 * A{1'b0}};
      assign gen_ok = 1'b1;
    end
  endgenerate
  assign busy_o = busy;

  // ------------------------------------------------------- the pipeline
  wire step = en_i || busy;
  reg [DL*KW-1:0] line_q;  // stage k (1..DL) at [(k-1)*KW +: KW]: the key sampled k steps ago
  reg [   DL-1:0] clean_q;  // stage k sampled outside a reload, and none since
  always @(posedge clk_i) begin
    if (step) begin
      line_q  <= {line_q[0+:(DL-1)*KW], key_in};
      clean_q <= busy ? {DL{1'b0}} : {clean_q[0+:DL-1], 1'b1};
    end
  end
  (* keep *) wire [DL*KW-1:0] line = line_q;  // viewed by the harness's stage invariants
  (* keep *) wire [   DL-1:0] clean = clean_q;
  (* keep *) wire [   KW-1:0] key = line_q[(DL-1)*KW+:KW];  // the last stage's key
  // The results are f(key) here: a clean stage, after a good reload of the key's L and H.
  (* keep *) wire ok = (RELOAD == 0) || (clean_q[DL-1] && gen_ok && gen == key[2*A+:4*A]);

  (* anyseq *) wire signed [COS_W+1:0] any_nl, any_nh;
  assign nl_o = any_nl;
  assign nh_o = any_nh;
endmodule

// UNIT 0: eq. (7), no reload.
module polardot_shader_dot7 #(
    parameter integer ANGLE_W    = 12,
    parameter integer COS_W      = 12,
    parameter         PROM_FILE  = "",
    parameter integer MUL_CHUNKS = 3
) (
    input  wire                      clk_i,
    input  wire                      rst_ni,
    input  wire                      en_i,
    input  wire                      load_i,
    output wire                      busy_o,
    input  wire        [ANGLE_W-1:0] alpha_i,
    input  wire        [ANGLE_W-1:0] beta_i,
    input  wire        [ANGLE_W-1:0] alpha_l_i,
    input  wire        [ANGLE_W-1:0] beta_l_i,
    input  wire        [ANGLE_W-1:0] alpha_h_i,
    input  wire        [ANGLE_W-1:0] beta_h_i,
    output wire signed [  COS_W+1:0] nl_o,
    output wire signed [  COS_W+1:0] nh_o
);
  polardot_shader_dot_free #(
      .ANGLE_W(ANGLE_W),
      .COS_W  (COS_W),
      .RELOAD (0)
  ) u_free (
      .clk_i(clk_i), .rst_ni(rst_ni), .en_i(en_i), .load_i(load_i), .busy_o(busy_o),
      .alpha_i(alpha_i), .beta_i(beta_i), .alpha_l_i(alpha_l_i), .beta_l_i(beta_l_i),
      .alpha_h_i(alpha_h_i), .beta_h_i(beta_h_i), .nl_o(nl_o), .nh_o(nh_o)
  );
endmodule

// UNIT 1: Ikedo's form, its J RAMs reloaded in 2^(ANGLE_W-2) + 7 clocks.
module polardot_shader_dot_ikedo #(
    parameter integer ANGLE_W    = 12,
    parameter integer COS_W      = 12,
    parameter         PROM_FILE  = "",
    parameter integer MUL_CHUNKS = 3
) (
    input  wire                      clk_i,
    input  wire                      rst_ni,
    input  wire                      en_i,
    input  wire                      load_i,
    output wire                      busy_o,
    input  wire        [ANGLE_W-1:0] alpha_i,
    input  wire        [ANGLE_W-1:0] beta_i,
    input  wire        [ANGLE_W-1:0] alpha_l_i,
    input  wire        [ANGLE_W-1:0] beta_l_i,
    input  wire        [ANGLE_W-1:0] alpha_h_i,
    input  wire        [ANGLE_W-1:0] beta_h_i,
    output wire signed [  COS_W+1:0] nl_o,
    output wire signed [  COS_W+1:0] nh_o
);
  polardot_shader_dot_free #(
      .ANGLE_W(ANGLE_W),
      .COS_W  (COS_W),
      .RELOAD ((1 << (ANGLE_W - 2)) + 7)
  ) u_free (
      .clk_i(clk_i), .rst_ni(rst_ni), .en_i(en_i), .load_i(load_i), .busy_o(busy_o),
      .alpha_i(alpha_i), .beta_i(beta_i), .alpha_l_i(alpha_l_i), .beta_l_i(beta_l_i),
      .alpha_h_i(alpha_h_i), .beta_h_i(beta_h_i), .nl_o(nl_o), .nh_o(nh_o)
  );
endmodule

// UNIT 2: the Cartesian (1), L's and H's components loaded in 5 clocks.
module polardot_shader_dot_cart #(
    parameter integer ANGLE_W    = 12,
    parameter integer COS_W      = 12,
    parameter integer PIXEL_LH   = 0,
    parameter         PROM_FILE  = "",
    parameter integer MUL_CHUNKS = 3
) (
    input  wire                      clk_i,
    input  wire                      rst_ni,
    input  wire                      en_i,
    input  wire                      load_i,
    output wire                      busy_o,
    input  wire        [ANGLE_W-1:0] alpha_i,
    input  wire        [ANGLE_W-1:0] beta_i,
    input  wire        [ANGLE_W-1:0] alpha_l_i,
    input  wire        [ANGLE_W-1:0] beta_l_i,
    input  wire        [ANGLE_W-1:0] alpha_h_i,
    input  wire        [ANGLE_W-1:0] beta_h_i,
    output wire signed [  COS_W+1:0] nl_o,
    output wire signed [  COS_W+1:0] nh_o
);
  polardot_shader_dot_free #(
      .ANGLE_W(ANGLE_W),
      .COS_W  (COS_W),
      .RELOAD ((PIXEL_LH != 0) ? 0 : 5)
  ) u_free (
      .clk_i(clk_i), .rst_ni(rst_ni), .en_i(en_i), .load_i(load_i), .busy_o(busy_o),
      .alpha_i(alpha_i), .beta_i(beta_i), .alpha_l_i(alpha_l_i), .beta_l_i(beta_l_i),
      .alpha_h_i(alpha_h_i), .beta_h_i(beta_h_i), .nl_o(nl_o), .nh_o(nh_o)
  );
endmodule
`default_nettype wire
