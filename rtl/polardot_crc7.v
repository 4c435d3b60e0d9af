// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_crc7: one byte into a CRC-7 (polynomial x^7 + x^3 + 1, 0x09,
// most significant bit first; CRC-7/MMC), combinational.  The UART frames'
// check byte (docs/formats.md, "The UART frames"): start from 0, feed every
// byte of the frame before the check byte, all 8 bits.
//
// Ports
//   crc_i   7   the CRC so far
//   byte_i  8   the next byte
//   crc_o   7   the CRC with byte_i
module polardot_crc7 (
    input  wire [6:0] crc_i,
    input  wire [7:0] byte_i,
    output reg  [6:0] crc_o
);

  localparam [6:0] Poly = 7'h09;  // x^3 + 1; the x^7 term is the bit shifted out

  integer i;
  reg     feedback;
  always @* begin
    crc_o = crc_i;
    for (i = 7; i >= 0; i = i - 1) begin
      feedback = crc_o[6] ^ byte_i[i];
      crc_o    = {crc_o[5:0], 1'b0} ^ (feedback ? Poly : 7'd0);
    end
  end

endmodule
`default_nettype wire
