`default_nettype none
// polardot_rom: synchronous-read ROM, contents loaded by $readmemh.
//
// The read address is sampled on the rising edge of clk_i when en_i is high;
// data_o then holds mem[addr] until the next enabled edge.  The registered
// read with an enable and no reset is the shape Yosys maps onto iCE40
// SB_RAM40_4K block RAM (RCLKE = en_i).
//
// Parameters
//   WIDTH     word width in bits
//   ADDR_W    address width in bits; the ROM holds 2^ADDR_W words
//   MEM_FILE  absolute path of the $readmemh file (one hex word per line);
//             "" leaves the contents undefined (X in simulation)
//
// Ports
//   clk_i            1       clock
//   en_i             1       read enable: data_o updates only when high
//   addr_i      ADDR_W       word address
//   data_o       WIDTH       word read at the last enabled edge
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

  reg [WIDTH-1:0] mem[0:(1<<ADDR_W)-1];

  initial begin
    if (MEM_FILE != "") $readmemh(MEM_FILE, mem);
  end

  always @(posedge clk_i) begin
    if (en_i) data_o <= mem[addr_i];
  end

endmodule
`default_nettype wire
