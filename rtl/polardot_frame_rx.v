// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_frame_rx: the host's frames out of the UART's bytes
// (docs/formats.md, "The UART frames"): vector frames, status queries, and
// an event for every frame it drops and every byte it cannot use.
//
//   byte, frame_err --> header 1kssssss? --> data bytes into word_q,
//                       crc_q over every byte --> check byte == crc_q?
//     good vector  --> vec_valid_o,   seq_o, word_o
//     good query   --> query_valid_o, seq_o
//     dropped      --> note_valid_o,  note_code_o, seq_o (and its event)
//
// A byte with its top bit set always starts a frame.  A frame is dropped,
// never delivered, when its check byte is wrong (code 1), when a header
// comes before it is complete (code 2, a short frame; the new header then
// starts the next frame) or when one of its bytes has a framing error
// (code 3).  A byte with a framing error outside a frame, and a data byte
// outside a frame (a stray byte), only raise their events.  Every output is
// a register, high for one clock; at most one of vec_valid_o, query_valid_o
// and note_valid_o is high on a clock.
//
// Parameters
//   ANGLE_W   angle code width; a vector frame has ceil(4 * ANGLE_W / 7)
//             data bytes (the range: rtl/polardot_check.v, via polardot_axis)
//
// Ports
//   clk_i, rst_ni               1   clock, asynchronous reset (active low)
//   byte_valid_i, byte_i        1, 8   a byte from polardot_uart_rx
//   frame_err_i                 1   that byte's stop bit was low
//   vec_valid_o                 1   a good vector frame ended
//   query_valid_o               1   a good status query ended
//   seq_o                       6   the frame's sequence number (its header's)
//   word_o       [4*ANGLE_W-1:0]    {beta_l, alpha_l, beta_n, alpha_n}
//   note_valid_o, note_code_o   1, 3   a frame was dropped, and why (1, 2, 3)
//   ev_frame_err_o              1   a framing error (in a frame or not)
//   ev_bad_check_o              1   a frame dropped for its check byte
//   ev_short_o                  1   a frame dropped as short
//   ev_stray_o                  1   a data byte outside a frame
module polardot_frame_rx #(
    parameter integer ANGLE_W = 12,
    // derived, not to be set
    parameter integer WORD_W  = 4 * ANGLE_W
) (
    input  wire              clk_i,
    input  wire              rst_ni,
    input  wire              byte_valid_i,
    input  wire [       7:0] byte_i,
    input  wire              frame_err_i,
    output wire              vec_valid_o,
    output wire              query_valid_o,
    output wire [       5:0] seq_o,
    output wire [WORD_W-1:0] word_o,
    output wire              note_valid_o,
    output wire [       2:0] note_code_o,
    output wire              ev_frame_err_o,
    output wire              ev_bad_check_o,
    output wire              ev_short_o,
    output wire              ev_stray_o
);

  localparam integer DataBytes = (WORD_W + 6) / 7;  // data bytes of a vector frame: 7 at 12/12
  localparam integer ShiftW = 7 * DataBytes;  // the data bytes' bits, 49 at 12/12
  localparam [3:0] LastData = DataBytes[3:0];  // bytes after the header up to the check byte

  localparam [2:0] CodeBadCheck = 3'd1, CodeShort = 3'd2, CodeFrameErr = 3'd3;

  reg              in_frame_q;  // a header came and its frame is not over
  reg              query_q;  // the frame is a status query (header bit 6)
  reg  [      5:0] seq_q;  // the frame's sequence number
  reg  [      3:0] index_q;  // data bytes received of the frame, 0..DataBytes
  reg  [      6:0] crc_q;  // CRC-7 of the frame's bytes so far
  reg  [ShiftW-1:0] shift_q;  // the data bytes, 7 bits each, the newest on top

  reg              vec_q, query_valid_q, note_q;
  reg  [      2:0] code_q;
  reg  [      5:0] seq_out_q;
  reg              ev_frame_err_q, ev_bad_check_q, ev_short_q, ev_stray_q;

  wire [      6:0] crc_next;  // crc_q with byte_i
  wire [      6:0] crc_header;  // a header's CRC: a new frame starts from 0
  polardot_crc7 u_crc (
      .crc_i (crc_q),
      .byte_i(byte_i),
      .crc_o (crc_next)
  );
  polardot_crc7 u_crc_header (
      .crc_i (7'd0),
      .byte_i(byte_i),
      .crc_o (crc_header)
  );

  wire is_header = byte_i[7];
  wire [3:0] frame_data = query_q ? 4'd0 : LastData;  // data bytes of this kind of frame
  wire is_check = (index_q == frame_data);  // the byte now due is the check byte

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      in_frame_q     <= 1'b0;
      query_q        <= 1'b0;
      seq_q          <= 6'd0;
      index_q        <= 4'd0;
      crc_q          <= 7'd0;
      shift_q        <= {ShiftW{1'b0}};
      vec_q          <= 1'b0;
      query_valid_q  <= 1'b0;
      note_q         <= 1'b0;
      code_q         <= 3'd0;
      seq_out_q      <= 6'd0;
      ev_frame_err_q <= 1'b0;
      ev_bad_check_q <= 1'b0;
      ev_short_q     <= 1'b0;
      ev_stray_q     <= 1'b0;
    end else begin
      vec_q          <= 1'b0;
      query_valid_q  <= 1'b0;
      note_q         <= 1'b0;
      ev_frame_err_q <= 1'b0;
      ev_bad_check_q <= 1'b0;
      ev_short_q     <= 1'b0;
      ev_stray_q     <= 1'b0;
      if (byte_valid_i) begin
        if (frame_err_i) begin
          // The byte is not to be read: its frame, if any, is dropped.
          ev_frame_err_q <= 1'b1;
          if (in_frame_q) begin
            note_q    <= 1'b1;
            code_q    <= CodeFrameErr;
            seq_out_q <= seq_q;
          end
          in_frame_q <= 1'b0;
        end else if (is_header) begin
          if (in_frame_q) begin  // the frame before is short
            ev_short_q <= 1'b1;
            note_q     <= 1'b1;
            code_q     <= CodeShort;
            seq_out_q  <= seq_q;
          end
          in_frame_q <= 1'b1;
          query_q    <= byte_i[6];
          seq_q      <= byte_i[5:0];
          index_q    <= 4'd0;
          crc_q      <= crc_header;
        end else if (!in_frame_q) begin
          ev_stray_q <= 1'b1;
        end else if (!is_check) begin
          shift_q <= {byte_i[6:0], shift_q[ShiftW-1:7]};
          crc_q   <= crc_next;
          index_q <= index_q + 1'b1;
        end else begin
          in_frame_q <= 1'b0;
          seq_out_q  <= seq_q;
          if (byte_i[6:0] == crc_q) begin
            vec_q         <= !query_q;
            query_valid_q <= query_q;
          end else begin
            ev_bad_check_q <= 1'b1;
            note_q         <= 1'b1;
            code_q         <= CodeBadCheck;
          end
        end
      end
    end
  end

  assign vec_valid_o    = vec_q;
  assign query_valid_o  = query_valid_q;
  assign seq_o          = seq_out_q;
  assign word_o         = shift_q[WORD_W-1:0];
  assign note_valid_o   = note_q;
  assign note_code_o    = code_q;
  assign ev_frame_err_o = ev_frame_err_q;
  assign ev_bad_check_o = ev_bad_check_q;
  assign ev_short_o     = ev_short_q;
  assign ev_stray_o     = ev_stray_q;

endmodule
`default_nettype wire
