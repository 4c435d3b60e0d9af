// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_ram: a simple dual-port RAM, one write port and one synchronous
// read port on one clock, optionally loaded by $readmemh.  The shape
// (registered read with an enable, no reset, a separate write address) is
// what Yosys maps onto iCE40 SB_RAM40_4K.  The shader keeps its specular
// table (written over AXI4-Lite), its bump table (never written: a ROM) and
// UNIT 1's light-dependent RAMs in it.
//
// A read and a write of the same address in one clock read the old word.
//
// Parameters
//   WIDTH     word width, [1, 64]
//   ADDR_W    address width, [1, 16]; the RAM holds 2^ADDR_W words
//   MEM_FILE  absolute path of the $readmemh contents ("": not loaded)
//   PLUSARG   simulation only: the name of a plusarg, +<PLUSARG>=<path>,
//             that loads another file instead ("": none); a file that cannot
//             be opened stops the simulation naming it
//
// Ports
//   clk_i               1       clock
//   we_i                1       write enable
//   waddr_i        ADDR_W       write address
//   wdata_i         WIDTH       word written
//   re_i                1       read enable: rdata_o updates only when high
//   raddr_i        ADDR_W       read address
//   rdata_o         WIDTH       word read at the last enabled edge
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

  polardot_check_range #(
      .MODULE("polardot_ram"),
      .NAME  ("WIDTH"),
      .VALUE (WIDTH),
      .MIN   (1),
      .MAX   (64)
  ) u_check_width ();
  polardot_check_range #(
      .MODULE("polardot_ram"),
      .NAME  ("ADDR_W"),
      .VALUE (ADDR_W),
      .MIN   (1),
      .MAX   (16)
  ) u_check_addr ();

  reg [WIDTH-1:0] mem[0:(1<<ADDR_W)-1];

`ifdef SYNTHESIS
  initial begin
    if (MEM_FILE != "") $readmemh(MEM_FILE, mem);
  end
`else
  // As polardot_rom: a plusarg's path is 1024 characters, right-aligned.
  // The plusarg is looked up only when PLUSARG names one (Icarus refuses a
  // format that begins with the empty string's NUL).  A file that cannot be
  // opened stops the simulation: Verilator prints and $stops, Icarus $fatal.
  localparam integer PathBits = 8 * 1024;
  integer                fd;
`ifdef VERILATOR
`define POLARDOT_RAM_STOP(file) begin $display("polardot_ram: cannot open the table '%0s'", file); $stop; end
`else
`define POLARDOT_RAM_STOP(file) $fatal(1, "polardot_ram: cannot open the table '%0s'", file);
`endif
`define POLARDOT_RAM_LOAD(file) \
  begin \
    fd = $fopen(file, "r"); \
    if (fd == 0) `POLARDOT_RAM_STOP(file) \
    else begin \
      $fclose(fd); \
      $readmemh(file, mem); \
    end \
  end
  generate
    if (PLUSARG != "") begin : g_load
      reg [PathBits-1:0] path;
      initial begin
        if ($value$plusargs({PLUSARG, "=%s"}, path)) `POLARDOT_RAM_LOAD(path)
        else if (MEM_FILE != "") `POLARDOT_RAM_LOAD(MEM_FILE)
      end
    end else begin : g_load
      initial begin
        if (MEM_FILE != "") `POLARDOT_RAM_LOAD(MEM_FILE)
      end
    end
  endgenerate
`undef POLARDOT_RAM_LOAD
`undef POLARDOT_RAM_STOP
`endif

  always @(posedge clk_i) begin
    if (we_i) mem[waddr_i] <= wdata_i;
  end
  always @(posedge clk_i) begin
    if (re_i) rdata_o <= mem[raddr_i];
  end

endmodule
`default_nettype wire
