// famc_recon_probe: the predictions and positions the reconstruction computes and its counters, for
// the testbench's dumps, counters and per-phase figures (bound into famc_recon; not part of the
// design). A phase ends at the last busy cycle of the reconstruction on it (famc cycles' end cycle).
`default_nettype none

module famc_recon_probe #(
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL
) (
  input wire logic                                    clk_i,
  input wire logic                                    rst_ni,
  input wire logic                                    take_i,  // an input word is taken
  input wire logic [famc_pkg::TK_KIND_W-1:0]          in_kind_i,
  input wire logic                                    vertex_valid_i,  // frame t of the vertex is reconstructed
  input wire logic signed [45:0]                      pred_x_i,
  input wire logic signed [45:0]                      pred_y_i,
  input wire logic signed [45:0]                      pred_z_i,
  input wire logic [famc_pkg::vertex_w(LEVEL)-1:0]    vertex_i,
  input wire logic [famc_pkg::FRAME_W-1:0]            frame_i,
  input wire logic [15:0]                             position_x_i,
  input wire logic [15:0]                             position_y_i,
  input wire logic [15:0]                             position_z_i,
  input wire logic                                    pair_macs_i,  // a pair with a non-zero weight: 12 MACs
  input wire logic                                    pair_step_i,
  input wire logic                                    commit_i,
  input wire logic                                    out_written_i,
  input wire logic                                    out_held_i
);
  logic vertex_valid /* verilator public_flat_rd */;
  logic [47:0] pred_x /* verilator public_flat_rd */;
  logic [47:0] pred_y /* verilator public_flat_rd */;
  logic [47:0] pred_z /* verilator public_flat_rd */;
  logic [famc_pkg::vertex_w(LEVEL)-1:0] vertex /* verilator public_flat_rd */;
  logic [famc_pkg::FRAME_W-1:0] frame /* verilator public_flat_rd */;
  logic [15:0] position_x /* verilator public_flat_rd */;
  logic [15:0] position_y /* verilator public_flat_rd */;
  logic [15:0] position_z /* verilator public_flat_rd */;
  logic pair_macs /* verilator public_flat_rd */;
  logic pair_step /* verilator public_flat_rd */;
  logic token_out /* verilator public_flat_rd */;
  logic busy /* verilator public_flat_rd */;
  logic stall_out /* verilator public_flat_rd */;  // a held word waits for a slot (famc cycles' stall out)
  logic [15:0] phase /* verilator public_flat_rd */;
  assign vertex_valid = vertex_valid_i;
  assign pred_x = 48'(pred_x_i);
  assign pred_y = 48'(pred_y_i);
  assign pred_z = 48'(pred_z_i);
  assign vertex = vertex_i;
  assign frame = frame_i;
  assign position_x = position_x_i;
  assign position_y = position_y_i;
  assign position_z = position_z_i;
  assign pair_macs = pair_macs_i;
  assign pair_step = pair_step_i;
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

bind famc_recon famc_recon_probe #(.LEVEL(LEVEL)) u_probe (
  .clk_i         (clk_i),
  .rst_ni        (rst_ni),
  .take_i        (in_valid_i && in_ready_o),
  .in_kind_i     (in_kind),
  .vertex_valid_i(commit && state_q == RECON_PAIRS && word_valid),
  .pred_x_i      (prediction[0]),
  .pred_y_i      (prediction[1]),
  .pred_z_i      (prediction[2]),
  .vertex_i      (vertex_q),
  .frame_i       (first_frame_q + famc_pkg::FRAME_W'(frame_q)),
  .position_x_i  (position[0]),
  .position_y_i  (position[1]),
  .position_z_i  (position[2]),
  .pair_macs_i   (commit && state_q == RECON_PAIRS && pair_weight != 13'd0),
  .pair_step_i   (commit && state_q == RECON_PAIRS),
  .commit_i      (commit),
  .out_written_i (out_written),
  .out_held_i    (out_held)
);

`default_nettype wire
