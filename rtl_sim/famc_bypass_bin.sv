// famc_bypass_bin: the arithmetic of DecodeBypass (docs/cabac.md; ITU-T H.264 9.3.3.2.3) on the bit
// cache: codIOffset = (codIOffset << 1) | next bit, minus codIRange when that is not below it.
// Combinational; the caller has fetched a byte into the cache when it held no bit (bits_i >= 1). The
// engine uses it for its bypass bin, famc_binarizer for the bypass bins that follow it in a cycle.
`default_nettype none

module famc_bypass_bin (
  input  wire logic [8:0]  range_i,
  input  wire logic [8:0]  offset_i,
  input  wire logic [15:0] cache_i,   // the bits not yet consumed, right-aligned
  input  wire logic [4:0]  bits_i,    // 1 .. 16
  output logic             bin_o,
  output logic [8:0]       offset_o,
  output logic [15:0]      cache_o,
  output logic [4:0]       bits_o
);
  logic [4:0] left;
  logic [9:0] shifted;

  always_comb begin
    left = bits_i - 5'd1;
    shifted = {offset_i, cache_i[left[3:0]]};
    bin_o = shifted >= {1'b0, range_i};
    offset_o = bin_o ? 9'(shifted - {1'b0, range_i}) : shifted[8:0];
    cache_o = 16'(({1'b0, cache_i}) & ((17'd1 << left) - 17'd1));
    bits_o = left;
  end
endmodule

`default_nettype wire
