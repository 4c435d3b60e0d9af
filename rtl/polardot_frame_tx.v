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

endmodule
`default_nettype wire
