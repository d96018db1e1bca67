// The parser's CABAC section framing (docs/bitstream.md, "CABAC segment framing"). Every section (the
// I mesh, the skinning data, each segment) is a byte count and that many bytes of CABAC data:
//
//   open:  the byte count (imesh_section_bytes, skinning_section_bytes, segment_bytes: u32le), then the
//          engine's start (codIOffset from the first 9 bits) and the section's contexts, one per
//          iteration; done: the section's syntax follows.
//   close: end_of_section (a terminating bin that must be 1), the rest of its byte (alignment bits,
//          zero), and the byte count (the data must end exactly there); done: the next section follows.
//   check_trailing: after the last segment the data must end (no byte before the end marker).
#pragma once

#include "famc_hls_binarizer.h"
#include "famc_hls_cabac_engine.h"
#include "famc_hls_parser_states.h"
#include "famc_hls_types.h"
#include "spec/famc_spec.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// Its states: parser_states::section_framer (spec/parser_states.def).
class SectionFramer : parser_states::section_framer {
 public:
  void open(Section s, ParserDatapath& dp) {
    dp.engine.open_section(s);
    count_byte = 0;
    state = SEC_BYTE_COUNT;
  }
  void close() { state = SEC_END_OF_SECTION; }
  void check_trailing() { state = STREAM_TRAILING_BYTES; }

  template <class In>
  Step step(In& in, ParserDatapath& dp) {
    CabacEngine& engine = dp.engine;
    unsigned b = 0;
    bool end = false;
    switch (static_cast<unsigned>(state)) {
      case SEC_BYTE_COUNT: {
        if (!engine.read_byte(in, b, end)) return Step::stall;
        if (end) {
          dp.fail(section_truncated(engine.current_section()));
          return Step::busy;
        }
        engine.add_byte_count_byte(static_cast<unsigned>(count_byte), b);
        count_byte = count_byte + 1;
        if (count_byte == kByteCountBytes) {
          engine.begin_section_data();
          state = SEC_ENGINE_INIT;
        }
        return Step::busy;
      }
      case SEC_ENGINE_INIT: {  // codIRange = 510, codIOffset = the first 9 bits
        if (engine.cached_bits() < 9) {
          if (!engine.refill(in, dp.status)) return Step::stall;
          if (engine.cached_bits() < 9) return Step::busy;
        }
        engine.start(dp.status);
        context = 0;
        state = SEC_CTX_INIT;
        return Step::busy;
      }
      case SEC_CTX_INIT: {
        engine.init_context(static_cast<unsigned>(context));
        context = context + 1;
        return context == section_contexts(engine.current_section()) ? Step::done : Step::busy;
      }
      case SEC_END_OF_SECTION: {
        if (!dp.terminate(in, b)) return Step::stall;
        if (b != 1) dp.fail(famc::ErrorId::terminate);
        state = SEC_ALIGNMENT_ZERO_BITS;
        return Step::busy;
      }
      case SEC_ALIGNMENT_ZERO_BITS: {
        if (engine.take(engine.cached_bits()) != 0) dp.fail(famc::ErrorId::alignment);
        state = SEC_BYTE_COUNT_CHECK;
        return Step::busy;
      }
      case SEC_BYTE_COUNT_CHECK: {
        if (!engine.byte_count_consumed()) {
          dp.fail(famc::ErrorId::byte_count);
          return Step::busy;
        }
        return Step::done;
      }
      default: {  // STREAM_TRAILING_BYTES
        if (!engine.read_byte(in, b, end)) return Step::stall;
        if (!end) dp.fail(famc::ErrorId::trailing_bytes);
        return Step::done;
      }
    }
  }

 private:
  // u32le, the same for the three sections (spec/syntax.def).
  static constexpr unsigned kByteCountBytes = famc::syntax_spec(famc::SyntaxId::imesh_section_bytes).bits / 8;
  static_assert(famc::syntax_spec(famc::SyntaxId::skinning_section_bytes).bits / 8 == kByteCountBytes &&
                    famc::syntax_spec(famc::SyntaxId::segment_bytes).bits / 8 == kByteCountBytes,
                "one byte count format for every section");

  uint_t<3> state;
  uint_t<3> count_byte;  // of the byte count
  uint_t<9> context;     // the next context to initialise
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
