// famc_binarizer: the multi-bin syntax elements of docs/bitstream.md ("Binarizations"): FL(m), UEGk /
// sUEGk and the level-with-sign of the fast configurations (famc_elem_step). The parser starts an
// element (start_i), then runs its bins in its steps (step_i); done_o with value_o in the step of the
// element's last bin.
//
// Each step decodes the bin the engine decodes (op_o, ctx_o, bin_i). With bypass_bins_i = B >= 1 the
// bypass bins of the same element that follow it are decoded in the same step too, up to B bypass
// bins per step in all (so after a regular bin up to B, after a bypass bin up to B - 1 more), each by
// a slice of famc_bypass_bin on the bit cache the engine's bin left (merge_o: its result replaces the
// engine's). A slice may read one byte when the cache is empty and no byte was read in the step yet;
// it never waits for input, never reads past the section's bytes or the stream's end and never follows
// a truncated bin: the step then ends and the next one decodes that bin as B = 0 would, so errors and
// their order are those of B = 0. B = 0 is the one-bin-per-step decoder of the HLS model.
`default_nettype none

module famc_binarizer #(
  parameter int unsigned BYPASS_BINS = 0  // the most bypass bins per step the hardware has (0 .. 3)
) (
  input  wire logic                               clk_i,
  input  wire logic                               rst_ni,
  input  wire logic                               commit_i,
  input  wire logic [1:0]                         bypass_bins_i,  // B in use (<= BYPASS_BINS), held
  // the engine's bin of the current element in this step
  input  wire logic                               step_i,
  output famc_pkg::engine_op_e                    op_o,
  output logic      [famc_pkg::CTX_IDX_W-1:0]     ctx_o,
  input  wire logic                               bin_i,
  input  wire logic                               truncated_i,
  // the engine after its bin: codIRange, codIOffset, bit cache, whether it read (codIRange and the
  // input are used only by the slices: not when BYPASS_BINS = 0)
  /* verilator lint_off UNUSEDSIGNAL */
  input  wire logic [8:0]                         range_i,
  input  wire logic [8:0]                         offset_i,
  input  wire logic [15:0]                        cache_i,
  input  wire logic [4:0]                         cache_bits_i,
  input  wire logic                               fetched_i,
  // the input, for a byte the slices read
  input  wire logic                               section_room_i,
  input  wire logic                               eos_seen_i,
  input  wire logic                               byte_valid_i,
  input  wire logic [7:0]                         byte_i,
  input  wire logic                               byte_eos_i,
  /* verilator lint_on UNUSEDSIGNAL */
  output logic                                    byte_pop_o,      // a slice took the input byte
  // the engine after the slices
  output logic                                    merge_o,
  output logic      [8:0]                         merge_offset_o,
  output logic      [15:0]                        merge_cache_o,
  output logic      [4:0]                         merge_bits_o,
  // the element
  output logic                                    done_o,
  output logic signed [31:0]                      value_o,
  output logic                                    fail_o,
  output logic      [famc_spec_pkg::ERROR_W-1:0]  fail_error_o,
  // the next element (famc_pkg::elem_fl / elem_uegk / elem_level), started after this step's bins
  input  wire logic                               start_i,
  input  wire logic [famc_pkg::ELEM_W-1:0]        start_elem_i
);
  localparam int unsigned SW = famc_pkg::ELEM_STATE_W;
  localparam int unsigned EW = famc_spec_pkg::ERROR_W;
  localparam int unsigned S = BYPASS_BINS + 1;  // slices: the engine's bin, then the bypass bins

  logic [SW-1:0] state_q, state_d;
  famc_pkg::engine_op_e op0;
  /* verilator lint_off UNUSEDSIGNAL */
  logic [1:0] extra_bins;  // bypass bins the slices may add in this step (no slices: unused)
  /* verilator lint_on UNUSEDSIGNAL */

  always_comb begin
    extra_bins = '0;
    if (bypass_bins_i != 2'd0 && !truncated_i) begin
      extra_bins = op0 == famc_pkg::ENGINE_BYPASS ? bypass_bins_i - 2'd1 : bypass_bins_i;
    end
  end

  // Slice s: its bin (slice 0: the engine's), the element after it, the engine after it, whether it
  // ran; then the step's result so far (end_*: the last slice
  // that ran, since a slice runs only after one that did not end the element).
  for (genvar s = 0; s < S; s++) begin : g_slice
    logic run, done, fail;
    // the slice's bin: read only by the bound probe (rtl_sim/probes/), by hierarchical name
    /* verilator lint_off UNUSEDSIGNAL */
    logic bin;
    /* verilator lint_on UNUSEDSIGNAL */
    logic [SW-1:0] state;
    logic signed [31:0] value;
    logic [EW-1:0] fail_error;
    logic [8:0] offset;
    logic [15:0] cache;
    logic [4:0] bits;
    logic [SW-1:0] end_state;
    logic end_done, end_fail, end_merge, end_pop;
    logic signed [31:0] end_value;
    logic [EW-1:0] end_fail_error;
    logic [8:0] end_offset;
    logic [15:0] end_cache;
    logic [4:0] end_bits;
    if (s == 0) begin : g_engine_bin
      famc_elem_step u_step (
        .state_i     (state_q),
        .op_o        (op0),
        .ctx_o       (ctx_o),
        .bin_i       (bin_i),
        .state_o     (state),
        .done_o      (done),
        .value_o     (value),
        .fail_o      (fail),
        .fail_error_o(fail_error)
      );
      assign run = step_i;
      assign bin = bin_i;
      assign offset = offset_i;
      assign cache = cache_i;
      assign bits = cache_bits_i;
      assign end_state = run ? state : state_q;
      assign end_done = run && done;
      assign end_value = value;
      assign end_fail = run && fail;
      assign end_fail_error = fail_error;
      assign end_merge = 1'b0;
      assign end_pop = 1'b0;
      assign end_offset = offset;
      assign end_cache = cache;
      assign end_bits = bits;
    end else begin : g_bypass_bin
      famc_pkg::engine_op_e op;
      logic need_byte, can_read, pop;
      logic [15:0] cache_f;
      logic [4:0] bits_f;
      /* verilator lint_off UNUSEDSIGNAL */
      logic [famc_pkg::CTX_IDX_W-1:0] no_ctx;  // a bypass bin has no context
      /* verilator lint_on UNUSEDSIGNAL */
      famc_elem_step u_step (
        .state_i     (g_slice[s-1].state),
        .op_o        (op),
        .ctx_o       (no_ctx),
        .bin_i       (bin),
        .state_o     (state),
        .done_o      (done),
        .value_o     (value),
        .fail_o      (fail),
        .fail_error_o(fail_error)
      );
      assign need_byte = g_slice[s-1].bits == 5'd0;
      assign can_read = !fetched_i && !g_slice[s-1].end_pop && section_room_i && !eos_seen_i && byte_valid_i && !byte_eos_i;
      assign run = g_slice[s-1].run && !g_slice[s-1].done && op == famc_pkg::ENGINE_BYPASS && 2'(s) <= extra_bins &&
                   (!need_byte || can_read);
      assign pop = run && need_byte;
      assign cache_f = need_byte ? {8'd0, byte_i} : g_slice[s-1].cache;
      assign bits_f = need_byte ? 5'd8 : g_slice[s-1].bits;
      famc_bypass_bin u_bypass_bin (
        .range_i (range_i),
        .offset_i(g_slice[s-1].offset),
        .cache_i (cache_f),
        .bits_i  (bits_f),
        .bin_o   (bin),
        .offset_o(offset),
        .cache_o (cache),
        .bits_o  (bits)
      );
      assign end_state = run ? state : g_slice[s-1].end_state;
      assign end_done = run ? done : g_slice[s-1].end_done;
      assign end_value = run ? value : g_slice[s-1].end_value;
      assign end_fail = run ? fail : g_slice[s-1].end_fail;
      assign end_fail_error = run ? fail_error : g_slice[s-1].end_fail_error;
      assign end_merge = run || g_slice[s-1].end_merge;
      assign end_pop = pop || g_slice[s-1].end_pop;
      assign end_offset = run ? offset : g_slice[s-1].end_offset;
      assign end_cache = run ? cache : g_slice[s-1].end_cache;
      assign end_bits = run ? bits : g_slice[s-1].end_bits;
    end
  end

  assign op_o = step_i ? op0 : famc_pkg::ENGINE_IDLE;
  assign done_o = g_slice[S-1].end_done;
  assign value_o = g_slice[S-1].end_value;
  assign fail_o = g_slice[S-1].end_fail;
  assign fail_error_o = g_slice[S-1].end_fail_error;
  assign merge_o = g_slice[S-1].end_merge;
  assign merge_offset_o = g_slice[S-1].end_offset;
  assign merge_cache_o = g_slice[S-1].end_cache;
  assign merge_bits_o = g_slice[S-1].end_bits;
  assign byte_pop_o = g_slice[S-1].end_pop;
  assign state_d = start_i ? famc_pkg::elem_state_start(start_elem_i) : g_slice[S-1].end_state;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) state_q <= famc_pkg::elem_state_start(famc_pkg::elem_fl(5'd0, 1'b1, '0));
    else if (commit_i) state_q <= state_d;
  end

`ifndef SYNTHESIS
  a_bypass_bins: assert property (@(posedge clk_i) disable iff (!rst_ni) 32'(bypass_bins_i) <= BYPASS_BINS)
    else $error("famc_binarizer: bypass_bins_i above BYPASS_BINS");
  // A slice reads a byte only when neither the engine nor an earlier slice read one in the step.
  a_one_read: assert property (@(posedge clk_i) disable iff (!rst_ni) !(fetched_i && byte_pop_o))
    else $error("famc_binarizer: two bytes read in a step");
`endif
endmodule

`default_nettype wire
