// famc_dec_fixed: famc_dec_top with its configuration inputs tied to its parameters and no
// configuration registers: the decoder of one configuration, what synthesis of that configuration
// keeps (scripts/synth). Ports as famc_dec_top's without cfg_*_i.
`default_nettype none

module famc_dec_fixed #(
  parameter int unsigned DEPTH_BYTES = famc_pkg::DEPTH_BYTES,
  parameter int unsigned DEPTH_PARSE = famc_pkg::DEPTH_PARSE,
  parameter int unsigned DEPTH_LEVELS = famc_pkg::DEPTH_LEVELS,
  parameter int unsigned DEPTH_SAMPLES = famc_pkg::DEPTH_SAMPLES,
  parameter int unsigned DEPTH_OUT = famc_pkg::DEPTH_OUT,
  parameter int unsigned IDCT_LANES = famc_pkg::IDCT_LANES,
  parameter int unsigned BYPASS_BINS = famc_pkg::BYPASS_BINS,
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL
) (
  input  wire logic                                  clk_i,
  input  wire logic                                  rst_ni,
  input  wire logic                                  in_valid_i,
  output logic                                       in_ready_o,
  input  wire logic [7:0]                            in_data_i,
  input  wire logic                                  in_eos_i,
  output logic                                       out_valid_o,
  input  wire logic                                  out_ready_i,
  output logic      [famc_pkg::OUT_KIND_W-1:0]       out_kind_o,
  output logic      [famc_pkg::OUT_F_W-1:0]          out_frame_o,
  output logic      [famc_pkg::OUT_F_W-1:0]          out_idx_o,
  output logic      [famc_pkg::OUT_F_W-1:0]          out_v0_o,
  output logic      [famc_pkg::OUT_F_W-1:0]          out_v1_o,
  output logic      [famc_pkg::OUT_F_W-1:0]          out_v2_o,
  output logic      [famc_spec_pkg::STATUS_W-1:0]    status_code_o,
  output logic      [famc_spec_pkg::ERROR_W-1:0]     status_error_o,
  output logic      [famc_spec_pkg::PROCESS_W-1:0]   status_process_o
);
  famc_dec_top #(
    .DEPTH_BYTES  (DEPTH_BYTES),
    .DEPTH_PARSE  (DEPTH_PARSE),
    .DEPTH_LEVELS (DEPTH_LEVELS),
    .DEPTH_SAMPLES(DEPTH_SAMPLES),
    .DEPTH_OUT    (DEPTH_OUT),
    .IDCT_LANES   (IDCT_LANES),
    .BYPASS_BINS  (BYPASS_BINS),
    .LEVEL        (LEVEL),
    .CFG_REGISTERED(1'b0)
  ) u_dec (
    .clk_i                (clk_i),
    .rst_ni               (rst_ni),
    .cfg_bypass_bins_i    (2'(BYPASS_BINS)),
    .cfg_idct_lanes_log2_i(3'($clog2(IDCT_LANES))),
    .cfg_depth_bytes_i    ($clog2(DEPTH_BYTES+1)'(DEPTH_BYTES)),
    .cfg_depth_parse_i    ($clog2(DEPTH_PARSE+1)'(DEPTH_PARSE)),
    .cfg_depth_levels_i   ($clog2(DEPTH_LEVELS+1)'(DEPTH_LEVELS)),
    .cfg_depth_samples_i  ($clog2(DEPTH_SAMPLES+1)'(DEPTH_SAMPLES)),
    .cfg_depth_out_i      ($clog2(DEPTH_OUT+1)'(DEPTH_OUT)),
    .in_valid_i           (in_valid_i),
    .in_ready_o           (in_ready_o),
    .in_data_i            (in_data_i),
    .in_eos_i             (in_eos_i),
    .out_valid_o          (out_valid_o),
    .out_ready_i          (out_ready_i),
    .out_kind_o           (out_kind_o),
    .out_frame_o          (out_frame_o),
    .out_idx_o            (out_idx_o),
    .out_v0_o             (out_v0_o),
    .out_v1_o             (out_v1_o),
    .out_v2_o             (out_v2_o),
    .status_code_o        (status_code_o),
    .status_error_o       (status_error_o),
    .status_process_o     (status_process_o)
  );
endmodule

`default_nettype wire
