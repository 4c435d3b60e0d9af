// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_rom (formal stand-in): rtl/polardot_rom.v's ports and read
// register, with any word on every read, so that a proof with it holds for
// every table.  It keeps what it read (addr_q) and whether it has read at
// all (rd_q); formal/polardot_formal.sv reads both and assumes only that
// the table is a table: the same address gives the same word
// (docs/verification.md, "Formal proofs").  Formal runs only: simulation
// and synthesis use the real ROM.
//
// Parameters and ports: as rtl/polardot_rom.v (MEM_FILE is not read).
module polardot_rom #(
    parameter integer WIDTH    = 12,
    parameter integer ADDR_W   = 10,
    parameter         MEM_FILE = ""
) (
    input  wire              clk_i,
    input  wire              en_i,
    input  wire [ADDR_W-1:0] addr_i,
    output reg  [ WIDTH-1:0] data_o
);
  (* anyseq *) wire [WIDTH-1:0] any_word;
  (* keep *) reg              rd_q;  // a read has happened: data_o is the word at addr_q
  (* keep *) reg [ADDR_W-1:0] addr_q;  // ADDR_W bits: the address data_o was read from
  initial rd_q = 1'b0;
  always @(posedge clk_i) begin
    if (en_i) begin
      data_o <= any_word;
      addr_q <= addr_i;
      rd_q   <= 1'b1;
    end
  end
endmodule
`default_nettype wire
