// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_shell: the datapath every block built on Fig. 2's lookups shares
// (polardot_pipe, polardot_polar and through it polardot_paper_fast; not
// polardot_fig2, which is the block as the paper draws it): the input
// handshake and register, the cosine reads, the registers that hold the
// cosines, the valid bits of the arithmetic's register stages and the
// output register with its handshake.
//
// The block above it supplies the formula: it sees the held input word on
// held_o and drives the LOOKUPS angle codes to read on addr_i (sums and
// differences of the held angles, combinational); it takes the cosines on
// cos_o into its arithmetic (STAGES register stages, stage j loading on
// stage_en_o[j-1]) and returns the result on result_i.
//
//   in_data_i -> u_skid -> held_q --addr_i--> reads --> cos_q --cos_o--> [arithmetic] --result_i--> dot_q -> u_out.u_skid -> dot_o
//                                                                          STAGES          (u_out)
//
// Two ways to read the cosines (held_q is loaded from the input skid, u_skid):
//
//   ONE_PROM = 0: LOOKUPS copies of PROM1 (cosine units), all read in the
//   same clock; a new word every clock.
//
//     in_data_i -> held_q --addr_i--> g_prom1[k].u_prom1 (read) --> cos_q[k] --> cos_o
//                  valid_q[1]         valid_q[2]                   valid_q[3]
//
//   ONE_PROM = 1: one PROM1 read LOOKUPS times through a multiplexer (MX1 of
//   Fig. 2), one read per clock; a new word every LOOKUPS clocks.  The next
//   word is taken in the clock of the last read, so its reads follow on at
//   once.  When the cosine set is complete and the arithmetic cannot take
//   it, the read side freezes, so no read overwrites cos_q.
//
//     in_data_i -> held_q --addr_i[phase_q]--> mx1 --> u_prom1 --> cos_q[rd_idx_q]
//
// The output side is polardot_outstage (u_out, shared with polardot_cart):
// the valid bits of the STAGES arithmetic stages and dot_q.  Every register
// loads when the one after it is empty or moving on, so bubbles close up
// and a stalled output holds back only what is behind it.
//
// Timing (no stalls, a word taken in clock 0; latency L: dot_o valid from
// clock L):
//   ONE_PROM = 0: cos_o complete in clock 3, L = 4 + STAGES.
//   ONE_PROM = 1: reads in clocks 1..LOOKUPS, cos_o complete in clock
//                 LOOKUPS + 2, L = LOOKUPS + 3 + STAGES.
// The skid buffers at both ends (polardot_skid) add no clock to L: a word
// passes each while its spare is empty.  in_ready_o is a register (the
// input skid's spare is empty) and out_ready_i reaches only the output
// skid's spare: the stage-enable chain between them runs from register to
// register.  Under stalls the spares hold two more words (one at each end)
// than the stages do.  No valid waits for a ready.
// While rst_ni is low, in_ready_o and out_valid_o are low: a word offered
// during reset is not taken and no result is offered.
//
// Parameters
//   ANGLE_W    angle code width: code k means 2*pi*k / 2^ANGLE_W
//   COS_W      PROM1 word width; each cosine is COS_W+1 bits signed,
//              x 2^-COS_W, the result COS_W+2 bits signed, x 2^-COS_W
//   IN_W       width of the input word (the angles of one vector)
//   LOOKUPS    cosine reads per result
//   ONE_PROM   0: LOOKUPS copies of PROM1, 1: one PROM1
//   STAGES     register stages inside the arithmetic (0: combinational)
//   PROM_FILE  absolute path of PROM1's $readmemh file
//   (ranges: rtl/polardot_check.v)
//
// Ports
//   clk_i, rst_ni                1        clock, asynchronous reset (active low)
//   in_valid_i, in_ready_o       1        input handshake
//   in_data_i                 IN_W        input word
//   held_o                    IN_W        the input register, for the addresses
//   addr_i        LOOKUPS*ANGLE_W        angle code k in bits [k*ANGLE_W +: ANGLE_W]
//   cos_o       LOOKUPS*(COS_W+1)        cosine k in bits [k*(COS_W+1) +: COS_W+1]
//   stage_en_o    max(STAGES,1)          load enable of each arithmetic stage
//   result_i       COS_W+2 signed        the arithmetic's result, x 2^-COS_W
//   out_valid_o, out_ready_i     1        output handshake
//   dot_o          COS_W+2 signed        the result register, x 2^-COS_W
module polardot_shell #(
    parameter integer ANGLE_W   = 12,
    parameter integer COS_W     = 12,
    parameter integer IN_W      = 48,
    parameter integer LOOKUPS   = 3,
    parameter integer ONE_PROM  = 0,
    parameter integer STAGES    = 0,
    parameter         PROM_FILE = ""
) (
    input  wire                                   clk_i,
    input  wire                                   rst_ni,
    input  wire                                   in_valid_i,
    output wire                                   in_ready_o,
    input  wire        [                IN_W-1:0] in_data_i,
    output wire        [                IN_W-1:0] held_o,
    input  wire        [     LOOKUPS*ANGLE_W-1:0] addr_i,
    output wire        [   LOOKUPS*(COS_W+1)-1:0] cos_o,
    output wire        [((STAGES > 0) ? STAGES : 1)-1:0] stage_en_o,
    input  wire signed [             COS_W+1:0] result_i,
    output wire                                   out_valid_o,
    input  wire                                   out_ready_i,
    output wire signed [             COS_W+1:0] dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE   ("polardot_shell"),
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .IN_W     (IN_W),
      .LOOKUPS  (LOOKUPS),
      .ONE_PROM (ONE_PROM),
      .STAGES   (STAGES),
      .PROM_FILE(PROM_FILE)
  ) u_check ();

  localparam integer CW = COS_W + 1;  // one cosine: COS_W+1 bits signed, x 2^-COS_W

  // ------------------------------------------------------------ input side
  // The input word reaches held_q through a skid buffer (polardot_skid), so
  // that in_ready_o is a register (its spare is empty) and not the end of
  // the stage-enable chain.
  wire                  in_valid;  // a word for held_q: the skid's spare, or in_data_i
  wire [      IN_W-1:0] in_data;
  wire                  in_take;  // held_q takes it on this edge (with in_valid)
  polardot_skid #(
      .WIDTH(IN_W)
  ) u_skid (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .valid_i(in_valid_i),
      .ready_o(in_ready_o),
      .data_i (in_data_i),
      .valid_o(in_valid),
      .ready_i(in_take),
      .data_o (in_data)
  );

  reg  [      IN_W-1:0] held_q;  // the input angles (RG1..RG4 of Fig. 2)
  reg  [LOOKUPS*CW-1:0] cos_q;  // the cosines (RG5..RG7 of Fig. 2)
  wire                  cos_valid;  // cos_q holds a complete set
  wire                  take;  // the arithmetic takes cos_q on this edge (with cos_valid)
  assign held_o = held_q;
  assign cos_o  = cos_q;

  // ------------------------------------------------------------ cosine reads
  genvar k;
  generate
    if (ONE_PROM == 0) begin : g_copies
      // ---------------------------------------------------- LOOKUPS copies
      reg [3:1] valid_q;  // 1: held_q, 2: PROM reads, 3: cos_q
      wire en3 = !valid_q[3] || take;  // cos_q
      wire en2 = !valid_q[2] || en3;  // PROM1 copies
      wire en1 = !valid_q[1] || en2;  // held_q
      assign in_take   = en1;
      assign cos_valid = valid_q[3];

      always @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) begin
          valid_q <= 3'b000;
          held_q  <= {IN_W{1'b0}};
        end else begin
          if (en1) valid_q[1] <= in_valid;
          if (en2) valid_q[2] <= valid_q[1];
          if (en3) valid_q[3] <= valid_q[2];
          if (en1 && in_valid) held_q <= in_data;
        end
      end

      wire [LOOKUPS*CW-1:0] rd;  // the reads, COS_W+1 bits signed each, x 2^-COS_W
      for (k = 0; k < LOOKUPS; k = k + 1) begin : g_prom1
        polardot_cos #(
            .ANGLE_W  (ANGLE_W),
            .COS_W    (COS_W),
            .PROM_FILE(PROM_FILE)
        ) u_prom1 (
            .clk_i  (clk_i),
            .en_i   (en2),
            .angle_i(addr_i[k*ANGLE_W+:ANGLE_W]),
            .cos_o  (rd[k*CW+:CW])
        );
      end

      always @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) cos_q <= {(LOOKUPS * CW) {1'b0}};
        else if (en3 && valid_q[2]) cos_q <= rd;
      end
    end else begin : g_one
      // ---------------------------------------------------- one PROM1
      localparam integer PH_W = $clog2(LOOKUPS);
      localparam integer LAST_I = LOOKUPS - 1;
      wire [PH_W-1:0] last = LAST_I[PH_W-1:0];  // index of the last read

      reg            busy_q;  // held_q has reads still to issue
      reg [PH_W-1:0] phase_q;  // the next read to issue
      reg            rd_valid_q;  // u_prom1 shows read rd_idx_q of a word
      reg [PH_W-1:0] rd_idx_q;
      reg            set_valid_q;  // cos_q is complete

      wire           adv = !(set_valid_q && !take);  // freeze while a set waits
      wire           issue = busy_q && adv;
      wire           last_issue = issue && (phase_q == last);
      assign in_take   = !busy_q || last_issue;
      assign cos_valid = set_valid_q;

      reg [ANGLE_W-1:0] mx1;  // ANGLE_W bits: the angle read now
      always @(*) begin : p_mx1
        integer j;
        mx1 = addr_i[0+:ANGLE_W];
        for (j = 1; j < LOOKUPS; j = j + 1) if (phase_q == j[PH_W-1:0]) mx1 = addr_i[j*ANGLE_W+:ANGLE_W];
      end
      wire signed [COS_W:0] rd;  // COS_W+1 bits signed, x 2^-COS_W

      polardot_cos #(
          .ANGLE_W  (ANGLE_W),
          .COS_W    (COS_W),
          .PROM_FILE(PROM_FILE)
      ) u_prom1 (
          .clk_i  (clk_i),
          .en_i   (adv),
          .angle_i(mx1),
          .cos_o  (rd)
      );

      always @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) begin
          busy_q      <= 1'b0;
          phase_q     <= {PH_W{1'b0}};
          rd_valid_q  <= 1'b0;
          rd_idx_q    <= {PH_W{1'b0}};
          set_valid_q <= 1'b0;
          held_q      <= {IN_W{1'b0}};
          cos_q       <= {(LOOKUPS * CW) {1'b0}};
        end else begin
          if (adv) begin
            rd_valid_q  <= issue;
            rd_idx_q    <= phase_q;
            set_valid_q <= rd_valid_q && (rd_idx_q == last);
            if (rd_valid_q) begin : p_wr
              integer j;
              for (j = 0; j < LOOKUPS; j = j + 1) if (rd_idx_q == j[PH_W-1:0]) cos_q[j*CW+:CW] <= rd;
            end
            if (issue) phase_q <= (phase_q == last) ? {PH_W{1'b0}} : phase_q + 1'b1;
          end
          if (last_issue) busy_q <= 1'b0;
          if (in_valid && in_take) begin
            busy_q <= 1'b1;
            held_q <= in_data;
          end
        end
      end
    end
  endgenerate

  // ------------------------------------------------------------ output side
  polardot_outstage #(
      .WIDTH (COS_W + 2),
      .STAGES(STAGES)
  ) u_out (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .valid_i    (cos_valid),
      .take_o     (take),
      .stage_en_o (stage_en_o),
      .result_i   (result_i),
      .out_valid_o(out_valid_o),
      .out_ready_i(out_ready_i),
      .dot_o      (dot_o)
  );

endmodule
`default_nettype wire
