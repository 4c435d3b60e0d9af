// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_outstage: the output side of polardot_shell (so of every block
// built on it) and of polardot_cart: the valid bits of the arithmetic's
// register stages, and the output register with its valid/ready handshake.
//
//   operands (valid_i) --> [stage 1] --> ... --> [stage STAGES] --> dot_q --> u_skid --> dot_o
//                          stage_en_o[0]         stage_en_o[STAGES-1]    (spare_q)
//
// The arithmetic holds its own pipeline registers (STAGES of them between
// its operands and its result) and loads stage j on stage_en_o[j-1]; this
// module keeps the matching valid bits.  Every stage loads when the one
// after it is empty or moving on, so bubbles close up.  dot_q hands its
// result to the port through a skid buffer (polardot_skid), whose ready is
// a register: out_ready_i drives the skid's spare and nothing else, so the
// stage enables, and the input ready behind them, no longer wait on it.
// A result passes the skid in the same clock while its spare is empty;
// when the port stalls, one more result moves into the spare.
//
// Parameters
//   WIDTH   result width
//   STAGES  register stages inside the arithmetic (0: combinational)
//
// Ports
//   clk_i, rst_ni          1          clock, asynchronous reset (active low)
//   valid_i                1          the arithmetic's operands are valid
//   take_o                 1          they are taken on this edge (with valid_i)
//   stage_en_o     max(STAGES,1)      load enable of each arithmetic stage
//   result_i           WIDTH          the arithmetic's result
//   out_valid_o, out_ready_i  1       output handshake
//   dot_o              WIDTH          the skid's spare while it is full, else dot_q
module polardot_outstage #(
    parameter integer WIDTH  = 14,
    parameter integer STAGES = 0
) (
    input  wire                    clk_i,
    input  wire                    rst_ni,
    input  wire                    valid_i,
    output wire                    take_o,
    output wire [((STAGES > 0) ? STAGES : 1)-1:0] stage_en_o,
    input  wire [WIDTH-1:0]        result_i,
    output wire                    out_valid_o,
    input  wire                    out_ready_i,
    output wire [WIDTH-1:0]        dot_o
);

  // Parameter ranges (rtl/polardot_check.v): out of range stops elaboration.
  polardot_check #(
      .MODULE("polardot_outstage"),
      .WIDTH (WIDTH),
      .STAGES(STAGES)
  ) u_check ();

  reg             out_valid_q;
  reg [WIDTH-1:0] dot_q;  // the result, as the arithmetic gives it
  wire            skid_ready;  // u_skid's spare is empty: a register
  wire            en_out = !out_valid_q || skid_ready;  // dot_q loads
  wire            last_valid;  // the arithmetic's last stage holds a result

  generate
    if (STAGES <= 0) begin : g_comb  // (< 0 is rejected by u_check)
      assign take_o     = en_out;
      assign last_valid = valid_i;
      assign stage_en_o = 1'b0;
    end else begin : g_stages
      reg  [STAGES:1] valid_q;  // valid bit of each arithmetic stage
      // en[j]: stage j loads: dot_q loads, or some stage from j on is
      // empty (the chain !valid_q[j] || en[j+1], unrolled); en[STAGES+1]
      // is dot_q's.
      wire [STAGES+1:1] en;
      assign en[STAGES+1] = en_out;
      genvar j;
      for (j = 1; j <= STAGES; j = j + 1) begin : g_en
        assign en[j] = en_out || !(&valid_q[STAGES:j]);
      end
      always @(posedge clk_i or negedge rst_ni) begin : p_valid
        integer s;
        if (!rst_ni) begin
          valid_q <= {STAGES{1'b0}};
        end else begin
          if (en[1]) valid_q[1] <= valid_i;
          for (s = 2; s <= STAGES; s = s + 1) begin
            if (en[s]) valid_q[s] <= valid_q[s-1];
          end
        end
      end
      assign take_o     = en[1];
      assign last_valid = valid_q[STAGES];
      assign stage_en_o = en[STAGES:1];
    end
  endgenerate

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      out_valid_q <= 1'b0;
      dot_q       <= {WIDTH{1'b0}};
    end else if (en_out) begin
      out_valid_q <= last_valid;
      if (last_valid) dot_q <= result_i;
    end
  end

  polardot_skid #(
      .WIDTH(WIDTH)
  ) u_skid (
      .clk_i  (clk_i),
      .rst_ni (rst_ni),
      .valid_i(out_valid_q),
      .ready_o(skid_ready),
      .data_i (dot_q),
      .valid_o(out_valid_o),
      .ready_i(out_ready_i),
      .data_o (dot_o)
  );

endmodule
`default_nettype wire
