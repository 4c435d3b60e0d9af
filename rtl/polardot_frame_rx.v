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

`ifdef FORMAL
  // ---------------------------------------------------------------- formal
  // The properties (formal/prove_frames.py, docs/verification.md): a
  // reference of docs/formats.md's frames, written apart from the logic
  // above (each data byte stored at its index, its own CRC-7), and every
  // output, on every clock, equal to what the reference says of the byte
  // before: a vector is delivered exactly when a good vector frame ended,
  // with its header's sequence number and its data bytes' word; a frame is
  // dropped with the code of docs/formats.md, and every event is raised
  // exactly when its byte came.  The stage invariants tie the decoder's
  // registers to the reference's, so that k-induction closes.
  // With POLARDOT_COVER defined (cover_vec, ...) the one cover is asserted
  // false instead: a counterexample is a trace that reaches it.
`include "polardot_frame_formal.vh"

  reg f_in_q, f_query_q;  // the reference: inside a frame, of which kind
  reg [5:0] f_seq_q;
  reg [3:0] f_n_q;  // data bytes of the frame so far
  reg [ShiftW-1:0] f_data_q;  // data byte i at [7i +: 7]
  reg [6:0] f_crc_q;  // CRC-7 of the header and the data bytes so far

  wire f_good = byte_valid_i && !frame_err_i;
  wire f_data = f_good && !byte_i[7];
  wire f_due = f_in_q && (f_n_q == (f_query_q ? 4'd0 : LastData));  // the check byte is due
  wire f_check_ok = (byte_i[6:0] == f_crc_q);
  wire f_vec_d = f_data && f_due && !f_query_q && f_check_ok;
  wire f_query_d = f_data && f_due && f_query_q && f_check_ok;
  wire f_bad_d = f_data && f_due && !f_check_ok;
  wire f_short_d = f_good && byte_i[7] && f_in_q;
  wire f_ferr_d = byte_valid_i && frame_err_i;
  wire f_stray_d = f_data && !f_in_q;
  wire f_note_d = f_bad_d || f_short_d || (f_ferr_d && f_in_q);
  wire [2:0] f_code_d = f_bad_d ? 3'd1 : f_short_d ? 3'd2 : 3'd3;

  reg f_vec_q, f_query_ok_q, f_note_q, f_bad_q, f_short_q, f_ferr_q, f_stray_q;
  reg [2:0] f_code_q;
  reg [5:0] f_seq_out_q;
  reg [WORD_W-1:0] f_word_q;
  integer f_i;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_in_q <= 1'b0; f_query_q <= 1'b0; f_seq_q <= 6'd0; f_n_q <= 4'd0;
      f_data_q <= {ShiftW{1'b0}}; f_crc_q <= 7'd0;
      f_vec_q <= 1'b0; f_query_ok_q <= 1'b0; f_note_q <= 1'b0; f_bad_q <= 1'b0;
      f_short_q <= 1'b0; f_ferr_q <= 1'b0; f_stray_q <= 1'b0; f_code_q <= 3'd0;
      f_seq_out_q <= 6'd0; f_word_q <= {WORD_W{1'b0}};
    end else begin
      f_vec_q <= f_vec_d; f_query_ok_q <= f_query_d; f_note_q <= f_note_d;
      f_bad_q <= f_bad_d; f_short_q <= f_short_d; f_ferr_q <= f_ferr_d; f_stray_q <= f_stray_d;
      f_code_q <= f_code_d; f_seq_out_q <= f_seq_q; f_word_q <= f_data_q[WORD_W-1:0];
      if (f_ferr_d) f_in_q <= 1'b0;
      else if (f_good && byte_i[7]) begin
        f_in_q <= 1'b1; f_query_q <= byte_i[6]; f_seq_q <= byte_i[5:0]; f_n_q <= 4'd0;
        f_crc_q <= f_crc7(7'd0, byte_i);
      end else if (f_data && f_in_q && f_due) f_in_q <= 1'b0;
      else if (f_data && f_in_q) begin
        for (f_i = 0; f_i < DataBytes; f_i = f_i + 1)
          if (f_n_q == f_i[3:0]) f_data_q[7*f_i+:7] <= byte_i[6:0];
        f_n_q <= f_n_q + 1'b1;
        f_crc_q <= f_crc7(f_crc_q, byte_i);
      end
    end
  end

`ifndef POLARDOT_COVER
  always @* if (f_past_valid && rst_ni) begin
    // the properties
    assert (vec_q == f_vec_q);
    assert (query_valid_q == f_query_ok_q);
    assert (note_q == f_note_q);
    if (vec_q) assert (seq_out_q == f_seq_out_q && shift_q[WORD_W-1:0] == f_word_q);
    if (query_valid_q) assert (seq_out_q == f_seq_out_q);
    if (note_q) assert (code_q == f_code_q && seq_out_q == f_seq_out_q);
    assert (ev_frame_err_q == f_ferr_q && ev_bad_check_q == f_bad_q &&
            ev_short_q == f_short_q && ev_stray_q == f_stray_q);
    // the stage invariants
    assert (in_frame_q == f_in_q);
    if (f_in_q) begin
      assert (query_q == f_query_q && seq_q == f_seq_q && index_q == f_n_q && crc_q == f_crc_q);
      assert (f_n_q <= (f_query_q ? 4'd0 : LastData));
    end
  end
  // The data bytes so far, in the decoder's shift register: with n bytes,
  // byte i sits at [ShiftW - 7n + 7i +: 7].
  genvar f_n, f_b;
  for (f_n = 1; f_n <= DataBytes; f_n = f_n + 1) begin : g_f_bytes
    for (f_b = 0; f_b < f_n; f_b = f_b + 1) begin : g_f_byte
      always @* if (f_past_valid && rst_ni && f_in_q && !f_query_q && f_n_q == f_n)
        assert (shift_q[ShiftW-7*f_n+7*f_b+:7] == f_data_q[7*f_b+:7]);
    end
  end
`else
  always @* if (f_past_valid && rst_ni) begin
`ifdef COVER_VEC  assert (!vec_q); `endif
`ifdef COVER_QUERY  assert (!query_valid_q); `endif
`ifdef COVER_BAD_CHECK  assert (!(note_q && code_q == 3'd1)); `endif
`ifdef COVER_SHORT  assert (!(note_q && code_q == 3'd2)); `endif
`ifdef COVER_FRAME_ERR  assert (!(note_q && code_q == 3'd3)); `endif
`ifdef COVER_STRAY  assert (!ev_stray_q); `endif
  end
`endif
`endif

endmodule
`default_nettype wire
