// famc_dequant_idct_probe: the coefficients, the inverse DCT's outputs and its multiply-accumulates,
// for the testbench's dumps, counters and per-phase figures (bound into famc_dequant_idct; not part of
// the design).
`default_nettype none

module famc_dequant_idct_probe #(
  parameter int unsigned LANES = famc_pkg::IDCT_LANES
) (
  input wire logic                           clk_i,
  input wire logic                           rst_ni,
  input wire logic                           take_i,  // an input word is taken
  input wire logic [famc_pkg::TK_KIND_W-1:0] in_kind_i,
  input wire logic                           coeff_valid_i,  // X[coeff_index] of the row
  input wire logic [5:0]                     coeff_index_i,
  input wire logic [31:0]                    coeff_i,
  input wire logic                           sample_valid_i,  // y[t] of the row
  input wire logic [31:0]                    sample_i,
  input wire logic [famc_pkg::DCT_W-1:0]     num_frames_i,  // n: outputs of a row
  input wire logic                           idct_step_i,   // a step of the inverse DCT
  input wire logic [famc_pkg::DCT_W-1:0]     lanes_in_use_i,
  input wire logic [famc_pkg::DCT_W-1:0]     first_k_i,
  input wire logic [famc_pkg::DCT_W-1:0]     length_i,
  input wire logic [32*LANES-1:0]            lane_coeffs_i,
  input wire logic                           row_in_i,
  input wire logic                           commit_i,
  input wire logic                           out_written_i,
  input wire logic                           out_held_i
);
  logic coeff_valid /* verilator public_flat_rd */;
  logic [5:0] coeff_index /* verilator public_flat_rd */;
  logic [31:0] coeff /* verilator public_flat_rd */;
  logic sample_valid /* verilator public_flat_rd */;
  logic [31:0] sample /* verilator public_flat_rd */;
  logic [famc_pkg::DCT_W-1:0] num_frames /* verilator public_flat_rd */;
  logic [7:0] macs /* verilator public_flat_rd */;          // multiply-accumulates this cycle
  logic [7:0] macs_nonzero /* verilator public_flat_rd */;  // ... with a non-zero coefficient
  logic row_in /* verilator public_flat_rd */;
  logic token_out /* verilator public_flat_rd */;
  logic busy /* verilator public_flat_rd */;
  logic stall_out /* verilator public_flat_rd */;  // a held word waits for a slot (famc cycles' stall out)
  logic [15:0] phase /* verilator public_flat_rd */;
  assign coeff_valid = coeff_valid_i;
  assign coeff_index = coeff_index_i;
  assign coeff = coeff_i;
  assign sample_valid = sample_valid_i;
  assign sample = sample_i;
  assign num_frames = num_frames_i;
  always_comb begin
    macs = '0;
    macs_nonzero = '0;
    if (idct_step_i)
      for (int l = 0; l < LANES; l++)
        if (famc_pkg::DCT_W'(l) < lanes_in_use_i && first_k_i + famc_pkg::DCT_W'(l) < length_i) begin
          macs = macs + 8'd1;
          if (lane_coeffs_i[32 * l +: 32] != 32'd0) macs_nonzero = macs_nonzero + 8'd1;
        end
  end
  assign row_in = row_in_i;
  assign token_out = out_written_i;
  assign busy = out_held_i ? out_written_i : commit_i;
  assign stall_out = out_held_i && !out_written_i;
  famc_phase_probe u_phase (
    .clk_i  (clk_i),
    .rst_ni (rst_ni),
    .take_i (take_i),
    .kind_i (in_kind_i),
    .phase_o(phase)
  );
endmodule

bind famc_dequant_idct famc_dequant_idct_probe #(.LANES(LANES)) u_probe (
  .clk_i         (clk_i),
  .rst_ni        (rst_ni),
  .take_i        (in_valid_i && in_ready_o),
  .in_kind_i     (in_kind),
  .coeff_valid_i (commit && coeff_we),
  .coeff_index_i (in_a[5:0]),
  .coeff_i       (overflow_d ? 32'd0 : dequant_coeff),
  .sample_valid_i(commit && state_q == DQ_IDCT && word_valid),
  .sample_i      (sample),
  .num_frames_i  (num_frames_q),
  .idct_step_i   (commit && state_q == DQ_IDCT),
  .lanes_in_use_i(lanes_in_use),
  .first_k_i     (first_k),
  .length_i      (length_q),
  .lane_coeffs_i (lane_coeffs),
  .row_in_i      (commit && state_q != DQ_IDCT && state_q != DQ_DRAIN && in_kind == famc_spec_pkg::TK_LROW &&
                  !(state_q == DQ_LEVELS && in_kind == famc_spec_pkg::TK_LEVEL)),
  .commit_i      (commit),
  .out_written_i (out_written),
  .out_held_i    (out_held)
);

`default_nettype wire
