// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_shader_unit_formal: the lemmas the shader's proof takes of its
// reloading units, on the real units: rtl/polardot_shader_dot_ikedo.v
// (UNIT 1) and rtl/polardot_shader_dot_cart.v (UNIT 2, PIXEL_LH = 0), with
// free PROM1 tables and products (formal/polardot_rom_free.v,
// formal/polardot_mul_free.v) and free J RAM contents
// (formal/polardot_ram_free.v); formal/prove_shader.py builds and runs it
// (its "unit" jobs; docs/verification.md, "The shader").
//
// Properties (CHECK = "all" both with the invariants, for the proof;
// "props" both; "<name>" one; "covers" or "cover_<name>" the covers, each
// asserted never reached, which must FAIL):
//   busy     busy_o is formal/polardot_shader_reload.v's on every clock:
//            high in reset and RELOAD clocks after it, RELOAD clocks from
//            the clock after each load_i (restarted by a load_i while busy)
//   frozen   what the unit loads (UNIT 1: both J RAMs and cX_L, cX_H;
//            UNIT 2: L's and H's components) changes only on the edge that
//            ends a busy clock: outside a reload it holds
// Environment: a reset in the first clock; en_i, load_i, every angle and
// the reset free on every clock.
module polardot_shader_unit_formal #(
    parameter integer UNIT    = 1,
    parameter integer ANGLE_W = 4,
    parameter integer COS_W   = 8,
    parameter         CHECK   = "all"
) (
    input wire               clk,
    input wire               rst_n,
    input wire               en,
    input wire               load,
    input wire [ANGLE_W-1:0] alpha,
    input wire [ANGLE_W-1:0] beta,
    input wire [ANGLE_W-1:0] alpha_l,
    input wire [ANGLE_W-1:0] beta_l,
    input wire [ANGLE_W-1:0] alpha_h,
    input wire [ANGLE_W-1:0] beta_h
);
  localparam integer A = ANGLE_W;
  localparam integer C = COS_W;
  localparam integer RELOAD = (UNIT == 1) ? (1 << (A - 2)) + 7 : 5;
  localparam integer NW = $clog2(RELOAD);
  // What the unit loads: UNIT 1 two J RAMs of 2^(A-2) words and two cX, C+1
  // bits each; UNIT 2 two vectors' {z, y, x}, C+1 bits each.
  localparam integer LW = (UNIT == 1) ? 2 * ((1 << (A - 2)) + 1) * (C + 1) : 6 * (C + 1);
  localparam ALL = (CHECK == "all");
  localparam PROPS = ALL || (CHECK == "props");
  localparam COVERS = (CHECK == "covers");

  wire busy;
  wire signed [C+1:0] nl, nh;
  generate
    if (UNIT == 1) begin : g_ikedo
      polardot_shader_dot_ikedo #(
          .ANGLE_W(ANGLE_W), .COS_W(COS_W), .PROM_FILE("(free: formal/polardot_rom_free.v)")
      ) dut (
          .clk_i(clk), .rst_ni(rst_n), .en_i(en), .load_i(load), .busy_o(busy),
          .alpha_i(alpha), .beta_i(beta), .alpha_l_i(alpha_l), .beta_l_i(beta_l),
          .alpha_h_i(alpha_h), .beta_h_i(beta_h), .nl_o(nl), .nh_o(nh));
    end else begin : g_cart
      polardot_shader_dot_cart #(
          .ANGLE_W(ANGLE_W), .COS_W(COS_W), .PIXEL_LH(0),
          .PROM_FILE("(free: formal/polardot_rom_free.v)")
      ) dut (
          .clk_i(clk), .rst_ni(rst_n), .en_i(en), .load_i(load), .busy_o(busy),
          .alpha_i(alpha), .beta_i(beta), .alpha_l_i(alpha_l), .beta_l_i(beta_l),
          .alpha_h_i(alpha_h), .beta_h_i(beta_h), .nl_o(nl), .nh_o(nh));
    end
  endgenerate

  wire          spec_busy;
  wire [NW-1:0] spec_n;
  polardot_shader_reload #(
      .RELOAD(RELOAD),
      .NW    (NW)
  ) u_spec (
      .clk_i (clk),
      .rst_ni(rst_n),
      .load_i(load),
      .busy_o(spec_busy),
      .n_o   (spec_n)
  );

  // Probes, connected by formal/prove_shader.py after flatten.
  (* keep *) wire [LW-1:0] p_loaded;  // what the unit loads (see LW)
  (* keep *) wire [ A-1:0] p_n;  // UNIT 1: n_q (the reload's clock); UNIT 2: free
  (* keep *) wire [   4:0] p_ph;  // UNIT 2: ph_q (one-hot, the reload's clock); UNIT 1: 0

  reg past_valid = 1'b0;
  always @(posedge clk) past_valid <= 1'b1;
  always @(*) begin
    if (!past_valid) assume (!rst_n);
  end

  always @(posedge clk) begin
    if ((PROPS || CHECK == "busy") && past_valid) begin
      busy_same : assert (busy == spec_busy);
    end
    if ((PROPS || CHECK == "frozen") && past_valid && !$past(busy)) begin
      frozen : assert (p_loaded == $past(p_loaded));
    end
  end
  // Covers: each must be reached.
  reg restarted = 1'b0;  // a load came while a reload ran
  reg [LW-1:0] snap;  // what was loaded when the last reload began
  always @(posedge clk) begin
    if (!rst_n) restarted <= 1'b0;
    else if (load && busy) restarted <= 1'b1;
    if (busy && spec_n == 0) snap <= p_loaded;
  end
  always @(posedge clk) begin
    if (COVERS || CHECK == "cover_busy") begin  // a restarted reload ends
      c_busy : assert (!(past_valid && rst_n && $past(busy) && !busy && restarted));
    end
    if (COVERS || CHECK == "cover_frozen") begin  // a load's reload changed what was loaded, which now holds
      c_frozen : assert (!(past_valid && rst_n && !busy && $past(!busy) && p_loaded != snap &&
                           restarted));
    end
  end
  // Stage invariants (the proof only): the real sequencer's clock is the spec's.
  always @(posedge clk) begin
    if (ALL && past_valid && rst_n) begin
      inv_spec : assert (spec_busy ? spec_n <= RELOAD - 1 : spec_n == RELOAD);
      if (UNIT == 1) inv_n : assert (p_n == spec_n);
      else inv_ph : assert (busy ? p_ph == (5'd1 << spec_n) : p_ph == 5'd0);
    end
  end
endmodule
`default_nettype wire
