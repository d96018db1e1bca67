// famc_stream_header: the 40-byte stream header (docs/bitstream.md, "Stream header"), one byte per
// parser step (HDR_BYTE). The magic is checked byte by byte as it arrives; the other fields once all
// 40 bytes are in, in the order of the specification (version, entropy_coder, reserved bits, G, Qw,
// b, S, V, T, F), then the hardware profile (hw_limit). Then the header goes down the chain as a
// stream_hdr token and the I mesh section opens.
`default_nettype none

module famc_stream_header #(
  parameter int unsigned LEVEL = famc_pkg::RTL_LEVEL  // the hardware level (spec/profile.def): V and T
) (
  input  wire logic                                 clk_i,
  input  wire logic                                 rst_ni,
  input  wire famc_pkg::parser_state_e              state_i,
  input  wire logic                                 commit_i,
  input  wire logic                                 restart_i,  // the stream ended: the next begins
  // a raw byte of the stream
  output logic                                      raw_o,
  input  wire logic                                 raw_eos_i,
  input  wire logic [7:0]                           raw_byte_i,
  // this step
  output logic                                      state_valid_o,
  output famc_pkg::parser_state_e                   state_o,
  output logic                                      emit_o,
  output logic      [famc_pkg::TOKEN_W-1:0]         token_o,
  output logic                                      fail_o,
  output logic      [famc_spec_pkg::ERROR_W-1:0]    fail_error_o,
  output logic                                      stream_start_o,  // the first byte: a new stream
  output logic                                      open_imesh_o,    // the header is valid
  // the header's fields
  output logic      [famc_pkg::GRID_BITS_W-1:0]     grid_bits_o,     // G
  output logic      [famc_pkg::WEIGHT_BITS_W-1:0]   weight_bits_o,   // Qw
  output logic      [famc_pkg::F_SHIFT_W-1:0]       f_shift_o,       // b
  output logic      [famc_pkg::SEGMENT_FRAMES_W-1:0] segment_frames_o,  // S
  output logic      [famc_pkg::vertex_count_w(LEVEL)-1:0] num_vertices_o,    // V
  output logic      [famc_pkg::triangle_count_w(LEVEL)-1:0] num_triangles_o,  // T
  output logic      [famc_pkg::FRAME_W-1:0]         num_p_frames_o,    // F
  output logic      [famc_pkg::INDEX_BITS_W-1:0]    vertex_bits_o      // index_bits(V)
);
  logic [5:0] byte_index_q, byte_index_d;
  logic [7:0] version_q, version_d, coder_q, coder_d, reserved_q, reserved_d;
  logic [7:0] grid_bits_q, grid_bits_d, weight_bits_q, weight_bits_d, f_shift_q, f_shift_d;
  logic [7:0] segment_frames_q, segment_frames_d;
  logic [31:0] num_vertices_q, num_vertices_d, num_triangles_q, num_triangles_d, num_p_frames_q, num_p_frames_d;
  logic [famc_pkg::INDEX_BITS_W-1:0] vertex_bits_q, vertex_bits_d;
  logic [7:0] magic;
  logic header_ok;
  logic [famc_spec_pkg::ERROR_W-1:0] check_error;

  // The first byte of each field (spec/syntax.def, through famc_spec_pkg).
  localparam logic [5:0] MAGIC_BYTES = 6'(famc_spec_pkg::HDR_MAGIC_BYTES);
  localparam logic [5:0] VERSION_AT = 6'(famc_spec_pkg::HDR_VERSION_AT);
  localparam logic [5:0] CODER_AT = 6'(famc_spec_pkg::HDR_ENTROPY_CODER_AT);
  localparam logic [5:0] GRID_BITS_AT = 6'(famc_spec_pkg::HDR_GRID_BITS_AT);
  localparam logic [5:0] WEIGHT_BITS_AT = 6'(famc_spec_pkg::HDR_WEIGHT_BITS_AT);
  localparam logic [5:0] F_SHIFT_AT = 6'(famc_spec_pkg::HDR_F_SHIFT_AT);
  localparam logic [5:0] SEGMENT_FRAMES_AT = 6'(famc_spec_pkg::HDR_SEGMENT_FRAMES_AT);
  localparam logic [5:0] RESERVED_AT = 6'(famc_spec_pkg::HDR_RESERVED_ZERO_16BITS_AT);
  localparam logic [5:0] VERTICES_AT = 6'(famc_spec_pkg::HDR_NUM_VERTICES_AT);
  localparam logic [5:0] TRIANGLES_AT = 6'(famc_spec_pkg::HDR_NUM_TRIANGLES_AT);
  localparam logic [5:0] P_FRAMES_AT = 6'(famc_spec_pkg::HDR_NUM_P_FRAMES_AT);
  localparam logic [5:0] HEADER_BYTES = 6'(famc_spec_pkg::HDR_BYTES);
  initial begin
    if (famc_spec_pkg::HDR_VERSION_BYTES != 1 || famc_spec_pkg::HDR_ENTROPY_CODER_BYTES != 1 ||
        famc_spec_pkg::HDR_GRID_BITS_BYTES != 1 || famc_spec_pkg::HDR_WEIGHT_BITS_BYTES != 1 ||
        famc_spec_pkg::HDR_F_SHIFT_BYTES != 1 || famc_spec_pkg::HDR_SEGMENT_FRAMES_BYTES != 1 ||
        famc_spec_pkg::HDR_MAGIC_BYTES != 4 || famc_spec_pkg::HDR_RESERVED_ZERO_16BITS_BYTES != 2 ||
        famc_spec_pkg::HDR_NUM_VERTICES_BYTES != 4 || famc_spec_pkg::HDR_NUM_TRIANGLES_BYTES != 4 ||
        famc_spec_pkg::HDR_NUM_P_FRAMES_BYTES != 4)
      $fatal(1, "famc_stream_header: a field's length in famc_spec_pkg is not the one this module assembles");
  end

  always_comb begin
    unique case (byte_index_q[1:0])
      2'd0: magic = 8'h46;  // 'F'
      2'd1: magic = 8'h41;  // 'A'
      2'd2: magic = 8'h4d;  // 'M'
      default: magic = 8'h43;  // 'C'
    endcase
  end

  // The checks of a complete header, in the order of docs/bitstream.md. They are made in the step of
  // the last byte (of grid_step), which holds no checked field, so the registers already hold every checked value.
  always_comb begin
    check_error = famc_spec_pkg::ERR_OK;
    if (version_q != 8'(famc_pkg::BITSTREAM_VERSION)) check_error = famc_spec_pkg::ERR_VERSION;
    else if (coder_q > 8'd3) check_error = famc_spec_pkg::ERR_ENTROPY_CODER;
    else if (coder_q < 8'd2) check_error = famc_spec_pkg::ERR_HW_ENTROPY_CODER;  // nary, coder1: C model only
    else if (reserved_q != 8'd0) check_error = famc_spec_pkg::ERR_RESERVED_BITS;
    else if (grid_bits_q < 8'(famc_pkg::V1_MIN_GRID_BITS) || grid_bits_q > 8'(famc_pkg::V1_MAX_GRID_BITS))
      check_error = famc_spec_pkg::ERR_GRID_BITS;
    else if (weight_bits_q < 8'(famc_pkg::V1_MIN_WEIGHT_BITS) || weight_bits_q > 8'(famc_pkg::V1_MAX_WEIGHT_BITS))
      check_error = famc_spec_pkg::ERR_WEIGHT_BITS;
    else if (f_shift_q > 8'(famc_pkg::V1_MAX_F_SHIFT)) check_error = famc_spec_pkg::ERR_F_SHIFT;
    else if (segment_frames_q < 8'd1 || segment_frames_q > 8'(famc_pkg::V1_MAX_SEGMENT_FRAMES))
      check_error = famc_spec_pkg::ERR_SEGMENT_FRAMES;
    else if (num_vertices_q < 32'd1 || num_vertices_q > famc_pkg::V1_MAX_VERTICES) check_error = famc_spec_pkg::ERR_NUM_VERTICES;
    else if (num_triangles_q > famc_pkg::V1_MAX_TRIANGLES) check_error = famc_spec_pkg::ERR_NUM_TRIANGLES;
    else if (num_p_frames_q > famc_pkg::V1_MAX_FRAMES) check_error = famc_spec_pkg::ERR_NUM_P_FRAMES;
    else if (num_vertices_q > famc_pkg::level_max_vertices(LEVEL)) check_error = famc_spec_pkg::ERR_HW_NUM_VERTICES;
    else if (num_triangles_q > famc_pkg::level_max_triangles(LEVEL)) check_error = famc_spec_pkg::ERR_HW_NUM_TRIANGLES;
    header_ok = check_error == famc_spec_pkg::ERR_OK;
  end

  always_comb begin
    byte_index_d = byte_index_q;
    version_d = version_q;
    coder_d = coder_q;
    reserved_d = reserved_q;
    grid_bits_d = grid_bits_q;
    weight_bits_d = weight_bits_q;
    f_shift_d = f_shift_q;
    segment_frames_d = segment_frames_q;
    num_vertices_d = num_vertices_q;
    num_triangles_d = num_triangles_q;
    num_p_frames_d = num_p_frames_q;
    vertex_bits_d = vertex_bits_q;
    state_valid_o = 1'b0;
    state_o = state_i;
    emit_o = 1'b0;
    token_o = '0;
    fail_o = 1'b0;
    fail_error_o = famc_spec_pkg::ERR_OK;
    stream_start_o = 1'b0;
    open_imesh_o = 1'b0;

    if (state_i == famc_pkg::HDR_BYTE) begin
      if (raw_eos_i) begin
        fail_o = 1'b1;
        fail_error_o = byte_index_q < MAGIC_BYTES ? famc_spec_pkg::ERR_SHORT_MAGIC : famc_spec_pkg::ERR_HEADER_TRUNCATED;
      end else begin
        if (byte_index_q == 6'd0) begin
          num_vertices_d = '0;
          num_triangles_d = '0;
          num_p_frames_d = '0;
          reserved_d = '0;
          stream_start_o = 1'b1;
        end
        if (byte_index_q < MAGIC_BYTES) begin
          if (raw_byte_i != magic) begin
            fail_o = 1'b1;
            fail_error_o = famc_spec_pkg::ERR_BAD_MAGIC;
          end
        end else begin
          unique case (byte_index_q)
            VERSION_AT: version_d = raw_byte_i;
            CODER_AT: coder_d = raw_byte_i;
            GRID_BITS_AT: grid_bits_d = raw_byte_i;
            WEIGHT_BITS_AT: weight_bits_d = raw_byte_i;
            F_SHIFT_AT: f_shift_d = raw_byte_i;
            SEGMENT_FRAMES_AT: segment_frames_d = raw_byte_i;
            RESERVED_AT, RESERVED_AT + 6'd1: reserved_d = reserved_d | raw_byte_i;  // u16le
            // u32le fields, least significant byte first
            VERTICES_AT: num_vertices_d[7:0] = raw_byte_i;
            VERTICES_AT + 6'd1: num_vertices_d[15:8] = raw_byte_i;
            VERTICES_AT + 6'd2: num_vertices_d[23:16] = raw_byte_i;
            VERTICES_AT + 6'd3: num_vertices_d[31:24] = raw_byte_i;
            TRIANGLES_AT: num_triangles_d[7:0] = raw_byte_i;
            TRIANGLES_AT + 6'd1: num_triangles_d[15:8] = raw_byte_i;
            TRIANGLES_AT + 6'd2: num_triangles_d[23:16] = raw_byte_i;
            TRIANGLES_AT + 6'd3: num_triangles_d[31:24] = raw_byte_i;
            P_FRAMES_AT: num_p_frames_d[7:0] = raw_byte_i;
            P_FRAMES_AT + 6'd1: num_p_frames_d[15:8] = raw_byte_i;
            P_FRAMES_AT + 6'd2: num_p_frames_d[23:16] = raw_byte_i;
            P_FRAMES_AT + 6'd3: num_p_frames_d[31:24] = raw_byte_i;
            default: ;  // the bounding box and grid step: the grid's float mapping, not used by the decoding process
          endcase
        end
        byte_index_d = byte_index_q + 6'd1;
        if (!fail_o && byte_index_d == HEADER_BYTES) begin
          if (!header_ok) begin
            fail_o = 1'b1;
            fail_error_o = check_error;
          end else begin
            vertex_bits_d = famc_pkg::index_bits(famc_pkg::INDEX_ARG_W'(num_vertices_d));
            emit_o = 1'b1;
            token_o = famc_pkg::token(famc_spec_pkg::TK_STREAM_HDR, grid_bits_d, famc_pkg::TK_IDX_W'(num_vertices_d), 32'(weight_bits_d),
                            32'(f_shift_d), num_p_frames_d, num_triangles_d);
            open_imesh_o = 1'b1;
            state_valid_o = 1'b1;
            state_o = famc_pkg::SEC_BYTE_COUNT;
          end
        end
      end
    end
    if (restart_i) byte_index_d = '0;
  end

  // (a separate assignment: the raw read must not depend on its own result)
  assign raw_o = state_i == famc_pkg::HDR_BYTE;
  assign grid_bits_o = grid_bits_q[famc_pkg::GRID_BITS_W-1:0];
  assign weight_bits_o = weight_bits_q[famc_pkg::WEIGHT_BITS_W-1:0];
  assign f_shift_o = f_shift_q[famc_pkg::F_SHIFT_W-1:0];
  assign segment_frames_o = segment_frames_q[famc_pkg::SEGMENT_FRAMES_W-1:0];
  assign num_vertices_o = num_vertices_q[famc_pkg::vertex_count_w(LEVEL)-1:0];
  assign num_triangles_o = num_triangles_q[famc_pkg::triangle_count_w(LEVEL)-1:0];
  assign num_p_frames_o = num_p_frames_q[famc_pkg::FRAME_W-1:0];
  assign vertex_bits_o = vertex_bits_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      byte_index_q <= '0;
      version_q <= '0;
      coder_q <= '0;
      reserved_q <= '0;
      grid_bits_q <= '0;
      weight_bits_q <= '0;
      f_shift_q <= '0;
      segment_frames_q <= '0;
      num_vertices_q <= '0;
      num_triangles_q <= '0;
      num_p_frames_q <= '0;
      vertex_bits_q <= '0;
    end else if (commit_i) begin
      byte_index_q <= byte_index_d;
      version_q <= version_d;
      coder_q <= coder_d;
      reserved_q <= reserved_d;
      grid_bits_q <= grid_bits_d;
      weight_bits_q <= weight_bits_d;
      f_shift_q <= f_shift_d;
      segment_frames_q <= segment_frames_d;
      num_vertices_q <= num_vertices_d;
      num_triangles_q <= num_triangles_d;
      num_p_frames_q <= num_p_frames_d;
      vertex_bits_q <= vertex_bits_d;
    end
  end
endmodule

`default_nettype wire
