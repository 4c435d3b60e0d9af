// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// tb_rom: polardot_rom loading its table, for tb/rtl/test_elaboration.cpp (Icarus,
// and Verilator --binary).  It reads words 0 and 1 of the table the ROM
// loaded (MEM_FILE, or the file of +polardot_prom=) and prints them:
//   tb_rom: word0 <hex> word1 <hex>
// A missing table stops the run in polardot_rom before anything is printed.
//
// Parameters
//   WIDTH, ADDR_W, MEM_FILE   as polardot_rom
module tb_rom #(
    parameter integer WIDTH    = 12,
    parameter integer ADDR_W   = 10,
    parameter         MEM_FILE = ""
);
  reg              clk = 1'b0;
  reg [ADDR_W-1:0] addr = {ADDR_W{1'b0}};
  wire [WIDTH-1:0] data;
  reg  [WIDTH-1:0] word0;

  polardot_rom #(
      .WIDTH   (WIDTH),
      .ADDR_W  (ADDR_W),
      .MEM_FILE(MEM_FILE)
  ) u_rom (
      .clk_i (clk),
      .en_i  (1'b1),
      .addr_i(addr),
      .data_o(data)
  );

  initial begin
    #1 clk = 1'b1;  // reads word 0
    #1 word0 = data;
    clk  = 1'b0;
    addr = {{(ADDR_W - 1) {1'b0}}, 1'b1};
    #1 clk = 1'b1;  // reads word 1
    #1 $display("tb_rom: word0 %h word1 %h", word0, data);
    $finish;
  end
endmodule
`default_nettype wire
