// famc_section_framer: the CABAC segment framing of every section (docs/bitstream.md, "CABAC segment
// framing") and the stream's sequence of sections: the 32-bit byte count, the engine start (9 bits),
// the section's contexts initialised one per cycle, then, after the section's syntax, the
// terminating bin, the alignment bits and the exact byte count; after the last segment no byte may
// follow. It also ends the stream: the end token with the status, then the rest of the stream's
// input up to its end marker is discarded (STREAM_DRAIN) and the parser starts the next stream.
`default_nettype none

module famc_section_framer (
  input  wire logic                               clk_i,
  input  wire logic                               rst_ni,
  input  wire famc_pkg::parser_state_e            state_i,
  input  wire logic                               commit_i,
  // from the stream header
  input  wire logic                               stream_start_i,
  input  wire logic                               open_imesh_i,
  input  wire logic [famc_pkg::SEGMENT_FRAMES_W-1:0] segment_frames_i,  // S
  input  wire logic [famc_pkg::FRAME_W-1:0]       num_p_frames_i,    // F
  // the status so far (the end token carries it)
  input  wire logic [famc_spec_pkg::ERROR_W-1:0]  error_i,
  // raw bytes
  output logic                                    raw_o,
  input  wire logic                               raw_eos_i,
  input  wire logic [7:0]                         raw_byte_i,
  input  wire logic                               eos_seen_i,
  // the engine
  output famc_pkg::engine_op_e                    op_o,
  input  wire logic                               bin_i,
  input  wire logic                               start_done_i,
  input  wire logic                               start_bad_i,
  input  wire logic                               align_nonzero_i,
  input  wire logic                               section_byte_i,   // the engine took a byte of the section
  output logic                                    section_room_o,   // bytes of the byte count left
  // context initialisation
  output logic                                    ctx_we_o,
  output logic      [famc_pkg::CTX_IDX_W-1:0]     ctx_waddr_o,
  // this step
  output logic                                    state_valid_o,
  output famc_pkg::parser_state_e                 state_o,
  output logic                                    emit_o,
  output logic      [famc_pkg::TOKEN_W-1:0]       token_o,
  output logic                                    fail_o,
  output logic      [famc_spec_pkg::ERROR_W-1:0]  fail_error_o,
  output logic                                    start_o,          // the section's first element
  output logic      [famc_pkg::ELEM_W-1:0]        start_elem_o,
  output logic                                    finished_o,       // the stream is over
  // where the stream is
  output famc_pkg::section_e                      section_o,
  output logic      [famc_pkg::FRAMES_DONE_W-1:0] frames_done_o     // P frames of the segments before this one
);
  // A section's byte count (spec/syntax.def: imesh_section_bytes, skinning_section_bytes and
  // segment_bytes are alike), read one raw byte per step, the least significant first.
  localparam int unsigned COUNT_W = famc_spec_pkg::SYN_SEGMENT_BYTES_BITS;
  localparam int unsigned COUNT_BYTES = COUNT_W / 8;
  localparam int unsigned BYTE_IDX_W = $clog2(COUNT_BYTES);
  localparam int unsigned FW = famc_pkg::FRAMES_DONE_W;
  famc_pkg::section_e section_q, section_d;
  logic [BYTE_IDX_W-1:0] count_byte_q, count_byte_d;
  logic [COUNT_W-1:0] byte_count_q, byte_count_d, bytes_read_q, bytes_read_d;
  logic [famc_pkg::CTX_IDX_W-1:0] ctx_index_q, ctx_index_d, ctx_count_q, ctx_count_d;
  logic [FW-1:0] frames_done_q, frames_done_d;
  logic [famc_spec_pkg::ERROR_W-1:0] truncated_error;

  always_comb begin
    unique case (section_q)
      famc_pkg::SECTION_IMESH:    truncated_error = famc_spec_pkg::ERR_IMESH_TRUNCATED;
      famc_pkg::SECTION_SKINNING: truncated_error = famc_spec_pkg::ERR_SKINNING_TRUNCATED;
      default:                    truncated_error = famc_spec_pkg::ERR_SEGMENT_TRUNCATED;
    endcase
  end

  always_comb begin
    section_d = section_q;
    count_byte_d = count_byte_q;
    byte_count_d = byte_count_q;
    bytes_read_d = bytes_read_q;
    ctx_index_d = ctx_index_q;
    ctx_count_d = ctx_count_q;
    frames_done_d = frames_done_q;
    ctx_we_o = 1'b0;
    ctx_waddr_o = ctx_index_q;
    state_valid_o = 1'b0;
    state_o = state_i;
    emit_o = 1'b0;
    token_o = '0;
    fail_o = 1'b0;
    fail_error_o = famc_spec_pkg::ERR_OK;
    start_o = 1'b0;
    start_elem_o = '0;

    // Every byte the engine takes in a section's syntax counts against its byte count.
    if (section_byte_i) bytes_read_d = bytes_read_q + 1'b1;

    unique case (state_i)
      famc_pkg::SEC_BYTE_COUNT: begin  // little-endian, least significant byte first
        if (raw_eos_i) begin
          fail_o = 1'b1;
          fail_error_o = truncated_error;
        end else begin
          byte_count_d[8 * count_byte_q +: 8] = raw_byte_i;
          count_byte_d = count_byte_q + 1'b1;
          if (count_byte_q == BYTE_IDX_W'(COUNT_BYTES - 1)) begin
            bytes_read_d = '0;
            state_valid_o = 1'b1;
            state_o = famc_pkg::SEC_ENGINE_INIT;
          end
        end
      end
      famc_pkg::SEC_ENGINE_INIT: begin  // codIRange = 510, codIOffset = the first 9 bits
        if (start_done_i) begin
          if (start_bad_i) begin
            fail_o = 1'b1;
            fail_error_o = famc_spec_pkg::ERR_INIT_OFFSET;
          end
          ctx_index_d = '0;
          unique case (section_q)
            famc_pkg::SECTION_IMESH:    ctx_count_d = famc_pkg::CTX_IDX_W'(famc_spec_pkg::CTX_SET_IMESH_COUNT);
            famc_pkg::SECTION_SKINNING: ctx_count_d = famc_pkg::CTX_IDX_W'(famc_spec_pkg::CTX_SET_SKINNING_COUNT);
            default:  // MotionCtx, then ResidualCtx
              ctx_count_d = famc_pkg::CTX_IDX_W'(famc_spec_pkg::CTX_SET_MOTION_COUNT + famc_spec_pkg::CTX_SET_RESIDUAL_COUNT);
          endcase
          state_valid_o = 1'b1;
          state_o = famc_pkg::SEC_CTX_INIT;
        end
      end
      famc_pkg::SEC_CTX_INIT: begin  // preCtxState 64: pStateIdx 0, valMPS 1
        ctx_we_o = 1'b1;
        ctx_index_d = ctx_index_q + 1'b1;
        if (ctx_index_d == ctx_count_q) begin
          state_valid_o = 1'b1;
          unique case (section_q)
            famc_pkg::SECTION_IMESH: state_o = famc_pkg::IM_VERTEX_ORDER_PRESENT;
            famc_pkg::SECTION_SKINNING: begin
              start_o = 1'b1;
              start_elem_o = famc_pkg::elem_fl(5'(famc_spec_pkg::SYN_NUM_CLUSTERS_MINUS1_BITS), 1'b1, '0);
              state_o = famc_pkg::SK_NUM_CLUSTERS_MINUS1;
            end
            default: begin
              start_o = 1'b1;
              start_elem_o = famc_pkg::elem_fl(5'(famc_spec_pkg::SYN_N_FRAMES_MINUS1_BITS), 1'b1, '0);
              state_o = famc_pkg::SEG_N_FRAMES_MINUS1;
            end
          endcase
        end
      end
      famc_pkg::SEC_END_OF_SECTION: begin  // must be 1
        if (!bin_i) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_TERMINATE;
        end
        state_valid_o = 1'b1;
        state_o = famc_pkg::SEC_ALIGNMENT_ZERO_BITS;
      end
      famc_pkg::SEC_ALIGNMENT_ZERO_BITS: begin  // the rest of the byte; no byte is read
        if (align_nonzero_i) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_ALIGNMENT;
        end
        state_valid_o = 1'b1;
        state_o = famc_pkg::SEC_BYTE_COUNT_CHECK;
      end
      famc_pkg::SEC_BYTE_COUNT_CHECK: begin
        if (bytes_read_q != byte_count_q) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_BYTE_COUNT;
        end else begin
          state_valid_o = 1'b1;
          if (section_q == famc_pkg::SECTION_IMESH) begin
            section_d = famc_pkg::SECTION_SKINNING;
            state_o = famc_pkg::SEC_BYTE_COUNT;
          end else begin
            if (section_q == famc_pkg::SECTION_SEGMENT) frames_done_d = frames_done_q + FW'(segment_frames_i);
            if (frames_done_d < FW'(num_p_frames_i)) begin
              section_d = famc_pkg::SECTION_SEGMENT;
              state_o = famc_pkg::SEC_BYTE_COUNT;
            end else begin
              state_o = famc_pkg::STREAM_TRAILING_BYTES;
            end
          end
          count_byte_d = '0;
          byte_count_d = '0;
        end
      end
      famc_pkg::STREAM_TRAILING_BYTES: begin  // only the end marker may follow
        if (!raw_eos_i) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_TRAILING_BYTES;
        end
        state_valid_o = 1'b1;
        state_o = famc_pkg::STREAM_END;
      end
      famc_pkg::STREAM_END: begin
        emit_o = 1'b1;
        token_o = famc_pkg::token(famc_spec_pkg::TK_END, 8'(famc_spec_pkg::error_status(error_i)), '0,
                                  32'(error_i), 32'(famc_spec_pkg::PROC_PARSER), '0, '0);
        state_valid_o = 1'b1;
        state_o = famc_pkg::STREAM_DRAIN;
      end
      default: ;
    endcase

    if (open_imesh_i) begin
      section_d = famc_pkg::SECTION_IMESH;
      count_byte_d = '0;
      byte_count_d = '0;
    end
    if (stream_start_i) frames_done_d = '0;
  end

  // The engine's operation of each state (a separate block: it must not depend on the engine's
  // results). The bit cache is emptied when a byte count has been read and when the stream ends.
  always_comb begin
    unique case (state_i)
      famc_pkg::SEC_BYTE_COUNT:          op_o = count_byte_q == BYTE_IDX_W'(COUNT_BYTES - 1) ? famc_pkg::ENGINE_CLEAR : famc_pkg::ENGINE_IDLE;
      famc_pkg::SEC_ENGINE_INIT:         op_o = famc_pkg::ENGINE_START;
      famc_pkg::SEC_END_OF_SECTION:      op_o = famc_pkg::ENGINE_TERMINATE;
      famc_pkg::SEC_ALIGNMENT_ZERO_BITS: op_o = famc_pkg::ENGINE_ALIGN;
      famc_pkg::STREAM_DRAIN:            op_o = famc_pkg::ENGINE_CLEAR;
      default:                           op_o = famc_pkg::ENGINE_IDLE;
    endcase
  end

  // The raw reads, and the end of the stream: the rest of its input is discarded up to its end
  // marker (separate assignments: they must not depend on the step's other results).
  assign raw_o = state_i == famc_pkg::SEC_BYTE_COUNT || state_i == famc_pkg::STREAM_TRAILING_BYTES ||
                 (state_i == famc_pkg::STREAM_DRAIN && !eos_seen_i);
  assign finished_o = state_i == famc_pkg::STREAM_DRAIN && (eos_seen_i || raw_eos_i);

  assign section_room_o = bytes_read_q < byte_count_q;
  assign section_o = section_q;
  assign frames_done_o = frames_done_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      section_q <= famc_pkg::SECTION_IMESH;
      count_byte_q <= '0;
      byte_count_q <= '0;
      bytes_read_q <= '0;
      ctx_index_q <= '0;
      ctx_count_q <= '0;
      frames_done_q <= '0;
    end else if (commit_i) begin
      section_q <= section_d;
      count_byte_q <= count_byte_d;
      byte_count_q <= byte_count_d;
      bytes_read_q <= bytes_read_d;
      ctx_index_q <= ctx_index_d;
      ctx_count_q <= ctx_count_d;
      frames_done_q <= frames_done_d;
    end
  end
endmodule

`default_nettype wire
