// famc_axi_rd_stream: a sequential read stream of 64-bit words from the external memory
// (docs/memory.md): started at a word address with a word count, it issues INCR bursts (at most 16
// beats, never across a 16-beat-aligned boundary) whenever its word buffer has room for the whole
// burst, so that the R channel never waits for it, and hands the words in order to its user, up to
// PEEK of them visible at once. A restart drops what is buffered and the beats still in flight.
`default_nettype none

module famc_axi_rd_stream #(
  parameter int unsigned DATA_W = 64,       // the bus: 64 or 128 bits
  parameter int unsigned FIFO_WORDS = 64,   // the word buffer (a power of two, at least 16 beats)
  parameter int unsigned PEEK = 1,          // words the user sees at once (1 .. 4)
  parameter int unsigned COUNT_W = 24       // width of a stream's word count
) (
  input  wire logic                           clk_i,
  input  wire logic                           rst_ni,
  // the user
  input  wire logic                           start_i,        // begin a stream (drops the last one's words)
  input  wire logic [31:0]                    start_addr_i,   // byte offset in the window, beat aligned
  input  wire logic [COUNT_W-1:0]             start_words_i,
  output logic      [$clog2(FIFO_WORDS+1)-1:0] avail_o,       // words buffered
  output logic      [PEEK*64-1:0]             peek_o,         // the next PEEK words (word 0 in bits 63:0)
  input  wire logic [$clog2(PEEK+1)-1:0]      pop_i,          // words taken this cycle (<= avail_o)
  output logic                                idle_o,         // every word requested has arrived
  // the read address request (famc_axi_port) and the beats that return for it
  output logic                                ar_valid_o,
  input  wire logic                           ar_ready_i,
  output logic      [31:0]                    ar_addr_o,
  output logic      [7:0]                     ar_len_o,
  input  wire logic                           r_valid_i,
  input  wire logic [DATA_W-1:0]              r_data_i
);
  localparam int unsigned WPB = DATA_W / 64;            // words per beat
  localparam int unsigned BEAT_BYTES = DATA_W / 8;
  localparam int unsigned MAX_BEATS = 16;
  localparam int unsigned PW = $clog2(FIFO_WORDS);
  localparam int unsigned CNTW = $clog2(FIFO_WORDS + 1);

  logic [63:0] buf_q [FIFO_WORDS];
  logic [PW-1:0] rd_ptr_q, rd_ptr_d, wr_ptr_q, wr_ptr_d;
  logic [CNTW-1:0] count_q, count_d;                    // words buffered
  logic [CNTW-1:0] inflight_q, inflight_d;              // words requested, not yet arrived
  logic [31:0] addr_q, addr_d;                          // the next burst's byte offset
  logic [COUNT_W-1:0] request_left_q, request_left_d;   // words not yet requested
  logic [COUNT_W-1:0] receive_left_q, receive_left_d;   // words not yet arrived
  logic [7:0] drop_q, drop_d;                           // beats of a dropped stream still to come
  logic [7:0] inflight_beats_q, inflight_beats_d;
  logic [4:0] burst_beats;
  logic [COUNT_W-1:0] burst_words, beats_left;
  logic [4:0] to_boundary;
  logic fire_ar, take_beat;
  logic [1:0] beat_words;

  // the next burst: up to 16 beats, up to the next 16-beat boundary, up to the stream's end
  always_comb begin
    to_boundary = 5'(MAX_BEATS) - 5'((addr_q / BEAT_BYTES) % MAX_BEATS);
    beats_left = (request_left_q + COUNT_W'(WPB - 1)) / COUNT_W'(WPB);
    burst_beats = to_boundary;
    if (beats_left < COUNT_W'(burst_beats)) burst_beats = 5'(beats_left);
    burst_words = COUNT_W'(burst_beats) * COUNT_W'(WPB);
    if (burst_words > request_left_q) burst_words = request_left_q;
  end

  assign ar_valid_o = request_left_q != '0 && !start_i &&
                      32'(count_q) + 32'(inflight_q) + 32'(burst_words) <= 32'(FIFO_WORDS);
  assign ar_addr_o = addr_q;
  assign ar_len_o = 8'(burst_beats) - 8'd1;
  assign fire_ar = ar_valid_o && ar_ready_i;
  assign take_beat = r_valid_i && drop_q == '0;
  assign beat_words = receive_left_q < COUNT_W'(WPB) ? 2'(receive_left_q) : 2'(WPB);

  always_comb begin
    rd_ptr_d = rd_ptr_q + PW'(pop_i);
    wr_ptr_d = wr_ptr_q;
    count_d = count_q - CNTW'(pop_i);
    inflight_d = inflight_q;
    inflight_beats_d = inflight_beats_q;
    addr_d = addr_q;
    request_left_d = request_left_q;
    receive_left_d = receive_left_q;
    drop_d = drop_q;
    if (r_valid_i) begin
      inflight_beats_d = inflight_beats_d - 8'd1;
      if (drop_q != '0) drop_d = drop_q - 8'd1;
    end
    if (take_beat) begin
      wr_ptr_d = wr_ptr_q + PW'(beat_words);
      count_d = count_d + CNTW'(beat_words);
      inflight_d = inflight_d - CNTW'(beat_words);
      receive_left_d = receive_left_q - COUNT_W'(beat_words);
    end
    if (fire_ar) begin
      addr_d = addr_q + 32'(burst_beats) * 32'(BEAT_BYTES);
      request_left_d = request_left_q - burst_words;
      inflight_d = inflight_d + CNTW'(burst_words);
      inflight_beats_d = inflight_beats_d + 8'(burst_beats);
    end
    if (start_i) begin  // the beats in flight are dropped as they arrive
      rd_ptr_d = '0;
      wr_ptr_d = '0;
      count_d = '0;
      inflight_d = '0;
      drop_d = inflight_beats_d;
      addr_d = start_addr_i;
      request_left_d = start_words_i;
      receive_left_d = start_words_i;
    end
  end

  assign avail_o = count_q;
  assign idle_o = request_left_q == '0 && inflight_beats_q == '0;
  for (genvar i = 0; i < PEEK; i++) begin : g_peek
    assign peek_o[64 * i +: 64] = buf_q[rd_ptr_q + PW'(i)];
  end

  always_ff @(posedge clk_i) begin
    if (take_beat) begin  // the beat's words only: past them may be the head of a full buffer
      for (int i = 0; i < WPB; i++)
        if (2'(i) < beat_words) buf_q[wr_ptr_q + PW'(i)] <= r_data_i[64 * i +: 64];
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rd_ptr_q <= '0;
      wr_ptr_q <= '0;
      count_q <= '0;
      inflight_q <= '0;
      inflight_beats_q <= '0;
      addr_q <= '0;
      request_left_q <= '0;
      receive_left_q <= '0;
      drop_q <= '0;
    end else begin
      rd_ptr_q <= rd_ptr_d;
      wr_ptr_q <= wr_ptr_d;
      count_q <= count_d;
      inflight_q <= inflight_d;
      inflight_beats_q <= inflight_beats_d;
      addr_q <= addr_d;
      request_left_q <= request_left_d;
      receive_left_q <= receive_left_d;
      drop_q <= drop_d;
    end
  end

`ifndef SYNTHESIS
  a_pop_avail: assert property (@(posedge clk_i) disable iff (!rst_ni) 32'(pop_i) <= 32'(count_q))
    else $error("famc_axi_rd_stream: more words taken than buffered");
  a_no_overflow: assert property (@(posedge clk_i) disable iff (!rst_ni) 32'(count_q) + 32'(inflight_q) <= 32'(FIFO_WORDS))
    else $error("famc_axi_rd_stream: buffer overflow");
  a_beat_expected: assert property (@(posedge clk_i) disable iff (!rst_ni) r_valid_i |-> inflight_beats_q != '0)
    else $error("famc_axi_rd_stream: a beat that was not requested");
  a_start_aligned: assert property (@(posedge clk_i) disable iff (!rst_ni) start_i |-> start_addr_i % BEAT_BYTES == 0)
    else $error("famc_axi_rd_stream: a stream that does not start at a beat");
`endif
endmodule

`default_nettype wire
