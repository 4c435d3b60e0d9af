// SPDX-License-Identifier: Apache-2.0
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
//             must not be empty (rtl/polardot_check.v)
//
// Simulation-only plusarg (not seen by synthesis, which defines SYNTHESIS)
//   +polardot_prom=<absolute path>  loads that file instead of MEM_FILE, so a
//             simulator can find the table wherever the build was moved.  A
//             model holds one table, so one plusarg serves every copy.
//   Before loading, the chosen file is opened with $fopen; if that fails the
//   simulation stops with $fatal naming the file (MEM_FILE: run `make prom`
//   to regenerate the tables; plusarg: the path given is wrong).  Yosys
//   stops by itself when $readmemh cannot open MEM_FILE.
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

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE   ("polardot_rom"),
      .WIDTH    (WIDTH),
      .ADDR_W   (ADDR_W),
      .PROM_FILE(MEM_FILE),
      .PROM_NAME("MEM_FILE")
  ) u_check ();

  reg [WIDTH-1:0] mem[0:(1<<ADDR_W)-1];

`ifdef SYNTHESIS
  initial begin
    if (MEM_FILE != "") $readmemh(MEM_FILE, mem);
  end
`else
  // Path given by the plusarg: 1024 characters, 8 bits each (Verilog-2005
  // has no string type; the text sits right-aligned, NUL-padded on the left).
  localparam integer PathBits = 8 * 1024;
  // A table that cannot be opened stops the simulation.  Verilator: the
  // message, then $stop, which aborts the run; not $fatal, which would give
  // every model VerilatedScope objects, and those hang in their destructors
  // when two models live in one process (Verilator 5.006).  Elsewhere
  // (Icarus): $fatal, exit status 1.
`ifdef VERILATOR
`define POLARDOT_ROM_STOP(text, path) begin $display(text, path); $stop; end
`else
`define POLARDOT_ROM_STOP(text, path) $fatal(1, text, path);
`endif
  reg     [PathBits-1:0] prom_path;
  integer                prom_fd;
  initial begin
    if ($value$plusargs("polardot_prom=%s", prom_path)) begin
      prom_fd = $fopen(prom_path, "r");
      if (prom_fd == 0)
        `POLARDOT_ROM_STOP("polardot_rom: cannot open the PROM table '%0s' given by +polardot_prom=; the path is wrong",
                           prom_path)
      $fclose(prom_fd);
      $readmemh(prom_path, mem);
    end else begin
      prom_fd = $fopen(MEM_FILE, "r");
      if (prom_fd == 0)
        `POLARDOT_ROM_STOP("polardot_rom: cannot open the PROM table '%0s' (MEM_FILE); `make prom` regenerates the tables",
                           MEM_FILE)
      $fclose(prom_fd);
      $readmemh(MEM_FILE, mem);
    end
  end
`undef POLARDOT_ROM_STOP
`endif

  always @(posedge clk_i) begin
    if (en_i) data_o <= mem[addr_i];
  end

endmodule
`default_nettype wire
