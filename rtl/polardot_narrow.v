// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_narrow: a signed number rounded half up to DROP fewer fraction
// bits, floor(d / 2^DROP + 1/2): an arithmetic shift after adding half of
// the new LSB.  DROP = 0 passes the number through.  The cost study's (2)
// and (3) narrow cos aN cos aL with it before they multiply it again
// (polardot_combine_kim, polardot_combine_ikedo: KEEP).
//
//   d_i --> + 2^(DROP-1) --> >>> DROP --> q_o
//
// Parameters
//   IN_W   width of d_i                        [1, 128]
//   DROP   fraction bits rounded away          [0, IN_W - 1]
//   (ranges: rtl/polardot_check.v, WIDTH of each of three checks)
//
// Ports
//   d_i    IN_W bits signed, x 2^-F
//   q_o    IN_W - DROP bits signed, x 2^-(F - DROP); the caller's range
//          keeps the rounded value inside it (|d_i| well below 2^(IN_W-1))
module polardot_narrow #(
    parameter integer IN_W = 26,
    parameter integer DROP = 0
) (
    input  wire signed [     IN_W-1:0] d_i,
    output wire signed [IN_W-DROP-1:0] q_o
);

  // Parameter ranges (rtl/polardot_check.v): IN_W in [1, 128], and DROP in
  // [0, IN_W - 1] as the widths DROP + 1 and IN_W - DROP in [1, 128].
  polardot_check #(
      .MODULE("polardot_narrow"),
      .WIDTH (IN_W)
  ) u_check ();
  polardot_check #(
      .MODULE("polardot_narrow (DROP + 1)"),
      .WIDTH (DROP + 1)
  ) u_check_drop ();
  polardot_check #(
      .MODULE("polardot_narrow (IN_W - DROP)"),
      .WIDTH (IN_W - DROP)
  ) u_check_out ();

  generate
    if (DROP <= 0) begin : g_exact
      assign q_o = d_i;  // IN_W bits, x 2^-F
    end else begin : g_round
      localparam [IN_W:0] HALF = {{IN_W{1'b0}}, 1'b1} << (DROP - 1);  // 2^(DROP - 1): 1/2 of the new LSB
      wire signed [IN_W:0] sum = $signed({d_i[IN_W-1], d_i}) + $signed(HALF);  // IN_W + 1 bits, x 2^-F
      assign q_o = sum[IN_W-1:DROP];  // IN_W - DROP bits, x 2^-(F - DROP) (arithmetic shift)
      wire unused_ok = &{1'b0, sum[IN_W], sum[DROP-1:0]};
    end
  endgenerate

endmodule
`default_nettype wire
