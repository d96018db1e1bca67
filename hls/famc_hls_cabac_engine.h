// The parser's CABAC arithmetic decoding engine (docs/cabac.md; ITU-T H.264 9.3.1.2 and 9.3.3.2) and
// its input: the bytes of the parser's input FIFO, read raw (stream header, byte counts, the trailing
// check) or as the bits of the current CABAC section, through a 16-bit bit cache refilled one byte at a
// time and never past the section's byte count (past it, or past the end of the data: zero bits and
// `truncated`, sticky).
//
// Every decode function is non-blocking: false means the byte it needs has not arrived, and nothing
// changed; the parser's iteration then stalls. A regular bin consumes at most 8 bits, so one refill is
// always enough.
#pragma once

#include "famc_hls_limits.h"
#include "famc_hls_probe.h"
#include "famc_hls_tables.h"
#include "famc_hls_tokens.h"
#include "famc_hls_types.h"
#include "spec/famc_spec.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

// ---- the CABAC sections of a stream (docs/bitstream.md, "CABAC segment framing") -------------------
enum class Section : uint8_t { imesh, skinning, segment };

// The context memory (spec/contexts.def): a section's contexts from index 0; a segment holds the motion
// set, then the residual set.
constexpr uint32_t kResidualContextOffset = famc::ctx::motion_count;
constexpr uint32_t kNumContexts = famc::ctx::motion_count + famc::ctx::residual_count;
static_assert(famc::context_base(famc::ContextSetId::residual) ==
                  famc::context_base(famc::ContextSetId::motion) + kResidualContextOffset,
              "a segment's contexts are numbered motion set first, then the residual set");
static_assert(famc::ctx::imesh_count <= kNumContexts && famc::ctx::skinning_count <= kNumContexts,
              "every section's contexts fit the context memory");

constexpr unsigned section_contexts(Section s) {
  return s == Section::imesh ? famc::ctx::imesh_count : s == Section::skinning ? famc::ctx::skinning_count : kNumContexts;
}
constexpr famc::ErrorId section_truncated(Section s) {
  return s == Section::imesh      ? famc::ErrorId::imesh_truncated
         : s == Section::skinning ? famc::ErrorId::skinning_truncated
                                  : famc::ErrorId::segment_truncated;
}

// ---- the parser's status: its first error --------------------------------------------------------
struct ParserStatus {
  uint_t<kStatusCodeBits> code;
  uint_t<kErrorIdBits> error;

  void reset() {
    code = to_word(famc::StatusCode::ok);
    error = to_word(famc::ErrorId::ok);
  }
  bool ok() const { return code == to_word(famc::StatusCode::ok); }
  void fail(famc::ErrorId e) {  // the first error of the stream is kept
    if (ok()) {
      code = to_word(famc::error_status(e));
      error = to_word(e);
    }
  }
};

#ifndef __SYNTHESIS__
// The engine's counters (instrumentation; ParserStats adds them to the process's).
struct EngineCounts {
  uint64_t bins_regular = 0, bins_bypass = 0, bins_terminate = 0;
  uint64_t bytes = 0;  // data bytes of the CABAC sections
};
#endif

class CabacEngine {
 public:
  // For a new stream (the context memory is always initialised before it is read).
  void reset() {
    end_of_data = false;
    cache = 0;
    cache_bits = 0;
#ifndef __SYNTHESIS__
    stream_bytes = 0;
    counts = {};
#endif
  }

  // ---- raw bytes ---------------------------------------------------------------------------------
  // false: stall. end: no byte, the data has ended (every read after the end marker says so too).
  template <class In>
  bool read_byte(In& in, unsigned& byte, bool& end) {
    end = false;
    byte = 0;
    if (end_of_data) {
      end = true;
      return true;
    }
    if (in.empty()) return false;
    const InByte b = in.read();
    if (b.eos) {
      end_of_data = true;
      end = true;
    } else {
      byte = static_cast<unsigned>(b.data);
#ifndef __SYNTHESIS__
      ++stream_bytes;
#endif
    }
    return true;
  }
  bool end_of_data_seen() const { return end_of_data; }

  // ---- the current section -------------------------------------------------------------------------
  // The section whose byte count is read next.
  void open_section(Section s) {
    section = static_cast<unsigned>(s);
    byte_count = 0;
  }
  Section current_section() const { return static_cast<Section>(static_cast<unsigned>(section)); }
  void add_byte_count_byte(unsigned i, unsigned byte) {  // little-endian
    byte_count = to_u64(byte_count) | (uint64_t{byte} << (8 * i));
  }
  // The byte count is complete: the section's data follow.
  void begin_section_data() {
    byte_position = 0;
    cache = 0;
    cache_bits = 0;
  }
  bool byte_count_consumed() const { return byte_position == byte_count; }
  // One more byte of the section into the bit cache; false = stall.
  template <class In>
  bool refill(In& in, ParserStatus& status) {
    unsigned byte = 0;
    if (byte_position >= byte_count) {
      status.fail(section_truncated(current_section()));
    } else {
      bool end = false;
      if (!read_byte(in, byte, end)) return false;
      if (end) {
        status.fail(section_truncated(current_section()));
      } else {
        byte_position = byte_position + 1;
#ifndef __SYNTHESIS__
        ++counts.bytes;
#endif
      }
    }
    cache = (to_u64(cache) << 8) | byte;
    cache_bits = cache_bits + 8;
    return true;
  }
  unsigned cached_bits() const { return static_cast<unsigned>(cache_bits); }
  unsigned take(unsigned nbits) {  // nbits <= cached_bits(), nbits <= 9
    const unsigned left = static_cast<unsigned>(cache_bits) - nbits;
    const uint64_t cv = to_u64(cache);
    const unsigned bits = static_cast<unsigned>((cv >> left) & ((1u << nbits) - 1));
    cache = cv & ((uint64_t{1} << left) - 1);
    cache_bits = left;
    return bits;
  }

  // ---- initialisation (9.3.1.2) --------------------------------------------------------------------
  // codIRange = 510, codIOffset = the first 9 bits of the section (510 and 511 are corrupt).
  void start(ParserStatus& status) {
    range = 510;
    offset = take(9);
    if (offset >= 510) status.fail(famc::ErrorId::init_offset);
  }
  void init_context(unsigned i) { contexts[i] = 1; }  // preCtxState 64: pStateIdx 0, valMPS 1

  // ---- DecodeDecision (9.3.3.2.1) on context ctx of the section ------------------------------------
  template <class In>
  bool decode_decision(In& in, ParserStatus& status, unsigned ctx, unsigned& bin) {
    const unsigned s = static_cast<unsigned>(contexts[ctx]);
    unsigned state = s >> 1, mps = s & 1;
#ifndef __SYNTHESIS__
    const unsigned state_before = state, mps_before = mps;
#endif
    const unsigned r = static_cast<unsigned>(range);
    const unsigned q = (r >> 6) & 3;
    const unsigned lps = kRangeLps[state][q];
    const unsigned rmps = r - lps;
    const unsigned off = static_cast<unsigned>(offset);
    unsigned nr, noff, b;
    if (off >= rmps) {
      b = mps ^ 1u;
      noff = off - rmps;
      nr = lps;
    } else {
      b = mps;
      noff = off;
      nr = rmps;
    }
    const unsigned sh = renorm_shift(nr);
    if (sh > static_cast<unsigned>(cache_bits) && !refill(in, status)) return false;
    const unsigned bits = take(sh);
    range = nr << sh;
    offset = (noff << sh) | bits;
    if (b != mps) {
      if (state == 0) mps ^= 1u;
      state = kTransLps[state];
    } else {
      state = kTransMps[state];
    }
    contexts[ctx] = (state << 1) | mps;
    bin = b;
#ifndef __SYNTHESIS__
    ++counts.bins_regular;
    probe_bin(0, static_cast<int>(ctx), state_before, mps_before, state, mps, b);
#endif
    return true;
  }
  // ---- DecodeBypass (9.3.3.2.3) --------------------------------------------------------------------
  template <class In>
  bool decode_bypass(In& in, ParserStatus& status, unsigned& bin) {
    if (cache_bits == 0 && !refill(in, status)) return false;
    unsigned off = (static_cast<unsigned>(offset) << 1) | take(1);
    const unsigned r = static_cast<unsigned>(range);
    bin = 0;
    if (off >= r) {
      bin = 1;
      off -= r;
    }
    offset = off;
#ifndef __SYNTHESIS__
    ++counts.bins_bypass;
    probe_bin(1, -1, 0, 0, 0, 0, bin);
#endif
    return true;
  }
  // ---- DecodeTerminate (9.3.3.2.2.3): no renormalisation after a 1 ---------------------------------
  template <class In>
  bool decode_terminate(In& in, ParserStatus& status, unsigned& bin) {
    const unsigned nr = static_cast<unsigned>(range) - 2;
    const unsigned off = static_cast<unsigned>(offset);
    if (off >= nr) {
      range = nr;
      bin = 1;
    } else {
      if (nr < 256) {
        if (cache_bits == 0 && !refill(in, status)) return false;
        range = nr << 1;
        offset = (off << 1) | take(1);
      } else {
        range = nr;
      }
      bin = 0;
    }
#ifndef __SYNTHESIS__
    ++counts.bins_terminate;
    probe_bin(2, -1, 0, 0, 0, 0, bin);
#endif
    return true;
  }

#ifndef __SYNTHESIS__
  EngineCounts counts;
  Probe* probe = nullptr;  // the parser's (set by it every iteration)
#endif

 private:
  static unsigned renorm_shift(unsigned r) {  // shift bringing r (2..510) to 256..510; 0 if r >= 256
    unsigned s = 0;
  renorm_loop:
    for (unsigned i = 0; i < 8; ++i) {
#pragma HLS UNROLL
      if (r < (256u >> i)) s = i + 1;
    }
    return s;
  }
#ifndef __SYNTHESIS__
  // The bin as the vectors' bins.txt records it: global context number, states, registers after the
  // bin, bit position.
  void probe_bin(unsigned kind, int ctx, unsigned state_before, unsigned mps_before, unsigned state_after,
                 unsigned mps_after, unsigned bin) const {
    if (!probe) return;
    const Section s = current_section();
    const int base = famc::context_base(s == Section::imesh      ? famc::ContextSetId::imesh
                                        : s == Section::skinning ? famc::ContextSetId::skinning
                                                                 : famc::ContextSetId::motion);
    ProbeBin e;
    e.kind = static_cast<uint8_t>(kind);
    e.ctx = static_cast<int16_t>(ctx < 0 ? -1 : base + ctx);
    e.state_before = static_cast<uint8_t>(state_before);
    e.mps_before = static_cast<uint8_t>(mps_before);
    e.state_after = static_cast<uint8_t>(state_after);
    e.mps_after = static_cast<uint8_t>(mps_after);
    e.bin = static_cast<uint8_t>(bin);
    e.range = static_cast<uint16_t>(static_cast<unsigned>(range));
    e.offset = static_cast<uint16_t>(static_cast<unsigned>(offset));
    e.bit_position = stream_bytes * 8 - static_cast<unsigned>(cache_bits);
    probe->on_bin(e);
  }
  uint64_t stream_bytes = 0;  // data bytes read from the stream (the bit positions of the bins)
#endif

  bool end_of_data;                       // the input's end marker has been read
  uint_t<2> section;                      // Section
  uint_t<32> byte_count, byte_position;   // of the current section's data
  uint_t<16> cache;                       // bits read from the section and not yet used
  uint_t<5> cache_bits;
  uint_t<9> range, offset;                // codIRange, codIOffset
  uint_t<7> contexts[kNumContexts];       // (pStateIdx << 1) | valMPS
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
