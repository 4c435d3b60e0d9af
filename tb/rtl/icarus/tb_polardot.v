// SPDX-License-Identifier: Apache-2.0
`timescale 1ns / 1ns
`default_nettype none
// tb_polardot: an Icarus Verilog testbench (no C++) for polardot_fig2,
// polardot_pipe or one of the cost study's polar blocks.  It reads the vectors with $readmemh, drives them with
// valid/ready under random input gaps and output back-pressure, checks that
// no output is X or Z after reset and that a stalled output holds, and
// writes every result to a file for the C++ side to compare.  During the
// reset at the start it can offer a vector (+poison=) with in_valid high and
// counts the clocks where in_ready or out_valid is not 0: the block must
// take nothing and offer nothing while rst_n is low, and that vector must
// never come out (the source drops it when reset ends).
//
// Parameters (set with iverilog -P)
//   DESIGN     0: polardot_fig2, 1: polardot_pipe, and the cost study's
//              blocks, polardot_polar at ONE_PROM=0/1: 2/3 FORMULA=2 (Kim),
//              4/5 FORMULA=3 (Ikedo), 6/7 FORMULA=5 (product to sum),
//              8/9 FORMULA=7 (the paper's); 10 polardot_paper_fast;
//              11 polardot_cart (formula (1)): its vectors are the six
//              components {nx, ny, nz, lx, ly, lz}, COS_W+1 bits each
//   ANGLE_W    angle code width
//   COS_W      cosine width
//   STAGES, MUL_CHUNKS, KEEP   polardot_polar's, for DESIGN 2 to 9 (KEEP
//              for 2 to 5 only: (2) and (3)), and STAGES and MUL_CHUNKS of
//              polardot_cart for 11; defaults as polardot_polar
//   PROM_FILE  absolute path of PROM1's table
//   MAX_N      capacity of the vector memory
//
// Plusargs (set with vvp)
//   +vectors=FILE   one hex word per vector: {alpha_n, beta_n, alpha_l, beta_l}
//                   (DESIGN 11: {nx, ny, nz, lx, ly, lz})
//   +results=FILE   written: one signed decimal dot_code per line, in order
//   +n=N            number of vectors
//   +seed=S         seed of $random for the stall patterns
//   +stall_in=P     percent of clocks the driver holds a vector back
//   +stall_out=P    percent of clocks out_ready is low
//   +reset_clocks=R rising edges rst_n stays low at the start (default 2)
//   +poison=HEX     offered with in_valid high during that reset
//   +trace=FILE     written at every rising edge out of reset: "in_valid in_ready
//                   out_valid out_ready dot", and the block's registers (those
//                   the C++ benches compare with the cycle models); scripts/
//                   mutate.py compares a mutant's with the unmutated block's
module tb_polardot;
  parameter integer DESIGN = 0;
  parameter integer ANGLE_W = 12;
  parameter integer COS_W = 12;
  parameter integer STAGES = 0;
  parameter integer MUL_CHUNKS = 2;
  parameter integer KEEP = COS_W;
  parameter PROM_FILE = "";
  parameter integer MAX_N = 1 << 20;

  reg clk = 1'b0;
  reg rst_n = 1'b1;  // falls at time 1, before the first edge
  reg in_valid = 1'b0;
  reg out_ready = 1'b0;
  localparam integer CW = COS_W + 1;  // one Cartesian component
  localparam integer VEC_W = (DESIGN == 11) ? 6 * CW : 4 * ANGLE_W;  // one vector word
  reg [VEC_W-1:0] vec = 0;  // the vector on the input pins
  wire [ANGLE_W-1:0] alpha_n = vec[3*ANGLE_W+:ANGLE_W], beta_n = vec[2*ANGLE_W+:ANGLE_W];
  wire [ANGLE_W-1:0] alpha_l = vec[ANGLE_W+:ANGLE_W], beta_l = vec[0+:ANGLE_W];
  wire in_ready, out_valid;
  wire signed [COS_W+1:0] dot;

  always #5 clk = ~clk;

`define POLARDOT_COMMA ,
`define POLARDOT_STAGED , .STAGES(STAGES), .MUL_CHUNKS(MUL_CHUNKS)

// One instance of the block under test: every block has the same pins.
`define POLARDOT_DUT(NAME, MODULE, PARAMS) \
      if (1) begin : NAME \
        MODULE #(.ANGLE_W(ANGLE_W), .COS_W(COS_W), .PROM_FILE(PROM_FILE) PARAMS) u_dut ( \
            .clk_i(clk), .rst_ni(rst_n), .in_valid_i(in_valid), .in_ready_o(in_ready), \
            .alpha_n_i(alpha_n), .beta_n_i(beta_n), .alpha_l_i(alpha_l), .beta_l_i(beta_l), \
            .out_valid_o(out_valid), .out_ready_i(out_ready), .dot_o(dot)); \
      end
  integer trace_fd = 0;  // +trace=: the handshakes and the registers, every clock
  generate
    if (DESIGN == 0) begin : g_seq
      `POLARDOT_DUT(g_dut, polardot_fig2, )
      always @(posedge clk) begin
        if (rst_n && trace_fd != 0) begin
          $fwrite(trace_fd, "  %0d %0d %0d %0d %0d %0d %0d %0d %0d %0d %0d %0d %0d %0d\n",
                  g_dut.u_dut.rg1_q, g_dut.u_dut.rg2_q, g_dut.u_dut.rg3_q, g_dut.u_dut.rg4_q,
                  g_dut.u_dut.busy_q, g_dut.u_dut.phase_q, g_dut.u_dut.rd_valid_q,
                  g_dut.u_dut.rd_sel_q, g_dut.u_dut.rg5_q, g_dut.u_dut.rg6_q, g_dut.u_dut.rg7_q,
                  g_dut.u_dut.rg567_valid_q, g_dut.u_dut.out_valid_q, g_dut.u_dut.dot_q);
        end
      end
    end else if (DESIGN >= 2 && DESIGN <= 10) begin : g_study
      if (DESIGN == 2 || DESIGN == 3) begin : g_kim
        `POLARDOT_DUT(g_dut, polardot_polar, `POLARDOT_COMMA .FORMULA(2) `POLARDOT_COMMA .ONE_PROM(DESIGN - 2) `POLARDOT_STAGED `POLARDOT_COMMA .KEEP(KEEP))
      end else if (DESIGN == 4 || DESIGN == 5) begin : g_ikedo
        `POLARDOT_DUT(g_dut, polardot_polar, `POLARDOT_COMMA .FORMULA(3) `POLARDOT_COMMA .ONE_PROM(DESIGN - 4) `POLARDOT_STAGED `POLARDOT_COMMA .KEEP(KEEP))
      end else if (DESIGN == 6 || DESIGN == 7) begin : g_pts
        `POLARDOT_DUT(g_dut, polardot_polar, `POLARDOT_COMMA .FORMULA(5) `POLARDOT_COMMA .ONE_PROM(DESIGN - 6) `POLARDOT_STAGED)
      end else if (DESIGN == 8 || DESIGN == 9) begin : g_paper
        `POLARDOT_DUT(g_dut, polardot_polar, `POLARDOT_COMMA .FORMULA(7) `POLARDOT_COMMA .ONE_PROM(DESIGN - 8) `POLARDOT_STAGED)
      end else begin : g_paper_fast
        `POLARDOT_DUT(g_dut, polardot_paper_fast, )
        always @(posedge clk) begin
          if (rst_n && trace_fd != 0) begin
            $fwrite(trace_fd, "  %0h %0h %0d %0d %0d %0d %0d %0d %0h\n",
                    g_dut.u_dut.u_polar.u_shell.held_q, g_dut.u_dut.u_polar.u_shell.cos_q,
                    g_dut.u_dut.u_polar.u_shell.g_copies.valid_q,
                    g_dut.u_dut.u_polar.u_shell.u_out.g_stages.valid_q,
                    g_dut.u_dut.u_polar.g_paper.u_combine.sum4_m,
                    g_dut.u_dut.u_polar.g_paper.u_combine.sum5_m,
                    g_dut.u_dut.u_polar.g_paper.u_combine.g2_m,
                    g_dut.u_dut.u_polar.g_paper.u_combine.g2_p,
                    g_dut.u_dut.u_polar.g_paper.u_combine.u_mul1.pp_q);
          end
        end
      end
    end else if (DESIGN == 11) begin : g_cart
      polardot_cart #(
          .COS_W(COS_W), .STAGES(STAGES), .MUL_CHUNKS(MUL_CHUNKS)
      ) u_dut (
          .clk_i(clk), .rst_ni(rst_n), .in_valid_i(in_valid), .in_ready_o(in_ready),
          .nx_i(vec[5*CW+:CW]), .ny_i(vec[4*CW+:CW]), .nz_i(vec[3*CW+:CW]),
          .lx_i(vec[2*CW+:CW]), .ly_i(vec[CW+:CW]), .lz_i(vec[0+:CW]),
          .out_valid_o(out_valid), .out_ready_i(out_ready), .dot_o(dot));
    end else begin : g_pipe
      `POLARDOT_DUT(g_dut, polardot_pipe, )
      always @(posedge clk) begin
        if (rst_n && trace_fd != 0) begin
          $fwrite(trace_fd, "  %0d %0d %0d %0d %0d %0d %0d %0d %0d\n", g_dut.u_dut.rg1_q,
                  g_dut.u_dut.rg2_q, g_dut.u_dut.rg3_q, g_dut.u_dut.rg4_q, g_dut.u_dut.rg5_q,
                  g_dut.u_dut.rg6_q, g_dut.u_dut.rg7_q, g_dut.u_dut.u_shell.g_copies.valid_q,
                  g_dut.u_dut.dot_q);
        end
      end
    end
  endgenerate

  reg [VEC_W-1:0] vectors[0:MAX_N-1];
  reg [8*512-1:0] vectors_file, results_file, trace_file;
  integer n, seed, stall_in, stall_out, fd;
  integer sent = 0, received = 0, clocks = 0, xz_clocks = 0, held_errors = 0;
  integer reset_clocks, reset_seen = 0, reset_errors = 0;
  reg [VEC_W-1:0] poison;
  reg last_held = 1'b0;
  reg signed [COS_W+1:0] last_dot = 0;

  function automatic chance(input integer percent);
    begin
      chance = ($unsigned($random(seed)) % 100) < percent;
    end
  endfunction

  initial begin
    if (!$value$plusargs("vectors=%s", vectors_file)) $fatal(1, "tb_polardot: +vectors=FILE missing");
    if (!$value$plusargs("results=%s", results_file)) $fatal(1, "tb_polardot: +results=FILE missing");
    if (!$value$plusargs("n=%d", n)) $fatal(1, "tb_polardot: +n=N missing");
    if (n > MAX_N) $fatal(1, "tb_polardot: n > MAX_N");
    if (!$value$plusargs("seed=%d", seed)) seed = 1;
    if (!$value$plusargs("stall_in=%d", stall_in)) stall_in = 0;
    if (!$value$plusargs("stall_out=%d", stall_out)) stall_out = 0;
    if (!$value$plusargs("reset_clocks=%d", reset_clocks)) reset_clocks = 2;
    if ($value$plusargs("poison=%h", poison)) begin
      vec = poison;
      in_valid = 1'b1;
    end
    $readmemh(vectors_file, vectors, 0, n - 1);
    fd = $fopen(results_file, "w");
    if (fd == 0) $fatal(1, "tb_polardot: cannot write results");
    if ($value$plusargs("trace=%s", trace_file)) begin
      trace_fd = $fopen(trace_file, "w");
      if (trace_fd == 0) $fatal(1, "tb_polardot: cannot write the trace");
    end
    #1 rst_n = 1'b0;
    repeat (reset_clocks) @(posedge clk);
    rst_n    <= 1'b1;
    in_valid <= 1'b0;  // the source forgets the vector it offered in reset
  end

  // Driver: valid never waits for ready and stays up until taken.
  always @(posedge clk) begin
    if (rst_n) begin
      if (in_valid && in_ready) sent = sent + 1;
      if (!(in_valid && !in_ready)) begin
        if (sent < n && !chance(stall_in)) begin
          vec <= vectors[sent];
          in_valid <= 1'b1;
        end else begin
          in_valid <= 1'b0;
        end
      end
    end
  end

  // Reset: nothing taken, nothing offered (in_ready and out_valid exactly 0).
  always @(posedge clk) begin
    if (!rst_n) begin
      reset_seen = reset_seen + 1;
      if (in_ready !== 1'b0 || out_valid !== 1'b0) reset_errors = reset_errors + 1;
    end
  end

  // Monitor: results, hold-while-stalled, X/Z after reset.
  always @(posedge clk) begin
    if (rst_n) begin
      if (trace_fd != 0) $fwrite(trace_fd, "%0d %0d %0d %0d %0d\n", in_valid, in_ready, out_valid, out_ready, dot);
      clocks = clocks + 1;
      if (^{in_ready, out_valid, dot} === 1'bx) xz_clocks = xz_clocks + 1;
      if (last_held && (!out_valid || dot !== last_dot)) held_errors = held_errors + 1;
      if (out_valid && out_ready) begin
        $fwrite(fd, "%0d\n", dot);
        received = received + 1;
      end
      last_held = out_valid && !out_ready;
      last_dot = dot;
      out_ready <= !chance(stall_out);
      if (received == n) begin
        $fclose(fd);
        if (trace_fd != 0) $fclose(trace_fd);
        $display("tb_polardot: design %0d, %0d vectors, %0d results, %0d clocks, %0d x/z, %0d hold errors, %0d of %0d reset clocks ready or valid",
                 DESIGN, sent, received, clocks, xz_clocks, held_errors, reset_errors, reset_seen);
        $finish;
      end
      if (clocks > 20 * n + 1000) begin
        $display("tb_polardot: TIMEOUT after %0d clocks, %0d of %0d results", clocks, received, n);
        $fclose(fd);
        if (trace_fd != 0) $fclose(trace_fd);
        $finish;
      end
    end
  end
endmodule
`default_nettype wire
