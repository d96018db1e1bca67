// famc_axi_wr_stream: writes 64-bit words to the external memory (docs/memory.md), combining words
// at consecutive addresses into INCR bursts (at most 16 beats, never across a 16-beat-aligned
// boundary). The user pushes 1 .. PUSH consecutive words at a time; a push that does not continue
// the open burst, or flush_i, closes it; a closed burst goes out as its AW, then its W beats (wstrb
// marks the words written), and idle_o says that every pushed word has its B response, so that a
// read of the same memory may start.
`default_nettype none

module famc_axi_wr_stream #(
  parameter int unsigned DATA_W = 64,      // the bus: 64 or 128 bits
  parameter int unsigned FIFO_WORDS = 32 * (DATA_W / 64),  // the word buffer: two full bursts (a power of two)
  parameter int unsigned PUSH = 1          // words per push (1 .. 4)
) (
  input  wire logic                         clk_i,
  input  wire logic                         rst_ni,
  // the user
  input  wire logic                         push_valid_i,
  output logic                              push_ready_o,
  input  wire logic [31:0]                  push_addr_i,    // byte offset of the first word, 8-aligned
  input  wire logic [$clog2(PUSH+1)-1:0]    push_words_i,   // 1 .. PUSH, within one 16-beat block
  input  wire logic [PUSH*64-1:0]           push_data_i,
  input  wire logic                         flush_i,        // close the open burst
  output logic                              idle_o,
  // the write requests (famc_axi_port)
  output logic                              aw_valid_o,
  input  wire logic                         aw_ready_i,
  output logic      [31:0]                  aw_addr_o,
  output logic      [7:0]                   aw_len_o,
  output logic                              w_valid_o,
  input  wire logic                         w_ready_i,
  output logic      [DATA_W-1:0]            w_data_o,
  output logic      [DATA_W/8-1:0]          w_strb_o,
  output logic                              w_last_o,
  input  wire logic                         b_valid_i
);
  localparam int unsigned WPB = DATA_W / 64;
  localparam int unsigned BEAT_BYTES = DATA_W / 8;
  localparam int unsigned BLOCK_BYTES = 16 * BEAT_BYTES;   // a burst never crosses a block
  localparam int unsigned PW = $clog2(FIFO_WORDS);
  localparam int unsigned CNTW = $clog2(FIFO_WORDS + 1);
  localparam int unsigned DESC = 4;                         // closed bursts waiting to go out

  logic [63:0] buf_q [FIFO_WORDS];
  logic [PW-1:0] rd_ptr_q, rd_ptr_d, wr_ptr_q, wr_ptr_d;
  logic [CNTW-1:0] count_q, count_d;
  // the open burst
  logic open_q, open_d;
  logic [31:0] open_addr_q, open_addr_d;
  logic [5:0] open_words_q, open_words_d;
  // closed bursts: byte address of the first word, words
  logic [31:0] desc_addr_q [DESC];
  logic [5:0] desc_words_q [DESC];
  logic [1:0] desc_rd_q, desc_rd_d, desc_wr_q, desc_wr_d;
  logic [2:0] desc_count_q, desc_count_d;
  // the burst going out: its AW accepted (aw_done), the words still to send, the next word's address
  logic aw_done_q, aw_done_d;
  logic [5:0] send_left_q, send_left_d;
  logic [31:0] send_addr_q, send_addr_d;
  logic [7:0] outstanding_q, outstanding_d;                 // AWs without their B
  logic continues, close, push, fire_aw, fire_w;
  logic [31:0] head_addr, end_addr;
  logic [5:0] head_words;
  logic [1:0] beat_words, first_lane;   // words in this W beat; the lane of its first word
  logic [7:0] head_beats;

  // A push continues the open burst when it starts where the burst ends, in the same block.
  assign end_addr = open_addr_q + 32'(open_words_q) * 32'd8;
  assign continues = open_q && push_addr_i == end_addr && push_addr_i / BLOCK_BYTES == open_addr_q / BLOCK_BYTES;
  assign push_ready_o = 32'(count_q) + 32'(PUSH) <= 32'(FIFO_WORDS) && desc_count_q != 3'(DESC);
  assign push = push_valid_i && push_ready_o;
  // a burst closes when it fills its block, when a push does not continue it, or at a flush
  assign close = open_q && desc_count_q != 3'(DESC) &&
                 (end_addr % BLOCK_BYTES == 0 || (push_valid_i && push_ready_o && !continues) || (flush_i && !push_valid_i));

  assign head_addr = desc_addr_q[desc_rd_q];
  assign head_words = desc_words_q[desc_rd_q];
  // beats of the head burst: the beats its words touch
  assign head_beats = 8'(((head_addr % BEAT_BYTES) / 8 + 32'(head_words) + WPB - 1) / WPB);
  assign aw_valid_o = desc_count_q != '0 && !aw_done_q;
  assign aw_addr_o = head_addr - head_addr % BEAT_BYTES;
  assign aw_len_o = head_beats - 8'd1;
  assign fire_aw = aw_valid_o && aw_ready_i;

  // the W beat: the words of the beat at send_addr that the burst still has
  assign first_lane = 2'((send_addr_q % BEAT_BYTES) / 8);
  always_comb begin
    w_data_o = '0;
    w_strb_o = '0;
    beat_words = 2'd0;
    for (int i = 0; i < WPB; i++) begin
      // at 64 bits first_lane is 0: the comparison is constant there
      /* verilator lint_off UNSIGNED */
      if (2'(i) >= first_lane && 32'(beat_words) < 32'(send_left_q)) begin
      /* verilator lint_on UNSIGNED */
        w_data_o[64 * i +: 64] = buf_q[rd_ptr_q + PW'(beat_words)];
        w_strb_o[8 * i +: 8] = 8'hff;
        beat_words = beat_words + 2'd1;
      end
    end
  end
  assign w_valid_o = aw_done_q;
  assign w_last_o = 6'(beat_words) == send_left_q;
  assign fire_w = w_valid_o && w_ready_i;

  always_comb begin
    rd_ptr_d = rd_ptr_q;
    wr_ptr_d = wr_ptr_q;
    count_d = count_q;
    open_d = open_q;
    open_addr_d = open_addr_q;
    open_words_d = open_words_q;
    desc_rd_d = desc_rd_q;
    desc_wr_d = desc_wr_q;
    desc_count_d = desc_count_q;
    aw_done_d = aw_done_q;
    send_left_d = send_left_q;
    send_addr_d = send_addr_q;
    outstanding_d = outstanding_q;
    if (close) begin
      desc_wr_d = desc_wr_q + 2'd1;
      desc_count_d = desc_count_d + 3'd1;
      open_d = 1'b0;
    end
    if (push) begin
      wr_ptr_d = wr_ptr_q + PW'(push_words_i);
      count_d = count_d + CNTW'(push_words_i);
      if (continues) begin
        open_words_d = open_words_q + 6'(push_words_i);
      end else begin
        open_d = 1'b1;
        open_addr_d = push_addr_i;
        open_words_d = 6'(push_words_i);
      end
    end
    if (fire_aw) begin
      aw_done_d = 1'b1;
      send_left_d = head_words;
      send_addr_d = head_addr;
      outstanding_d = outstanding_d + 8'd1;
    end
    if (fire_w) begin
      rd_ptr_d = rd_ptr_q + PW'(beat_words);
      count_d = count_d - CNTW'(beat_words);
      send_left_d = send_left_q - 6'(beat_words);
      send_addr_d = send_addr_q - send_addr_q % BEAT_BYTES + BEAT_BYTES;
      if (w_last_o) begin
        aw_done_d = 1'b0;
        desc_rd_d = desc_rd_q + 2'd1;
        desc_count_d = desc_count_d - 3'd1;
      end
    end
    if (b_valid_i) outstanding_d = outstanding_d - 8'd1;
  end

  assign idle_o = !open_q && desc_count_q == '0 && outstanding_q == '0;

  always_ff @(posedge clk_i) begin
    if (push) begin
      for (int i = 0; i < PUSH; i++)
        if (32'(i) < 32'(push_words_i)) buf_q[wr_ptr_q + PW'(i)] <= push_data_i[64 * i +: 64];
    end
    if (close) begin
      desc_addr_q[desc_wr_q] <= open_addr_q;
      desc_words_q[desc_wr_q] <= open_words_q;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rd_ptr_q <= '0;
      wr_ptr_q <= '0;
      count_q <= '0;
      open_q <= 1'b0;
      open_addr_q <= '0;
      open_words_q <= '0;
      desc_rd_q <= '0;
      desc_wr_q <= '0;
      desc_count_q <= '0;
      aw_done_q <= 1'b0;
      send_left_q <= '0;
      send_addr_q <= '0;
      outstanding_q <= '0;
    end else begin
      rd_ptr_q <= rd_ptr_d;
      wr_ptr_q <= wr_ptr_d;
      count_q <= count_d;
      open_q <= open_d;
      open_addr_q <= open_addr_d;
      open_words_q <= open_words_d;
      desc_rd_q <= desc_rd_d;
      desc_wr_q <= desc_wr_d;
      desc_count_q <= desc_count_d;
      aw_done_q <= aw_done_d;
      send_left_q <= send_left_d;
      send_addr_q <= send_addr_d;
      outstanding_q <= outstanding_d;
    end
  end

`ifndef SYNTHESIS
  a_push_words: assert property (@(posedge clk_i) disable iff (!rst_ni)
      push_valid_i |-> push_words_i != '0 && 32'(push_words_i) <= 32'(PUSH) && push_addr_i % 8 == 0 &&
                       push_addr_i / BLOCK_BYTES == (push_addr_i + 32'(push_words_i) * 32'd8 - 32'd1) / BLOCK_BYTES)
    else $error("famc_axi_wr_stream: a push of no word, of more than PUSH, unaligned or across a block");
  initial begin
    if (FIFO_WORDS < 2 * 16 * WPB) $fatal(1, "famc_axi_wr_stream: FIFO_WORDS must hold two full bursts");
  end
  a_b_expected: assert property (@(posedge clk_i) disable iff (!rst_ni) b_valid_i |-> outstanding_q != '0)
    else $error("famc_axi_wr_stream: a write response without a write");
`endif
endmodule

`default_nettype wire
