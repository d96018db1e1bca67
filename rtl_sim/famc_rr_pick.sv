// famc_rr_pick: round-robin choice among N requesters: the first requesting one after the one served
// last (famc_axi_port's AR and AW registers).
`default_nettype none

module famc_rr_pick #(
  parameter int unsigned N = 2,
  parameter int unsigned IW = N > 1 ? $clog2(N) : 1
) (
  input  wire logic [N-1:0]  valid_i,
  input  wire logic [IW-1:0] last_i,   // the requester served last
  output logic               any_o,
  output logic      [IW-1:0] pick_o
);
  always_comb begin
    any_o = 1'b0;
    pick_o = '0;
    for (int k = N; k >= 1; k--) begin
      if (valid_i[(32'(last_i) + 32'(k)) % N]) begin
        any_o = 1'b1;
        pick_o = IW'((32'(last_i) + 32'(k)) % N);
      end
    end
  end
endmodule

`default_nettype wire
