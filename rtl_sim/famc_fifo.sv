// famc_fifo: a first-in first-out buffer of up to DEPTH words between two processes (valid/ready on
// both sides), with the timing of the HLS cycle model's FIFO (hls/famc_hls_stream.h run by
// hls/famc_hls_decoder.cpp, consumers before producers):
//  - a word written in a cycle can be read in the next one (rvalid_o is registered state);
//  - a slot freed by a read is writable in the same cycle (wready_o = not full, or a read now).
// depth_i (1 .. DEPTH, held for a stream) is the depth in use: the FIFO is full at depth_i words, a
// programmable threshold, so that one build runs every smaller depth. Any depth >= 1 works; the
// decoder's processes never deadlock on depth-1 FIFOs (docs/hls.md).
`default_nettype none

module famc_fifo #(
  parameter int unsigned WIDTH = 8,
  parameter int unsigned DEPTH = 4
) (
  input  wire logic             clk_i,
  input  wire logic             rst_ni,
  input  wire logic [$clog2(DEPTH+1)-1:0] depth_i,
  // write side
  input  wire logic             wvalid_i,
  output logic                  wready_o,
  input  wire logic [WIDTH-1:0] wdata_i,
  // read side
  output logic                  rvalid_o,
  input  wire logic             rready_i,
  output logic      [WIDTH-1:0] rdata_o,
  // occupancy (for the testbench's peak statistics)
  output logic      [$clog2(DEPTH+1)-1:0] count_o
);
  localparam int unsigned PTR_W = DEPTH > 1 ? $clog2(DEPTH) : 1;
  localparam int unsigned COUNT_W = $clog2(DEPTH + 1);
  localparam logic [PTR_W-1:0] LAST = PTR_W'(DEPTH - 1);

  logic [WIDTH-1:0] mem_q [DEPTH];
  logic [PTR_W-1:0] rd_q, rd_d, wr_q, wr_d;
  logic [COUNT_W-1:0] count_q, count_d;
  logic push, pop;

  assign rvalid_o = count_q != '0;
  assign rdata_o = mem_q[rd_q];
  assign pop = rvalid_o && rready_i;
  assign wready_o = count_q < depth_i || pop;
  assign push = wvalid_i && wready_o;
  assign count_o = count_q;

  always_comb begin
    rd_d = rd_q;
    wr_d = wr_q;
    count_d = count_q;
    if (pop) rd_d = rd_q == LAST ? '0 : rd_q + 1'b1;
    if (push) wr_d = wr_q == LAST ? '0 : wr_q + 1'b1;
    if (push && !pop) count_d = count_q + 1'b1;
    if (pop && !push) count_d = count_q - 1'b1;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rd_q <= '0;
      wr_q <= '0;
      count_q <= '0;
    end else begin
      rd_q <= rd_d;
      wr_q <= wr_d;
      count_q <= count_d;
    end
  end

  always_ff @(posedge clk_i) begin
    if (push) mem_q[wr_q] <= wdata_i;
  end

`ifndef SYNTHESIS
  // The assertions (famc_assert.svh), proven by scripts/formal (rtl_sim/formal/famc_fifo_formal.sv,
  // famc_link_formal.sv) and checked in every simulation.
  // Valid/ready (docs/rtl.md, "Interfaces"), on both sides of every link of famc_dec_top: a word
  // offered and not taken is offered again, unchanged. The write side checks the producer, the read
  // side the FIFO itself.
  `ASSERT(a_wdata_held, !($past(rst_ni) && $past(wvalid_i && !wready_o)) || (wvalid_i && wdata_i == $past(wdata_i)))
  `ASSERT(a_rdata_held, !($past(rst_ni) && $past(rvalid_o && !rready_i)) || (rvalid_o && rdata_o == $past(rdata_o)))
  `ASSERT_KNOWN(a_wready_known, wready_o)
  `ASSERT_KNOWN(a_rvalid_known, rvalid_o)
  // depth_i stays within 1 .. DEPTH, and the occupancy within 0 .. depth_i: a push into a full FIFO
  // or a pop from an empty one would take it out (the counter wraps).
  `ASSERT(a_depth_range, depth_i >= COUNT_W'(1) && depth_i <= COUNT_W'(DEPTH))
  `ASSERT(a_count_bound, count_q <= depth_i)
  // The words in the FIFO are the count_q slots from rd_q on, modulo DEPTH (words leave in order).
  `ASSERT(a_ptr_range, 32'(rd_q) < DEPTH && 32'(wr_q) < DEPTH)
  `ASSERT(a_pointers, 32'(wr_q) == (32'(rd_q) + 32'(count_q) >= DEPTH ? 32'(rd_q) + 32'(count_q) - DEPTH
                                                                   : 32'(rd_q) + 32'(count_q)))
  // A cycle without a handshake leaves the FIFO as it was: the testbench's deadlock watchdog, which
  // counts cycles without a handshake or a step, sees a FIFO that stands still, not one that works.
  `ASSERT(a_idle_frozen, !($past(rst_ni) && $past(!push && !pop)) ||
      (count_q == $past(count_q) && rd_q == $past(rd_q) && wr_q == $past(wr_q) && rdata_o == $past(rdata_o)))
`endif
endmodule

`default_nettype wire
