// famc_recon: process 4 of the famc decoder, the skinned prediction and the reconstruction
// (docs/bitstream.md, "Decoding process", step 3.3; docs/fixed_point.md, "Prediction",
// "Reconstruction") and the output words, with the cycle behaviour of the HLS model's Recon
// (hls/famc_hls_recon.h).
//
// It keeps on chip what the prediction needs (x0, cluster, eta and own weight per vertex, the
// neighbour weights, the centres and neighbour lists, the segment's motion D_k(t), b_k(t)). Once a
// vertex's three residual rows have arrived it computes, one (frame t, cluster pair j) per cycle,
//   acc += w_j q_j                                   (famc_skin_pred)
// and after the vertex's last pair of frame t
//   pred = (acc + 2^(Qw-1)) >> Qw,  pos = clip((pred + r(t) 2^16 + 2^23) >> 24, 0, 2^G - 1)
// and writes the position word. Frame 0, the vertex order and the triangles are written as they
// arrive; the end token becomes the end word and the status.
`default_nettype none

module famc_recon #(
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL,  // the hardware level (spec/profile.def): V and W
  // where the per-vertex state lives: on chip (famc_ram), or in the external memory's SLOT region
  // (docs/memory.md), read through famc_axi_rd_stream and written through famc_axi_wr_stream
  parameter bit VERTICES_ON_CHIP = famc_pkg::level_vertices_on_chip(LEVEL),
  parameter int unsigned MEM_DATA_W = 64
) (
  input  wire logic                              clk_i,
  input  wire logic                              rst_ni,
  input  wire logic                              in_valid_i,
  output logic                                   in_ready_o,
  input  wire logic [famc_pkg::TOKEN_W-1:0]      in_data_i,
  output logic                                   out_valid_o,
  input  wire logic                              out_ready_i,
  output logic      [famc_pkg::OUT_W-1:0]        out_data_o,
  // the status of the last stream (valid once its end word is out)
  output logic      [famc_spec_pkg::STATUS_W-1:0]  status_code_o,
  output logic      [famc_spec_pkg::ERROR_W-1:0]   status_error_o,
  output logic      [famc_spec_pkg::PROCESS_W-1:0] status_process_o,
  // the external memory (famc_axi_port; idle when VERTICES_ON_CHIP)
  output logic                                   mem_ar_valid_o,
  input  wire logic                              mem_ar_ready_i,
  output logic      [31:0]                       mem_ar_addr_o,
  output logic      [7:0]                        mem_ar_len_o,
  input  wire logic                              mem_r_valid_i,
  input  wire logic [MEM_DATA_W-1:0]             mem_r_data_i,
  output logic                                   mem_aw_valid_o,
  input  wire logic                              mem_aw_ready_i,
  output logic      [31:0]                       mem_aw_addr_o,
  output logic      [7:0]                        mem_aw_len_o,
  output logic                                   mem_w_valid_o,
  input  wire logic                              mem_w_ready_i,
  output logic      [MEM_DATA_W-1:0]             mem_w_data_o,
  output logic      [MEM_DATA_W/8-1:0]           mem_w_strb_o,
  output logic                                   mem_w_last_o,
  input  wire logic                              mem_b_valid_i,
  // the rest of the decoder's memory traffic is over (the port and the parser's writes)
  input  wire logic                              mem_others_idle_i
);
  localparam int unsigned VW = famc_pkg::vertex_w(LEVEL);
  localparam int unsigned KW = famc_pkg::CLUSTER_W;
  localparam int unsigned WIW = famc_pkg::weight_idx_w(LEVEL);
  localparam int unsigned WCW = famc_pkg::weight_count_w(LEVEL);
  localparam int unsigned DW = famc_pkg::DCT_W;
  localparam int unsigned MOTION_DEPTH = famc_pkg::MAX_DCT * famc_pkg::MAX_CLUSTERS;  // [t][k]
  localparam int unsigned MW = $clog2(MOTION_DEPTH);
  localparam int unsigned NW = $clog2(famc_pkg::MAX_CLUSTERS * famc_pkg::MAX_NEIGHBOURS);

  typedef enum logic {
    RECON_WAIT,  // a token: store it, or write its word
    RECON_PAIRS  // one (frame, cluster pair) of the current vertex per cycle
  } recon_state_e;

  recon_state_e state_q, state_d;
  logic [4:0] grid_bits_q, grid_bits_d;
  logic [3:0] weight_bits_q, weight_bits_d;
  logic [WCW-1:0] weight_count_q, weight_count_d;   // neighbour weights received
  logic [WCW-1:0] weight_offset_q, weight_offset_d; // the current vertex's first weight
  logic [famc_pkg::FRAME_W-1:0] first_frame_q, first_frame_d;
  logic [DW-1:0] num_frames_q, num_frames_d, frame_q, frame_d;  // n, t
  logic [3:0] pair_q, pair_d, num_pairs_q, num_pairs_d;          // j, 1 + neighbours
  logic [VW-1:0] vertex_q, vertex_d;
  logic signed [57:0] acc_q [3];
  logic signed [57:0] acc_d [3];
  logic [3:0] list_length_q [famc_pkg::MAX_CLUSTERS];            // neighbours of each cluster
  logic [famc_spec_pkg::STATUS_W-1:0] status_code_q, status_code_d;
  logic [famc_spec_pkg::ERROR_W-1:0] status_error_q, status_error_d;
  logic [famc_spec_pkg::PROCESS_W-1:0] status_process_q, status_process_d;
  // The link word carries the fields of every token kind; a process reads the bits its kinds use.
  /* verilator lint_off UNUSEDSIGNAL */
  logic [famc_pkg::TK_KIND_W-1:0] in_kind;
  logic [7:0] in_a;
  logic [famc_pkg::TK_IDX_W-1:0] in_idx;
  logic [31:0] in_v0, in_v1, in_v2, in_v3;
  /* verilator lint_on UNUSEDSIGNAL */
  logic word_valid, out_held, step, stall, commit;
  logic mem_stall;   // a token that waits for the external memory (never when VERTICES_ON_CHIP)
  logic last_row;    // a residual token with the last sample of the vertex's last row
  // out_written: the cycle the output word is written, read only by the bound probe (rtl_sim/probes/)
  /* verilator lint_off UNUSEDSIGNAL */
  logic out_written;
  /* verilator lint_on UNUSEDSIGNAL */
  logic [famc_pkg::OUT_W-1:0] word;
  // memory ports
  logic centre_we, neighbour_we, list_length_we;
  // the on-chip per-vertex memories' ports: read by nothing when the vertices are external
  /* verilator lint_off UNUSEDSIGNAL */
  logic x0_we, cluster_we, eta_we, own_weight_we, weights_we;
  logic [VW-1:0] vertex_raddr;
  logic [WIW-1:0] weights_raddr;
  /* verilator lint_on UNUSEDSIGNAL */
  logic [3:0] motion_we;                   // decoded below: D param or b param
  logic [47:0] x0_rdata, centre_rdata;
  logic [KW-1:0] cluster_rdata, neighbour_rdata, pair_cluster;
  logic eta_rdata;
  logic [12:0] own_weight_rdata, weights_rdata, pair_weight;
  logic [MW-1:0] motion_waddr, motion_raddr;
  logic [9*28-1:0] d_rdata;
  logic [3*32-1:0] b_rdata;
  logic [3*27-1:0] residual_rdata;
  logic [NW-1:0] neighbour_raddr;
  logic [3*58-1:0] wq;
  // the reconstruction of frame t
  logic signed [57:0] acc_sum [3];
  logic signed [45:0] prediction [3];
  logic signed [45:0] position_sum [3];
  logic signed [21:0] position_grid [3];
  logic [15:0] position [3];
  logic [15:0] grid_max;

  assign in_kind = in_data_i[famc_pkg::TK_KIND_LSB +: famc_pkg::TK_KIND_W];
  assign in_a = in_data_i[famc_pkg::TK_A_LSB +: famc_pkg::TK_A_W];
  assign in_idx = in_data_i[famc_pkg::TK_IDX_LSB +: famc_pkg::TK_IDX_W];
  assign in_v0 = in_data_i[famc_pkg::TK_V0_LSB +: famc_pkg::TK_V_W];
  assign in_v1 = in_data_i[famc_pkg::TK_V1_LSB +: famc_pkg::TK_V_W];
  assign in_v2 = in_data_i[famc_pkg::TK_V2_LSB +: famc_pkg::TK_V_W];
  assign in_v3 = in_data_i[famc_pkg::TK_V3_LSB +: famc_pkg::TK_V_W];

  // ---- memories ----
  // The vertex of a residual token (to count its pairs), then the vertex being reconstructed.
  assign vertex_raddr = state_q == RECON_WAIT ? in_idx[VW-1:0] : vertex_q;

  if (VERTICES_ON_CHIP) begin : g_on_chip
    famc_ram #(.WIDTH(48), .DEPTH(famc_pkg::level_max_vertices(LEVEL))) u_x0 (
      .clk_i(clk_i), .we_i(x0_we && commit), .waddr_i(in_idx[VW-1:0]),
      .wdata_i({in_v2[15:0], in_v1[15:0], in_v0[15:0]}), .raddr_i(vertex_q), .rdata_o(x0_rdata));
    famc_ram #(.WIDTH(KW), .DEPTH(famc_pkg::level_max_vertices(LEVEL))) u_cluster (
      .clk_i(clk_i), .we_i(cluster_we && commit), .waddr_i(in_idx[VW-1:0]), .wdata_i(in_a[KW-1:0]),
      .raddr_i(vertex_raddr), .rdata_o(cluster_rdata));
    famc_ram #(.WIDTH(1), .DEPTH(famc_pkg::level_max_vertices(LEVEL))) u_eta (
      .clk_i(clk_i), .we_i(eta_we && commit), .waddr_i(in_idx[VW-1:0]), .wdata_i(in_v0 != 32'd0),
      .raddr_i(vertex_raddr), .rdata_o(eta_rdata));
    famc_ram #(.WIDTH(13), .DEPTH(famc_pkg::level_max_vertices(LEVEL))) u_own_weight (
      .clk_i(clk_i), .we_i(own_weight_we && commit), .waddr_i(in_idx[VW-1:0]), .wdata_i(in_v1[12:0]),
      .raddr_i(vertex_q), .rdata_o(own_weight_rdata));
    famc_ram #(.WIDTH(13), .DEPTH(famc_pkg::level_max_weights(LEVEL))) u_weights (
      .clk_i(clk_i), .we_i(weights_we && commit), .waddr_i(weight_count_q[WIW-1:0]), .wdata_i(in_v0[12:0]),
      .raddr_i(weights_raddr), .rdata_o(weights_rdata));
    // the memory's inputs: read by nothing at this level
    /* verilator lint_off UNUSEDSIGNAL */
    logic unused_memory;
    assign unused_memory = ^{mem_ar_ready_i, mem_r_valid_i, mem_r_data_i, mem_aw_ready_i, mem_w_ready_i, mem_b_valid_i,
                             mem_others_idle_i};
    /* verilator lint_on UNUSEDSIGNAL */
    assign mem_stall = 1'b0;
    assign mem_ar_valid_o = 1'b0;
    assign mem_ar_addr_o = '0;
    assign mem_ar_len_o = '0;
    assign mem_aw_valid_o = 1'b0;
    assign mem_aw_addr_o = '0;
    assign mem_aw_len_o = '0;
    assign mem_w_valid_o = 1'b0;
    assign mem_w_data_o = '0;
    assign mem_w_strb_o = '0;
    assign mem_w_last_o = 1'b0;
  end else begin : g_external
    // The vertex's SLOT (docs/memory.md): x0 written at TK_X0, the skinning words at TK_VTX_SKIN
    // (its neighbour weights collected from the TK_WEIGHT tokens before it); every segment reads the
    // slots in vertex order, and a vertex's slot stays at the head of the read buffer until its last
    // frame is out.
    localparam int unsigned SLOT_BYTES = 32;
    logic [4 * 64 - 1:0] slot;
    logic [$clog2(64 + 1) - 1:0] slot_words;
    logic [12:0] vertex_weights_q [famc_pkg::MAX_NEIGHBOURS];
    logic [3:0] vertex_weight_count_q;
    logic [3 * 64 - 1:0] skin_words;
    logic push_valid, push_ready, write_idle, read_idle, read_start, read_abort, vertex_done;
    logic [1:0] push_words;
    logic [31:0] push_addr;
    logic [3 * 64 - 1:0] push_data;
    logic [famc_pkg::vertex_count_w(LEVEL)-1:0] num_vertices_q;

    assign x0_rdata = slot[47:0];
    assign cluster_rdata = slot[64 +: KW];
    assign eta_rdata = slot[72];
    assign own_weight_rdata = slot[80 +: 13];
    assign weights_rdata = slot[96 + 16 * (32'(pair_q) - 1) +: 13];
    always_comb begin
      skin_words = '0;
      skin_words[0 +: 8] = 8'(in_a[KW-1:0]);
      skin_words[8 +: 8] = {7'd0, in_v0 != 32'd0};
      skin_words[16 +: 16] = {3'd0, in_v1[12:0]};
      for (int i = 0; i < famc_pkg::MAX_NEIGHBOURS; i++)
        if (4'(i) < vertex_weight_count_q) skin_words[32 + 16 * i +: 16] = {3'd0, vertex_weights_q[i]};
    end
    always_comb begin
      push_valid = 1'b0;
      push_words = 2'd1;
      push_addr = 32'(in_idx[VW-1:0]) * SLOT_BYTES;
      push_data = skin_words;
      if (state_q == RECON_WAIT && in_valid_i && !out_held) begin
        if (in_kind == famc_spec_pkg::TK_X0) begin
          push_valid = 1'b1;
          push_data = {128'd0, 16'd0, in_v2[15:0], in_v1[15:0], in_v0[15:0]};
        end
        if (in_kind == famc_spec_pkg::TK_VTX_SKIN) begin
          push_valid = 1'b1;
          push_words = 2'd3;
          push_addr = push_addr + 32'd8;
        end
      end
    end
    // a token that needs the memory waits for it: a slot write for room, a segment for every write's
    // response, the vertex's last residual row for its slot
    always_comb begin
      mem_stall = 1'b0;
      if (state_q == RECON_WAIT && in_valid_i) begin
        unique case (in_kind)
          famc_spec_pkg::TK_X0, famc_spec_pkg::TK_VTX_SKIN: mem_stall = !push_ready;
          famc_spec_pkg::TK_SEG_HDR: mem_stall = !write_idle;
          // the end word once no access of the stream is left (its output is then the last word)
          famc_spec_pkg::TK_END: mem_stall = !(write_idle && read_idle && mem_others_idle_i);
          famc_spec_pkg::TK_RSAMPLE: mem_stall = last_row && 32'(slot_words) < 32'd4;
          default: ;
        endcase
      end
    end
    assign read_start = commit && state_q == RECON_WAIT && in_kind == famc_spec_pkg::TK_SEG_HDR;
    // a stream that ends inside a segment: its slot stream stops (a start of no words)
    assign read_abort = state_q == RECON_WAIT && in_valid_i && in_kind == famc_spec_pkg::TK_END;
    assign vertex_done = commit && state_q == RECON_PAIRS && pair_q + 4'd1 >= num_pairs_q && frame_q + 1'b1 == num_frames_q;

    famc_axi_rd_stream #(.DATA_W(MEM_DATA_W), .FIFO_WORDS(64), .PEEK(4), .COUNT_W(VW + 3)) u_slots_rd (
      .clk_i        (clk_i),
      .rst_ni       (rst_ni),
      .start_i      (read_start || read_abort),
      .start_addr_i (32'd0),
      .start_words_i(read_abort ? '0 : (VW + 3)'(num_vertices_q) * (VW + 3)'(4)),
      .avail_o      (slot_words),
      .peek_o       (slot),
      .pop_i        (vertex_done ? 3'd4 : 3'd0),
      .idle_o       (read_idle),
      .ar_valid_o   (mem_ar_valid_o),
      .ar_ready_i   (mem_ar_ready_i),
      .ar_addr_o    (mem_ar_addr_o),
      .ar_len_o     (mem_ar_len_o),
      .r_valid_i    (mem_r_valid_i),
      .r_data_i     (mem_r_data_i)
    );
    famc_axi_wr_stream #(.DATA_W(MEM_DATA_W), .PUSH(3)) u_slots_wr (
      .clk_i       (clk_i),
      .rst_ni      (rst_ni),
      .push_valid_i(push_valid && commit),
      .push_ready_o(push_ready),
      .push_addr_i (push_addr),
      .push_words_i(push_words),
      .push_data_i (push_data),
      .flush_i     (1'b1),  // every slot write is a burst of its own (docs/memory.md)
      .idle_o      (write_idle),
      .aw_valid_o  (mem_aw_valid_o),
      .aw_ready_i  (mem_aw_ready_i),
      .aw_addr_o   (mem_aw_addr_o),
      .aw_len_o    (mem_aw_len_o),
      .w_valid_o   (mem_w_valid_o),
      .w_ready_i   (mem_w_ready_i),
      .w_data_o    (mem_w_data_o),
      .w_strb_o    (mem_w_strb_o),
      .w_last_o    (mem_w_last_o),
      .b_valid_i   (mem_b_valid_i)
    );

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        num_vertices_q <= '0;
        vertex_weight_count_q <= '0;
      end else if (commit && state_q == RECON_WAIT) begin
        if (in_kind == famc_spec_pkg::TK_STREAM_HDR) num_vertices_q <= famc_pkg::vertex_count_w(LEVEL)'(in_idx);
        if (in_kind == famc_spec_pkg::TK_WEIGHT) vertex_weight_count_q <= vertex_weight_count_q + 4'd1;
        if (in_kind == famc_spec_pkg::TK_VTX_SKIN || in_kind == famc_spec_pkg::TK_SKIN_K) vertex_weight_count_q <= '0;
      end
    end
    always_ff @(posedge clk_i) begin
      if (commit && state_q == RECON_WAIT && in_kind == famc_spec_pkg::TK_WEIGHT)
        vertex_weights_q[vertex_weight_count_q[2:0]] <= in_v0[12:0];
    end
  end

  famc_ram #(.WIDTH(48), .DEPTH(famc_pkg::MAX_CLUSTERS)) u_centre (
    .clk_i(clk_i), .we_i(centre_we && commit), .waddr_i(in_idx[KW-1:0]),
    .wdata_i({in_v2[15:0], in_v1[15:0], in_v0[15:0]}), .raddr_i(pair_cluster), .rdata_o(centre_rdata));
  famc_ram #(.WIDTH(KW), .DEPTH(famc_pkg::MAX_CLUSTERS * famc_pkg::MAX_NEIGHBOURS)) u_neighbour (
    .clk_i(clk_i), .we_i(neighbour_we && commit), .waddr_i(NW'({in_idx[KW-1:0], in_a[2:0]})),
    .wdata_i(in_v0[KW-1:0]), .raddr_i(neighbour_raddr), .rdata_o(neighbour_rdata));

  // D_k(t) (9 params) and b_k(t) (3 params) of the segment, one memory per parameter, [t][k].
  assign motion_waddr = MW'({in_v0[5:0], in_idx[KW-1:0]});
  assign motion_raddr = MW'({frame_q[5:0], pair_cluster});
  for (genvar p = 0; p < 12; p++) begin : g_motion
    if (p < 9) begin : g_d
      famc_ram #(.WIDTH(28), .DEPTH(MOTION_DEPTH)) u_d (
        .clk_i(clk_i), .we_i(commit && motion_we == 4'(p)), .waddr_i(motion_waddr), .wdata_i(in_v1[27:0]),
        .raddr_i(motion_raddr), .rdata_o(d_rdata[28 * p +: 28]));
    end else begin : g_b
      famc_ram #(.WIDTH(32), .DEPTH(MOTION_DEPTH)) u_b (
        .clk_i(clk_i), .we_i(commit && motion_we == 4'(p)), .waddr_i(motion_waddr), .wdata_i(in_v1),
        .raddr_i(motion_raddr), .rdata_o(b_rdata[32 * (p - 9) +: 32]));
    end
  end
  // r_a(t) of the current vertex, one memory per axis.
  for (genvar a = 0; a < 3; a++) begin : g_residual
    famc_ram #(.WIDTH(27), .DEPTH(famc_pkg::MAX_DCT)) u_residual (
      .clk_i(clk_i), .we_i(commit && state_q == RECON_WAIT && in_kind == famc_spec_pkg::TK_RSAMPLE && in_a[1:0] == 2'(a)),
      .waddr_i(in_v0[5:0]), .wdata_i(in_v1[26:0]), .raddr_i(frame_q[5:0]), .rdata_o(residual_rdata[27 * a +: 27]));
  end

  assign last_row = in_kind == famc_spec_pkg::TK_RSAMPLE && in_a[1:0] == 2'd2 && 32'(in_v0) + 32'd1 == 32'(num_frames_q);

  // ---- the pair of this cycle: the own cluster first (own weight), then its neighbours ----
  always_comb begin
    neighbour_raddr = NW'({cluster_rdata, 3'(pair_q - 4'd1)});
    weights_raddr = WIW'(weight_offset_q + WCW'(pair_q) - 1'b1);
    if (pair_q == 4'd0) begin
      pair_cluster = cluster_rdata;
      pair_weight = own_weight_rdata;
    end else begin
      pair_cluster = neighbour_rdata;
      pair_weight = weights_rdata;
    end
  end

  famc_skin_pred u_skin_pred (
    .x0_i    (x0_rdata),
    .centre_i(centre_rdata),
    .d_i     (d_rdata),
    .b_i     (b_rdata),
    .weight_i(pair_weight),
    .wq_o    (wq)
  );

  // pred = (acc + 2^(Qw-1)) >> Qw; pos = clip((pred + r 2^16 + 2^23) >> 24, 0, 2^G - 1)
  always_comb begin
    grid_max = (16'd1 << grid_bits_q) - 16'd1;
    for (int a = 0; a < 3; a++) begin
      acc_sum[a] = acc_q[a] + (pair_weight != 13'd0 ? $signed(wq[58 * a +: 58]) : 58'sd0);
      prediction[a] = 46'((acc_sum[a] + (58'sd1 <<< (weight_bits_q - 4'd1))) >>> weight_bits_q);
      position_sum[a] = prediction[a] + 46'($signed({residual_rdata[27 * a +: 27], 16'd0})) + 46'sd8388608;
      position_grid[a] = 22'(position_sum[a] >>> 24);
      if (position_grid[a] < 0) position[a] = '0;
      else if (position_grid[a] > $signed({6'd0, grid_max})) position[a] = grid_max;
      else position[a] = position_grid[a][15:0];
    end
  end

  assign step = !out_held;
  assign stall = (state_q == RECON_WAIT && !in_valid_i) || mem_stall;
  assign commit = step && !stall;
  assign in_ready_o = commit && state_q == RECON_WAIT;

  always_comb begin
    state_d = state_q;
    grid_bits_d = grid_bits_q;
    weight_bits_d = weight_bits_q;
    weight_count_d = weight_count_q;
    weight_offset_d = weight_offset_q;
    first_frame_d = first_frame_q;
    num_frames_d = num_frames_q;
    frame_d = frame_q;
    pair_d = pair_q;
    num_pairs_d = num_pairs_q;
    vertex_d = vertex_q;
    for (int a = 0; a < 3; a++) acc_d[a] = acc_q[a];
    status_code_d = status_code_q;
    status_error_d = status_error_q;
    status_process_d = status_process_q;
    x0_we = 1'b0;
    cluster_we = 1'b0;
    eta_we = 1'b0;
    own_weight_we = 1'b0;
    weights_we = 1'b0;
    centre_we = 1'b0;
    neighbour_we = 1'b0;
    list_length_we = 1'b0;
    motion_we = 4'd15;
    word_valid = 1'b0;
    word = '0;

    if (state_q == RECON_WAIT) begin
      unique case (in_kind)
        famc_spec_pkg::TK_STREAM_HDR: begin
          grid_bits_d = in_a[4:0];
          weight_bits_d = in_v0[3:0];
          word_valid = 1'b1;
          word = famc_pkg::out_word(famc_spec_pkg::OUT_HDR, in_v2[20:0], in_idx, in_v3[20:0], 21'(in_a), '0);
        end
        famc_spec_pkg::TK_ORDER: begin
          word_valid = 1'b1;
          word = famc_pkg::out_word(famc_spec_pkg::OUT_ORDER, '0, '0, in_v0[20:0], '0, '0);
        end
        famc_spec_pkg::TK_PERM: begin
          word_valid = 1'b1;
          word = famc_pkg::out_word(famc_spec_pkg::OUT_PERM, '0, in_idx, in_v0[20:0], '0, '0);
        end
        famc_spec_pkg::TK_TRI: begin
          word_valid = 1'b1;
          word = famc_pkg::out_word(famc_spec_pkg::OUT_TRI, '0, in_idx, in_v0[20:0], in_v1[20:0], in_v2[20:0]);
        end
        famc_spec_pkg::TK_X0: begin  // frame 0
          x0_we = 1'b1;
          word_valid = 1'b1;
          word = famc_pkg::out_word(famc_spec_pkg::OUT_POS, '0, in_idx, in_v0[20:0], in_v1[20:0], in_v2[20:0]);
        end
        famc_spec_pkg::TK_SKIN_K: weight_count_d = '0;
        famc_spec_pkg::TK_CENTRE: centre_we = 1'b1;
        famc_spec_pkg::TK_NB_COUNT: list_length_we = 1'b1;
        famc_spec_pkg::TK_NB: neighbour_we = 1'b1;
        famc_spec_pkg::TK_WEIGHT: begin
          weights_we = 1'b1;
          weight_count_d = weight_count_q + 1'b1;
        end
        famc_spec_pkg::TK_VTX_SKIN: begin
          cluster_we = 1'b1;
          eta_we = 1'b1;
          own_weight_we = 1'b1;
        end
        famc_spec_pkg::TK_SEG_HDR: begin
          first_frame_d = in_idx;
          num_frames_d = in_v0[DW-1:0];
          weight_offset_d = '0;
        end
        famc_spec_pkg::TK_MSAMPLE: motion_we = in_a[3:0];
        famc_spec_pkg::TK_RSAMPLE: begin
          if (last_row) begin  // the vertex's rows are in
            vertex_d = in_idx[VW-1:0];
            frame_d = '0;
            pair_d = '0;
            num_pairs_d = 4'd1 + (eta_rdata ? list_length_q[cluster_rdata] : 4'd0);
            for (int a = 0; a < 3; a++) acc_d[a] = '0;
            state_d = RECON_PAIRS;
          end
        end
        famc_spec_pkg::TK_END: begin
          status_code_d = in_a[famc_spec_pkg::STATUS_W-1:0];
          status_error_d = in_v0[famc_spec_pkg::ERROR_W-1:0];
          status_process_d = in_v1[famc_spec_pkg::PROCESS_W-1:0];
          word_valid = 1'b1;
          word = famc_pkg::out_word(famc_spec_pkg::OUT_END, '0, '0, 21'(in_a), in_v0[20:0], in_v1[20:0]);
        end
        default: ;
      endcase
    end else begin  // one (frame, pair): accumulate; after the last pair, the positions of frame t
      if (pair_q + 4'd1 < num_pairs_q) begin
        for (int a = 0; a < 3; a++)
          if (pair_weight != 13'd0) acc_d[a] = acc_q[a] + $signed(wq[58 * a +: 58]);
        pair_d = pair_q + 4'd1;
      end else begin
        word_valid = 1'b1;
        word = famc_pkg::out_word(famc_spec_pkg::OUT_POS, first_frame_q + famc_pkg::FRAME_W'(frame_q), 21'(vertex_q),
                                  21'(position[0]), 21'(position[1]), 21'(position[2]));
        for (int a = 0; a < 3; a++) acc_d[a] = '0;
        pair_d = '0;
        frame_d = frame_q + 1'b1;
        if (frame_d == num_frames_q) begin
          weight_offset_d = weight_offset_q + WCW'(num_pairs_q) - 1'b1;
          state_d = RECON_WAIT;
        end
      end
    end
  end

  famc_out_reg #(.WIDTH(famc_pkg::OUT_W)) u_out_reg (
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

  always_ff @(posedge clk_i) begin
    if (list_length_we && commit) list_length_q[in_idx[KW-1:0]] <= in_v0[3:0];
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= RECON_WAIT;
      grid_bits_q <= '0;
      weight_bits_q <= 4'd1;
      weight_count_q <= '0;
      weight_offset_q <= '0;
      first_frame_q <= '0;
      num_frames_q <= '0;
      frame_q <= '0;
      pair_q <= '0;
      num_pairs_q <= '0;
      vertex_q <= '0;
      for (int a = 0; a < 3; a++) acc_q[a] <= '0;
      status_code_q <= famc_spec_pkg::STATUS_OK;
      status_error_q <= famc_spec_pkg::ERR_OK;
      status_process_q <= famc_spec_pkg::PROC_PARSER;
    end else if (commit) begin
      state_q <= state_d;
      grid_bits_q <= grid_bits_d;
      weight_bits_q <= weight_bits_d;
      weight_count_q <= weight_count_d;
      weight_offset_q <= weight_offset_d;
      first_frame_q <= first_frame_d;
      num_frames_q <= num_frames_d;
      frame_q <= frame_d;
      pair_q <= pair_d;
      num_pairs_q <= num_pairs_d;
      vertex_q <= vertex_d;
      for (int a = 0; a < 3; a++) acc_q[a] <= acc_d[a];
      status_code_q <= status_code_d;
      status_error_q <= status_error_d;
      status_process_q <= status_process_d;
    end
  end

  assign status_code_o = status_code_q;
  assign status_error_o = status_error_q;
  assign status_process_o = status_process_q;

endmodule

`default_nettype wire
