// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_shader_reload (formal only): the reload sequencer that the
// headers of rtl/polardot_shader_dot_ikedo.v (UNIT 1, RELOAD = 2^(ANGLE_W-2)
// + 7) and rtl/polardot_shader_dot_cart.v (UNIT 2, RELOAD = 5) promise,
// written from their text: busy_o is high in reset and for RELOAD clocks
// after it, and for RELOAD clocks from the clock after a load_i; a load_i
// while busy restarts it; n_o counts the clocks of the reload from 0.  The
// stand-ins of formal/polardot_shader_dot_free.v take it as the units'
// busy_o; formal/polardot_shader_unit_formal.sv proves the real units'
// busy_o equal to it on every clock (formal/prove_shader.py, "unit" jobs).
module polardot_shader_reload #(
    parameter integer RELOAD = 5,
    parameter integer NW     = 3  // n_o's bits: RELOAD - 1 fits
) (
    input  wire          clk_i,
    input  wire          rst_ni,
    input  wire          load_i,
    output wire          busy_o,
    output wire [NW-1:0] n_o
);
  reg          busy_q;
  reg [NW-1:0] n_q;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q <= 1'b1;
      n_q    <= {NW{1'b0}};
    end else if (load_i) begin
      busy_q <= 1'b1;
      n_q    <= {NW{1'b0}};
    end else if (busy_q) begin
      n_q <= n_q + 1'b1;
      if (n_q == RELOAD - 1) busy_q <= 1'b0;
    end
  end
  assign busy_o = busy_q;
  assign n_o    = n_q;
endmodule
`default_nettype wire
