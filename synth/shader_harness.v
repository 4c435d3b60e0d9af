// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// shader_harness: the pin-light wrapper of synth/cost_harness.v for the
// shader (rtl/polardot_shader.v), whose ports are too many for a package:
// synth/shader_cost.py synthesizes, places and routes it.  It is not a test
// bench: it only keeps every input and output of the shader alive, so no
// logic of it is optimised away (random AXI4-Lite writes reach every
// register and the specular table), and starts and ends every path of the
// shader at a register.
//
//   sdi_i --> shift_q (IN_W bits, one per clock) --> every shader input
//   every shader output --> x1_q (XOR of 4) --> x2_q (XOR of 4) --> sdo_q --> sdo_o
//
// The XOR tree is registered at each LUT level, so that no harness path is
// longer than one LUT: the critical path nextpnr reports is the shader's
// (a shader output that follows an input combinationally is timed from
// shift_q through one LUT).  The shader instance carries keep_hierarchy, so
// `stat` before `flatten` counts the shader and the harness apart.
//
// Parameters: those of polardot_shader it is built with (PIXEL_LH = 0).
//
// Ports
//   clk_i    1   clock
//   rst_ni   1   asynchronous reset of the shader (the harness registers
//                have none)
//   sdi_i    1   serial data, shifted into shift_q on every rising edge
//   sdo_o    1   registered XOR of all shader outputs
module shader_harness #(
    parameter integer ANGLE_W   = 12,
    parameter integer COS_W     = 12,
    parameter integer UNIT      = 0,
    parameter         PROM_FILE = "",
    parameter         BUMP_FILE = "",
    parameter         SPEC_FILE = ""
) (
    input  wire clk_i,
    input  wire rst_ni,
    input  wire sdi_i,
    output wire sdo_o
);

  localparam integer PIX_W = 56;  // s_axis_tdata at PIXEL_LH = 0
  // s_axis: tvalid, tdata, tuser, tlast; m_axis_tready; s_axil: awvalid,
  // awaddr (14), wvalid, wdata (32), wstrb (4), bready, arvalid, araddr
  // (14), rready
  localparam integer IN_W = 1 + PIX_W + 1 + 1 + 1 + 1 + 14 + 1 + 32 + 4 + 1 + 1 + 14 + 1;
  // s_axis_tready, m_axis (tvalid, tdata 24, tuser, tlast), s_axil:
  // awready, wready, bvalid, bresp (2), arready, rvalid, rdata (32), rresp (2)
  localparam integer OUT_W = 1 + 1 + 24 + 1 + 1 + 1 + 1 + 1 + 2 + 1 + 1 + 32 + 2;
  localparam integer X1_W = (OUT_W + 3) / 4;
  localparam integer X2_W = (X1_W + 3) / 4;

  reg  [IN_W-1:0] shift_q;  // the shader's inputs, filled one bit per clock
  wire [OUT_W-1:0] out;
  reg  [X1_W-1:0] x1_q;
  reg  [X2_W-1:0] x2_q;
  reg             sdo_q;
  wire [4*X1_W-1:0] out_pad = {{(4 * X1_W - OUT_W) {1'b0}}, out};
  wire [4*X2_W-1:0] x1_pad = {{(4 * X2_W - X1_W) {1'b0}}, x1_q};

  integer k;
  always @(posedge clk_i) begin
    shift_q <= {shift_q[IN_W-2:0], sdi_i};
    for (k = 0; k < X1_W; k = k + 1) x1_q[k] <= ^out_pad[4*k+:4];
    for (k = 0; k < X2_W; k = k + 1) x2_q[k] <= ^x1_pad[4*k+:4];
    sdo_q <= ^x2_q;
  end
  assign sdo_o = sdo_q;

  // shift_q, from bit 0 up: the fields in the order of IN_W's sum
  wire [PIX_W-1:0] s_tdata = shift_q[1+:PIX_W];
  localparam integer O = 1 + PIX_W;  // after tvalid and tdata

  (* keep_hierarchy *)
  polardot_shader #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .UNIT     (UNIT),
      .PIXEL_LH (0),
      .PROM_FILE(PROM_FILE),
      .BUMP_FILE(BUMP_FILE),
      .SPEC_FILE(SPEC_FILE)
  ) u_shader (
      .clk_i         (clk_i),
      .rst_ni        (rst_ni),
      .s_axis_tvalid (shift_q[0]),
      .s_axis_tready (out[0]),
      .s_axis_tdata  (s_tdata),
      .s_axis_tuser  (shift_q[O]),
      .s_axis_tlast  (shift_q[O+1]),
      .m_axis_tvalid (out[1]),
      .m_axis_tready (shift_q[O+2]),
      .m_axis_tdata  (out[2+:24]),
      .m_axis_tuser  (out[26]),
      .m_axis_tlast  (out[27]),
      .s_axil_awvalid(shift_q[O+3]),
      .s_axil_awready(out[28]),
      .s_axil_awaddr (shift_q[O+4+:14]),
      .s_axil_wvalid (shift_q[O+18]),
      .s_axil_wready (out[29]),
      .s_axil_wdata  (shift_q[O+19+:32]),
      .s_axil_wstrb  (shift_q[O+51+:4]),
      .s_axil_bvalid (out[30]),
      .s_axil_bready (shift_q[O+55]),
      .s_axil_bresp  (out[31+:2]),
      .s_axil_arvalid(shift_q[O+56]),
      .s_axil_arready(out[33]),
      .s_axil_araddr (shift_q[O+57+:14]),
      .s_axil_rvalid (out[34]),
      .s_axil_rready (shift_q[O+71]),
      .s_axil_rdata  (out[35+:32]),
      .s_axil_rresp  (out[67+:2])
  );

endmodule
`default_nettype wire
