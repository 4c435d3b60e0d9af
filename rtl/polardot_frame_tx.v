// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_frame_tx: the board's frames into bytes for the UART
// (docs/formats.md, "The UART frames"): a result frame for each result, a
// notice frame for each notice, the check byte computed as the bytes leave.
//
//   res (seq, dot)       --\
//                           >-- msg_q (the frame but its check byte) --> byte_o
//   note (seq, code)     --/    crc_q over the bytes sent       --> check byte
//   counters_i (code 0: the status reply's five counters, taken at its start)
//
// One frame at a time: when idle, a waiting notice goes first, else a
// waiting result; the frame is built in one clock and sent a byte per
// byte handshake.  res_ready_o and note_ready_o are high only while idle
// (res_ready_o also needs no notice waiting); byte_valid_o is a register.
//
// Parameters
//   COS_W   PROM word width; a result frame carries the COS_W + 2-bit result
//           in ceil((COS_W + 2) / 7) bytes (the range: rtl/polardot_check.v,
//           via polardot_axis)
//
// Ports
//   clk_i, rst_ni                 1   clock, asynchronous reset (active low)
//   res_valid_i, res_ready_o      1   a result's handshake
//   res_seq_i, res_dot_i       6, COS_W+2   its vector's sequence number, its code
//   note_valid_i, note_ready_o    1   a notice's handshake
//   note_seq_i, note_code_i    6, 3   the frame it is about, the notice code
//   counters_i                   70   five 14-bit counters, the first in the low bits
//   byte_valid_o, byte_ready_i    1   the bytes' handshake (polardot_uart_tx)
//   byte_o                        8   the byte
module polardot_frame_tx #(
    parameter integer COS_W = 12,
    // derived, not to be set
    parameter integer DOT_W = COS_W + 2
) (
    input  wire             clk_i,
    input  wire             rst_ni,
    input  wire             res_valid_i,
    output wire             res_ready_o,
    input  wire [      5:0] res_seq_i,
    input  wire [DOT_W-1:0] res_dot_i,
    input  wire             note_valid_i,
    output wire             note_ready_o,
    input  wire [      5:0] note_seq_i,
    input  wire [      2:0] note_code_i,
    input  wire [   5*14-1:0] counters_i,
    output wire             byte_valid_o,
    input  wire             byte_ready_i,
    output wire [      7:0] byte_o
);

  localparam integer ResBytes = (DOT_W + 6) / 7;  // result bytes: 2 at COS_W = 12
  localparam integer ExtW = 7 * ResBytes;  // the result sign-extended, 14 bits at 12/12
  localparam integer MsgBytes = 12;  // the longest frame but its check byte: a status reply
  localparam integer MsgW = 8 * MsgBytes;
  localparam integer ResLenI = 1 + ResBytes;
  localparam [3:0] ResLen = ResLenI[3:0];  // a result frame's bytes before its check byte
  localparam [3:0] NoteLen = 4'd2;  // a drop notice's
  localparam [3:0] StatusLen = 4'd12;  // a status reply's

  reg              busy_q;  // a frame is being sent
  reg  [      3:0] left_q;  // bytes of msg_q still to send; 0: the check byte is due
  reg  [ MsgW-1:0] msg_q;  // the frame's bytes, the next in the low byte
  reg  [      6:0] crc_q;  // CRC-7 of the bytes sent

  wire             take_note = !busy_q && note_valid_i;
  wire             take_res = !busy_q && !note_valid_i && res_valid_i;

  // The frames, built from their inputs.
  wire [ ExtW-1:0] dot_ext = {{(ExtW - DOT_W) {res_dot_i[DOT_W-1]}}, res_dot_i};  // ExtW bits, x 2^-COS_W
  reg  [ MsgW-1:0] res_msg;
  reg  [ MsgW-1:0] note_msg;
  integer k;
  always @* begin
    res_msg = {MsgW{1'b0}};
    res_msg[7:0] = {2'b10, res_seq_i};
    for (k = 0; k < ResBytes; k = k + 1) res_msg[8*(k+1)+:8] = {1'b0, dot_ext[7*k+:7]};
    note_msg = {MsgW{1'b0}};
    note_msg[7:0] = {2'b11, note_seq_i};
    note_msg[15:8] = {5'd0, note_code_i};
    if (note_code_i == 3'd0) begin
      for (k = 0; k < 5; k = k + 1) begin
        note_msg[16+16*k+:8] = {1'b0, counters_i[14*k+:7]};
        note_msg[24+16*k+:8] = {1'b0, counters_i[14*k+7+:7]};
      end
    end
  end

  wire [6:0] crc_next;  // crc_q with the byte being sent
  polardot_crc7 u_crc (
      .crc_i (crc_q),
      .byte_i(msg_q[7:0]),
      .crc_o (crc_next)
  );

  wire sent = busy_q && byte_ready_i;  // the byte on byte_o leaves on this clock

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q <= 1'b0;
      left_q <= 4'd0;
      msg_q  <= {MsgW{1'b0}};
      crc_q  <= 7'd0;
    end else if (take_note || take_res) begin
      busy_q <= 1'b1;
      msg_q  <= take_note ? note_msg : res_msg;
      left_q <= take_res ? ResLen : (note_code_i == 3'd0) ? StatusLen : NoteLen;
      crc_q  <= 7'd0;
    end else if (sent) begin
      if (left_q != 0) begin
        crc_q  <= crc_next;
        msg_q  <= {8'd0, msg_q[MsgW-1:8]};
        left_q <= left_q - 1'b1;
      end else begin
        busy_q <= 1'b0;
      end
    end
  end

  assign res_ready_o  = !busy_q && !note_valid_i;
  assign note_ready_o = !busy_q;
  assign byte_valid_o = busy_q;
  assign byte_o       = (left_q != 0) ? msg_q[7:0] : {1'b0, crc_q};

`ifdef FORMAL
  // ---------------------------------------------------------------- formal
  // The properties (formal/prove_frames.py, docs/verification.md): for every
  // result and notice taken, the bytes that leave are exactly its frame of
  // docs/formats.md, built here apart from the logic above (the result
  // sign-extended by arithmetic shifts, the check byte by this block's own
  // CRC-7), one byte per byte handshake, in order, and nothing else leaves;
  // byte_valid_o holds until its byte is taken; a result is never taken
  // while a notice waits.  With POLARDOT_COVER defined the one cover is
  // asserted false instead.
`include "polardot_frame_formal.vh"

  localparam integer FMax = 13;  // the longest frame, a status reply
  wire f_take_res = res_valid_i && res_ready_o;
  wire f_take_note = note_valid_i && note_ready_o;

  // The frame of what is taken now but its check byte (which the
  // reference computes as the bytes leave), and its length.
  reg [8*FMax-1:0] f_frame;
  reg [3:0] f_len_d;  // with the check byte
  reg signed [27:0] f_dot, f_shifted;
  integer f_k;
  always @* begin
    f_frame = {8 * FMax{1'b0}};
    if (f_take_res) begin
      f_len_d = ResBytes[3:0] + 4'd2;
      f_frame[7:0] = {2'b10, res_seq_i};
      f_dot = $signed(res_dot_i);  // sign-extended to 28 bits by the assignment
      for (f_k = 0; f_k < ResBytes; f_k = f_k + 1) begin
        f_shifted = f_dot >>> (7 * f_k);
        f_frame[8*(f_k+1)+:8] = {1'b0, f_shifted[6:0]};
      end
    end else begin
      f_len_d = (note_code_i == 3'd0) ? 4'd13 : 4'd3;
      f_frame[7:0] = {2'b11, note_seq_i};
      f_frame[15:8] = {5'd0, note_code_i};
      for (f_k = 0; f_k < 5; f_k = f_k + 1) begin
        if (note_code_i == 3'd0) f_frame[16+16*f_k+:16] = {1'b0, counters_i[14*f_k+7+:7], 1'b0,
                                                           counters_i[14*f_k+:7]};
      end
    end
  end

  reg f_busy_q;  // a frame is leaving
  reg [8*FMax-1:0] f_exp_q;  // its bytes but the check byte
  reg [3:0] f_len_q, f_pos_q;  // its length, the byte due
  reg [6:0] f_crc_q;  // CRC-7 of its bytes sent so far
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_busy_q <= 1'b0;
      f_exp_q <= {8 * FMax{1'b0}};
      f_len_q <= 4'd0;
      f_pos_q <= 4'd0;
      f_crc_q <= 7'd0;
    end else if (f_take_res || f_take_note) begin
      f_busy_q <= 1'b1;
      f_exp_q <= f_frame;
      f_len_q <= f_len_d;
      f_pos_q <= 4'd0;
      f_crc_q <= 7'd0;
    end else if (byte_valid_o && byte_ready_i) begin
      f_pos_q <= f_pos_q + 1'b1;
      f_crc_q <= f_crc7(f_crc_q, byte_o);
      if (f_pos_q == f_len_q - 1'b1) f_busy_q <= 1'b0;
    end
  end

`ifndef POLARDOT_COVER
  always @* if (f_past_valid && rst_ni) begin
    // the properties
    assert (byte_valid_o == f_busy_q);
    if (f_busy_q && f_pos_q != f_len_q - 1'b1) assert (byte_o == f_exp_q[8*f_pos_q+:8]);
    if (f_busy_q && f_pos_q == f_len_q - 1'b1) assert (byte_o == {1'b0, f_crc_q});
    assert (!(f_take_res && f_take_note));
    if (f_take_res || f_take_note) assert (!f_busy_q);
    assert (!(res_ready_o && note_valid_i));
    // the stage invariants
    if (f_busy_q) begin
      assert (f_len_q == ResLen + 4'd1 || f_len_q == NoteLen + 4'd1 || f_len_q == StatusLen + 4'd1);
      assert (f_pos_q < f_len_q);
      assert (left_q == f_len_q - 4'd1 - f_pos_q);
      assert (crc_q == f_crc_q);
    end
  end
  // The bytes still to send in msg_q: with L left, byte j of msg_q is the
  // frame's byte f_pos_q + j.
  genvar f_l, f_j;
  for (f_l = 1; f_l <= MsgBytes; f_l = f_l + 1) begin : g_f_left
    for (f_j = 0; f_j < f_l; f_j = f_j + 1) begin : g_f_byte
      always @* if (f_past_valid && rst_ni && f_busy_q && left_q == f_l)
        assert (msg_q[8*f_j+:8] == f_exp_q[8*(f_pos_q+f_j)+:8]);
    end
  end
`else
  always @* if (f_past_valid && rst_ni) begin
`ifdef COVER_RESULT  assert (!(f_busy_q && f_pos_q == f_len_q - 1'b1 && byte_ready_i && f_exp_q[7:6] == 2'b10)); `endif
`ifdef COVER_STATUS  assert (!(f_busy_q && f_pos_q == 4'd12 && byte_ready_i)); `endif
`ifdef COVER_NOTICE  assert (!(f_busy_q && f_len_q == 4'd3 && f_pos_q == 4'd2 && byte_ready_i)); `endif
`ifdef COVER_NEGATIVE  assert (!(f_take_res && res_dot_i[DOT_W-1])); `endif
  end
`endif
`endif

endmodule
`default_nettype wire
