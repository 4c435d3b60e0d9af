// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// SB_IO for simulation and lint only: the iCE40 I/O cell as an output, the
// three output modes the board tops use (PIN_TYPE[5:4] = 01, the output
// always enabled).  Real hardware uses the primitive; Yosys and nextpnr
// know it, so this file is never synthesized.
//
//   PIN_TYPE[5:2] = 0110  plain output: the pin is D_OUT_0
//                   0101  registered: D_OUT_0 taken at OUTPUT_CLK's rising edge
//                   0100  DDR: D_OUT_0 taken at the rising edge is on the pin
//                         while OUTPUT_CLK is high, D_OUT_1 taken at the
//                         falling edge while it is low
// CLOCK_ENABLE low holds the registers.  Any other PIN_TYPE stops the
// simulation at elaboration (Verilator) or time 0 (Icarus).
//
// Parameters
//   PIN_TYPE   the cell's mode, as the primitive's
//
// Ports (those of the primitive the tops connect)
//   PACKAGE_PIN    1   the pin
//   OUTPUT_CLK     1   the output registers' clock
//   CLOCK_ENABLE   1   the registers load (high)
//   D_OUT_0        1   the data (rising edge)
//   D_OUT_1        1   the data of the falling edge (DDR)
module SB_IO #(
    parameter [5:0] PIN_TYPE = 6'b011000
) (
    output wire PACKAGE_PIN,
    input  wire OUTPUT_CLK,
    input  wire CLOCK_ENABLE,
    input  wire D_OUT_0,
    input  wire D_OUT_1
);

  reg rise_q = 1'b0, fall_q = 1'b0;
  always @(posedge OUTPUT_CLK) begin
    if (CLOCK_ENABLE) rise_q <= D_OUT_0;
  end
  always @(negedge OUTPUT_CLK) begin
    if (CLOCK_ENABLE) fall_q <= D_OUT_1;
  end

  generate
    if (PIN_TYPE[5:2] == 4'b0110) begin : g_plain
      assign PACKAGE_PIN = D_OUT_0;
    end else if (PIN_TYPE[5:2] == 4'b0101) begin : g_registered
      assign PACKAGE_PIN = rise_q;
    end else if (PIN_TYPE[5:2] == 4'b0100) begin : g_ddr
      assign PACKAGE_PIN = OUTPUT_CLK ? rise_q : fall_q;
    end else begin : g_other
`ifdef VERILATOR
      $error("SB_IO (sim/board): PIN_TYPE %b is not modelled", PIN_TYPE);
`else
      initial $fatal(1, "SB_IO (sim/board): PIN_TYPE %b is not modelled", PIN_TYPE);
`endif
      assign PACKAGE_PIN = 1'b0;
    end
  endgenerate

  // PIN_TYPE[1:0] sets the input side, which no top uses; each mode reads
  // one of the registers or none.
  wire unused_ok = &{1'b0, PIN_TYPE[1:0], rise_q, fall_q};

endmodule
`default_nettype wire
