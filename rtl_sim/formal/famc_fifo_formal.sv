// famc_fifo_formal: the proof harness of famc_fifo (scripts/formal, proof "fifo"). The FIFO's own
// assertions are proven with its inputs free, except that the producer keeps the valid/ready rule
// and depth_i is held within 1 .. DEPTH: famc_fifo's a_wdata_held and a_depth_range, assumed here
// (scripts/formal turns them into assumptions), asserted where the FIFO sits in famc_dec_top.
// The order: the tag-th word written (tag free, fixed for the run) is the tag-th word read, with the
// value it was written with; no word is lost, duplicated or reordered.
`default_nettype none

module famc_fifo_formal #(
  parameter int unsigned WIDTH = 4,
  parameter int unsigned DEPTH = 3
) (
  input  wire logic                       clk_i,
  input  wire logic                       rst_ni,
  input  wire logic [$clog2(DEPTH+1)-1:0] depth_i,
  input  wire logic                       wvalid_i,
  input  wire logic [WIDTH-1:0]           wdata_i,
  input  wire logic                       rready_i
);
  localparam int unsigned COUNT_W = $clog2(DEPTH + 1);
  localparam int unsigned N_W = 8;  // words counted modulo 256 (more than any proof's depth)

  logic wready, rvalid;
  logic [WIDTH-1:0] rdata;
  logic [COUNT_W-1:0] count;

  famc_fifo #(.WIDTH(WIDTH), .DEPTH(DEPTH)) u_fifo (
    .clk_i   (clk_i),
    .rst_ni  (rst_ni),
    .depth_i (depth_i),
    .wvalid_i(wvalid_i),
    .wready_o(wready),
    .wdata_i (wdata_i),
    .rvalid_o(rvalid),
    .rready_i(rready_i),
    .rdata_o (rdata),
    .count_o (count)
  );

  // The run starts in reset; depth_i is held (famc_dec_top loads it in reset).
  `FORMAL_STARTS_IN_RESET
  always_ff @(posedge clk_i) if (!first_q) assume (depth_i == $past(depth_i));

  // The scoreboard: words written and read, and the tag-th word.
  (* anyconst *) logic [N_W-1:0] tag;
  logic [N_W-1:0] pushed_q, popped_q;
  logic [WIDTH-1:0] tagged_q;
  logic push, pop;
  assign push = wvalid_i && wready;
  assign pop = rvalid && rready_i;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      pushed_q <= '0;
      popped_q <= '0;
    end else begin
      if (push) pushed_q <= pushed_q + 1'b1;
      if (pop) popped_q <= popped_q + 1'b1;
    end
  end
  always_ff @(posedge clk_i) if (rst_ni && push && pushed_q == tag) tagged_q <= wdata_i;

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // the occupancy is the words written less the words read
      a_count_words: assert (32'(count) == 32'(N_W'(pushed_q - popped_q)));
      if (pop && popped_q == tag) a_order: assert (rdata == tagged_q);
    end
  end
endmodule

`default_nettype wire
