// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_rom_free: a formal-only stand-in for rtl/polardot_rom.v with the
// same ports and register: the word read is any value (a free input at
// each enabled edge), so a proof with it holds for every table.  Used by
// formal/prove.sh only; simulation and synthesis use the real ROM.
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
  wire unused_ok = &{1'b0, addr_i};
  always @(posedge clk_i) begin
    if (en_i) data_o <= any_word;
  end
endmodule
`default_nettype wire
