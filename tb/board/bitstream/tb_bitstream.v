// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// tb_bitstream: the bitstream of a board, as icebox_vlog turns the placed
// and routed .asc back into Verilog (board/bitstream_sim.py), driven through
// its UART pins like the host would: vector and status frames into RX bit
// by bit, the reply frames decoded from TX and compared byte for byte with
// those board/bitstream_sim.py computed from the golden model.
//
//   frames.hex --> host UART (CLKS_PER_BIT) --> RX  [DUT: the .asc]  TX -->
//   host UART receiver (mid-bit sampling, stop bit checked) --> frames -->
//   results in order against results.hex, notices in order against notices.hex
//
// The PLL is bypassed: icebox_vlog keeps it as a cell, and the script renames
// that cell to tb_pll_passthru below, a pass-through model (output = its
// reference clock or pad, LOCK = 1), so the clock this bench drives on CLK is
// the PLL's output, CLK_HZ of the build.  The model checks the PLL's divisors
// in the bitstream against icepll's (+divr, +divf, +divq) and CLK_HZ.
//
// The host keeps at most +window frames unanswered (the board's vector FIFO).
// On the HX8K it drives RTS_N low (ready) and starts no byte while CTS_N is
// high (CTS_N must be low once the board is out of reset); with
// +rts_pause_at=F it raises RTS_N for +rts_pause_bits bit times after sending
// frame F, and a start bit on TX later than one bit time after RTS_N rose is
// an error (the board holds its transmitter between bytes,
// rtl/polardot_board.v).
//
// A frame whose length byte has its top bit set is a barrier: the host waits
// for the replies to every frame sent so far before it sends the next (so a
// status reply's counters cannot include frames sent after its query).
//
// Plusargs: +clks_per_bit +clk_hz +frames +nframes +results +nresults
// +notices +nnotices +window +divr +divf +divq +idle (clocks before the first
// frame: the board's power-on reset) [+rts_pause_at +rts_pause_bits]
// [+max_clocks].  The last line is "tb_bitstream: PASS|FAIL key=value ...".
//
// Defines: BOARD_HX8K or BOARD_ICEBREAKER (the pins), DUT (the module name).
`timescale 1ns / 1ps

module tb_bitstream;

  localparam integer MaxFrames = 8192;
  localparam integer MaxNotices = 64;

  // ---------------------------------------------------------------- options
  integer clks_per_bit, clk_hz, nframes, nresults, nnotices, window, idle_clocks;
  integer divr, divf, divq, rts_pause_at, rts_pause_bits, max_clocks;
  reg [8*512-1:0] frames_file, results_file, notices_file;

  reg [79:0] frames[0:MaxFrames-1];  // {wait, length (7 bits), bytes first to last, 0-padded}
  reg [31:0] results[0:MaxFrames-1];  // a result frame's 4 bytes
  reg [111:0] notices[0:MaxNotices-1];  // {length, bytes first to last, 0-padded}

  // ---------------------------------------------------------------- pins
  reg clk = 1'b0;
  reg rx = 1'b1;
  wire tx;
  integer cycle = 0;
  always #1 clk = ~clk;
  always @(posedge clk) cycle <= cycle + 1;

`ifdef BOARD_HX8K
  reg rts_n = 1'b0;
  wire cts_n;
  wire [7:0] led;
  `DUT dut (
      .CLK  (clk),
      .RX   (rx),
      .TX   (tx),
      .RTS_N(rts_n),
      .CTS_N(cts_n),
      .LED  (led)
  );
`else
  reg rts_n = 1'b0;  // no RTS on this board: the host is always ready
  reg btn_n = 1'b1;  // the reset button, not pressed
  wire ledr_n, ledg_n;
  `DUT dut (
      .CLK   (clk),
      .RX    (rx),
      .TX    (tx),
      .BTN_N (btn_n),
      .LEDR_N(ledr_n),
      .LEDG_N(ledg_n)
  );
`endif

  // ---------------------------------------------------------------- scoreboard
  integer sent = 0, received = 0, nres = 0, nnot = 0;
  integer res_mismatches = 0, note_mismatches = 0, spurious = 0, bad_frames = 0;
  integer framing = 0, rts_violations = 0, pll_errors = 0, not_ready = 0;
  reg done_sending = 1'b0;
  integer rts_rose_at = -1;
  integer rts_held = -1;  // replies still waiting when RTS_N fell again

  function integer get_int(input [8*64-1:0] name, input integer dflt);
    integer v;
    begin
      if ($value$plusargs(name, v)) get_int = v;
      else get_int = dflt;
    end
  endfunction

  initial begin
    clks_per_bit   = get_int("clks_per_bit=%d", 16);
    clk_hz         = get_int("clk_hz=%d", 48000000);
    nframes        = get_int("nframes=%d", 0);
    nresults       = get_int("nresults=%d", 0);
    nnotices       = get_int("nnotices=%d", 0);
    window         = get_int("window=%d", 16);
    idle_clocks    = get_int("idle=%d", 4096);
    divr           = get_int("divr=%d", -1);
    divf           = get_int("divf=%d", -1);
    divq           = get_int("divq=%d", -1);
    rts_pause_at   = get_int("rts_pause_at=%d", -1);
    rts_pause_bits = get_int("rts_pause_bits=%d", 0);
    max_clocks     = get_int("max_clocks=%d", 0);
    if (!$value$plusargs("frames=%s", frames_file) || !$value$plusargs("results=%s", results_file)
        || !$value$plusargs("notices=%s", notices_file)) begin
      $display("tb_bitstream: FAIL: +frames, +results and +notices are needed");
      $finish;
    end
    if (nframes > MaxFrames || nresults > MaxFrames || nnotices > MaxNotices) begin
      $display("tb_bitstream: FAIL: too many frames for the bench's memories");
      $finish;
    end
    $readmemh(frames_file, frames, 0, nframes - 1);
    $readmemh(results_file, results, 0, nresults - 1);
    $readmemh(notices_file, notices, 0, nnotices - 1);
    // a run that sends nothing for long is stuck: 400 bit times a frame, more than enough
    if (max_clocks == 0) max_clocks = idle_clocks + (nframes + 4) * 400 * clks_per_bit
                                      + rts_pause_bits * clks_per_bit;
    $display("tb_bitstream: %0d frames, %0d results, %0d notices expected; %0d clocks per bit at %0d Hz",
             nframes, nresults, nnotices, clks_per_bit, clk_hz);
  end

  // ---------------------------------------------------------------- host -> board
  // CTS_N (HX8K): like the FT2232H with hardware flow control, the host
  // starts no byte while the board's CTS_N is high
  integer cts_wait_clocks = 0;
  task wait_cts;
    begin
`ifdef BOARD_HX8K
      while (cts_n !== 1'b0) begin
        @(posedge clk);
        cts_wait_clocks = cts_wait_clocks + 1;
      end
`endif
    end
  endtask

  task send_byte(input [7:0] b);
    integer i;
    begin
      wait_cts;
      rx <= 1'b0;  // start bit
      repeat (clks_per_bit) @(posedge clk);
      for (i = 0; i < 8; i = i + 1) begin
        rx <= b[i];
        repeat (clks_per_bit) @(posedge clk);
      end
      rx <= 1'b1;  // stop bit
      repeat (clks_per_bit) @(posedge clk);
    end
  endtask

  integer fi, k, len;
  initial begin : host_tx
    #0;
    repeat (idle_clocks) @(posedge clk);
`ifdef BOARD_HX8K
    if (cts_n !== 1'b0) begin
      $display("tb_bitstream: NOT READY: CTS_N is %b after %0d clocks", cts_n, idle_clocks);
      not_ready = not_ready + 1;
    end
`endif
    for (fi = 0; fi < nframes; fi = fi + 1) begin
      while (sent - received >= window) @(posedge clk);
      len = frames[fi][78:72];
      for (k = 0; k < len; k = k + 1) send_byte(frames[fi][71-8*k-:8]);
      sent = sent + 1;
      if (frames[fi][79]) while (received < sent) @(posedge clk);  // wait for every reply
    end
    done_sending = 1'b1;
  end

  // RTS_N high for a while after frame +rts_pause_at (the HX8K's flow control)
  initial begin : rts_pause
    #0;
    if (rts_pause_at >= 0) begin
      wait (sent > rts_pause_at);
      rts_n <= 1'b1;
      rts_rose_at = cycle;
      $display("tb_bitstream: RTS_N high at clock %0d for %0d bit times", cycle, rts_pause_bits);
      repeat (rts_pause_bits * clks_per_bit) @(posedge clk);
      rts_n <= 1'b0;
      rts_rose_at = -1;
      rts_held = sent - received;
      $display("tb_bitstream: RTS_N low again at clock %0d, %0d replies held back", cycle, rts_held);
    end
  end

  // ---------------------------------------------------------------- board -> host
  reg [7:0] fb[0:15];  // the frame being received
  integer pos = 0, need = 0;
  reg [7:0] rbyte;
  integer i, quiet;

  task show_result(input [31:0] w, output integer seq, output integer dot);
    begin
      seq = w[29:24];
      dot = {w[14:8], w[22:16]};  // 14 bits, low 7 first
      if (dot >= 8192) dot = dot - 16384;
    end
  endtask

  task frame_done;
    reg [31:0] got;
    reg [111:0] gotn;
    integer gs, gd, es, ed, j;
    begin
      received = received + 1;
      if (fb[0][6] == 1'b0) begin  // result
        got = {fb[0], fb[1], fb[2], fb[3]};
        if (nres >= nresults) begin
          spurious = spurious + 1;
          $display("tb_bitstream: SPURIOUS result frame %h at clock %0d", got, cycle);
        end else if (got !== results[nres]) begin
          res_mismatches = res_mismatches + 1;
          show_result(got, gs, gd);
          show_result(results[nres], es, ed);
          if (res_mismatches <= 10)
            $display("tb_bitstream: MISMATCH result %0d: got %h (seq %0d, dot %0d), expected %h (seq %0d, dot %0d)",
                     nres, got, gs, gd, results[nres], es, ed);
        end
        nres = nres + 1;
        if (nres % 100 == 0) begin
          $display("tb_bitstream: %0d results at clock %0d", nres, cycle);
          $fflush;
        end
      end else begin  // notice
        gotn = {need[7:0], 104'd0};
        for (j = 0; j < need; j = j + 1) gotn[103-8*j-:8] = fb[j];
        if (nnot >= nnotices) begin
          spurious = spurious + 1;
          $display("tb_bitstream: SPURIOUS notice frame %h at clock %0d", gotn, cycle);
        end else if (gotn !== notices[nnot]) begin
          note_mismatches = note_mismatches + 1;
          $display("tb_bitstream: MISMATCH notice %0d: got %h, expected %h", nnot, gotn, notices[nnot]);
        end else begin
          $display("tb_bitstream: notice %0d as expected: seq %0d code %0d at clock %0d", nnot,
                   fb[0][5:0], fb[1], cycle);
        end
        nnot = nnot + 1;
      end
    end
  endtask

  task take_byte(input [7:0] b);
    begin
      if (b[7]) begin
        if (pos != 0) begin
          bad_frames = bad_frames + 1;
          $display("tb_bitstream: SHORT frame from the board (%0d of %0d bytes) at clock %0d", pos, need, cycle);
        end
        pos = 0;
        need = b[6] ? 3 : 4;
      end else if (pos == 0) begin
        bad_frames = bad_frames + 1;
        $display("tb_bitstream: STRAY byte %h from the board at clock %0d", b, cycle);
      end
      if (b[7] || pos != 0) begin
        fb[pos] = b;
        pos = pos + 1;
        if (pos == 2 && fb[0][7:6] == 2'b11 && b == 8'd0) need = 13;  // a status reply
        if (pos == need) begin
          frame_done;
          pos = 0;
        end
      end
    end
  endtask

  initial begin : receiver
    #0;
    // the line must first be idle (high) for a whole byte: TX may be low
    // from power-up until the board's reset sets it
    quiet = 0;
    while (quiet < 10 * clks_per_bit) begin
      @(posedge clk);
      quiet = (tx === 1'b1) ? quiet + 1 : 0;
    end
    forever begin
      @(posedge clk);
      if (tx === 1'b0) begin
        if (rts_rose_at >= 0 && cycle > rts_rose_at + clks_per_bit) begin
          rts_violations = rts_violations + 1;
          $display("tb_bitstream: RTS VIOLATION: a start bit at clock %0d, RTS_N high since %0d",
                   cycle, rts_rose_at);
        end
        repeat (clks_per_bit / 2) @(posedge clk);  // the middle of the start bit
        if (tx !== 1'b0) begin
          framing = framing + 1;
          $display("tb_bitstream: GLITCH on TX at clock %0d", cycle);
        end else begin
          for (i = 0; i < 8; i = i + 1) begin
            repeat (clks_per_bit) @(posedge clk);
            rbyte[i] = tx;
          end
          repeat (clks_per_bit) @(posedge clk);
          if (tx !== 1'b1) begin
            framing = framing + 1;
            $display("tb_bitstream: FRAMING error on TX at clock %0d", cycle);
          end
          take_byte(rbyte);
          // the rest of the stop bit: wait for the line to be high (it is)
        end
      end
    end
  end

  // ---------------------------------------------------------------- the end
  integer errors;
  initial begin : finish
    #0;
    wait (done_sending);
    // every frame answered, then 2 frames' time of silence for spurious replies
    while (received < nframes && cycle < max_clocks) @(posedge clk);
    repeat (200 * clks_per_bit) @(posedge clk);
    report;
  end

  initial begin : watchdog
    #0;
    #2;
    while (cycle < max_clocks || max_clocks == 0) @(posedge clk);
    $display("tb_bitstream: TIMEOUT at clock %0d: %0d of %0d frames sent, %0d answered", cycle, sent,
             nframes, received);
    report;
  end

  task report;
    begin
      errors = res_mismatches + note_mismatches + spurious + bad_frames + framing + rts_violations
               + pll_errors + not_ready + (nresults - nres) + (nnotices - nnot);
      if (sent != nframes) errors = errors + 1;
      $display("tb_bitstream: %s vectors=%0d results=%0d notices=%0d clocks=%0d mismatches=%0d result_mismatches=%0d notice_mismatches=%0d missing=%0d spurious=%0d bad_frames=%0d framing=%0d rts_violations=%0d rts_held=%0d cts_wait_clocks=%0d not_ready=%0d pll_errors=%0d",
               errors == 0 ? "PASS" : "FAIL", nresults, nres, nnot, cycle,
               res_mismatches + note_mismatches, res_mismatches, note_mismatches,
               (nresults - nres) + (nnotices - nnot), spurious, bad_frames, framing, rts_violations,
               rts_held, cts_wait_clocks, not_ready, pll_errors);
      $finish;
    end
  endtask

endmodule

// tb_pll_passthru: in place of the PLL cell icebox_vlog leaves in the netlist
// (SB_PLL40_CORE or SB_PLL40_PAD; board/bitstream_sim.py renames it).  Not a
// PLL: its output is its input clock (the bench drives that at the PLL's
// output frequency), LOCK is 1.  It checks the divisors the bitstream holds
// against icepll's and the frequency they give against CLK_HZ.
module tb_pll_passthru #(
    parameter PRIMITIVE                      = "SB_PLL40_CORE",
    parameter FEEDBACK_PATH                  = "SIMPLE",
    parameter DELAY_ADJUSTMENT_MODE_FEEDBACK = "FIXED",
    parameter DELAY_ADJUSTMENT_MODE_RELATIVE = "FIXED",
    parameter PLLOUT_SELECT                  = "GENCLK",
    parameter SHIFTREG_DIV_MODE              = 2'b00,
    parameter FDA_FEEDBACK                   = 4'b0000,
    parameter FDA_RELATIVE                   = 4'b0000,
    parameter DIVR                           = 4'b0000,
    parameter DIVF                           = 7'b0000000,
    parameter DIVQ                           = 3'b000,
    parameter FILTER_RANGE                   = 3'b000,
    parameter ENABLE_ICEGATE                 = 1'b0,
    parameter TEST_MODE                      = 1'b0
) (
    input  wire       REFERENCECLK,
    input  wire       PACKAGEPIN,
    output wire       PLLOUTCORE,
    output wire       PLLOUTGLOBAL,
    input  wire       EXTFEEDBACK,
    input  wire [7:0] DYNAMICDELAY,
    output wire       LOCK,
    input  wire       BYPASS,
    input  wire       RESETB,
    input  wire       LATCHINPUTVALUE,
    output wire       SDO,
    input  wire       SDI,
    input  wire       SCLK
);
  wire clk_in = (PRIMITIVE == "SB_PLL40_PAD") ? PACKAGEPIN : REFERENCECLK;
  assign PLLOUTCORE   = clk_in;
  assign PLLOUTGLOBAL = clk_in;
  assign LOCK         = 1'b1;
  assign SDO          = 1'b0;

  real f_out;
  initial begin
    #10;
    f_out = 12.0e6 * (DIVF + 1) / ((DIVR + 1) * (1 << DIVQ));
    $display("tb_bitstream: PLL %0s in the bitstream: %0s DIVR=%0d DIVF=%0d DIVQ=%0d FILTER_RANGE=%0d: %0.0f Hz from 12 MHz (bypassed here)",
             PRIMITIVE, FEEDBACK_PATH, DIVR, DIVF, DIVQ, FILTER_RANGE, f_out);
    if ((tb_bitstream.divr >= 0 && DIVR != tb_bitstream.divr) ||
        (tb_bitstream.divf >= 0 && DIVF != tb_bitstream.divf) ||
        (tb_bitstream.divq >= 0 && DIVQ != tb_bitstream.divq)) begin
      $display("tb_bitstream: PLL MISMATCH: icepll gave DIVR=%0d DIVF=%0d DIVQ=%0d", tb_bitstream.divr,
               tb_bitstream.divf, tb_bitstream.divq);
      tb_bitstream.pll_errors = tb_bitstream.pll_errors + 1;
    end
    if (f_out - tb_bitstream.clk_hz > 0.5 || tb_bitstream.clk_hz - f_out > 0.5) begin
      $display("tb_bitstream: PLL MISMATCH: it makes %0.0f Hz, the build's CLK_HZ is %0d", f_out,
               tb_bitstream.clk_hz);
      tb_bitstream.pll_errors = tb_bitstream.pll_errors + 1;
    end
    if (BYPASS !== 1'b0 || RESETB !== 1'b1) begin
      $display("tb_bitstream: PLL MISMATCH: BYPASS=%b RESETB=%b (the design runs it bypassed or in reset)",
               BYPASS, RESETB);
      tb_bitstream.pll_errors = tb_bitstream.pll_errors + 1;
    end
  end
endmodule
`default_nettype wire
