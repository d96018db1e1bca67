// famc_cabac_engine: the arithmetic decoding engine of docs/cabac.md (ITU-T H.264 clause 9.3.3.2) with
// its bit cache, one operation per cycle:
//   ENGINE_DECISION   DecodeDecision on the context state ctx_state_i (its update on ctx_state_o)
//   ENGINE_BYPASS     DecodeBypass
//   ENGINE_TERMINATE  DecodeTerminate (no renormalisation after a 1)
//   ENGINE_START      codIRange = 510, codIOffset = the section's first 9 bits (one byte per cycle)
//   ENGINE_ALIGN      the rest of the current byte, which must be zero
//   ENGINE_CLEAR      an empty bit cache for a new section
// The engine reads a byte of the section only when it needs one of its bits (the byte count check
// of docs/bitstream.md depends on it). Past the section's byte count or the data it supplies zero bits
// and reports truncated_o (the parser records `truncated`). Registers change only when the parser's
// step completes (commit_i); stall_o: the byte it needs has not arrived. In the configurations that
// decode bypass bins after the engine's bin in the same cycle (famc_binarizer), the state after the
// last of them replaces the engine's own result (merge_i); codIRange is unchanged by bypass bins.
`default_nettype none

module famc_cabac_engine (
  input  wire logic                       clk_i,
  input  wire logic                       rst_ni,
  input  wire famc_pkg::engine_op_e       op_i,
  input  wire logic                       commit_i,
  // the context of a decision: {pStateIdx, valMPS} before and after the bin
  input  wire logic [famc_pkg::CTX_STATE_W-1:0] ctx_state_i,
  output logic      [famc_pkg::CTX_STATE_W-1:0] ctx_state_o,
  // the section's bytes
  input  wire logic                       section_room_i,  // bytes of the byte count left
  input  wire logic                       eos_seen_i,      // the stream's end marker was read
  input  wire logic                       byte_valid_i,
  input  wire logic [7:0]                 byte_i,
  input  wire logic                       byte_eos_i,
  output logic                            byte_pop_o,      // takes the input word
  output logic                            eos_read_o,      // ... which was the end marker
  output logic                            section_byte_o,  // ... which was a byte of the section
  output logic                            truncated_o,
  output logic                            stall_o,
  // results
  output logic                            bin_o,
  output logic                            start_done_o,    // ENGINE_START: the 9 bits are in
  output logic                            start_bad_o,     // ENGINE_START: codIOffset 510 or 511
  output logic                            align_nonzero_o, // ENGINE_ALIGN: a 1 in the alignment bits
  // the registers after the operation (bin dumps: codIRange, codIOffset, bits consumed), and whether
  // it fetched (a byte, or zero bits past the data)
  output logic [8:0]                      range_o,
  output logic [8:0]                      offset_o,
  output logic [15:0]                     cache_o,
  output logic [4:0]                      cache_bits_o,
  output logic                            fetched_o,
  // the state after the bypass bins that followed in this cycle
  input  wire logic                       merge_i,
  input  wire logic [8:0]                 merge_offset_i,
  input  wire logic [15:0]                merge_cache_i,
  input  wire logic [4:0]                 merge_bits_i
);
  logic [8:0] range_q, range_d, offset_q, offset_d;
  logic [15:0] cache_q, cache_d;     // bits not yet consumed, right-aligned
  logic [4:0] cache_bits_q, cache_bits_d;

  // The decision before any bit is read (H.264 9.3.3.2.1).
  logic [5:0] p_state;
  logic val_mps, lps_path, dec_bin;
  logic [7:0] lps;
  logic [8:0] rmps, dec_range, dec_offset;
  logic [2:0] dec_shift;
  logic [8:0] term_range;
  logic term_one;
  // the bit cache after the fetch of this cycle (if any)
  logic need_byte, fetched;
  logic [7:0] fetched_byte;
  logic [15:0] cache_f;
  logic [4:0] bits_f;
  logic [4:0] left;
  logic bypass_bin;
  logic [8:0] bypass_offset;
  logic [15:0] bypass_cache;
  logic [4:0] bypass_bits;

  // Shift that brings r (2 .. 510) to 256 .. 510; 0 when r >= 256.
  function automatic logic [2:0] renorm_shift(input logic [8:0] r);
    renorm_shift = 3'd0;
    for (int i = 0; i < 8; i++) begin
      if (r < (9'd256 >> i)) renorm_shift = 3'(i + 1);
    end
  endfunction

  // The n most significant of the bits cached bits of cache (n <= bits, n <= 9).
  function automatic logic [8:0] take_bits(input logic [15:0] cache, input logic [4:0] bits, input logic [4:0] n);
    logic [15:0] shifted;
    shifted = cache >> (bits - n);
    take_bits = 9'(shifted & ((16'd1 << n) - 16'd1));
  endfunction

  function automatic logic [15:0] keep_low(input logic [15:0] cache, input logic [4:0] n);
    keep_low = 16'(({1'b0, cache}) & ((17'd1 << n) - 17'd1));
  endfunction

  always_comb begin
    p_state = ctx_state_i[6:1];
    val_mps = ctx_state_i[0];
    lps = famc_tables_pkg::range_tab_lps(p_state, range_q[7:6]);
    rmps = range_q - 9'(lps);
    lps_path = offset_q >= rmps;
    dec_range = lps_path ? 9'(lps) : rmps;
    dec_offset = lps_path ? offset_q - rmps : offset_q;
    dec_bin = lps_path ? !val_mps : val_mps;
    dec_shift = renorm_shift(dec_range);
    term_range = range_q - 9'd2;
    term_one = offset_q >= term_range;
  end

  // Fetch: one byte of the section, or zero bits past its end or the data's (a block of its own: the
  // bin's arithmetic below and famc_bypass_bin take the cache after it).
  always_comb begin
    byte_pop_o = 1'b0;
    eos_read_o = 1'b0;
    section_byte_o = 1'b0;
    truncated_o = 1'b0;
    stall_o = 1'b0;
    unique case (op_i)
      famc_pkg::ENGINE_DECISION:  need_byte = 5'(dec_shift) > cache_bits_q;
      famc_pkg::ENGINE_BYPASS:    need_byte = cache_bits_q == 5'd0;
      famc_pkg::ENGINE_TERMINATE: need_byte = !term_one && term_range < 9'd256 && cache_bits_q == 5'd0;
      famc_pkg::ENGINE_START:     need_byte = cache_bits_q < 5'd9;
      default:                    need_byte = 1'b0;
    endcase
    fetched = 1'b0;
    fetched_byte = 8'd0;
    if (need_byte) begin
      if (!section_room_i || eos_seen_i) begin
        truncated_o = 1'b1;
        fetched = 1'b1;
      end else if (!byte_valid_i) begin
        stall_o = 1'b1;
      end else begin
        byte_pop_o = 1'b1;
        fetched = 1'b1;
        if (byte_eos_i) begin
          eos_read_o = 1'b1;
          truncated_o = 1'b1;
        end else begin
          section_byte_o = 1'b1;
          fetched_byte = byte_i;
        end
      end
    end
    cache_f = fetched ? {cache_q[7:0], fetched_byte} : cache_q;
    bits_f = fetched ? cache_bits_q + 5'd8 : cache_bits_q;
  end

  always_comb begin
    range_d = range_q;
    offset_d = offset_q;
    cache_d = cache_q;
    cache_bits_d = cache_bits_q;
    ctx_state_o = ctx_state_i;
    bin_o = 1'b0;
    start_done_o = 1'b0;
    start_bad_o = 1'b0;
    align_nonzero_o = 1'b0;
    left = '0;

    unique case (op_i)
      famc_pkg::ENGINE_DECISION: begin
        left = bits_f - 5'(dec_shift);
        range_d = dec_range << dec_shift;
        offset_d = (dec_offset << dec_shift) | take_bits(cache_f, bits_f, 5'(dec_shift));
        cache_d = keep_low(cache_f, left);
        cache_bits_d = left;
        bin_o = dec_bin;
        if (dec_bin != val_mps) begin
          ctx_state_o = {famc_tables_pkg::trans_idx_lps(p_state), p_state == 6'd0 ? !val_mps : val_mps};
        end else begin
          ctx_state_o = {famc_tables_pkg::trans_idx_mps(p_state), val_mps};
        end
      end
      famc_pkg::ENGINE_BYPASS: begin
        bin_o = bypass_bin;
        offset_d = bypass_offset;
        cache_d = bypass_cache;
        cache_bits_d = bypass_bits;
      end
      famc_pkg::ENGINE_TERMINATE: begin
        if (term_one) begin
          range_d = term_range;
          bin_o = 1'b1;
        end else if (term_range < 9'd256) begin
          left = bits_f - 5'd1;
          range_d = term_range << 1;
          offset_d = {offset_q[7:0], cache_f[left[3:0]]};
          cache_d = keep_low(cache_f, left);
          cache_bits_d = left;
        end else begin
          range_d = term_range;
        end
      end
      famc_pkg::ENGINE_START: begin
        cache_d = cache_f;
        cache_bits_d = bits_f;
        if (bits_f >= 5'd9) begin
          left = bits_f - 5'd9;
          range_d = 9'd510;
          offset_d = take_bits(cache_f, bits_f, 5'd9);
          cache_d = keep_low(cache_f, left);
          cache_bits_d = left;
          start_done_o = 1'b1;
          start_bad_o = offset_d >= 9'd510;
        end
      end
      famc_pkg::ENGINE_ALIGN: begin
        align_nonzero_o = keep_low(cache_q, cache_bits_q) != 16'd0;
        cache_d = 16'd0;
        cache_bits_d = 5'd0;
      end
      famc_pkg::ENGINE_CLEAR: begin
        cache_d = 16'd0;
        cache_bits_d = 5'd0;
      end
      default: ;
    endcase
  end

  famc_bypass_bin u_bypass_bin (
    .range_i (range_q),
    .offset_i(offset_q),
    .cache_i (cache_f),
    .bits_i  (bits_f),
    .bin_o   (bypass_bin),
    .offset_o(bypass_offset),
    .cache_o (bypass_cache),
    .bits_o  (bypass_bits)
  );

  assign range_o = range_d;
  assign offset_o = offset_d;
  assign cache_o = cache_d;
  assign cache_bits_o = cache_bits_d;
  assign fetched_o = fetched;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      range_q <= 9'd510;
      offset_q <= '0;
      cache_q <= '0;
      cache_bits_q <= '0;
    end else if (commit_i) begin
      range_q <= range_d;
      offset_q <= merge_i ? merge_offset_i : offset_d;
      cache_q <= merge_i ? merge_cache_i : cache_d;
      cache_bits_q <= merge_i ? merge_bits_i : cache_bits_d;
    end
  end

`ifndef SYNTHESIS
  // The assertions (famc_assert.svh), proven by scripts/formal (rtl_sim/formal/famc_engine_formal.sv)
  // and checked in every simulation. live_q: codIRange and codIOffset hold a decoding state, from the
  // reset (510, 0) or an ENGINE_START whose codIOffset is below 510 to a terminating 1 (the section's
  // end) or an ENGINE_START of 510 or 511 (a damaged stream: the parser stops).
  logic live_q, decided, bin_op;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      live_q <= 1'b1;
    end else if (commit_i) begin
      if (op_i == famc_pkg::ENGINE_START && start_done_o) live_q <= !start_bad_o;
      else if (op_i == famc_pkg::ENGINE_TERMINATE && bin_o) live_q <= 1'b0;
    end
  end
  assign bin_op = op_i == famc_pkg::ENGINE_DECISION || op_i == famc_pkg::ENGINE_BYPASS || op_i == famc_pkg::ENGINE_TERMINATE;
  assign decided = commit_i && bin_op && !(op_i == famc_pkg::ENGINE_TERMINATE && bin_o);
  // What the parser guarantees (the engine's proof assumes it): no step completes while the byte it
  // needs is missing, bins only in a decoding state, and bypass bins of the same cycle
  // (famc_binarizer's slices) that keep codIOffset below codIRange.
  `ASSERT(a_commit_not_stalled, !(commit_i && stall_o))
  `ASSERT(a_bins_in_section, !(commit_i && bin_op) || live_q)
  `ASSERT(a_merge_valid, !(commit_i && merge_i) || (merge_offset_i < range_d && merge_bits_i <= 5'd16))
  // docs/cabac.md: after each bin codIRange is renormalised into 256 .. 510 (except after a
  // terminating 1, which ends the section) and codIOffset stays below codIRange ...
  `ASSERT(a_range_renormalised, !decided || (range_d >= 9'd256 && range_d <= 9'd510))
  `ASSERT(a_offset_below_range, !decided || offset_d < range_d)
  // ... so that the registers hold such a state in every cycle of a section (the induction step).
  `ASSERT(a_live_state, !live_q || (range_q >= 9'd256 && range_q <= 9'd510 && offset_q < range_q))
  // At most 16 bits are cached (a byte is fetched only when fewer than the 9 needed are there).
  `ASSERT(a_cache_bound, cache_bits_q <= 5'd16)
`endif
endmodule

`default_nettype wire
