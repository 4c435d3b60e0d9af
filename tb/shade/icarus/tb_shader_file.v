// SPDX-License-Identifier: Apache-2.0
`timescale 1ns / 1ns
`default_nettype none
// tb_shader_file: an Icarus Verilog testbench (no C++) for polardot_shader.
// It reads a stimulus file, a list of pixels and AXI4-Lite transactions in
// order, drives them under random stalls and writes every pixel out and
// every response to a file, for the C++ side (tb/shade/test_shader_icarus.cpp)
// to compare with the Verilated shader's.
//
// The stimulus runs in order: a pixel is offered (after a random gap) until
// s_axis takes it; a transaction starts once every pixel before it has been
// taken, its AW and W (or AR) each raised after random delays, and the
// stream waits until its response has been taken (bready and rready are
// random too).  So a write placed after a frame's start-of-frame pixel
// applies to the next frame (docs/formats.md, "When a write takes effect"),
// whatever the stalls.  m_axis_tready is random, its rate changing every 64
// clocks among 0, +stall_out= and twice that.
//
// Checks (each failure prints a line starting with ERROR): nothing offered
// or accepted in reset (s_axis_tready, m_axis_tvalid, s_axil_awready,
// s_axil_wready, s_axil_arready, s_axil_bvalid, s_axil_rvalid low), no X or
// Z on a valid output, a stalled output (pixel, B, R) holding until taken,
// as many pixels out as in; a timeout.  The last line is "DONE <pixels>
// <clocks>" when it finished.
//
// Parameters (iverilog -P): the shader's (ANGLE_W, COS_W, UNIT, PIXEL_LH,
// BUMP_LOG2, PERT_W, SPEC_A, PROM_FILE, BUMP_FILE, SPEC_FILE) and MAX_N,
// the capacity of the stimulus memory.
//
// Plusargs (vvp)
//   +stim=FILE      one 128-bit hex word an entry ($readmemh), [127:124] the kind:
//                   1 pixel: [119:0] tdata (IN_W bits used), [120] tuser, [121] tlast
//                   2 write: [31:0] wdata, [45:32] awaddr, [51:48] wstrb
//                   3 read:  [45:32] araddr
//                   0 the end
//   +out=FILE       written: "p TDATA TUSER TLAST" a pixel out (hex, in order),
//                   "w ADDR RESP" a write's response, "r ADDR DATA RESP" a read's
//   +seed=S         seed of $random
//   +stall_in=P     percent of clocks the source holds a pixel back (and the
//                   AXI4-Lite master its valids and readies)
//   +stall_out=P    percent of clocks m_axis_tready is low (base rate)
//   +max_clocks=N   the timeout (default 4000000)
module tb_shader_file;
  parameter integer ANGLE_W = 12;
  parameter integer COS_W = 12;
  parameter integer UNIT = 0;
  parameter integer PIXEL_LH = 0;
  parameter integer BUMP_LOG2 = 5;
  parameter integer PERT_W = 8;
  parameter integer SPEC_A = 10;
  parameter PROM_FILE = "";
  parameter BUMP_FILE = "";
  parameter SPEC_FILE = "";
  parameter integer MAX_N = 1 << 17;
  localparam integer IN_W = (PIXEL_LH != 0) ? 120 : 56;

  reg clk = 1'b0;
  reg rst_n = 1'b1;  // falls at time 1, before the first edge
  always #5 clk = ~clk;

  // ------------------------------------------------------------ the DUT
  reg             s_valid = 1'b0, s_user = 1'b0, s_last = 1'b0;
  reg  [IN_W-1:0] s_data = {IN_W{1'b0}};
  wire            s_ready;
  wire            m_valid, m_user, m_last;
  reg             m_ready = 1'b0;
  wire [    23:0] m_data;
  reg             aw_valid = 1'b0, w_valid = 1'b0, b_ready = 1'b0, ar_valid = 1'b0, r_ready = 1'b0;
  reg  [    13:0] aw_addr = 14'd0, ar_addr = 14'd0;
  reg  [    31:0] w_data = 32'd0;
  reg  [     3:0] w_strb = 4'd0;
  wire            aw_ready, w_ready, b_valid, ar_ready, r_valid;
  wire [     1:0] b_resp, r_resp;
  wire [    31:0] r_data;

  polardot_shader #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .UNIT     (UNIT),
      .PIXEL_LH (PIXEL_LH),
      .BUMP_LOG2(BUMP_LOG2),
      .PERT_W   (PERT_W),
      .SPEC_A   (SPEC_A),
      .PROM_FILE(PROM_FILE),
      .BUMP_FILE(BUMP_FILE),
      .SPEC_FILE(SPEC_FILE)
  ) u_dut (
      .clk_i         (clk),
      .rst_ni        (rst_n),
      .s_axis_tvalid (s_valid),
      .s_axis_tready (s_ready),
      .s_axis_tdata  (s_data),
      .s_axis_tuser  (s_user),
      .s_axis_tlast  (s_last),
      .m_axis_tvalid (m_valid),
      .m_axis_tready (m_ready),
      .m_axis_tdata  (m_data),
      .m_axis_tuser  (m_user),
      .m_axis_tlast  (m_last),
      .s_axil_awvalid(aw_valid),
      .s_axil_awready(aw_ready),
      .s_axil_awaddr (aw_addr),
      .s_axil_wvalid (w_valid),
      .s_axil_wready (w_ready),
      .s_axil_wdata  (w_data),
      .s_axil_wstrb  (w_strb),
      .s_axil_bvalid (b_valid),
      .s_axil_bready (b_ready),
      .s_axil_bresp  (b_resp),
      .s_axil_arvalid(ar_valid),
      .s_axil_arready(ar_ready),
      .s_axil_araddr (ar_addr),
      .s_axil_rvalid (r_valid),
      .s_axil_rready (r_ready),
      .s_axil_rdata  (r_data),
      .s_axil_rresp  (r_resp)
  );

  // ------------------------------------------------------------ plusargs
  reg [127:0] stim[0:MAX_N-1];
  reg [8*1024-1:0] stim_path, out_path;
  integer seed = 1, stall_in = 0, stall_out = 0, max_clocks = 4000000;
  integer out_fd = 0, errors = 0, clocks = 0;
  integer pc = 0, pixels_in = 0, pixels_out = 0;
  reg done = 1'b0;  // the stimulus's end reached

  initial begin
    if (!$value$plusargs("stim=%s", stim_path)) $fatal(1, "tb_shader_file: +stim=FILE is needed");
    if (!$value$plusargs("out=%s", out_path)) $fatal(1, "tb_shader_file: +out=FILE is needed");
    if (!$value$plusargs("seed=%d", seed)) seed = 1;
    if (!$value$plusargs("stall_in=%d", stall_in)) stall_in = 0;
    if (!$value$plusargs("stall_out=%d", stall_out)) stall_out = 0;
    if (!$value$plusargs("max_clocks=%d", max_clocks)) max_clocks = 4000000;
    $readmemh(stim_path, stim);
    out_fd = $fopen(out_path, "w");
    if (out_fd == 0) $fatal(1, "tb_shader_file: cannot write %0s", out_path);
    #1 rst_n = 1'b0;
    repeat (4) @(posedge clk);
    @(negedge clk) rst_n = 1'b1;
  end

  // ------------------------------------------------------------ random
  // Each clock: one draw for the source, one for each AXI4-Lite valid or
  // ready, one for m_axis_tready; the sink's rate changes every 64 clocks.
  integer r_src, r_aw, r_w, r_b, r_ar, r_r, r_sink, sink_rate = 0;
  function automatic go(input integer draw, input integer percent);
    go = ((draw & 32'h7fffffff) % 100) >= percent;
  endfunction

  // ------------------------------------------------------------ the sequencer
  wire [  3:0] kind = stim[pc][127:124];
  reg          op_active = 1'b0, aw_done = 1'b0, w_done = 1'b0, ar_done = 1'b0;
  integer      next;

  always @(posedge clk) begin
    r_src = $random(seed);
    r_aw = $random(seed);
    r_w = $random(seed);
    r_b = $random(seed);
    r_ar = $random(seed);
    r_r = $random(seed);
    r_sink = $random(seed);
    if (clocks % 64 == 0) begin
      case ((r_sink & 32'h7fffffff) % 3)
        0: sink_rate = 0;
        1: sink_rate = stall_out;
        default: sink_rate = (2 * stall_out > 95) ? 95 : 2 * stall_out;
      endcase
    end
    if (!rst_n) begin
      s_valid   <= 1'b0;
      aw_valid  <= 1'b0;
      w_valid   <= 1'b0;
      ar_valid  <= 1'b0;
      b_ready   <= 1'b0;
      r_ready   <= 1'b0;
      m_ready   <= 1'b0;
      op_active <= 1'b0;
    end else begin
      clocks   <= clocks + 1;
      m_ready  <= go(r_sink, sink_rate);
      // The pixels: a transfer on this edge moves on, offering the next at
      // once when it is a pixel and the source does not pause.
      if (s_valid && s_ready) begin
        pixels_in <= pixels_in + 1;
        next = pc + 1;
        pc <= next;
        if (stim[next][127:124] == 4'd1 && go(r_src, stall_in)) begin
          s_valid <= 1'b1;
          {s_last, s_user, s_data} <= {stim[next][121:120], stim[next][IN_W-1:0]};
        end else begin
          s_valid <= 1'b0;
        end
      end else if (!s_valid && kind == 4'd1 && go(r_src, stall_in)) begin
        s_valid <= 1'b1;
        {s_last, s_user, s_data} <= {stim[pc][121:120], stim[pc][IN_W-1:0]};
      end else if (!s_valid && (kind == 4'd2 || kind == 4'd3)) begin
        // A transaction: every pixel before it has been taken.
        if (!op_active) begin
          op_active <= 1'b1;
          aw_done   <= kind != 4'd2;
          w_done    <= kind != 4'd2;
          ar_done   <= kind != 4'd3;
          aw_addr   <= stim[pc][45:32];
          ar_addr   <= stim[pc][45:32];
          w_data    <= stim[pc][31:0];
          w_strb    <= stim[pc][51:48];
        end else begin
          if (aw_valid && aw_ready) begin
            aw_valid <= 1'b0;
            aw_done  <= 1'b1;
          end else if (!aw_valid && !aw_done && go(r_aw, stall_in)) begin
            aw_valid <= 1'b1;
          end
          if (w_valid && w_ready) begin
            w_valid <= 1'b0;
            w_done  <= 1'b1;
          end else if (!w_valid && !w_done && go(r_w, stall_in)) begin
            w_valid <= 1'b1;
          end
          if (ar_valid && ar_ready) begin
            ar_valid <= 1'b0;
            ar_done  <= 1'b1;
          end else if (!ar_valid && !ar_done && go(r_ar, stall_in)) begin
            ar_valid <= 1'b1;
          end
          b_ready <= kind == 4'd2 && go(r_b, stall_in);
          r_ready <= kind == 4'd3 && go(r_r, stall_in);
          if (b_valid && b_ready) begin
            $fwrite(out_fd, "w %04x %0d\n", aw_addr, b_resp);
            op_active <= 1'b0;
            b_ready   <= 1'b0;
            pc        <= pc + 1;
          end
          if (r_valid && r_ready) begin
            $fwrite(out_fd, "r %04x %08x %0d\n", ar_addr, r_data, r_resp);
            op_active <= 1'b0;
            r_ready   <= 1'b0;
            pc        <= pc + 1;
          end
        end
      end else if (!s_valid && kind == 4'd0) begin
        done <= 1'b1;
      end
    end
  end

  // ------------------------------------------------------------ the checks
  reg        m_held = 1'b0, b_held = 1'b0, r_held = 1'b0;
  reg [25:0] m_was;
  reg [ 1:0] b_was;
  reg [33:0] r_was;
  always @(posedge clk) begin
    if (!rst_n) begin
      if (s_ready !== 1'b0 || m_valid !== 1'b0 || aw_ready !== 1'b0 || w_ready !== 1'b0 ||
          ar_ready !== 1'b0 || b_valid !== 1'b0 || r_valid !== 1'b0) begin
        errors = errors + 1;
        $display("ERROR: a ready or valid is not 0 in reset, time %0t", $time);
      end
      m_held <= 1'b0;
      b_held <= 1'b0;
      r_held <= 1'b0;
    end else begin
      if (m_valid === 1'b1 && ^{m_data, m_user, m_last} === 1'bx) begin
        errors = errors + 1;
        $display("ERROR: m_axis carries X or Z while valid, clock %0d", clocks);
      end
      if (m_held && (m_valid !== 1'b1 || {m_last, m_user, m_data} !== m_was)) begin
        errors = errors + 1;
        $display("ERROR: a stalled output pixel changed or vanished, clock %0d", clocks);
      end
      if (b_held && (b_valid !== 1'b1 || b_resp !== b_was)) begin
        errors = errors + 1;
        $display("ERROR: a stalled write response changed or vanished, clock %0d", clocks);
      end
      if (r_held && (r_valid !== 1'b1 || {r_resp, r_data} !== r_was)) begin
        errors = errors + 1;
        $display("ERROR: a stalled read response changed or vanished, clock %0d", clocks);
      end
      m_held <= m_valid === 1'b1 && !m_ready;
      m_was  <= {m_last, m_user, m_data};
      b_held <= b_valid === 1'b1 && !b_ready;
      b_was  <= b_resp;
      r_held <= r_valid === 1'b1 && !r_ready;
      r_was  <= {r_resp, r_data};
      if (m_valid && m_ready) begin
        $fwrite(out_fd, "p %06x %0d %0d\n", m_data, m_user, m_last);
        pixels_out <= pixels_out + 1;
      end
    end
  end

  // ------------------------------------------------------------ the end
  always @(posedge clk) begin
    if (done && pixels_out == pixels_in) begin
      repeat (32) @(posedge clk);
      if (pixels_out != pixels_in) begin
        errors = errors + 1;
        $display("ERROR: %0d pixels out for %0d in", pixels_out, pixels_in);
      end
      $fclose(out_fd);
      $display("DONE %0d %0d errors %0d", pixels_out, clocks, errors);
      $finish;
    end
    if (clocks >= max_clocks) begin
      $display("ERROR: timeout after %0d clocks: %0d pixels in, %0d out, entry %0d", clocks,
               pixels_in, pixels_out, pc);
      $fclose(out_fd);
      $finish;
    end
  end

endmodule
`default_nettype wire
