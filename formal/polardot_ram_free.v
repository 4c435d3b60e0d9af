// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_ram (formal stand-in): rtl/polardot_ram.v's ports and behaviour
// -- one write port, a read port registered on re_i, the old word on a read
// and write of one address in one clock -- with free contents at time 0
// instead of a table file, so that a proof with it holds for every bump and
// specular table (docs/verification.md, "The shader").  The real module
// cannot be used: Yosys removes a memory that is never written (the bump
// table) and reads it as undefined, which a proof would take as a new free
// word on every read.  The words are one flat register, `words`, so that
// formal/polardot_shader_formal.sv can view them (word k at
// [k*WIDTH +: WIDTH]).  Formal runs only: simulation and synthesis use the
// real RAM.
//
// Parameters and ports: as rtl/polardot_ram.v (MEM_FILE and PLUSARG are
// not read).
module polardot_ram #(
    parameter integer WIDTH    = 8,
    parameter integer ADDR_W   = 10,
    parameter         MEM_FILE = "",
    parameter         PLUSARG  = ""
) (
    input  wire              clk_i,
    input  wire              we_i,
    input  wire [ADDR_W-1:0] waddr_i,
    input  wire [ WIDTH-1:0] wdata_i,
    input  wire              re_i,
    input  wire [ADDR_W-1:0] raddr_i,
    output reg  [ WIDTH-1:0] rdata_o
);
  localparam integer N = 1 << ADDR_W;
  (* anyconst *) wire [WIDTH*N-1:0] init_words;  // the contents at time 0: any table
  reg              started = 1'b0;  // a clock has passed: mem_q holds the contents
  reg  [WIDTH*N-1:0] mem_q;
  (* keep *) wire [WIDTH*N-1:0] words = started ? mem_q : init_words;  // the contents now
  // One multiplexer and one decoder by words (an indexed part select would
  // become a barrel shifter of the whole contents, which is larger).
  reg [WIDTH-1:0] word_r;  // words[raddr_i]
  integer k;
  always @(*) begin
    word_r = {WIDTH{1'b0}};
    for (k = 0; k < N; k = k + 1) if (raddr_i == k) word_r = words[k*WIDTH+:WIDTH];
  end
  always @(posedge clk_i) begin
    started <= 1'b1;
    for (k = 0; k < N; k = k + 1)
      mem_q[k*WIDTH+:WIDTH] <= (we_i && waddr_i == k) ? wdata_i : words[k*WIDTH+:WIDTH];
    if (re_i) rdata_o <= word_r;
  end
endmodule
`default_nettype wire
