// famc_syntax_probe: the syntax element the parser completes in this step, for the testbench's syntax
// dump (bound into famc_parser; not part of the design). Its id (spec/syntax.def), subscripts and value
// come from the state and the section modules' registers (read through the parser's instances); the
// testbench adds the bit position from the bins (StageEvents, rtl_sim/tb/famc_rtl_decoder_impl.h):
//   mark 0: the position after the bins of the step that started the element (elem_start: a multi-bin
//           element's bins begin in the next step);
//   mark 1: the position before this step's bin (an element of one bin, the state's own);
//   mark 2: a raw field of field_bytes bytes ending with this step's byte (its first byte's offset);
//   mark 3: the weight list's start (list_start: the step of the list's first bin; the weights are one
//           bit-plane coded list, every one reported at its start, as the golden decoder reports them).
// In the fast configurations abs_level_minus1 and coeff_sign_flag are one element (famc_pkg::elem_level):
// sign_valid then reports the sign too, at the position before the element's last bin.
// Three subscripts the design has no register for are counted here: the (symbol, run) pair of the
// partition, the segment, and the raw bytes of the header's fields that only pass through it (the
// bounding box and grid step; every raw field is taken from the bytes read, for one rule).
`default_nettype none

module famc_syntax_probe (
  input  wire logic                     clk_i,
  input  wire logic                     rst_ni,
  input  wire logic                     commit_i,
  input  wire famc_pkg::parser_state_e  state_i,
  input  wire famc_pkg::section_e       section_i,
  input  wire logic                     run_i,         // a multi-bin element's value is used in this step
  input  wire logic                     bin_i,         // the state's own bin
  input  wire logic signed [31:0]       value_i,       // the multi-bin element's value
  input  wire logic                     raw_byte_i,    // a raw byte (header, byte count) read in this step
  input  wire logic [7:0]               byte_i,
  input  wire logic                     start_i,       // a multi-bin element starts after this step
  input  wire logic                     engine_started_i,
  input  wire logic                     level_sign_i   // abs_level_minus1 carries its sign
);
  logic elem_valid /* verilator public_flat_rd */;
  logic [7:0] elem_id /* verilator public_flat_rd */;
  logic [31:0] elem_idx0 /* verilator public_flat_rd */;  // -1: no such subscript
  logic [31:0] elem_idx1 /* verilator public_flat_rd */;
  logic [31:0] elem_idx2 /* verilator public_flat_rd */;
  logic [31:0] elem_value /* verilator public_flat_rd */;  // two's complement; raw fields unsigned
  logic [1:0] elem_mark /* verilator public_flat_rd */;
  logic [2:0] field_bytes /* verilator public_flat_rd */;
  logic sign_valid /* verilator public_flat_rd */;
  logic sign_value /* verilator public_flat_rd */;
  logic elem_start /* verilator public_flat_rd */;
  logic list_start /* verilator public_flat_rd */;
  logic started /* verilator public_flat_rd */;           // the engine's start ended in this step
  logic [1:0] section /* verilator public_flat_rd */;      // famc::SectionKind
  logic [15:0] segment /* verilator public_flat_rd */;

  localparam logic [31:0] NONE = '1;
  logic [23:0] bytes_q;     // the last three raw bytes, the latest at the top
  logic [31:0] field;       // the last four raw bytes with this step's, little-endian
  logic [15:0] segments_q;  // segment byte counts read in this stream
  logic [31:0] pair_q;      // partition pairs decoded
  logic [31:0] row, coeff_at, level_abs;
  logic [11:0] hdr;
  logic multi, single;

  // A header field that ends at byte `at`: {1, bytes, id}.
  function automatic logic [11:0] header_field(input logic [5:0] at);
    header_field = '0;
    unique case (32'(at))
      famc_spec_pkg::HDR_MAGIC_AT + famc_spec_pkg::HDR_MAGIC_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_MAGIC_BYTES), famc_spec_pkg::SYN_MAGIC};
      famc_spec_pkg::HDR_VERSION_AT + famc_spec_pkg::HDR_VERSION_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_VERSION_BYTES), famc_spec_pkg::SYN_VERSION};
      famc_spec_pkg::HDR_ENTROPY_CODER_AT + famc_spec_pkg::HDR_ENTROPY_CODER_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_ENTROPY_CODER_BYTES), famc_spec_pkg::SYN_ENTROPY_CODER};
      famc_spec_pkg::HDR_GRID_BITS_AT + famc_spec_pkg::HDR_GRID_BITS_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_GRID_BITS_BYTES), famc_spec_pkg::SYN_GRID_BITS};
      famc_spec_pkg::HDR_WEIGHT_BITS_AT + famc_spec_pkg::HDR_WEIGHT_BITS_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_WEIGHT_BITS_BYTES), famc_spec_pkg::SYN_WEIGHT_BITS};
      famc_spec_pkg::HDR_F_SHIFT_AT + famc_spec_pkg::HDR_F_SHIFT_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_F_SHIFT_BYTES), famc_spec_pkg::SYN_F_SHIFT};
      famc_spec_pkg::HDR_SEGMENT_FRAMES_AT + famc_spec_pkg::HDR_SEGMENT_FRAMES_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_SEGMENT_FRAMES_BYTES), famc_spec_pkg::SYN_SEGMENT_FRAMES};
      famc_spec_pkg::HDR_RESERVED_ZERO_16BITS_AT + famc_spec_pkg::HDR_RESERVED_ZERO_16BITS_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_RESERVED_ZERO_16BITS_BYTES), famc_spec_pkg::SYN_RESERVED_ZERO_16BITS};
      famc_spec_pkg::HDR_NUM_VERTICES_AT + famc_spec_pkg::HDR_NUM_VERTICES_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_NUM_VERTICES_BYTES), famc_spec_pkg::SYN_NUM_VERTICES};
      famc_spec_pkg::HDR_NUM_TRIANGLES_AT + famc_spec_pkg::HDR_NUM_TRIANGLES_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_NUM_TRIANGLES_BYTES), famc_spec_pkg::SYN_NUM_TRIANGLES};
      famc_spec_pkg::HDR_NUM_P_FRAMES_AT + famc_spec_pkg::HDR_NUM_P_FRAMES_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_NUM_P_FRAMES_BYTES), famc_spec_pkg::SYN_NUM_P_FRAMES};
      famc_spec_pkg::HDR_BBOX_MIN_X_AT + famc_spec_pkg::HDR_BBOX_MIN_X_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_BBOX_MIN_X_BYTES), famc_spec_pkg::SYN_BBOX_MIN_X};
      famc_spec_pkg::HDR_BBOX_MIN_Y_AT + famc_spec_pkg::HDR_BBOX_MIN_Y_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_BBOX_MIN_Y_BYTES), famc_spec_pkg::SYN_BBOX_MIN_Y};
      famc_spec_pkg::HDR_BBOX_MIN_Z_AT + famc_spec_pkg::HDR_BBOX_MIN_Z_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_BBOX_MIN_Z_BYTES), famc_spec_pkg::SYN_BBOX_MIN_Z};
      famc_spec_pkg::HDR_GRID_STEP_AT + famc_spec_pkg::HDR_GRID_STEP_BYTES - 1:
        header_field = {1'b1, 3'(famc_spec_pkg::HDR_GRID_STEP_BYTES), famc_spec_pkg::SYN_GRID_STEP};
      default: ;
    endcase
  endfunction

  always_comb begin
    field = {byte_i, bytes_q};
    hdr = header_field(famc_parser.u_stream_header.byte_index_q);
    multi = commit_i && famc_pkg::state_multi_bin(state_i) && run_i;
    single = commit_i;
    // the DCT row: r = param K + cluster for M, the coded vertex for R; k of the level in reverse scan order
    row = famc_parser.u_dct_row.array_q == 2'd0
              ? 32'(famc_parser.u_dct_row.param_q) * 32'(famc_parser.num_clusters) + 32'(famc_parser.u_dct_row.cluster_q)
              : 32'(famc_parser.u_dct_row.vertex_q);
    coeff_at = 32'(famc_parser.u_dct_row.sig_pos_q[famc_parser.u_dct_row.level_index_q]);
    level_abs = value_i < 0 ? 32'(-value_i) : 32'(value_i);
    elem_valid = 1'b0;
    elem_id = '0;
    elem_idx0 = NONE;
    elem_idx1 = NONE;
    elem_idx2 = NONE;
    elem_value = 32'(value_i);
    elem_mark = 2'd0;
    field_bytes = '0;
    sign_valid = 1'b0;
    sign_value = 1'b0;

    unique case (state_i)
      famc_pkg::HDR_BYTE: begin
        field_bytes = hdr[10:8];
        elem_valid = commit_i && raw_byte_i && hdr[11];
        elem_id = hdr[7:0];
        elem_value = field >> (6'd8 * (6'd4 - 6'(field_bytes)));
        elem_mark = 2'd2;
      end
      famc_pkg::SEC_BYTE_COUNT: begin
        elem_valid = commit_i && raw_byte_i && famc_parser.u_section_framer.count_byte_q == 2'd3;
        unique case (section_i)
          famc_pkg::SECTION_IMESH:    elem_id = famc_spec_pkg::SYN_IMESH_SECTION_BYTES;
          famc_pkg::SECTION_SKINNING: elem_id = famc_spec_pkg::SYN_SKINNING_SECTION_BYTES;
          default: begin
            elem_id = famc_spec_pkg::SYN_SEGMENT_BYTES;
            elem_idx0 = 32'(segments_q);
          end
        endcase
        elem_value = field;
        elem_mark = 2'd2;
        field_bytes = 3'd4;
      end
      famc_pkg::SEC_END_OF_SECTION: begin
        elem_valid = single;
        elem_id = famc_spec_pkg::SYN_END_OF_SECTION;
        elem_value = 32'(bin_i);
        elem_mark = 2'd1;
      end
      famc_pkg::IM_VERTEX_ORDER_PRESENT: begin
        elem_valid = single;
        elem_id = famc_spec_pkg::SYN_VERTEX_ORDER_PRESENT;
        elem_value = 32'(bin_i);
        elem_mark = 2'd1;
      end
      famc_pkg::IM_CODED_TO_ORIGINAL: begin
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_CODED_TO_ORIGINAL;
        elem_idx0 = 32'(famc_parser.u_imesh_section.vertex_q);
      end
      famc_pkg::IM_POSITION_DELTA: begin
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_POSITION_DELTA;
        elem_idx0 = 32'(famc_parser.u_imesh_section.vertex_q);
        elem_idx1 = 32'(famc_parser.u_imesh_section.axis_q);
      end
      famc_pkg::IM_CORNER_DELTA: begin
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_CORNER0_DELTA + 8'(famc_parser.u_imesh_section.axis_q);
        elem_idx0 = 32'(famc_parser.u_imesh_section.triangle_q);
      end
      famc_pkg::SK_NUM_CLUSTERS_MINUS1: begin
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_NUM_CLUSTERS_MINUS1;
      end
      famc_pkg::SK_PARTITION_SYMBOL: begin
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_PARTITION_SYMBOL;
        elem_idx0 = pair_q;
      end
      famc_pkg::SK_PARTITION_RUN_MINUS1: begin
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_PARTITION_RUN_MINUS1;
        elem_idx0 = pair_q;
      end
      famc_pkg::SK_CLUSTER_CENTRE: begin
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_CLUSTER_CENTRE;
        elem_idx0 = 32'(famc_parser.u_skinning_section.cluster_q);
        elem_idx1 = 32'(famc_parser.u_skinning_section.axis_q);
      end
      famc_pkg::SK_NUM_NEIGHBOURS: begin
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_NUM_NEIGHBOURS;
        elem_idx0 = 32'(famc_parser.u_skinning_section.cluster_q);
      end
      famc_pkg::SK_NEIGHBOUR: begin
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_NEIGHBOUR;
        elem_idx0 = 32'(famc_parser.u_skinning_section.cluster_q);
        elem_idx1 = 32'(famc_parser.u_skinning_section.list_index_q);
      end
      famc_pkg::SK_ETA: begin  // a bin only when the vertex's cluster has neighbours
        elem_valid = single && famc_parser.u_skinning_section.num_clusters_q != famc_pkg::CLUSTER_COUNT_W'(1) &&
                     famc_parser.u_skinning_section.vertex_list_length != 4'd0;
        elem_id = famc_spec_pkg::SYN_ETA;
        elem_idx0 = 32'(famc_parser.u_skinning_section.vertex_q);
        elem_value = 32'(bin_i);
        elem_mark = 2'd1;
      end
      famc_pkg::SK_WEIGHT_CHECK: begin  // a weight word of the vertex (not its skin word)
        elem_valid = single && famc_parser.u_skinning_section.vertex_eta &&
                     famc_parser.u_skinning_section.list_index_q < famc_parser.u_skinning_section.vertex_list_length;
        elem_id = famc_spec_pkg::SYN_NEIGHBOUR_WEIGHT;
        elem_idx0 = 32'(famc_parser.u_skinning_section.vertex_q);
        elem_idx1 = 32'(famc_parser.u_skinning_section.list_index_q);
        elem_value = 32'(famc_parser.u_skinning_section.weights_rdata);
        elem_mark = 2'd3;
      end
      famc_pkg::SEG_N_FRAMES_MINUS1: begin
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_N_FRAMES_MINUS1;
      end
      famc_pkg::SEG_LOG2_DCT_LENGTH: begin
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_LOG2_DCT_LENGTH;
      end
      famc_pkg::SEG_STEP: begin  // step_d, step_b, step_residual
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_STEP_D + 8'(famc_parser.u_segment_header.step_index_q);
      end
      famc_pkg::SEG_LEVEL_K_MINUS1: begin
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_LEVEL_K_MINUS1;
        elem_idx0 = 32'(famc_parser.u_segment_header.coding_q);
      end
      famc_pkg::SEG_LEVEL_TWO_PREFIX_CTX: begin
        elem_valid = single;
        elem_id = famc_spec_pkg::SYN_LEVEL_TWO_PREFIX_CTX;
        elem_idx0 = 32'(famc_parser.u_segment_header.coding_q);
        elem_value = 32'(bin_i);
        elem_mark = 2'd1;
      end
      famc_pkg::ROW_SKIP_FLAG, famc_pkg::ROW_DIM_RES_SIGN, famc_pkg::ROW_CODED_BLOCK_FLAG: begin
        elem_valid = single;
        elem_id = state_i == famc_pkg::ROW_SKIP_FLAG ? famc_spec_pkg::SYN_SKIP_FLAG
                  : state_i == famc_pkg::ROW_DIM_RES_SIGN ? famc_spec_pkg::SYN_DIM_RES_SIGN
                                                          : famc_spec_pkg::SYN_CODED_BLOCK_FLAG;
        elem_idx0 = 32'(famc_parser.u_dct_row.array_q);
        elem_idx1 = row;
        elem_value = 32'(bin_i);
        elem_mark = 2'd1;
      end
      famc_pkg::ROW_P, famc_pkg::ROW_ABS_DIM_RES: begin
        elem_valid = multi;
        elem_id = state_i == famc_pkg::ROW_P ? famc_spec_pkg::SYN_P : famc_spec_pkg::SYN_ABS_DIM_RES;
        elem_idx0 = 32'(famc_parser.u_dct_row.array_q);
        elem_idx1 = row;
      end
      famc_pkg::ROW_SIGNIFICANT_COEFF_FLAG, famc_pkg::ROW_LAST_SIGNIFICANT_COEFF_FLAG: begin
        elem_valid = single;
        elem_id = state_i == famc_pkg::ROW_SIGNIFICANT_COEFF_FLAG ? famc_spec_pkg::SYN_SIGNIFICANT_COEFF_FLAG
                                                                  : famc_spec_pkg::SYN_LAST_SIGNIFICANT_COEFF_FLAG;
        elem_idx0 = 32'(famc_parser.u_dct_row.array_q);
        elem_idx1 = row;
        elem_idx2 = 32'(famc_parser.u_dct_row.coeff_q);
        elem_value = 32'(bin_i);
        elem_mark = 2'd1;
      end
      famc_pkg::ROW_ABS_LEVEL_MINUS1: begin  // with its sign: the signed level +-(abs_level_minus1 + 1)
        elem_valid = multi;
        elem_id = famc_spec_pkg::SYN_ABS_LEVEL_MINUS1;
        elem_idx0 = 32'(famc_parser.u_dct_row.array_q);
        elem_idx1 = row;
        elem_idx2 = coeff_at;
        elem_value = level_sign_i ? level_abs - 32'd1 : 32'(value_i);
        sign_valid = multi && level_sign_i;
        sign_value = value_i < 0;
      end
      famc_pkg::ROW_COEFF_SIGN_FLAG: begin
        elem_valid = single;
        elem_id = famc_spec_pkg::SYN_COEFF_SIGN_FLAG;
        elem_idx0 = 32'(famc_parser.u_dct_row.array_q);
        elem_idx1 = row;
        elem_idx2 = coeff_at;
        elem_value = 32'(bin_i);
        elem_mark = 2'd1;
      end
      default: ;
    endcase

    elem_start = commit_i && start_i;
    list_start = commit_i && state_i == famc_pkg::SK_NEIGHBOUR_WEIGHT &&
                 famc_parser.u_skinning_section.plane_q == famc_parser.weight_bits &&
                 famc_parser.u_skinning_section.weight_index_q == '0;
    started = engine_started_i;
    if (state_i == famc_pkg::HDR_BYTE) section = 2'd0;
    else unique case (section_i)
      famc_pkg::SECTION_IMESH:    section = 2'd1;
      famc_pkg::SECTION_SKINNING: section = 2'd2;
      default:                    section = 2'd3;
    endcase
    // a segment's byte count is read before the segment is counted
    segment = section == 2'd3 ? (state_i == famc_pkg::SEC_BYTE_COUNT ? segments_q : segments_q - 16'd1) : '0;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      bytes_q <= '0;
      segments_q <= '0;
      pair_q <= '0;
    end else if (commit_i) begin
      if (raw_byte_i) bytes_q <= field[31:8];
      if (state_i == famc_pkg::HDR_BYTE) segments_q <= '0;
      else if (elem_valid && elem_id == famc_spec_pkg::SYN_SEGMENT_BYTES) segments_q <= segments_q + 16'd1;
      if (state_i == famc_pkg::SK_NUM_CLUSTERS_MINUS1) pair_q <= '0;
      else if (elem_valid && state_i == famc_pkg::SK_PARTITION_RUN_MINUS1) pair_q <= pair_q + 32'd1;
    end
  end
endmodule

bind famc_parser famc_syntax_probe u_syntax_probe (
  .clk_i           (clk_i),
  .rst_ni          (rst_ni),
  .commit_i        (commit),
  .state_i         (state_q),
  .section_i       (section),
  .run_i           (run),
  .bin_i           (engine_bin),
  .value_i         (bin_value),
  .raw_byte_i      (raw_pop && !in_data_i[8]),
  .byte_i          (in_data_i[7:0]),
  .start_i         (start),
  .engine_started_i(commit && state_q == famc_pkg::SEC_ENGINE_INIT && engine_start_done),
  .level_sign_i    (bypass_bins_i != 2'd0)
);

`default_nettype wire
