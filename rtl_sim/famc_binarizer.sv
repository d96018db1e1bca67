// famc_binarizer: the multi-bin syntax elements of docs/bitstream.md ("Binarizations"), one bin per
// cycle: FL(m) (least significant bit first, bypass or on one context) and UEGk(k, uCoff) / sUEGk (a
// truncated-unary prefix on one or two contexts, an Exp-Golomb suffix and a sign, both bypass). The
// parser starts an element (start_i), then runs one bin of it in each of its steps (step_i); done_o
// with value_o in the step of the element's last bin. The bounds are part of the definition: an EGk
// prefix reaching k = 32, or a magnitude of 2^31 or more, ends the element with fail_o.
`default_nettype none

module famc_binarizer (
  input  wire logic                               clk_i,
  input  wire logic                               rst_ni,
  input  wire logic                               commit_i,
  // one bin of the current element in this step
  input  wire logic                               step_i,
  output famc_pkg::engine_op_e                    op_o,
  output logic      [famc_pkg::CTX_IDX_W-1:0]     ctx_o,
  input  wire logic                               bin_i,
  output logic                                    done_o,
  output logic signed [31:0]                      value_o,
  output logic                                    fail_o,
  output logic      [famc_spec_pkg::ERROR_W-1:0]  fail_error_o,
  // the next element (famc_pkg::elem_fl / elem_uegk), started after this step's bin
  input  wire logic                               start_i,
  input  wire logic [famc_pkg::ELEM_W-1:0]        start_elem_i
);
  localparam int unsigned CW = famc_pkg::CTX_IDX_W;
  // {uegk, bits, bypass, ctx0, ctx1, k, ucoff, signed}
  logic start_uegk, start_bypass, start_signed;
  logic [4:0] start_bits, start_ucoff;
  logic [CW-1:0] start_ctx0, start_ctx1;
  logic [3:0] start_k;
  assign {start_uegk, start_bits, start_bypass, start_ctx0, start_ctx1, start_k, start_ucoff, start_signed} =
      start_elem_i;

  typedef enum logic [1:0] {
    UEGK_PREFIX,     // truncated unary, on the contexts
    UEGK_EG_PREFIX,  // Exp-Golomb prefix, bypass
    UEGK_EG_SUFFIX,  // Exp-Golomb suffix, bypass, most significant bit first
    UEGK_SIGN        // sign bin of sUEGk, bypass
  } uegk_phase_e;

  logic uegk_q, uegk_d, bypass_q, bypass_d, signed_q, signed_d;
  logic [CW-1:0] ctx0_q, ctx0_d, ctx1_q, ctx1_d;
  logic [4:0] bits_q, bits_d, bin_index_q, bin_index_d;  // FL: length, bins done
  logic [23:0] fl_value_q, fl_value_d;
  uegk_phase_e phase_q, phase_d;
  logic [4:0] ucoff_q, ucoff_d, prefix_ones_q, prefix_ones_d;
  logic [3:0] k_q, k_d;
  logic [5:0] eg_k_q, eg_k_d, suffix_left_q, suffix_left_d;
  logic [31:0] eg_base_q, eg_base_d;
  logic [30:0] suffix_q, suffix_d, magnitude_q, magnitude_d;
  logic [33:0] magnitude;  // uCoff + base + suffix before the 31-bit check
  // the registers after this step's bin (before a new element replaces them)
  logic uegk_s, bypass_s, signed_s;
  logic [CW-1:0] ctx0_s, ctx1_s;
  logic [4:0] bits_s, bin_index_s, ucoff_s, prefix_ones_s;
  logic [23:0] fl_value_s;
  uegk_phase_e phase_s;
  logic [3:0] k_s;
  logic [5:0] eg_k_s, suffix_left_s;
  logic [31:0] eg_base_s;
  logic [30:0] suffix_s, magnitude_s;
  logic finish;

  // The bin this step asks for (a separate block: it must not depend on the bin's value).
  always_comb begin
    op_o = famc_pkg::ENGINE_IDLE;
    ctx_o = ctx0_q;
    if (step_i) begin
      if (!uegk_q) begin
        if (bin_index_q != bits_q) op_o = bypass_q ? famc_pkg::ENGINE_BYPASS : famc_pkg::ENGINE_DECISION;
      end else if (phase_q == UEGK_PREFIX) begin
        op_o = famc_pkg::ENGINE_DECISION;
        ctx_o = prefix_ones_q == 5'd0 ? ctx0_q : ctx1_q;
      end else begin
        op_o = famc_pkg::ENGINE_BYPASS;
      end
    end
  end

  always_comb begin
    uegk_s = uegk_q;
    bypass_s = bypass_q;
    signed_s = signed_q;
    ctx0_s = ctx0_q;
    ctx1_s = ctx1_q;
    bits_s = bits_q;
    bin_index_s = bin_index_q;
    fl_value_s = fl_value_q;
    phase_s = phase_q;
    ucoff_s = ucoff_q;
    prefix_ones_s = prefix_ones_q;
    k_s = k_q;
    eg_k_s = eg_k_q;
    suffix_left_s = suffix_left_q;
    eg_base_s = eg_base_q;
    suffix_s = suffix_q;
    magnitude_s = magnitude_q;
    done_o = 1'b0;
    value_o = '0;
    fail_o = 1'b0;
    fail_error_o = famc_spec_pkg::ERR_OK;
    magnitude = '0;
    finish = 1'b0;

    if (step_i) begin
      if (!uegk_q) begin
        if (bin_index_q == bits_q) begin  // FL(0): no bin
          done_o = 1'b1;
        end else begin
          fl_value_s = fl_value_q | (24'(bin_i) << bin_index_q);
          bin_index_s = bin_index_q + 5'd1;
          if (bin_index_s == bits_q) begin
            done_o = 1'b1;
            value_o = 32'(fl_value_s);
          end
        end
      end else begin
        unique case (phase_q)
          UEGK_PREFIX: begin
            if (bin_i) begin
              prefix_ones_s = prefix_ones_q + 5'd1;
              if (prefix_ones_s == ucoff_q) begin
                phase_s = UEGK_EG_PREFIX;
                eg_k_s = 6'(k_q);
                eg_base_s = '0;
              end
            end else begin
              finish = 1'b1;
              magnitude = 34'(prefix_ones_q);
            end
          end
          UEGK_EG_PREFIX: begin
            if (bin_i) begin
              eg_base_s = eg_base_q + (32'd1 << eg_k_q);
              eg_k_s = eg_k_q + 6'd1;
              if (eg_k_s == 6'd32) begin
                fail_o = 1'b1;
                fail_error_o = famc_spec_pkg::ERR_EG_PREFIX;
                done_o = 1'b1;
              end
            end else if (eg_k_q == 6'd0) begin
              finish = 1'b1;
              magnitude = 34'(ucoff_q) + 34'(eg_base_q);
            end else begin
              phase_s = UEGK_EG_SUFFIX;
              suffix_left_s = eg_k_q;
              suffix_s = '0;
            end
          end
          UEGK_EG_SUFFIX: begin
            suffix_s = {suffix_q[29:0], bin_i};
            suffix_left_s = suffix_left_q - 6'd1;
            if (suffix_left_s == 6'd0) begin
              finish = 1'b1;
              magnitude = 34'(ucoff_q) + 34'(eg_base_q) + 34'(suffix_s);
            end
          end
          default: begin  // UEGK_SIGN
            value_o = bin_i ? -$signed({1'b0, magnitude_q}) : $signed({1'b0, magnitude_q});
            done_o = 1'b1;
          end
        endcase
        if (finish) begin
          done_o = 1'b1;
          if (magnitude >= 34'h0_8000_0000) begin
            fail_o = 1'b1;
            fail_error_o = famc_spec_pkg::ERR_UEG_MAGNITUDE;
          end else begin
            magnitude_s = magnitude[30:0];
            if (signed_q && magnitude != '0) begin
              phase_s = UEGK_SIGN;
              done_o = 1'b0;
            end else begin
              value_o = $signed({1'b0, magnitude[30:0]});
            end
          end
        end
      end
    end
  end

  // The next element replaces the current one after this step's bin.
  always_comb begin
    uegk_d = uegk_s;
    bypass_d = bypass_s;
    signed_d = signed_s;
    ctx0_d = ctx0_s;
    ctx1_d = ctx1_s;
    bits_d = bits_s;
    bin_index_d = bin_index_s;
    fl_value_d = fl_value_s;
    phase_d = phase_s;
    ucoff_d = ucoff_s;
    prefix_ones_d = prefix_ones_s;
    k_d = k_s;
    eg_k_d = eg_k_s;
    suffix_left_d = suffix_left_s;
    eg_base_d = eg_base_s;
    suffix_d = suffix_s;
    magnitude_d = magnitude_s;
    if (start_i) begin
      uegk_d = start_uegk;
      bits_d = start_bits;
      bin_index_d = '0;
      fl_value_d = '0;
      bypass_d = start_bypass;
      ctx0_d = start_ctx0;
      ctx1_d = start_ctx1;
      k_d = start_k;
      ucoff_d = start_ucoff;
      signed_d = start_signed;
      phase_d = UEGK_PREFIX;
      prefix_ones_d = '0;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      uegk_q <= 1'b0;
      bypass_q <= 1'b1;
      signed_q <= 1'b0;
      ctx0_q <= '0;
      ctx1_q <= '0;
      bits_q <= '0;
      bin_index_q <= '0;
      fl_value_q <= '0;
      phase_q <= UEGK_PREFIX;
      ucoff_q <= '0;
      prefix_ones_q <= '0;
      k_q <= '0;
      eg_k_q <= '0;
      suffix_left_q <= '0;
      eg_base_q <= '0;
      suffix_q <= '0;
      magnitude_q <= '0;
    end else if (commit_i) begin
      uegk_q <= uegk_d;
      bypass_q <= bypass_d;
      signed_q <= signed_d;
      ctx0_q <= ctx0_d;
      ctx1_q <= ctx1_d;
      bits_q <= bits_d;
      bin_index_q <= bin_index_d;
      fl_value_q <= fl_value_d;
      phase_q <= phase_d;
      ucoff_q <= ucoff_d;
      prefix_ones_q <= prefix_ones_d;
      k_q <= k_d;
      eg_k_q <= eg_k_d;
      suffix_left_q <= suffix_left_d;
      eg_base_q <= eg_base_d;
      suffix_q <= suffix_d;
      magnitude_q <= magnitude_d;
    end
  end
endmodule

`default_nettype wire
