`default_nettype none
// A register that is never reset: verilated with the xrand build's flags, its value before the first
// clock edge comes from the simulation's seed. test_rtl_xrand's control that the X randomisation is
// in force (a build without it would start every decoder from zeros and prove nothing).
module xrand_probe (
  input  logic        clk_i,
  output logic [63:0] value_o
);
  logic [63:0] never_reset_q;
  always_ff @(posedge clk_i) never_reset_q <= never_reset_q;
  assign value_o = never_reset_q;
endmodule
`default_nettype wire
