// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// SB_PLL40_CORE for simulation only: the PLL bypassed.  The reference clock
// passes straight to both outputs and LOCK is high, so a simulated board
// top runs at one clock per reference clock; the cycle-based simulations
// (sim/board/, tb/board/) count in clocks, and a board's CLK_HZ only sets
// its UART's clocks per bit.  Real hardware uses the iCE40 primitive.
//
// Parameters: those of the primitive the tops set (their values are not used)
// Ports: those of the primitive the tops connect
module SB_PLL40_CORE #(
    parameter         FEEDBACK_PATH = "SIMPLE",
    parameter [3:0]   DIVR          = 4'd0,
    parameter [6:0]   DIVF          = 7'd0,
    parameter [2:0]   DIVQ          = 3'd0,
    parameter [2:0]   FILTER_RANGE  = 3'd0
) (
    input  wire REFERENCECLK,
    output wire PLLOUTCORE,
    output wire PLLOUTGLOBAL,
    output wire LOCK,
    input  wire RESETB,
    input  wire BYPASS
);
  wire unused_ok = &{1'b0, RESETB, BYPASS};
  assign PLLOUTCORE   = REFERENCECLK;
  assign PLLOUTGLOBAL = REFERENCECLK;
  assign LOCK         = 1'b1;
endmodule
`default_nettype wire
