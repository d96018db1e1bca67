// famc_parser_probe: what the parser does in this cycle, for the testbench's bin dumps, counters and
// per-phase figures (bound into famc_parser; not part of the design). A bin: its kind (0 regular,
// 1 bypass, 2 terminate), its context in the global numbering, the context state before and after,
// the bin and the engine registers after it. The phase (famc_phase_probe's numbering) changes where
// `famc cycles` begins one: at the first step of a section's byte count, and at the stream's end.
`default_nettype none

module famc_parser_probe #(
  parameter int unsigned CW = famc_pkg::CTX_IDX_W
) (
  input wire logic                                  clk_i,
  input wire logic                                  rst_ni,
  input wire logic                                  commit_i,
  input wire famc_pkg::engine_op_e                  engine_op_i,
  input wire famc_pkg::section_e                    section_i,
  input wire logic [CW-1:0]                         engine_ctx_i,
  input wire logic [famc_pkg::CTX_STATE_W-1:0]      ctx_state_i,
  input wire logic [famc_pkg::CTX_STATE_W-1:0]      ctx_state_next_i,
  input wire logic                                  engine_bin_i,
  input wire logic [8:0]                            engine_range_i,
  input wire logic [8:0]                            engine_offset_i,
  input wire logic [4:0]                            engine_cache_bits_i,
  input wire logic                                  data_byte_i,     // a data byte of the stream was read
  input wire logic                                  section_byte_i,  // ... by the engine, in a section
  input wire logic                                  out_written_i,
  input wire logic                                  out_held_i,
  input wire famc_pkg::parser_state_e               state_i
);
  logic bin_valid /* verilator public_flat_rd */;
  logic [1:0] bin_kind /* verilator public_flat_rd */;
  logic [8:0] bin_ctx /* verilator public_flat_rd */;
  logic [6:0] ctx_before /* verilator public_flat_rd */;
  logic [6:0] ctx_after /* verilator public_flat_rd */;
  logic bin /* verilator public_flat_rd */;
  logic [8:0] range /* verilator public_flat_rd */;
  logic [8:0] offset /* verilator public_flat_rd */;
  logic [4:0] cache_bits /* verilator public_flat_rd */;
  logic data_byte /* verilator public_flat_rd */;
  logic section_byte /* verilator public_flat_rd */;
  logic token_out /* verilator public_flat_rd */;
  logic busy /* verilator public_flat_rd */;       // the cycle did work (not a stall)
  logic stall_out /* verilator public_flat_rd */;  // a held word waits for a slot (famc cycles' stall out)
  logic step /* verilator public_flat_rd */;       // a step completed (famc cycles' parser steps)
  logic [5:0] state /* verilator public_flat_rd */;  // the state of this step
  logic [15:0] phase /* verilator public_flat_rd */;

  always_comb begin
    bin_valid = commit_i && (engine_op_i == famc_pkg::ENGINE_DECISION || engine_op_i == famc_pkg::ENGINE_BYPASS ||
                             engine_op_i == famc_pkg::ENGINE_TERMINATE);
    unique case (engine_op_i)
      famc_pkg::ENGINE_BYPASS:    bin_kind = 2'd1;
      famc_pkg::ENGINE_TERMINATE: bin_kind = 2'd2;
      default:                    bin_kind = 2'd0;
    endcase
    unique case (section_i)
      famc_pkg::SECTION_IMESH:    bin_ctx = 9'(famc_spec_pkg::CTX_SET_IMESH_BASE) + 9'(engine_ctx_i);
      famc_pkg::SECTION_SKINNING: bin_ctx = 9'(famc_spec_pkg::CTX_SET_SKINNING_BASE) + 9'(engine_ctx_i);
      default:                    bin_ctx = 9'(famc_spec_pkg::CTX_SET_MOTION_BASE) + 9'(engine_ctx_i);
    endcase
    ctx_before = 7'(ctx_state_i);
    ctx_after = 7'(ctx_state_next_i);
    bin = engine_bin_i;
    range = engine_range_i;
    offset = engine_offset_i;
    cache_bits = engine_cache_bits_i;
    data_byte = data_byte_i;
    section_byte = section_byte_i;
    token_out = out_written_i;
    busy = out_held_i ? out_written_i : commit_i;
    stall_out = out_held_i && !out_written_i;
    step = commit_i;
    state = 6'(state_i);
  end

  // The phase: a section's first byte-count step, or the first step of the stream's end, begins the
  // next one; the stream header's first step the first.
  famc_pkg::parser_state_e last_q;  // the state of the last step that committed
  logic [15:0] phase_q;
  logic begins;
  always_comb begin
    begins = commit_i && state_i != last_q &&
             (state_i == famc_pkg::SEC_BYTE_COUNT ||
              ((state_i == famc_pkg::STREAM_TRAILING_BYTES || state_i == famc_pkg::STREAM_END) &&
               last_q != famc_pkg::STREAM_TRAILING_BYTES));
    phase = commit_i && state_i == famc_pkg::HDR_BYTE ? 16'd0 : begins ? phase_q + 16'd1 : phase_q;
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      last_q <= famc_pkg::HDR_BYTE;
      phase_q <= '0;
    end else if (commit_i) begin
      last_q <= state_i;
      phase_q <= phase;
    end
  end
endmodule

bind famc_parser famc_parser_probe #(.CW(CW)) u_probe (
  .clk_i              (clk_i),
  .rst_ni             (rst_ni),
  .commit_i           (commit),
  .engine_op_i        (engine_op),
  .section_i          (section),
  .engine_ctx_i       (engine_ctx),
  .ctx_state_i        (ctx_state),
  .ctx_state_next_i   (ctx_state_next),
  .engine_bin_i       (engine_bin),
  .engine_range_i     (engine_range),
  .engine_offset_i    (engine_offset),
  .engine_cache_bits_i(engine_cache_bits),
  .data_byte_i        (in_valid_i && in_ready_o && !in_data_i[8]),
  .section_byte_i     (commit && (engine_section_byte || bin_pop)),
  .out_written_i      (out_written),
  .out_held_i         (out_held),
  .state_i            (state_q)
);

`default_nettype wire
