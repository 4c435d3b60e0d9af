// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// dsp_timing_probe: the smallest design whose critical path runs through a
// combinational SB_MAC16, for the test of scripts/dsp_timing.py
// (synth/CMakeLists.txt, report.dsp_timing_probe).  Two 16-bit registers
// feed a 16 x 16 multiply (one SB_MAC16 under synth_ice40 -dsp, no DSP
// register: the operands are kept out of it), whose 32-bit product is
// masked in LUTs (so the DSP's output register cannot take it) into a
// register, XOR-reduced to one pin.  Serial in, one pin out: fits sg48.
//
// Ports:
//   clk_i  clock
//   sdi_i  serial data into a 48-bit shift register (operands and mask)
//   sdo_o  XOR of the registered masked product
module dsp_timing_probe (
    input  wire clk_i,
    input  wire sdi_i,
    output reg  sdo_o
);
  reg [47:0] shift_q;  // 48 bits, serial in
  (* keep *) reg [15:0] a_q;  // 16 bits unsigned, kept out of the DSP
  (* keep *) reg [15:0] b_q;  // 16 bits unsigned, kept out of the DSP
  (* keep *) reg [15:0] mask_q;  // 16 bits
  reg [31:0] p_q;  // 32 bits: the masked product

  always @(posedge clk_i) begin
    shift_q <= {shift_q[46:0], sdi_i};
    a_q <= shift_q[15:0];
    b_q <= shift_q[31:16];
    mask_q <= shift_q[47:32];
    p_q <= (a_q * b_q) & {mask_q, mask_q};  // 32 bits: product through SB_MAC16, AND in LUTs
    sdo_o <= ^p_q;
  end
endmodule
`default_nettype wire
