// famc_parser: process 1 of the famc decoder, the CABAC engine and the syntax parser (docs/rtl.md).
//
// It reads the byte stream, parses the stream header, the I mesh and skinning sections and every
// segment, and sends the in-band command stream (spec/tokens.def) to the delta prediction. One step
// per cycle, as the HLS model's Parser (hls/famc_hls_parser.h), with the same cycle behaviour: at most
// one bin (bypass_bins_i = 0; otherwise the bypass bins of the element that follow it too, see
// famc_binarizer), one input word and one output token per step; a step that needs a byte that has not
// arrived stalls without changing any state; while the output register holds a token that the FIFO
// did not take, the parser makes no step. The state is one register (famc_pkg::parser_state_e); each
// section's syntax is a module that acts in the states it owns, all sharing the engine, the context
// memory and the binarizer. The first error ends the stream: the end token with the status, then the
// rest of the stream's input up to its end marker is discarded and the next stream begins.
`default_nettype none

module famc_parser #(
  parameter int unsigned BYPASS_BINS = 0,  // the most bypass bins per step (famc_binarizer)
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL,  // the hardware level (spec/profile.def): V, T and W
  parameter bit VERTICES_ON_CHIP = famc_pkg::level_vertices_on_chip(LEVEL),  // famc_skinning_section
  parameter int unsigned MEM_DATA_W = 64
) (
  input  wire logic                         clk_i,
  input  wire logic                         rst_ni,
  input  wire logic [1:0]                   bypass_bins_i,  // in use, held for a stream
  // byte stream in: {end of stream, data byte}
  input  wire logic                         in_valid_i,
  output logic                              in_ready_o,
  input  wire logic [famc_pkg::IN_W-1:0]    in_data_i,
  // tokens out
  output logic                              out_valid_o,
  input  wire logic                         out_ready_i,
  output logic      [famc_pkg::TOKEN_W-1:0] out_data_o,
  // the skinning section's external memory streams (famc_skinning_section; idle when VERTICES_ON_CHIP)
  output logic      [1:0]                   mem_ar_valid_o,
  input  wire logic [1:0]                   mem_ar_ready_i,
  output logic      [63:0]                  mem_ar_addr_o,
  output logic      [15:0]                  mem_ar_len_o,
  input  wire logic [1:0]                   mem_r_valid_i,
  input  wire logic [MEM_DATA_W-1:0]        mem_r_data_i,
  output logic                              mem_aw_valid_o,
  input  wire logic                         mem_aw_ready_i,
  output logic      [31:0]                  mem_aw_addr_o,
  output logic      [7:0]                   mem_aw_len_o,
  output logic                              mem_w_valid_o,
  input  wire logic                         mem_w_ready_i,
  output logic      [MEM_DATA_W-1:0]        mem_w_data_o,
  output logic      [MEM_DATA_W/8-1:0]      mem_w_strb_o,
  output logic                              mem_w_last_o,
  input  wire logic                         mem_b_valid_i,
  output logic                              mem_write_idle_o   // every write has its response
);
  localparam int unsigned CW = famc_pkg::CTX_IDX_W;
  localparam int unsigned EW = famc_spec_pkg::ERROR_W;

  famc_pkg::parser_state_e state_q, state_d;
  logic [EW-1:0] error_q, error_d, element_error, truncated_error;
  logic eos_seen_q, eos_seen_d;
  famc_pkg::parser_owner_e owner;
  logic elem_state, step, stall, commit, run;

  // the output register
  logic word_valid, out_held;
  // out_written: the cycle the output word is written, read only by the bound probe (rtl_sim/probes/)
  /* verilator lint_off UNUSEDSIGNAL */
  logic out_written;
  /* verilator lint_on UNUSEDSIGNAL */
  logic [famc_pkg::TOKEN_W-1:0] word;

  // the engine, the contexts, the binarizer
  famc_pkg::engine_op_e engine_op, module_op;
  logic [CW-1:0] engine_ctx, module_ctx;
  logic [famc_pkg::CTX_STATE_W-1:0] ctx_state, ctx_state_next;
  logic ctx_we;
  logic [CW-1:0] ctx_waddr;
  logic [famc_pkg::CTX_STATE_W-1:0] ctx_wdata;
  logic engine_bin, engine_pop, engine_eos_read, engine_section_byte, engine_truncated, engine_stall;
  logic engine_start_done, engine_start_bad, engine_align_nonzero;
  logic [8:0] engine_range, engine_offset;
  logic [15:0] engine_cache;
  logic [4:0] engine_cache_bits;
  logic engine_fetched, bin_pop, merge;
  logic [8:0] merge_offset;
  logic [15:0] merge_cache;
  logic [4:0] merge_bits;
  famc_pkg::engine_op_e bin_op;
  logic [CW-1:0] bin_ctx;
  logic bin_done, bin_fail;
  logic signed [31:0] bin_value;
  logic [EW-1:0] bin_fail_error;
  logic start;
  logic [famc_pkg::ELEM_W-1:0] start_elem;

  // raw bytes (header, byte counts, the stream's end)
  logic raw_request, raw_stall, raw_pop, raw_eos;

  // the modules' step outputs
  logic module_state_valid, module_emit, module_fail, module_start;
  famc_pkg::parser_state_e module_state;
  logic [famc_pkg::TOKEN_W-1:0] module_token;
  logic [EW-1:0] module_fail_error;
  logic [famc_pkg::ELEM_W-1:0] module_start_elem;

  // stream header
  logic hdr_raw, hdr_state_valid, hdr_emit, hdr_fail, hdr_stream_start, hdr_open_imesh;
  famc_pkg::parser_state_e hdr_state;
  logic [famc_pkg::TOKEN_W-1:0] hdr_token;
  logic [EW-1:0] hdr_fail_error;
  logic [4:0] grid_bits, vertex_bits;
  logic [3:0] weight_bits;
  logic [2:0] f_shift;
  logic [6:0] segment_frames;
  logic [famc_pkg::vertex_count_w(LEVEL)-1:0] num_vertices;
  logic [famc_pkg::triangle_count_w(LEVEL)-1:0] num_triangles;
  logic [famc_pkg::FRAME_W-1:0] num_p_frames;
  // framer
  logic fr_raw, fr_ctx_we, fr_state_valid, fr_emit, fr_fail, fr_start, fr_finished, section_room;
  famc_pkg::engine_op_e fr_op;
  logic [CW-1:0] fr_ctx_waddr;
  famc_pkg::parser_state_e fr_state;
  logic [famc_pkg::TOKEN_W-1:0] fr_token;
  logic [EW-1:0] fr_fail_error;
  logic [famc_pkg::ELEM_W-1:0] fr_start_elem;
  famc_pkg::section_e section;
  logic [21:0] frames_done;
  // I mesh
  famc_pkg::engine_op_e im_op;
  logic im_state_valid, im_emit, im_fail, im_start;
  famc_pkg::parser_state_e im_state;
  logic [famc_pkg::TOKEN_W-1:0] im_token;
  logic [EW-1:0] im_fail_error;
  logic [famc_pkg::ELEM_W-1:0] im_start_elem;
  // skinning
  famc_pkg::engine_op_e sk_op;
  logic [CW-1:0] sk_ctx;
  logic sk_state_valid, sk_emit, sk_fail, sk_start, sk_mem_stall;
  famc_pkg::parser_state_e sk_state;
  logic [famc_pkg::TOKEN_W-1:0] sk_token;
  logic [EW-1:0] sk_fail_error;
  logic [famc_pkg::ELEM_W-1:0] sk_start_elem;
  logic [famc_pkg::CLUSTER_COUNT_W-1:0] num_clusters;
  // segment header
  famc_pkg::engine_op_e sg_op;
  logic sg_state_valid, sg_emit, sg_fail, sg_start, segment_start;
  famc_pkg::parser_state_e sg_state;
  logic [famc_pkg::TOKEN_W-1:0] sg_token;
  logic [EW-1:0] sg_fail_error;
  logic [famc_pkg::ELEM_W-1:0] sg_start_elem;
  logic [famc_pkg::DCT_W-1:0] dct_length, f_max;
  logic [15:0] level_k;
  logic [3:0] level_two_ctx;
  // DCT row
  famc_pkg::engine_op_e row_op;
  logic [CW-1:0] row_ctx;
  logic row_state_valid, row_emit, row_fail, row_start;
  famc_pkg::parser_state_e row_state;
  logic [famc_pkg::TOKEN_W-1:0] row_token;
  logic [EW-1:0] row_fail_error;
  logic [famc_pkg::ELEM_W-1:0] row_start_elem;

  // ---- which module acts in the current state, and whether it decodes a multi-bin element: then
  // famc_binarizer runs the element's bins first and the state's code consumes the value in the step
  // of its last bin (spec/parser_states.def) ----
  assign owner = famc_pkg::state_owner(state_q);
  assign elem_state = famc_pkg::state_multi_bin(state_q);

  // ---- the step ----
  // No step while the output register holds a token, or while the skinning section waits for the
  // external memory (a function of the state and the memory only).
  assign step = !out_held && !sk_mem_stall;

  always_comb begin
    module_op = famc_pkg::ENGINE_IDLE;
    module_ctx = '0;
    raw_request = 1'b0;
    unique case (owner)
      famc_pkg::OWNER_STREAM_HEADER: raw_request = hdr_raw;
      famc_pkg::OWNER_SECTION_FRAMER: begin
        module_op = fr_op;
        raw_request = fr_raw;
      end
      famc_pkg::OWNER_IMESH_SECTION: module_op = im_op;
      famc_pkg::OWNER_SKINNING_SECTION: begin
        module_op = sk_op;
        module_ctx = sk_ctx;
      end
      famc_pkg::OWNER_SEGMENT_HEADER: module_op = sg_op;
      default: begin
        module_op = row_op;
        module_ctx = row_ctx;
      end
    endcase
    engine_op = famc_pkg::ENGINE_IDLE;
    engine_ctx = module_ctx;
    if (step) begin
      engine_op = elem_state ? bin_op : module_op;
      engine_ctx = elem_state ? bin_ctx : module_ctx;
    end
    if (!step) raw_request = 1'b0;
  end

  // A raw byte: the next input word, or the end of the data once its marker was read.
  assign raw_stall = raw_request && !eos_seen_q && !in_valid_i;
  assign raw_pop = raw_request && !eos_seen_q && in_valid_i;
  assign raw_eos = raw_request && (eos_seen_q || (in_valid_i && in_data_i[8]));
  assign in_ready_o = raw_pop || engine_pop || bin_pop;

  assign stall = engine_stall || raw_stall;
  assign commit = step && !stall;

  always_comb begin
    module_state_valid = 1'b0;
    module_state = state_q;
    module_emit = 1'b0;
    module_token = '0;
    module_fail = 1'b0;
    module_fail_error = famc_spec_pkg::ERR_OK;
    module_start = 1'b0;
    module_start_elem = '0;
    unique case (owner)
      famc_pkg::OWNER_STREAM_HEADER: begin
        module_state_valid = hdr_state_valid;
        module_state = hdr_state;
        module_emit = hdr_emit;
        module_token = hdr_token;
        module_fail = hdr_fail;
        module_fail_error = hdr_fail_error;
      end
      famc_pkg::OWNER_SECTION_FRAMER: begin
        module_state_valid = fr_state_valid;
        module_state = fr_state;
        module_emit = fr_emit;
        module_token = fr_token;
        module_fail = fr_fail;
        module_fail_error = fr_fail_error;
        module_start = fr_start;
        module_start_elem = fr_start_elem;
      end
      famc_pkg::OWNER_IMESH_SECTION: begin
        module_state_valid = im_state_valid;
        module_state = im_state;
        module_emit = im_emit;
        module_token = im_token;
        module_fail = im_fail;
        module_fail_error = im_fail_error;
        module_start = im_start;
        module_start_elem = im_start_elem;
      end
      famc_pkg::OWNER_SKINNING_SECTION: begin
        module_state_valid = sk_state_valid;
        module_state = sk_state;
        module_emit = sk_emit;
        module_token = sk_token;
        module_fail = sk_fail;
        module_fail_error = sk_fail_error;
        module_start = sk_start;
        module_start_elem = sk_start_elem;
      end
      famc_pkg::OWNER_SEGMENT_HEADER: begin
        module_state_valid = sg_state_valid;
        module_state = sg_state;
        module_emit = sg_emit;
        module_token = sg_token;
        module_fail = sg_fail;
        module_fail_error = sg_fail_error;
        module_start = sg_start;
        module_start_elem = sg_start_elem;
      end
      default: begin
        module_state_valid = row_state_valid;
        module_state = row_state;
        module_emit = row_emit;
        module_token = row_token;
        module_fail = row_fail;
        module_fail_error = row_fail_error;
        module_start = row_start;
        module_start_elem = row_start_elem;
      end
    endcase
  end

  // Errors in the order they arise within a step: the engine's truncation, the binarization's bound,
  // then the state's own checks; the first one is the stream's status.
  always_comb begin
    unique case (section)
      famc_pkg::SECTION_IMESH:    truncated_error = famc_spec_pkg::ERR_IMESH_TRUNCATED;
      famc_pkg::SECTION_SKINNING: truncated_error = famc_spec_pkg::ERR_SKINNING_TRUNCATED;
      default:                    truncated_error = famc_spec_pkg::ERR_SEGMENT_TRUNCATED;
    endcase
    element_error = error_q;
    if (element_error == famc_spec_pkg::ERR_OK && engine_truncated) element_error = truncated_error;
    if (element_error == famc_spec_pkg::ERR_OK && elem_state && bin_fail) element_error = bin_fail_error;
  end
  // An element's value is used only when its last bin was decoded without an error.
  assign run = !elem_state || (bin_done && element_error == famc_spec_pkg::ERR_OK);

  always_comb begin
    error_d = element_error;
    if (error_d == famc_spec_pkg::ERR_OK && module_fail) error_d = module_fail_error;
    state_d = state_q;
    if (module_state_valid) state_d = module_state;
    if (error_d != famc_spec_pkg::ERR_OK && state_d != famc_pkg::STREAM_END && state_d != famc_pkg::STREAM_DRAIN)
      state_d = famc_pkg::STREAM_END;
    eos_seen_d = eos_seen_q || (raw_pop && in_data_i[8]) || engine_eos_read;
    if (fr_finished) begin  // the next stream
      state_d = famc_pkg::HDR_BYTE;
      error_d = famc_spec_pkg::ERR_OK;
      eos_seen_d = 1'b0;
    end
  end

  assign start = commit && module_start;
  assign start_elem = module_start_elem;
  // A token of the step that raises the stream's error is dropped, as the HLS model drops it: it may
  // come from a bin decoded past the section's end.
  assign word_valid = commit && module_emit && (error_q != famc_spec_pkg::ERR_OK || (element_error == famc_spec_pkg::ERR_OK && !module_fail));
  assign word = module_token;

  // The context memory: a decision's update, or the initialisation of the section's contexts.
  always_comb begin
    ctx_we = commit && (fr_ctx_we || engine_op == famc_pkg::ENGINE_DECISION);
    ctx_waddr = fr_ctx_we ? fr_ctx_waddr : engine_ctx;
    ctx_wdata = fr_ctx_we ? famc_tables_pkg::CTX_INIT_STATE : ctx_state_next;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= famc_pkg::HDR_BYTE;
      error_q <= famc_spec_pkg::ERR_OK;
      eos_seen_q <= 1'b0;
    end else if (commit) begin
      state_q <= state_d;
      error_q <= error_d;
      eos_seen_q <= eos_seen_d;
    end
  end

  // ---- the shared engine, contexts, binarizer and output register ----
  famc_ctx_ram u_ctx_ram (
    .clk_i  (clk_i),
    .we_i   (ctx_we),
    .waddr_i(ctx_waddr),
    .wdata_i(ctx_wdata),
    .raddr_i(engine_ctx),
    .rdata_o(ctx_state)
  );

  famc_cabac_engine u_engine (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    .op_i           (engine_op),
    .commit_i       (commit),
    .ctx_state_i    (ctx_state),
    .ctx_state_o    (ctx_state_next),
    .section_room_i (section_room),
    .eos_seen_i     (eos_seen_q),
    .byte_valid_i   (in_valid_i),
    .byte_i         (in_data_i[7:0]),
    .byte_eos_i     (in_data_i[8]),
    .byte_pop_o     (engine_pop),
    .eos_read_o     (engine_eos_read),
    .section_byte_o (engine_section_byte),
    .truncated_o    (engine_truncated),
    .stall_o        (engine_stall),
    .bin_o          (engine_bin),
    .start_done_o   (engine_start_done),
    .start_bad_o    (engine_start_bad),
    .align_nonzero_o(engine_align_nonzero),
    .range_o        (engine_range),
    .offset_o       (engine_offset),
    .cache_o        (engine_cache),
    .cache_bits_o   (engine_cache_bits),
    .fetched_o      (engine_fetched),
    .merge_i        (merge),
    .merge_offset_i (merge_offset),
    .merge_cache_i  (merge_cache),
    .merge_bits_i   (merge_bits)
  );

  famc_binarizer #(.BYPASS_BINS(BYPASS_BINS)) u_binarizer (
    .clk_i         (clk_i),
    .rst_ni        (rst_ni),
    .commit_i      (commit),
    .bypass_bins_i (bypass_bins_i),
    .step_i        (step && elem_state),
    .op_o          (bin_op),
    .ctx_o         (bin_ctx),
    .bin_i         (engine_bin),
    .truncated_i   (engine_truncated),
    .range_i       (engine_range),
    .offset_i      (engine_offset),
    .cache_i       (engine_cache),
    .cache_bits_i  (engine_cache_bits),
    .fetched_i     (engine_fetched),
    .section_room_i(section_room),
    .eos_seen_i    (eos_seen_q),
    .byte_valid_i  (in_valid_i),
    .byte_i        (in_data_i[7:0]),
    .byte_eos_i    (in_data_i[8]),
    .byte_pop_o    (bin_pop),
    .merge_o       (merge),
    .merge_offset_o(merge_offset),
    .merge_cache_o (merge_cache),
    .merge_bits_o  (merge_bits),
    .done_o        (bin_done),
    .value_o       (bin_value),
    .fail_o        (bin_fail),
    .fail_error_o  (bin_fail_error),
    .start_i       (start),
    .start_elem_i  (start_elem)
  );

  famc_out_reg #(.WIDTH(famc_pkg::TOKEN_W)) u_out_reg (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .word_valid_i(word_valid),
    .word_i      (word),
    .valid_o     (out_valid_o),
    .ready_i     (out_ready_i),
    .data_o      (out_data_o),
    .held_o      (out_held),
    .written_o   (out_written)
  );

  // ---- the syntax ----
  famc_stream_header #(.LEVEL(LEVEL)) u_stream_header (
    .clk_i           (clk_i),
    .rst_ni          (rst_ni),
    .state_i         (state_q),
    .commit_i        (commit),
    .restart_i       (fr_finished),
    .raw_o           (hdr_raw),
    .raw_eos_i       (raw_eos),
    .raw_byte_i      (in_data_i[7:0]),
    .state_valid_o   (hdr_state_valid),
    .state_o         (hdr_state),
    .emit_o          (hdr_emit),
    .token_o         (hdr_token),
    .fail_o          (hdr_fail),
    .fail_error_o    (hdr_fail_error),
    .stream_start_o  (hdr_stream_start),
    .open_imesh_o    (hdr_open_imesh),
    .grid_bits_o     (grid_bits),
    .weight_bits_o   (weight_bits),
    .f_shift_o       (f_shift),
    .segment_frames_o(segment_frames),
    .num_vertices_o  (num_vertices),
    .num_triangles_o (num_triangles),
    .num_p_frames_o  (num_p_frames),
    .vertex_bits_o   (vertex_bits)
  );

  famc_section_framer u_section_framer (
    .clk_i           (clk_i),
    .rst_ni          (rst_ni),
    .state_i         (state_q),
    .commit_i        (commit),
    .stream_start_i  (hdr_stream_start),
    .open_imesh_i    (hdr_open_imesh),
    .segment_frames_i(segment_frames),
    .num_p_frames_i  (num_p_frames),
    .error_i         (error_q),
    .raw_o           (fr_raw),
    .raw_eos_i       (raw_eos),
    .raw_byte_i      (in_data_i[7:0]),
    .eos_seen_i      (eos_seen_q),
    .op_o            (fr_op),
    .bin_i           (engine_bin),
    .start_done_i    (engine_start_done),
    .start_bad_i     (engine_start_bad),
    .align_nonzero_i (engine_align_nonzero),
    .section_byte_i  (engine_section_byte || bin_pop),
    .section_room_o  (section_room),
    .ctx_we_o        (fr_ctx_we),
    .ctx_waddr_o     (fr_ctx_waddr),
    .state_valid_o   (fr_state_valid),
    .state_o         (fr_state),
    .emit_o          (fr_emit),
    .token_o         (fr_token),
    .fail_o          (fr_fail),
    .fail_error_o    (fr_fail_error),
    .start_o         (fr_start),
    .start_elem_o    (fr_start_elem),
    .finished_o      (fr_finished),
    .section_o       (section),
    .frames_done_o   (frames_done)
  );

  famc_imesh_section #(.LEVEL(LEVEL)) u_imesh_section (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    .state_i        (state_q),
    .commit_i       (commit),
    .run_i          (run),
    .grid_bits_i    (grid_bits),
    .num_vertices_i (num_vertices),
    .num_triangles_i(num_triangles),
    .vertex_bits_i  (vertex_bits),
    .value_i        (bin_value),
    .op_o           (im_op),
    .bin_i          (engine_bin),
    .state_valid_o  (im_state_valid),
    .state_o        (im_state),
    .emit_o         (im_emit),
    .token_o        (im_token),
    .fail_o         (im_fail),
    .fail_error_o   (im_fail_error),
    .start_o        (im_start),
    .start_elem_o   (im_start_elem)
  );

  famc_skinning_section #(.LEVEL(LEVEL), .VERTICES_ON_CHIP(VERTICES_ON_CHIP), .MEM_DATA_W(MEM_DATA_W)) u_skinning_section (
    .clk_i         (clk_i),
    .rst_ni        (rst_ni),
    .state_i       (state_q),
    .commit_i      (commit),
    .run_i         (run),
    .grid_bits_i   (grid_bits),
    .weight_bits_i (weight_bits),
    .num_vertices_i(num_vertices),
    .value_i       (bin_value),
    .op_o          (sk_op),
    .ctx_o         (sk_ctx),
    .bin_i         (engine_bin),
    .state_valid_o (sk_state_valid),
    .state_o       (sk_state),
    .emit_o        (sk_emit),
    .token_o       (sk_token),
    .fail_o        (sk_fail),
    .fail_error_o  (sk_fail_error),
    .start_o       (sk_start),
    .start_elem_o  (sk_start_elem),
    .num_clusters_o(num_clusters),
    .mem_stall_o   (sk_mem_stall),
    .mem_write_idle_o(mem_write_idle_o),
    .mem_ar_valid_o(mem_ar_valid_o),
    .mem_ar_ready_i(mem_ar_ready_i),
    .mem_ar_addr_o (mem_ar_addr_o),
    .mem_ar_len_o  (mem_ar_len_o),
    .mem_r_valid_i (mem_r_valid_i),
    .mem_r_data_i  (mem_r_data_i),
    .mem_aw_valid_o(mem_aw_valid_o),
    .mem_aw_ready_i(mem_aw_ready_i),
    .mem_aw_addr_o (mem_aw_addr_o),
    .mem_aw_len_o  (mem_aw_len_o),
    .mem_w_valid_o (mem_w_valid_o),
    .mem_w_ready_i (mem_w_ready_i),
    .mem_w_data_o  (mem_w_data_o),
    .mem_w_strb_o  (mem_w_strb_o),
    .mem_w_last_o  (mem_w_last_o),
    .mem_b_valid_i (mem_b_valid_i)
  );

  famc_segment_header u_segment_header (
    .clk_i           (clk_i),
    .rst_ni          (rst_ni),
    .state_i         (state_q),
    .commit_i        (commit),
    .run_i           (run),
    .f_shift_i       (f_shift),
    .segment_frames_i(segment_frames),
    .num_p_frames_i  (num_p_frames),
    .frames_done_i   (frames_done),
    .value_i         (bin_value),
    .op_o            (sg_op),
    .bin_i           (engine_bin),
    .state_valid_o   (sg_state_valid),
    .state_o         (sg_state),
    .emit_o          (sg_emit),
    .token_o         (sg_token),
    .fail_o          (sg_fail),
    .fail_error_o    (sg_fail_error),
    .start_o         (sg_start),
    .start_elem_o    (sg_start_elem),
    .segment_start_o (segment_start),
    .dct_length_o    (dct_length),
    .f_max_o         (f_max),
    .level_k_o       (level_k),
    .level_two_ctx_o (level_two_ctx)
  );

  famc_dct_row #(.LEVEL(LEVEL)) u_dct_row (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    .state_i        (state_q),
    .commit_i       (commit),
    .run_i          (run),
    .f_shift_i      (f_shift),
    .num_vertices_i (num_vertices),
    .num_clusters_i (num_clusters),
    .segment_start_i(segment_start && commit),
    .dct_length_i   (dct_length),
    .f_max_i        (f_max),
    .level_k_i      (level_k),
    .level_two_ctx_i(level_two_ctx),
    .level_sign_i   (bypass_bins_i != 2'd0),
    .value_i        (bin_value),
    .op_o           (row_op),
    .ctx_o          (row_ctx),
    .bin_i          (engine_bin),
    .state_valid_o  (row_state_valid),
    .state_o        (row_state),
    .emit_o         (row_emit),
    .token_o        (row_token),
    .fail_o         (row_fail),
    .fail_error_o   (row_fail_error),
    .start_o        (row_start),
    .start_elem_o   (row_start_elem)
  );

`ifndef SYNTHESIS
  // The parser never reads an input word and stalls in the same step.
  a_pop_commits: assert property (@(posedge clk_i) disable iff (!rst_ni) in_ready_o |-> commit)
    else $error("famc_parser: input read in a stalled step");
  // One end token per stream: after STREAM_END only the drain follows.
  a_end_once: assert property (@(posedge clk_i) disable iff (!rst_ni)
      (commit && state_q == famc_pkg::STREAM_END) |=> (state_q == famc_pkg::STREAM_DRAIN))
    else $error("famc_parser: a second end token");
`endif
endmodule

`default_nettype wire
