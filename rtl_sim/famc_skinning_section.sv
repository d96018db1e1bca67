// famc_skinning_section: the syntax of the skinning section (docs/bitstream.md, "Skinning section"):
// K, the partition as (symbol, run) pairs expanded into the cluster of every vertex (one vertex per
// cycle), the cluster centres, the neighbour lists, eta per vertex, the neighbour weights as Qw + 1 bit
// planes, then per vertex its weights, the sum check and its own weight. The parser keeps the
// cluster, eta and weight list on chip for the bit planes and the check; everything the
// reconstruction needs goes down the chain as tokens.
`default_nettype none

module famc_skinning_section #(
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL  // the hardware level (spec/profile.def): V and W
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
  output logic      [famc_pkg::CLUSTER_COUNT_W-1:0]  num_clusters_o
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
