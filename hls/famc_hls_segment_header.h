// The parser's segment header (docs/bitstream.md, "Segment"): n_frames_minus1 and log2_dct_length
// (checked against the frames the stream header leaves: n = min(F - frames decoded, S), n <= N <= 64),
// the three dequantisation steps (none 0), and per array (motion, x, y, z) its level coding
// (level_k_minus1, level_two_prefix_ctx). Produces the seg_hdr token; its parameters drive the
// segment's DCT rows.
#pragma once

#include "famc_hls_binarizer.h"
#include "famc_hls_limits.h"
#include "famc_hls_parser_states.h"
#include "famc_hls_stream_header.h"
#include "famc_hls_tokens.h"
#include "famc_hls_types.h"
#include "spec/famc_spec.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// The segment header fields the DCT rows use (valid once the header is done).
struct SegmentParams {
  uint_t<7> dct_length;            // N
  uint_t<7> f_max;                 // 1 + (((N - 1) >> b) << b), the largest admissible f
  uint_t<4> level_k[4];            // per array: the order k of abs_level_minus1
  bool level_two_prefix_ctx[4];    // per array: two prefix contexts for abs_level_minus1 (else one)
};

// Its states: parser_states::segment_header (spec/parser_states.def).
class SegmentHeader : parser_states::segment_header {
 public:
  void begin(ParserDatapath& dp) {
    dp.element.start_fl<famc::SyntaxId::n_frames_minus1>();
    state = SEG_N_FRAMES_MINUS1;
  }
  // The states that decode a multi-bin element: the parser runs its bins, then step() consumes its value.
  bool decodes_element() const { return multi_bin(static_cast<unsigned>(state)); }

  // frames_decoded: the frames of the segments before this one. done: the header is complete.
  template <class In>
  Step step(In& in, ParserDatapath& dp, const StreamParams& stream, uint64_t frames_decoded) {
    const int64_t value = dp.element.value();
    switch (static_cast<unsigned>(state)) {
      case SEG_N_FRAMES_MINUS1: {
        num_frames = static_cast<uint64_t>(value) + 1;
        dp.element.start_fl<famc::SyntaxId::log2_dct_length>();
        state = SEG_LOG2_DCT_LENGTH;
        return Step::busy;
      }
      case SEG_LOG2_DCT_LENGTH: {
        log2_dct_length = static_cast<uint64_t>(value);
        const uint64_t rest = to_u64(stream.num_p_frames) - frames_decoded;
        const uint64_t expected = rest < to_u64(stream.segment_frames) ? rest : to_u64(stream.segment_frames);
        if (to_u64(num_frames) != expected || value > kMaxLog2Dct ||
            (int64_t{1} << value) < static_cast<int64_t>(to_u64(num_frames))) {
          dp.fail(famc::ErrorId::segment_frame_count);
          return Step::busy;
        }
        params.dct_length = uint64_t{1} << value;
        const unsigned b = static_cast<unsigned>(stream.f_shift);
        params.f_max = 1 + (((to_u64(params.dct_length) - 1) >> b) << b);
        step_index = 0;
        dp.element.start_fl<famc::SyntaxId::step_d>();
        state = SEG_STEP;
        return Step::busy;
      }
      case SEG_STEP: {
        quant_step[to_u64(step_index)] = static_cast<uint64_t>(value);
        if (value == 0) {
          dp.fail(famc::ErrorId::step_zero);
          return Step::busy;
        }
        if (step_index == 2) {
          array = 0;
          dp.element.start_fl<famc::SyntaxId::level_k_minus1>();
          state = SEG_LEVEL_K_MINUS1;
        } else {
          step_index = step_index + 1;
          if (step_index == 1)
            dp.element.start_fl<famc::SyntaxId::step_b>();
          else
            dp.element.start_fl<famc::SyntaxId::step_residual>();
        }
        return Step::busy;
      }
      case SEG_LEVEL_K_MINUS1: {
        params.level_k[to_u64(array)] = static_cast<uint64_t>(value) + 1;
        state = SEG_LEVEL_TWO_PREFIX_CTX;
        return Step::busy;
      }
      case SEG_LEVEL_TWO_PREFIX_CTX: {
        unsigned b = 0;
        if (!dp.bypass(in, b)) return Step::stall;
        params.level_two_prefix_ctx[to_u64(array)] = b;
        if (array == 3) {
          state = SEG_HEADER_OUT;
        } else {
          array = array + 1;
          dp.element.start_fl<famc::SyntaxId::level_k_minus1>();
          state = SEG_LEVEL_K_MINUS1;
        }
        return Step::busy;
      }
      default: {  // SEG_HEADER_OUT
        dp.emit(seg_hdr_token(to_u64(log2_dct_length), frames_decoded + 1, to_u64(num_frames), to_u64(quant_step[0]),
                              to_u64(quant_step[1]), to_u64(quant_step[2])));
        return Step::done;
      }
    }
  }

  SegmentParams params;

 private:
  uint_t<3> state;
  uint_t<7> num_frames;       // n
  uint_t<3> log2_dct_length;
  uint_t<2> step_index;       // of the next step: 0 step_d, 1 step_b, 2 step_residual
  uint_t<kStepBits> quant_step[3];
  uint_t<2> array;            // whose level coding is decoded: 0 motion, 1..3 residual x, y, z
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
