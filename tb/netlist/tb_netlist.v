// SPDX-License-Identifier: Apache-2.0
`default_nettype none
`timescale 1ns / 1ps
// tb_netlist: a block's RTL and its iCE40 gate-level netlist (Yosys
// synth_ice40, write_verilog, top module renamed; tb/netlist/netlist.py)
// side by side in Icarus Verilog, on the same seeded random vectors under
// random input gaps and output back-pressure, with an asynchronous reset in
// the middle of the run.  Every output port of the two is compared on every
// clock, just before the rising edge (and so also during reset): every bit
// the RTL has as 0 or 1 must be the same in the netlist (an X in the RTL,
// from a register never loaded, may be anything there).  The first
// difference stops the run with
//   MISMATCH block <name> seed <s> clock <k>: port <port> rtl=<hex> netlist=<hex>
// and exit status 1.  The run ends when +n results have been taken from the
// RTL (counted from the last reset) or after +max_clocks clocks; then it
// fails (TOO FEW) unless n results came out, at least a quarter of them
// nonzero, and no handshake output was X or Z out of reset.  Otherwise it
// prints "PASS block ... results ... clocks ...".
//
// The netlist's iCE40 cells come from Yosys' cells_sim.v (compile with
// -DNO_ICE40_DEFAULT_ASSIGNMENTS); SB_RAM40_4K's INIT holds PROM1's table,
// the RTL reads PROM_FILE.
//
// Defines (iverilog -D)
//   RTL_TOP     the RTL module (polardot_fig2, polardot_pipe,
//               polardot_paper_fast, polardot_axis)
//   NET_TOP     the netlist's top module (RTL_TOP renamed)
// Parameters (iverilog -P)
//   BLOCK      the block's name in rtl/blocks.json, for the messages
//   BUS        0: the blocks' valid/ready pins (rtl/polardot_fig2.v);
//              1: the AXI4-Stream pins of polardot_axis, at its default
//              sideband (LAST_EN 1, ID_EN 0, USER_EN 0, ID_W 8, USER_W 1)
//   DESIGN     polardot_axis's DESIGN (BUS 1 only)
//   ANGLE_W, COS_W, PROM_FILE   as the block's; PROM_FILE absolute
// Plusargs (vvp)
//   +seed=S          seed of every random choice (default 1)
//   +n=N             results to take after the last reset (default 1000)
//   +max_clocks=M    give up after M clocks (default 40 * N + 1000)
//   +reset_at=K      assert rst_n again, between edges, at clock K for 3
//                    clocks (0: never; default N)
module tb_netlist;
  parameter BLOCK = "";
  parameter integer BUS = 0;
  parameter integer DESIGN = 1;
  parameter integer ANGLE_W = 12;
  parameter integer COS_W = 12;
  parameter PROM_FILE = "";

  localparam integer DotW = COS_W + 2;
  localparam integer FieldW = 8 * ((ANGLE_W + 7) / 8);  // polardot_axis's FIELD_W
  localparam integer OutW = 8 * ((COS_W + 2 + 7) / 8);  // polardot_axis's OUT_W
  localparam integer IdW = 8, UserW = 1;  // polardot_axis's defaults

  reg clk = 1'b0;
  always #5 clk = ~clk;  // rising edges at 5, 15, 25, ...
  reg rst_n = 1'b1;  // falls at time 1, before the first edge

  // What both designs are fed.
  reg in_valid = 1'b0, out_ready = 1'b0;
  reg [ANGLE_W-1:0] alpha_n = 0, beta_n = 0, alpha_l = 0, beta_l = 0;
  reg [4*FieldW-1:0] pad = 0;  // the bits of s_axis_tdata above each angle (ignored)
  reg in_last = 1'b0;
  reg [IdW-1:0] in_id = 0;
  reg [UserW-1:0] in_user = 0;

  // What each gives: index 0 the RTL, 1 the netlist.
  wire in_ready[0:1], out_valid[0:1], out_last[0:1];
  wire [OutW-1:0] out_data[0:1];  // dot_o, or m_axis_tdata
  wire [IdW-1:0] out_id[0:1];
  wire [UserW-1:0] out_user[0:1];

  generate
    if (BUS == 0) begin : g_block
      wire [DotW-1:0] dot_rtl, dot_net;
      `RTL_TOP #(.ANGLE_W(ANGLE_W), .COS_W(COS_W), .PROM_FILE(PROM_FILE)) u_rtl (
          .clk_i(clk), .rst_ni(rst_n), .in_valid_i(in_valid), .in_ready_o(in_ready[0]),
          .alpha_n_i(alpha_n), .beta_n_i(beta_n), .alpha_l_i(alpha_l), .beta_l_i(beta_l),
          .out_valid_o(out_valid[0]), .out_ready_i(out_ready), .dot_o(dot_rtl));
      `NET_TOP u_net (
          .clk_i(clk), .rst_ni(rst_n), .in_valid_i(in_valid), .in_ready_o(in_ready[1]),
          .alpha_n_i(alpha_n), .beta_n_i(beta_n), .alpha_l_i(alpha_l), .beta_l_i(beta_l),
          .out_valid_o(out_valid[1]), .out_ready_i(out_ready), .dot_o(dot_net));
      // Sign-extended, as the wrapper does; the other ports are constants.
      assign out_data[0] = {{(OutW - DotW) {dot_rtl[DotW-1]}}, dot_rtl};
      assign out_data[1] = {{(OutW - DotW) {dot_net[DotW-1]}}, dot_net};
      assign out_last[0] = 1'b1, out_last[1] = 1'b1;
      assign out_id[0] = 0, out_id[1] = 0, out_user[0] = 0, out_user[1] = 0;
    end else begin : g_axis
      wire [4*FieldW-1:0] tdata;
      genvar f;
      for (f = 0; f < 4; f = f + 1) begin : g_field
        wire [ANGLE_W-1:0] angle = (f == 0) ? alpha_n : (f == 1) ? beta_n : (f == 2) ? alpha_l : beta_l;
        if (FieldW > ANGLE_W) begin : g_pad
          assign tdata[f*FieldW+:FieldW] = {pad[f*FieldW+ANGLE_W+:FieldW-ANGLE_W], angle};
        end else begin : g_nopad
          assign tdata[f*FieldW+:FieldW] = angle;
        end
      end
      `RTL_TOP #(.DESIGN(DESIGN), .ANGLE_W(ANGLE_W), .COS_W(COS_W), .PROM_FILE(PROM_FILE)) u_rtl (
          .clk_i(clk), .rst_ni(rst_n),
          .s_axis_tvalid(in_valid), .s_axis_tready(in_ready[0]), .s_axis_tdata(tdata),
          .s_axis_tlast(in_last), .s_axis_tid(in_id), .s_axis_tuser(in_user),
          .m_axis_tvalid(out_valid[0]), .m_axis_tready(out_ready), .m_axis_tdata(out_data[0]),
          .m_axis_tlast(out_last[0]), .m_axis_tid(out_id[0]), .m_axis_tuser(out_user[0]));
      `NET_TOP u_net (
          .clk_i(clk), .rst_ni(rst_n),
          .s_axis_tvalid(in_valid), .s_axis_tready(in_ready[1]), .s_axis_tdata(tdata),
          .s_axis_tlast(in_last), .s_axis_tid(in_id), .s_axis_tuser(in_user),
          .m_axis_tvalid(out_valid[1]), .m_axis_tready(out_ready), .m_axis_tdata(out_data[1]),
          .m_axis_tlast(out_last[1]), .m_axis_tid(out_id[1]), .m_axis_tuser(out_user[1]));
    end
  endgenerate

  integer seed = 1, seed0 = 1, n = 1000, max_clocks = 0, reset_at = -1;
  integer clock = 0;  // rising edges so far
  integer results = 0, nonzero = 0, sent = 0, xz_clocks = 0;
  integer stall_in = 0, stall_out = 0, segment_left = 0;
  reg in_reset = 1'b1;
  reg taken = 1'b0;  // the last edge took the vector offered

  function automatic chance(input integer percent);
    begin
      chance = ($unsigned($random(seed)) % 100) < percent;
    end
  endfunction

  // A random angle code; one in eight a corner (0, 1, a quarter turn, half,
  // three quarters, the largest code).
  function automatic [ANGLE_W-1:0] angle(input integer dummy);
    reg [ANGLE_W-1:0] r;
    begin
      r = $random(seed);
      if (chance(12)) begin
        case ($unsigned($random(seed)) % 6)
          0: r = 0;
          1: r = 1;
          2: r = 1 << (ANGLE_W - 2);
          3: r = 1 << (ANGLE_W - 1);
          4: r = 3 << (ANGLE_W - 2);
          default: r = {ANGLE_W{1'b1}};
        endcase
      end
      angle = r;
    end
  endfunction

  // Stall rates in percent, drawn anew for each segment of 16..527 clocks:
  // runs at full rate, light and heavy stalls on either side.
  function automatic integer rate(input integer dummy);
    begin
      case ($unsigned($random(seed)) % 5)
        0, 1: rate = 0;
        2: rate = 10;
        3: rate = 50;
        default: rate = 90;
      endcase
    end
  endfunction

  task automatic new_inputs(input valid);
    begin
      in_valid = valid;
      alpha_n  = angle(0);
      beta_n   = angle(0);
      alpha_l  = angle(0);
      beta_l   = angle(0);
      pad      = {$random(seed), $random(seed), $random(seed), $random(seed)};
      in_last  = $random(seed);
      in_id    = $random(seed);
      in_user  = $random(seed);
    end
  endtask

  task automatic mismatch(input [8*16-1:0] port, input [127:0] rtl, input [127:0] net);
    begin
      $display("MISMATCH block %0s seed %0d clock %0d: port %0s rtl=%0h netlist=%0h%0s", BLOCK, seed0,
               clock, port, rtl, net, in_reset ? " (in reset)" : "");
      $fatal(1, "tb_netlist: the netlist differs from the RTL");
    end
  endtask

  // Does the netlist's value differ from the RTL's?  Every bit the RTL
  // knows (0 or 1) must be the same in the netlist, which must not be X or
  // Z there; a bit that is X in the RTL (a register never loaded, such as
  // the sideband FIFO's words: iCE40 flip-flops start at 0) may be anything.
  function automatic differs(input [127:0] rtl, input [127:0] net);
    integer i;
    begin
      differs = 1'b0;
      if (rtl !== net)
        for (i = 0; i < 128; i = i + 1)
          if ((rtl[i] === 1'b0 || rtl[i] === 1'b1) && net[i] !== rtl[i]) differs = 1'b1;
    end
  endfunction

  // Every output port, RTL against netlist.
  task automatic compare;
    begin
      if (differs(in_ready[0], in_ready[1])) mismatch(BUS ? "s_axis_tready" : "in_ready_o", in_ready[0], in_ready[1]);
      if (differs(out_valid[0], out_valid[1])) mismatch(BUS ? "m_axis_tvalid" : "out_valid_o", out_valid[0], out_valid[1]);
      if (differs(out_data[0], out_data[1])) mismatch(BUS ? "m_axis_tdata" : "dot_o", out_data[0], out_data[1]);
      if (differs(out_last[0], out_last[1])) mismatch("m_axis_tlast", out_last[0], out_last[1]);
      if (differs(out_id[0], out_id[1])) mismatch("m_axis_tid", out_id[0], out_id[1]);
      if (differs(out_user[0], out_user[1])) mismatch("m_axis_tuser", out_user[0], out_user[1]);
      // The RTL's handshakes are never X out of reset, nor its result while valid.
      if (!in_reset && (^{in_ready[0], out_valid[0]} === 1'bx
                        || (out_valid[0] === 1'b1 && ^{out_data[0], out_last[0]} === 1'bx)))
        xz_clocks = xz_clocks + 1;
    end
  endtask

  initial begin
    if (!$value$plusargs("seed=%d", seed)) seed = 1;
    seed0 = seed;  // $random(seed) changes seed
    if (!$value$plusargs("n=%d", n)) n = 1000;
    if (!$value$plusargs("max_clocks=%d", max_clocks)) max_clocks = 40 * n + 1000;
    if (!$value$plusargs("reset_at=%d", reset_at)) reset_at = n;
    #1 rst_n = 1'b0;
    new_inputs(1'b1);  // offered during reset: must not be taken
  end

  // Inputs change half a clock before the edge that samples them; the two
  // designs' outputs are compared 1 ns before that edge.
  always @(negedge clk) begin
    if (segment_left == 0) begin
      stall_in = rate(0);
      stall_out = rate(0);
      segment_left = 16 + $unsigned($random(seed)) % 512;
    end
    segment_left = segment_left - 1;
    // A vector offered stays until taken.
    if (!in_valid || taken) new_inputs(!chance(stall_in));
    out_ready = !chance(stall_out);
    // Reset again mid-run, asynchronously (between edges), for 3 clocks.
    if (reset_at > 0 && clock == reset_at) begin
      #2 rst_n = 1'b0;
      in_reset = 1'b1;
      results = 0;
      nonzero = 0;
    end
    if (clock == 3 || (reset_at > 0 && clock == reset_at + 3)) begin
      #2 rst_n = 1'b1;
    end
  end

  always @(posedge clk) begin
    if (rst_n) in_reset <= 1'b0;
  end

  always @(negedge clk) begin
    #4 compare;
  end

  // Before the edge's updates: what it takes, what it gives.
  always @(posedge clk) begin
    clock = clock + 1;
    taken = in_valid && in_ready[0] === 1'b1;
    if (taken) sent = sent + 1;
    if (!in_reset && out_valid[0] === 1'b1 && out_ready) begin
      results = results + 1;
      if (out_data[0] != 0) nonzero = nonzero + 1;
    end
    if (results >= n || clock >= max_clocks) begin
      if (results < n || 4 * nonzero < n || xz_clocks != 0) begin
        $display("TOO FEW block %0s seed %0d clock %0d: %0d results (%0d needed), %0d nonzero, %0d clocks with X or Z",
                 BLOCK, seed0, clock, results, n, nonzero, xz_clocks);
        $fatal(1, "tb_netlist: too few results, or X out of reset");
      end
      if (reset_at > 0)
        $display("PASS block %0s seed %0d: %0d results (%0d nonzero) after the reset at clock %0d, %0d clocks, %0d vectors taken, ports equal on every clock",
                 BLOCK, seed0, results, nonzero, reset_at, clock, sent);
      else
        $display("PASS block %0s seed %0d: %0d results (%0d nonzero), %0d clocks, %0d vectors taken, ports equal on every clock",
                 BLOCK, seed0, results, nonzero, clock, sent);
      $finish;
    end
  end
endmodule
