// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_check_file: a table-file parameter that must not be empty,
// checked at elaboration where the parameter lives; empty, it stops
// elaboration with a message naming the module, the parameter and what the
// file should hold (Verilator and Yosys at elaboration, Icarus at time 0).
// The shader's modules check their BUMP_FILE and SPEC_FILE with it.
//
// Parameters
//   MODULE  name of the instantiating module, for the message
//   NAME    the parameter's name
//   FILE    its value: an absolute path
//   HINT    what the file holds and which tool writes it, for the message
module polardot_check_file #(
    parameter MODULE = "polardot_shader",
    parameter NAME   = "FILE",
    parameter FILE   = "",
    parameter HINT   = "a $readmemh table"
) ();

  generate
    if (FILE == "") begin : g_empty
`ifdef SYNTHESIS
      $error({"polardot: ", NAME, " is empty; give the absolute path of ", HINT});
`elsif VERILATOR
      $error("%0s: %0s is empty; give the absolute path of %0s", MODULE, NAME, HINT);
`else
      initial $fatal(1, "%0s: %0s is empty; give the absolute path of %0s", MODULE, NAME, HINT);
`endif
    end
  endgenerate

endmodule
`default_nettype wire
