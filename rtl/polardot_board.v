// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_board: the block on a board, fed over a UART (docs/board.md):
// vector frames in, result frames out (docs/formats.md, "The UART frames"),
// the same for both boards' tops (board/icebreaker/, board/hx8k/).
//
//   rx_i --> u_uart_rx --> u_frame_rx --vectors--> u_vec_fifo --> u_axis --\
//                              |  \--queries, drops--> u_note_fifo --\     |
//                              \--events--> counters                 v     v
//   tx_o <-- u_uart_tx <-- (rts_ni) <-------------------------- u_frame_tx
//
// u_axis is polardot_axis around the block DESIGN; a vector's sequence
// number rides through it as tid, beside its result.
//
// Flow (docs/board.md, "Flow control"): the UART cannot be told to wait, so
// a vector frame that arrives while u_vec_fifo (VEC_DEPTH vectors) is full
// is dropped and answered with notice 4 (overflow).  A host that keeps at
// most VEC_DEPTH vectors unanswered never sees one: each of its vectors is
// either in u_vec_fifo, in the block, or answered.  cts_no (high: do not
// send) rises while u_vec_fifo has 2 places or fewer left, for a host with
// hardware flow control, and rts_ni high (the host cannot take more) holds
// the transmitter between bytes; results then wait in the block, vectors in
// u_vec_fifo.  Notices wait in u_note_fifo (32 places): as sequence
// numbers are 6 bits, a host has at most 32 frames unanswered
// (docs/formats.md), so each of them finds a place there, and every frame
// is answered, with its result or its notice, even when the host ignores
// the window and CTS.  A notice that still finds it full (a host with more
// than 32 frames unanswered) is only counted.
//
// Counters (14 bits each, from reset, stopping at 16383; a status query
// returns them): framing errors, bad check bytes, short frames, stray
// bytes, overflows.  err_led_o is high once any of them is not 0;
// act_led_o is high for ACT_HOLD clocks after each result.
//
// Parameters
//   DESIGN     the block: 0 polardot_fig2, 1 polardot_pipe, 2 polardot_paper_fast
//   ANGLE_W, COS_W, PROM_FILE   the block's (rtl/polardot_axis.v)
//   CLK_HZ     the clock's frequency, [1 MHz, 400 MHz]
//   BAUD       the UART's bits per second; CLK_HZ / BAUD, rounded, is the
//              clocks per bit, at least 4, within 2 % of the exact ratio
//   VEC_DEPTH  vectors u_vec_fifo holds, [4, 64]
//   ACT_HOLD   clocks act_led_o stays high after a result, [1, 2^25]
//
// Ports
//   clk_i, rst_ni   1   clock, asynchronous reset (active low)
//   rx_i            1   UART from the host (idle high; asynchronous)
//   tx_o            1   UART to the host (idle high; a register)
//   rts_ni          1   the host can take bytes when low (tie low without flow control)
//   cts_no          1   the board can take frames when low (a register's inverse:
//                       high from configuration, in reset and while u_vec_fifo is nearly full)
//   err_led_o       1   an error was counted since reset
//   act_led_o       1   a result left within the last ACT_HOLD clocks
module polardot_board #(
    parameter integer DESIGN    = 0,
    parameter integer ANGLE_W   = 12,
    parameter integer COS_W     = 12,
    parameter         PROM_FILE = "",
    parameter integer CLK_HZ    = 48000000,
    parameter integer BAUD      = 3000000,
    parameter integer VEC_DEPTH = 16,
    parameter integer ACT_HOLD  = CLK_HZ / 20
) (
    input  wire clk_i,
    input  wire rst_ni,
    input  wire rx_i,
    output wire tx_o,
    input  wire rts_ni,
    output wire cts_no,
    output wire err_led_o,
    output wire act_led_o
);

  localparam integer ClksPerBit = (CLK_HZ + BAUD / 2) / BAUD;  // clocks per UART bit
  localparam integer BaudDiff = ClksPerBit * BAUD - CLK_HZ;  // Hz the bit rate is off by
  localparam integer BaudErrPermille = (BaudDiff < 0 ? -BaudDiff : BaudDiff) / (CLK_HZ / 1000);

  polardot_check_range #(
      .MODULE("polardot_board"),
      .NAME  ("CLK_HZ"),
      .VALUE (CLK_HZ),
      .MIN   (1000000),
      .MAX   (400000000)
  ) u_check_clk ();
  polardot_check_range #(
      .MODULE("polardot_board"),
      .NAME  ("CLK_HZ / BAUD"),
      .VALUE (ClksPerBit),
      .MIN   (4),
      .MAX   (65535)
  ) u_check_baud ();
  polardot_check_range #(
      .MODULE("polardot_board"),
      .NAME  ("the baud rate's error in per mille"),
      .VALUE (BaudErrPermille),
      .MIN   (0),
      .MAX   (20)
  ) u_check_baud_err ();
  polardot_check_range #(
      .MODULE("polardot_board"),
      .NAME  ("VEC_DEPTH"),
      .VALUE (VEC_DEPTH),
      .MIN   (4),
      .MAX   (64)
  ) u_check_depth ();
  polardot_check_range #(
      .MODULE("polardot_board"),
      .NAME  ("ACT_HOLD"),
      .VALUE (ACT_HOLD),
      .MIN   (1),
      .MAX   (1 << 25)
  ) u_check_act ();

  localparam integer WordW = 4 * ANGLE_W;  // a vector frame's word {beta_l, alpha_l, beta_n, alpha_n}
  localparam integer FieldW = 8 * ((ANGLE_W + 7) / 8);  // polardot_axis's field per angle
  localparam integer OutW = 8 * ((COS_W + 2 + 7) / 8);  // polardot_axis's result bus
  localparam integer DotW = COS_W + 2;  // the result: COS_W+2 bits signed, x 2^-COS_W
  localparam integer CountW = 14;  // each error counter
  localparam integer VecCountW = $clog2(VEC_DEPTH + 1);  // u_vec_fifo's words, 0..VEC_DEPTH
  localparam integer CtsAtI = VEC_DEPTH - 2;
  localparam [VecCountW-1:0] CtsAt = CtsAtI[VecCountW-1:0];  // cts_no rises at this many words
  localparam integer ActW = (ACT_HOLD > 0) ? $clog2(ACT_HOLD + 1) : 1;  // counts 0..ACT_HOLD
  localparam [ActW-1:0] ActHold = ACT_HOLD[ActW-1:0];
  localparam [2:0] CodeStatus = 3'd0, CodeOverflow = 3'd4;
  localparam integer NoteDepth = 32;  // u_note_fifo: a host's most unanswered frames

  // ------------------------------------------------------------- the frames in
  wire [7:0] rx_byte;
  wire rx_valid, rx_frame_err;
  polardot_uart_rx #(
      .CLKS_PER_BIT(ClksPerBit)
  ) u_uart_rx (
      .clk_i      (clk_i),
      .rst_ni     (rst_ni),
      .rx_i       (rx_i),
      .data_o     (rx_byte),
      .valid_o    (rx_valid),
      .frame_err_o(rx_frame_err)
  );

  wire vec_valid, query_valid, rx_note_valid;
  wire [5:0] rx_seq;
  wire [WordW-1:0] rx_word;
  wire [2:0] rx_note_code;
  wire ev_frame_err, ev_bad_check, ev_short, ev_stray;
  polardot_frame_rx #(
      .ANGLE_W(ANGLE_W)
  ) u_frame_rx (
      .clk_i         (clk_i),
      .rst_ni        (rst_ni),
      .byte_valid_i  (rx_valid),
      .byte_i        (rx_byte),
      .frame_err_i   (rx_frame_err),
      .vec_valid_o   (vec_valid),
      .query_valid_o (query_valid),
      .seq_o         (rx_seq),
      .word_o        (rx_word),
      .note_valid_o  (rx_note_valid),
      .note_code_o   (rx_note_code),
      .ev_frame_err_o(ev_frame_err),
      .ev_bad_check_o(ev_bad_check),
      .ev_short_o    (ev_short),
      .ev_stray_o    (ev_stray)
  );

  // ------------------------------------------------------------ the vectors
  wire vec_full, vec_empty;
  wire [6+WordW-1:0] vec_head;  // {seq, word}
  wire overflow = vec_valid && vec_full;  // a good vector with no place: dropped
  wire s_tready;
  wire vec_pop = !vec_empty && s_tready;
  polardot_fifo #(
      .WIDTH(6 + WordW),
      .DEPTH(VEC_DEPTH)
  ) u_vec_fifo (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .push_i (vec_valid && !vec_full),
      .data_i ({rx_seq, rx_word}),
      .pop_i  (vec_pop),
      .data_o (vec_head),
      .full_o (vec_full),
      .empty_o(vec_empty)
  );

  // u_vec_fifo's words, for cts_no.
  reg [VecCountW-1:0] vec_count_q;
  reg cts_q;  // the board can take frames; 0 from configuration and in reset
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      vec_count_q <= {VecCountW{1'b0}};
      cts_q       <= 1'b0;
    end else begin
      if ((vec_valid && !vec_full) && !vec_pop) vec_count_q <= vec_count_q + 1'b1;
      else if (!(vec_valid && !vec_full) && vec_pop) vec_count_q <= vec_count_q - 1'b1;
      cts_q       <= (vec_count_q < CtsAt);
    end
  end

  // ---------------------------------------------------------------- the block
  reg [4*FieldW-1:0] s_tdata;  // the four codes, each in the low bits of its field
  integer f;
  always @* begin
    s_tdata = {4 * FieldW{1'b0}};
    for (f = 0; f < 4; f = f + 1) s_tdata[f*FieldW+:ANGLE_W] = vec_head[f*ANGLE_W+:ANGLE_W];
  end

  wire m_tvalid, m_tready;
  wire [OutW-1:0] m_tdata;
  wire [5:0] m_tid;
  wire unused_tlast;
  wire [0:0] unused_tuser;
  polardot_axis #(
      .DESIGN   (DESIGN),
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .PROM_FILE(PROM_FILE),
      .LAST_EN  (0),
      .ID_EN    (1),
      .ID_W     (6),
      .USER_EN  (0),
      .USER_W   (1),
      .DEPTH    (8)
  ) u_axis (
      .clk_i        (clk_i),
      .rst_ni       (rst_ni),
      .s_axis_tvalid(!vec_empty),
      .s_axis_tready(s_tready),
      .s_axis_tdata (s_tdata),
      .s_axis_tlast (1'b0),
      .s_axis_tid   (vec_head[WordW+:6]),
      .s_axis_tuser (1'b0),
      .m_axis_tvalid(m_tvalid),
      .m_axis_tready(m_tready),
      .m_axis_tdata (m_tdata),
      .m_axis_tlast (unused_tlast),
      .m_axis_tid   (m_tid),
      .m_axis_tuser (unused_tuser)
  );
  generate
    if (OutW > DotW) begin : g_sign
      wire [OutW-DotW-1:0] unused_sign = m_tdata[OutW-1:DotW];  // the sign extension
    end
  endgenerate

  // ------------------------------------------------------------ the notices
  wire note_push = rx_note_valid || query_valid || overflow;  // at most one a clock
  wire [2:0] note_code = query_valid ? CodeStatus : overflow ? CodeOverflow : rx_note_code;
  wire note_full, note_empty, note_pop;
  wire [8:0] note_head;  // {code, seq}
  polardot_fifo #(
      .WIDTH(9),
      .DEPTH(NoteDepth)
  ) u_note_fifo (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .push_i (note_push && !note_full),
      .data_i ({note_code, rx_seq}),
      .pop_i  (note_pop),
      .data_o (note_head),
      .full_o (note_full),
      .empty_o(note_empty)
  );

  // ------------------------------------------------------------ the counters
  reg [CountW-1:0] frame_errs_q, bad_checks_q, shorts_q, strays_q, overflows_q;
  localparam [CountW-1:0] Top = {CountW{1'b1}};
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      frame_errs_q <= {CountW{1'b0}};
      bad_checks_q <= {CountW{1'b0}};
      shorts_q     <= {CountW{1'b0}};
      strays_q     <= {CountW{1'b0}};
      overflows_q  <= {CountW{1'b0}};
    end else begin
      if (ev_frame_err && frame_errs_q != Top) frame_errs_q <= frame_errs_q + 1'b1;
      if (ev_bad_check && bad_checks_q != Top) bad_checks_q <= bad_checks_q + 1'b1;
      if (ev_short && shorts_q != Top) shorts_q <= shorts_q + 1'b1;
      if (ev_stray && strays_q != Top) strays_q <= strays_q + 1'b1;
      if (overflow && overflows_q != Top) overflows_q <= overflows_q + 1'b1;
    end
  end
  wire [5*CountW-1:0] counters = {overflows_q, strays_q, shorts_q, bad_checks_q, frame_errs_q};

  // ----------------------------------------------------------- the frames out
  wire note_ready, byte_valid, uart_ready;
  wire [7:0] tx_byte;
  reg [1:0] rts_sync_q;  // rts_ni through two flip-flops
  wire host_ready = !rts_sync_q[1];
  assign note_pop = !note_empty && note_ready;
  polardot_frame_tx #(
      .COS_W(COS_W)
  ) u_frame_tx (
      .clk_i       (clk_i),
      .rst_ni      (rst_ni),
      .res_valid_i (m_tvalid),
      .res_ready_o (m_tready),
      .res_seq_i   (m_tid),
      .res_dot_i   (m_tdata[DotW-1:0]),
      .note_valid_i(!note_empty),
      .note_ready_o(note_ready),
      .note_seq_i  (note_head[5:0]),
      .note_code_i (note_head[8:6]),
      .counters_i  (counters),
      .byte_valid_o(byte_valid),
      .byte_ready_i(uart_ready && host_ready),
      .byte_o      (tx_byte)
  );
  polardot_uart_tx #(
      .CLKS_PER_BIT(ClksPerBit)
  ) u_uart_tx (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .data_i (tx_byte),
      .valid_i(byte_valid && host_ready),
      .ready_o(uart_ready),
      .tx_o   (tx_o)
  );

  // ------------------------------------------------------- LEDs, flow control
  reg err_q;
  reg [ActW-1:0] act_q;  // clocks act_led_o stays high
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rts_sync_q <= 2'b11;
      err_q      <= 1'b0;
      act_q      <= {ActW{1'b0}};
    end else begin
      rts_sync_q <= {rts_sync_q[0], rts_ni};
      err_q      <= (counters != {5 * CountW{1'b0}});
      if (m_tvalid && m_tready) act_q <= ActHold;
      else if (act_q != 0) act_q <= act_q - 1'b1;
    end
  end

  assign cts_no    = !cts_q;
  assign err_led_o = err_q;
  assign act_led_o = (act_q != 0);

endmodule
`default_nettype wire
