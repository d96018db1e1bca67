// famc_fifo_probe: a FIFO's depth in use and occupancy, for the testbench's peak statistics (bound
// into every famc_fifo; not part of the design).
`default_nettype none

module famc_fifo_probe #(
  parameter int unsigned DEPTH = 4
) (
  input wire logic [$clog2(DEPTH+1)-1:0] depth_i,
  input wire logic [$clog2(DEPTH+1)-1:0] count_i
);
  logic [31:0] depth /* verilator public_flat_rd */;
  logic [31:0] count /* verilator public_flat_rd */;
  assign depth = 32'(depth_i);
  assign count = 32'(count_i);
endmodule

bind famc_fifo famc_fifo_probe #(.DEPTH(DEPTH)) u_probe (
  .depth_i(depth_i),
  .count_i(count_q)
);

`default_nettype wire
