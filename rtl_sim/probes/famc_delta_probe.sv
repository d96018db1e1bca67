// famc_delta_probe: the inverse delta prediction's levels and counters, for the testbench's level
// dumps and per-phase figures (bound into famc_delta; not part of the design).
`default_nettype none

module famc_delta_probe #(
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL
) (
  input wire logic                                             clk_i,
  input wire logic                                             rst_ni,
  input wire logic                                             take_i,       // an input word is taken
  input wire logic [famc_pkg::TK_KIND_W-1:0]                   in_kind_i,
  input wire logic                                             level_step_i,   // a level is computed (it may overflow)
  input wire logic                                             level_valid_i,  // a level of the current row goes out
  input wire logic signed [famc_pkg::LEVEL_SUM_W-1:0]         level_i,
  input wire logic [1:0]                                       array_i,
  input wire logic [famc_pkg::vertex_count_w(LEVEL)-1:0]       row_i,
  input wire logic [5:0]                                       p_i,
  input wire logic [famc_pkg::DCT_W-1:0]                       f_i,
  input wire logic [famc_pkg::DCT_W-1:0]                       length_i,
  input wire logic                                             predicted_i,  // the level adds the reference row's
  input wire logic                                             row_out_i,
  input wire logic                                             commit_i,
  input wire logic                                             out_written_i,
  input wire logic                                             out_held_i
);
  logic level_step /* verilator public_flat_rd */;
  logic level_valid /* verilator public_flat_rd */;
  logic [31:0] level /* verilator public_flat_rd */;  // sign-extended: the testbench needs no width
  logic [1:0] array /* verilator public_flat_rd */;
  logic [famc_pkg::vertex_count_w(LEVEL)-1:0] row /* verilator public_flat_rd */;
  logic [5:0] p /* verilator public_flat_rd */;
  logic [famc_pkg::DCT_W-1:0] f /* verilator public_flat_rd */;
  logic [famc_pkg::DCT_W-1:0] length /* verilator public_flat_rd */;
  logic predicted /* verilator public_flat_rd */;
  logic row_out /* verilator public_flat_rd */;
  logic token_out /* verilator public_flat_rd */;
  logic busy /* verilator public_flat_rd */;
  logic stall_out /* verilator public_flat_rd */;  // a held word waits for a slot (famc cycles' stall out)
  logic [15:0] phase /* verilator public_flat_rd */;
  assign level_step = level_step_i;
  assign level_valid = level_valid_i;
  assign level = 32'(level_i);
  assign array = array_i;
  assign row = row_i;
  assign p = p_i;
  assign f = f_i;
  assign length = length_i;
  assign predicted = predicted_i;
  assign row_out = row_out_i;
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

bind famc_delta famc_delta_probe #(.LEVEL(LEVEL)) u_probe (
  .clk_i        (clk_i),
  .rst_ni       (rst_ni),
  .take_i       (in_valid_i && in_ready_o),
  .in_kind_i    (in_kind),
  .level_step_i (commit && state_q == DELTA_LEVELS),
  .level_valid_i(commit && state_q == DELTA_LEVELS && state_d != DELTA_DRAIN),
  .level_i      (level),
  .array_i      (array_q),
  .row_i        (rows),
  .p_i          (p_q),
  .f_i          (f_q),
  .length_i     (length_q),
  .predicted_i  (predicted),
  .row_out_i    (commit && state_q == DELTA_ROW_OUT),
  .commit_i     (commit),
  .out_written_i(out_written),
  .out_held_i   (out_held)
);

`default_nettype wire
