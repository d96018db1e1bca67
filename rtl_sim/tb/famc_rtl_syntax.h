// The RTL's syntax elements as the golden decoder's observer reports them (SyntaxEvent,
// dec/decoder_observer.h), rebuilt cycle by cycle from famc_syntax_probe (rtl_sim/probes): the probe
// names the element the parser completes (id, subscripts, value, which position is its own); the bit
// position comes from the bins (the bits the engine had consumed before the element's first bin).
#pragma once

#include <cstdint>

#include "dec/decoder_observer.h"

namespace famc_rtl {

class SyntaxEvents {
 public:
  explicit SyntaxEvents(famc::DecoderObserver& obs) : obs_(obs) {}
  // A bin, in decoding order: the stream bits consumed after it.
  void bin(uint64_t bit_position) {
    before_last_ = last_;
    last_ = bit_position;
  }
  // The stream bits consumed after the last bin (or after the engine's start).
  uint64_t position() const { return last_; }

  // The probe's signals of one cycle, read after its bins were reported (bin()): `before` is
  // position() before them, `bytes_before` the stream's data bytes read before the cycle, and
  // `started_at` the bits consumed once the engine's start ends in this cycle (probe `started`).
  struct Step {
    bool valid = false;
    uint8_t id = 0;
    int32_t idx[3] = {-1, -1, -1};
    uint32_t value = 0;
    unsigned mark = 0, field_bytes = 0;
    bool sign_valid = false, sign_value = false;
    bool start = false, list_start = false, started = false;
    unsigned section = 0, segment = 0;
  };
  void step(const Step& s, uint64_t before, uint64_t bytes_before, uint64_t started_at) {
    if (s.started) last_ = before_last_ = started_at;
    const auto section = static_cast<famc::SectionKind>(s.section);
    if (s.valid) {
      enum : unsigned { kElementStart = 0, kThisStep = 1, kRawField = 2, kWeightList = 3 };
      uint64_t mark = element_mark_;
      if (s.mark == kThisStep) mark = before;
      if (s.mark == kRawField) mark = (bytes_before + 1 - s.field_bytes) * 8;
      if (s.mark == kWeightList) mark = list_mark_;
      // raw fields (header, byte counts) are unsigned, the coded elements two's complement
      const int64_t value = s.mark == kRawField ? int64_t{s.value} : int64_t{static_cast<int32_t>(s.value)};
      obs_.on_syntax({section, s.segment, static_cast<famc::SyntaxId>(s.id), {s.idx[0], s.idx[1], s.idx[2]}, value,
                      mark});
    }
    if (s.sign_valid)  // the level's last bin
      obs_.on_syntax({section, s.segment, famc::SyntaxId::coeff_sign_flag, {s.idx[0], s.idx[1], s.idx[2]},
                      s.sign_value ? 1 : 0, before_last_});
    if (s.list_start) list_mark_ = before;
    if (s.start) element_mark_ = last_;  // its bins begin in the next cycle
  }

 private:
  famc::DecoderObserver& obs_;
  uint64_t last_ = 0, before_last_ = 0;
  uint64_t element_mark_ = 0, list_mark_ = 0;
};

// Reads famc_syntax_probe's signals of this cycle (Root: the Verilated model's root, with the probes)
// into `events`.
template <class Root>
void read_syntax_probe(const Root* r, SyntaxEvents& events, uint64_t before, uint64_t bytes_before, bool byte_now) {
  SyntaxEvents::Step s;
  s.valid = r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__elem_valid;
  s.id = static_cast<uint8_t>(r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__elem_id);
  s.idx[0] = static_cast<int32_t>(r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__elem_idx0);
  s.idx[1] = static_cast<int32_t>(r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__elem_idx1);
  s.idx[2] = static_cast<int32_t>(r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__elem_idx2);
  s.value = r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__elem_value;
  s.mark = r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__elem_mark;
  s.field_bytes = r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__field_bytes;
  s.sign_valid = r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__sign_valid;
  s.sign_value = r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__sign_value;
  s.start = r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__elem_start;
  s.list_start = r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__list_start;
  s.started = r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__started;
  s.section = r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__section;
  s.segment = r->famc_dec_top__DOT__u_parser__DOT__u_syntax_probe__DOT__segment;
  // the engine's start reads its bytes itself (no bypass slice runs): the bits read less those cached
  const uint64_t started_at =
      (bytes_before + byte_now) * 8 - r->famc_dec_top__DOT__u_parser__DOT__u_probe__DOT__cache_bits;
  events.step(s, before, bytes_before, started_at);
}

}  // namespace famc_rtl
