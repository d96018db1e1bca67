// famc_delta: process 2 of the famc decoder, the inverse delta prediction (docs/bitstream.md, "Inverse
// delta prediction"; docs/fixed_point.md, "Delta prediction"), with the cycle behaviour of the HLS
// model's Delta (hls/famc_hls_delta.h).
//
// Per DCT row it collects the parser's row token (array, p, f, number of coefficients) and the sparse
// coef residuals, then produces the row's N quantised levels, one per cycle:
//   level[k] = residual[k] + ((p > 0 && k < f) ? level_{r-p}[k] : 0),  |level| <= MaxAbsLevel
// from a history of the last 33 rows of each of the four arrays (motion, x, y, z), and sends them as
// lrow + N level tokens. Every other token goes on unchanged. A level beyond MaxAbsLevel (spec/profile.def) is
// a profile violation: the process sends its own end token and discards its input up to the parser's.
`default_nettype none

module famc_delta #(
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL  // the hardware level (spec/profile.def): V
) (
  input  wire logic                         clk_i,
  input  wire logic                         rst_ni,
  input  wire logic                         in_valid_i,
  output logic                              in_ready_o,
  input  wire logic [famc_pkg::TOKEN_W-1:0] in_data_i,
  output logic                              out_valid_o,
  input  wire logic                         out_ready_i,
  output logic      [famc_pkg::TOKEN_W-1:0] out_data_o
);
  localparam int unsigned DW = famc_pkg::DCT_W;
  localparam int unsigned HW = famc_pkg::HIST_IDX_W;
  localparam int unsigned HIST_DEPTH = 4 * famc_pkg::HISTORY_ROWS * famc_pkg::MAX_DCT;
  localparam int unsigned HIST_ADDR_W = $clog2(HIST_DEPTH);
  localparam int unsigned LW = famc_pkg::LEVEL_W;      // a level in the history and out
  localparam int unsigned RW = famc_pkg::RESIDUAL_W;   // a residual
  localparam int unsigned SW = famc_pkg::LEVEL_SUM_W;  // their sum, before the check
  localparam logic signed [SW-1:0] MAX_ABS_LEVEL = SW'(famc_pkg::V1_MAX_ABS_LEVEL);

  typedef enum logic [2:0] {
    DELTA_WAIT,      // a row token, or a token to pass on
    DELTA_COEFFS,    // the row's coef tokens
    DELTA_ROW_OUT,   // the lrow token
    DELTA_LEVELS,    // one level per cycle
    DELTA_DRAIN      // after an own error: the input up to the parser's end token
  } delta_state_e;

  delta_state_e state_q, state_d;
  logic [DW-1:0] length_q, length_d;                 // N
  logic [1:0] array_q, array_d;
  logic [5:0] p_q, p_d;
  logic [DW-1:0] f_q, f_d, coeffs_left_q, coeffs_left_d, coeff_q, coeff_d;
  logic [63:0] mask_q, mask_d;                       // residuals received, by frequency index
  logic [HW-1:0] ref_row_q, ref_row_d;               // row r - p in the ring of 33
  logic [HW-1:0] write_row_q [4];                    // ring position of each array's next row
  logic [HW-1:0] write_row_d [4];
  logic [famc_pkg::vertex_count_w(LEVEL)-1:0] rows_q [4];   // rows of each array in this segment
  logic [famc_pkg::vertex_count_w(LEVEL)-1:0] rows_d [4];
  logic [HW-1:0] write_row;
  logic [famc_pkg::vertex_count_w(LEVEL)-1:0] rows;
  // The link word carries the fields of every token kind; a process reads the bits its kinds use.
  /* verilator lint_off UNUSEDSIGNAL */
  logic [famc_pkg::TK_KIND_W-1:0] in_kind;
  logic [7:0] in_a;
  logic [31:0] in_v0, in_v1, in_v2;
  /* verilator lint_on UNUSEDSIGNAL */
  logic word_valid, out_held, step, stall, commit;
  // out_written: the cycle the output word is written, read only by the bound probe (rtl_sim/probes/)
  /* verilator lint_off UNUSEDSIGNAL */
  logic out_written;
  /* verilator lint_on UNUSEDSIGNAL */
  logic [famc_pkg::TOKEN_W-1:0] word;
  // memories: the row's residuals, the history of levels
  logic residual_we, hist_we;
  logic [5:0] residual_waddr;
  logic [RW-1:0] residual_wdata, residual_rdata;
  logic [HIST_ADDR_W-1:0] hist_waddr, hist_raddr;
  logic [LW-1:0] hist_rdata;
  logic signed [RW-1:0] residual;
  logic signed [LW-1:0] ref_level;
  logic signed [SW-1:0] level;
  logic predicted;

  assign in_kind = in_data_i[famc_pkg::TK_KIND_LSB +: famc_pkg::TK_KIND_W];
  assign in_a = in_data_i[famc_pkg::TK_A_LSB +: famc_pkg::TK_A_W];
  assign in_v0 = in_data_i[famc_pkg::TK_V0_LSB +: famc_pkg::TK_V_W];
  assign in_v1 = in_data_i[famc_pkg::TK_V1_LSB +: famc_pkg::TK_V_W];
  assign in_v2 = in_data_i[famc_pkg::TK_V2_LSB +: famc_pkg::TK_V_W];

  famc_ram #(.WIDTH(RW), .DEPTH(famc_pkg::MAX_DCT)) u_residuals (
    .clk_i  (clk_i),
    .we_i   (residual_we && commit),
    .waddr_i(residual_waddr),
    .wdata_i(residual_wdata),
    .raddr_i(coeff_q[5:0]),
    .rdata_o(residual_rdata)
  );
  famc_ram #(.WIDTH(LW), .DEPTH(HIST_DEPTH)) u_history (
    .clk_i  (clk_i),
    .we_i   (hist_we && commit),
    .waddr_i(hist_waddr),
    .wdata_i(level[LW-1:0]),
    .raddr_i(hist_raddr),
    .rdata_o(hist_rdata)
  );

  // This row's array: its ring position and row count.
  always_comb begin
    write_row = '0;
    rows = '0;
    for (int i = 0; i < 4; i++) begin
      if (2'(i) == array_q) begin
        write_row = write_row_q[i];
        rows = rows_q[i];
      end
    end
  end

  // The level of coefficient k of the current row (widths of docs/fixed_point.md).
  always_comb begin
    hist_raddr = HIST_ADDR_W'((32'(array_q) * famc_pkg::HISTORY_ROWS + 32'(ref_row_q)) * famc_pkg::MAX_DCT +
                              32'(coeff_q));
    hist_waddr = HIST_ADDR_W'((32'(array_q) * famc_pkg::HISTORY_ROWS + 32'(write_row)) * famc_pkg::MAX_DCT +
                              32'(coeff_q));
    residual = mask_q[coeff_q[5:0]] ? $signed(residual_rdata) : '0;
    predicted = p_q != 6'd0 && coeff_q < f_q;
    ref_level = predicted ? $signed(hist_rdata) : '0;
    level = SW'(residual) + SW'(ref_level);
  end

  assign step = !out_held;
  assign stall = (state_q == DELTA_WAIT || state_q == DELTA_COEFFS || state_q == DELTA_DRAIN) && !in_valid_i;
  assign commit = step && !stall;
  assign in_ready_o = commit && (state_q == DELTA_WAIT || state_q == DELTA_COEFFS || state_q == DELTA_DRAIN);

  always_comb begin
    state_d = state_q;
    length_d = length_q;
    array_d = array_q;
    p_d = p_q;
    f_d = f_q;
    coeffs_left_d = coeffs_left_q;
    coeff_d = coeff_q;
    mask_d = mask_q;
    ref_row_d = ref_row_q;
    for (int i = 0; i < 4; i++) begin
      write_row_d[i] = write_row_q[i];
      rows_d[i] = rows_q[i];
    end
    word_valid = 1'b0;
    word = '0;
    residual_we = 1'b0;
    residual_waddr = in_a[5:0];
    residual_wdata = in_v0[RW-1:0];
    hist_we = 1'b0;

    unique case (state_q)
      DELTA_WAIT, DELTA_COEFFS, DELTA_DRAIN: begin
        if (state_q == DELTA_DRAIN) begin  // swallow everything up to the upstream end token
          if (in_kind == famc_spec_pkg::TK_END) state_d = DELTA_WAIT;
        end else if (in_kind == famc_spec_pkg::TK_END) begin  // the stream ends (possibly inside a row)
          word_valid = 1'b1;
          word = in_data_i;
          state_d = DELTA_WAIT;
        end else if (state_q == DELTA_COEFFS && in_kind == famc_spec_pkg::TK_COEF) begin
          residual_we = 1'b1;
          mask_d = mask_q | (64'd1 << in_a[5:0]);
          coeffs_left_d = coeffs_left_q - 1'b1;
          if (coeffs_left_d == '0) state_d = DELTA_ROW_OUT;
        end else if (in_kind == famc_spec_pkg::TK_ROW) begin
          array_d = in_a[1:0];
          p_d = in_v0[5:0];
          f_d = in_v1[DW-1:0];
          coeffs_left_d = in_v2[DW-1:0];
          mask_d = '0;
          state_d = in_v2[DW-1:0] == '0 ? DELTA_ROW_OUT : DELTA_COEFFS;
        end else begin
          if (in_kind == famc_spec_pkg::TK_SEG_HDR) begin
            length_d = DW'(1) << in_a[2:0];
            for (int i = 0; i < 4; i++) begin
              write_row_d[i] = '0;
              rows_d[i] = '0;
            end
          end
          word_valid = 1'b1;
          word = in_data_i;
        end
      end
      DELTA_ROW_OUT: begin
        word_valid = 1'b1;
        word = famc_pkg::token(famc_spec_pkg::TK_LROW, 8'(array_q), famc_pkg::TK_IDX_W'(rows), '0, '0, '0, '0);
        ref_row_d = write_row >= HW'(p_q) ? write_row - HW'(p_q) : write_row + HW'(famc_pkg::HISTORY_ROWS) - HW'(p_q);
        coeff_d = '0;
        state_d = DELTA_LEVELS;
      end
      DELTA_LEVELS: begin  // one level per cycle
        word_valid = 1'b1;
        if (level > MAX_ABS_LEVEL || level < -MAX_ABS_LEVEL) begin
          word = famc_pkg::token(famc_spec_pkg::TK_END, 8'(famc_spec_pkg::STATUS_PROFILE_VIOLATION), '0,
                                 32'(famc_spec_pkg::ERR_LEVEL_DELTA), 32'(famc_spec_pkg::PROC_DELTA), '0, '0);
          state_d = DELTA_DRAIN;
        end else begin
          hist_we = 1'b1;
          word = famc_pkg::token(famc_spec_pkg::TK_LEVEL, 8'(coeff_q), '0, 32'(level), '0, '0, '0);
          coeff_d = coeff_q + 1'b1;
          if (coeff_d == length_q) begin
            for (int i = 0; i < 4; i++) begin
              if (2'(i) == array_q) begin
                write_row_d[i] = write_row_q[i] == HW'(famc_pkg::HISTORY_ROWS - 1) ? '0 : write_row_q[i] + 1'b1;
                rows_d[i] = rows_q[i] + 1'b1;
              end
            end
            state_d = DELTA_WAIT;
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

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= DELTA_WAIT;
      length_q <= DW'(1);
      array_q <= '0;
      p_q <= '0;
      f_q <= '0;
      coeffs_left_q <= '0;
      coeff_q <= '0;
      mask_q <= '0;
      ref_row_q <= '0;
      for (int i = 0; i < 4; i++) begin
        write_row_q[i] <= '0;
        rows_q[i] <= '0;
      end
    end else if (commit) begin
      state_q <= state_d;
      length_q <= length_d;
      array_q <= array_d;
      p_q <= p_d;
      f_q <= f_d;
      coeffs_left_q <= coeffs_left_d;
      coeff_q <= coeff_d;
      mask_q <= mask_d;
      ref_row_q <= ref_row_d;
      for (int i = 0; i < 4; i++) begin
        write_row_q[i] <= write_row_d[i];
        rows_q[i] <= rows_d[i];
      end
    end
  end

`ifndef SYNTHESIS
  // docs/bitstream.md, "Inverse delta prediction": a level that goes out is within MaxAbsLevel.
  a_level_bound: assert property (@(posedge clk_i) disable iff (!rst_ni)
      (commit && state_q == DELTA_LEVELS && state_d != DELTA_DRAIN) |-> (level <= MAX_ABS_LEVEL && level >= -MAX_ABS_LEVEL))
    else $error("famc_delta: level beyond MaxAbsLevel sent");
  // p <= 32 rows back: the reference row is another row of the ring.
  a_ref_row: assert property (@(posedge clk_i) disable iff (!rst_ni)
      (state_q == DELTA_LEVELS && predicted) |-> ref_row_q != write_row)
    else $error("famc_delta: prediction from the row being written");
`endif
endmodule

`default_nettype wire
