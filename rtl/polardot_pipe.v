// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_pipe: the dot product of eq. (7) at one result per clock.
//
// The Fig. 2 block reads its three cosines one after another from one PROM;
// here each sum has its own copy of PROM1 (a cosine unit), so all three are
// read in the same clock and a new vector can enter on every clock.  The
// arithmetic is the same shared polardot_combine, so the results are bit
// for bit those of polardot_fig2.
//
//  stage 1            stage 2                          stage 3            stage 4
//  RG1..RG4 --SUM1--> g_prom1[0].u_prom1 (read) ---> RG5 = G2 --+
//           --SUM2--> g_prom1[1].u_prom1 (read) ---> RG6 = G1 --+-> u_combine --> dot_q
//           --SUM3--> g_prom1[2].u_prom1 (read) ---> RG7 = C  --+   SUM4..SUM6
//  valid_q[1]         valid_q[2]                       valid_q[3]         out_valid_q
//
// The registers, the PROM1 copies and the handshakes are the shell every
// block on Fig. 2's lookups shares, polardot_shell (u_shell, with three
// lookups, three PROM1 copies and no arithmetic stage): RG1..RG4 are its
// held_q, RG5..RG7 its cos_q, the PROM1 copies its
// g_copies.g_prom1[0..2].u_prom1, the valid bits its g_copies.valid_q and
// dot_q, out_valid_q its u_out.dot_q, u_out.out_valid_q.  This block names
// SUM1..SUM3 and the arithmetic (u_combine); rg1_q..rg7_q and dot_q here are
// wires that view the shell's registers, so a waveform shows the paper's
// names at this scope.  It is polardot_polar at FORMULA = 7, ONE_PROM = 0,
// STAGES = 0 with these names.
//
// Latency: a vector taken in clock 0 loads RG1..RG4 on E0, is read on E1,
// lands in RG5..RG7 on E2 and in dot_q on E3: dot_o is valid in clock 4.
//
// Flow control: every stage holds a valid bit and loads when the stage
// after it is empty or moving on, so bubbles close up and a stalled output
// holds back only what is behind it.  A skid buffer at each end of the
// shell (polardot_skid) keeps that chain of enables between registers:
// in_ready_o is a register (the input skid's spare is empty), and
// out_ready_i drives only the output skid.  The skids add no clock to the
// latency; under stalls they hold one vector each, so at most six vectors
// are inside.  Valid never depends on ready.
//
// Reset: while rst_ni is low, in_ready_o and out_valid_o are low, so a
// vector offered during reset is not taken and no result is offered.
//
// Parameters
//   ANGLE_W    angle code width: code k means 2*pi*k / 2^ANGLE_W
//   COS_W      PROM word width; results are x 2^-COS_W
//   PROM_FILE  absolute path of PROM1's $readmemh file, loaded by each copy
//
// Ports: as polardot_fig2.
//   clk_i, rst_ni (asynchronous, active low), in_valid_i, in_ready_o,
//   alpha_n_i, beta_n_i, alpha_l_i, beta_l_i (ANGLE_W each),
//   out_valid_o, out_ready_i, dot_o (COS_W+2 signed, x 2^-COS_W)
module polardot_pipe #(
    parameter integer ANGLE_W   = 12,
    parameter integer COS_W     = 12,
    parameter         PROM_FILE = ""
) (
    input  wire                     clk_i,
    input  wire                     rst_ni,
    input  wire                     in_valid_i,
    output wire                     in_ready_o,
    input  wire       [ANGLE_W-1:0] alpha_n_i,
    input  wire       [ANGLE_W-1:0] beta_n_i,
    input  wire       [ANGLE_W-1:0] alpha_l_i,
    input  wire       [ANGLE_W-1:0] beta_l_i,
    output wire                     out_valid_o,
    input  wire                     out_ready_i,
    output wire signed [ COS_W+1:0] dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE   ("polardot_pipe"),
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .PROM_FILE(PROM_FILE)
  ) u_check ();

  localparam integer CW = COS_W + 1;  // one cosine: COS_W+1 bits signed, x 2^-COS_W

  // ---------------------------------------------------------------- stage 1
  // RG1..RG4 are the shell's input register, u_shell.held_q; these wires
  // view its four fields.
  wire [4*ANGLE_W-1:0] held;  // {aN, bN, aL, bL}: u_shell.held_q
  wire [  ANGLE_W-1:0] rg1_q = held[3*ANGLE_W+:ANGLE_W];  // views u_shell.held_q: RG1 = aN
  wire [  ANGLE_W-1:0] rg2_q = held[2*ANGLE_W+:ANGLE_W];  // views u_shell.held_q: RG2 = bN
  wire [  ANGLE_W-1:0] rg3_q = held[1*ANGLE_W+:ANGLE_W];  // views u_shell.held_q: RG3 = aL
  wire [  ANGLE_W-1:0] rg4_q = held[0*ANGLE_W+:ANGLE_W];  // views u_shell.held_q: RG4 = bL

  wire [ANGLE_W-1:0] sum1 = rg1_q + rg3_q;  // ANGLE_W bits, mod 2^ANGLE_W: aN + aL
  wire [ANGLE_W-1:0] sum2 = rg1_q - rg3_q;  // ANGLE_W bits, mod 2^ANGLE_W: aN - aL
  wire [ANGLE_W-1:0] sum3 = rg2_q - rg4_q;  // ANGLE_W bits, mod 2^ANGLE_W: bN - bL

  // ------------------------------------------------------- stages 2 and 3
  // The shell reads SUM1, SUM2, SUM3 in its PROM1 copies
  // u_shell.g_copies.g_prom1[0..2].u_prom1 (for G2, G1, C) and holds the
  // cosines in u_shell.cos_q; these wires view its three fields.
  wire [3*CW-1:0] cos;  // {C, G1, G2}: u_shell.cos_q
  wire signed [COS_W:0] rg5_q = cos[0*CW+:CW];  // views u_shell.cos_q: RG5 = G2, COS_W+1 bits, x 2^-COS_W
  wire signed [COS_W:0] rg6_q = cos[1*CW+:CW];  // views u_shell.cos_q: RG6 = G1, COS_W+1 bits, x 2^-COS_W
  wire signed [COS_W:0] rg7_q = cos[2*CW+:CW];  // views u_shell.cos_q: RG7 = C, COS_W+1 bits, x 2^-COS_W

  // ---------------------------------------------------------------- stage 4
  wire                    stage_en;  // STAGES = 0: the arithmetic has no stage
  wire signed [COS_W+1:0] sum6_dot;  // COS_W+2 bits signed, x 2^-COS_W
  polardot_combine #(
      .COS_W(COS_W)
  ) u_combine (
      .clk_i(clk_i),
      .en_i (stage_en),
      .g1_i (rg6_q),
      .g2_i (rg5_q),
      .c_i  (rg7_q),
      .dot_o(sum6_dot)
  );

  wire signed [COS_W+1:0] dot_q;  // views u_shell.u_out.dot_q, COS_W+2 bits signed, x 2^-COS_W
  assign dot_o = dot_q;

  // ---------------------------------------------------------------- the shell
  polardot_shell #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .IN_W     (4 * ANGLE_W),
      .LOOKUPS  (3),
      .ONE_PROM (0),
      .STAGES   (0),
      .PROM_FILE(PROM_FILE)
  ) u_shell (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .in_valid_i (in_valid_i),
      .in_ready_o (in_ready_o),
      .in_data_i  ({alpha_n_i, beta_n_i, alpha_l_i, beta_l_i}),
      .held_o     (held),
      .addr_i     ({sum3, sum2, sum1}),
      .cos_o      (cos),
      .stage_en_o (stage_en),
      .result_i   (sum6_dot),
      .out_valid_o(out_valid_o),
      .out_ready_i(out_ready_i),
      .dot_o      (dot_q)
  );

endmodule
`default_nettype wire
