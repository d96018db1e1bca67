// Internal to the decoder: forwards one section's syntax elements and bins to a DecoderObserver,
// with stream-absolute bit positions and the global context numbering (dec/decoder_observer.h).
// The decoding code holds a SectionTracer* that is nullptr when no observer is attached, so that the
// hooks cost one pointer test.
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/cabac_decoder.h"
#include "dec/decoder_observer.h"

namespace famc::detail {

class SectionTracer final : public CabacBinObserver {
 public:
  SectionTracer(DecoderObserver& observer, SectionKind section, uint32_t segment, uint64_t payload_offset)
      : obs_(observer), section_(section), segment_(segment), bit_base_(payload_offset * 8) {}

  void attach(CabacDecoder& dec) {
    dec_ = &dec;
    dec.set_bin_observer(this);
  }
  // A context set of the section: `count` consecutive ContextModels starting at `first`, numbered
  // from `global_base` (the order of the index columns of docs/bitstream.md).
  void add_context_set(const void* first, size_t count, int global_base) {
    sets_[num_sets_++] = {static_cast<const ContextModel*>(first), count, global_base};
  }

  // Bit position before the next bin.
  uint64_t mark() const { return bit_base_ + dec_->state().bit_position; }

  void element(SyntaxId id, int32_t i0, int32_t i1, int32_t i2, int64_t value, uint64_t mark) {
    obs_.on_syntax({section_, segment_, id, {i0, i1, i2}, value, mark});
  }

  void on_bin(const CabacBinTrace& t) override {
    BinEvent e{section_, segment_, static_cast<BinKind>(t.kind), -1, 0, 0, 0, 0,
               static_cast<uint8_t>(t.bin), t.codIRange, t.codIOffset, bit_base_ + t.bit_position};
    if (t.kind == CabacBinTrace::regular) {
      e.ctx = global_index(t.ctx);
      e.state_before = t.before.pStateIdx, e.mps_before = t.before.valMPS;
      e.state_after = t.after.pStateIdx, e.mps_after = t.after.valMPS;
    }
    obs_.on_bin(e);
  }

  DecoderObserver& observer() { return obs_; }
  uint32_t segment() const { return segment_; }

 private:
  int16_t global_index(const ContextModel* ctx) const {
    for (int i = 0; i < num_sets_; ++i) {
      const auto d = reinterpret_cast<const char*>(ctx) - reinterpret_cast<const char*>(sets_[i].first);
      if (d >= 0 && static_cast<size_t>(d) < sets_[i].count * sizeof(ContextModel))
        return static_cast<int16_t>(sets_[i].base + d / static_cast<std::ptrdiff_t>(sizeof(ContextModel)));
    }
    return -1;  // not a context of this section (cannot happen)
  }

  struct Set {
    const ContextModel* first;
    size_t count;
    int base;
  };
  DecoderObserver& obs_;
  SectionKind section_;
  uint32_t segment_;
  uint64_t bit_base_;
  CabacDecoder* dec_ = nullptr;
  Set sets_[2] = {};
  int num_sets_ = 0;
};

}  // namespace famc::detail
