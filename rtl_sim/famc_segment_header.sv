// famc_segment_header: the header of a segment (docs/bitstream.md, "Segment"): n, log2 N (checked
// against the header's frame counts), the three dequantisation steps (none may be 0) and the four
// level codings (k, one or two prefix contexts). Then the segment's header goes down the chain and its
// rows begin (famc_dct_row).
`default_nettype none

module famc_segment_header (
  input  wire logic                                  clk_i,
  input  wire logic                                  rst_ni,
  input  wire famc_pkg::parser_state_e               state_i,
  input  wire logic                                  commit_i,
  input  wire logic                                  run_i,
  // the stream and where it is
  input  wire logic [famc_pkg::F_SHIFT_W-1:0]        f_shift_i,       // b
  input  wire logic [famc_pkg::SEGMENT_FRAMES_W-1:0] segment_frames_i,  // S
  input  wire logic [famc_pkg::FRAME_W-1:0]          num_p_frames_i,    // F
  input  wire logic [famc_pkg::FRAMES_DONE_W-1:0]   frames_done_i,
  // the element decoded in this step, and this state's own bin
  input  wire logic signed [31:0]                    value_i,
  output famc_pkg::engine_op_e                       op_o,
  input  wire logic                                  bin_i,
  // this step
  output logic                                       state_valid_o,
  output famc_pkg::parser_state_e                    state_o,
  output logic                                       emit_o,
  output logic      [famc_pkg::TOKEN_W-1:0]          token_o,
  output logic                                       fail_o,
  output logic      [famc_spec_pkg::ERROR_W-1:0]     fail_error_o,
  output logic                                       start_o,
  output logic      [famc_pkg::ELEM_W-1:0]           start_elem_o,
  output logic                                       segment_start_o,  // the rows begin
  // the segment's parameters, for its rows
  output logic      [famc_pkg::DCT_W-1:0]            dct_length_o,     // N
  output logic      [famc_pkg::DCT_W-1:0]            f_max_o,          // 1 + (((N - 1) >> b) << b)
  output logic      [15:0]                           level_k_o,        // k of level coding i at [4i +: 4]
  output logic      [3:0]                            level_two_ctx_o   // two prefix contexts, per coding
);
  localparam int unsigned DW = famc_pkg::DCT_W;
  localparam int unsigned FW = famc_pkg::FRAMES_DONE_W;

  logic [DW-1:0] num_frames_q, num_frames_d;  // n
  logic [2:0] log2_length_q, log2_length_d;
  logic [DW-1:0] length_q, length_d, f_max_q, f_max_d;
  logic [1:0] step_index_q, step_index_d, coding_q, coding_d;
  logic [famc_pkg::STEP_W-1:0] step_d_q, step_d_d, step_b_q, step_b_d, step_residual_q, step_residual_d;
  logic [15:0] level_k_q, level_k_d;
  logic [3:0] two_ctx_q, two_ctx_d;
  logic [FW-1:0] frames_left, expected_frames;
  logic [31:0] value_u;

  assign value_u = value_i;
  assign frames_left = FW'(num_p_frames_i) - frames_done_i;
  // The state's own bin (a separate block: it must not depend on the bin it asks for).
  assign op_o = state_i == famc_pkg::SEG_LEVEL_TWO_PREFIX_CTX ? famc_pkg::ENGINE_BYPASS : famc_pkg::ENGINE_IDLE;
  assign expected_frames = frames_left < FW'(segment_frames_i) ? frames_left : FW'(segment_frames_i);

  always_comb begin
    num_frames_d = num_frames_q;
    log2_length_d = log2_length_q;
    length_d = length_q;
    f_max_d = f_max_q;
    step_index_d = step_index_q;
    coding_d = coding_q;
    step_d_d = step_d_q;
    step_b_d = step_b_q;
    step_residual_d = step_residual_q;
    level_k_d = level_k_q;
    two_ctx_d = two_ctx_q;
    state_valid_o = 1'b0;
    state_o = state_i;
    emit_o = 1'b0;
    token_o = '0;
    fail_o = 1'b0;
    fail_error_o = famc_spec_pkg::ERR_OK;
    start_o = 1'b0;
    start_elem_o = '0;
    segment_start_o = 1'b0;

    unique case (state_i)
      famc_pkg::SEG_N_FRAMES_MINUS1: if (run_i) begin
        num_frames_d = DW'(value_u) + 1'b1;
        start_o = 1'b1;
        start_elem_o = famc_pkg::elem_fl(5'(famc_spec_pkg::SYN_LOG2_DCT_LENGTH_BITS), 1'b1, '0);
        state_valid_o = 1'b1;
        state_o = famc_pkg::SEG_LOG2_DCT_LENGTH;
      end
      famc_pkg::SEG_LOG2_DCT_LENGTH: if (run_i) begin  // checked together with n
        log2_length_d = 3'(value_u);
        if (FW'(num_frames_q) != expected_frames || value_u > 32'(famc_pkg::MAX_LOG2_DCT) ||
            (32'd1 << value_u) < 32'(num_frames_q)) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_SEGMENT_FRAME_COUNT;
        end else begin
          length_d = DW'(1) << value_u;
          f_max_d = DW'(1) + (((length_d - DW'(1)) >> f_shift_i) << f_shift_i);
          step_index_d = '0;
          start_o = 1'b1;
          start_elem_o = famc_pkg::elem_fl(5'(famc_spec_pkg::SYN_STEP_D_BITS), 1'b1, '0);
          state_valid_o = 1'b1;
          state_o = famc_pkg::SEG_STEP;
        end
      end
      famc_pkg::SEG_STEP: if (run_i) begin  // step_d, step_b, step_residual
        unique case (step_index_q)
          2'd0: step_d_d = famc_pkg::STEP_W'(value_u);
          2'd1: step_b_d = famc_pkg::STEP_W'(value_u);
          default: step_residual_d = famc_pkg::STEP_W'(value_u);
        endcase
        if (value_u == 32'd0) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_STEP_ZERO;
        end else if (step_index_q == 2'd2) begin
          coding_d = '0;
          start_o = 1'b1;
          start_elem_o = famc_pkg::elem_fl(5'(famc_spec_pkg::SYN_LEVEL_K_MINUS1_BITS), 1'b1, '0);
          state_valid_o = 1'b1;
          state_o = famc_pkg::SEG_LEVEL_K_MINUS1;
        end else begin
          step_index_d = step_index_q + 2'd1;
          start_o = 1'b1;
          start_elem_o = famc_pkg::elem_fl(5'(famc_spec_pkg::SYN_STEP_D_BITS), 1'b1, '0);
        end
      end
      famc_pkg::SEG_LEVEL_K_MINUS1: if (run_i) begin
        for (int i = 0; i < 4; i++) begin
          if (2'(i) == coding_q) level_k_d[4 * i +: 4] = 4'(value_u) + 4'd1;
        end
        state_valid_o = 1'b1;
        state_o = famc_pkg::SEG_LEVEL_TWO_PREFIX_CTX;
      end
      famc_pkg::SEG_LEVEL_TWO_PREFIX_CTX: begin
        for (int i = 0; i < 4; i++) begin
          if (2'(i) == coding_q) two_ctx_d[i] = bin_i;
        end
        state_valid_o = 1'b1;
        if (coding_q == 2'd3) begin
          state_o = famc_pkg::SEG_HEADER_OUT;
        end else begin
          coding_d = coding_q + 2'd1;
          start_o = 1'b1;
          start_elem_o = famc_pkg::elem_fl(5'(famc_spec_pkg::SYN_LEVEL_K_MINUS1_BITS), 1'b1, '0);
          state_o = famc_pkg::SEG_LEVEL_K_MINUS1;
        end
      end
      famc_pkg::SEG_HEADER_OUT: begin
        emit_o = 1'b1;
        token_o = famc_pkg::token(famc_spec_pkg::TK_SEG_HDR, 8'(log2_length_q), famc_pkg::TK_IDX_W'(frames_done_i + 1'b1),
                                  32'(num_frames_q), 32'(step_d_q), 32'(step_b_q), 32'(step_residual_q));
        segment_start_o = 1'b1;
        state_valid_o = 1'b1;
        state_o = famc_pkg::ROW_SKIP_FLAG;
      end
      default: ;
    endcase
  end

  assign dct_length_o = length_q;
  assign f_max_o = f_max_q;
  assign level_k_o = level_k_q;
  assign level_two_ctx_o = two_ctx_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      num_frames_q <= '0;
      log2_length_q <= '0;
      length_q <= DW'(1);
      f_max_q <= DW'(1);
      step_index_q <= '0;
      coding_q <= '0;
      step_d_q <= '0;
      step_b_q <= '0;
      step_residual_q <= '0;
      level_k_q <= '0;
      two_ctx_q <= '0;
    end else if (commit_i) begin
      num_frames_q <= num_frames_d;
      log2_length_q <= log2_length_d;
      length_q <= length_d;
      f_max_q <= f_max_d;
      step_index_q <= step_index_d;
      coding_q <= coding_d;
      step_d_q <= step_d_d;
      step_b_q <= step_b_d;
      step_residual_q <= step_residual_d;
      level_k_q <= level_k_d;
      two_ctx_q <= two_ctx_d;
    end
  end
endmodule

`default_nettype wire
