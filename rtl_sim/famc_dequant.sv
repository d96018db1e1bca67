// famc_dequant: the dequantisation of one coefficient (docs/bitstream.md, "Decoding process", step
// 3.2; docs/fixed_point.md, "Dequantisation"): X = level * step, 18 x 24 bits -> 42 bits; a product
// beyond 32 bits signed (|X| > 2^31 - 1) is a profile violation of the row.
`default_nettype none

module famc_dequant (
  input  wire logic signed [17:0] level_i,
  input  wire logic [23:0]        step_i,
  output logic signed [31:0]      coeff_o,
  output logic                    overflow_o
);
  logic signed [41:0] product;

  assign product = 42'(level_i) * $signed({18'd0, step_i});
  assign overflow_o = product > 42'sd2147483647 || product < -42'sd2147483647;
  assign coeff_o = product[31:0];
endmodule

`default_nettype wire
