// famc_dequant: the dequantisation of one coefficient (docs/bitstream.md, "Decoding process", step
// 3.2; docs/fixed_point.md, "Dequantisation"): X = level * step, LEVEL_W x STEP_W bits (famc_pkg, from
// the v1 profile's MaxAbsLevel and MaxStep); a product beyond MaxAbsCoefficient is a profile
// violation of the row.
`default_nettype none

module famc_dequant (
  input  wire logic signed [famc_pkg::LEVEL_W-1:0] level_i,
  input  wire logic [famc_pkg::STEP_W-1:0]         step_i,
  output logic signed [31:0]                       coeff_o,
  output logic                                     overflow_o
);
  localparam int unsigned PW = famc_pkg::LEVEL_W + famc_pkg::STEP_W;  // the product
  localparam logic signed [PW-1:0] MAX_ABS_COEFFICIENT = PW'(famc_pkg::V1_MAX_ABS_COEFFICIENT);
  logic signed [PW-1:0] product;

  assign product = PW'(level_i) * $signed(PW'(step_i));
  assign overflow_o = product > MAX_ABS_COEFFICIENT || product < -MAX_ABS_COEFFICIENT;
  assign coeff_o = product[31:0];
endmodule

`default_nettype wire
