// famc_ctx_ram: the context models of the current section, {pStateIdx, valMPS} each (docs/cabac.md).
// One memory for all sets: the I mesh section uses 0 .. 11, the skinning section 0 .. 5, a segment
// 0 .. 271 (MotionCtx at 0, ResidualCtx at 136; spec/contexts.def). A bin reads its context and writes
// the update back in the same cycle; a bin in the next cycle on the same context reads the new value
// (the read-modify-write of every CABAC decoder).
`default_nettype none

module famc_ctx_ram (
  input  wire logic                               clk_i,
  input  wire logic                               we_i,
  input  wire logic [famc_pkg::CTX_IDX_W-1:0]     waddr_i,
  input  wire logic [famc_pkg::CTX_STATE_W-1:0]   wdata_i,
  input  wire logic [famc_pkg::CTX_IDX_W-1:0]     raddr_i,
  output logic      [famc_pkg::CTX_STATE_W-1:0]   rdata_o
);
  famc_ram #(
    .WIDTH(famc_pkg::CTX_STATE_W),
    .DEPTH(famc_spec_pkg::CTX_SET_MOTION_COUNT + famc_spec_pkg::CTX_SET_RESIDUAL_COUNT)
  ) u_mem (
    .clk_i  (clk_i),
    .we_i   (we_i),
    .waddr_i(waddr_i),
    .wdata_i(wdata_i),
    .raddr_i(raddr_i),
    .rdata_o(rdata_o)
  );
endmodule

`default_nettype wire
