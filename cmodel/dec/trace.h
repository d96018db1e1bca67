// Internal to the golden decoder: its three ways to run, as template arguments of every decoding
// function (the stage files of dec/ and the row decoders):
//
//   NoTrace     the plain decode: every hook is an empty inline function;
//   Trace       every section, syntax element, bin, DCT row and vertex goes to a DecoderObserver, with
//               stream-absolute bit positions and the global context numbering (dec/decoder_observer.h);
//   ParseTrace  the parse for an observer with a BinLog (the cycle estimator): sections and syntax
//               elements go to the observer, every bin is one byte appended to the log, and the
//               output stage (inverse DCT, reconstruction: kReconstructs false) is not run.
//
// The decoding functions call the hooks unconditionally and never ask whether an observer is
// attached, so every instantiation is the same decoding code; the one difference, ParseTrace's
// skipped output stage, is code that cannot fail, so the parse and the errors are the same. A hook
// receives values, never a reference to decoder state, so an observer cannot change which code runs
// or what it computes.
//
// Per section a policy provides a Section: the engine it runs on (Engine, made by the policy's
// engine()), the bin decoder the section's syntax runs on (Bins: the engine itself, or the engine
// with every bin reported), and the element hooks (mark() before an element's first bin, element()
// after it).
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/cabac_decoder.h"
#include "dec/decoder_observer.h"

namespace famc::detail {

struct NoTrace {
  static constexpr bool kReconstructs = true;
  class Section {
   public:
    using Engine = CabacDecoder;
    using Bins = CabacDecoder;
    Section(NoTrace&, SectionKind, uint32_t, uint64_t, CabacDecoder& dec) : dec_(dec) {}
    Bins& bins() { return dec_; }
    void add_context_set(const void*, size_t, int) {}
    uint64_t mark() const { return 0; }
    void element(SyntaxId, int32_t, int32_t, int32_t, int64_t, uint64_t) const {}
    // For decode_symbol_runs (common/binarization.h).
    void element(SyntaxId, int32_t, int64_t, uint64_t) const {}

   private:
    CabacDecoder& dec_;
  };
  CabacDecoder engine(const uint8_t* data, size_t size) { return CabacDecoder(data, size); }
  void section(const SectionEvent&) {}
  void syntax(const SyntaxEvent&) {}
  void row(const RowEvent&) {}
  void vertex(const VertexEvent&) {}
};

struct Trace {
  static constexpr bool kReconstructs = true;
  class Section;

  // The engine with every bin reported to the section's observer.
  class TracedCabac {
   public:
    TracedCabac(CabacDecoder& dec, Section& section) : dec_(&dec), section_(&section) {}
    int decode_decision(ContextModel& ctx) {
      const ContextModel before = ctx;
      const int bin = dec_->decode_decision(ctx);
      section_->bin(BinKind::regular, &ctx, before, ctx, bin);
      return bin;
    }
    int decode_bypass() {
      const int bin = dec_->decode_bypass();
      section_->bin(BinKind::bypass, nullptr, {}, {}, bin);
      return bin;
    }
    int decode_terminate() {
      const int bin = dec_->decode_terminate();
      section_->bin(BinKind::terminate, nullptr, {}, {}, bin);
      return bin;
    }
    void finish_segment() { dec_->finish_segment(); }
    bool ok() const { return dec_->ok(); }
    Status status() const { return dec_->status(); }
    void fail(ErrorId error) { dec_->fail(error); }

   private:
    CabacDecoder* dec_;
    Section* section_;
  };

  class Section {
   public:
    using Engine = CabacDecoder;
    using Bins = TracedCabac;
    Section(Trace& trace, SectionKind section, uint32_t segment, uint64_t payload_offset, CabacDecoder& dec)
        : obs_(trace.obs), section_(section), segment_(segment), bit_base_(payload_offset * 8), dec_(dec),
          bins_(dec, *this) {}
    Section(const Section&) = delete;
    Section& operator=(const Section&) = delete;

    Bins& bins() { return bins_; }
    // A context set of the section: `count` consecutive ContextModels starting at `first`, numbered
    // from `global_base` (the order of the index columns of docs/bitstream.md).
    void add_context_set(const void* first, size_t count, int global_base) {
      static_assert(sizeof(ContextModel) == 2, "ContextModel is (pStateIdx, valMPS): a set is a plain array of them");
      sets_[num_sets_++] = {static_cast<const ContextModel*>(first), count, global_base};
    }
    // Bit position before the next bin.
    uint64_t mark() const { return bit_base_ + dec_.bit_position(); }
    void element(SyntaxId id, int32_t i0, int32_t i1, int32_t i2, int64_t value, uint64_t mark) const {
      obs_.on_syntax({section_, segment_, id, {i0, i1, i2}, value, mark});
    }
    void element(SyntaxId id, int32_t i0, int64_t value, uint64_t mark) const { element(id, i0, -1, -1, value, mark); }

    void bin(BinKind kind, const ContextModel* ctx, ContextModel before, ContextModel after, int bin) const {
      const CabacDecoderState st = dec_.state();
      BinEvent e{section_, segment_, kind, -1, 0, 0, 0, 0, static_cast<uint8_t>(bin),
                 st.codIRange, st.codIOffset, bit_base_ + st.bit_position};
      if (kind == BinKind::regular) {
        e.ctx = global_index(ctx);
        e.state_before = before.pStateIdx, e.mps_before = before.valMPS;
        e.state_after = after.pStateIdx, e.mps_after = after.valMPS;
      }
      obs_.on_bin(e);
    }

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
    const CabacDecoder& dec_;
    TracedCabac bins_;
    Set sets_[2] = {};
    int num_sets_ = 0;
  };

  DecoderObserver& obs;
  CabacDecoder engine(const uint8_t* data, size_t size) { return CabacDecoder(data, size); }
  void section(const SectionEvent& e) { obs.on_section(e); }
  void syntax(const SyntaxEvent& e) { obs.on_syntax(e); }
  void row(const RowEvent& e) { obs.on_row(e); }
  void vertex(const VertexEvent& e) { obs.on_vertex(e); }
};

struct ParseTrace {
  static constexpr bool kReconstructs = false;

  // The engine, appending each bin to the log. A value type like the engine: a row decoder's local
  // copy keeps the engine registers in machine registers (the log is reached through a pointer).
  class LoggedCabac : public CabacDecoder {
   public:
    LoggedCabac(const uint8_t* data, size_t size, BinLog& log) : CabacDecoder(data, size), log_(&log) {}
    int decode_decision(ContextModel& ctx) {
      const int bin = CabacDecoder::decode_decision(ctx);
      append(BinKind::regular);
      return bin;
    }
    int decode_bypass() {
      const int bin = CabacDecoder::decode_bypass();
      append(BinKind::bypass);
      ++log_->bypass;
      return bin;
    }
    int decode_terminate() {
      const int bin = CabacDecoder::decode_terminate();
      append(BinKind::terminate);
      ++log_->terminate;
      return bin;
    }

   private:
    void append(BinKind kind) {
      const uint64_t used = (bit_position() + 7) / 8;  // bytes of which a bit was consumed
      const uint8_t reads = used > bytes_used_ ? BinLog::kReadsByte : 0;
      bytes_used_ = used;
      log_->bins.push_back(static_cast<uint8_t>(static_cast<uint8_t>(kind) | reads));
    }
    BinLog* log_;
    uint64_t bytes_used_ = 2;  // the engine start consumed 9 bits
  };

  class Section {
   public:
    using Engine = LoggedCabac;
    using Bins = LoggedCabac;
    Section(ParseTrace& trace, SectionKind section, uint32_t segment, uint64_t, LoggedCabac& dec)
        : obs_(trace.obs), section_(section), segment_(segment), dec_(dec) {}
    Bins& bins() { return dec_; }
    void add_context_set(const void*, size_t, int) {}
    uint64_t mark() const { return 0; }
    void element(SyntaxId id, int32_t i0, int32_t i1, int32_t i2, int64_t value, uint64_t) const {
      obs_.on_syntax({section_, segment_, id, {i0, i1, i2}, value, 0});
    }
    void element(SyntaxId id, int32_t i0, int64_t value, uint64_t mark) const { element(id, i0, -1, -1, value, mark); }

   private:
    DecoderObserver& obs_;
    SectionKind section_;
    uint32_t segment_;
    LoggedCabac& dec_;
  };

  DecoderObserver& obs;
  BinLog& log;
  LoggedCabac engine(const uint8_t* data, size_t size) { return LoggedCabac(data, size, log); }
  void section(const SectionEvent& e) { obs.on_section(e); }
  void syntax(const SyntaxEvent& e) { obs.on_syntax(e); }
  void row(const RowEvent&) {}
  void vertex(const VertexEvent&) {}
};

// One syntax element: the bit position before its first bin, its decoding, its report.
template <class S, class Decode>
auto element(S& section, SyntaxId id, int32_t i0, int32_t i1, int32_t i2, Decode&& decode) {
  const uint64_t mark = section.mark();
  const auto value = decode();
  section.element(id, i0, i1, i2, value, mark);
  return value;
}

}  // namespace famc::detail
