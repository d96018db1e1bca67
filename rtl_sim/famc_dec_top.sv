// famc_dec_top: the famc RTL decoder (docs/rtl.md): four processes joined by FIFOs,
//
//   bytes -> [in] -> famc_parser -> [parse] -> famc_delta -> [levels] -> famc_dequant_idct
//         -> [samples] -> famc_recon -> [out] -> output words (+ status)
//
// every link valid/ready. The byte stream is a data byte per word, then one end-of-stream word; the
// output is the header echo, the vertex order, the triangles, frame 0 and every segment's positions
// vertex by vertex, and an end word with the status (spec/tokens.def, "FAMC_OUT"). After a stream's
// end every process is ready for the next one without a reset.
//
// The parameters are what the hardware has: its level of spec/profile.def (LEVEL: the most vertices,
// triangles and neighbour weights, which size every per-vertex memory and counter), the FIFOs' depths, the inverse DCT's multiply-accumulate
// lanes (a power of two) and the bypass bins the parser decodes per cycle. The cfg_*_i inputs choose
// what the decoder uses: any depth from 1 to the FIFO's, 2^n lanes up to IDCT_LANES, up to
// BYPASS_BINS bypass bins. With CFG_REGISTERED (the default) they are configuration registers, loaded
// at every clock edge while rst_ni is low and held from then on; without, they are used as they are
// (famc_dec_fixed ties them to its parameters, so that synthesis keeps only that configuration's
// logic). With the HLS model's values (famc_pkg's defaults: bypass bins 0, 8 lanes, depths 4 32 64 64
// 4) the decoder takes exactly the cycles of the HLS cycle model (famc_hls_run).
`default_nettype none

module famc_dec_top #(
  parameter int unsigned DEPTH_BYTES = famc_pkg::DEPTH_BYTES,
  parameter int unsigned DEPTH_PARSE = famc_pkg::DEPTH_PARSE,
  parameter int unsigned DEPTH_LEVELS = famc_pkg::DEPTH_LEVELS,
  parameter int unsigned DEPTH_SAMPLES = famc_pkg::DEPTH_SAMPLES,
  parameter int unsigned DEPTH_OUT = famc_pkg::DEPTH_OUT,
  parameter int unsigned IDCT_LANES = famc_pkg::IDCT_LANES,
  parameter int unsigned BYPASS_BINS = famc_pkg::BYPASS_BINS,
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL,
  // Where the per-vertex state lives (spec/profile.def's vertex_memory of the level): on chip, or in
  // the external memory behind the m_axi port (docs/memory.md), MEM_DATA_W (64 or 128) bits wide.
  parameter bit VERTICES_ON_CHIP = famc_pkg::level_vertices_on_chip(LEVEL),
  parameter int unsigned MEM_DATA_W = 64,
  parameter bit CFG_REGISTERED = 1'b1
) (
  input  wire logic                                  clk_i,
  // The reset is asynchronous for the decoder; the configuration registers and the assertions'
  // `disable iff` sample it at the clock.
  /* verilator lint_off SYNCASYNCNET */
  input  wire logic                                  rst_ni,
  /* verilator lint_on SYNCASYNCNET */
  // the configuration (CFG_REGISTERED: loaded while rst_ni is low)
  input  wire logic [1:0]                            cfg_bypass_bins_i,
  input  wire logic [2:0]                            cfg_idct_lanes_log2_i,
  input  wire logic [$clog2(DEPTH_BYTES+1)-1:0]      cfg_depth_bytes_i,
  input  wire logic [$clog2(DEPTH_PARSE+1)-1:0]      cfg_depth_parse_i,
  input  wire logic [$clog2(DEPTH_LEVELS+1)-1:0]     cfg_depth_levels_i,
  input  wire logic [$clog2(DEPTH_SAMPLES+1)-1:0]    cfg_depth_samples_i,
  input  wire logic [$clog2(DEPTH_OUT+1)-1:0]        cfg_depth_out_i,
  input  wire logic [31:0]                           cfg_mem_base_i,  // the memory window (4 KiB aligned)
  // byte stream in
  input  wire logic                                  in_valid_i,
  output logic                                       in_ready_o,
  input  wire logic [7:0]                            in_data_i,
  input  wire logic                                  in_eos_i,     // the end-of-stream word (data ignored)
  // output words
  output logic                                       out_valid_o,
  input  wire logic                                  out_ready_i,
  output logic      [famc_pkg::OUT_KIND_W-1:0]       out_kind_o,
  output logic      [famc_pkg::OUT_F_W-1:0]          out_frame_o,
  output logic      [famc_pkg::OUT_F_W-1:0]          out_idx_o,
  output logic      [famc_pkg::OUT_F_W-1:0]          out_v0_o,
  output logic      [famc_pkg::OUT_F_W-1:0]          out_v1_o,
  output logic      [famc_pkg::OUT_F_W-1:0]          out_v2_o,
  // the status of the last stream (its end word carries it too)
  output logic      [famc_spec_pkg::STATUS_W-1:0]    status_code_o,
  output logic      [famc_spec_pkg::ERROR_W-1:0]     status_error_o,
  output logic      [famc_spec_pkg::PROCESS_W-1:0]   status_process_o,
  // AXI4 master: the external memory (docs/memory.md); idle when VERTICES_ON_CHIP
  output logic      [31:0]                           m_axi_araddr_o,
  output logic      [7:0]                            m_axi_arlen_o,
  output logic      [2:0]                            m_axi_arsize_o,
  output logic      [1:0]                            m_axi_arburst_o,
  output logic                                       m_axi_arvalid_o,
  input  wire logic                                  m_axi_arready_i,
  input  wire logic [MEM_DATA_W-1:0]                 m_axi_rdata_i,
  input  wire logic [1:0]                            m_axi_rresp_i,
  input  wire logic                                  m_axi_rlast_i,
  input  wire logic                                  m_axi_rvalid_i,
  output logic                                       m_axi_rready_o,
  output logic      [31:0]                           m_axi_awaddr_o,
  output logic      [7:0]                            m_axi_awlen_o,
  output logic      [2:0]                            m_axi_awsize_o,
  output logic      [1:0]                            m_axi_awburst_o,
  output logic                                       m_axi_awvalid_o,
  input  wire logic                                  m_axi_awready_i,
  output logic      [MEM_DATA_W-1:0]                 m_axi_wdata_o,
  output logic      [MEM_DATA_W/8-1:0]               m_axi_wstrb_o,
  output logic                                       m_axi_wlast_o,
  output logic                                       m_axi_wvalid_o,
  input  wire logic                                  m_axi_wready_i,
  input  wire logic [1:0]                            m_axi_bresp_i,
  input  wire logic                                  m_axi_bvalid_i,
  output logic                                       m_axi_bready_o,
  // a memory response other than OKAY since the reset (the decoded data may be wrong; sticky)
  output logic                                       mem_error_o
);
  localparam int unsigned TW = famc_pkg::TOKEN_W;
  localparam int unsigned CFG_W = 2 + 3 + $clog2(DEPTH_BYTES+1) + $clog2(DEPTH_PARSE+1) + $clog2(DEPTH_LEVELS+1) +
                                  $clog2(DEPTH_SAMPLES+1) + $clog2(DEPTH_OUT+1) + 32;

  // the configuration in use
  logic [CFG_W-1:0] cfg_in, cfg;
  logic [1:0] bypass_bins;
  logic [2:0] idct_lanes_log2;
  logic [$clog2(DEPTH_BYTES+1)-1:0] depth_bytes;
  logic [$clog2(DEPTH_PARSE+1)-1:0] depth_parse;
  logic [$clog2(DEPTH_LEVELS+1)-1:0] depth_levels;
  logic [$clog2(DEPTH_SAMPLES+1)-1:0] depth_samples;
  logic [$clog2(DEPTH_OUT+1)-1:0] depth_out;
  logic [31:0] mem_base;
  assign cfg_in = {cfg_bypass_bins_i, cfg_idct_lanes_log2_i, cfg_depth_bytes_i, cfg_depth_parse_i, cfg_depth_levels_i,
                   cfg_depth_samples_i, cfg_depth_out_i, cfg_mem_base_i};
  if (CFG_REGISTERED) begin : g_cfg_registers
    logic [CFG_W-1:0] cfg_q;
    always_ff @(posedge clk_i) begin
      if (!rst_ni) cfg_q <= cfg_in;
    end
    assign cfg = cfg_q;
  end else begin : g_cfg_inputs
    assign cfg = cfg_in;
  end
  assign {bypass_bins, idct_lanes_log2, depth_bytes, depth_parse, depth_levels, depth_samples, depth_out, mem_base} = cfg;

  logic in_q_valid, in_q_ready;
  logic [famc_pkg::IN_W-1:0] in_q_data;
  logic parse_w_valid, parse_w_ready, parse_r_valid, parse_r_ready;
  logic [TW-1:0] parse_w_data, parse_r_data;
  logic levels_w_valid, levels_w_ready, levels_r_valid, levels_r_ready;
  logic [TW-1:0] levels_w_data, levels_r_data;
  logic samples_w_valid, samples_w_ready, samples_r_valid, samples_r_ready;
  logic [TW-1:0] samples_w_data, samples_r_data;
  logic out_w_valid, out_w_ready;
  logic [famc_pkg::OUT_W-1:0] out_w_data, out_data;

  // count_o, a FIFO's occupancy, is for its proofs (rtl_sim/formal) and the testbench's probe
  // (rtl_sim/probes/famc_fifo_probe.sv, bound into famc_fifo): nothing here reads it.
  famc_fifo #(.WIDTH(famc_pkg::IN_W), .DEPTH(DEPTH_BYTES)) u_fifo_in (
    .clk_i   (clk_i),
    .rst_ni  (rst_ni),
    .depth_i (depth_bytes),
    .wvalid_i(in_valid_i),
    .wready_o(in_ready_o),
    .wdata_i ({in_eos_i, in_data_i}),
    .rvalid_o(in_q_valid),
    .rready_i(in_q_ready),
    .rdata_o (in_q_data),
    /* verilator lint_off PINCONNECTEMPTY */ .count_o () /* verilator lint_on PINCONNECTEMPTY */
  );

  // the processes' external memory requests: read streams 0, 1 (parser), 2 (recon); write streams 0
  // (parser), 1 (recon)
  logic [2:0] mem_ar_valid, mem_ar_ready, mem_r_valid;
  logic [3*32-1:0] mem_ar_addr;
  logic [3*8-1:0] mem_ar_len;
  logic [MEM_DATA_W-1:0] mem_r_data;
  logic [1:0] mem_aw_valid, mem_aw_ready, mem_w_valid, mem_w_ready, mem_w_last, mem_b_valid;
  logic [2*32-1:0] mem_aw_addr;
  logic [2*8-1:0] mem_aw_len;
  logic [2*MEM_DATA_W-1:0] mem_w_data;
  logic [2*MEM_DATA_W/8-1:0] mem_w_strb;
  logic parser_write_idle, port_idle;

  famc_parser #(.BYPASS_BINS(BYPASS_BINS), .LEVEL(LEVEL), .VERTICES_ON_CHIP(VERTICES_ON_CHIP), .MEM_DATA_W(MEM_DATA_W)) u_parser (
    .clk_i        (clk_i),
    .rst_ni       (rst_ni),
    .bypass_bins_i(bypass_bins),
    .in_valid_i   (in_q_valid),
    .in_ready_o   (in_q_ready),
    .in_data_i    (in_q_data),
    .out_valid_o  (parse_w_valid),
    .out_ready_i  (parse_w_ready),
    .out_data_o   (parse_w_data),
    .mem_ar_valid_o(mem_ar_valid[1:0]),
    .mem_ar_ready_i(mem_ar_ready[1:0]),
    .mem_ar_addr_o (mem_ar_addr[63:0]),
    .mem_ar_len_o  (mem_ar_len[15:0]),
    .mem_r_valid_i (mem_r_valid[1:0]),
    .mem_r_data_i  (mem_r_data),
    .mem_aw_valid_o(mem_aw_valid[0]),
    .mem_aw_ready_i(mem_aw_ready[0]),
    .mem_aw_addr_o (mem_aw_addr[31:0]),
    .mem_aw_len_o  (mem_aw_len[7:0]),
    .mem_w_valid_o (mem_w_valid[0]),
    .mem_w_ready_i (mem_w_ready[0]),
    .mem_w_data_o  (mem_w_data[MEM_DATA_W-1:0]),
    .mem_w_strb_o  (mem_w_strb[MEM_DATA_W/8-1:0]),
    .mem_w_last_o  (mem_w_last[0]),
    .mem_b_valid_i (mem_b_valid[0]),
    .mem_write_idle_o(parser_write_idle)
  );

  famc_fifo #(.WIDTH(TW), .DEPTH(DEPTH_PARSE)) u_fifo_parse (
    .clk_i   (clk_i),
    .rst_ni  (rst_ni),
    .depth_i (depth_parse),
    .wvalid_i(parse_w_valid),
    .wready_o(parse_w_ready),
    .wdata_i (parse_w_data),
    .rvalid_o(parse_r_valid),
    .rready_i(parse_r_ready),
    .rdata_o (parse_r_data),
    /* verilator lint_off PINCONNECTEMPTY */ .count_o () /* verilator lint_on PINCONNECTEMPTY */
  );

  famc_delta #(.LEVEL(LEVEL)) u_delta (
    .clk_i      (clk_i),
    .rst_ni     (rst_ni),
    .in_valid_i (parse_r_valid),
    .in_ready_o (parse_r_ready),
    .in_data_i  (parse_r_data),
    .out_valid_o(levels_w_valid),
    .out_ready_i(levels_w_ready),
    .out_data_o (levels_w_data)
  );

  famc_fifo #(.WIDTH(TW), .DEPTH(DEPTH_LEVELS)) u_fifo_levels (
    .clk_i   (clk_i),
    .rst_ni  (rst_ni),
    .depth_i (depth_levels),
    .wvalid_i(levels_w_valid),
    .wready_o(levels_w_ready),
    .wdata_i (levels_w_data),
    .rvalid_o(levels_r_valid),
    .rready_i(levels_r_ready),
    .rdata_o (levels_r_data),
    /* verilator lint_off PINCONNECTEMPTY */ .count_o () /* verilator lint_on PINCONNECTEMPTY */
  );

  famc_dequant_idct #(.LANES(IDCT_LANES), .LEVEL(LEVEL)) u_dequant_idct (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .lanes_log2_i(idct_lanes_log2),
    .in_valid_i  (levels_r_valid),
    .in_ready_o  (levels_r_ready),
    .in_data_i   (levels_r_data),
    .out_valid_o (samples_w_valid),
    .out_ready_i (samples_w_ready),
    .out_data_o  (samples_w_data)
  );

  famc_fifo #(.WIDTH(TW), .DEPTH(DEPTH_SAMPLES)) u_fifo_samples (
    .clk_i   (clk_i),
    .rst_ni  (rst_ni),
    .depth_i (depth_samples),
    .wvalid_i(samples_w_valid),
    .wready_o(samples_w_ready),
    .wdata_i (samples_w_data),
    .rvalid_o(samples_r_valid),
    .rready_i(samples_r_ready),
    .rdata_o (samples_r_data),
    /* verilator lint_off PINCONNECTEMPTY */ .count_o () /* verilator lint_on PINCONNECTEMPTY */
  );

  famc_recon #(.LEVEL(LEVEL), .VERTICES_ON_CHIP(VERTICES_ON_CHIP), .MEM_DATA_W(MEM_DATA_W)) u_recon (
    .clk_i           (clk_i),
    .rst_ni          (rst_ni),
    .in_valid_i      (samples_r_valid),
    .in_ready_o      (samples_r_ready),
    .in_data_i       (samples_r_data),
    .out_valid_o     (out_w_valid),
    .out_ready_i     (out_w_ready),
    .out_data_o      (out_w_data),
    .status_code_o   (status_code_o),
    .status_error_o  (status_error_o),
    .status_process_o(status_process_o),
    .mem_ar_valid_o  (mem_ar_valid[2]),
    .mem_ar_ready_i  (mem_ar_ready[2]),
    .mem_ar_addr_o   (mem_ar_addr[95:64]),
    .mem_ar_len_o    (mem_ar_len[23:16]),
    .mem_r_valid_i   (mem_r_valid[2]),
    .mem_r_data_i    (mem_r_data),
    .mem_aw_valid_o  (mem_aw_valid[1]),
    .mem_aw_ready_i  (mem_aw_ready[1]),
    .mem_aw_addr_o   (mem_aw_addr[63:32]),
    .mem_aw_len_o    (mem_aw_len[15:8]),
    .mem_w_valid_o   (mem_w_valid[1]),
    .mem_w_ready_i   (mem_w_ready[1]),
    .mem_w_data_o    (mem_w_data[2*MEM_DATA_W-1:MEM_DATA_W]),
    .mem_w_strb_o    (mem_w_strb[2*MEM_DATA_W/8-1:MEM_DATA_W/8]),
    .mem_w_last_o    (mem_w_last[1]),
    .mem_b_valid_i   (mem_b_valid[1]),
    .mem_others_idle_i(port_idle && parser_write_idle)
  );

  if (VERTICES_ON_CHIP) begin : g_no_memory
    // The processes make no request; the port stays idle. Its inputs and the streams' request
    // fields are read by nothing at this level.
    /* verilator lint_off UNUSEDSIGNAL */
    logic unused_memory;
    assign unused_memory = ^{mem_ar_valid, mem_ar_addr, mem_ar_len, mem_aw_valid, mem_aw_addr, mem_aw_len, mem_w_valid,
                             mem_w_data, mem_w_strb, mem_w_last, mem_base, m_axi_arready_i, m_axi_rdata_i, m_axi_rresp_i,
                             m_axi_rlast_i, m_axi_rvalid_i, m_axi_awready_i, m_axi_wready_i, m_axi_bresp_i, m_axi_bvalid_i,
                             parser_write_idle, port_idle};
    /* verilator lint_on UNUSEDSIGNAL */
    assign mem_ar_ready = '0;
    assign mem_r_valid = '0;
    assign mem_r_data = '0;
    assign mem_aw_ready = '0;
    assign mem_w_ready = '0;
    assign mem_b_valid = '0;
    assign port_idle = 1'b1;
    assign m_axi_araddr_o = '0;
    assign m_axi_arlen_o = '0;
    assign m_axi_arsize_o = '0;
    assign m_axi_arburst_o = '0;
    assign m_axi_arvalid_o = 1'b0;
    assign m_axi_rready_o = 1'b1;
    assign m_axi_awaddr_o = '0;
    assign m_axi_awlen_o = '0;
    assign m_axi_awsize_o = '0;
    assign m_axi_awburst_o = '0;
    assign m_axi_awvalid_o = 1'b0;
    assign m_axi_wdata_o = '0;
    assign m_axi_wstrb_o = '0;
    assign m_axi_wlast_o = 1'b0;
    assign m_axi_wvalid_o = 1'b0;
    assign m_axi_bready_o = 1'b1;
    assign mem_error_o = 1'b0;
  end else begin : g_memory
    famc_axi_port #(.DATA_W(MEM_DATA_W), .NR(3), .NW(2), .OUTSTANDING(8)) u_axi_port (
      .clk_i          (clk_i),
      .rst_ni         (rst_ni),
      .base_i         (mem_base),
      .ar_valid_i     (mem_ar_valid),
      .ar_ready_o     (mem_ar_ready),
      .ar_addr_i      (mem_ar_addr),
      .ar_len_i       (mem_ar_len),
      .r_valid_o      (mem_r_valid),
      .r_data_o       (mem_r_data),
      .aw_valid_i     (mem_aw_valid),
      .aw_ready_o     (mem_aw_ready),
      .aw_addr_i      (mem_aw_addr),
      .aw_len_i       (mem_aw_len),
      .w_valid_i      (mem_w_valid),
      .w_ready_o      (mem_w_ready),
      .w_data_i       (mem_w_data),
      .w_strb_i       (mem_w_strb),
      .w_last_i       (mem_w_last),
      .b_valid_o      (mem_b_valid),
      .resp_error_o   (mem_error_o),
      .idle_o         (port_idle),
      .m_axi_araddr_o (m_axi_araddr_o),
      .m_axi_arlen_o  (m_axi_arlen_o),
      .m_axi_arsize_o (m_axi_arsize_o),
      .m_axi_arburst_o(m_axi_arburst_o),
      .m_axi_arvalid_o(m_axi_arvalid_o),
      .m_axi_arready_i(m_axi_arready_i),
      .m_axi_rdata_i  (m_axi_rdata_i),
      .m_axi_rresp_i  (m_axi_rresp_i),
      .m_axi_rlast_i  (m_axi_rlast_i),
      .m_axi_rvalid_i (m_axi_rvalid_i),
      .m_axi_rready_o (m_axi_rready_o),
      .m_axi_awaddr_o (m_axi_awaddr_o),
      .m_axi_awlen_o  (m_axi_awlen_o),
      .m_axi_awsize_o (m_axi_awsize_o),
      .m_axi_awburst_o(m_axi_awburst_o),
      .m_axi_awvalid_o(m_axi_awvalid_o),
      .m_axi_awready_i(m_axi_awready_i),
      .m_axi_wdata_o  (m_axi_wdata_o),
      .m_axi_wstrb_o  (m_axi_wstrb_o),
      .m_axi_wlast_o  (m_axi_wlast_o),
      .m_axi_wvalid_o (m_axi_wvalid_o),
      .m_axi_wready_i (m_axi_wready_i),
      .m_axi_bresp_i  (m_axi_bresp_i),
      .m_axi_bvalid_i (m_axi_bvalid_i),
      .m_axi_bready_o (m_axi_bready_o)
    );
  end

  famc_fifo #(.WIDTH(famc_pkg::OUT_W), .DEPTH(DEPTH_OUT)) u_fifo_out (
    .clk_i   (clk_i),
    .rst_ni  (rst_ni),
    .depth_i (depth_out),
    .wvalid_i(out_w_valid),
    .wready_o(out_w_ready),
    .wdata_i (out_w_data),
    .rvalid_o(out_valid_o),
    .rready_i(out_ready_i),
    .rdata_o (out_data),
    /* verilator lint_off PINCONNECTEMPTY */ .count_o () /* verilator lint_on PINCONNECTEMPTY */
  );

  assign out_kind_o = out_data[famc_pkg::OUT_KIND_LSB +: famc_pkg::OUT_KIND_W];
  assign out_frame_o = out_data[famc_pkg::OUT_FRAME_LSB +: famc_pkg::OUT_F_W];
  assign out_idx_o = out_data[famc_pkg::OUT_IDX_LSB +: famc_pkg::OUT_F_W];
  assign out_v0_o = out_data[famc_pkg::OUT_V0_LSB +: famc_pkg::OUT_F_W];
  assign out_v1_o = out_data[famc_pkg::OUT_V1_LSB +: famc_pkg::OUT_F_W];
  assign out_v2_o = out_data[famc_pkg::OUT_V2_LSB +: famc_pkg::OUT_F_W];

`ifndef SYNTHESIS
  // famc_pkg's layout widths hold the values of the specification's tables (yosys 0.23 reads no
  // package that uses another, so the two packages are checked against each other here).
  initial begin
    if (famc_pkg::TK_KIND_W != famc_spec_pkg::TOKEN_KIND_W || famc_pkg::OUT_KIND_W != famc_spec_pkg::OUT_KIND_W)
      $fatal(1, "famc_dec_top: famc_pkg's token kind widths differ from famc_spec_pkg");
    if ((1 << famc_pkg::CTX_IDX_W) < famc_spec_pkg::CTX_SET_MOTION_COUNT + famc_spec_pkg::CTX_SET_RESIDUAL_COUNT)
      $fatal(1, "famc_dec_top: famc_pkg::CTX_IDX_W cannot address a segment's contexts");
    if (BYPASS_BINS > famc_pkg::BYPASS_BINS_MAX || IDCT_LANES > famc_pkg::IDCT_LANES_MAX ||
        IDCT_LANES > famc_pkg::MAX_DCT || (IDCT_LANES & (IDCT_LANES - 1)) != 0)
      $fatal(1, "famc_dec_top: BYPASS_BINS above BYPASS_BINS_MAX, or IDCT_LANES not a power of two up to IDCT_LANES_MAX and MAX_DCT");
    if (LEVEL < 1 || LEVEL > famc_pkg::NUM_LEVELS)
      $fatal(1, "famc_dec_top: LEVEL is not a level of spec/profile.def");
  end
  // Without the registers the inputs must hold while the decoder runs (they are read at every step).
  if (!CFG_REGISTERED) begin : g_cfg_held
    a_cfg_stable: assert property (@(posedge clk_i) disable iff (!rst_ni) $stable(cfg_in))
      else $error("famc_dec_top: the configuration inputs changed while out of reset");
  end
`endif
endmodule

`default_nettype wire
