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
//  stage 1            stage 2                stage 3            stage 4
//  RG1..RG4 --SUM1--> u_prom1_g2 (read) ---> RG5 = G2 --+
//           --SUM2--> u_prom1_g1 (read) ---> RG6 = G1 --+-> u_combine --> dot_q
//           --SUM3--> u_prom1_c  (read) ---> RG7 = C  --+   SUM4..SUM6
//  valid_q[1]         valid_q[2]             valid_q[3]          out_valid_q
//
// Latency: a vector taken in clock 0 loads RG1..RG4 on E0, is read on E1,
// lands in RG5..RG7 on E2 and in dot_q on E3: dot_o is valid in clock 4.
//
// Flow control: every stage holds a valid bit and loads when the stage
// after it is empty or moving on, so bubbles close up and a stalled output
// holds back only what is behind it.  in_ready_o therefore depends on
// out_ready_i combinationally (through the stage enables), as valid/ready
// allows; valid never depends on ready.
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

  reg [3:1] valid_q;  // stage 1: RG1..RG4, stage 2: PROM reads, stage 3: RG5..RG7
  reg       out_valid_q;

  // A stage loads when the next one is empty or loads too.
  wire      en4 = !out_valid_q || out_ready_i;  // dot_q
  wire      en3 = !valid_q[3] || en4;  // RG5..RG7
  wire      en2 = !valid_q[2] || en3;  // PROM1 copies
  wire      en1 = !valid_q[1] || en2;  // RG1..RG4

  assign in_ready_o = rst_ni && en1;  // low in reset: nothing is taken then

  // ---------------------------------------------------------------- stage 1
  reg [ANGLE_W-1:0] rg1_q, rg2_q, rg3_q, rg4_q;  // aN, bN, aL, bL codes
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rg1_q <= {ANGLE_W{1'b0}};
      rg2_q <= {ANGLE_W{1'b0}};
      rg3_q <= {ANGLE_W{1'b0}};
      rg4_q <= {ANGLE_W{1'b0}};
    end else if (en1 && in_valid_i) begin
      rg1_q <= alpha_n_i;
      rg2_q <= beta_n_i;
      rg3_q <= alpha_l_i;
      rg4_q <= beta_l_i;
    end
  end

  wire [ANGLE_W-1:0] sum1 = rg1_q + rg3_q;  // ANGLE_W bits, mod 2^ANGLE_W: aN + aL
  wire [ANGLE_W-1:0] sum2 = rg1_q - rg3_q;  // ANGLE_W bits, mod 2^ANGLE_W: aN - aL
  wire [ANGLE_W-1:0] sum3 = rg2_q - rg4_q;  // ANGLE_W bits, mod 2^ANGLE_W: bN - bL

  // ---------------------------------------------------------------- stage 2
  wire signed [COS_W:0] cos_g2, cos_g1, cos_c;  // COS_W+1 bits signed, x 2^-COS_W

  polardot_cos #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .PROM_FILE(PROM_FILE)
  ) u_prom1_g2 (
      .clk_i  (clk_i),
      .en_i   (en2),
      .angle_i(sum1),
      .cos_o  (cos_g2)
  );

  polardot_cos #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .PROM_FILE(PROM_FILE)
  ) u_prom1_g1 (
      .clk_i  (clk_i),
      .en_i   (en2),
      .angle_i(sum2),
      .cos_o  (cos_g1)
  );

  polardot_cos #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .PROM_FILE(PROM_FILE)
  ) u_prom1_c (
      .clk_i  (clk_i),
      .en_i   (en2),
      .angle_i(sum3),
      .cos_o  (cos_c)
  );

  // ---------------------------------------------------------------- stage 3
  reg signed [COS_W:0] rg5_q, rg6_q, rg7_q;  // COS_W+1 bits signed, x 2^-COS_W: G2, G1, C
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rg5_q <= {(COS_W + 1) {1'b0}};
      rg6_q <= {(COS_W + 1) {1'b0}};
      rg7_q <= {(COS_W + 1) {1'b0}};
    end else if (en3 && valid_q[2]) begin
      rg5_q <= cos_g2;
      rg6_q <= cos_g1;
      rg7_q <= cos_c;
    end
  end

  // ---------------------------------------------------------------- stage 4
  wire signed [COS_W+1:0] sum6_dot;  // COS_W+2 bits signed, x 2^-COS_W
  polardot_combine #(
      .COS_W(COS_W)
  ) u_combine (
      .clk_i(clk_i),
      .en_i (1'b0),
      .g1_i (rg6_q),
      .g2_i (rg5_q),
      .c_i  (rg7_q),
      .dot_o(sum6_dot)
  );

  reg signed [COS_W+1:0] dot_q;  // COS_W+2 bits signed, x 2^-COS_W
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      dot_q <= {(COS_W + 2) {1'b0}};
    end else if (en4 && valid_q[3]) begin
      dot_q <= sum6_dot;
    end
  end

  // ---------------------------------------------------------------- valid bits
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q     <= 3'b000;
      out_valid_q <= 1'b0;
    end else begin
      if (en1) valid_q[1] <= in_valid_i;
      if (en2) valid_q[2] <= valid_q[1];
      if (en3) valid_q[3] <= valid_q[2];
      if (en4) out_valid_q <= valid_q[3];
    end
  end

  assign out_valid_o = out_valid_q;
  assign dot_o       = dot_q;

endmodule
`default_nettype wire
