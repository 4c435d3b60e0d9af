// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_cos: the cosine unit.  One quarter-wave ROM (PROM1 of Fig. 2)
// plus the quadrant fold, with a one-clock synchronous read.
//
// An angle code a of ANGLE_W bits means 2*pi*a / 2^ANGLE_W.  Split it into
// the quadrant q = a[ANGLE_W-1:ANGLE_W-2] and the remainder r (ANGLE_W-2
// bits), Q = 2^(ANGLE_W-2).  The ROM holds T[r] = cos(2*pi*r / 2^ANGLE_W)
// for r in [0, Q), COS_W bits, x 2^-COS_W (cos 0 saturated to 2^COS_W - 1).
//
//   q  magnitude              sign
//   0  T[r]                   +
//   1  r == 0 ? 0 : T[Q - r]  -
//   2  T[r]                   -
//   3  r == 0 ? 0 : T[Q - r]  +
//
//             angle_i
//               |
//        +------+--------+
//        | fold: addr,   |         +-------+
//        | zero, neg     |--addr-->| u_rom |--mag_q--+
//        +------+--------+         +-------+         |
//               | zero, neg                          v
//               +------------> zero_q, neg_q ---> [force 0, negate] --> cos_o
//
// Parameters
//   ANGLE_W    angle code width
//   COS_W      ROM word width; cos_o is COS_W+1 bits signed
//   PROM_FILE  absolute path of the quarter-wave table (see polardot-prom)
//
// Ports
//   clk_i            1       clock
//   en_i             1       read enable: hold cos_o when low
//   angle_i    ANGLE_W       angle code, sampled on an enabled rising edge
//   cos_o      COS_W+1       signed cosine of the angle sampled last,
//                            x 2^-COS_W; valid one clock after the edge
module polardot_cos #(
    parameter integer ANGLE_W   = 12,
    parameter integer COS_W     = 12,
    parameter         PROM_FILE = ""
) (
    input  wire                    clk_i,
    input  wire                    en_i,
    input  wire       [ANGLE_W-1:0] angle_i,
    output wire signed [  COS_W:0] cos_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE   ("polardot_cos"),
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .PROM_FILE(PROM_FILE)
  ) u_check ();

  // Clamped at 1 so that a rejected ANGLE_W of 2 still elaborates far enough
  // for every tool to print u_check's message (Icarus stops at a reversed
  // part select first).
  localparam integer ADDR_W = (ANGLE_W > 2) ? ANGLE_W - 2 : 1;

  wire [       1:0] quad = angle_i[ANGLE_W-1:ANGLE_W-2];  // 2 bits, quarter turns
  wire [ADDR_W-1:0] rem = angle_i[ADDR_W-1:0];  // ADDR_W bits, x 2*pi/2^ANGLE_W
  wire [ADDR_W-1:0] addr = quad[0] ? (~rem + 1'b1) : rem;  // ADDR_W bits, (Q - r) mod Q
  wire              zero_d = quad[0] && (rem == {ADDR_W{1'b0}});  // cos of a quarter turn is 0
  wire              neg_d = quad[1] ^ quad[0];  // second and third quadrant

  reg zero_q, neg_q;
  always @(posedge clk_i) begin
    if (en_i) begin
      zero_q <= zero_d;
      neg_q  <= neg_d;
    end
  end

  wire [COS_W-1:0] mag_q;  // COS_W bits, x 2^-COS_W, unsigned
  polardot_rom #(
      .WIDTH   (COS_W),
      .ADDR_W  (ADDR_W),
      .MEM_FILE(PROM_FILE)
  ) u_rom (
      .clk_i (clk_i),
      .en_i  (en_i),
      .addr_i(addr),
      .data_o(mag_q)
  );

  wire signed [COS_W:0] mag = zero_q ? {(COS_W + 1) {1'b0}} : {1'b0, mag_q};  // COS_W+1 bits, x 2^-COS_W
  assign cos_o = neg_q ? -mag : mag;  // COS_W+1 bits signed, x 2^-COS_W

endmodule
`default_nettype wire
