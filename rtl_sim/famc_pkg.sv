// famc_pkg: the limits, widths and word layouts of the famc RTL decoder.
//
// The hardware profile (docs/hls.md, "Hardware profile") is a level of spec/profile.def, whose numbers
// famc_profile.svh (generated) brings in: every memory and counter width follows from it. The normative numbers of
// the specification (status codes, error ids, context indices, binarization parameters, token kinds)
// are in famc_spec_pkg, generated from spec/*.def; this package does not use them (yosys 0.23 reads no
// package that refers to another), so the few widths here that must hold a value of those tables are
// checked against them in famc_dec_top.
`default_nettype none

package famc_pkg;

  // The package holds every limit and layout; each module uses a part of them.
  /* verilator lint_off UNUSEDPARAM */

  // The v1 profile (V1_*), the hardware levels (LEVEL<n>_*, level_*()) and the RTL's default level
  // (RTL_LEVEL) of spec/profile.def.
`include "famc_profile.svh"
  localparam int unsigned BITSTREAM_VERSION = 1;

  // ---- hardware profile: the limits of the decoder's level (famc_dec_top's LEVEL parameter) are
  // the level_*() functions of famc_profile.svh; the widths below follow from them. The other limits
  // are the v1 profile's, the same at every level. ----
  localparam int unsigned MAX_CLUSTERS = V1_MAX_CLUSTERS;        // K
  localparam int unsigned MAX_NEIGHBOURS = V1_MAX_CLUSTER_NEIGHBOURS;  // adjacent clusters per cluster
  localparam int unsigned MAX_LOG2_DCT = V1_MAX_LOG2_DCT_LENGTH;  // N = 2^log2N
  localparam int unsigned MAX_DCT = V1_MAX_DCT_LENGTH;
  localparam int unsigned MAX_DELTA_OFFSET = V1_MAX_DELTA_OFFSET;
  localparam int unsigned HISTORY_ROWS = MAX_DELTA_OFFSET + 1;  // delta prediction: p rows back + the current row
  localparam int unsigned AFFINE_PARAMS = V1_AFFINE_PARAMS;     // D (9) then b (3)

  // Widths at a level: a vertex index 0 .. V - 1, a vertex count 0 .. V, a triangle count 0 .. T,
  // a neighbour weight index 0 .. W - 1 and count 0 .. W.
  function automatic int unsigned vertex_w(input int unsigned level);
    vertex_w = $clog2(level_max_vertices(level));
  endfunction
  function automatic int unsigned vertex_count_w(input int unsigned level);
    vertex_count_w = $clog2(level_max_vertices(level) + 1);
  endfunction
  function automatic int unsigned triangle_count_w(input int unsigned level);
    triangle_count_w = $clog2(level_max_triangles(level) + 1);
  endfunction
  function automatic int unsigned weight_idx_w(input int unsigned level);
    weight_idx_w = $clog2(level_max_weights(level));
  endfunction
  function automatic int unsigned weight_count_w(input int unsigned level);
    weight_count_w = $clog2(level_max_weights(level) + 1);
  endfunction

  localparam int unsigned CLUSTER_W = $clog2(MAX_CLUSTERS);
  localparam int unsigned CLUSTER_COUNT_W = $clog2(MAX_CLUSTERS + 1);
  localparam int unsigned FRAME_W = $clog2(V1_MAX_FRAMES + 1);  // frame numbers 0 .. V1_MAX_FRAMES
  localparam int unsigned DCT_W = MAX_LOG2_DCT + 1;  // 0 .. MAX_DCT
  localparam int unsigned HIST_IDX_W = $clog2(HISTORY_ROWS);

  // Grid positions (G bits) and skinning weights (Qw + 1 bits).
  localparam int unsigned POS_W = V1_MAX_GRID_BITS;
  localparam int unsigned WEIGHT_W = V1_MAX_WEIGHT_BITS + 1;

  // ---- contexts: one memory for the sets of the current section (spec/contexts.def: a segment has
  // the largest, MotionCtx and ResidualCtx) ----
  // (yosys 0.23 does not let one package use another's parameters, so the widths below that the
  // specification's tables bound are checked against famc_spec_pkg in famc_dec_top.)
  localparam int unsigned CTX_IDX_W = 9;    // the context memory's address
  localparam int unsigned CTX_STATE_W = 7;  // {pStateIdx, valMPS}

  // ---- architecture knobs: the standard configuration and each knob's range (spec/knobs.def):
  // bypass bins per cycle, IDCT lanes, FIFO depths (docs/hls.md, "FIFO depths"); famc_dec_top's
  // parameters default to these ----
`include "famc_knobs.svh"

  // ---- link words (spec/tokens.def) ----
  // Input word: a data byte, or the end-of-stream marker sent once after the last byte.
  localparam int unsigned IN_W = 9;  // {eos, data[7:0]}
  // Token: {kind[4:0], a[7:0], idx[20:0], v0, v1, v2, v3 (32-bit signed each)}.
  localparam int unsigned TK_A_W = 8;
  localparam int unsigned TK_IDX_W = 21;
  localparam int unsigned TK_V_W = 32;
  localparam int unsigned TK_KIND_W = 5;
  localparam int unsigned TOKEN_W = TK_KIND_W + TK_A_W + TK_IDX_W + 4 * TK_V_W;
  // Output word: {kind[2:0], frame, idx, v0, v1, v2 (21 bits each)}.
  localparam int unsigned OUT_F_W = 21;
  localparam int unsigned OUT_KIND_W = 3;
  localparam int unsigned OUT_W = OUT_KIND_W + 5 * OUT_F_W;

  // Token fields (bit positions in the TOKEN_W word).
  localparam int unsigned TK_V3_LSB = 0;
  localparam int unsigned TK_V2_LSB = TK_V3_LSB + TK_V_W;
  localparam int unsigned TK_V1_LSB = TK_V2_LSB + TK_V_W;
  localparam int unsigned TK_V0_LSB = TK_V1_LSB + TK_V_W;
  localparam int unsigned TK_IDX_LSB = TK_V0_LSB + TK_V_W;
  localparam int unsigned TK_A_LSB = TK_IDX_LSB + TK_IDX_W;
  localparam int unsigned TK_KIND_LSB = TK_A_LSB + TK_A_W;

  function automatic logic [TOKEN_W-1:0] token(input logic [TK_KIND_W-1:0] kind,
                                               input logic [TK_A_W-1:0] a, input logic [TK_IDX_W-1:0] idx,
                                               input logic [TK_V_W-1:0] v0, input logic [TK_V_W-1:0] v1,
                                               input logic [TK_V_W-1:0] v2, input logic [TK_V_W-1:0] v3);
    token = {kind, a, idx, v0, v1, v2, v3};
  endfunction

  // Output word fields.
  localparam int unsigned OUT_V2_LSB = 0;
  localparam int unsigned OUT_V1_LSB = OUT_V2_LSB + OUT_F_W;
  localparam int unsigned OUT_V0_LSB = OUT_V1_LSB + OUT_F_W;
  localparam int unsigned OUT_IDX_LSB = OUT_V0_LSB + OUT_F_W;
  localparam int unsigned OUT_FRAME_LSB = OUT_IDX_LSB + OUT_F_W;
  localparam int unsigned OUT_KIND_LSB = OUT_FRAME_LSB + OUT_F_W;

  function automatic logic [OUT_W-1:0] out_word(input logic [OUT_KIND_W-1:0] kind,
                                                input logic [OUT_F_W-1:0] frame, input logic [OUT_F_W-1:0] idx,
                                                input logic [OUT_F_W-1:0] v0, input logic [OUT_F_W-1:0] v1,
                                                input logic [OUT_F_W-1:0] v2);
    out_word = {kind, frame, idx, v0, v1, v2};
  endfunction

  // ---- a syntax element for famc_binarizer: {uegk, bits, bypass, ctx0, ctx1, k, ucoff, signed, level} ----
  localparam int unsigned ELEM_W = 1 + 5 + 1 + 2 * CTX_IDX_W + 4 + 5 + 1 + 1;

  // FL(bits), bypass or on one context.
  function automatic logic [ELEM_W-1:0] elem_fl(input logic [4:0] bits, input logic bypass,
                                                input logic [CTX_IDX_W-1:0] ctx);
    elem_fl = {1'b0, bits, bypass, ctx, ctx, 4'd0, 5'd0, 1'b0, 1'b0};
  endfunction

  // UEGk(k, ucoff) (sUEGk when is_signed), prefix on ctx0 (first bin) and ctx1 (the others).
  function automatic logic [ELEM_W-1:0] elem_uegk(input logic [3:0] k, input logic [4:0] ucoff,
                                                  input logic [CTX_IDX_W-1:0] ctx0,
                                                  input logic [CTX_IDX_W-1:0] ctx1, input logic is_signed);
    elem_uegk = {1'b1, 5'd0, 1'b0, ctx0, ctx1, k, ucoff, is_signed, 1'b0};
  endfunction

  // A level with its sign (the configurations that decode bypass bins after a regular one, so that
  // abs_level_minus1 and its coeff_sign_flag can share a cycle): abs_level_minus1 as UEGk(k, ucoff),
  // the profile check (>= MAX_ABS_LEVEL_MINUS1: level_residual) before the sign, then
  // coeff_sign_flag; the value is +-(abs_level_minus1 + 1).
  function automatic logic [ELEM_W-1:0] elem_level(input logic [3:0] k, input logic [4:0] ucoff,
                                                   input logic [CTX_IDX_W-1:0] ctx0,
                                                   input logic [CTX_IDX_W-1:0] ctx1);
    elem_level = {1'b1, 5'd0, 1'b0, ctx0, ctx1, k, ucoff, 1'b0, 1'b1};
  endfunction

  // abs_level_minus1 >= 2 V1_MAX_ABS_LEVEL is a profile violation (docs/bitstream.md, "Coefficients").
  localparam logic [31:0] MAX_ABS_LEVEL_MINUS1 = 32'd2 * V1_MAX_ABS_LEVEL;

  // The state of an element being decoded (famc_elem_step): {uegk, bypass, is_signed, level, ctx0,
  // ctx1, bits, bin_index, fl_value, phase, ucoff, prefix_ones, k, eg_k, suffix_left, eg_base, suffix,
  // magnitude}.
  localparam int unsigned ELEM_STATE_W = 4 + 2 * CTX_IDX_W + 5 + 5 + 24 + 2 + 5 + 5 + 4 + 6 + 6 + 32 + 31 + 31;

  function automatic logic [ELEM_STATE_W-1:0] elem_state_start(input logic [ELEM_W-1:0] spec);
    logic uegk, bypass, is_signed, level;
    logic [4:0] bits, ucoff;
    logic [CTX_IDX_W-1:0] ctx0, ctx1;
    logic [3:0] k;
    {uegk, bits, bypass, ctx0, ctx1, k, ucoff, is_signed, level} = spec;
    elem_state_start = {uegk, bypass, is_signed, level, ctx0, ctx1, bits, 5'd0, 24'd0, 2'd0, ucoff, 5'd0, k,
                        6'd0, 6'd0, 32'd0, 31'd0, 31'd0};
  endfunction

  // ceil(log2(x)) for 1 <= x <= 2^20 (V1_MAX_VERTICES): the FL length of an index below x.
  function automatic logic [4:0] index_bits(input logic [20:0] x);
    index_bits = 5'd0;
    for (int i = 0; i < 20; i++) begin
      if ((21'd1 << i) < x) index_bits = 5'(i + 1);
    end
  endfunction

  // ---- the parser's states, named after the syntax elements they decode ----
  typedef enum logic [5:0] {
    // stream header and section framing (famc_stream_header, famc_section_framer)
    HDR_BYTE,
    SEC_BYTE_COUNT,
    SEC_ENGINE_INIT,
    SEC_CTX_INIT,
    SEC_END_OF_SECTION,
    SEC_ALIGNMENT_ZERO_BITS,
    SEC_BYTE_COUNT_CHECK,
    STREAM_TRAILING_BYTES,
    STREAM_END,
    STREAM_DRAIN,
    // I mesh section (famc_imesh_section)
    IM_VERTEX_ORDER_PRESENT,
    IM_SEEN_CLEAR,
    IM_CODED_TO_ORIGINAL,
    IM_POSITION_DELTA,
    IM_CORNER_DELTA,
    // skinning section (famc_skinning_section)
    SK_NUM_CLUSTERS_MINUS1,
    SK_PARTITION_SYMBOL,
    SK_PARTITION_RUN_MINUS1,
    SK_PARTITION_FILL,
    SK_CLUSTER_CENTRE,
    SK_NUM_NEIGHBOURS,
    SK_NEIGHBOUR,
    SK_SINGLE_CLUSTER,
    SK_ETA,
    SK_NEIGHBOUR_WEIGHT,
    SK_WEIGHT_CHECK,
    // segment header (famc_segment_header)
    SEG_N_FRAMES_MINUS1,
    SEG_LOG2_DCT_LENGTH,
    SEG_STEP,
    SEG_LEVEL_K_MINUS1,
    SEG_LEVEL_TWO_PREFIX_CTX,
    SEG_HEADER_OUT,
    // DCT row (famc_dct_row)
    ROW_SKIP_FLAG,
    ROW_P,
    ROW_ABS_DIM_RES,
    ROW_DIM_RES_SIGN,
    ROW_CODED_BLOCK_FLAG,
    ROW_SIGNIFICANT_COEFF_FLAG,
    ROW_LAST_SIGNIFICANT_COEFF_FLAG,
    ROW_ABS_LEVEL_MINUS1,
    ROW_COEFF_SIGN_FLAG
  } parser_state_e;

  // Which section the framer is in (the section's contexts, its truncation message).
  typedef enum logic [1:0] {
    SECTION_IMESH,
    SECTION_SKINNING,
    SECTION_SEGMENT
  } section_e;

  // Operations of the arithmetic decoding engine (famc_cabac_engine).
  typedef enum logic [2:0] {
    ENGINE_IDLE,
    ENGINE_DECISION,   // DecodeDecision on a context
    ENGINE_BYPASS,     // DecodeBypass
    ENGINE_TERMINATE,  // DecodeTerminate
    ENGINE_START,      // codIRange = 510, codIOffset = the first 9 bits (fetching bytes as needed)
    ENGINE_ALIGN,      // the rest of the byte (must be zero)
    ENGINE_CLEAR       // empty bit cache at a section's start
  } engine_op_e;

  /* verilator lint_on UNUSEDPARAM */

endpackage

`default_nettype wire
