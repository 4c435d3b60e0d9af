// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// cost_harness: a pin-light wrapper that fits any one dot-product block of
// the cost study into an iCE40 package for synth_ice40 and nextpnr
// (synth/cost.sh).  It is not a test bench: it only keeps every input and
// output of the block alive, so no logic of the block is optimised away, and
// starts and ends every path of the block at a register.  (Where a block's
// in_ready_o follows out_ready_i combinationally, that path runs from
// shift_q through the XOR tree to sdo_q and is timed with the block.)
//
//   sdi_i --> shift_q (IN_W bits, one per clock) --> block inputs
//             (angles or components, in_valid_i, out_ready_i)
//   block outputs (dot_o, out_valid_o, in_ready_o) --> XOR-reduce --> sdo_q --> sdo_o
//
// The block is chosen when the file is read, by macros:
//   POLARDOT_BLOCK         module name (default polardot_fig2)
//   POLARDOT_BLOCK_PARAMS  extra parameter overrides, appended after
//                          .PROM_FILE(PROM_FILE); each starts with a comma,
//                          e.g. ,.ONE_PROM(0),.STAGES(2),.MUL_CHUNKS(2)
//                          (default none)
//   CARTESIAN              the block has polardot_cart's ports (six COS_W+1
//                          bit components, only the COS_W parameter)
// e.g. read_verilog -DPOLARDOT_BLOCK=polardot_polar -DPOLARDOT_BLOCK_PARAMS=,.FORMULA(2),.ONE_PROM(1)
//
// The block instance carries keep_hierarchy, so `stat` before `flatten`
// counts the block and the harness apart (the harness adds IN_W + 1
// flip-flops and the LUTs of the XOR tree).
//
// Parameters
//   ANGLE_W    angle code width (polar blocks)
//   COS_W      cosine / component fraction bits
//   PROM_FILE  absolute path of PROM1's $readmemh file (polar blocks)
//
// Ports
//   clk_i    1   clock
//   rst_ni   1   asynchronous reset of the block, active low (the harness
//                registers have none)
//   sdi_i    1   serial data, shifted into shift_q on every rising edge
//   sdo_o    1   registered XOR of all block outputs
module cost_harness #(
    parameter integer ANGLE_W   = 12,
    parameter integer COS_W     = 12,
    parameter         PROM_FILE = ""
) (
    input  wire clk_i,
    input  wire rst_ni,
    input  wire sdi_i,
    output wire sdo_o
);

`ifndef POLARDOT_BLOCK
`define POLARDOT_BLOCK polardot_fig2
`endif
`ifndef POLARDOT_BLOCK_PARAMS
`define POLARDOT_BLOCK_PARAMS
`endif

  localparam integer OUT_W = COS_W + 2;  // dot_o
`ifdef CARTESIAN
  localparam integer CW = COS_W + 1;  // one component
  localparam integer DATA_W = 6 * CW;  // {nx, ny, nz, lx, ly, lz}
`else
  localparam integer DATA_W = 4 * ANGLE_W;  // {aN, bN, aL, bL}
`endif
  localparam integer IN_W = DATA_W + 2;  // data, in_valid, out_ready

  reg  [IN_W-1:0] shift_q;  // the block's inputs, filled one bit per clock
  reg             sdo_q;

  wire             in_ready, out_valid;
  wire [OUT_W-1:0] dot;
  wire             in_valid = shift_q[IN_W-1];
  wire             out_ready = shift_q[IN_W-2];
  wire [DATA_W-1:0] data = shift_q[DATA_W-1:0];

  always @(posedge clk_i) begin
    shift_q <= {shift_q[IN_W-2:0], sdi_i};
    sdo_q   <= ^{dot, out_valid, in_ready};
  end
  assign sdo_o = sdo_q;

`ifdef CARTESIAN
  (* keep_hierarchy *)
  `POLARDOT_BLOCK #(
      .COS_W(COS_W) `POLARDOT_BLOCK_PARAMS
  ) u_block (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .in_valid_i (in_valid),
      .in_ready_o (in_ready),
      .nx_i       (data[5*CW+:CW]),
      .ny_i       (data[4*CW+:CW]),
      .nz_i       (data[3*CW+:CW]),
      .lx_i       (data[2*CW+:CW]),
      .ly_i       (data[1*CW+:CW]),
      .lz_i       (data[0*CW+:CW]),
      .out_valid_o(out_valid),
      .out_ready_i(out_ready),
      .dot_o      (dot)
  );
  wire unused_ok = &{1'b0, ANGLE_W != 0, PROM_FILE != ""};  // polar blocks' parameters
`else
  (* keep_hierarchy *)
  `POLARDOT_BLOCK #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .PROM_FILE(PROM_FILE) `POLARDOT_BLOCK_PARAMS
  ) u_block (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .in_valid_i (in_valid),
      .in_ready_o (in_ready),
      .alpha_n_i  (data[3*ANGLE_W+:ANGLE_W]),
      .beta_n_i   (data[2*ANGLE_W+:ANGLE_W]),
      .alpha_l_i  (data[1*ANGLE_W+:ANGLE_W]),
      .beta_l_i   (data[0*ANGLE_W+:ANGLE_W]),
      .out_valid_o(out_valid),
      .out_ready_i(out_ready),
      .dot_o      (dot)
  );
`endif

endmodule
`default_nettype wire
