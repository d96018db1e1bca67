// famc_dct_row: the DCT rows of a segment (docs/bitstream.md, "DCT row"): per row the predictor side
// information (skip_flag, p, abs_dim_res, dim_res_sign; paper Fig. 2), coded_block_flag, the
// significance map (significant_coeff_flag / last_significant_coeff_flag per frequency index) and the
// levels in reverse scan order (abs_level_minus1, coeff_sign_flag). Rows go in stream order: the
// 12 K motion rows (param, cluster), then x, y, z of every coded vertex. Each row goes down the chain
// as a row token (array, p, f, number of coefficients) and its non-zero residuals as coef tokens.
`default_nettype none

module famc_dct_row #(
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL  // the hardware level (spec/profile.def): V
) (
  input  wire logic                                  clk_i,
  input  wire logic                                  rst_ni,
  input  wire famc_pkg::parser_state_e               state_i,
  input  wire logic                                  commit_i,
  input  wire logic                                  run_i,
  // the stream and the segment
  input  wire logic [famc_pkg::F_SHIFT_W-1:0]        f_shift_i,          // b
  input  wire logic [famc_pkg::vertex_count_w(LEVEL)-1:0]   num_vertices_i,     // V
  input  wire logic [famc_pkg::CLUSTER_COUNT_W-1:0]  num_clusters_i,     // K
  input  wire logic                                  segment_start_i,
  input  wire logic [famc_pkg::DCT_W-1:0]            dct_length_i,       // N
  input  wire logic [famc_pkg::DCT_W-1:0]            f_max_i,
  input  wire logic [15:0]                           level_k_i,
  input  wire logic [3:0]                            level_two_ctx_i,
  // abs_level_minus1 and coeff_sign_flag as one element (famc_pkg::elem_level), held for a stream
  input  wire logic                                  level_sign_i,
  // the element decoded in this step, and this state's own bins
  input  wire logic signed [31:0]                    value_i,
  output famc_pkg::engine_op_e                       op_o,
  output logic      [famc_pkg::CTX_IDX_W-1:0]        ctx_o,
  input  wire logic                                  bin_i,
  // this step
  output logic                                       state_valid_o,
  output famc_pkg::parser_state_e                    state_o,
  output logic                                       emit_o,
  output logic      [famc_pkg::TOKEN_W-1:0]          token_o,
  output logic                                       fail_o,
  output logic      [famc_spec_pkg::ERROR_W-1:0]     fail_error_o,
  output logic                                       start_o,
  output logic      [famc_pkg::ELEM_W-1:0]           start_elem_o
);
  localparam int unsigned DW = famc_pkg::DCT_W;
  localparam int unsigned CW = famc_pkg::CTX_IDX_W;
  localparam int unsigned RW = famc_pkg::RESIDUAL_W;  // a coded level (a residual), signed
  localparam int unsigned MW = RW - 1;                // its magnitude
  // The segment's contexts: MotionCtx at 0, ResidualCtx after it (famc_ctx_ram).
  localparam logic [CW-1:0] RESIDUAL_CTX_BASE = CW'(famc_spec_pkg::CTX_SET_MOTION_COUNT);
  localparam logic [CW-1:0] CTX_SKIP_FLAG = CW'(famc_spec_pkg::CTX_DCT_SKIP_FLAG);
  localparam logic [CW-1:0] CTX_P_PREFIX = CW'(famc_spec_pkg::CTX_DCT_P_PREFIX);
  localparam logic [CW-1:0] CTX_DIMRES_PREFIX = CW'(famc_spec_pkg::CTX_DCT_DIMRES_PREFIX);
  localparam logic [CW-1:0] CTX_CODED_BLOCK_FLAG = CW'(famc_spec_pkg::CTX_DCT_CODED_BLOCK_FLAG);
  localparam logic [CW-1:0] CTX_SIGNIFICANT = CW'(famc_spec_pkg::CTX_DCT_SIGNIFICANT_COEFF_FLAG);
  localparam logic [CW-1:0] CTX_LAST = CW'(famc_spec_pkg::CTX_DCT_LAST_SIGNIFICANT_COEFF_FLAG);
  localparam logic [CW-1:0] CTX_LEVEL_PREFIX = CW'(famc_spec_pkg::CTX_DCT_ABS_LEVEL_PREFIX);

  logic [1:0] array_q, array_d;                               // 0 motion, 1 .. 3 residual x, y, z
  logic [CW-1:0] ctx_base_q, ctx_base_d;
  logic [3:0] param_q, param_d;                               // motion rows: parameter, cluster
  logic [famc_pkg::CLUSTER_COUNT_W-1:0] cluster_q, cluster_d;
  logic [famc_pkg::vertex_count_w(LEVEL)-1:0] vertex_q, vertex_d;   // residual rows: the coded vertex
  // the delta-prediction state of each array: p_prev, min(rows so far, 32), f_pred
  logic [5:0] p_prev_q [4];
  logic [5:0] p_prev_d [4];
  logic [5:0] rows_seen_q [4];
  logic [5:0] rows_seen_d [4];
  logic [DW-1:0] f_pred_q [4];
  logic [DW-1:0] f_pred_d [4];
  logic [5:0] p_q, p_d;
  logic [DW-1:0] f_q, f_d;
  logic [11:0] dim_delta_q, dim_delta_d;                      // abs_dim_res << b
  logic [DW-1:0] coeff_q, coeff_d;                            // k of the significance map
  logic [DW-1:0] num_sig_q, num_sig_d;
  logic [5:0] level_index_q, level_index_d;                   // j: levels in reverse scan order
  logic [MW-1:0] level_magnitude_q, level_magnitude_d;  // abs_level_minus1 + 1
  logic [5:0] sig_pos_q [famc_pkg::MAX_DCT];                  // the significant positions
  logic sig_pos_we;
  logic [5:0] sig_pos_waddr, sig_pos_wdata;
  // this row's array state
  logic [5:0] p_prev, rows_seen;
  logic [DW-1:0] f_pred;
  logic [3:0] level_k;
  logic level_two_ctx;
  logic dim_pos_ok, dim_neg_ok;
  logic [31:0] value_u;
  logic signed [RW-1:0] level;  // +-(abs_level_minus1 + 1), up to 2 MaxAbsLevel

  assign value_u = value_i;

  // The states' own bins (a separate block: they must not depend on the bin they ask for).
  always_comb begin
    op_o = famc_pkg::ENGINE_IDLE;
    ctx_o = '0;
    unique case (state_i)
      famc_pkg::ROW_SKIP_FLAG: begin
        op_o = famc_pkg::ENGINE_DECISION;
        ctx_o = ctx_base_q + CTX_SKIP_FLAG;
      end
      famc_pkg::ROW_CODED_BLOCK_FLAG: begin
        op_o = famc_pkg::ENGINE_DECISION;
        ctx_o = ctx_base_q + CTX_CODED_BLOCK_FLAG;
      end
      famc_pkg::ROW_SIGNIFICANT_COEFF_FLAG: begin
        op_o = famc_pkg::ENGINE_DECISION;
        ctx_o = ctx_base_q + CTX_SIGNIFICANT + CW'(coeff_q);
      end
      famc_pkg::ROW_LAST_SIGNIFICANT_COEFF_FLAG: begin
        op_o = famc_pkg::ENGINE_DECISION;
        ctx_o = ctx_base_q + CTX_LAST + CW'(coeff_q);
      end
      famc_pkg::ROW_DIM_RES_SIGN, famc_pkg::ROW_COEFF_SIGN_FLAG: op_o = famc_pkg::ENGINE_BYPASS;
      default: ;
    endcase
  end

  always_comb begin
    p_prev = '0;
    rows_seen = '0;
    f_pred = '0;
    level_k = '0;
    level_two_ctx = 1'b0;
    for (int i = 0; i < 4; i++) begin
      if (2'(i) == array_q) begin
        p_prev = p_prev_q[i];
        rows_seen = rows_seen_q[i];
        f_pred = f_pred_q[i];
        level_k = level_k_i[4 * i +: 4];
        level_two_ctx = level_two_ctx_i[i];
      end
    end
  end

  always_comb begin
    array_d = array_q;
    ctx_base_d = ctx_base_q;
    param_d = param_q;
    cluster_d = cluster_q;
    vertex_d = vertex_q;
    for (int i = 0; i < 4; i++) begin
      p_prev_d[i] = p_prev_q[i];
      rows_seen_d[i] = rows_seen_q[i];
      f_pred_d[i] = f_pred_q[i];
    end
    p_d = p_q;
    f_d = f_q;
    dim_delta_d = dim_delta_q;
    coeff_d = coeff_q;
    num_sig_d = num_sig_q;
    level_index_d = level_index_q;
    level_magnitude_d = level_magnitude_q;
    sig_pos_we = 1'b0;
    sig_pos_waddr = num_sig_q[5:0];
    sig_pos_wdata = '0;
    state_valid_o = 1'b0;
    state_o = state_i;
    emit_o = 1'b0;
    token_o = '0;
    fail_o = 1'b0;
    fail_error_o = famc_spec_pkg::ERR_OK;
    start_o = 1'b0;
    start_elem_o = '0;
    dim_pos_ok = 1'b0;
    dim_neg_ok = 1'b0;
    level = '0;

    unique case (state_i)
      famc_pkg::ROW_SKIP_FLAG: begin
        state_valid_o = 1'b1;
        if (bin_i) begin  // p = p_prev, f = f_pred
          p_d = p_prev;
          f_d = f_pred;
          state_o = famc_pkg::ROW_CODED_BLOCK_FLAG;
        end else begin
          start_o = 1'b1;
          start_elem_o = famc_pkg::elem_uegk(4'(famc_spec_pkg::SYN_P_K), 5'(famc_spec_pkg::SYN_P_UCOFF),
                                             ctx_base_q + CTX_P_PREFIX, ctx_base_q + CTX_P_PREFIX + 1'b1, 1'b0);
          state_o = famc_pkg::ROW_P;
        end
      end
      famc_pkg::ROW_P: if (run_i) begin
        if (value_u > 32'(rows_seen)) begin  // p <= min(r, 32)
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_DELTA_OFFSET;
        end else begin
          p_d = 6'(value_u);
          f_d = f_pred;
          state_valid_o = 1'b1;
          if (value_u == 32'd0) begin
            state_o = famc_pkg::ROW_CODED_BLOCK_FLAG;
          end else begin
            start_o = 1'b1;
            start_elem_o = famc_pkg::elem_uegk(4'(famc_spec_pkg::SYN_ABS_DIM_RES_K),
                                               5'(famc_spec_pkg::SYN_ABS_DIM_RES_UCOFF), ctx_base_q + CTX_DIMRES_PREFIX,
                                               ctx_base_q + CTX_DIMRES_PREFIX + 1'b1, 1'b0);
            state_o = famc_pkg::ROW_ABS_DIM_RES;
          end
        end
      end
      famc_pkg::ROW_ABS_DIM_RES: if (run_i) begin
        if (value_u > 32'(f_max_i)) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_DIMRES_RANGE;
        end else if (value_u == 32'd0) begin  // f = f_pred
          state_valid_o = 1'b1;
          state_o = famc_pkg::ROW_CODED_BLOCK_FLAG;
        end else begin
          dim_delta_d = 12'(value_u) << f_shift_i;
          dim_pos_ok = 12'(f_pred) + dim_delta_d <= 12'(f_max_i);  // Fig. 2: dimPos <= f_max
          dim_neg_ok = dim_delta_d < 12'(f_pred);                  // Fig. 2: dimNeg > 0
          if (dim_pos_ok && dim_neg_ok) begin
            state_valid_o = 1'b1;
            state_o = famc_pkg::ROW_DIM_RES_SIGN;
          end else if (dim_pos_ok || dim_neg_ok) begin
            f_d = dim_neg_ok ? f_pred - DW'(dim_delta_d) : f_pred + DW'(dim_delta_d);
            set_f_pred(f_d);
            state_valid_o = 1'b1;
            state_o = famc_pkg::ROW_CODED_BLOCK_FLAG;
          end else begin
            fail_o = 1'b1;
            fail_error_o = famc_spec_pkg::ERR_DIMRES_SIGN;
          end
        end
      end
      famc_pkg::ROW_DIM_RES_SIGN: begin  // 1 = negative
        f_d = bin_i ? f_pred - DW'(dim_delta_q) : f_pred + DW'(dim_delta_q);
        set_f_pred(f_d);
        state_valid_o = 1'b1;
        state_o = famc_pkg::ROW_CODED_BLOCK_FLAG;
      end
      famc_pkg::ROW_CODED_BLOCK_FLAG: begin
        num_sig_d = '0;
        if (!bin_i) begin  // every residual of the row is zero
          emit_o = 1'b1;
          token_o = famc_pkg::token(famc_spec_pkg::TK_ROW, 8'(array_q), '0, 32'(p_q), 32'(f_q), '0, '0);
          row_done();
        end else begin
          coeff_d = '0;
          if (dct_length_i == DW'(1)) begin  // an empty map: coefficient 0 is significant
            sig_pos_we = 1'b1;
            sig_pos_waddr = '0;
            sig_pos_wdata = '0;
            num_sig_d = DW'(1);
            begin_levels();
          end else begin
            state_valid_o = 1'b1;
            state_o = famc_pkg::ROW_SIGNIFICANT_COEFF_FLAG;
          end
        end
      end
      famc_pkg::ROW_SIGNIFICANT_COEFF_FLAG: begin
        if (bin_i) begin
          sig_pos_we = 1'b1;
          sig_pos_waddr = num_sig_q[5:0];
          sig_pos_wdata = coeff_q[5:0];
          num_sig_d = num_sig_q + 1'b1;
          state_valid_o = 1'b1;
          state_o = famc_pkg::ROW_LAST_SIGNIFICANT_COEFF_FLAG;
        end else begin
          sig_advance();
        end
      end
      famc_pkg::ROW_LAST_SIGNIFICANT_COEFF_FLAG: begin
        if (bin_i) begin_levels();
        else sig_advance();
      end
      famc_pkg::ROW_ABS_LEVEL_MINUS1: if (run_i) begin
        if (level_sign_i) begin  // the signed level, its bound checked before the sign (elem_level)
          emit_level(RW'(value_i));
        end else if (value_u >= famc_pkg::MAX_ABS_LEVEL_MINUS1) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_LEVEL_RESIDUAL;
        end else begin
          level_magnitude_d = MW'(value_u) + 1'b1;
          state_valid_o = 1'b1;
          state_o = famc_pkg::ROW_COEFF_SIGN_FLAG;
        end
      end
      famc_pkg::ROW_COEFF_SIGN_FLAG: begin  // 1 = negative
        emit_level(bin_i ? -$signed({1'b0, level_magnitude_q}) : $signed({1'b0, level_magnitude_q}));
      end
      default: ;
    endcase

    if (segment_start_i) begin  // every array's state from the start (docs/bitstream.md, "DCT row")
      for (int i = 0; i < 4; i++) begin
        p_prev_d[i] = '0;
        f_pred_d[i] = f_max_i;
        rows_seen_d[i] = '0;
      end
      array_d = '0;
      param_d = '0;
      cluster_d = '0;
      vertex_d = '0;
      ctx_base_d = '0;
    end
  end

  task automatic set_f_pred(input logic [DW-1:0] f);
    for (int i = 0; i < 4; i++) begin
      if (2'(i) == array_q) f_pred_d[i] = f;
    end
  endtask

  // The next level (the first: the highest significant frequency): UEGk with the array's coding.
  task automatic start_level();
    start_o = 1'b1;
    if (level_sign_i)
      start_elem_o = famc_pkg::elem_level(level_k, 5'(famc_spec_pkg::SYN_ABS_LEVEL_MINUS1_UCOFF),
                                          ctx_base_q + CTX_LEVEL_PREFIX,
                                          ctx_base_q + CTX_LEVEL_PREFIX + CW'(level_two_ctx));
    else
      start_elem_o = famc_pkg::elem_uegk(level_k, 5'(famc_spec_pkg::SYN_ABS_LEVEL_MINUS1_UCOFF),
                                         ctx_base_q + CTX_LEVEL_PREFIX,
                                         ctx_base_q + CTX_LEVEL_PREFIX + CW'(level_two_ctx), 1'b0);
    state_valid_o = 1'b1;
    state_o = famc_pkg::ROW_ABS_LEVEL_MINUS1;
  endtask

  // A level goes out as a coef token; then the next level, or the row is complete.
  task automatic emit_level(input logic signed [RW-1:0] value);
    level = value;
    emit_o = 1'b1;
    token_o = famc_pkg::token(famc_spec_pkg::TK_COEF, 8'(sig_pos_q[level_index_q]), '0, 32'(level), '0, '0, '0);
    if (level_index_q == '0) begin
      row_done();
    end else begin
      level_index_d = level_index_q - 6'd1;
      start_level();
    end
  endtask

  // The significance map is complete: the row's side information goes out, then its levels.
  task automatic begin_levels();
    emit_o = 1'b1;
    token_o = famc_pkg::token(famc_spec_pkg::TK_ROW, 8'(array_q), '0, 32'(p_q), 32'(f_q), 32'(num_sig_d), '0);
    level_index_d = 6'(num_sig_d - 1'b1);
    start_level();
  endtask

  // The next frequency index; at N - 1 without a last flag, that coefficient is significant.
  task automatic sig_advance();
    coeff_d = coeff_q + 1'b1;
    if (coeff_d + 1'b1 == dct_length_i) begin
      sig_pos_we = 1'b1;
      sig_pos_waddr = num_sig_d[5:0];
      sig_pos_wdata = 6'(dct_length_i - 1'b1);
      num_sig_d = num_sig_d + 1'b1;
      begin_levels();
    end else begin
      state_valid_o = 1'b1;
      state_o = famc_pkg::ROW_SIGNIFICANT_COEFF_FLAG;
    end
  endtask

  // The row's end: p_prev and the row count of its array, then the next row in stream order.
  task automatic row_done();
    for (int i = 0; i < 4; i++) begin
      if (2'(i) == array_q) begin
        p_prev_d[i] = p_q;
        if (rows_seen_q[i] < 6'(famc_pkg::MAX_DELTA_OFFSET)) rows_seen_d[i] = rows_seen_q[i] + 6'd1;
      end
    end
    state_valid_o = 1'b1;
    state_o = famc_pkg::ROW_SKIP_FLAG;
    if (array_q == 2'd0) begin
      cluster_d = cluster_q + 1'b1;
      if (cluster_d == num_clusters_i) begin
        cluster_d = '0;
        param_d = param_q + 4'd1;
        if (param_d == 4'(famc_pkg::AFFINE_PARAMS)) begin
          array_d = 2'd1;
          vertex_d = '0;
        end
      end
    end else if (array_q == 2'd3) begin
      array_d = 2'd1;
      vertex_d = vertex_q + 1'b1;
      if (vertex_d == num_vertices_i) state_o = famc_pkg::SEC_END_OF_SECTION;
    end else begin
      array_d = array_q + 2'd1;
    end
    ctx_base_d = array_d == 2'd0 ? '0 : RESIDUAL_CTX_BASE;
  endtask

  always_ff @(posedge clk_i) begin
    if (sig_pos_we && commit_i) sig_pos_q[sig_pos_waddr] <= sig_pos_wdata;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      array_q <= '0;
      ctx_base_q <= '0;
      param_q <= '0;
      cluster_q <= '0;
      vertex_q <= '0;
      for (int i = 0; i < 4; i++) begin
        p_prev_q[i] <= '0;
        rows_seen_q[i] <= '0;
        f_pred_q[i] <= '0;
      end
      p_q <= '0;
      f_q <= '0;
      dim_delta_q <= '0;
      coeff_q <= '0;
      num_sig_q <= '0;
      level_index_q <= '0;
      level_magnitude_q <= '0;
    end else if (commit_i) begin
      array_q <= array_d;
      ctx_base_q <= ctx_base_d;
      param_q <= param_d;
      cluster_q <= cluster_d;
      vertex_q <= vertex_d;
      for (int i = 0; i < 4; i++) begin
        p_prev_q[i] <= p_prev_d[i];
        rows_seen_q[i] <= rows_seen_d[i];
        f_pred_q[i] <= f_pred_d[i];
      end
      p_q <= p_d;
      f_q <= f_d;
      dim_delta_q <= dim_delta_d;
      coeff_q <= coeff_d;
      num_sig_q <= num_sig_d;
      level_index_q <= level_index_d;
      level_magnitude_q <= level_magnitude_d;
    end
  end
endmodule

`default_nettype wire
