// famc_idct: LANES multiply-accumulates of the integer inverse DCT (docs/fixed_point.md, "Inverse
// DCT"): sum = acc + sum over the lanes of X[k] T(k, t), 32 x 16 -> 46-bit products into a 52-bit
// accumulator, and the output y = clip((sum + 2^13) >> 14, +-limit) (an arithmetic shift: floor).
// The coefficients and the basis come in lane by lane (lanes beyond N carry X = 0).
`default_nettype none

module famc_idct #(
  parameter int unsigned LANES = 8
) (
  input  wire logic [32*LANES-1:0]  coeffs_i,   // X of lane l at [32 l +: 32]
  input  wire logic [16*LANES-1:0]  basis_i,    // T of lane l at [16 l +: 16]
  input  wire logic signed [51:0]   acc_i,
  input  wire logic [31:0]          limit_i,    // 2^26 (D), 2^30 (b), 2^25 (residual)
  output logic signed [51:0]        sum_o,
  output logic signed [31:0]        sample_o    // the clipped output, when sum_o is complete
);
  logic signed [37:0] rounded;
  logic signed [45:0] product;

  always_comb begin
    sum_o = acc_i;
    for (int l = 0; l < LANES; l++) begin
      product = 46'($signed(coeffs_i[32 * l +: 32])) * 46'($signed(basis_i[16 * l +: 16]));
      sum_o = sum_o + 52'(product);
    end
    rounded = 38'((sum_o + 52'sd8192) >>> 14);
    if (rounded > $signed({6'd0, limit_i})) sample_o = $signed(limit_i);
    else if (rounded < -$signed({6'd0, limit_i})) sample_o = -$signed(limit_i);
    else sample_o = 32'(rounded);
  end
endmodule

`default_nettype wire
