// famc_dequant_idct: process 3 of the famc decoder, the dequantisation and the integer inverse DCT
// (docs/fixed_point.md, "Dequantisation", "Inverse DCT"), with the cycle behaviour of the HLS model's
// DequantIdct (hls/famc_hls_dequant_idct.h).
//
// Per row (lrow + N level tokens from the delta prediction):
//   X[k] = level[k] * step   (step_d for motion params 0 .. 8, step_b for 9 .. 11, step_residual for residuals),
//   |X[k]| > 2^31 - 1 is a profile violation, checked for the whole row once it is received;
//   y[t] = clip((sum_k X[k] T(k, t) + 2^13) >> 14, +-L),  t < n,  L = 2^26 (D), 2^30 (b), 2^25 (residual),
// 2^lanes_log2_i multiply-accumulates per cycle (of the LANES the datapath has; held for a stream),
// so an output takes ceil(N / 2^lanes_log2_i) cycles. Motion rows go out
// as msample tokens (param, cluster, t), residual rows as rsample tokens (axis, vertex, t). Every
// other token goes on unchanged.
`default_nettype none

module famc_dequant_idct #(
  parameter int unsigned LANES = famc_pkg::IDCT_LANES,
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL  // the hardware level (spec/profile.def): V
) (
  input  wire logic                         clk_i,
  input  wire logic                         rst_ni,
  input  wire logic [2:0]                   lanes_log2_i,  // the lanes in use: 2^lanes_log2_i <= LANES
  input  wire logic                         in_valid_i,
  output logic                              in_ready_o,
  input  wire logic [famc_pkg::TOKEN_W-1:0] in_data_i,
  output logic                              out_valid_o,
  input  wire logic                         out_ready_i,
  output logic      [famc_pkg::TOKEN_W-1:0] out_data_o
);
  localparam int unsigned DW = famc_pkg::DCT_W;
  localparam int unsigned BW = famc_pkg::DCT_W;  // blocks of lanes done of an output: up to N

  typedef enum logic [1:0] {
    DQ_WAIT,    // an lrow token, or a token to pass on
    DQ_LEVELS,  // the row's N levels, dequantised as they arrive
    DQ_IDCT,    // 2^lanes_log2_i multiply-accumulates per cycle, an output every ceil(N / 2^lanes_log2_i)
    DQ_DRAIN    // after an own error: the input up to the upstream end token
  } dequant_idct_state_e;

  dequant_idct_state_e state_q, state_d;
  logic [famc_pkg::CLUSTER_COUNT_W-1:0] num_clusters_q, num_clusters_d;  // K
  logic [2:0] log2_length_q, log2_length_d;
  logic [DW-1:0] length_q, length_d, num_frames_q, num_frames_d, frame_q, frame_d;  // N, n, t
  logic [BW-1:0] block_q, block_d;                                     // blocks of lanes done of output t
  logic [DW-1:0] first_k, lanes_in_use;                                 // the block's first coefficient
  logic [famc_pkg::STEP_W-1:0] step_q [3];
  logic [famc_pkg::STEP_W-1:0] step_d [3];
  logic [famc_pkg::STEP_W-1:0] row_step_q, row_step_d;
  logic [31:0] limit_q, limit_d;
  logic [1:0] array_q, array_d;
  logic [3:0] param_q, param_d;
  logic [famc_pkg::CLUSTER_COUNT_W-1:0] cluster_q, cluster_d;
  logic [famc_pkg::vertex_w(LEVEL)-1:0] vertex_q, vertex_d;
  logic overflow_q, overflow_d;
  logic signed [51:0] acc_q, acc_d;
  logic signed [31:0] coeff_q [famc_pkg::MAX_DCT];                     // X of the row
  logic coeff_we;
  // The link word carries the fields of every token kind; a process reads the bits its kinds use.
  /* verilator lint_off UNUSEDSIGNAL */
  logic [famc_pkg::TK_KIND_W-1:0] in_kind;
  logic [7:0] in_a;
  logic [famc_pkg::TK_IDX_W-1:0] in_idx;
  logic [31:0] in_v0, in_v1, in_v2, in_v3;
  /* verilator lint_on UNUSEDSIGNAL */
  logic word_valid, out_held, step, stall, commit;
  // out_written: the cycle the output word is written, read only by the bound probe (rtl_sim/probes/)
  /* verilator lint_off UNUSEDSIGNAL */
  logic out_written;
  /* verilator lint_on UNUSEDSIGNAL */
  logic [famc_pkg::TOKEN_W-1:0] word;
  // datapath
  logic signed [31:0] dequant_coeff;
  logic dequant_overflow;
  logic [32*LANES-1:0] lane_coeffs;
  logic [16*LANES-1:0] lane_basis;
  logic signed [51:0] sum;
  logic signed [31:0] sample;
  logic [1:0] axis;  // of a residual row

  assign axis = array_q - 2'd1;

  assign in_kind = in_data_i[famc_pkg::TK_KIND_LSB +: famc_pkg::TK_KIND_W];
  assign in_a = in_data_i[famc_pkg::TK_A_LSB +: famc_pkg::TK_A_W];
  assign in_idx = in_data_i[famc_pkg::TK_IDX_LSB +: famc_pkg::TK_IDX_W];
  assign in_v0 = in_data_i[famc_pkg::TK_V0_LSB +: famc_pkg::TK_V_W];
  assign in_v1 = in_data_i[famc_pkg::TK_V1_LSB +: famc_pkg::TK_V_W];
  assign in_v2 = in_data_i[famc_pkg::TK_V2_LSB +: famc_pkg::TK_V_W];
  assign in_v3 = in_data_i[famc_pkg::TK_V3_LSB +: famc_pkg::TK_V_W];

  famc_dequant u_dequant (
    .level_i   (in_v0[famc_pkg::LEVEL_W-1:0]),
    .step_i    (row_step_q),
    .coeff_o   (dequant_coeff),
    .overflow_o(dequant_overflow)
  );

  // The basis T(k, t) of a length-N inverse DCT, Q14 (docs/fixed_point.md, "Inverse DCT"):
  //   T(0, t) = cos_rom[32]  (2^14 / sqrt 2),
  //   T(k, t) = +-cos_rom[...] of the angle a = ((2t + 1) k << (6 - log2 N)) mod 256 by quarter waves.
  function automatic logic signed [15:0] basis(input logic [2:0] log2_length, input logic [5:0] k, input logic [5:0] t);
    logic [13:0] product;
    logic [7:0] angle;
    logic [6:0] index;
    logic negative;
    product = (14'(t) * 14'd2 + 14'd1) * 14'(k);
    angle = 8'(product << (3'd6 - log2_length));
    index = 7'd32;
    negative = 1'b0;
    if (k != 6'd0) begin
      if (angle <= 8'd64) begin
        index = 7'(angle);
      end else if (angle <= 8'd128) begin
        index = 7'(8'd128 - angle);
        negative = 1'b1;
      end else if (angle <= 8'd192) begin
        index = 7'(angle - 8'd128);
        negative = 1'b1;
      end else begin
        index = 7'(9'd256 - 9'(angle));
      end
    end
    basis = negative ? -$signed({1'b0, famc_tables_pkg::cos_rom(index)}) : $signed({1'b0, famc_tables_pkg::cos_rom(index)});
  endfunction

  // The lanes of output t: coefficient block * 2^lanes_log2_i + l and its basis, one ROM lookup per
  // lane; lanes not in use, or beyond N, carry X = 0 (and are not evaluated by a simulator).
  assign first_k = DW'({1'b0, block_q} << lanes_log2_i);
  assign lanes_in_use = DW'(1) << lanes_log2_i;
  always_comb begin
    lane_coeffs = '0;
    lane_basis = '0;
    if (state_q == DQ_IDCT) begin
      for (int l = 0; l < LANES; l++) begin
        if (DW'(l) < lanes_in_use && first_k + DW'(l) < length_q) begin
          lane_coeffs[32 * l +: 32] = coeff_q[6'(first_k + DW'(l))];
          lane_basis[16 * l +: 16] = basis(log2_length_q, 6'(first_k + DW'(l)), frame_q[5:0]);
        end
      end
    end
  end

  famc_idct #(.LANES(LANES)) u_idct (
    .lanes_i (lanes_in_use),
    .coeffs_i(lane_coeffs),
    .basis_i (lane_basis),
    .acc_i   (acc_q),
    .limit_i (limit_q),
    .sum_o   (sum),
    .sample_o(sample)
  );

  assign step = !out_held;
  assign stall = state_q != DQ_IDCT && !in_valid_i;
  assign commit = step && !stall;
  assign in_ready_o = commit && state_q != DQ_IDCT;

  always_comb begin
    state_d = state_q;
    num_clusters_d = num_clusters_q;
    log2_length_d = log2_length_q;
    length_d = length_q;
    num_frames_d = num_frames_q;
    frame_d = frame_q;
    block_d = block_q;
    for (int i = 0; i < 3; i++) step_d[i] = step_q[i];
    row_step_d = row_step_q;
    limit_d = limit_q;
    array_d = array_q;
    param_d = param_q;
    cluster_d = cluster_q;
    vertex_d = vertex_q;
    overflow_d = overflow_q;
    acc_d = acc_q;
    coeff_we = 1'b0;
    word_valid = 1'b0;
    word = '0;

    unique case (state_q)
      DQ_WAIT, DQ_LEVELS, DQ_DRAIN: begin
        if (state_q == DQ_DRAIN) begin
          if (in_kind == famc_spec_pkg::TK_END) state_d = DQ_WAIT;
        end else if (in_kind == famc_spec_pkg::TK_END) begin
          word_valid = 1'b1;
          word = in_data_i;
          state_d = DQ_WAIT;
        end else if (state_q == DQ_LEVELS && in_kind == famc_spec_pkg::TK_LEVEL) begin
          overflow_d = overflow_q || dequant_overflow;
          coeff_we = 1'b1;
          if (32'(in_a) + 32'd1 == 32'(length_q)) begin  // the row is complete: check it, then transform
            if (overflow_d) begin
              word_valid = 1'b1;
              word = famc_pkg::token(famc_spec_pkg::TK_END, 8'(famc_spec_pkg::STATUS_PROFILE_VIOLATION), '0,
                                     32'(famc_spec_pkg::ERR_COEFFICIENT), 32'(famc_spec_pkg::PROC_DEQUANT_IDCT), '0, '0);
              state_d = DQ_DRAIN;
            end else begin
              frame_d = '0;
              block_d = '0;
              acc_d = '0;
              state_d = DQ_IDCT;
            end
          end
        end else if (in_kind == famc_spec_pkg::TK_LROW) begin
          array_d = in_a[1:0];
          if (in_a[1:0] == 2'd0) begin
            row_step_d = param_q < 4'd9 ? step_q[0] : step_q[1];
            limit_d = param_q < 4'd9 ? 32'd1 << 26 : 32'd1 << 30;
          end else begin
            row_step_d = step_q[2];
            limit_d = 32'd1 << 25;
            vertex_d = in_idx[famc_pkg::vertex_w(LEVEL)-1:0];
          end
          overflow_d = 1'b0;
          state_d = DQ_LEVELS;
        end else begin
          if (in_kind == famc_spec_pkg::TK_SKIN_K) num_clusters_d = in_v0[famc_pkg::CLUSTER_COUNT_W-1:0];
          if (in_kind == famc_spec_pkg::TK_SEG_HDR) begin
            log2_length_d = in_a[2:0];
            length_d = DW'(1) << in_a[2:0];
            num_frames_d = in_v0[DW-1:0];
            step_d[0] = in_v1[famc_pkg::STEP_W-1:0];
            step_d[1] = in_v2[famc_pkg::STEP_W-1:0];
            step_d[2] = in_v3[famc_pkg::STEP_W-1:0];
            param_d = '0;
            cluster_d = '0;
          end
          word_valid = 1'b1;
          word = in_data_i;
        end
      end
      DQ_IDCT: begin  // LANES multiply-accumulates per cycle
        acc_d = sum;
        block_d = block_q + 1'b1;
        if ((32'(block_d) << lanes_log2_i) >= 32'(length_q)) begin  // output t is complete
          word_valid = 1'b1;
          if (array_q == 2'd0)
            word = famc_pkg::token(famc_spec_pkg::TK_MSAMPLE, 8'(param_q), famc_pkg::TK_IDX_W'(cluster_q), 32'(frame_q), sample, '0, '0);
          else
            word = famc_pkg::token(famc_spec_pkg::TK_RSAMPLE, 8'(axis), famc_pkg::TK_IDX_W'(vertex_q), 32'(frame_q), sample, '0, '0);
          acc_d = '0;
          block_d = '0;
          frame_d = frame_q + 1'b1;
          if (frame_d == num_frames_q) begin
            if (array_q == 2'd0) begin
              cluster_d = cluster_q + 1'b1;
              if (cluster_d == num_clusters_q) begin
                cluster_d = '0;
                param_d = param_q + 4'd1;
              end
            end
            state_d = DQ_WAIT;
          end
        end
      end
      default: ;
    endcase
  end

  famc_out_reg #(.WIDTH(famc_pkg::TOKEN_W)) u_out_reg (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .word_valid_i(word_valid && commit),
    .word_i      (word),
    .valid_o     (out_valid_o),
    .ready_i     (out_ready_i),
    .data_o      (out_data_o),
    .held_o      (out_held),
    .written_o   (out_written)
  );

  // X[k]: 0 once a coefficient of the row overflowed (the row then ends the stream).
  always_ff @(posedge clk_i) begin
    if (coeff_we && commit) coeff_q[in_a[5:0]] <= overflow_d ? 32'sd0 : dequant_coeff;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= DQ_WAIT;
      num_clusters_q <= '0;
      log2_length_q <= '0;
      length_q <= DW'(1);
      num_frames_q <= '0;
      frame_q <= '0;
      block_q <= '0;
      for (int i = 0; i < 3; i++) step_q[i] <= '0;
      row_step_q <= '0;
      limit_q <= '0;
      array_q <= '0;
      param_q <= '0;
      cluster_q <= '0;
      vertex_q <= '0;
      overflow_q <= 1'b0;
      acc_q <= '0;
    end else if (commit) begin
      state_q <= state_d;
      num_clusters_q <= num_clusters_d;
      log2_length_q <= log2_length_d;
      length_q <= length_d;
      num_frames_q <= num_frames_d;
      frame_q <= frame_d;
      block_q <= block_d;
      for (int i = 0; i < 3; i++) step_q[i] <= step_d[i];
      row_step_q <= row_step_d;
      limit_q <= limit_d;
      array_q <= array_d;
      param_q <= param_d;
      cluster_q <= cluster_d;
      vertex_q <= vertex_d;
      overflow_q <= overflow_d;
      acc_q <= acc_d;
    end
  end

`ifndef SYNTHESIS
  // The lanes in use are a power of two the datapath has.
  a_lanes: assert property (@(posedge clk_i) disable iff (!rst_ni) (32'd1 << lanes_log2_i) <= LANES)
    else $error("famc_dequant_idct: 2^lanes_log2_i above LANES");
`endif
endmodule

`default_nettype wire
