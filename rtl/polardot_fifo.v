// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_fifo: a first-in first-out queue of DEPTH words in flip-flops,
// with the word at its head on data_o (no clock of read latency).
//
// It is the sideband queue of polardot_axis: a word goes in when a vector
// enters the wrapped block and comes out when that vector's result leaves,
// so the queue holds exactly the vectors inside the block.  The caller
// never pushes while full_o is high nor pops while empty_o is high; both
// are ignored if it does (a push when full and a pop when empty leave the
// queue as it was), so nothing in it is ever overwritten or read twice.
//
//   push_i, data_i --> place wr_ptr_q ... place rd_ptr_q --> data_o
//   count_q: the words inside, 0..DEPTH; full_o = (count_q == DEPTH)
//
// data_o changes only on a pop or on a push into an empty queue: a push
// into a queue that holds words writes behind its head.  So a consumer that
// shows data_o while it waits sees it hold.
//
// Parameters
//   WIDTH   word width, [1, 128] (rtl/polardot_check.v)
//   DEPTH   words it holds, [2, 64] (rtl/polardot_check_axis.v)
//
// Ports
//   clk_i, rst_ni        1       clock, asynchronous reset (active low): empty
//   push_i, data_i   1, WIDTH    write data_i at the tail (ignored when full)
//   pop_i                1       drop the head (ignored when empty)
//   data_o             WIDTH     the head (the oldest word; undefined when empty)
//   full_o, empty_o      1       from count_q, a register
module polardot_fifo #(
    parameter integer WIDTH = 8,
    parameter integer DEPTH = 8
) (
    input  wire             clk_i,
    input  wire             rst_ni,
    input  wire             push_i,
    input  wire [WIDTH-1:0] data_i,
    input  wire             pop_i,
    output wire [WIDTH-1:0] data_o,
    output wire             full_o,
    output wire             empty_o
);

  // Parameter ranges (rtl/polardot_check.v, rtl/polardot_check_axis.v): out
  // of range stops elaboration.
  polardot_check #(
      .MODULE("polardot_fifo"),
      .WIDTH (WIDTH)
  ) u_check ();
  polardot_check_axis #(
      .MODULE("polardot_fifo"),
      .DEPTH (DEPTH)
  ) u_check_axis ();

  localparam integer PtrW = (DEPTH > 1) ? $clog2(DEPTH) : 1;  // a place, 0..DEPTH-1
  localparam integer CountW = $clog2(DEPTH + 1);  // a count, 0..DEPTH
  localparam integer LastPlaceI = DEPTH - 1;
  localparam [PtrW-1:0] LastPlace = LastPlaceI[PtrW-1:0];
  localparam [CountW-1:0] Full = DEPTH[CountW-1:0];

  // Place p is mem_q[p*WIDTH +: WIDTH]: one vector, not an array, so the
  // formal harness can read every place (formal/polardot_axis_formal.sv).
  reg  [DEPTH*WIDTH-1:0] mem_q;  // no reset: a place is read only after a write
  reg  [  PtrW-1:0] wr_ptr_q;  // the next place written
  reg  [  PtrW-1:0] rd_ptr_q;  // the head
  reg  [CountW-1:0] count_q;  // words inside, 0..DEPTH

  wire              do_push = push_i && (count_q != Full);
  wire              do_pop = pop_i && (count_q != {CountW{1'b0}});

  // The head, read place by place: a multiplexer of DEPTH words, where an
  // indexed part-select of mem_q would make Yosys build a shifter across all
  // DEPTH * WIDTH bits.
  reg  [ WIDTH-1:0] head;
  integer r;
  always @* begin
    head = {WIDTH{1'b0}};
    for (r = 0; r < DEPTH; r = r + 1) begin
      if (rd_ptr_q == r[PtrW-1:0]) head = mem_q[r*WIDTH+:WIDTH];
    end
  end
  assign data_o  = head;
  assign full_o  = (count_q == Full);
  assign empty_o = (count_q == {CountW{1'b0}});

  // The next place after p, wrapping at DEPTH (which need not be a power of two).
  function automatic [PtrW-1:0] next_place(input [PtrW-1:0] p);
    next_place = (p == LastPlace) ? {PtrW{1'b0}} : p + 1'b1;
  endfunction

  // Each place takes data_i when the push is for it (an enable per place).
  integer w;
  always @(posedge clk_i) begin
    for (w = 0; w < DEPTH; w = w + 1) begin
      if (do_push && wr_ptr_q == w[PtrW-1:0]) mem_q[w*WIDTH+:WIDTH] <= data_i;
    end
  end

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wr_ptr_q <= {PtrW{1'b0}};
      rd_ptr_q <= {PtrW{1'b0}};
      count_q  <= {CountW{1'b0}};
    end else begin
      if (do_push) wr_ptr_q <= next_place(wr_ptr_q);
      if (do_pop) rd_ptr_q <= next_place(rd_ptr_q);
      if (do_push && !do_pop) count_q <= count_q + 1'b1;  // CountW bits, 0..DEPTH
      else if (do_pop && !do_push) count_q <= count_q - 1'b1;
    end
  end

endmodule
`default_nettype wire
