// Observation hooks of the golden decoder, for traces and conformance dumps (docs/conformance.md).
//
// decode_stream(src, sink, observer) calls the observer, in decoding order, with every syntax element
// (after it is decoded), every bin (regular, bypass, terminating, with the engine registers), every
// DCT row (levels after inverse delta prediction, dequantised coefficients, inverse DCT output) and
// every vertex and frame (Q24 prediction and reconstructed position). The observed and the plain
// decode are the same code (one template, dec/trace.h): without an observer every hook is an empty
// inline function, and an observer never changes what is decoded or which code decodes it.
//
// Fixed point only, like the rest of the decoder: this header is compiled into famc_dec.
#pragma once

#include <cstdint>
#include <vector>

#include "common/status.h"

namespace famc {

enum class SectionKind : uint8_t { header = 0, imesh = 1, skinning = 2, segment = 3 };

// Syntax elements (SyntaxId, their names: spec/syntax.def, through common/status.h).

// Arrays of the DCT stage: the motion array M and the residual arrays R[0..2] (x, y, z).
enum DctArrayId : int32_t { kArrayMotion = 0, kArrayRx = 1, kArrayRy = 2, kArrayRz = 3 };

struct SyntaxEvent {
  SectionKind section;
  uint32_t segment;   // segment index s (section == segment), else 0
  SyntaxId id;
  // The element's subscripts, -1 where it has fewer (docs/conformance.md, "Syntax trace"): e.g.
  // position_delta[c][a] = {c, a, -1}; a DCT row element = {array (DctArrayId), row r, coefficient k}.
  int32_t idx[3];
  int64_t value;
  uint64_t bit_position;  // stream bits the engine had consumed before the element's first bin
};

enum class BinKind : uint8_t { regular = 0, bypass = 1, terminate = 2 };

// Global numbering of the contexts: the index columns of docs/bitstream.md's context tables, the
// sets laid end to end in stream order (spec/contexts.def).
constexpr int kImeshCtxBase = context_base(ContextSetId::imesh);
constexpr int kSkinningCtxBase = context_base(ContextSetId::skinning);
constexpr int kMotionCtxBase = context_base(ContextSetId::motion);
constexpr int kResidualCtxBase = context_base(ContextSetId::residual);
// The coder2 / coder3 syntax: what the conformance suite covers.
constexpr int kNumGlobalContexts = kResidualCtxBase + ctx::residual_count;
// coder1 segments (software only, docs/bitstream.md "Segments of coder1 and nary") and the version 2
// I mesh (C model only, "Version 2") after them.
constexpr int kCoder1MotionCtxBase = context_base(ContextSetId::coder1_motion);
constexpr int kCoder1ResidualCtxBase = context_base(ContextSetId::coder1_residual);
constexpr int kNumTracedContexts = context_base(ContextSetId::imesh_v2) + ctx::imesh_v2_count;

struct BinEvent {
  SectionKind section;
  uint32_t segment;
  BinKind kind;
  int16_t ctx;                 // global context index, -1 for bypass and terminating bins
  uint8_t state_before, mps_before, state_after, mps_after;  // regular bins only (else 0)
  uint8_t bin;
  uint16_t range, offset;      // codIRange, codIOffset after the bin (after renormalisation)
  uint64_t bit_position;       // stream bits consumed after the bin
};

struct RowEvent {
  uint32_t segment;
  int32_t array;               // DctArrayId
  uint32_t row;                // r
  uint32_t p, f;               // delta prediction of the row (f meaningful when p > 0)
  uint32_t length;             // N
  uint32_t outputs;            // n (inverse DCT outputs computed)
  const int32_t* levels;       // N quantised levels after inverse delta prediction
  const int32_t* coeffs;       // N dequantised coefficients; nullptr when dequantisation failed
  const int64_t* samples;      // n inverse DCT outputs (clipped); nullptr when dequantisation failed
};

struct VertexEvent {
  uint32_t segment;
  uint32_t vertex;             // coded order
  uint32_t frame;              // absolute frame number (1 .. F)
  int64_t prediction[3];       // skinned prediction, Q24 grid units
  int64_t residual[3];         // r_a(t), Q8 grid units
  uint16_t position[3];        // reconstructed grid position
};

struct SectionEvent {
  SectionKind section;
  uint32_t segment;
  uint64_t byte_offset;        // stream offset of the section's first payload byte
  uint32_t bytes;              // its byte count
};

// The bins of a parse trace (DecoderObserver::bin_log): one byte per bin, in decoding order.
struct BinLog {
  static constexpr uint8_t kKindMask = 3;    // bits 0..1: the BinKind
  static constexpr uint8_t kReadsByte = 4;   // bit 2: the bin used a bit of a byte no earlier bin of its
                                             // section used (the 9 bits of the engine start count as used)
  std::vector<uint8_t> bins;                 // appended by the decoder; the observer empties it
  uint64_t bypass = 0, terminate = 0;        // bins of these kinds appended; the observer resets them
};

class DecoderObserver {
 public:
  virtual ~DecoderObserver() = default;
  // An observer that needs only the parse (the cycle estimator, cycles/cycle_model.h) returns a log
  // here: the decoder then runs its parse trace (dec/trace.h, ParseTrace), which appends every bin to
  // the log instead of calling on_bin, reports sections and syntax elements with bit_position 0, and
  // neither reports nor computes rows and vertices (no inverse DCT, no reconstruction: the segments'
  // positions are empty). The parse and every error found are those of the full decode.
  virtual BinLog* bin_log() { return nullptr; }
  virtual void on_section(const SectionEvent&) {}  // before the section's first bin
  virtual void on_syntax(const SyntaxEvent&) {}
  virtual void on_bin(const BinEvent&) {}
  virtual void on_row(const RowEvent&) {}
  virtual void on_vertex(const VertexEvent&) {}
};

}  // namespace famc
