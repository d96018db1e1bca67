// famc_axi_port: the decoder's AXI4 master port (docs/memory.md). NR read streams and NW write
// streams share it: their requests are taken round-robin into the AR and AW registers, which hold
// valid and payload until the slave's ready as AXI requires; read beats and write responses go back
// to the stream whose request they answer (one ID: in request order, kept in small FIFOs); a
// burst's W beats follow its AW handshake, bursts in AW order. rready and bready are always 1: every
// stream has room for what it asked for.
`default_nettype none

module famc_axi_port #(
  parameter int unsigned DATA_W = 64,
  parameter int unsigned NR = 1,           // read streams
  parameter int unsigned NW = 1,           // write streams
  parameter int unsigned OUTSTANDING = 8   // bursts in flight per direction
) (
  input  wire logic                     clk_i,
  input  wire logic                     rst_ni,
  input  wire logic [31:0]              base_i,        // the window's byte address (4 KiB aligned)
  // the streams' requests, stream i in bits [i]
  input  wire logic [NR-1:0]            ar_valid_i,
  output logic      [NR-1:0]            ar_ready_o,
  input  wire logic [NR*32-1:0]         ar_addr_i,     // byte offsets in the window
  input  wire logic [NR*8-1:0]          ar_len_i,
  output logic      [NR-1:0]            r_valid_o,
  output logic      [DATA_W-1:0]        r_data_o,
  input  wire logic [NW-1:0]            aw_valid_i,
  output logic      [NW-1:0]            aw_ready_o,
  input  wire logic [NW*32-1:0]         aw_addr_i,
  input  wire logic [NW*8-1:0]          aw_len_i,
  input  wire logic [NW-1:0]            w_valid_i,
  output logic      [NW-1:0]            w_ready_o,
  input  wire logic [NW*DATA_W-1:0]     w_data_i,
  input  wire logic [NW*DATA_W/8-1:0]   w_strb_i,
  input  wire logic [NW-1:0]            w_last_i,
  output logic      [NW-1:0]            b_valid_o,
  output logic                          resp_error_o,  // a response other than OKAY (sticky until reset)
  output logic                          idle_o,        // no request held, no burst in flight
  // AXI4 master
  output logic      [31:0]              m_axi_araddr_o,
  output logic      [7:0]               m_axi_arlen_o,
  output logic      [2:0]               m_axi_arsize_o,
  output logic      [1:0]               m_axi_arburst_o,
  output logic                          m_axi_arvalid_o,
  input  wire logic                     m_axi_arready_i,
  input  wire logic [DATA_W-1:0]        m_axi_rdata_i,
  input  wire logic [1:0]               m_axi_rresp_i,
  input  wire logic                     m_axi_rlast_i,
  input  wire logic                     m_axi_rvalid_i,
  output logic                          m_axi_rready_o,
  output logic      [31:0]              m_axi_awaddr_o,
  output logic      [7:0]               m_axi_awlen_o,
  output logic      [2:0]               m_axi_awsize_o,
  output logic      [1:0]               m_axi_awburst_o,
  output logic                          m_axi_awvalid_o,
  input  wire logic                     m_axi_awready_i,
  output logic      [DATA_W-1:0]        m_axi_wdata_o,
  output logic      [DATA_W/8-1:0]      m_axi_wstrb_o,
  output logic                          m_axi_wlast_o,
  output logic                          m_axi_wvalid_o,
  input  wire logic                     m_axi_wready_i,
  input  wire logic [1:0]               m_axi_bresp_i,
  input  wire logic                     m_axi_bvalid_i,
  output logic                          m_axi_bready_o
);
  localparam int unsigned RIW = NR > 1 ? $clog2(NR) : 1;
  localparam int unsigned WIW = NW > 1 ? $clog2(NW) : 1;
  localparam int unsigned OW = $clog2(OUTSTANDING);
  localparam int unsigned OCW = $clog2(OUTSTANDING + 1);

  // ---- AR: round-robin into the register; the stream of every burst in flight, in order ----
  logic ar_q_valid, ar_load;
  logic [31:0] ar_q_addr;
  logic [7:0] ar_q_len;
  logic [RIW-1:0] ar_last_q, ar_pick;
  logic ar_any;
  logic [RIW-1:0] rid_q [OUTSTANDING];
  logic [OW-1:0] rid_rd_q, rid_wr_q;
  logic [OCW-1:0] rid_count_q;
  logic r_pop;

  famc_rr_pick #(.N(NR), .IW(RIW)) u_ar_pick (
    .valid_i(ar_valid_i),
    .last_i (ar_last_q),
    .any_o  (ar_any),
    .pick_o (ar_pick)
  );
  assign ar_load = ar_any && (!ar_q_valid || m_axi_arready_i) && 32'(rid_count_q) < 32'(OUTSTANDING);
  always_comb begin
    ar_ready_o = '0;
    if (ar_load) ar_ready_o[ar_pick] = 1'b1;
  end
  assign r_pop = m_axi_rvalid_i && m_axi_rlast_i;
  always_comb begin
    r_valid_o = '0;
    if (m_axi_rvalid_i) r_valid_o[rid_q[rid_rd_q]] = 1'b1;
  end
  assign r_data_o = m_axi_rdata_i;

  // ---- AW: the same; a burst's W beats once its AW handshake is done ----
  logic aw_q_valid, aw_load, aw_fire;
  logic [31:0] aw_q_addr;
  logic [7:0] aw_q_len;
  logic [WIW-1:0] aw_q_id, aw_last_q, aw_pick;
  logic aw_any;
  logic [WIW-1:0] wid_q [OUTSTANDING];   // bursts whose AW is done and whose W is not
  logic [OW-1:0] wid_rd_q, wid_wr_q;
  logic [OCW-1:0] wid_count_q;
  logic [WIW-1:0] bid_q [OUTSTANDING];   // bursts without their B
  logic [OW-1:0] bid_rd_q, bid_wr_q;
  logic [OCW-1:0] bid_count_q;
  logic [WIW-1:0] w_id;
  logic w_fire_last;

  famc_rr_pick #(.N(NW), .IW(WIW)) u_aw_pick (
    .valid_i(aw_valid_i),
    .last_i (aw_last_q),
    .any_o  (aw_any),
    .pick_o (aw_pick)
  );
  assign aw_load = aw_any && (!aw_q_valid || m_axi_awready_i) && 32'(bid_count_q) < 32'(OUTSTANDING);
  always_comb begin
    aw_ready_o = '0;
    if (aw_load) aw_ready_o[aw_pick] = 1'b1;
  end
  assign aw_fire = aw_q_valid && m_axi_awready_i;
  assign w_id = wid_q[wid_rd_q];
  always_comb begin
    m_axi_wvalid_o = 1'b0;
    m_axi_wdata_o = '0;
    m_axi_wstrb_o = '0;
    m_axi_wlast_o = 1'b0;
    w_ready_o = '0;
    if (wid_count_q != '0) begin
      m_axi_wvalid_o = w_valid_i[w_id];
      m_axi_wdata_o = w_data_i[DATA_W * 32'(w_id) +: DATA_W];
      m_axi_wstrb_o = w_strb_i[DATA_W / 8 * 32'(w_id) +: DATA_W / 8];
      m_axi_wlast_o = w_last_i[w_id];
      w_ready_o[w_id] = m_axi_wready_i;
    end
  end
  assign w_fire_last = m_axi_wvalid_o && m_axi_wready_i && m_axi_wlast_o;
  always_comb begin
    b_valid_o = '0;
    if (m_axi_bvalid_i) b_valid_o[bid_q[bid_rd_q]] = 1'b1;
  end

  assign idle_o = !ar_q_valid && !aw_q_valid && rid_count_q == '0 && wid_count_q == '0 && bid_count_q == '0;

  assign m_axi_arvalid_o = ar_q_valid;
  assign m_axi_araddr_o = base_i + ar_q_addr;
  assign m_axi_arlen_o = ar_q_len;
  assign m_axi_arsize_o = 3'($clog2(DATA_W / 8));
  assign m_axi_arburst_o = 2'b01;  // INCR
  assign m_axi_rready_o = 1'b1;
  assign m_axi_awvalid_o = aw_q_valid;
  assign m_axi_awaddr_o = base_i + aw_q_addr;
  assign m_axi_awlen_o = aw_q_len;
  assign m_axi_awsize_o = 3'($clog2(DATA_W / 8));
  assign m_axi_awburst_o = 2'b01;
  assign m_axi_bready_o = 1'b1;

  always_ff @(posedge clk_i) begin
    if (ar_load) rid_q[rid_wr_q] <= ar_pick;
    if (aw_load) bid_q[bid_wr_q] <= aw_pick;
    if (aw_fire) wid_q[wid_wr_q] <= aw_q_id;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      ar_q_valid <= 1'b0;
      ar_q_addr <= '0;
      ar_q_len <= '0;
      ar_last_q <= '0;
      rid_rd_q <= '0;
      rid_wr_q <= '0;
      rid_count_q <= '0;
      aw_q_valid <= 1'b0;
      aw_q_addr <= '0;
      aw_q_len <= '0;
      aw_q_id <= '0;
      aw_last_q <= '0;
      wid_rd_q <= '0;
      wid_wr_q <= '0;
      wid_count_q <= '0;
      bid_rd_q <= '0;
      bid_wr_q <= '0;
      bid_count_q <= '0;
      resp_error_o <= 1'b0;
    end else begin
      if (ar_load) begin
        ar_q_valid <= 1'b1;
        ar_q_addr <= ar_addr_i[32 * 32'(ar_pick) +: 32];
        ar_q_len <= ar_len_i[8 * 32'(ar_pick) +: 8];
        ar_last_q <= ar_pick;
        rid_wr_q <= rid_wr_q + 1'b1;
      end else if (m_axi_arready_i) begin
        ar_q_valid <= 1'b0;
      end
      if (r_pop) rid_rd_q <= rid_rd_q + 1'b1;
      rid_count_q <= rid_count_q + OCW'(ar_load) - OCW'(r_pop);
      if (aw_load) begin
        aw_q_valid <= 1'b1;
        aw_q_addr <= aw_addr_i[32 * 32'(aw_pick) +: 32];
        aw_q_len <= aw_len_i[8 * 32'(aw_pick) +: 8];
        aw_q_id <= aw_pick;
        aw_last_q <= aw_pick;
        bid_wr_q <= bid_wr_q + 1'b1;
      end else if (m_axi_awready_i) begin
        aw_q_valid <= 1'b0;
      end
      if (aw_fire) wid_wr_q <= wid_wr_q + 1'b1;
      if (w_fire_last) wid_rd_q <= wid_rd_q + 1'b1;
      wid_count_q <= wid_count_q + OCW'(aw_fire) - OCW'(w_fire_last);
      if (m_axi_bvalid_i) bid_rd_q <= bid_rd_q + 1'b1;
      bid_count_q <= bid_count_q + OCW'(aw_load) - OCW'(m_axi_bvalid_i);
      if ((m_axi_rvalid_i && m_axi_rresp_i != 2'b00) || (m_axi_bvalid_i && m_axi_bresp_i != 2'b00)) resp_error_o <= 1'b1;
    end
  end

`ifndef SYNTHESIS
  a_r_expected: assert property (@(posedge clk_i) disable iff (!rst_ni) m_axi_rvalid_i |-> rid_count_q != '0)
    else $error("famc_axi_port: a read beat with no read in flight");
  a_b_expected: assert property (@(posedge clk_i) disable iff (!rst_ni) m_axi_bvalid_i |-> bid_count_q != '0)
    else $error("famc_axi_port: a write response with no write in flight");
  a_ar_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      (m_axi_arvalid_o && !m_axi_arready_i) |=> (m_axi_arvalid_o && $stable(m_axi_araddr_o) && $stable(m_axi_arlen_o)))
    else $error("famc_axi_port: AR changed before its handshake");
  a_aw_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      (m_axi_awvalid_o && !m_axi_awready_i) |=> (m_axi_awvalid_o && $stable(m_axi_awaddr_o) && $stable(m_axi_awlen_o)))
    else $error("famc_axi_port: AW changed before its handshake");
  a_w_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      (m_axi_wvalid_o && !m_axi_wready_i) |=> (m_axi_wvalid_o && $stable(m_axi_wdata_o) && $stable(m_axi_wlast_o)))
    else $error("famc_axi_port: W changed before its handshake");
  a_burst_in_block: assert property (@(posedge clk_i) disable iff (!rst_ni)
      m_axi_arvalid_o |-> (m_axi_araddr_o / (16 * DATA_W / 8)) == ((m_axi_araddr_o + (32'(m_axi_arlen_o) + 1) * DATA_W / 8 - 1) / (16 * DATA_W / 8)))
    else $error("famc_axi_port: a read burst across a 16-beat block");
`endif
endmodule

`default_nettype wire
