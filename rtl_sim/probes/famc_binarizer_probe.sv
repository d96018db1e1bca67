// famc_binarizer_probe: the bypass bins the binarizer's slices decode in this cycle after the
// engine's bin (slice 0, the parser probe's), for the testbench's bin dumps (bound into
// famc_binarizer; not part of the design). The slices are read through the binarizer's generate
// blocks (famc_binarizer.g_slice[s]), which have no ports.
`default_nettype none

module famc_binarizer_probe #(
  parameter int unsigned S = 1  // the binarizer's slices
) (
  input wire logic commit_i
);
  logic [S-1:0] slice_valid /* verilator public_flat_rd */;
  logic [S-1:0] slice_bin /* verilator public_flat_rd */;
  logic [S-1:0] slice_fetched /* verilator public_flat_rd */;  // a slice up to s read a byte
  logic [9*S-1:0] slice_offset /* verilator public_flat_rd */;
  logic [5*S-1:0] slice_cache_bits /* verilator public_flat_rd */;
  for (genvar s = 0; s < S; s++) begin : g_slice
    assign slice_valid[s] = commit_i && s != 0 && famc_binarizer.g_slice[s].run;
    assign slice_bin[s] = famc_binarizer.g_slice[s].bin;
    assign slice_fetched[s] = famc_binarizer.g_slice[s].end_pop;
    assign slice_offset[9 * s +: 9] = famc_binarizer.g_slice[s].offset;
    assign slice_cache_bits[5 * s +: 5] = famc_binarizer.g_slice[s].bits;
  end
endmodule

bind famc_binarizer famc_binarizer_probe #(.S(S)) u_probe (
  .commit_i(commit_i)
);

`default_nettype wire
