// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_crc32: CRC-32/ISO-HDLC (the Ethernet and zlib CRC: polynomial
// 0x04C11DB7 reflected, 0xEDB88320; initial value 0xFFFFFFFF; final XOR
// 0xFFFFFFFF; "123456789" gives 0xCBF43926) over two bytes a clock, the
// video board's check of a frame (docs/formats.md, "The frame's check").
//
//   clear_i --> state_q = 0xFFFFFFFF
//   en_i, data_i --> state_q absorbs data_i[7:0], then data_i[15:8],
//                    each least significant bit first (the reflected CRC)
//   crc_o = ~state_q: the CRC of every byte absorbed since the last clear
//
// A clock with clear_i and en_i both high starts again with data_i: the
// state becomes that of the initial value with those two bytes absorbed,
// so the first pixel of a frame clears and feeds in one clock.  The
// sixteen steps of the shift register are unrolled into one XOR network.
//
// Ports
//   clk_i, rst_ni    1    clock, asynchronous reset (active low): as cleared
//   clear_i          1    start again from the initial value
//   en_i             1    absorb data_i this clock
//   data_i          16    {second byte, first byte}
//   crc_o           32    the CRC so far (final XOR applied)
module polardot_crc32 (
    input  wire        clk_i,
    input  wire        rst_ni,
    input  wire        clear_i,
    input  wire        en_i,
    input  wire [15:0] data_i,
    output wire [31:0] crc_o
);

  localparam [31:0] Poly = 32'hEDB88320;  // 0x04C11DB7, bit-reversed
  localparam [31:0] Init = 32'hFFFFFFFF;

  reg  [31:0] state_q;
  wire [31:0] base = clear_i ? Init : state_q;

  // The state after the 16 bits of data_i, data_i[0] first.
  reg  [31:0] next;
  integer     i;
  always @* begin
    next = base;
    for (i = 0; i < 16; i = i + 1) begin
      next = {1'b0, next[31:1]} ^ ((next[0] ^ data_i[i]) ? Poly : 32'd0);
    end
  end

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= Init;
    end else if (en_i) begin
      state_q <= next;
    end else if (clear_i) begin
      state_q <= Init;
    end
  end

  assign crc_o = ~state_q;

endmodule
`default_nettype wire
