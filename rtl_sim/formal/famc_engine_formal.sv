// famc_engine_formal: the proof harness of famc_cabac_engine (scripts/formal, proof "engine"). Every
// input is free in every cycle: any operation, committed or not, any context state, any byte or gap,
// section end or end of stream. What the parser guarantees is assumed, as famc_cabac_engine's own
// assertions (scripts/formal turns them into assumptions; the simulation checks them): no step
// completes while the byte it needs is missing, bins only in a decoding state (after the reset or an ENGINE_START whose codIOffset is below 510, until a
// terminating 1: a valid stream), and bypass bins of the same cycle that keep codIOffset below
// codIRange. Proven: codIRange in 256 .. 510 after every renormalisation, codIOffset below it, and
// the bit cache bound (a_range_renormalised, a_offset_below_range, a_live_state, a_cache_bound).
`default_nettype none

module famc_engine_formal (
  input  wire logic                             clk_i,
  input  wire logic                             rst_ni,
  input  wire famc_pkg::engine_op_e             op_i,
  input  wire logic                             commit_i,
  input  wire logic [famc_pkg::CTX_STATE_W-1:0] ctx_state_i,
  input  wire logic                             section_room_i,
  input  wire logic                             eos_seen_i,
  input  wire logic                             byte_valid_i,
  input  wire logic [7:0]                       byte_i,
  input  wire logic                             byte_eos_i,
  input  wire logic                             merge_i,
  input  wire logic [8:0]                       merge_offset_i,
  input  wire logic [15:0]                      merge_cache_i,
  input  wire logic [4:0]                       merge_bits_i
);
  logic [famc_pkg::CTX_STATE_W-1:0] ctx_state;
  logic byte_pop, eos_read, section_byte, truncated, stall, bin, start_done, start_bad, align_nonzero, fetched;
  logic [8:0] range, offset;
  logic [15:0] cache;
  logic [4:0] cache_bits;

  famc_cabac_engine u_engine (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    .op_i           (op_i),
    .commit_i       (commit_i),
    .ctx_state_i    (ctx_state_i),
    .ctx_state_o    (ctx_state),
    .section_room_i (section_room_i),
    .eos_seen_i     (eos_seen_i),
    .byte_valid_i   (byte_valid_i),
    .byte_i         (byte_i),
    .byte_eos_i     (byte_eos_i),
    .byte_pop_o     (byte_pop),
    .eos_read_o     (eos_read),
    .section_byte_o (section_byte),
    .truncated_o    (truncated),
    .stall_o        (stall),
    .bin_o          (bin),
    .start_done_o   (start_done),
    .start_bad_o    (start_bad),
    .align_nonzero_o(align_nonzero),
    .range_o        (range),
    .offset_o       (offset),
    .cache_o        (cache),
    .cache_bits_o   (cache_bits),
    .fetched_o      (fetched),
    .merge_i        (merge_i),
    .merge_offset_i (merge_offset_i),
    .merge_cache_i  (merge_cache_i),
    .merge_bits_i   (merge_bits_i)
  );

  // The run starts in reset.
  `FORMAL_STARTS_IN_RESET
endmodule

`default_nettype wire
