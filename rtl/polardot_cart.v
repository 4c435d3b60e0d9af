// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_cart: the Cartesian dot product, formula (1), for the cost
// study: N and L come as three signed components each, no lookup, three
// multipliers (polardot_combine_cart), one result per clock.
//
//   n*_i, l*_i --> rg_q (6 components) --> u_combine --> dot_q --> dot_o
//                  valid_q                                out_valid
//
// Latency 2 + STAGES: a vector taken in clock 0 is on dot_o from clock
// 2 + STAGES.  Same
// handshakes and reset as the other blocks; the output side is the shared
// polardot_outstage, whose skid buffer keeps out_ready_i away from
// in_ready_o: in_ready_o is one gate of three registers (valid_q,
// out_valid_q and the skid's spare flag) when STAGES = 0.  With STAGES
// register stages in the arithmetic it is a function of registers alone
// (the stage valid bits, out_valid_q, the spare flag), never of
// out_ready_i, so the input has no skid buffer of its own.
//
// Parameters
//   COS_W       component fraction bits: a component c means c / 2^COS_W
//   STAGES      register stages in the arithmetic (polardot_combine_cart)
//   MUL_CHUNKS  slices of each product when STAGES >= 1
//   (ranges: rtl/polardot_check.v)
//
// Ports
//   clk_i, rst_ni (asynchronous, active low), in_valid_i, in_ready_o
//   nx_i, ny_i, nz_i, lx_i, ly_i, lz_i   COS_W+1 bits signed, x 2^-COS_W
//   out_valid_o, out_ready_i, dot_o (COS_W+2 signed, x 2^-COS_W)
module polardot_cart #(
    parameter integer COS_W      = 12,
    parameter integer STAGES     = 0,
    parameter integer MUL_CHUNKS = 2
) (
    input  wire                    clk_i,
    input  wire                    rst_ni,
    input  wire                    in_valid_i,
    output wire                    in_ready_o,
    input  wire signed [  COS_W:0] nx_i,
    input  wire signed [  COS_W:0] ny_i,
    input  wire signed [  COS_W:0] nz_i,
    input  wire signed [  COS_W:0] lx_i,
    input  wire signed [  COS_W:0] ly_i,
    input  wire signed [  COS_W:0] lz_i,
    output wire                    out_valid_o,
    input  wire                    out_ready_i,
    output wire signed [COS_W+1:0] dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE    ("polardot_cart"),
      .COS_W     (COS_W),
      .STAGES    (STAGES),
      .MUL_CHUNKS(MUL_CHUNKS)
  ) u_check ();

  localparam integer CW = COS_W + 1;  // one component

  reg           valid_q;
  reg [6*CW-1:0] rg_q;  // {nx, ny, nz, lx, ly, lz}
  wire          take;
  assign in_ready_o = rst_ni && (!valid_q || take);  // low in reset: nothing is taken then

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= 1'b0;
      rg_q    <= {(6 * CW) {1'b0}};
    end else if (in_ready_o) begin
      valid_q <= in_valid_i;
      if (in_valid_i) rg_q <= {nx_i, ny_i, nz_i, lx_i, ly_i, lz_i};
    end
  end

  wire signed [COS_W+1:0] result;  // COS_W+2 bits signed, x 2^-COS_W
  localparam integer EN_W = (STAGES > 0) ? STAGES : 1;
  wire [EN_W-1:0] stage_en;  // load enables of the arithmetic's stages
  polardot_combine_cart #(
      .COS_W     (COS_W),
      .STAGES    (STAGES),
      .MUL_CHUNKS(MUL_CHUNKS)
  ) u_combine (
      .clk_i(clk_i),
      .en_i (stage_en),
      .nx_i (rg_q[5*CW+:CW]),
      .ny_i (rg_q[4*CW+:CW]),
      .nz_i (rg_q[3*CW+:CW]),
      .lx_i (rg_q[2*CW+:CW]),
      .ly_i (rg_q[1*CW+:CW]),
      .lz_i (rg_q[0*CW+:CW]),
      .dot_o(result)
  );

  polardot_outstage #(
      .WIDTH (COS_W + 2),
      .STAGES(STAGES)
  ) u_out (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .valid_i    (valid_q),
      .take_o     (take),
      .stage_en_o (stage_en),
      .result_i   (result),
      .out_valid_o(out_valid_o),
      .out_ready_i(out_ready_i),
      .dot_o      (dot_o)
  );

endmodule
`default_nettype wire
