// famc_elem_step: one bin of a multi-bin syntax element (docs/bitstream.md, "Binarizations"):
// FL(m) (least significant bit first), UEGk(k, uCoff) / sUEGk (a truncated-unary prefix on one or two
// contexts, an Exp-Golomb suffix and a sign, both bypass) and the level-with-sign element of the
// configurations that decode bypass bins after a regular one (famc_pkg::elem_level). Combinational:
// the state of the element (famc_pkg::ELEM_STATE_W) and one bin in, the state after the bin out; the
// bin it needs (op_o, ctx_o) depends on the state alone. famc_binarizer chains it for the bins of one
// step. The bounds are part of the definition: an EGk prefix reaching k = 32, a magnitude of 2^31 or
// more, or (level) an abs_level_minus1 of 2 (2^17 - 1) or more end the element with fail_o.
`default_nettype none

module famc_elem_step (
  input  wire logic [famc_pkg::ELEM_STATE_W-1:0]  state_i,
  output famc_pkg::engine_op_e                    op_o,      // the bin it needs (IDLE: FL(0), none)
  output logic      [famc_pkg::CTX_IDX_W-1:0]     ctx_o,
  input  wire logic                               bin_i,
  output logic      [famc_pkg::ELEM_STATE_W-1:0]  state_o,
  output logic                                    done_o,
  output logic signed [31:0]                      value_o,
  output logic                                    fail_o,
  output logic      [famc_spec_pkg::ERROR_W-1:0]  fail_error_o
);
  localparam int unsigned CW = famc_pkg::CTX_IDX_W;

  typedef enum logic [1:0] {
    UEGK_PREFIX,     // truncated unary, on the contexts
    UEGK_EG_PREFIX,  // Exp-Golomb prefix, bypass
    UEGK_EG_SUFFIX,  // Exp-Golomb suffix, bypass, most significant bit first
    UEGK_SIGN        // the sign, bypass
  } uegk_phase_e;

  // the state in
  logic uegk, bypass, is_signed, level;
  logic [CW-1:0] ctx0, ctx1;
  logic [4:0] bits, bin_index, ucoff, prefix_ones;
  logic [23:0] fl_value;
  logic [1:0] phase;
  logic [3:0] k;
  logic [5:0] eg_k, suffix_left;
  logic [31:0] eg_base;
  logic [30:0] suffix, magnitude;
  // the state out
  logic [4:0] bin_index_d, prefix_ones_d;
  logic [23:0] fl_value_d;
  logic [1:0] phase_d;
  logic [5:0] eg_k_d, suffix_left_d;
  logic [31:0] eg_base_d;
  logic [30:0] suffix_d, magnitude_d;
  logic [33:0] total;  // uCoff + base + suffix before the 31-bit check
  logic finish;

  assign {uegk, bypass, is_signed, level, ctx0, ctx1, bits, bin_index, fl_value, phase, ucoff, prefix_ones, k, eg_k,
          suffix_left, eg_base, suffix, magnitude} = state_i;
  assign state_o = {uegk, bypass, is_signed, level, ctx0, ctx1, bits, bin_index_d, fl_value_d, phase_d, ucoff,
                    prefix_ones_d, k, eg_k_d, suffix_left_d, eg_base_d, suffix_d, magnitude_d};

  // The bin of the state.
  always_comb begin
    op_o = famc_pkg::ENGINE_IDLE;
    ctx_o = ctx0;
    if (!uegk) begin
      if (bin_index != bits) op_o = bypass ? famc_pkg::ENGINE_BYPASS : famc_pkg::ENGINE_DECISION;
    end else if (phase == 2'(UEGK_PREFIX)) begin
      op_o = famc_pkg::ENGINE_DECISION;
      ctx_o = prefix_ones == 5'd0 ? ctx0 : ctx1;
    end else begin
      op_o = famc_pkg::ENGINE_BYPASS;
    end
  end

  always_comb begin
    bin_index_d = bin_index;
    prefix_ones_d = prefix_ones;
    fl_value_d = fl_value;
    phase_d = phase;
    eg_k_d = eg_k;
    suffix_left_d = suffix_left;
    eg_base_d = eg_base;
    suffix_d = suffix;
    magnitude_d = magnitude;
    done_o = 1'b0;
    value_o = '0;
    fail_o = 1'b0;
    fail_error_o = famc_spec_pkg::ERR_OK;
    total = '0;
    finish = 1'b0;

    if (!uegk) begin
      if (bin_index == bits) begin  // FL(0): no bin
        done_o = 1'b1;
      end else begin
        fl_value_d = fl_value | (24'(bin_i) << bin_index);
        bin_index_d = bin_index + 5'd1;
        if (bin_index_d == bits) begin
          done_o = 1'b1;
          value_o = 32'(fl_value_d);
        end
      end
    end else begin
      unique case (phase)
        2'(UEGK_PREFIX): begin
          if (bin_i) begin
            prefix_ones_d = prefix_ones + 5'd1;
            if (prefix_ones_d == ucoff) begin
              phase_d = 2'(UEGK_EG_PREFIX);
              eg_k_d = 6'(k);
              eg_base_d = '0;
            end
          end else begin
            finish = 1'b1;
            total = 34'(prefix_ones);
          end
        end
        2'(UEGK_EG_PREFIX): begin
          if (bin_i) begin
            eg_base_d = eg_base + (32'd1 << eg_k);
            eg_k_d = eg_k + 6'd1;
            if (eg_k_d == 6'd32) begin
              fail_o = 1'b1;
              fail_error_o = famc_spec_pkg::ERR_EG_PREFIX;
              done_o = 1'b1;
            end
          end else if (eg_k == 6'd0) begin
            finish = 1'b1;
            total = 34'(ucoff) + 34'(eg_base);
          end else begin
            phase_d = 2'(UEGK_EG_SUFFIX);
            suffix_left_d = eg_k;
            suffix_d = '0;
          end
        end
        2'(UEGK_EG_SUFFIX): begin
          suffix_d = {suffix[29:0], bin_i};
          suffix_left_d = suffix_left - 6'd1;
          if (suffix_left_d == 6'd0) begin
            finish = 1'b1;
            total = 34'(ucoff) + 34'(eg_base) + 34'(suffix_d);
          end
        end
        default: begin  // UEGK_SIGN (1 = negative)
          if (level) value_o = bin_i ? -($signed({1'b0, magnitude}) + 32'sd1) : $signed({1'b0, magnitude}) + 32'sd1;
          else value_o = bin_i ? -$signed({1'b0, magnitude}) : $signed({1'b0, magnitude});
          done_o = 1'b1;
        end
      endcase
      if (finish) begin
        done_o = 1'b1;
        if (total >= 34'h0_8000_0000) begin
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_UEG_MAGNITUDE;
        end else if (level && total >= 34'(famc_pkg::MAX_ABS_LEVEL_MINUS1)) begin  // before the sign
          fail_o = 1'b1;
          fail_error_o = famc_spec_pkg::ERR_LEVEL_RESIDUAL;
        end else begin
          magnitude_d = total[30:0];
          if (level || (is_signed && total != '0)) begin
            phase_d = 2'(UEGK_SIGN);
            done_o = 1'b0;
          end else begin
            value_o = $signed({1'b0, total[30:0]});
          end
        end
      end
    end
  end
endmodule

`default_nettype wire
