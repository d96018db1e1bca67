// famc_fifo: a first-in first-out buffer of DEPTH words between two processes (valid/ready on both
// sides), with the timing of the HLS cycle model's FIFO (hls/famc_hls_stream.h run by
// hls/famc_hls_decoder.cpp, consumers before producers):
//  - a word written in a cycle can be read in the next one (rvalid_o is registered state);
//  - a slot freed by a read is writable in the same cycle (wready_o = not full, or a read now).
// Any DEPTH >= 1 works; the decoder's processes never deadlock on depth-1 FIFOs (docs/hls.md).
`default_nettype none

module famc_fifo #(
  parameter int unsigned WIDTH = 8,
  parameter int unsigned DEPTH = 4
) (
  input  wire logic             clk_i,
  input  wire logic             rst_ni,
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
  assign wready_o = count_q != COUNT_W'(DEPTH) || pop;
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
  // Valid/ready (docs/rtl.md, "Interfaces"): a word offered and not taken is offered again, unchanged.
  property p_wdata_held;
    @(posedge clk_i) disable iff (!rst_ni) (wvalid_i && !wready_o) |=> (wvalid_i && $stable(wdata_i));
  endproperty
  a_wdata_held: assert property (p_wdata_held) else $error("famc_fifo: write data dropped or changed while not ready");
  // The occupancy never leaves 0 .. DEPTH.
  a_count_bound: assert property (@(posedge clk_i) disable iff (!rst_ni) count_q <= COUNT_W'(DEPTH))
    else $error("famc_fifo: occupancy above DEPTH");
`endif
endmodule

`default_nettype wire
