// famc_ram: a memory of DEPTH words with one write port (at the clock edge) and one asynchronous read
// port, the access the HLS cycle model's arrays have (a value written in a cycle is read in the next).
// A technology port maps it to LUT RAM or, with the read address registered, to block RAM
// (docs/rtl.md, "Memories"). Not reset: every word is written before it is read.
`default_nettype none

module famc_ram #(
  parameter int unsigned WIDTH = 8,
  parameter int unsigned DEPTH = 16,
  parameter int unsigned ADDR_W = DEPTH > 1 ? $clog2(DEPTH) : 1
) (
  input  wire logic              clk_i,
  input  wire logic              we_i,
  input  wire logic [ADDR_W-1:0] waddr_i,
  input  wire logic [WIDTH-1:0]  wdata_i,
  input  wire logic [ADDR_W-1:0] raddr_i,
  output logic      [WIDTH-1:0]  rdata_o
);
  logic [WIDTH-1:0] mem_q [DEPTH];

  always_ff @(posedge clk_i) begin
    if (we_i) mem_q[waddr_i] <= wdata_i;
  end
  assign rdata_o = mem_q[raddr_i];

`ifndef SYNTHESIS
  a_waddr_range: assert property (@(posedge clk_i) we_i |-> 32'(waddr_i) < DEPTH)
    else $error("famc_ram: write address out of range");
`endif
endmodule

`default_nettype wire
