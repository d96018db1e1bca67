// famc_skinning_section: the syntax of the skinning section (docs/bitstream.md, "Skinning section"):
// K, the partition as (symbol, run) pairs expanded into the cluster of every vertex (one vertex per
// cycle), the cluster centres, the neighbour lists, eta per vertex, the neighbour weights as Qw + 1 bit
// planes, then per vertex its weights, the sum check and its own weight. The parser keeps the
// cluster, eta and weight list on chip for the bit planes and the check; everything the
// reconstruction needs goes down the chain as tokens.
`default_nettype none

module famc_skinning_section #(
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL,  // the hardware level (spec/profile.def): V and W
  // where the cluster, eta and weight list live: on chip (famc_ram), or in the external memory's
  // PCLUSTER and PWEIGHT regions (docs/memory.md)
  parameter bit VERTICES_ON_CHIP = famc_pkg::level_vertices_on_chip(LEVEL),
  parameter int unsigned MEM_DATA_W = 64
) (
  input  wire logic                                  clk_i,
  input  wire logic                                  rst_ni,
  input  wire famc_pkg::parser_state_e               state_i,
  input  wire logic                                  commit_i,
  input  wire logic                                  run_i,
  // from the stream header
  input  wire logic [4:0]                            grid_bits_i,
  input  wire logic [3:0]                            weight_bits_i,
  input  wire logic [famc_pkg::vertex_count_w(LEVEL)-1:0]   num_vertices_i,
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
  output logic      [famc_pkg::ELEM_W-1:0]           start_elem_o,
  // K, for the segments
  output logic      [famc_pkg::CLUSTER_COUNT_W-1:0]  num_clusters_o,
  // the external memory: this step waits for it (the parser makes no step), and the streams
  // (famc_axi_port: read stream 0 PCLUSTER, 1 PWEIGHT; idle when VERTICES_ON_CHIP)
  output logic                                       mem_stall_o,
  output logic                                       mem_write_idle_o,  // every write has its response
  output logic      [1:0]                            mem_ar_valid_o,
  input  wire logic [1:0]                            mem_ar_ready_i,
  output logic      [63:0]                           mem_ar_addr_o,
  output logic      [15:0]                           mem_ar_len_o,
  input  wire logic [1:0]                            mem_r_valid_i,
  input  wire logic [MEM_DATA_W-1:0]                 mem_r_data_i,
  output logic                                       mem_aw_valid_o,
  input  wire logic                                  mem_aw_ready_i,
  output logic      [31:0]                           mem_aw_addr_o,
  output logic      [7:0]                            mem_aw_len_o,
  output logic                                       mem_w_valid_o,
  input  wire logic                                  mem_w_ready_i,
  output logic      [MEM_DATA_W-1:0]                 mem_w_data_o,
  output logic      [MEM_DATA_W/8-1:0]               mem_w_strb_o,
  output logic                                       mem_w_last_o,
  input  wire logic                                  mem_b_valid_i
);
  localparam int unsigned VW = famc_pkg::vertex_w(LEVEL);
  localparam int unsigned VCW = famc_pkg::vertex_count_w(LEVEL);
  localparam int unsigned KW = famc_pkg::CLUSTER_W;
  localparam int unsigned KCW = famc_pkg::CLUSTER_COUNT_W;
  localparam int unsigned WIW = famc_pkg::weight_idx_w(LEVEL);
  localparam int unsigned WCW = famc_pkg::weight_count_w(LEVEL);
  localparam int unsigned CW = famc_pkg::CTX_IDX_W;
  localparam logic [CW-1:0] CTX_PARTITION_SYMBOL = CW'(famc_spec_pkg::CTX_SKINNING_PARTITION_SYMBOL);
  localparam logic [CW-1:0] CTX_PARTITION_RUN = CW'(famc_spec_pkg::CTX_SKINNING_PARTITION_RUN);
  localparam logic [CW-1:0] CTX_NEIGHBOUR_COUNT = CW'(famc_spec_pkg::CTX_SKINNING_NEIGHBOUR_COUNT);
  localparam logic [CW-1:0] CTX_NEIGHBOUR_INDEX = CW'(famc_spec_pkg::CTX_SKINNING_NEIGHBOUR_INDEX);
  localparam logic [CW-1:0] CTX_ETA = CW'(famc_spec_pkg::CTX_SKINNING_ETA);
  localparam logic [CW-1:0] CTX_WEIGHT = CW'(famc_spec_pkg::CTX_SKINNING_WEIGHT);

  logic [KCW-1:0] num_clusters_q, num_clusters_d;   // K
  logic [4:0] cluster_bits_q, cluster_bits_d;       // index_bits(K)
  logic [KW-1:0] symbol_q, symbol_d;                // partition_symbol of the current pair
  logic [VCW-1:0] vertex_q, vertex_d;               // v
  logic [VCW-1:0] run_left_q, run_left_d;           // vertices of the current run still to fill
  logic [KCW-1:0] cluster_q, cluster_d;             // k
  logic [1:0] axis_q, axis_d;
  logic [famc_pkg::POS_W-1:0] centre_x_q, centre_x_d, centre_y_q, centre_y_d;
  logic [3:0] list_count_q, list_count_d;           // num_neighbours[k]
  logic [3:0] list_index_q, list_index_d;           // i of neighbour[k][i], or of a vertex's weight
  logic signed [7:0] last_neighbour_q, last_neighbour_d;
  logic [WCW-1:0] num_weights_q, num_weights_d;     // W
  logic [WCW-1:0] weight_index_q, weight_index_d;
  logic [3:0] plane_q, plane_d;
  logic [15:0] weight_sum_q, weight_sum_d;          // sum of a vertex's neighbour weights (<= 8 x 8191)
  logic [3:0] list_length_q [famc_pkg::MAX_CLUSTERS];  // num_neighbours of every cluster
  logic list_length_we;
  logic [KW-1:0] list_length_waddr;
  logic [3:0] list_length_wdata;
  // memories: the cluster and eta of every vertex, the weight list
  logic cluster_we, eta_we, eta_wdata, eta_rdata, weights_we;
  logic [KW-1:0] cluster_rdata;
  logic [famc_pkg::WEIGHT_W-1:0] weights_wdata, weights_rdata;
  // the vertex's cluster and its neighbour count (K = 1: cluster 0, no neighbours)
  logic [KW-1:0] vertex_cluster;
  logic [3:0] vertex_list_length;
  logic vertex_eta;
  logic [15:0] total_weight;  // 2^Qw
  logic [15:0] own_weight;    // 2^Qw minus the neighbour weights
  logic [31:0] value_u;

  if (VERTICES_ON_CHIP) begin : g_on_chip
    famc_ram #(.WIDTH(KW), .DEPTH(famc_pkg::level_max_vertices(LEVEL))) u_cluster (
      .clk_i  (clk_i),
      .we_i   (cluster_we && commit_i),
      .waddr_i(vertex_q[VW-1:0]),
      .wdata_i(symbol_q),
      .raddr_i(vertex_q[VW-1:0]),
      .rdata_o(cluster_rdata)
    );
    famc_ram #(.WIDTH(1), .DEPTH(famc_pkg::level_max_vertices(LEVEL))) u_eta (
      .clk_i  (clk_i),
      .we_i   (eta_we && commit_i),
      .waddr_i(vertex_q[VW-1:0]),
      .wdata_i(eta_wdata),
      .raddr_i(vertex_q[VW-1:0]),
      .rdata_o(eta_rdata)
    );
    famc_ram #(.WIDTH(famc_pkg::WEIGHT_W), .DEPTH(famc_pkg::level_max_weights(LEVEL))) u_weights (
      .clk_i  (clk_i),
      .we_i   (weights_we && commit_i),
      .waddr_i(weight_index_q[WIW-1:0]),
      .wdata_i(weights_wdata),
      .raddr_i(weight_index_q[WIW-1:0]),
      .rdata_o(weights_rdata)
    );
    // the memory's inputs: read by nothing at this level
    /* verilator lint_off UNUSEDSIGNAL */
    logic unused_memory;
    assign unused_memory = ^{mem_ar_ready_i, mem_r_valid_i, mem_r_data_i, mem_aw_ready_i, mem_w_ready_i, mem_b_valid_i};
    /* verilator lint_on UNUSEDSIGNAL */
    assign mem_stall_o = 1'b0;
    assign mem_write_idle_o = 1'b1;
    assign mem_ar_valid_o = '0;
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
    // PCLUSTER: a byte per vertex (cluster, eta in bit 6), 8 per word; PWEIGHT: 16 bits per weight,
    // 4 per word. A pass writes a word once its last vertex or weight is done; a pass that reads
    // starts its read stream once every write before it has its response (docs/memory.md, "The
    // accesses"), and a step waits for the word it reads or for room to write one.
    localparam int unsigned PCLUSTER = famc_pkg::mem_pcluster_base(LEVEL);
    localparam int unsigned PWEIGHT = famc_pkg::mem_pweight_base(LEVEL);
    // the pass a read stream was started for
    localparam logic [1:0] READ_NONE = 2'd0;   // none since the section began
    localparam logic [1:0] READ_ETA = 2'd1;    // PCLUSTER for the eta flags
    localparam logic [1:0] READ_PLANE = 2'd2;  // PWEIGHT for plane read_plane_q
    localparam logic [1:0] READ_CHECK = 2'd3;  // PCLUSTER and PWEIGHT for the weight check
    logic [1:0] cluster_pass_q, cluster_pass_d, weight_pass_q, weight_pass_d, cluster_want, weight_want;
    logic [3:0] read_plane_q, read_plane_d;
    logic [63:0] word_q, word_d;                 // the word being written
    logic [63:0] cluster_word, weight_word;      // the read streams' next words
    logic [6:0] cluster_avail, weight_avail;
    logic cluster_start, weight_start, read_abort, cluster_pop, weight_pop;
    logic [23:0] cluster_words, weight_words;
    logic push_valid, push_ready, write_idle, writing, in_pass, pass_pending;
    logic [31:0] push_addr;
    logic [63:0] push_data;
    logic [2:0] vertex_lane;
    logic [1:0] weight_lane;
    logic vertex_word_end, weight_word_end, need_cluster, need_weight, is_check_weight;

    assign vertex_lane = 3'(vertex_q);
    assign weight_lane = 2'(weight_index_q);
    assign vertex_word_end = vertex_lane == 3'd7 || 32'(vertex_q) + 32'd1 == 32'(num_vertices_i);
    assign weight_word_end = weight_lane == 2'd3 || 32'(weight_index_q) + 32'd1 == 32'(num_weights_q);
    assign cluster_words = 24'((32'(num_vertices_i) + 32'd7) / 32'd8);
    assign weight_words = 24'((32'(num_weights_q) + 32'd3) / 32'd4);
    assign cluster_rdata = cluster_word[8 * 32'(vertex_lane) +: KW];
    assign eta_rdata = cluster_word[8 * 32'(vertex_lane) + 6];
    assign weights_rdata = famc_pkg::WEIGHT_W'(weight_word[16 * 32'(weight_lane) +: 16]);
    assign is_check_weight = list_index_q < (vertex_eta ? vertex_list_length : 4'd0);

    // The streams each state reads (K = 1 reads nothing: no cluster, eta or weight is coded).
    always_comb begin
      cluster_want = READ_NONE;
      weight_want = READ_NONE;
      need_cluster = 1'b0;
      need_weight = 1'b0;
      unique case (state_i)
        famc_pkg::SK_ETA: if (num_clusters_q != KCW'(1)) begin
          cluster_want = READ_ETA;
          need_cluster = 1'b1;
        end
        famc_pkg::SK_NEIGHBOUR_WEIGHT: if (plane_q != weight_bits_i) begin
          weight_want = READ_PLANE;
          need_weight = 1'b1;
        end
        famc_pkg::SK_WEIGHT_CHECK: if (num_clusters_q != KCW'(1)) begin
          cluster_want = READ_CHECK;
          need_cluster = 1'b1;
          if (num_weights_q != '0) weight_want = READ_CHECK;
          need_weight = is_check_weight;
        end
        default: ;
      endcase
    end
    // A stream starts at its pass's first step, once every write before it has its response.
    assign pass_pending = (cluster_want != READ_NONE && cluster_pass_q != cluster_want) ||
                          (weight_want != READ_NONE && (weight_pass_q != weight_want ||
                                                        (weight_want == READ_PLANE && read_plane_q != plane_q)));
    assign cluster_start = write_idle && cluster_want != READ_NONE && cluster_pass_q != cluster_want;
    assign weight_start = write_idle && weight_want != READ_NONE &&
                          (weight_pass_q != weight_want || (weight_want == READ_PLANE && read_plane_q != plane_q));
    // At the stream's end (an error mid-pass among them) both read streams stop: a start of no words
    // drops what they hold and what is still in flight.
    assign read_abort = state_i == famc_pkg::STREAM_END;
    always_comb begin
      cluster_pass_d = cluster_start ? cluster_want : cluster_pass_q;
      weight_pass_d = weight_start ? weight_want : weight_pass_q;
      read_plane_d = weight_start ? plane_q : read_plane_q;
      if (state_i == famc_pkg::SK_NUM_CLUSTERS_MINUS1) begin  // a new section: no stream started
        cluster_pass_d = READ_NONE;
        weight_pass_d = READ_NONE;
      end
    end

    // the word this step writes, if it completes one
    always_comb begin
      word_d = word_q;
      push_valid = 1'b0;
      push_addr = '0;
      push_data = word_q;
      if (cluster_we) begin
        push_data[8 * 32'(vertex_lane) +: 8] = {2'd0, symbol_q};
        push_valid = vertex_word_end;
        push_addr = PCLUSTER + 32'(vertex_q) / 32'd8 * 32'd8;
      end
      if (eta_we) begin
        push_data[8 * 32'(vertex_lane) +: 8] = {1'b0, eta_wdata, cluster_rdata};
        push_valid = vertex_word_end;
        push_addr = PCLUSTER + 32'(vertex_q) / 32'd8 * 32'd8;
      end
      if (weights_we) begin
        push_data[16 * 32'(weight_lane) +: 16] = 16'(weights_wdata);
        push_valid = weight_word_end;
        push_addr = PWEIGHT + 32'(weight_index_q) / 32'd4 * 32'd8;
      end
      if (cluster_we || eta_we || weights_we) word_d = push_valid ? '0 : push_data;
      if (state_i == famc_pkg::SK_NUM_CLUSTERS_MINUS1) word_d = '0;
    end
    assign writing = state_i == famc_pkg::SK_PARTITION_FILL || state_i == famc_pkg::SK_NEIGHBOUR_WEIGHT ||
                     (state_i == famc_pkg::SK_ETA && num_clusters_q != KCW'(1));
    // the partition is one pass over its (symbol, run) pairs: its bursts stay open between the runs
    assign in_pass = writing || state_i == famc_pkg::SK_PARTITION_SYMBOL || state_i == famc_pkg::SK_PARTITION_RUN_MINUS1;

    // The step waits for its pass's streams, the word it reads, room for the word it writes: a
    // function of the state and the memory only, never of the step itself.
    assign mem_stall_o = pass_pending || (need_cluster && cluster_avail == '0) || (need_weight && weight_avail == '0) ||
                         (writing && !push_ready);
    assign cluster_pop = commit_i && need_cluster && vertex_word_end &&
                         (state_i == famc_pkg::SK_ETA || !is_check_weight);
    assign weight_pop = commit_i && need_weight && weight_word_end;

    famc_axi_rd_stream #(.DATA_W(MEM_DATA_W), .FIFO_WORDS(64), .PEEK(1), .COUNT_W(24)) u_cluster_rd (
      .clk_i        (clk_i),
      .rst_ni       (rst_ni),
      .start_i      (cluster_start || read_abort),
      .start_addr_i (PCLUSTER),
      .start_words_i(read_abort ? '0 : cluster_words),
      .avail_o      (cluster_avail),
      .peek_o       (cluster_word),
      .pop_i        (cluster_pop),
      /* verilator lint_off PINCONNECTEMPTY */ .idle_o(), /* verilator lint_on PINCONNECTEMPTY */
      .ar_valid_o   (mem_ar_valid_o[0]),
      .ar_ready_i   (mem_ar_ready_i[0]),
      .ar_addr_o    (mem_ar_addr_o[31:0]),
      .ar_len_o     (mem_ar_len_o[7:0]),
      .r_valid_i    (mem_r_valid_i[0]),
      .r_data_i     (mem_r_data_i)
    );
    famc_axi_rd_stream #(.DATA_W(MEM_DATA_W), .FIFO_WORDS(64), .PEEK(1), .COUNT_W(24)) u_weight_rd (
      .clk_i        (clk_i),
      .rst_ni       (rst_ni),
      .start_i      (weight_start || read_abort),
      .start_addr_i (PWEIGHT),
      .start_words_i(read_abort ? '0 : weight_words),
      .avail_o      (weight_avail),
      .peek_o       (weight_word),
      .pop_i        (weight_pop),
      /* verilator lint_off PINCONNECTEMPTY */ .idle_o(), /* verilator lint_on PINCONNECTEMPTY */
      .ar_valid_o   (mem_ar_valid_o[1]),
      .ar_ready_i   (mem_ar_ready_i[1]),
      .ar_addr_o    (mem_ar_addr_o[63:32]),
      .ar_len_o     (mem_ar_len_o[15:8]),
      .r_valid_i    (mem_r_valid_i[1]),
      .r_data_i     (mem_r_data_i)
    );
    famc_axi_wr_stream #(.DATA_W(MEM_DATA_W), .PUSH(1)) u_wr (
      .clk_i       (clk_i),
      .rst_ni      (rst_ni),
      .push_valid_i(push_valid && commit_i),
      .push_ready_o(push_ready),
      .push_addr_i (push_addr),
      .push_words_i(1'b1),
      .push_data_i (push_data),
      .flush_i     (!in_pass || pass_pending),  // a pass's last burst goes out at its end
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

    assign mem_write_idle_o = write_idle;

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        cluster_pass_q <= READ_NONE;
        weight_pass_q <= READ_NONE;
        read_plane_q <= '0;
        word_q <= '0;
      end else begin
        // the streams' passes move on as the streams start (stalled or not); the word with the step
        cluster_pass_q <= cluster_pass_d;
        weight_pass_q <= weight_pass_d;
        read_plane_q <= read_plane_d;
        if (commit_i) word_q <= word_d;
      end
    end
  end

  assign value_u = value_i;
  assign total_weight = 16'd1 << weight_bits_i;
  assign own_weight = total_weight - weight_sum_q;
  assign vertex_cluster = num_clusters_q > KCW'(1) ? cluster_rdata : '0;
  assign vertex_list_length = list_length_q[vertex_cluster];
  assign vertex_eta = num_clusters_q > KCW'(1) && eta_rdata;
  assign num_clusters_o = num_clusters_q;

  // The states' own bins (a separate block: they must not depend on the bin they ask for).
  always_comb begin
    op_o = famc_pkg::ENGINE_IDLE;
    ctx_o = '0;
    if (state_i == famc_pkg::SK_ETA && num_clusters_q != KCW'(1) && vertex_list_length != 4'd0) begin
      op_o = famc_pkg::ENGINE_DECISION;
      ctx_o = CTX_ETA;
    end
    if (state_i == famc_pkg::SK_NEIGHBOUR_WEIGHT) begin
      op_o = famc_pkg::ENGINE_DECISION;
      ctx_o = CTX_WEIGHT;
    end
  end

  always_comb begin
    num_clusters_d = num_clusters_q;
    cluster_bits_d = cluster_bits_q;
    symbol_d = symbol_q;
    vertex_d = vertex_q;
    run_left_d = run_left_q;
    cluster_d = cluster_q;
    axis_d = axis_q;
    centre_x_d = centre_x_q;
    centre_y_d = centre_y_q;
    list_count_d = list_count_q;
    list_index_d = list_index_q;
    last_neighbour_d = last_neighbour_q;
    num_weights_d = num_weights_q;
    weight_index_d = weight_index_q;
    plane_d = plane_q;
    weight_sum_d = weight_sum_q;
    list_length_we = 1'b0;
    list_length_waddr = cluster_q[KW-1:0];
    list_length_wdata = '0;
    cluster_we = 1'b0;
    eta_we = 1'b0;
    eta_wdata = 1'b0;
    weights_we = 1'b0;
    weights_wdata = '0;
    state_valid_o = 1'b0;
    state_o = state_i;
    emit_o = 1'b0;
    token_o = '0;
    fail_o = 1'b0;
    fail_error_o = famc_spec_pkg::ERR_OK;
    start_o = 1'b0;
    start_elem_o = '0;

    unique case (state_i)
      famc_pkg::SK_NUM_CLUSTERS_MINUS1: if (run_i) begin
        num_clusters_d = KCW'(value_u) + 1'b1;
        cluster_bits_d = famc_pkg::index_bits(21'(num_clusters_d));
        emit_o = 1'b1;
        token_o = famc_pkg::token(famc_spec_pkg::TK_SKIN_K, '0, '0, 32'(num_clusters_d), '0, '0, '0);
        start_o = 1'b1;
        state_valid_o = 1'b1;
        if (num_clusters_d > KCW'(1)) begin
          vertex_d = '0;
          start_elem_o = famc_pkg::elem_fl(cluster_bits_d, 1'b0, CTX_PARTITION_SYMBOL);
          state_o = famc_pkg::SK_PARTITION_SYMBOL;
        end else begin  // one cluster: no partition
          cluster_d = '0;
          axis_d = '0;
          start_elem_o = famc_pkg::elem_fl(grid_bits_i, 1'b1, '0);
          state_o = famc_pkg::SK_CLUSTER_CENTRE;
        end
      end
      famc_pkg::SK_PARTITION_SYMBOL: if (run_i) begin
        symbol_d = KW'(value_u);
        start_o = 1'b1;
        start_elem_o = famc_pkg::elem_uegk(4'(famc_spec_pkg::SYN_PARTITION_RUN_MINUS1_K),
                                           5'(famc_spec_pkg::SYN_PARTITION_RUN_MINUS1_UCOFF), CTX_PARTITION_RUN,
                                           CTX_PARTITION_RUN, 1'b0);
        state_valid_o = 1'b1;
        state_o = famc_pkg::SK_PARTITION_RUN_MINUS1;
      end
      famc_pkg::SK_PARTITION_RUN_MINUS1: if (run_i) begin  // both checks after the pair's run
        if (32'(symbol_q) > 32'(num_clusters_q) - 32'd1) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_PARTITION_SYMBOL;
        end else if (value_u >= 32'(num_vertices_i) - 32'(vertex_q)) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_PARTITION_RUN;
        end else begin
          run_left_d = VCW'(value_u) + 1'b1;
          state_valid_o = 1'b1;
          state_o = famc_pkg::SK_PARTITION_FILL;
        end
      end
      famc_pkg::SK_PARTITION_FILL: begin  // one vertex of the run per cycle
        cluster_we = 1'b1;
        vertex_d = vertex_q + 1'b1;
        run_left_d = run_left_q - 1'b1;
        if (run_left_d == '0) begin
          start_o = 1'b1;
          state_valid_o = 1'b1;
          if (vertex_d == num_vertices_i) begin
            cluster_d = '0;
            axis_d = '0;
            start_elem_o = famc_pkg::elem_fl(grid_bits_i, 1'b1, '0);
            state_o = famc_pkg::SK_CLUSTER_CENTRE;
          end else begin
            start_elem_o = famc_pkg::elem_fl(cluster_bits_q, 1'b0, CTX_PARTITION_SYMBOL);
            state_o = famc_pkg::SK_PARTITION_SYMBOL;
          end
        end
      end
      famc_pkg::SK_CLUSTER_CENTRE: if (run_i) begin
        if (axis_q != 2'd2) begin
          if (axis_q == 2'd0) centre_x_d = famc_pkg::POS_W'(value_u);
          else centre_y_d = famc_pkg::POS_W'(value_u);
          axis_d = axis_q + 2'd1;
          start_o = 1'b1;
          start_elem_o = famc_pkg::elem_fl(grid_bits_i, 1'b1, '0);
        end else begin
          emit_o = 1'b1;
          token_o = famc_pkg::token(famc_spec_pkg::TK_CENTRE, '0, 21'(cluster_q), 32'(centre_x_q), 32'(centre_y_q),
                                    32'(famc_pkg::POS_W'(value_u)), '0);
          axis_d = '0;
          cluster_d = cluster_q + 1'b1;
          if (cluster_d == num_clusters_q) begin
            cluster_d = '0;
            state_valid_o = 1'b1;
            if (num_clusters_q > KCW'(1)) begin
              start_o = 1'b1;
              start_elem_o = famc_pkg::elem_uegk(4'(famc_spec_pkg::SYN_NUM_NEIGHBOURS_K),
                                                 5'(famc_spec_pkg::SYN_NUM_NEIGHBOURS_UCOFF), CTX_NEIGHBOUR_COUNT,
                                                 CTX_NEIGHBOUR_COUNT, 1'b0);
              state_o = famc_pkg::SK_NUM_NEIGHBOURS;
            end else begin
              state_o = famc_pkg::SK_SINGLE_CLUSTER;
            end
          end else begin
            start_o = 1'b1;
            start_elem_o = famc_pkg::elem_fl(grid_bits_i, 1'b1, '0);
          end
        end
      end
      famc_pkg::SK_NUM_NEIGHBOURS: if (run_i) begin
        if (value_u > 32'(famc_pkg::MAX_NEIGHBOURS) || value_u >= 32'(num_clusters_q)) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_NUM_NEIGHBOURS;
        end else begin
          list_count_d = 4'(value_u);
          list_length_we = 1'b1;
          list_length_wdata = 4'(value_u);
          emit_o = 1'b1;
          token_o = famc_pkg::token(famc_spec_pkg::TK_NB_COUNT, '0, 21'(cluster_q), value_u, '0, '0, '0);
          list_index_d = '0;
          last_neighbour_d = -8'sd1;
          if (value_u > 32'd0) begin
            start_o = 1'b1;
            start_elem_o = famc_pkg::elem_fl(cluster_bits_q, 1'b0, CTX_NEIGHBOUR_INDEX);
            state_valid_o = 1'b1;
            state_o = famc_pkg::SK_NEIGHBOUR;
          end else begin
            next_cluster_list();
          end
        end
      end
      famc_pkg::SK_NEIGHBOUR: if (run_i) begin
        if (value_u >= 32'(num_clusters_q) || value_u == 32'(cluster_q) ||
            $signed(value_i) <= $signed(32'(last_neighbour_q))) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_NEIGHBOUR_INDEX;
        end else begin
          emit_o = 1'b1;
          token_o = famc_pkg::token(famc_spec_pkg::TK_NB, 8'(list_index_q), 21'(cluster_q), value_u, '0, '0, '0);
          last_neighbour_d = 8'(value_u);
          list_index_d = list_index_q + 4'd1;
          if (list_index_d == list_count_q) begin
            next_cluster_list();
          end else begin
            start_o = 1'b1;
            start_elem_o = famc_pkg::elem_fl(cluster_bits_q, 1'b0, CTX_NEIGHBOUR_INDEX);
          end
        end
      end
      famc_pkg::SK_SINGLE_CLUSTER: begin  // K = 1: one cluster without neighbours
        list_length_we = 1'b1;
        list_length_waddr = '0;
        list_length_wdata = '0;
        emit_o = 1'b1;
        token_o = famc_pkg::token(famc_spec_pkg::TK_NB_COUNT, '0, '0, '0, '0, '0, '0);
        vertex_d = '0;
        num_weights_d = '0;
        state_valid_o = 1'b1;
        state_o = famc_pkg::SK_ETA;
      end
      famc_pkg::SK_ETA: begin
        if (num_clusters_q == KCW'(1)) begin  // no cluster has neighbours: no eta is coded
          begin_weights();
        end else begin
          if (vertex_list_length != 4'd0) begin
            eta_wdata = bin_i;
            if (bin_i) num_weights_d = num_weights_q + WCW'(vertex_list_length);
          end
          eta_we = 1'b1;
          vertex_d = vertex_q + 1'b1;
          if (vertex_d == num_vertices_i) begin_weights();
        end
      end
      famc_pkg::SK_NEIGHBOUR_WEIGHT: begin  // bit planes, MSB plane first, all W values of a plane before the next
        weights_we = 1'b1;
        weights_wdata = (plane_q == weight_bits_i ? '0 : weights_rdata) |
                        (famc_pkg::WEIGHT_W'(bin_i) << plane_q);
        weight_index_d = weight_index_q + 1'b1;
        if (weight_index_d == num_weights_q) begin
          weight_index_d = '0;
          if (plane_q == 4'd0) begin_check();
          else plane_d = plane_q - 4'd1;
        end
      end
      famc_pkg::SK_WEIGHT_CHECK: begin  // per vertex: its weights, the sum check, its own weight
        if (list_index_q < (vertex_eta ? vertex_list_length : 4'd0)) begin
          weight_sum_d = weight_sum_q + 16'(weights_rdata);
          emit_o = 1'b1;
          token_o = famc_pkg::token(famc_spec_pkg::TK_WEIGHT, '0, '0, 32'(weights_rdata), '0, '0, '0);
          list_index_d = list_index_q + 4'd1;
          weight_index_d = weight_index_q + 1'b1;
        end else if (vertex_eta && weight_sum_q > total_weight) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_WEIGHT_SUM;
        end else begin
          emit_o = 1'b1;
          token_o = famc_pkg::token(famc_spec_pkg::TK_VTX_SKIN, 8'(vertex_cluster), 21'(vertex_q), 32'(vertex_eta),
                                    32'(own_weight), '0, '0);
          list_index_d = '0;
          weight_sum_d = '0;
          vertex_d = vertex_q + 1'b1;
          if (vertex_d == num_vertices_i) begin
            state_valid_o = 1'b1;
            state_o = famc_pkg::SEC_END_OF_SECTION;
          end
        end
      end
      default: ;
    endcase
  end

  // After the neighbour list of cluster k: the next cluster's count, or the eta flags.
  task automatic next_cluster_list();
    cluster_d = cluster_q + 1'b1;
    state_valid_o = 1'b1;
    if (cluster_d == num_clusters_q) begin
      vertex_d = '0;
      num_weights_d = '0;
      state_o = famc_pkg::SK_ETA;
    end else begin
      start_o = 1'b1;
      start_elem_o = famc_pkg::elem_uegk(4'(famc_spec_pkg::SYN_NUM_NEIGHBOURS_K),
                                         5'(famc_spec_pkg::SYN_NUM_NEIGHBOURS_UCOFF), CTX_NEIGHBOUR_COUNT,
                                         CTX_NEIGHBOUR_COUNT, 1'b0);
      state_o = famc_pkg::SK_NUM_NEIGHBOURS;
    end
  endtask

  // The weight list: Qw + 1 planes (Qw .. 0), or straight to the check when it is empty.
  task automatic begin_weights();
    weight_index_d = '0;
    plane_d = weight_bits_i;
    state_valid_o = 1'b1;
    if (num_weights_d > '0) state_o = famc_pkg::SK_NEIGHBOUR_WEIGHT;
    else begin_check();
  endtask

  task automatic begin_check();
    vertex_d = '0;
    list_index_d = '0;
    weight_index_d = '0;
    weight_sum_d = '0;
    state_valid_o = 1'b1;
    state_o = famc_pkg::SK_WEIGHT_CHECK;
  endtask

  always_ff @(posedge clk_i) begin
    if (list_length_we && commit_i) list_length_q[list_length_waddr] <= list_length_wdata;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      num_clusters_q <= KCW'(1);
      cluster_bits_q <= '0;
      symbol_q <= '0;
      vertex_q <= '0;
      run_left_q <= '0;
      cluster_q <= '0;
      axis_q <= '0;
      centre_x_q <= '0;
      centre_y_q <= '0;
      list_count_q <= '0;
      list_index_q <= '0;
      last_neighbour_q <= '0;
      num_weights_q <= '0;
      weight_index_q <= '0;
      plane_q <= '0;
      weight_sum_q <= '0;
    end else if (commit_i) begin
      num_clusters_q <= num_clusters_d;
      cluster_bits_q <= cluster_bits_d;
      symbol_q <= symbol_d;
      vertex_q <= vertex_d;
      run_left_q <= run_left_d;
      cluster_q <= cluster_d;
      axis_q <= axis_d;
      centre_x_q <= centre_x_d;
      centre_y_q <= centre_y_d;
      list_count_q <= list_count_d;
      list_index_q <= list_index_d;
      last_neighbour_q <= last_neighbour_d;
      num_weights_q <= num_weights_d;
      weight_index_q <= weight_index_d;
      plane_q <= plane_d;
      weight_sum_q <= weight_sum_d;
    end
  end
endmodule

`default_nettype wire
