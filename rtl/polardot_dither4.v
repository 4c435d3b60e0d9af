// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_dither4: one channel's 8-bit level to 4 bits by the 4 x 4
// ordered (Bayer) dither of docs/formats.md ("Dithering to 4 bits a
// channel"), combinational:
//
//   q = (15 c + 16 D[y mod 4][x mod 4] + 15) >> 8,   0..15
//
//   D = [[ 0,  8,  2, 10],
//        [12,  4, 14,  6],
//        [ 3, 11,  1,  9],
//        [15,  7, 13,  5]]
//
// 15 c + 16 D + 15 <= 15 * 255 + 16 * 15 + 15 = 4080: 12 bits, no carry lost.
// A level of 0 gives 0 everywhere and 255 gives 15 everywhere.
//
// Ports
//   level_i   8   the level c
//   x_i       2   x mod 4 of its pixel
//   y_i       2   y mod 4
//   q_o       4   the dithered level
module polardot_dither4 (
    input  wire [7:0] level_i,
    input  wire [1:0] x_i,
    input  wire [1:0] y_i,
    output wire [3:0] q_o
);

  // D[y][x], 4 bits.
  reg [3:0] d;
  always @* begin
    case ({y_i, x_i})
      4'b00_00: d = 4'd0;
      4'b00_01: d = 4'd8;
      4'b00_10: d = 4'd2;
      4'b00_11: d = 4'd10;
      4'b01_00: d = 4'd12;
      4'b01_01: d = 4'd4;
      4'b01_10: d = 4'd14;
      4'b01_11: d = 4'd6;
      4'b10_00: d = 4'd3;
      4'b10_01: d = 4'd11;
      4'b10_10: d = 4'd1;
      4'b10_11: d = 4'd9;
      4'b11_00: d = 4'd15;
      4'b11_01: d = 4'd7;
      4'b11_10: d = 4'd13;
      default:  d = 4'd5;
    endcase
  end

  wire [11:0] c15 = {level_i, 4'd0} - {4'd0, level_i};  // 15 c = 16 c - c: 12 bits, <= 3825
  wire [11:0] sum = c15 + {4'd0, d, 4'd15};  // + 16 D + 15: 12 bits, <= 4080
  assign q_o = sum[11:8];  // >> 8: 4 bits, 0..15

  wire unused_ok = &{1'b0, sum[7:0]};  // the bits >> 8 drops

endmodule
`default_nettype wire
