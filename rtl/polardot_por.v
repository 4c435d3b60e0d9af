// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_por: the boards' reset: low from power-up, while the PLL is not
// locked and while the reset button is pressed, then HOLD clocks more,
// released in step with the clock.
//
//   lock_i & btn_ni --> async clear of stretch_q --> count to HOLD --> rst_no
//
// rst_no goes low at once (asynchronously) when lock_i falls or btn_ni
// goes low, and high on a rising clock edge HOLD clocks after both are
// high again, so every flip-flop of the board leaves reset on the same edge.
// The flip-flops start at 0 on an iCE40 (and in simulation: reset low
// until the first count).
//
// Parameters
//   HOLD   clocks rst_no stays low after lock_i and btn_ni are high, [2, 2^24]
//
// Ports
//   clk_i    1   the board's clock (the PLL's output)
//   lock_i   1   the PLL is locked (asynchronous)
//   btn_ni   1   the reset button, low when pressed (asynchronous)
//   rst_no   1   the board's reset, active low
module polardot_por #(
    parameter integer HOLD = 1024
) (
    input  wire clk_i,
    input  wire lock_i,
    input  wire btn_ni,
    output wire rst_no
);

  polardot_check_range #(
      .MODULE("polardot_por"),
      .NAME  ("HOLD"),
      .VALUE (HOLD),
      .MIN   (2),
      .MAX   (1 << 24)
  ) u_check_hold ();

  localparam integer CountW = $clog2(HOLD + 1);  // counts 0..HOLD
  localparam [CountW-1:0] Hold = HOLD[CountW-1:0];

  wire               clear_n = lock_i & btn_ni;  // low: hold the board in reset
  reg  [CountW-1:0]  count_q;  // clocks since clear_n went high, up to HOLD
  reg                rst_q;

  always @(posedge clk_i or negedge clear_n) begin
    if (!clear_n) begin
      count_q <= {CountW{1'b0}};
      rst_q   <= 1'b0;
    end else if (count_q != Hold) begin
      count_q <= count_q + 1'b1;
    end else begin
      rst_q <= 1'b1;
    end
  end

  assign rst_no = rst_q;

endmodule
`default_nettype wire
