// famc_cos_rom: the basis T(k, t) of a length-N inverse DCT, Q14 (docs/fixed_point.md, "Inverse DCT"):
//   T(0, t) = cos_rom[32]  (2^14 / sqrt 2),
//   T(k, t) = +-cos_rom[...] of the angle a = ((2t + 1) k << (6 - log2 N)) mod 256 by quarter waves.
// One lookup per instance; the inverse DCT has one instance per multiply-accumulate lane.
`default_nettype none

module famc_cos_rom (
  input  wire logic [2:0]         log2_length_i,  // log2 N, 0 .. 6
  input  wire logic [5:0]         k_i,            // frequency index
  input  wire logic [5:0]         t_i,            // output index
  output logic signed [15:0]      basis_o
);
  logic [7:0] angle;
  logic [6:0] index;
  logic negative;
  logic [13:0] product;

  always_comb begin
    product = (14'(t_i) * 14'd2 + 14'd1) * 14'(k_i);
    angle = 8'(product << (3'd6 - log2_length_i));
    index = 7'd32;
    negative = 1'b0;
    if (k_i != 6'd0) begin
      if (angle <= 8'd64) begin
        index = 7'(angle);
      end else if (angle <= 8'd128) begin
        index = 7'(8'd128 - angle);
        negative = 1'b1;
      end else if (angle <= 8'd192) begin
        index = 7'(angle - 8'd128);
        negative = 1'b1;
      end else begin
        index = 7'(9'd256 - 9'(angle));
      end
    end
    basis_o = negative ? -$signed({1'b0, famc_tables_pkg::cos_rom(index)}) : $signed({1'b0, famc_tables_pkg::cos_rom(index)});
  end
endmodule

`default_nettype wire
