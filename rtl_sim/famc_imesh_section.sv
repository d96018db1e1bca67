// famc_imesh_section: the syntax of the I mesh section (docs/bitstream.md, "I mesh section"):
// vertex_order_present, the permutation coded_to_original (checked to be one with a map of the values
// seen, cleared one entry per cycle first), the position deltas (sUEG3) and the triangle corner deltas
// (sUEG1), with their checks. Frame 0, the order and the triangles go down the chain as tokens.
`default_nettype none

module famc_imesh_section #(
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL  // the hardware level (spec/profile.def): V and T
) (
  input  wire logic                                  clk_i,
  input  wire logic                                  rst_ni,
  input  wire famc_pkg::parser_state_e               state_i,
  input  wire logic                                  commit_i,
  input  wire logic                                  run_i,        // the state's code runs in this step
  // from the stream header
  input  wire logic [4:0]                            grid_bits_i,
  input  wire logic [famc_pkg::vertex_count_w(LEVEL)-1:0]   num_vertices_i,
  input  wire logic [famc_pkg::triangle_count_w(LEVEL)-1:0] num_triangles_i,
  input  wire logic [famc_pkg::INDEX_BITS_W-1:0]    vertex_bits_i,
  // the element decoded in this step, and this state's own bin
  input  wire logic signed [31:0]                    value_i,
  output famc_pkg::engine_op_e                       op_o,
  input  wire logic                                  bin_i,
  // this step
  output logic                                       state_valid_o,
  output famc_pkg::parser_state_e                    state_o,
  output logic                                       emit_o,
  output logic      [famc_pkg::TOKEN_W-1:0]          token_o,
  output logic                                       fail_o,
  output logic      [famc_spec_pkg::ERROR_W-1:0]     fail_error_o,
  output logic                                       start_o,
  output logic      [famc_pkg::ELEM_W-1:0]           start_elem_o
);
  localparam int unsigned VW = famc_pkg::vertex_w(LEVEL);
  localparam int unsigned CW = famc_pkg::CTX_IDX_W;

  logic [famc_pkg::vertex_count_w(LEVEL)-1:0] vertex_q, vertex_d;   // c: the coded vertex
  logic [1:0] axis_q, axis_d;                                // axis, or triangle corner
  // position[c - 1][a], then [c][a], for a = x, y, z
  logic [famc_pkg::POS_W-1:0] position_x_q, position_x_d, position_y_q, position_y_d, position_z_q, position_z_d;
  logic [famc_pkg::POS_W-1:0] position_prev;
  logic [famc_pkg::triangle_count_w(LEVEL)-1:0] triangle_q, triangle_d;
  logic signed [31:0] corner0_delta_q, corner0_delta_d, corner1_delta_q, corner1_delta_d;  // of triangle t
  logic [VW-1:0] prev_corner0_q, prev_corner0_d;             // idx0 of triangle t - 1
  // map of the permutation's values seen so far
  logic seen_we, seen_wdata, seen_rdata;
  logic [VW-1:0] seen_waddr;
  // position and triangle arithmetic (widths of the HLS model: 33 / 34-bit sums)
  logic signed [34:0] position_sum;
  logic signed [35:0] corner0, corner1, corner2;
  logic [31:0] grid_max;

  famc_ram #(
    .WIDTH(1),
    .DEPTH(famc_pkg::level_max_vertices(LEVEL))
  ) u_seen (
    .clk_i  (clk_i),
    .we_i   (seen_we && commit_i),
    .waddr_i(seen_waddr),
    .wdata_i(seen_wdata),
    .raddr_i(value_i[VW-1:0]),
    .rdata_o(seen_rdata)
  );

  // The start of position_delta[c][axis]: sUEG3 on position_prefix[axis][0..1].
  function automatic logic [famc_pkg::ELEM_W-1:0] position_elem(input logic [1:0] axis);
    position_elem = famc_pkg::elem_uegk(4'(famc_spec_pkg::SYN_POSITION_DELTA_K), 5'(famc_spec_pkg::SYN_POSITION_DELTA_UCOFF),
        CW'(famc_spec_pkg::CTX_IMESH_POSITION_PREFIX + 2 * 32'(axis)),
        CW'(famc_spec_pkg::CTX_IMESH_POSITION_PREFIX + 2 * 32'(axis) + 1), 1'b1);
  endfunction
  // The start of corner<corner>_delta[t]: sUEG1 on triangle_prefix[corner][0..1].
  function automatic logic [famc_pkg::ELEM_W-1:0] corner_elem(input logic [1:0] corner);
    corner_elem = famc_pkg::elem_uegk(4'(famc_spec_pkg::SYN_CORNER0_DELTA_K), 5'(famc_spec_pkg::SYN_CORNER0_DELTA_UCOFF),
        CW'(famc_spec_pkg::CTX_IMESH_TRIANGLE_PREFIX + 2 * 32'(corner)),
        CW'(famc_spec_pkg::CTX_IMESH_TRIANGLE_PREFIX + 2 * 32'(corner) + 1), 1'b1);
  endfunction

  assign grid_max = (32'd1 << grid_bits_i) - 32'd1;
  // The state's own bin (a separate block: it must not depend on the bin it asks for).
  assign op_o = state_i == famc_pkg::IM_VERTEX_ORDER_PRESENT ? famc_pkg::ENGINE_BYPASS : famc_pkg::ENGINE_IDLE;

  always_comb begin
    vertex_d = vertex_q;
    axis_d = axis_q;
    position_x_d = position_x_q;
    position_y_d = position_y_q;
    position_z_d = position_z_q;
    triangle_d = triangle_q;
    corner0_delta_d = corner0_delta_q;
    corner1_delta_d = corner1_delta_q;
    prev_corner0_d = prev_corner0_q;
    seen_we = 1'b0;
    seen_waddr = vertex_q[VW-1:0];
    seen_wdata = 1'b0;
    state_valid_o = 1'b0;
    state_o = state_i;
    emit_o = 1'b0;
    token_o = '0;
    fail_o = 1'b0;
    fail_error_o = famc_spec_pkg::ERR_OK;
    start_o = 1'b0;
    start_elem_o = '0;
    position_sum = '0;
    position_prev = '0;
    corner0 = '0;
    corner1 = '0;
    corner2 = '0;

    unique case (state_i)
      famc_pkg::IM_VERTEX_ORDER_PRESENT: begin
        emit_o = 1'b1;
        token_o = famc_pkg::token(famc_spec_pkg::TK_ORDER, '0, '0, 32'(bin_i), '0, '0, '0);
        vertex_d = '0;
        state_valid_o = 1'b1;
        if (bin_i) begin
          state_o = famc_pkg::IM_SEEN_CLEAR;
        end else begin
          axis_d = '0;
          position_x_d = '0;
          position_y_d = '0;
          position_z_d = '0;
          start_o = 1'b1;
          start_elem_o = position_elem(2'd0);
          state_o = famc_pkg::IM_POSITION_DELTA;
        end
      end
      famc_pkg::IM_SEEN_CLEAR: begin  // one entry of the map per cycle
        seen_we = 1'b1;
        seen_waddr = vertex_q[VW-1:0];
        seen_wdata = 1'b0;
        vertex_d = vertex_q + 1'b1;
        if (vertex_d == num_vertices_i) begin
          vertex_d = '0;
          start_o = 1'b1;
          start_elem_o = famc_pkg::elem_fl(vertex_bits_i, 1'b1, '0);
          state_valid_o = 1'b1;
          state_o = famc_pkg::IM_CODED_TO_ORIGINAL;
        end
      end
      famc_pkg::IM_CODED_TO_ORIGINAL: if (run_i) begin
        if (32'(value_i) >= 32'(num_vertices_i) || seen_rdata) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_VERTEX_ORDER;
        end else begin
          seen_we = 1'b1;
          seen_waddr = value_i[VW-1:0];
          seen_wdata = 1'b1;
          emit_o = 1'b1;
          token_o = famc_pkg::token(famc_spec_pkg::TK_PERM, '0, famc_pkg::TK_IDX_W'(vertex_q), value_i, '0, '0, '0);
          vertex_d = vertex_q + 1'b1;
          start_o = 1'b1;
          if (vertex_d == num_vertices_i) begin
            vertex_d = '0;
            axis_d = '0;
            position_x_d = '0;
            position_y_d = '0;
            position_z_d = '0;
            start_elem_o = position_elem(2'd0);
            state_valid_o = 1'b1;
            state_o = famc_pkg::IM_POSITION_DELTA;
          end else begin
            start_elem_o = famc_pkg::elem_fl(vertex_bits_i, 1'b1, '0);
          end
        end
      end
      famc_pkg::IM_POSITION_DELTA: if (run_i) begin
        unique case (axis_q)
          2'd0: position_prev = position_x_q;
          2'd1: position_prev = position_y_q;
          default: position_prev = position_z_q;
        endcase
        position_sum = $signed({19'd0, position_prev}) + 35'(value_i);
        if (position_sum < 0 || position_sum > $signed({3'd0, grid_max})) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_POSITION_RANGE;
        end else begin
          unique case (axis_q)
            2'd0: position_x_d = position_sum[famc_pkg::POS_W-1:0];
            2'd1: position_y_d = position_sum[famc_pkg::POS_W-1:0];
            default: position_z_d = position_sum[famc_pkg::POS_W-1:0];
          endcase
          if (axis_q == 2'd2) begin
            emit_o = 1'b1;
            token_o = famc_pkg::token(famc_spec_pkg::TK_X0, '0, famc_pkg::TK_IDX_W'(vertex_q), 32'(position_x_d), 32'(position_y_d),
                                      32'(position_z_d), '0);
            axis_d = '0;
            vertex_d = vertex_q + 1'b1;
            if (vertex_d == num_vertices_i) begin
              triangle_d = '0;
              state_valid_o = 1'b1;
              if (num_triangles_i == '0) begin
                state_o = famc_pkg::SEC_END_OF_SECTION;
              end else begin
                prev_corner0_d = '0;
                start_o = 1'b1;
                start_elem_o = corner_elem(2'd0);
                state_o = famc_pkg::IM_CORNER_DELTA;
              end
            end else begin
              start_o = 1'b1;
              start_elem_o = position_elem(2'd0);
            end
          end else begin
            axis_d = axis_q + 2'd1;
            start_o = 1'b1;
            start_elem_o = position_elem(axis_d);
          end
        end
      end
      famc_pkg::IM_CORNER_DELTA: if (run_i) begin
        if (axis_q < 2'd2) begin
          if (axis_q == 2'd0) corner0_delta_d = value_i;
          else corner1_delta_d = value_i;
          axis_d = axis_q + 2'd1;
          start_o = 1'b1;
          start_elem_o = corner_elem(axis_d);
        end else begin
          // idx0 = prev0 + corner0_delta, idx1 = idx0 + corner1_delta, idx2 = idx0 + corner2_delta
          corner0 = $signed(36'(prev_corner0_q)) + 36'(corner0_delta_q);
          corner1 = corner0 + 36'(corner1_delta_q);
          corner2 = corner0 + 36'(value_i);
          if (corner0 < 0 || corner0 >= $signed(36'(num_vertices_i)) || corner1 < 0 ||
              corner1 >= $signed(36'(num_vertices_i)) || corner2 < 0 || corner2 >= $signed(36'(num_vertices_i))) begin
            fail_o = 1'b1;
            fail_error_o = famc_spec_pkg::ERR_TRIANGLE_INDEX;
          end else begin
            emit_o = 1'b1;
            token_o = famc_pkg::token(famc_spec_pkg::TK_TRI, '0, famc_pkg::TK_IDX_W'(triangle_q), 32'(corner0), 32'(corner1),
                                      32'(corner2), '0);
            prev_corner0_d = corner0[VW-1:0];
            axis_d = '0;
            triangle_d = triangle_q + 1'b1;
            if (triangle_d == num_triangles_i) begin
              state_valid_o = 1'b1;
              state_o = famc_pkg::SEC_END_OF_SECTION;
            end else begin
              start_o = 1'b1;
              start_elem_o = corner_elem(2'd0);
            end
          end
        end
      end
      default: ;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      vertex_q <= '0;
      axis_q <= '0;
      position_x_q <= '0;
      position_y_q <= '0;
      position_z_q <= '0;
      triangle_q <= '0;
      corner0_delta_q <= '0;
      corner1_delta_q <= '0;
      prev_corner0_q <= '0;
    end else if (commit_i) begin
      vertex_q <= vertex_d;
      axis_q <= axis_d;
      position_x_q <= position_x_d;
      position_y_q <= position_y_d;
      position_z_q <= position_z_d;
      triangle_q <= triangle_d;
      corner0_delta_q <= corner0_delta_d;
      corner1_delta_q <= corner1_delta_d;
      prev_corner0_q <= prev_corner0_d;
    end
  end
endmodule

`default_nettype wire
