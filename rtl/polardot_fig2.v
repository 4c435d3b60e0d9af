// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_fig2: the dot-product block of Fig. 2 of Romaniuk, Romaniuk and
// Blagodyr, with one cosine PROM shared by three reads through MX1.
//
//   N.L = 1/2 (G1 + G2) (cos(bN - bL) + 1) - G2
//   G1 = cos(aN - aL),  G2 = cos(aN + aL)
//
//  alpha_n_i -> RG1 --+--> SUM1 = aN + aL --+
//  beta_n_i  -> RG2 --|-+> SUM2 = aN - aL --+-> MX1 -> PROM1 (u_prom1) --+
//  alpha_l_i -> RG3 --+ |  SUM3 = bN - bL --+                            |
//  beta_l_i  -> RG4 ----+                              +-----------------+
//                                                      v
//                        RG5 <- cos SUM1 = G2,  RG6 <- cos SUM2 = G1,
//                        RG7 <- cos SUM3 = C
//                                                      |
//                        SUM4, wired 1/2, SUM5, MUL1, SUM6 (u_combine)
//                                                      v
//                                          dot_q -> dot_o (valid/ready)
//
// Timing (no stalls; clock k ends with edge Ek): a vector taken in clock 0
// (in_valid_i and in_ready_o high) loads RG1..RG4 on E0; PROM1 reads SUM1,
// SUM2, SUM3 on E1, E2, E3; RG5, RG6, RG7 load on E2, E3, E4; the result
// loads on E5, so dot_o is valid from clock 6: a latency of 6 clocks.  The
// next vector is taken in clock 3, while RG6, RG7 and the arithmetic of the
// last one are still to come: one result every 3 clocks.
//
// Stalls: when the output register is full and not taken, the result in
// RG5..RG7 cannot move on; the read stage (MX1, PROM1, RG1..RG4) then
// freezes before its next read would overwrite RG5.  in_ready_o depends on
// registered state and rst_ni only (no combinational path from out_ready_i).
//
// Reset: while rst_ni is low, in_ready_o and out_valid_o are low, so a
// vector offered during reset is not taken and no result is offered.
//
// Parameters
//   ANGLE_W    angle code width: code k means 2*pi*k / 2^ANGLE_W
//   COS_W      PROM word width; results are x 2^-COS_W
//   PROM_FILE  absolute path of PROM1's $readmemh file (from polardot-prom)
//
// Ports
//   clk_i            1       clock, rising edge
//   rst_ni           1       asynchronous reset, active low; clears all state
//   in_valid_i       1       input vector valid
//   in_ready_o       1       block takes the vector on this edge
//   alpha_n_i  ANGLE_W       elevation of N
//   beta_n_i   ANGLE_W       azimuth of N
//   alpha_l_i  ANGLE_W       elevation of L
//   beta_l_i   ANGLE_W       azimuth of L
//   out_valid_o      1       dot_o holds a result
//   out_ready_i      1       consumer takes the result on this edge
//   dot_o      COS_W+2       signed N.L, x 2^-COS_W
module polardot_fig2 #(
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
      .MODULE   ("polardot_fig2"),
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .PROM_FILE(PROM_FILE)
  ) u_check ();

  // Which sum MX1 passes to PROM1, and which register the read lands in.
  localparam [1:0] SEL_SUM1 = 2'd0;  // G2 -> RG5
  localparam [1:0] SEL_SUM2 = 2'd1;  // G1 -> RG6
  localparam [1:0] SEL_SUM3 = 2'd2;  // C  -> RG7

  // ---------------------------------------------------------------- read stage
  reg [ANGLE_W-1:0] rg1_q, rg2_q, rg3_q, rg4_q;  // aN, bN, aL, bL codes
  reg               busy_q;  // RG1..RG4 hold a vector still to be read
  reg [        1:0] phase_q;  // the sum MX1 passes this clock

  wire [ANGLE_W-1:0] sum1 = rg1_q + rg3_q;  // ANGLE_W bits, mod 2^ANGLE_W: aN + aL
  wire [ANGLE_W-1:0] sum2 = rg1_q - rg3_q;  // ANGLE_W bits, mod 2^ANGLE_W: aN - aL
  wire [ANGLE_W-1:0] sum3 = rg2_q - rg4_q;  // ANGLE_W bits, mod 2^ANGLE_W: bN - bL

  reg  [ANGLE_W-1:0] mx1;
  always @(*) begin
    case (phase_q)
      SEL_SUM1: mx1 = sum1;
      SEL_SUM2: mx1 = sum2;
      default:  mx1 = sum3;
    endcase
  end

  // ---------------------------------------------------------------- PROM1
  reg                    rd_valid_q;  // PROM1's output holds a read of a vector
  reg  [            1:0] rd_sel_q;  // ... of this sum
  wire signed [COS_W:0]  prom1_cos;  // COS_W+1 bits signed, x 2^-COS_W

  reg                    rg567_valid_q;  // RG5..RG7 hold a complete set
  reg                    out_valid_q;
  wire                   out_free = !out_valid_q || out_ready_i;  // dot_q may load

  // The next capture into RG5 would overwrite a set that cannot leave.
  wire                   freeze = rd_valid_q && (rd_sel_q == SEL_SUM1) && rg567_valid_q && !out_free;
  wire                   read_en = !freeze;

  polardot_cos #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .PROM_FILE(PROM_FILE)
  ) u_prom1 (
      .clk_i  (clk_i),
      .en_i   (read_en),
      .angle_i(mx1),
      .cos_o  (prom1_cos)
  );

  // A freeze happens only while phase_q is SEL_SUM2, so taking a vector in
  // SEL_SUM3 never collides with one.  Low while rst_ni is low: a vector
  // offered during reset is not taken.
  assign in_ready_o = rst_ni && (!busy_q || (phase_q == SEL_SUM3));
  wire in_fire = in_valid_i && in_ready_o;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rg1_q      <= {ANGLE_W{1'b0}};
      rg2_q      <= {ANGLE_W{1'b0}};
      rg3_q      <= {ANGLE_W{1'b0}};
      rg4_q      <= {ANGLE_W{1'b0}};
      busy_q     <= 1'b0;
      phase_q    <= SEL_SUM1;
      rd_valid_q <= 1'b0;
      rd_sel_q   <= SEL_SUM1;
    end else if (read_en) begin
      rd_valid_q <= busy_q;
      rd_sel_q   <= phase_q;
      if (in_fire) begin
        rg1_q   <= alpha_n_i;
        rg2_q   <= beta_n_i;
        rg3_q   <= alpha_l_i;
        rg4_q   <= beta_l_i;
        busy_q  <= 1'b1;
        phase_q <= SEL_SUM1;
      end else if (busy_q) begin
        if (phase_q == SEL_SUM3) begin
          busy_q  <= 1'b0;
          phase_q <= SEL_SUM1;
        end else begin
          phase_q <= phase_q + 2'd1;
        end
      end
    end
  end

  // ---------------------------------------------------------------- RG5..RG7
  reg signed [COS_W:0] rg5_q, rg6_q, rg7_q;  // COS_W+1 bits signed, x 2^-COS_W: G2, G1, C
  wire capture = read_en && rd_valid_q;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rg5_q         <= {(COS_W + 1) {1'b0}};
      rg6_q         <= {(COS_W + 1) {1'b0}};
      rg7_q         <= {(COS_W + 1) {1'b0}};
      rg567_valid_q <= 1'b0;
    end else begin
      if (capture && rd_sel_q == SEL_SUM1) rg5_q <= prom1_cos;
      if (capture && rd_sel_q == SEL_SUM2) rg6_q <= prom1_cos;
      if (capture && rd_sel_q == SEL_SUM3) rg7_q <= prom1_cos;
      if (capture && rd_sel_q == SEL_SUM3) rg567_valid_q <= 1'b1;
      else if (out_free) rg567_valid_q <= 1'b0;
    end
  end

  // ---------------------------------------------------------------- SUM4..SUM6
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

  // ---------------------------------------------------------------- output
  reg signed [COS_W+1:0] dot_q;  // COS_W+2 bits signed, x 2^-COS_W
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      dot_q       <= {(COS_W + 2) {1'b0}};
      out_valid_q <= 1'b0;
    end else if (out_free) begin
      out_valid_q <= rg567_valid_q;
      if (rg567_valid_q) dot_q <= sum6_dot;
    end
  end

  assign out_valid_o = out_valid_q;
  assign dot_o       = dot_q;

endmodule
`default_nettype wire
