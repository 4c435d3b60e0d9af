// SPDX-License-Identifier: Apache-2.0
// The frame units' formal preamble (rtl/polardot_frame_rx.v and
// rtl/polardot_frame_tx.v include it under `ifdef FORMAL;
// formal/prove_frames.py): the reset low on the first clock, and the
// reference's own CRC-7 (x^7 + x^3 + 1, most significant bit first), written
// apart from rtl/polardot_crc7.v so that a wrong polynomial there is caught.
  reg f_past_valid = 1'b0;
  always @(posedge clk_i) f_past_valid <= 1'b1;
  always @* if (!f_past_valid) assume (!rst_ni);

  function automatic [6:0] f_crc7(input [6:0] crc, input [7:0] b);
    integer j;
    begin
      f_crc7 = crc;
      for (j = 7; j >= 0; j = j - 1)
        f_crc7 = {f_crc7[5:0], 1'b0} ^ ({7{f_crc7[6] ^ b[j]}} & 7'b0001001);
    end
  endfunction
