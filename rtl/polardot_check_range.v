// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_check_range: one parameter's supported range, checked at
// elaboration; out of range, it stops elaboration with a message naming the
// module, the parameter, its value and the range (Verilator and Yosys stop
// at elaboration, Icarus at time 0).  The board's modules (polardot_board
// and its UART and frame units) check each of their parameters with one
// instance of it.  The blocks keep rtl/polardot_check.v and
// rtl/polardot_check_axis.v, whose instance names the synthesis figures of
// docs/hardware.md were made with.
//
// Parameters
//   MODULE  name of the instantiating module, for the message
//   NAME    the parameter's name
//   VALUE   its value
//   MIN     the smallest supported value
//   MAX     the largest supported value
module polardot_check_range #(
    parameter         MODULE = "polardot_board",
    parameter         NAME   = "VALUE",
    parameter integer VALUE  = 0,
    parameter integer MIN    = 0,
    parameter integer MAX    = 0
) ();

  generate
    if (VALUE < MIN || VALUE > MAX) begin : g_bad
`ifdef SYNTHESIS
      $error({"polardot: ", NAME, " is outside its supported range (rtl/polardot_check_range.v)"});
`elsif VERILATOR
      $error("%0s: %0s = %0d is outside its supported range [%0d, %0d]", MODULE, NAME, VALUE,
             MIN, MAX);
`else
      initial
        $fatal(1, "%0s: %0s = %0d is outside its supported range [%0d, %0d]", MODULE, NAME, VALUE,
               MIN, MAX);
`endif
    end
  endgenerate

endmodule
`default_nettype wire
