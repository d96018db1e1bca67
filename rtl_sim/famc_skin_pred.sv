// famc_skin_pred: the weighted affine prediction of one (frame, cluster) pair of a vertex
// (docs/bitstream.md, "Decoding process", step 3.3; docs/fixed_point.md, "Prediction"), with the exact
// widths of every intermediate:
//   q_a = x0_a * 2^24 + sum_b D[a][b] (x0_b - c_b) + b_a * 2^12     (Q24, 46 bits signed)
//   wq_a = w * q_a                                                   (58 bits signed)
// D in Q24 (28 bits signed), b in Q12 (32 bits), x0 and the centre c on the grid (16 bits), w the
// pair's weight (13 bits, units of 2^-Qw).
`default_nettype none

module famc_skin_pred (
  input  wire logic [3*16-1:0]  x0_i,      // axis a at [16 a +: 16]
  input  wire logic [3*16-1:0]  centre_i,
  input  wire logic [9*28-1:0]  d_i,       // D[a][b] (param 3a + b) at [28 (3a + b) +: 28]
  input  wire logic [3*32-1:0]  b_i,       // b[a] at [32 a +: 32]
  input  wire logic [12:0]      weight_i,
  output logic      [3*58-1:0]  wq_o       // w q_a at [58 a +: 58]
);
  logic signed [16:0] offset [3];  // x0 - c
  logic signed [42:0] product;
  logic signed [44:0] d_sum;
  logic signed [45:0] q;

  always_comb begin
    for (int a = 0; a < 3; a++) offset[a] = $signed({1'b0, x0_i[16 * a +: 16]}) - $signed({1'b0, centre_i[16 * a +: 16]});
    wq_o = '0;
    for (int a = 0; a < 3; a++) begin
      d_sum = '0;
      for (int b = 0; b < 3; b++) begin
        product = 43'($signed(d_i[28 * (3 * a + b) +: 28])) * 43'(offset[b]);
        d_sum = d_sum + 45'(product);
      end
      q = $signed({6'd0, x0_i[16 * a +: 16], 24'd0}) + 46'(d_sum) + 46'($signed({b_i[32 * a +: 32], 12'd0}));
      wq_o[58 * a +: 58] = 58'($signed({1'b0, weight_i})) * 58'(q);
    end
  end
endmodule

`default_nettype wire
